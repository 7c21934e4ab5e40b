"""The kernel warm-up: after it nothing an episode uses is left to compile; its room turns
a corner and hides a crate the lidar must find; one episode per distinct settings, one
plan per planner, and no temporary files left behind."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import pytest

from robot_nav.control.registry import ControllerConfig
from robot_nav.errors import NoPathFound
from robot_nav.navigation.params import NavigationParams
from robot_nav.planning.registry import PlannerConfig
from robot_nav.settings import EpisodeSettings, WorldSettings
from robot_nav.sim import warmup
from robot_nav.sim.episode import run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.world import World, build_world
from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S

# warm up for a bundled scenario and a bundled clutter sweep (what robot-nav sweep does
# before its workers start), then run that scenario and one task of that sweep as a
# worker runs it, listening for compiles all along
COLD_SCRIPT = """
import json
import sys

from robot_nav.planning.kernels import compile_listener
from robot_nav.scenario import load_scenario
from robot_nav.sim.runner import run_scenario
from robot_nav.sim.warmup import warm_up_kernels
from robot_nav.sweep.worlds import sample_tasks
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worker import YARDSTICK_PLANNER, TaskRequest, TaskRunner

scenario = load_scenario(sys.argv[1])
sweep = load_sweep(sys.argv[2]).with_tasks(count=1)
warmed, late = [], []
with compile_listener(warmed.append):
    warm_up_kernels([scenario.episode, sweep.episode], [YARDSTICK_PLANNER])
with compile_listener(late.append):
    result = run_scenario(scenario)
    runner = TaskRunner()
    row = runner.run(TaskRequest(sweep, sample_tasks(sweep, runner.world(sweep.world))[0]))
reasons = [plan.reason for plan in result.navigation.plans]
print(json.dumps({"warmed": warmed, "late": late, "outcome": result.outcome, "reasons": reasons,
                  "row_outcome": row["outcome"], "shortest_m": row["shortest_path_m"]}))
"""


@pytest.mark.slow  # compiles every kernel into an empty cache
def test_after_the_warm_up_a_bundled_episode_and_sweep_task_compile_nothing(tmp_path: Path) -> None:
    env = {**os.environ, "ROBOT_NAV_CACHE_DIR": str(tmp_path / "numba_cache"), "PYTHONPATH": str(REPO_ROOT)}
    scenario = REPO_ROOT / "scenarios" / "apartment_hidden_box.yaml"
    sweep = REPO_ROOT / "scenarios" / "sweeps" / "apartment_clutter.yaml"
    command = [sys.executable, "-c", COLD_SCRIPT, str(scenario), str(sweep)]
    done = subprocess.run(command, env=env, cwd=tmp_path, capture_output=True, text=True, timeout=RUN_S)
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout.splitlines()[-1])
    assert report["warmed"], "the cache was empty: the warm-up compiled the kernels"
    assert report["late"] == []  # nothing was left to compile
    # the episode sensed and replanned, the task ran with its yardstick
    assert report["outcome"] == "reached" and "blocked" in report["reasons"]
    assert report["row_outcome"] == "reached" and report["shortest_m"] is not None


@pytest.fixture(scope="module")
def room(tmp_path_factory: pytest.TempPathFactory) -> World:
    """The warm-up room's world, as :func:`warmup.warm_up_kernels` builds it."""
    scene = tmp_path_factory.mktemp("warm_up") / "warm_up_room.xml"
    scene.write_text(warmup.WARM_UP_ROOM_XML)
    return build_world(WorldSettings(scene=scene))


def test_the_room_turns_a_corner_and_the_lidar_finds_the_crate(room: World) -> None:
    [scenario] = warmup.warm_up_scenarios(room, [EpisodeSettings()])
    episode = plan_episode(room, scenario)
    result = run_episode(episode)
    assert episode.world.known_grid is not episode.world.grid  # the crate is off the map
    result = run_episode(plan_episode(room, scenario))
    assert result.outcome == "reached" and not result.collisions
    assert result.trajectory[:, 2].max() > 0.2, "round the end of the dividing wall"
    assert result.plan is not None and result.plan.smoothed_turns >= 2
    reasons = [plan.reason for plan in result.navigation.plans]
    assert reasons[0] == "initial" and "blocked" in reasons  # the crate was marked on the route
    assert result.scans
    assert result.sim_time_s <= warmup.WARM_UP_TIME_LIMIT_S


def test_one_episode_per_distinct_settings_with_the_time_limit_cut(room: World) -> None:
    default = EpisodeSettings()
    longer = replace(default, time_limit_s=600.0)  # the same warm-up episode once cut
    static = replace(default, navigation=NavigationParams(mode="static"), time_limit_s=5.0)
    pursuit = replace(default, controller=ControllerConfig("pure_pursuit"))
    scenarios = warmup.warm_up_scenarios(room, [default, longer, static, default, pursuit])
    cut = replace(default, time_limit_s=warmup.WARM_UP_TIME_LIMIT_S)
    assert [scenario.episode for scenario in scenarios] == [
        cut,
        static,
        replace(pursuit, time_limit_s=warmup.WARM_UP_TIME_LIMIT_S),
    ]
    for scenario in scenarios:
        assert scenario.start == warmup.WARM_UP_START and scenario.goal_xy_m == warmup.WARM_UP_GOAL_XY_M


class _NoPath:
    def plan(self, grid, start, goal):  # type: ignore[no-untyped-def]
        raise NoPathFound("blocked", 0)


def test_each_planner_plans_once_and_no_path_is_no_error(monkeypatch: pytest.MonkeyPatch) -> None:
    made: list[PlannerConfig] = []

    def make(config: PlannerConfig) -> _NoPath:
        made.append(config)
        return _NoPath()

    monkeypatch.setattr(warmup, "make_planner", make)
    astar, dijkstra = PlannerConfig.of("astar", heuristic="octile"), PlannerConfig.of("dijkstra")
    warmup.warm_up_kernels([], [astar, dijkstra, astar])
    assert made == [astar, dijkstra]


def test_the_room_is_written_to_a_temporary_folder_and_removed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    warmup.warm_up_kernels([])  # the room is still written, its map planned on
    assert list(tmp_path.iterdir()) == []
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "missing"))
    with pytest.raises(OSError):  # it was that folder the room went to
        warmup.warm_up_kernels([])


def test_a_controller_faster_than_the_builtin_robot_is_warmed_up_within_its_speed(room: World) -> None:
    """A sweep's own robot may drive faster than the warm-up room's built-in one: the
    warm-up cuts the top speed to the built-in robot's rather than refuse the settings,
    and changes nothing else."""
    from robot_nav.control import RegulatedPurePursuitParams

    fast = EpisodeSettings(
        controller=ControllerConfig(params=RegulatedPurePursuitParams(desired_linear_vel_mps=1.4))
    )
    [scenario] = warmup.warm_up_scenarios(room, [fast])
    limit_mps = room.robot.max_speed_mps
    assert limit_mps is not None and limit_mps < 1.4
    params = scenario.episode.controller.params
    assert params.desired_linear_vel_mps == pytest.approx(limit_mps)
    assert replace(params, desired_linear_vel_mps=1.4) == fast.controller.params  # nothing else cut
    result = run_episode(plan_episode(room, scenario))
    assert result.outcome == "reached"
    assert result.trajectory[:, 4].max() <= limit_mps + 0.01  # v_mps: never faster than the wheels
