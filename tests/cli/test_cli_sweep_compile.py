"""``robot-nav sweep`` compiles the numba kernels in its own process, under the compile
notice, before its workers start (warming up every sweep's episode settings and the
yardstick planner): on an empty cache the notice shows once and no worker compiles
anything; on a filled cache nothing compiles anywhere and there is no notice."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from robot_nav.cli.console import COMPILE_NOTICE
from robot_nav.planning.registry import PlannerConfig
from robot_nav.settings import EpisodeSettings
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import write_room_sweep
from tests.timeouts import RUN_S

COMPILE_LOG_ENV = "ROBOT_NAV_TEST_COMPILE_LOG"

# imported at start-up by every Python process of the sweep (the CLI, the fork server,
# the workers): logs each compile of a robot_nav kernel with the compiling process's id
SITECUSTOMIZE = f"""
import os

_log = os.environ.get({COMPILE_LOG_ENV!r})
if _log:
    from numba.core import event

    class _Log(event.Listener):
        def on_start(self, ev):
            data = ev.data if isinstance(ev.data, dict) else {{}}
            func = getattr(data.get("dispatcher"), "py_func", None)
            module = getattr(func, "__module__", None) or ""
            if module == "robot_nav" or module.startswith("robot_nav."):
                with open(_log, "a") as log:
                    log.write(f"{{os.getpid()}} {{module}}.{{func.__qualname__}}\\n")

        def on_end(self, ev):
            pass

    event.register("numba:compile", _Log())
"""


def _sweep(folder: Path, cache_dir: Path, log: Path) -> tuple[int, list[str]]:
    """``robot-nav sweep`` of the room sweep in ``folder`` (2 tasks, 2 workers) in a fresh
    process with its numba cache in ``cache_dir``, compiles logged to ``log``: the CLI
    process's id and its output lines (stderr and stdout together)."""
    env = {
        **os.environ,
        "ROBOT_NAV_CACHE_DIR": str(cache_dir),
        COMPILE_LOG_ENV: str(log),
        "PYTHONPATH": os.pathsep.join([str(folder / "site"), str(REPO_ROOT)]),
    }
    command = [sys.executable, "-m", "robot_nav", "sweep", "room.yaml", "--workers", "2", "--out", "out"]
    with subprocess.Popen(
        command, cwd=folder, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    ) as process:
        output, _ = process.communicate(timeout=RUN_S)
    assert process.returncode == 0, output
    return process.pid, output.splitlines()


def _compiles(log: Path) -> list[tuple[int, str]]:
    if not log.exists():
        return []
    return [(int(pid), name) for pid, name in (line.split(" ", 1) for line in log.read_text().splitlines())]


@pytest.mark.slow  # compiles every kernel into an empty cache
def test_a_sweep_compiles_every_kernel_under_the_notice_and_none_in_its_workers(tmp_path: Path) -> None:
    (tmp_path / "site").mkdir()
    (tmp_path / "site" / "sitecustomize.py").write_text(SITECUSTOMIZE)
    write_room_sweep(tmp_path, "tasks: {count: 2, seed: 3, min_distance: 1.5, clearance: 0.3}\n")
    cache = tmp_path / "numba_cache"
    cold_log, warm_log = tmp_path / "cold.log", tmp_path / "warm.log"

    cli_pid, cold = _sweep(tmp_path, cache, cold_log)
    assert cold.count(COMPILE_NOTICE) == 1
    assert cold[0] == COMPILE_NOTICE  # before the first progress line
    assert any(line.startswith("results in out/") for line in cold)
    compiled = _compiles(cold_log)
    names = sorted({name for _, name in compiled})  # module.qualified name
    # the log hears compiles (the cache was empty) of the kernels of every stage an episode runs
    for module in (
        "robot_nav.planning.kernels",  # the search
        "robot_nav.planning.postprocess",  # node optimisation
        "robot_nav.planning.smoothing_checks",  # smoothing
        "robot_nav.control.collision",  # the controller
        "robot_nav.costmap.layers",  # the live costmap's marking
        "robot_nav.costmap.inflation",
    ):
        assert any(name.startswith(f"{module}.") for name in names), names
    assert {pid for pid, _ in compiled} == {cli_pid}, "a worker compiled a kernel"

    _, warm = _sweep(tmp_path, cache, warm_log)  # the same cache, now filled
    assert COMPILE_NOTICE not in warm
    assert _compiles(warm_log) == []  # neither the CLI nor a worker compiled anything


def test_sweep_warms_up_its_episode_settings_and_the_yardstick_after_checking_options(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from robot_nav.cli import main
    from robot_nav.sim import warmup
    from robot_nav.sweep.spec import load_sweep
    from robot_nav.sweep.worker import YARDSTICK_PLANNER

    calls: list[tuple[list[EpisodeSettings], list[PlannerConfig]]] = []
    monkeypatch.setattr(
        warmup, "warm_up_kernels", lambda episodes, planners: calls.append((episodes, planners))
    )
    path = write_room_sweep(tmp_path, "tasks: {count: 1, seed: 3, min_distance: 1.5}\n")
    assert main(["sweep", str(path), "--workers", "0", "--out", str(tmp_path / "bad")]) == 2
    assert calls == []  # a bad option fails before the warm-up
    assert main(["sweep", str(path), "--workers", "1", "--out", str(tmp_path / "out")]) == 0
    assert calls == [([load_sweep(path).episode], [YARDSTICK_PLANNER])]
