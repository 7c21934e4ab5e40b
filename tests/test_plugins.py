"""Plugins by name: an installed package's planner (the worked example under examples/,
by entry point) and a controller by import string run in ``robot-nav run``, a 2-worker
sweep and a Ray sweep with identical rows; mistakes are one line; ``--set`` is editing
the file; a plugin registered from Python reaches the sweep's workers."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from robot_nav.control import ControllerEntry, PurePursuitController, PurePursuitParams, register_controller
from robot_nav.errors import ScenarioError
from robot_nav.scenario import load_scenario
from robot_nav.sim.result import without_wall_clock
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import write_room_sweep
from tests.timeouts import INSTALL_S, RUN_S

EXAMPLE = REPO_ROOT / "examples" / "pyastar2d_planner"
CONTROLLER_MODULE = """
from dataclasses import dataclass

from robot_nav.control import ControllerEntry, PurePursuitController, PurePursuitParams
from robot_nav.errors import ParameterError


@dataclass(frozen=True)
class CautiousParams:
    top_speed: float = 0.3
    lookahead: float = 0.4

    def __post_init__(self):
        if not self.top_speed > 0:
            raise ParameterError(f"top_speed must be positive, got {self.top_speed}", key="top_speed")


def build(params, costmap):
    pursuit = PurePursuitParams(lookahead_m=params.lookahead, max_speed_mps=params.top_speed)
    return PurePursuitController(pursuit)


ENTRY = ControllerEntry(CautiousParams, build)
"""
BROKEN_MODULE = "raise ImportError('this plugin needs a library that is not installed')\n"


def _rows(folder: Path) -> list[dict]:
    rows = [json.loads(line) for line in (folder / "results.jsonl").read_text().splitlines()]
    return [without_wall_clock(row) for row in sorted(rows, key=lambda row: row["task"])]


def _robot_nav(python: str, args: list[str], env_paths: list[Path], cwd: Path) -> subprocess.CompletedProcess:
    env = None
    if env_paths:  # the modules there, and this checkout's robot_nav
        import os

        env = {**os.environ, "PYTHONPATH": os.pathsep.join([*map(str, env_paths), str(REPO_ROOT)])}
    return subprocess.run(
        [python, "-m", "robot_nav", *args], capture_output=True, text=True, timeout=RUN_S, cwd=cwd, env=env
    )


def _everywhere(python: str, sweep: Path, scenario: Path, cwd: Path, env_paths: list[Path]) -> list:
    """The rows of ``sweep`` on one worker, two workers and Ray, and ``scenario``'s result."""
    runs = []
    for name, options in (
        ("one", ["--workers", "1"]),
        ("two", ["--workers", "2"]),
        ("ray", ["--backend", "ray", "--workers", "2"]),
    ):
        done = _robot_nav(python, ["sweep", str(sweep), "--out", str(cwd / name), *options], env_paths, cwd)
        assert done.returncode == 0, done.stderr[-2000:]
        runs.append(_rows(cwd / name))
    done = _robot_nav(python, ["run", str(scenario), "--out", str(cwd / "run")], env_paths, cwd)
    assert done.returncode == 0, done.stderr[-2000:]
    runs.append(json.loads((cwd / "run" / f"{scenario.stem}.json").read_text()))
    return runs


def _room_task(folder: Path, body: str) -> tuple[Path, Path]:
    sweep = write_room_sweep(folder, body + "tasks: {count: 3, seed: 3, min_distance: 1.5, clearance: 0.3}\n")
    scenario = folder / "task.yaml"
    scenario.write_text(
        f"scene: room.xml\nstart: [-2.2, -1.3, 0.0]\ngoal: [2.2, 1.3]\nlimits: {{time: 30}}\n{body}"
    )
    return sweep, scenario


