"""A periodic replan keeps the clear path being followed when the new path goes back where
a path was given up as blocked: a lidar mark that comes and goes on the route the planner
prices cheaper does not swing the robot between two routes (BARN world 288 at 0.5 m/s,
the Jackal: 100 replans in 100 s, 2 m driven, turning on the spot from one to the other).

A 6 m x 3 m room at 10 cm cells, nothing mapped; the robot stands at START, the goal is
5 m east. The straight route ROUTE_STRAIGHT (5.0 m) and a bow north ROUTE_BOW (5.5 m)
lead there. The planner, like a cost-weighted one, prefers the bow whenever the costmap
shows it clear; a far return beside the bow is seen in every other half second of scans
(as a grazing ray sees a far obstacle at one sensor position and misses it at the next).
"""

from __future__ import annotations

import numpy as np

from robot_nav.control.base import STOP
from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.costmap.inflation import INSCRIBED
from robot_nav.costmap.layers import LiveCostmap, ObstacleLayerParams
from robot_nav.geometry import Pose2D
from robot_nav.navigation.global_planner import GlobalPath
from robot_nav.navigation.navigator import KEPT, Navigator
from robot_nav.navigation.params import NavigationParams
from robot_nav.planning.metrics import sample_polyline
from robot_nav.sensors.lidar import LidarScan
from tests.helpers import grid_from_rows
from tests.navigation.fakes import FakeController, straight_path

START = Pose2D(0.55, 1.05, 0.0)
GOAL_XY_M = (5.55, 1.05)
ROUTE_STRAIGHT = [(START.x_m, START.y_m), GOAL_XY_M]
ROUTE_BOW = [(START.x_m, START.y_m), (3.05, 2.2), GOAL_XY_M]
FAR_RETURN_M = (4.3, 1.75)
"""Within the inscribed radius (0.2 m) of the bow, 0.7 m off the straight route."""
TICK_S = 0.05


class BowPreferringPlanner:
    """Plans the bow when the costmap shows it clear, else the straight route."""

    def plan(self, grid, costmap, start_cell, goal_cell) -> GlobalPath:  # type: ignore[no-untyped-def]
        bow_blocked = (costmap.costs_at_world(sample_polyline(np.array(ROUTE_BOW), 0.05)) >= INSCRIBED).any()
        return straight_path(ROUTE_STRAIGHT if bow_blocked else ROUTE_BOW)


def _scan(time_s: float, sees_far_return: bool) -> LidarScan:
    """A scan from START whose one ray towards FAR_RETURN_M returns from it or not."""
    dx, dy = FAR_RETURN_M[0] - START.x_m, FAR_RETURN_M[1] - START.y_m
    angles = np.array([np.arctan2(dy, dx)])
    ranges = np.array([np.hypot(dx, dy) if sees_far_return else np.inf])
    return LidarScan(time_s, START.x_m, START.y_m, START.yaw_rad, angles, ranges)


def _route(path_m: np.ndarray) -> str:
    """Which route a path the controller was given follows."""
    if path_m[:, 1].min() < 0.5:
        return "detour"
    return "bow" if path_m[:, 1].max() > 1.3 else "straight"


def _navigator(first_route: list[tuple[float, float]]) -> tuple[Navigator, FakeController]:
    """A navigator with the default parameters on the room's live costmap, started along
    ``first_route``."""
    grid = grid_from_rows(["." * 60] * 30, 0.1, radius_m=0.2)
    layer = ObstacleLayerParams(obstacle_max_range_m=5.0, raytrace_max_range_m=5.0)
    live = LiveCostmap(grid, inflation_costmap(grid, InflationParams(0.2, 0.5, 5.0)), layer)
    controller = FakeController()
    goal_cell = grid.spec.world_to_cell(*GOAL_XY_M)
    planner = BowPreferringPlanner()
    navigator = Navigator(NavigationParams(), planner, controller, goal_cell, live, scanning=True)  # type: ignore[arg-type]
    navigator.start(0.0, START, straight_path(first_route))
    return navigator, controller


def test_a_flickering_far_mark_does_not_swing_the_robot_between_two_routes() -> None:
    navigator, controller = _navigator(ROUTE_BOW)
    for tick in range(1, 121):  # 6 s, the far return seen in 0.35 s of every 0.7 s
        time_s = tick * TICK_S
        navigator.command(time_s, START, STOP, TICK_S, _scan(time_s, (tick // 7) % 2 == 0))
    # the bow given up once, as blocked; the straight route followed from then on
    routes = [_route(path) for path in controller.paths]
    switches = [route for i, route in enumerate(routes) if i == 0 or route != routes[i - 1]]
    assert switches == ["bow", "straight"]
    assert [plan.reason for plan in navigator.plans].count("blocked") == 1
    kept = [plan for plan in navigator.plans if plan.detail == KEPT]
    assert len(kept) >= 2 and all(plan.reason == "periodic" and plan.length_m > 5.4 for plan in kept)


def test_with_no_path_given_up_a_periodic_route_replaces_the_path_and_a_blocked_one_is_left() -> None:
    detour = [(START.x_m, START.y_m), (3.05, 0.1), GOAL_XY_M]  # 5.35 m
    navigator, controller = _navigator(detour)
    for tick in range(1, 25):  # the far return seen until 0.5 s, then gone: the costmap changed
        time_s = tick * TICK_S
        navigator.command(time_s, START, STOP, TICK_S, _scan(time_s, tick < 10))
    assert [plan.reason for plan in navigator.plans] == ["initial", "periodic"]
    assert navigator.plans[-1].detail is None
    assert [_route(path) for path in controller.paths] == ["detour", "bow"]
    # the far return, seen again, blocks the bow being followed: replanned at once
    navigator.command(1.25, START, STOP, TICK_S, _scan(1.25, True))
    assert navigator.plans[-1].reason == "blocked"
    assert [_route(path) for path in controller.paths] == ["detour", "bow", "straight"]
