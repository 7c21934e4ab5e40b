"""The navigator: its decisions (replan when the path is blocked, periodically while the
costmap changes, recover in turn and end no_path within the bound, static mode) with a
fake planner and controller on a live costmap fed scans by hand; and, in whole episodes,
what needs the physics and the scenario files (the robot drives round a box the map
lacks, scans written, a missing lidar site, bad keys)."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.costmap.layers import LiveCostmap, ObstacleLayerParams
from robot_nav.errors import ScenarioError, SceneError
from robot_nav.geometry import Pose2D
from robot_nav.grid.occupancy import CellClass
from robot_nav.navigation.navigator import NavigationEnd, Navigator, nearest_free_cell
from robot_nav.navigation.params import NavigationParams
from robot_nav.navigation.recovery import BEHAVIOURS, ClearAround
from robot_nav.outcomes import Outcome
from robot_nav.scenario import load_scenario
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sim.runner import run_scenario
from tests.helpers import REPO_ROOT, grid_from_rows
from tests.navigation.fakes import DRIVE, FakeController, FakePlanner, straight_path
from tests.sweep.scenes import walled_room

# a 6 m x 4 m room split by a wall at x = 0 with two 0.9 m gaps, at y 0.75-1.65 and -1.65 to -0.75
DIVIDER = """
    <geom name="divider_north" type="box" size="0.05 0.175 0.3" pos="0 1.825 0.3"/>
    <geom name="divider_middle" type="box" size="0.05 0.75 0.3" pos="0 0 0.3"/>
    <geom name="divider_south" type="box" size="0.05 0.175 0.3" pos="0 -1.825 0.3"/>
"""
NORTH_BOX = '<geom name="box_north" type="box" size="0.2 0.5 0.3" pos="0 1.2 0.3" group="3"/>'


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


# --- the navigator's decisions, with a fake planner and controller -------------------
# A 6 m x 2 m room at 10 cm cells, nothing mapped in it; the robot stands at (0.55, 1.05)
# facing the goal 5 m east along y = 1.05. Poses, scans and time are given by hand.

RESOLUTION_M = 0.1
ROOM = ["." * 60] * 20
START = Pose2D(0.55, 1.05, 0.0)
GOAL_XY_M = (5.55, 1.05)
TICK_S = 0.05


def _navigator(params: NavigationParams, planner: FakePlanner) -> tuple[Navigator, FakeController]:
    """A navigator on the room's live costmap, started at START along the straight path."""
    grid = grid_from_rows(ROOM, RESOLUTION_M, radius_m=0.2)
    live = LiveCostmap(grid, inflation_costmap(grid, InflationParams(0.2, 0.5, 5.0)), ObstacleLayerParams())
    controller = FakeController()
    goal_cell = grid.spec.world_to_cell(*GOAL_XY_M)
    navigator = Navigator(params, planner, controller, goal_cell, live, scanning=True)  # type: ignore[arg-type]
    navigator.start(0.0, START, straight_path([(START.x_m, START.y_m), GOAL_XY_M]))
    return navigator, controller


def _scan(time_s: float, pose: Pose2D, wall_x_m: float | None, spread_rad: float = 0.5) -> LidarScan:
    """A scan from ``pose`` whose rays within ``spread_rad`` of east return from a wall
    across the room at ``wall_x_m`` (None: no return at all)."""
    angles = np.linspace(-np.pi, np.pi, 181)
    ranges = np.full(angles.shape, np.inf)
    if wall_x_m is not None:
        ahead = np.abs(angles) <= spread_rad
        ranges[ahead] = (wall_x_m - pose.x_m) / np.cos(angles[ahead])
    return LidarScan(time_s, pose.x_m, pose.y_m, pose.yaw_rad, angles, ranges)


def _drive(
    navigator: Navigator, until_s: float, wall_x_m: float | None, pose: Pose2D = START
) -> tuple[list[VelocityCommand], NavigationEnd | None]:
    """Tick the navigator from TICK_S to ``until_s`` with the robot standing at ``pose``
    and a scan every other tick; the commands it gave and how it ended (None: it did not)."""
    commands: list[VelocityCommand] = []
    for tick in range(1, round(until_s / TICK_S) + 1):
        time_s = tick * TICK_S
        scan = _scan(time_s, pose, wall_x_m) if tick % 2 == 0 else None
        step = navigator.command(time_s, pose, STOP, TICK_S, scan)
        if isinstance(step, NavigationEnd):
            return commands, step
        commands.append(step)
    return commands, None


def test_a_path_blocked_by_a_new_mark_is_replanned_at_once_from_the_robot() -> None:
    planner = FakePlanner()
    navigator, controller = _navigator(NavigationParams(), planner)
    here = Pose2D(1.05, 1.05, 0.0)
    assert navigator.command(0.05, here, STOP, TICK_S) == DRIVE and not planner.starts
    assert navigator.command(0.1, here, STOP, TICK_S, _scan(0.1, here, 3.0)) == DRIVE
    assert navigator.scans_taken == 1
    assert [plan.reason for plan in navigator.plans] == ["initial", "blocked"]
    assert navigator.plans[-1].found and navigator.plans[-1].nodes == 7
    assert planner.starts == [navigator.costmap.grid.spec.world_to_cell(here.x_m, here.y_m)]
    # the controller follows the new path, which begins where the robot is
    assert len(controller.paths) == 2 and tuple(controller.paths[-1][0]) == (here.x_m, here.y_m)
    np.testing.assert_array_equal(controller.paths[-1], navigator.path_m)


