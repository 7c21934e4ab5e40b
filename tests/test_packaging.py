"""``pip install .``: the wheel carries the code, the built-in robot and the bundled scenes
(as ``robot_nav/_assets/``), and an installed wheel runs a scenario outside the checkout.

The wheel is built with ``--no-build-isolation`` from this environment's setuptools (the
``test`` extra brings one that builds wheels itself) and from a copy of the checkout, so
that the build's ``build/`` and ``*.egg-info`` stay out of the checkout and no stale build
folder leaks into the wheel.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from tests.conftest import REPO_ROOT

PACKAGED = "robot_nav/_assets"
_ANYWHERE = shutil.ignore_patterns("__pycache__", "*.egg-info", "*.nbi", "*.nbc")
# The checkout's ignored top-level outputs (.gitignore): not copied, however big they grow.
_TOP_LEVEL = {".git", "build", "dist", "out", "results", "sweep_results", "sweeps"}
_TOP_LEVEL |= {".pytest_cache", ".ruff_cache", ".hypothesis"}


def _copy_checkout(target: Path) -> None:
    """The checkout without its outputs (nor the target's folder, should pytest's temporary
    folders lie inside the checkout)."""
    skip = set(_TOP_LEVEL)
    if target.resolve().is_relative_to(REPO_ROOT):
        skip.add(target.resolve().relative_to(REPO_ROOT).parts[0])

    def ignore(folder: str, names: list[str]) -> set[str]:
        top = {name for name in names if name in skip} if Path(folder) == REPO_ROOT else set()
        return top | _ANYWHERE(folder, names)

    shutil.copytree(REPO_ROOT, target, ignore=ignore)


# Two hops out of the apartment's kitchen, one with the default robot, one naming it.
_SCENARIO = """scene: builtin:scenes/apartment.xml
{robot}start: [10.8, 1.4, 1.5708]
goal: [10.8, 2.6]
limits: {{time: 15}}
expect: reached
"""
_WHERE = "import robot_nav, robot_nav.assets as a; print(robot_nav.__file__); print(a.assets_root())"


def _pip(*args: str, cwd: Path) -> None:
    env = {**os.environ, "PIP_DISABLE_PIP_VERSION_CHECK": "1", "PIP_NO_INPUT": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "pip", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=180
    )
    assert done.returncode == 0, (
        f"pip {args[0]} failed (the test extra, pip install -e '.[test]', brings the setuptools "
        f"it needs):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    )


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A wheel built from a copy of this checkout."""
    root = tmp_path_factory.mktemp("packaging")
    source = root / "src"
    _copy_checkout(source)
    _pip("wheel", str(source), "--no-deps", "--no-build-isolation", "--no-index", "-w", str(root), cwd=root)
    wheels = sorted(root.glob("robot_nav-*.whl"))
    assert len(wheels) == 1, f"expected one wheel in {root}, found {wheels}"
    return wheels[0]


@pytest.fixture(scope="module")
def wheel_names(wheel: Path) -> set[str]:
    with zipfile.ZipFile(wheel) as archive:
        return set(archive.namelist())


def test_wheel_ships_the_robots_and_every_bundled_scene(wheel_names: set[str]) -> None:
    shipped = sorted(
        path.relative_to(REPO_ROOT / "assets").as_posix()
        for folder in ("robots", "scenes")
        for path in (REPO_ROOT / "assets" / folder).glob("*.xml")
    )
    assert "robots/diffbot.xml" in shipped and "scenes/common.xml" in shipped
    missing = [name for name in shipped if f"{PACKAGED}/{name}" not in wheel_names]
    assert not missing, f"the wheel lacks {missing}"
    packaged = {name.removeprefix(f"{PACKAGED}/") for name in wheel_names if name.startswith(f"{PACKAGED}/")}
    assert packaged == set(shipped)  # nothing else under _assets: no maps/, no README


def test_wheel_ships_no_maps_tests_scripts_or_caches(wheel_names: set[str]) -> None:
    tops = {name.split("/", 1)[0] for name in wheel_names}
    assert tops == {"robot_nav", "robot_nav-0.1.0.dist-info"}  # no assets/, tests/, scripts/
    assert not [name for name in wheel_names if "maps/" in name or name.endswith((".nbi", ".nbc", ".pyc"))]
    assert "robot_nav/py.typed" in wheel_names


def test_wheel_ships_every_module_of_the_checkout(wheel_names: set[str]) -> None:
    modules = {
        path.relative_to(REPO_ROOT).as_posix()
        for path in (REPO_ROOT / "robot_nav").rglob("*.py")
        if "__pycache__" not in path.parts
    }
    missing = sorted(modules - wheel_names)
    packages = sorted({name.rsplit("/", 1)[0].replace("/", ".") for name in missing})
    assert not missing, (
        f"the wheel lacks {missing}: add {', '.join(packages)} to pyproject.toml's [tool.setuptools] packages"
    )


def test_installed_wheel_runs_a_builtin_scenario_outside_the_checkout(
    wheel: Path, tmp_path_factory: pytest.TempPathFactory
) -> None:
    root = tmp_path_factory.mktemp("installed")
    site = root / "site"
    _pip("install", "--no-deps", "--no-index", "--target", str(site), str(wheel), cwd=root)
    run = root / "run"
    run.mkdir()
    (run / "default_robot.yaml").write_text(_SCENARIO.format(robot=""))
    (run / "named_robot.yaml").write_text(_SCENARIO.format(robot="robot: builtin:robots/diffbot.xml\n"))
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(site), *filter(None, [os.environ.get("PYTHONPATH")])]),
    }

    where = subprocess.run(
        [sys.executable, "-c", _WHERE], cwd=run, env=env, capture_output=True, text=True, timeout=60
    )
    assert where.returncode == 0, where.stderr
    module, assets = (Path(line) for line in where.stdout.split())
    assert module.is_relative_to(site) and assets == site / PACKAGED, where.stdout

    command = ["-m", "robot_nav", "run", "default_robot.yaml", "named_robot.yaml", "--out", "out"]
    done = subprocess.run(
        [sys.executable, *command], cwd=run, env=env, capture_output=True, text=True, timeout=180
    )
    assert done.returncode == 0, f"{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    assert "2/2 scenarios met their expectation" in done.stdout
    for name in ("default_robot", "named_robot"):
        result = json.loads((run / "out" / f"{name}.json").read_text())
        assert result["outcome"] == "reached"
        assert Path(result["scene"]) == site / PACKAGED / "scenes" / "apartment.xml"
