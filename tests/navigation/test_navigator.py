"""The navigator in episodes: replanning round a box the map lacks, the recovery sequence
and its bound, no_path without a collision, static mode as before, determinism."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.costmap.layers import LiveCostmap, ObstacleLayerParams
from robot_nav.errors import ScenarioError, SceneError
from robot_nav.geometry import Pose2D
from robot_nav.grid.occupancy import CellClass
from robot_nav.navigation.navigator import nearest_free_cell
from robot_nav.navigation.recovery import BEHAVIOURS, ClearAround
from robot_nav.scenario import load_scenario
from robot_nav.sim.result import without_wall_clock
from robot_nav.sim.runner import run_scenario
from tests.conftest import grid_from_rows
from tests.sweep.scenes import walled_room

# a 6 m x 4 m room split by a wall at x = 0 with two 0.9 m gaps, at y 0.75-1.65 and -1.65 to -0.75
DIVIDER = """
    <geom name="divider_north" type="box" size="0.05 0.175 0.3" pos="0 1.825 0.3"/>
    <geom name="divider_middle" type="box" size="0.05 0.75 0.3" pos="0 0 0.3"/>
    <geom name="divider_south" type="box" size="0.05 0.175 0.3" pos="0 -1.825 0.3"/>
"""
NORTH_BOX = '<geom name="box_north" type="box" size="0.2 0.5 0.3" pos="0 1.2 0.3" group="3"/>'
SOUTH_BOX = '<geom name="box_south" type="box" size="0.2 0.5 0.3" pos="0 -1.2 0.3" group="3"/>'


def _scenario(folder: Path, boxes: str = "", extra: str = "", name: str = "gaps"):
    (folder / f"{name}.xml").write_text(walled_room("two_gaps", 3.0, 2.0, DIVIDER + boxes))
    path = folder / f"{name}.yaml"
    path.write_text(
        f"scene: {name}.xml\nstart: [-2.0, 1.2, 0.0]\ngoal: [2.0, 1.2]\nlimits: {{time: 60}}\n{extra}"
    )
    return load_scenario(path)


def test_replans_round_a_box_the_map_lacks(tmp_path: Path) -> None:
    result = run_scenario(_scenario(tmp_path, NORTH_BOX))
    assert result.outcome == "reached" and not result.collisions
    reasons = [plan.reason for plan in result.navigation.plans]
    assert reasons[0] == "initial" and "blocked" in reasons
    assert all(plan.found for plan in result.navigation.plans)
    # the robot went through the southern gap
    assert result.trajectory[:, 2].min() < -0.7
    assert len(result.scans) == pytest.approx(result.sim_time_s * 10, abs=2)
    static = run_scenario(_scenario(tmp_path, NORTH_BOX, "navigation: {mode: static}\n"))
    assert static.outcome == "collision" and static.collisions[0].other_geom == "box_north"


def test_replans_when_a_box_comes_into_range_on_the_path(tmp_path: Path) -> None:
    # marked only within 1 m: the box appears on the costmap while the robot drives
    extra = "costmap: {obstacle_max_range: 1.0, raytrace_max_range: 1.0}\n"
    result = run_scenario(_scenario(tmp_path, NORTH_BOX, extra))
    assert result.outcome == "reached" and not result.collisions
    blocked = [plan for plan in result.navigation.plans if plan.reason == "blocked"]
    assert blocked and blocked[0].found
    first_s = blocked[0].time_s
    assert first_s > 1.0, "the box is out of range at the start"
    row = int(np.searchsorted(result.trajectory[:, 0], first_s))
    moved_m = np.hypot(*(result.trajectory[row, 1:3] - result.trajectory[0, 1:3]))
    assert moved_m > 0.5, "the robot was on its way along the first plan"
    assert result.trajectory[:, 2].min() < -0.7, "and then took the southern gap"


def test_clearing_recovery_without_a_scanner_ends_at_once() -> None:
    grid = grid_from_rows(["....", "...."], resolution_m=1.0)
    live = LiveCostmap(grid, inflation_costmap(grid, InflationParams(0.0, 0.0, 1.0)), ObstacleLayerParams())
    pose = Pose2D(1.5, 0.5, 0.0)
    assert ClearAround(live, pose, 1.0, scans_taken=3, scanning=False).command(0.0, pose, 3) is None
    waiting = ClearAround(live, pose, 1.0, scans_taken=3, scanning=True)
    assert waiting.command(0.0, pose, 3) is not None and waiting.command(0.1, pose, 4) is None


def test_no_other_route_ends_no_path_after_the_recoveries(tmp_path: Path) -> None:
    extra = "navigation: {max_recoveries: 5, wait_duration: 1.0}\n"
    result = run_scenario(_scenario(tmp_path, NORTH_BOX + SOUTH_BOX, extra))
    assert result.outcome == "no_path" and not result.collisions
    behaviours = [recovery.behaviour for recovery in result.navigation.recoveries]
    assert behaviours == [BEHAVIOURS[i % 4] for i in range(5)]
    assert "after 5 recoveries" in result.navigation.end_reason
    assert result.sim_time_s < 60.0
    assert not result.navigation.plans[-1].found
    saved = result.to_dict()["navigation"]
    assert saved["recovery_count"] == 5 and saved["replans"] == len(result.navigation.plans) - 1


def test_no_recoveries_allowed_ends_at_the_first_failed_replan(tmp_path: Path) -> None:
    extra = "navigation: {max_recoveries: 0}\n"
    result = run_scenario(_scenario(tmp_path, NORTH_BOX + SOUTH_BOX, extra))
    assert result.outcome == "no_path" and not result.navigation.recoveries
    failed = [plan for plan in result.navigation.plans if not plan.found]
    assert len(failed) == 1 and result.sim_time_s == pytest.approx(failed[0].time_s, abs=0.06)


def test_static_mode_follows_one_plan_and_replanning_adds_nothing_in_a_mapped_world(tmp_path: Path) -> None:
    static = run_scenario(_scenario(tmp_path, extra="navigation: {mode: static}\n"))
    replanning = run_scenario(_scenario(tmp_path))
    assert static.outcome == replanning.outcome == "reached"
    assert len(static.navigation.plans) == 1 and not static.scans and static.navigation.mode == "static"
    assert replanning.navigation.mode == "replanning" and len(replanning.scans) > 10
    # nothing unmapped: no cell is ever marked, so the one plan is followed the same way
    assert len(replanning.navigation.plans) == 1
    np.testing.assert_array_equal(static.trajectory, replanning.trajectory)


def test_noisy_runs_repeat_exactly(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, NORTH_BOX, "sensors: {lidar: {noise_std: 0.03, seed: 7}}\n")
    first, second = run_scenario(scenario), run_scenario(scenario)
    assert without_wall_clock(first.to_dict()) == without_wall_clock(second.to_dict())
    for one, other in zip(first.scans, second.scans, strict=True):
        np.testing.assert_array_equal(one.ranges_m, other.ranges_m)
    reseeded = run_scenario(_scenario(tmp_path, NORTH_BOX, "sensors: {lidar: {noise_std: 0.03, seed: 8}}\n"))
    assert not np.array_equal(reseeded.scans[0].ranges_m, first.scans[0].ranges_m)


def test_scans_are_written_beside_the_result(tmp_path: Path) -> None:
    result = run_scenario(_scenario(tmp_path, NORTH_BOX))
    result.write(tmp_path / "out")
    saved = np.load(tmp_path / "out" / "gaps.scans.npz")
    assert saved["ranges_m"].shape == (len(result.scans), 360)
    np.testing.assert_array_equal(saved["time_s"], [scan.time_s for scan in result.scans])


def test_a_robot_without_the_lidar_site_is_one_clear_error(tmp_path: Path) -> None:
    with pytest.raises(
        SceneError,
        match=r"key 'sensors\.lidar\.site': the robot has no site named 'no_such_site' "
        r"\(its sites: base_centre, lidar\); set it to one of them",
    ):
        run_scenario(_scenario(tmp_path, extra="sensors: {lidar: {site: no_such_site}}\n"))
    switched_off = run_scenario(_scenario(tmp_path, extra="sensors: {lidar: {enabled: false}}\n"))
    assert switched_off.outcome == "reached" and not switched_off.scans


def test_nearest_free_cell() -> None:
    grid = grid_from_rows(["#....", "#....", "#...."], resolution_m=1.0, radius_m=1.0)
    assert grid.classes[1, 1] == CellClass.INFLATED
    assert nearest_free_cell(grid, 1.4, 1.5, 2.0) == (1, 2)
    assert nearest_free_cell(grid, 3.5, 1.5, 2.0) == (1, 3)
    assert nearest_free_cell(grid, 0.5, 0.5, 0.5) is None


@pytest.mark.parametrize(
    ("body", "key"),
    [
        ("navigation: {mode: blind}\n", "navigation.mode"),
        ("navigation: {replan_rate: 0}\n", "navigation"),
        ("navigation: {max_recoveries: 1.5}\n", "navigation.max_recoveries"),
        ("navigation: {spin: 1}\n", "navigation.spin"),
        ("sensors: {lidar: {rays: 0}}\n", "sensors.lidar.rays"),
        ("sensors: {lidar: {fov: 9}}\n", "sensors.lidar"),
        ("sensors: {camera: {}}\n", "sensors.camera"),
        ("costmap: {obstacle_max_range: -1}\n", "costmap"),
    ],
)
def test_bad_navigation_and_sensor_keys_name_the_key(tmp_path: Path, body: str, key: str) -> None:
    with pytest.raises(ScenarioError, match=f"key '{key}"):
        _scenario(tmp_path, extra=body)


def test_defaults_replan_with_a_lidar(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path)
    assert scenario.episode.navigation.mode == "replanning" and scenario.world.lidar.enabled
    assert replace(scenario.episode.navigation, mode="static").replanning is False


def test_a_goal_no_path_reaches_keeps_the_search_statistics() -> None:
    from tests.conftest import REPO_ROOT

    result = run_scenario(load_scenario(REPO_ROOT / "scenarios" / "office_locked_closet.yaml"))
    assert result.outcome == "no_path" and result.sim_time_s == 0.0
    (plan,) = result.navigation.plans
    assert not plan.found and plan.reason == "initial" and plan.nodes > 1000
    assert f"expanded {plan.nodes} nodes" in plan.detail