def test_marks_off_the_path_are_replanned_at_the_periodic_rate_while_they_change() -> None:
    planner = FakePlanner()
    navigator, _ = _navigator(NavigationParams(replan_rate_hz=1.0), planner)
    # a short wall north of the path, 1.5 m east: the costmap changes, the path is clear
    beside = _scan(0.1, START, 2.05, spread_rad=0.5)
    beside.ranges_m[np.abs(beside.angles_rad) < 0.35] = np.inf
    assert navigator.command(0.1, START, STOP, TICK_S, beside) == DRIVE
    assert navigator.costmap.marked_cells > 0 and len(navigator.plans) == 1
    for tick in range(3, 20):  # no replan before a second has passed
        assert navigator.command(tick * TICK_S, START, STOP, TICK_S) == DRIVE
    assert len(navigator.plans) == 1
    assert navigator.command(1.0, START, STOP, TICK_S) == DRIVE
    assert [plan.reason for plan in navigator.plans] == ["initial", "periodic"]
    # the costmap unchanged since: no periodic replan, which would find the same path
    for tick in range(21, 60):
        navigator.command(tick * TICK_S, START, STOP, TICK_S)
    assert len(navigator.plans) == 2


def test_no_path_runs_the_recoveries_in_turn_then_ends_no_path_naming_them() -> None:
    planner = FakePlanner(found=False)
    params = NavigationParams(max_recoveries=5, wait_duration_s=1.0)
    navigator, controller = _navigator(params, planner)
    commands, end = _drive(navigator, 120.0, wall_x_m=2.05)
    assert end is not None and end.outcome == Outcome.NO_PATH
    assert "after 5 recoveries" in end.reason and "walled in" in end.reason
    behaviours = [(recovery.behaviour, recovery.trigger) for recovery in navigator.recoveries]
    assert behaviours == [(BEHAVIOURS[i % 4], "no path") for i in range(5)]
    assert [plan.reason for plan in navigator.plans] == ["initial", "blocked", *["recovery"] * 5]
    assert not any(plan.found for plan in navigator.plans[1:]) and navigator.plans[-1].nodes == 42
    # the controller drove until the first scan (the second tick), the recoveries since
    # (a spin turns in place, a backup reverses)
    assert controller.ticks == 1 and commands[0] == DRIVE and DRIVE not in commands[1:]
    assert any(c.linear_mps == 0.0 and c.angular_radps > 0.0 for c in commands)
    assert any(c.linear_mps < 0.0 and c.angular_radps == 0.0 for c in commands)


def test_no_recoveries_allowed_ends_at_the_first_failed_replan() -> None:
    navigator, _ = _navigator(NavigationParams(max_recoveries=0), FakePlanner(found=False))
    commands, end = _drive(navigator, 10.0, wall_x_m=2.05)
    assert end is not None and end.outcome == Outcome.NO_PATH and "after 0 recoveries" in end.reason
    assert commands == [DRIVE] and not navigator.recoveries  # the first scan came at the second tick
    assert [(plan.reason, plan.found) for plan in navigator.plans] == [("initial", True), ("blocked", False)]


def test_a_robot_that_makes_no_progress_recovers_then_drives_on() -> None:
    params = NavigationParams(movement_time_allowance_s=2.0, max_recoveries=1)
    navigator, _ = _navigator(params, FakePlanner())
    commands, end = _drive(navigator, 2.0, wall_x_m=None)  # stuck where it stands
    assert end is None and set(commands) == {DRIVE} and not navigator.recoveries
    commands, end = _drive(navigator, 2.2, wall_x_m=None)
    [recovery] = navigator.recoveries
    assert (recovery.behaviour, recovery.trigger) == ("clear", "no progress") and recovery.time_s > 2.0
    # with no recovery left, no progress is no end: the controller drives on
    commands, end = _drive(navigator, 30.0, wall_x_m=None)
    assert end is None and commands[-1] == DRIVE and len(navigator.recoveries) == 1


def test_static_mode_hands_every_tick_to_the_controller_and_ignores_scans() -> None:
    static, controller = _navigator(NavigationParams(mode="static"), FakePlanner())
    commands, end = _drive(static, 5.0, wall_x_m=2.05)
    assert end is None and set(commands) == {DRIVE} and controller.ticks == len(commands)
    assert [plan.reason for plan in static.plans] == ["initial"] and static.scans_taken == 0
    assert static.costmap.marked_cells == 0
    # replanning where scans mark nothing follows the first plan the same way
    replanning, _ = _navigator(NavigationParams(), FakePlanner())
    same, end = _drive(replanning, 5.0, wall_x_m=None, pose=START)
    assert end is None and same == commands and len(replanning.plans) == 1
    assert replanning.scans_taken == len(commands) // 2


def test_clearing_recovery_without_a_scanner_ends_at_once() -> None:
    grid = grid_from_rows(["....", "...."], resolution_m=1.0)
    live = LiveCostmap(grid, inflation_costmap(grid, InflationParams(0.0, 0.0, 1.0)), ObstacleLayerParams())
    pose = Pose2D(1.5, 0.5, 0.0)
    assert ClearAround(live, pose, 1.0, scans_taken=3, scanning=False).command(0.0, pose, 3) is None
    waiting = ClearAround(live, pose, 1.0, scans_taken=3, scanning=True)
    assert waiting.command(0.0, pose, 3) is not None and waiting.command(0.1, pose, 4) is None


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
    result = run_scenario(load_scenario(REPO_ROOT / "scenarios" / "office_locked_closet.yaml"))
    assert result.outcome == "no_path" and result.sim_time_s == 0.0
    (plan,) = result.navigation.plans
    assert not plan.found and plan.reason == "initial" and plan.nodes > 1000
    assert f"expanded {plan.nodes} nodes" in plan.detail