@pytest.fixture(scope="module")
def plugin_site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with the example plugin package installed into it, built from a copy of
    the example by this environment's pip and setuptools (the test extra's, whatever the
    base interpreter has): only the processes given it on PYTHONPATH see its entry point."""
    folder = tmp_path_factory.mktemp("plugin")
    source = folder / "src"
    shutil.copytree(EXAMPLE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    install = ["install", "--no-deps", "--no-build-isolation", "--no-index", "--target", str(folder / "site")]
    done = subprocess.run(
        [sys.executable, "-m", "pip", *install, str(source)],
        capture_output=True,
        text=True,
        timeout=INSTALL_S,
        cwd=folder,
    )
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    return folder / "site"


@pytest.mark.slow
@pytest.mark.ray
@pytest.mark.wheel
def test_an_entry_point_planner_and_an_import_string_controller_run_in_run_and_every_sweep_backend(
    plugin_site: Path, tmp_path: Path
) -> None:
    # one task file with both plugins: each backend's processes start (and load the kernels)
    # once for the two of them
    (tmp_path / "modules").mkdir()
    (tmp_path / "modules" / "cautious_control.py").write_text(CONTROLLER_MODULE)
    sweep, scenario = _room_task(
        tmp_path,
        "planner: {method: pyastar2d, cost_weight: 2.0}\n"
        "controller: {type: 'cautious_control:ENTRY', top_speed: 0.25}\n",
    )
    one, two, ray, result = _everywhere(
        sys.executable, sweep, scenario, tmp_path, [plugin_site, tmp_path / "modules"]
    )
    assert one == two == ray
    assert all(row["plan"] is not None for row in one)
    assert result["plan"]["method"] == "pyastar2d" and result["outcome"] == "reached"
    lines = (tmp_path / "run" / "task.trajectory.csv").read_text().splitlines()[1:]
    speeds = [line.split(",")[4] for line in lines]
    assert max(float(speed) for speed in speeds) <= 0.25 + 0.01  # the controller's own top speed


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("planner: {method: rrt_star}\n", "key 'planner.method': unknown planner 'rrt_star'; choose one of"),
        (
            "controller: {type: 'no_such_module:ENTRY'}\n",
            "controller plugin 'no_such_module:ENTRY' failed to import",
        ),
        ("controller: {type: 'broken_control:ENTRY'}\n", "ImportError: this plugin needs a library"),
        ("controller: {type: 'cautious_control:ENTRY', speed: 1}\n", "key 'controller.speed': unknown key"),
        (
            "controller: {type: 'cautious_control:ENTRY', top_speed: fast}\n",
            "key 'controller.top_speed': expected a number",
        ),
        (
            "controller: {type: 'cautious_control:ENTRY', top_speed: -1}\n",
            "key 'controller.top_speed': top_speed must",
        ),
        ("controller: {type: 'cautious_control:build'}\n", "is a function, not a ControllerEntry"),
    ],
)
def test_plugin_mistakes_are_one_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, body: str, message: str
) -> None:
    (tmp_path / "cautious_control.py").write_text(CONTROLLER_MODULE)
    (tmp_path / "broken_control.py").write_text(BROKEN_MODULE)
    monkeypatch.syspath_prepend(str(tmp_path))
    _, scenario = _room_task(tmp_path, body)
    with pytest.raises(ScenarioError) as caught:
        load_scenario(scenario)
    text = str(caught.value)
    assert message in text and "\n" not in text and "task.yaml" in text


def test_set_is_editing_the_file(tmp_path: Path) -> None:
    set_folder, edit_folder = tmp_path / "set", tmp_path / "edited"
    set_folder.mkdir(), edit_folder.mkdir()
    given = write_room_sweep(set_folder, "controller: {desired_linear_vel: 0.5}\n")
    edited = write_room_sweep(
        edit_folder, "controller: {type: pure_pursuit, max_speed: 0.7}\nnavigation: {mode: static}\n"
    )
    overrides = ["controller={type: pure_pursuit, max_speed: 0.7}", "navigation.mode=static"]
    by_set = load_sweep(given, overrides)
    assert by_set.episode == load_sweep(edited).episode and by_set.overrides == tuple(overrides)
    with LocalBackend(workers=1) as backend:
        rows = [
            run_sweep(sweep, tmp_path / name, backend).rows
            for name, sweep in (("a", by_set), ("b", load_sweep(edited)))
        ]
    kept = [
        [{k: v for k, v in without_wall_clock(row).items() if k != "config"} for row in run] for run in rows
    ]
    assert kept[0] == kept[1]  # the fingerprints differ: the two files' scenes are in two folders
    assert json.loads((tmp_path / "a" / "summary.json").read_text())["overrides"] == overrides


def test_a_bad_set_is_one_line(tmp_path: Path) -> None:
    path = write_room_sweep(tmp_path)
    for override, message in (
        ("controller", "expected KEY=VALUE"),
        ("tasks.count.x=1", "key 'tasks.count' holds 4, not a mapping"),
        ("controller.desired_linear_vel=[1", "not valid YAML"),
        ("controller.speed=1", "key 'controller.speed': unknown key"),
    ):
        with pytest.raises(ScenarioError, match=message):
            load_sweep(path, [override])


@dataclass(frozen=True)
class _SlowParams:
    max_speed: float = 0.3


def _slow(params: _SlowParams, costmap: object) -> PurePursuitController:
    return PurePursuitController(PurePursuitParams(max_speed_mps=params.max_speed))


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_a_controller_registered_from_python_reaches_the_workers(tmp_path: Path) -> None:
    register_controller("slow_registered", ControllerEntry(_SlowParams, _slow))
    path = write_room_sweep(tmp_path, "controller: {type: slow_registered, max_speed: 0.35}\n")
    sweep = load_sweep(path)
    with LocalBackend(workers=1) as one, LocalBackend(workers=2) as two:
        rows = [
            run_sweep(sweep, tmp_path / name, backend).rows for name, backend in (("one", one), ("two", two))
        ]
    assert [without_wall_clock(r) for r in rows[0]] == [without_wall_clock(r) for r in rows[1]]
