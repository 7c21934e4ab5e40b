"""``pip install .``: the wheel carries the code, the built-in robot and the bundled scenes
(as ``robot_nav/_assets/``), and an installed wheel runs a scenario outside the checkout.

The wheel is built with ``--no-build-isolation`` from this environment's setuptools (the
``test`` extra brings one that builds wheels itself) and from a copy of the files git
lists in the checkout (tracked, plus untracked ones that are not ignored), so that the
build's ``build/`` and ``*.egg-info`` stay out of the checkout and nothing ignored (a
``.venv``, outputs, caches) leaks into the build. The copy also gets a mesh and a texture
in subfolders of ``assets/robots/`` and ``assets/scenes/`` (and a file under
``assets/maps/``), which the wheel must (and must not) carry. The fresh virtual
environment that robot_nav is installed into and uninstalled from sees this environment's
site-packages (:mod:`tests.helpers.venvs`), so it builds with the ``test`` extra's
setuptools whatever setuptools the base interpreter has, with or without ``wheel``.
"""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

from robot_nav.kernel_cache import CACHE_DIR_ENV
from tests.helpers import REPO_ROOT
from tests.helpers.venvs import purelib, site_dirs, venv_seeing_this_environment
from tests.timeouts import INSTALL_S, QUICK_S, RUN_S

PACKAGED = "robot_nav/_assets"
VERSION = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]["version"]
# Files that only the build's copy of the checkout has: a robot's mesh, a scene's texture
# (both in subfolders, which the package-data globs must reach) and a map (never shipped).
_PROBES = {
    "assets/robots/meshes/packaging_probe.stl": "solid probe\nendsolid probe\n",
    "assets/scenes/textures/packaging_probe.png": "not really a png\n",
    "assets/maps/packaging_probe/probe.xml": "<mujoco/>\n",
}


def _git_listed(root: Path = REPO_ROOT) -> list[str]:
    """The files of the checkout at ``root`` as git lists them (tracked, and untracked but
    not ignored), less any the working tree has deleted. Skips the tests that need them
    when this is no git checkout."""
    try:
        done = subprocess.run(
            ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=QUICK_S,
        )
    except FileNotFoundError:
        pytest.skip("git is not installed: the wheel is built from the files git lists")
    if done.returncode != 0:
        pytest.skip(f"{root} is no git checkout: {done.stderr.strip()}")
    return sorted({name for name in done.stdout.split("\0") if name and os.path.lexists(root / name)})


@pytest.fixture(scope="module")
def listed() -> list[str]:
    return _git_listed()


