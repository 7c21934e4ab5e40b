"""Wall-clock fields: each is named for what it is (``..._wall_time_s``), listed once
(``WALL_CLOCK_FIELDS``), dropped exactly by ``without_wall_clock``, and measures its own
work: loading numba kernels is left out (a first plan in a fresh process is timed as
what it is, not as the kernel loading that came with it)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from robot_nav.scenario import load_scenario
from robot_nav.sim.result import WALL_CLOCK_FIELDS, without_wall_clock
from robot_nav.sim.runner import run_scenario
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worker import TaskRequest, TaskRunner
from robot_nav.sweep.worlds import sample_tasks
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import write_room_sweep
from tests.timeouts import RUN_S


def _leaves(value: Any, prefix: str = "") -> dict[str, list[Any]]:
    """Every leaf of a JSON value by dotted path (``[]`` for any item of a list): the
    values found there."""
    found: dict[str, list[Any]] = {}
    if isinstance(value, dict):
        for key, item in value.items():
            for path, values in _leaves(item, f"{prefix}{key}" if not prefix else f"{prefix}.{key}").items():
                found.setdefault(path, []).extend(values)
    elif isinstance(value, list) and value and all(isinstance(item, dict) for item in value):
        for item in value:
            for path, values in _leaves(item, f"{prefix}[]").items():
                found.setdefault(path, []).extend(values)
    else:
        found[prefix] = [value]
    return found


def _check_wall_clock_fields(first: dict[str, Any], second: dict[str, Any]) -> set[str]:
    """Two runs of the same task differ in wall-clock fields only, and those are exactly
    what ``without_wall_clock`` drops. Returns the wall-clock fields present."""
    leaves, again = _leaves(first), _leaves(second)
    assert leaves.keys() == again.keys()
    differing = {path for path in leaves if leaves[path] != again[path]}
    present = {path.replace(".[]", "[]") for path in leaves} & set(WALL_CLOCK_FIELDS)
    assert {path.replace(".[]", "[]") for path in differing} <= set(WALL_CLOCK_FIELDS), differing
    kept = {path.replace(".[]", "[]") for path in _leaves(without_wall_clock(first))}
    assert {path.replace(".[]", "[]") for path in leaves} - kept == present
    assert without_wall_clock(first) == without_wall_clock(second)
    return present


def test_every_wall_clock_field_is_named_so_and_listed_once() -> None:
    assert len(set(WALL_CLOCK_FIELDS)) == len(WALL_CLOCK_FIELDS)
    for field in WALL_CLOCK_FIELDS:
        assert field.split(".")[-1].endswith("wall_time_s"), field


def test_a_scenario_run_twice_differs_only_in_the_wall_clock_fields(bundled_run) -> None:
    scenario = load_scenario(REPO_ROOT / "scenarios" / "apartment_hidden_box.yaml")  # it replans
    first, second = bundled_run("apartment_hidden_box").to_dict(), run_scenario(scenario).to_dict()
    assert len(first["navigation"]["plans"]) > 1
    assert _check_wall_clock_fields(first, second) == set(WALL_CLOCK_FIELDS)
    # no other field looks like wall time
    names = {path.replace(".[]", "[]") for path in _leaves(first)}
    assert {name for name in names if "wall" in name} == set(WALL_CLOCK_FIELDS)


def test_a_sweep_task_run_twice_differs_only_in_the_wall_clock_fields(tmp_path: Path) -> None:
    sweep = load_sweep(write_room_sweep(tmp_path)).with_tasks(count=1)
    rows = []
    for _ in range(2):
        runner = TaskRunner()
        task = sample_tasks(sweep, runner.world(sweep.world))[0]
        rows.append(runner.run(TaskRequest(sweep, task)).to_dict())
    present = _check_wall_clock_fields(*rows)
    assert present == {"wall_time_s", "plan.search_wall_time_s", "navigation.plans[].planning_wall_time_s"}
    names = {path.replace(".[]", "[]") for path in _leaves(rows[0])}
    assert {name for name in names if "wall" in name} == present


_FIRST_PLAN = """
import json, sys
from robot_nav.kernel_clock import kernel_load_s
from robot_nav.scenario import load_scenario
from robot_nav.sim.runner import run_scenario

scenario = load_scenario(sys.argv[1], ["planner={method: dijkstra}", "grid.resolution=0.025"])
result = run_scenario(scenario).to_dict()
print(json.dumps({"search_s": result["plan"]["search_wall_time_s"],
                  "first_plan_s": result["navigation"]["plans"][0]["planning_wall_time_s"],
                  "kernel_load_s": kernel_load_s()}))
"""


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_the_first_plan_in_a_fresh_process_is_timed_without_the_kernel_loading() -> None:
    # the process's first plan loads (or compiles) the search, node optimisation and
    # smoothing kernels; its planning time is of the order of its own search (Dijkstra
    # over the office on 2.5 cm cells), not of the loading, which took longer
    scenario = REPO_ROOT / "scenarios" / "office_west_to_meeting.yaml"
    done = subprocess.run(
        [sys.executable, "-c", _FIRST_PLAN, str(scenario)],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=RUN_S,
    )
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout.splitlines()[-1])
    assert report["first_plan_s"] >= report["search_s"] > 0.0
    assert report["first_plan_s"] < 10.0 * report["search_s"], report
    assert report["kernel_load_s"] > 2.0 * report["first_plan_s"], report  # loading took place
