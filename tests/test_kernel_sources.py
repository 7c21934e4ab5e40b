"""A cached kernel of robot_nav's is stale once a file it takes code from changes: its own
file, and the files of the robot_nav kernels and named inputs it uses (numba's own
locators stamp a kernel with its own file only)."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

from robot_nav.kernel_cache import RobotNavCacheLocator, kernel_source_files
from robot_nav.planning import kernels, open_list, search_chain, search_inputs
from robot_nav.planning.search import search_kernel
from robot_nav.planning.workspace import pad_mask
from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S


def _names(files: tuple[str, ...]) -> set[str]:
    return {Path(path).name for path in files}


def test_the_search_takes_code_from_its_open_lists_chains_and_inputs() -> None:
    search = search_kernel(kernels.HEURISTIC_OCTILE, False).py_func
    files = kernel_source_files(search)
    assert {"open_list.py", "search_chain.py", "search_inputs.py"} <= _names(files)
    assert kernels.__file__ not in files  # its own file is numba's own stamp
    assert list(files) == sorted(files)


def test_a_kernel_without_other_files_keeps_numba_s_own_stamp(tmp_path: Path) -> None:
    assert kernel_source_files(pad_mask.py_func) == ()
    path = pad_mask.py_func.__code__.co_filename
    locator = RobotNavCacheLocator(pad_mask.py_func, path, tmp_path)
    assert locator.get_source_stamp() == hashlib.sha256(Path(path).read_bytes()).digest()  # numba's


def test_the_stamp_holds_a_hash_of_every_file_the_kernel_takes_code_from(tmp_path: Path) -> None:
    search = search_kernel(kernels.HEURISTIC_ZERO, True).py_func
    locator = RobotNavCacheLocator(search, search.__code__.co_filename, tmp_path)
    own, others = locator.get_source_stamp()
    assert own == hashlib.sha256(Path(kernels.__file__).read_bytes()).digest()
    digests = dict(others)
    for module in (open_list, search_chain, search_inputs):
        path = Path(module.__file__)
        assert digests[f"planning/{path.name}"] == hashlib.sha256(path.read_bytes()).digest()


# set up first, then import every kernel module: each kernel is stamped while its module
# is still being executed (its own later names missing), and must be stamped as it is
# once the module is whole (as in a process that imported it before setting up)
STAMP_PROBE = """
import importlib
import pathlib
import sys

from robot_nav.runtime import set_up

set_up()
from numba.core.dispatcher import Dispatcher

from robot_nav.kernel_cache import RobotNavCacheLocator

package = pathlib.Path(sys.argv[1])
stamped, differ = 0, []
for path in sorted(package.rglob("*.py")):
    if "cache=True" not in path.read_text() or path.name in ("kernel_cache.py", "runtime.py"):
        continue
    module = importlib.import_module(".".join(path.relative_to(package.parent).with_suffix("").parts))
    for value in list(vars(module).values()):
        if isinstance(value, Dispatcher) and isinstance(value._cache._impl.locator, RobotNavCacheLocator):
            stamped += 1
            if value._cache._cache_file._source_stamp != value._cache._impl.locator.get_source_stamp():
                differ.append(value.py_func.__qualname__)
print(stamped, differ)
"""


def test_a_kernel_s_stamp_does_not_depend_on_when_its_module_was_imported(tmp_path: Path) -> None:
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(REPO_ROOT), os.environ.get("PYTHONPATH", "")]),
        "ROBOT_NAV_CACHE_DIR": str(tmp_path),
    }
    command = [sys.executable, "-c", STAMP_PROBE, str(REPO_ROOT / "robot_nav")]
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=RUN_S)
    assert done.returncode == 0, done.stderr
    stamped, differ = done.stdout.split(" ", 1)
    assert int(stamped) > 30 and differ.strip() == "[]"
