"""The CLI says when it compiles the numba kernels: on a first run with an empty cache,
never when they load from the cache."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robot_nav.cli.console import COMPILE_NOTICE
from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S


def _plan(map_path: Path, cache_dir: Path) -> list[str]:
    """``robot-nav plan`` in a fresh process with its numba cache in ``cache_dir``: its
    output (stderr and stdout together, in order) as lines."""
    env = {**os.environ, "ROBOT_NAV_CACHE_DIR": str(cache_dir), "PYTHONPATH": str(REPO_ROOT)}
    points = ["--start", "0", "0", "--goal", "5", "3"]
    command = [sys.executable, "-m", "robot_nav", "plan", str(map_path), *points]
    output = subprocess.PIPE
    done = subprocess.run(
        command, env=env, cwd=REPO_ROOT, stdout=output, stderr=subprocess.STDOUT, text=True, timeout=RUN_S
    )
    assert done.returncode == 0, done.stdout
    return done.stdout.splitlines()


@pytest.mark.slow  # compiles every kernel into an empty cache
def test_plan_announces_the_compile_on_an_empty_cache_only(tmp_path: Path) -> None:
    map_path = tmp_path / "room.npy"
    room = np.zeros((4, 6), dtype=np.int8)
    room[1:3, 2] = 1
    np.save(map_path, room)
    cold = _plan(map_path, tmp_path / "numba_cache")
    assert cold.count(COMPILE_NOTICE) == 1
    assert cold[0] == COMPILE_NOTICE  # said before the compile, so before any result
    assert any(line.startswith("improved_astar: ") for line in cold)
    warm = _plan(map_path, tmp_path / "numba_cache")  # the same cache, now filled
    assert COMPILE_NOTICE not in warm
    assert warm[1:] == cold[2:]  # nothing else changed (the first line has the planning time)


def test_every_search_kernel_variant_has_a_name_of_its_own() -> None:
    # numba names a compiled function's symbols after its qualified name and a counter
    # that starts afresh in each process: variants compiled in different processes, then
    # loaded from the cache into one, must not share a name
    from robot_nav.planning import kernels

    names = {
        kernels.build_search_kernel(kind, bidirectional).py_func.__qualname__
        for kind in kernels.HEURISTIC_CODES
        for bidirectional in (False, True)
    }
    assert len(names) == 2 * len(kernels.HEURISTIC_CODES)
