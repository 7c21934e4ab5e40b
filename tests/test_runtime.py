"""Importing robot_nav changes no global state; :func:`robot_nav.runtime.set_up` is the
one explicit, idempotent set-up (robot_nav's kernel cache locator, the compile-time
listener), and it moves the cache of kernels imported before it to robot_nav's folder."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S

_IMPORT_EVERYTHING = r"""
import importlib, importlib.util, json, os, pkgutil, sys
import mujoco
from numba.core import caching, event
from numba.core.dispatcher import Dispatcher

impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl

def numba_state():
    # (a defaultdict: an event broadcast with no listener leaves an empty list behind)
    registered = event._registered.items()
    listeners = {str(kind): [id(item) for item in items] for kind, items in registered if items}
    return [cls.__qualname__ for cls in impl._locator_classes], listeners

if importlib.util.find_spec("gymnasium") is not None:
    import gymnasium  # its own import sets PYGAME_HIDE_SUPPORT_PROMPT: not robot_nav's doing
before_numba, before_environ = numba_state(), dict(os.environ)
before_warning = mujoco.get_mju_user_warning()
import robot_nav
skip = {"robot_nav.__main__"}  # running it is the CLI
if importlib.util.find_spec("gymnasium") is None:
    skip |= {"robot_nav.gym"}
names = [robot_nav.__name__]
for info in pkgutil.walk_packages(robot_nav.__path__, "robot_nav."):
    if not any(info.name == s or info.name.startswith(s + ".") for s in skip):
        importlib.import_module(info.name)
        names.append(info.name)
kernels = [
    value for name in names for value in vars(sys.modules[name]).values()
    if isinstance(value, Dispatcher) and value.py_func.__module__.startswith("robot_nav")
]
report = {
    "modules": len(names),
    "kernels": len(kernels),
    "compiled_at_import": sorted(k.py_func.__qualname__ for k in kernels if k.overloads),
    "numba_unchanged": numba_state() == before_numba,
    "environ_unchanged": dict(os.environ) == before_environ,
    "mujoco_warning_unchanged": mujoco.get_mju_user_warning() is before_warning,
}

from robot_nav import runtime
from robot_nav.kernel_cache import RobotNavCacheLocator, kernel_cache_dir
report["state_before"] = runtime.state().is_set_up
runtime.set_up()
once = numba_state()
runtime.set_up()
locators, listeners = numba_state()
report["idempotent"] = (locators, listeners) == once
report["locators"] = locators
report["new_listeners"] = {
    kind: len(items) - len(before_numba[1].get(kind, [])) for kind, items in listeners.items()
}
report["state_after"] = runtime.state().is_set_up
folder = kernel_cache_dir()
report["outside_folder"] = sorted(
    k.py_func.__qualname__ for k in kernels
    if not os.path.realpath(k._cache.cache_path).startswith(os.path.realpath(folder))
)
report["environ_unchanged_after"] = dict(os.environ) == before_environ
print(json.dumps(report))
"""


def test_importing_every_module_changes_no_global_state_and_set_up_is_idempotent(tmp_path: Path) -> None:
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "PYTHONPATH": str(REPO_ROOT)}
    env["ROBOT_NAV_CACHE_DIR"] = str(tmp_path / "kernels")
    done = subprocess.run(
        [sys.executable, "-c", _IMPORT_EVERYTHING],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=RUN_S,
    )
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout.splitlines()[-1])
    assert report["modules"] > 100 and report["kernels"] > 30, report
    # importing: numba's cache locators and event listeners, the environment and
    # MuJoCo's warning handler are as they were, and no kernel was compiled or loaded
    assert report["numba_unchanged"] and report["environ_unchanged"], report
    assert report["mujoco_warning_unchanged"] and report["compiled_at_import"] == [], report
    assert report["state_before"] is False and report["state_after"] is True
    # set_up: robot_nav's locator first, one listener, a second call changes nothing
    assert report["idempotent"] and report["locators"][0] == "RobotNavCacheLocator", report
    assert report["locators"].count("RobotNavCacheLocator") == 1
    assert report["new_listeners"].get("numba:compiler_lock") == 1, report
    assert sum(report["new_listeners"].values()) == 1, report
    # the kernels imported before set_up are cached in robot_nav's folder now
    assert report["outside_folder"] == [], report
    assert report["environ_unchanged_after"]
