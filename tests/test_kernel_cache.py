"""robot_nav's compiled kernels are cached in robot_nav's own folder (per user, or
``$ROBOT_NAV_CACHE_DIR``), never beside the modules, and other libraries' kernels stay
where numba's own settings put them."""

from __future__ import annotations

import importlib
import subprocess
import sys
from pathlib import Path

import numba
import pytest
from numba.core.dispatcher import Dispatcher

from robot_nav import kernel_cache
from robot_nav.kernel_cache import CACHE_DIR_ENV, RobotNavCacheLocator, kernel_cache_dir
from tests.helpers import KERNEL_CACHE_DIR, REPO_ROOT
from tests.timeouts import RUN_S

PACKAGE = REPO_ROOT / "robot_nav"


def _kernel_modules() -> list[str]:
    """The robot_nav modules whose source has a ``cache=True`` decorator or call."""
    names = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if "cache=True" in path.read_text() and path.name not in ("kernel_cache.py", "runtime.py"):
            names.append(".".join(path.relative_to(REPO_ROOT).with_suffix("").parts))
    return names


def test_every_cached_kernel_of_robot_nav_is_in_robot_nav_s_folder() -> None:
    # this process was set up (tests/conftest.py), after some kernel modules were imported
    modules = _kernel_modules()
    assert "robot_nav.planning.kernels" in modules and "robot_nav.people.social_force_step" in modules
    dispatchers = []
    for name in modules:
        module = importlib.import_module(name)
        dispatchers += [value for value in vars(module).values() if isinstance(value, Dispatcher)]
    from robot_nav.planning import kernels

    dispatchers += [kernels.build_search_kernel(kind, True) for kind in kernels.HEURISTIC_CODES]
    assert len(dispatchers) > 30
    for dispatcher in dispatchers:
        path = Path(dispatcher._cache.cache_path)
        assert path.is_relative_to(KERNEL_CACHE_DIR), (dispatcher.py_func.__qualname__, path)
        assert not path.is_relative_to(PACKAGE)


def test_the_cache_folder_is_the_users_unless_an_environment_variable_names_one(tmp_path: Path) -> None:
    home = Path.home()
    assert kernel_cache_dir({}) == home / ".cache" / "robot_nav" / "numba"
    assert kernel_cache_dir({"XDG_CACHE_HOME": "/x"}) == Path("/x/robot_nav/numba")
    # numba's own setting for every library is kept; robot_nav's own variable wins
    assert kernel_cache_dir({"XDG_CACHE_HOME": "/x", "NUMBA_CACHE_DIR": "/n"}) == Path("/n")
    both = {"XDG_CACHE_HOME": "/x", "NUMBA_CACHE_DIR": "/n", CACHE_DIR_ENV: "/r"}
    assert kernel_cache_dir(both) == Path("/r")
    assert kernel_cache_dir({CACHE_DIR_ENV: "~/k"}) == home / "k"
    assert kernel_cache_dir({CACHE_DIR_ENV: "", "XDG_CACHE_HOME": "/x"}) == Path("/x/robot_nav/numba")


def test_a_cache_folder_that_cannot_be_written_falls_back_to_a_temporary_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    monkeypatch.setenv(CACHE_DIR_ENV, str(blocker / "kernels"))
    source = PACKAGE / "planning" / "postprocess.py"
    locator = RobotNavCacheLocator.from_function(kernel_cache_dir, str(source))
    assert locator is not None
    path = Path(locator.get_cache_path())
    assert path.is_relative_to(kernel_cache._fallback_dir()) and path.is_dir()


def test_another_librarys_kernels_stay_where_numba_puts_them(tmp_path: Path) -> None:
    # robot_nav's locator claims only robot_nav's files: a kernel elsewhere is cached
    # beside its module, as numba does without robot_nav
    (tmp_path / "other_lib.py").write_text(
        "import numba\n\n@numba.njit(cache=True)\ndef twice(x):\n    return 2 * x\n"
    )
    code = (
        "import robot_nav.planning.kernels, robot_nav.runtime, other_lib, numba.core.caching as c;"
        "robot_nav.runtime.set_up();"
        "print(other_lib.twice(3)); print(other_lib.twice._cache.cache_path);"
        "print(c.CacheImpl._locator_classes[0].__name__ if hasattr(c, 'CacheImpl') else '')"
    )
    env = {"PYTHONPATH": f"{tmp_path}:{REPO_ROOT}", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path)}
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=RUN_S
    )
    assert done.returncode == 0, done.stderr
    value, path, first = done.stdout.split()
    assert value == "6" and Path(path) == tmp_path / "__pycache__"
    assert first == "RobotNavCacheLocator"
    assert list((tmp_path / "__pycache__").glob("other_lib.twice-*.nbi"))
    assert not list((tmp_path / ".cache").rglob("other_lib*"))  # not in robot_nav's folder


def test_numba_is_the_version_this_module_was_checked_with() -> None:
    # the locator relies on numba's cache machinery (checked with 0.59 to 0.68)
    assert tuple(int(part) for part in numba.__version__.split(".")[:2]) >= (0, 59)