def _copy_checkout(root: Path, names: list[str], target: Path) -> None:
    """The listed files of the checkout at ``root`` into ``target`` (none from the target's
    own folder, should pytest's temporary folders lie, unignored, inside the checkout)."""
    inside = target.resolve().is_relative_to(root.resolve())
    skip = target.resolve().relative_to(root.resolve()).parts[0] if inside else None
    for name in names:
        source = root / name
        if Path(name).parts[0] == skip or source.is_dir():  # a submodule: robot_nav has none
            continue
        (target / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(source, target / name, follow_symlinks=False)


def test_the_build_copy_is_what_git_lists(tmp_path: Path) -> None:
    checkout = tmp_path / "checkout"
    for name in ("pkg/mod.py", "pkg/new.py", "gone.txt", ".venv/lib/site.py", "out/run.json"):
        (checkout / name).parent.mkdir(parents=True, exist_ok=True)
        (checkout / name).write_text(name)
    (checkout / ".gitignore").write_text(".venv/\nout/\n")
    for command in (["init", "-q"], ["add", "pkg/mod.py", "gone.txt", ".gitignore"]):
        subprocess.run(["git", *command], cwd=checkout, check=True, capture_output=True, timeout=QUICK_S)
    (checkout / "gone.txt").unlink()  # tracked, deleted in the working tree
    names = _git_listed(checkout)
    assert names == [".gitignore", "pkg/mod.py", "pkg/new.py"]
    _copy_checkout(checkout, names, tmp_path / "copy")
    copied = sorted(path.relative_to(tmp_path / "copy").as_posix() for path in (tmp_path / "copy").rglob("*"))
    assert copied == [".gitignore", "pkg", "pkg/mod.py", "pkg/new.py"]  # no .venv/, out/ nor .git/


# Two hops out of the apartment's kitchen, one with the default robot, one naming it.
_SCENARIO = """scene: builtin:scenes/apartment.xml
{robot}start: [10.8, 1.4, 1.5708]
goal: [10.8, 2.6]
limits: {{time: 15}}
expect: reached
"""
_WHERE = "import robot_nav, robot_nav.assets as a; print(robot_nav.__file__); print(a.assets_root())"


def _pip(*args: str, cwd: Path, python: str = sys.executable, env: dict[str, str] | None = None) -> None:
    """``python -m pip ARGS`` in ``cwd`` (with ``env``, default this process's); fails the
    test with pip's output when pip fails."""
    env = {**(os.environ if env is None else env), "PIP_DISABLE_PIP_VERSION_CHECK": "1", "PIP_NO_INPUT": "1"}
    done = subprocess.run(
        [python, "-m", "pip", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=INSTALL_S
    )
    assert done.returncode == 0, (
        f"pip {args[0]} failed (the test extra, pip install -e '.[test]', brings the setuptools "
        f"it needs):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    )


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory, listed: list[str]) -> Path:
    """A wheel built from a copy of this checkout (with the probes)."""
    root = tmp_path_factory.mktemp("packaging")
    source = root / "src"
    _copy_checkout(REPO_ROOT, listed, source)
    for name, text in _PROBES.items():
        (source / name).parent.mkdir(parents=True, exist_ok=True)
        (source / name).write_text(text)
    _pip("wheel", str(source), "--no-deps", "--no-build-isolation", "--no-index", "-w", str(root), cwd=root)
    wheels = sorted(root.glob("robot_nav-*.whl"))
    versions = [path.name.split("-")[1] for path in wheels]
    assert versions == [VERSION], f"expected one robot_nav {VERSION} wheel (pyproject.toml), found {wheels}"
    return wheels[0]


@pytest.fixture(scope="module")
def wheel_names(wheel: Path) -> set[str]:
    with zipfile.ZipFile(wheel) as archive:
        return {name for name in archive.namelist() if not name.endswith("/")}


@pytest.mark.wheel
def test_wheel_ships_every_file_under_the_robots_and_scenes(wheel_names: set[str], listed: list[str]) -> None:
    expected = {
        name.removeprefix("assets/")
        for name in [*listed, *_PROBES]
        if name.startswith(("assets/robots/", "assets/scenes/", "assets/barn/"))
    }
    assert {"robots/diffbot.xml", "scenes/common.xml", "scenes/office.xml"} <= expected
    assert {"robots/meshes/packaging_probe.stl", "scenes/textures/packaging_probe.png"} <= expected
    packaged = {name.removeprefix(f"{PACKAGED}/") for name in wheel_names if name.startswith(f"{PACKAGED}/")}
    assert not expected - packaged, f"the wheel lacks {sorted(expected - packaged)} under {PACKAGED}/"
    assert not packaged - expected, f"the wheel has more than the checkout: {sorted(packaged - expected)}"


@pytest.mark.wheel
def test_wheel_ships_no_maps_tests_scripts_or_caches(wheel_names: set[str]) -> None:
    tops = {name.split("/", 1)[0] for name in wheel_names}
    assert tops == {"robot_nav", f"robot_nav-{VERSION}.dist-info"}  # no assets/, tests/, scripts/
    assert not [name for name in wheel_names if "maps/" in name or name.endswith((".nbi", ".nbc", ".pyc"))]
    assert not [name for name in wheel_names if "packaging_probe/" in name]  # the probe map
    assert "robot_nav/py.typed" in wheel_names


@pytest.mark.wheel
def test_wheel_ships_every_module_of_the_checkout(wheel_names: set[str], listed: list[str]) -> None:
    modules = {name for name in listed if name.startswith("robot_nav/") and name.endswith(".py")}
    assert "robot_nav/assets.py" in modules
    missing = sorted(modules - wheel_names)
    packages = sorted({name.rsplit("/", 1)[0].replace("/", ".") for name in missing})
    assert not missing, (
        f"the wheel lacks {missing}: add {', '.join(packages)} to pyproject.toml's [tool.setuptools] packages"
    )


def _run_outside(python: str, env: dict[str, str], run: Path) -> Path:
    """Run two builtin scenarios with ``python`` in ``run`` (a new folder outside the
    checkout) and check that both reached their goals on the scene robot_nav ships (in
    ``robot_nav/_assets`` beside the robot_nav that ran, or the checkout's ``assets/``).
    Returns the ``robot_nav/__init__.py`` that ran."""
    run.mkdir()
    (run / "default_robot.yaml").write_text(_SCENARIO.format(robot=""))
    (run / "named_robot.yaml").write_text(_SCENARIO.format(robot="robot: builtin:robots/diffbot.xml\n"))
    where = subprocess.run(
        [python, "-c", _WHERE], cwd=run, env=env, capture_output=True, text=True, timeout=QUICK_S
    )
    assert where.returncode == 0, where.stderr
    module, assets = (Path(line) for line in where.stdout.split())
    assert assets in (module.parent / "_assets", module.parent.parent / "assets"), where.stdout
    command = ["-m", "robot_nav", "run", "default_robot.yaml", "named_robot.yaml", "--out", "out"]
    done = subprocess.run([python, *command], cwd=run, env=env, capture_output=True, text=True, timeout=RUN_S)
    assert done.returncode == 0, f"{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    assert "2/2 scenarios met their expectation" in done.stdout
    for name in ("default_robot", "named_robot"):
        result = json.loads((run / "out" / f"{name}.json").read_text())
        assert result["outcome"] == "reached"
        assert Path(result["scene"]) == assets / "scenes" / "apartment.xml"
    return module


def _kernel_files(folder: Path) -> list[Path]:
    """numba's cache files (index and data) anywhere under ``folder``."""
    return sorted(path for path in folder.rglob("*") if path.suffix in (".nbi", ".nbc"))


@pytest.mark.slow
@pytest.mark.wheel
def test_installing_and_uninstalling_in_either_order_leaves_nothing_behind(
    tmp_path: Path, listed: list[str], wheel: Path
) -> None:
    # a fresh venv that sees this environment's dependencies (and its pip and setuptools,
    # the test extra's, whatever the base interpreter has), with robot_nav installed into
    # it: the wheel (which then runs a built-in scenario outside the checkout), then
    # editable from a copy of the checkout over it, then the wheel over that; the kernels
    # cache in the user's folder
    source = tmp_path / "src"
    _copy_checkout(REPO_ROOT, listed, source)
    venv = tmp_path / "venv"
    python = str(venv_seeing_this_environment(venv))
    site = purelib(Path(python))
    unset = ("PYTHONPATH", CACHE_DIR_ENV, "NUMBA_CACHE_DIR")
    env = {**{k: v for k, v in os.environ.items() if k not in unset}, "XDG_CACHE_HOME": str(tmp_path / "xdg")}
    kernels = tmp_path / "xdg" / "robot_nav" / "numba"
    install = ("install", "--no-deps", "--no-index", "--no-build-isolation")

    _pip(*install, str(wheel), cwd=tmp_path, python=python, env=env)
    assert _run_outside(python, env, tmp_path / "run_installed").is_relative_to(site / "robot_nav")
    assert not _kernel_files(site), "numba cached kernels inside the installed package"
    assert _kernel_files(kernels)
    _pip("uninstall", "-y", "robot_nav", cwd=tmp_path, python=python, env=env)
    assert not (site / "robot_nav").exists(), sorted((site / "robot_nav").rglob("*"))[:20]

    _pip(*install, "-e", str(source), cwd=tmp_path, python=python, env=env)
    assert _run_outside(python, env, tmp_path / "run_editable").is_relative_to(source / "robot_nav")
    assert not _kernel_files(source), "numba cached kernels inside the checkout"

    _pip(*install, str(wheel), cwd=tmp_path, python=python, env=env)
    assert _run_outside(python, env, tmp_path / "run_reinstalled").is_relative_to(site / "robot_nav")
    _pip("uninstall", "-y", "robot_nav", cwd=tmp_path, python=python, env=env)
    assert not (site / "robot_nav").exists(), sorted((site / "robot_nav").rglob("*"))[:20]
    assert not [path.name for path in site.iterdir() if "robot_nav" in path.name]


def test_a_fresh_venv_builds_with_this_environments_setuptools(tmp_path: Path) -> None:
    # what pip install -e ".[test]" brought (setuptools that builds wheels itself, pip,
    # robot_nav's dependencies) is what the venvs of the install tests import, not the
    # base interpreter's packages (an old setuptools without wheel fails to build)
    python = venv_seeing_this_environment(tmp_path / "venv")
    site = purelib(python)
    assert site.is_relative_to(tmp_path / "venv")
    code = (
        "import json, sys, numpy, pip, setuptools\n"
        "print(json.dumps([sys.path, numpy.__file__, pip.__file__, setuptools.__file__]))"
    )
    done = subprocess.run([str(python), "-c", code], capture_output=True, text=True, timeout=QUICK_S)
    assert done.returncode == 0, done.stderr
    path, *files = json.loads(done.stdout)
    assert files == [importlib.util.find_spec(name).origin for name in ("numpy", "pip", "setuptools")]
    # its own site-packages, then this environment's, and no other (not the base's unseen)
    sites = [entry for entry in path if Path(entry).name in ("site-packages", "dist-packages")]
    assert sites == [str(site), *site_dirs()]
