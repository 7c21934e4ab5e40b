"""Safe navigation in a known world: the costmap is built with the world, followed paths
keep off lethal and inscribed cells with the clearance they report, and the regulated
pure pursuit stops before a known obstacle that a bad path leads into."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from robot_nav.control import ControllerConfig, PurePursuitParams
from robot_nav.costmap import INSCRIBED
from robot_nav.geometry import Pose2D
from robot_nav.planning.metrics import path_metrics, sample_polyline
from robot_nav.settings import EpisodeSettings, Scenario, WorldSettings
from robot_nav.sim.episode import run_episode
from robot_nav.sim.first_plan import EpisodePlan, plan_episode
from robot_nav.sim.world import build_world
from robot_nav.sweep.sampling import TaskSampler
from robot_nav.sweep.settings import TaskParams
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import walled_room

CORRIDOR = walled_room(
    "corridor", 3.0, 1.0, '<geom name="block" type="box" size="0.2 0.3 0.3" pos="1.0 0 0.3"/>'
)


def test_followed_paths_keep_off_inscribed_cells_and_report_their_clearance() -> None:
    world = build_world(WorldSettings((REPO_ROOT / "assets" / "scenes" / "apartment.xml").resolve()))
    tasks = TaskSampler(world.grid, TaskParams(count=12, seed=11, min_distance_m=3.0)).tasks()
    # what a run reports of its plan is the first plan's: a second of driving reports it
    settings = EpisodeSettings(time_limit_s=1.0)
    for task in tasks:
        scenario = Scenario(f"t{task.index}", None, world.settings, task.start, task.goal_xy_m, settings)
        episode = plan_episode(world, scenario)
        assert episode.route is not None
        samples = sample_polyline(episode.path_m, world.grid.spec.resolution_m / 2.0)
        assert np.all(world.costmap.costs_at_world(samples) < INSCRIBED)
        rows, cols = np.array([world.grid.spec.world_to_cell(x, y) for x, y in samples]).T
        assert np.all(world.grid.traversable[rows, cols])
        result = run_episode(episode)
        claimed = result.plan.path_min_clearance_m
        assert claimed == pytest.approx(path_metrics(world.grid, episode.path_m).min_clearance_m)
        assert claimed > world.grid.radius_m  # every cell it crosses is free of the inflation
        # smoothing never brought the path closer to an obstacle than the node-optimised plan
        assert claimed >= episode.route.path_metrics.min_clearance_m - 1e-9


def _into_the_block(tmp_path: Path, controller: ControllerConfig) -> EpisodePlan:
    (tmp_path / "corridor.xml").write_text(CORRIDOR)
    world = build_world(WorldSettings((tmp_path / "corridor.xml").resolve()))
    settings = EpisodeSettings(controller=controller, time_limit_s=15.0)
    scenario = Scenario("bad_path", None, world.settings, Pose2D(-1.5, 0.0, 0.0), (2.5, 0.0), settings)
    episode = plan_episode(world, scenario)
    # a path straight through the block, as a wrong plan (or a map error) would give
    return replace(episode, path_m=np.array([[-1.5, 0.0], [2.5, 0.0]]))


def test_regulated_pure_pursuit_stops_before_a_known_obstacle(tmp_path: Path) -> None:
    stopped = run_episode(_into_the_block(tmp_path, ControllerConfig()))
    assert stopped.outcome == "timeout" and not stopped.collisions
    assert stopped.controller_stops and stopped.controller_stops[0].reason == "collision ahead"
    block_face_x = 1.0 - 0.2
    assert stopped.final_pose.x_m < block_face_x - stopped.footprint_radius_m
    blind = run_episode(
        _into_the_block(tmp_path, ControllerConfig("pure_pursuit", PurePursuitParams(max_speed_mps=0.5)))
    )
    assert blind.outcome == "collision" and blind.collisions[0].other_geom == "block"
