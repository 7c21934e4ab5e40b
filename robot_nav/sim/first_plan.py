"""An episode's first plan: the task checked against the world, then planned on the map.

Everything an episode knows before its first step that depends on its task (the start,
the goal and the settings) lives in an :class:`EpisodePlan`; the world it is planned in
holds the rest. :class:`~robot_nav.sim.episode.Episode` resets the world to the plan's
start and drives from there.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from robot_nav.config.reader import reported
from robot_nav.control.footprint_check import footprint_collides
from robot_nav.control.registry import ControllerConfig, top_speed
from robot_nav.errors import (
    GoalOccupied,
    Mention,
    NoPathFound,
    OutOfBounds,
    ParameterError,
    StartOccupied,
    field_error,
    mention,
)
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.kernel_clock import work_clock
from robot_nav.navigation.global_planner import GlobalPlanner
from robot_nav.navigation.navigator import PlanRecord
from robot_nav.planning.hybrid_astar import HybridAStarPlanner
from robot_nav.planning.pipeline import PlannedRoute
from robot_nav.planning.registry import PlannerConfig
from robot_nav.robot.model import Robot
from robot_nav.settings import EpisodeSettings, GridSettings, Scenario, UnmappedSettings
from robot_nav.sim.guard import ProximityGuard
from robot_nav.sim.scene import ComposedScene
from robot_nav.sim.world import World, planning_radii


@dataclass(frozen=True, eq=False)
class EpisodePlan:
    """A scenario's task planned in a world: everything before the first step. The
    properties read through to the world."""

    world: World
    scenario: Scenario
    route: PlannedRoute | None
    path_m: np.ndarray
    """The first path the controller follows: the route's polyline, corners rounded by the
    smoother when it is on; (0, 2) without a route."""
    planning_wall_time_s: float = 0.0
    """Wall time of the first plan, smoothing included (kernel loading left out)."""
    unreachable: PlanRecord | None = None
    """Without a route: the failed first plan (its search's nodes and time, and why)."""

    @property
    def scene(self) -> ComposedScene:
        """The compiled scene with the robot."""
        return self.world.scene

    @property
    def data(self) -> mujoco.MjData:
        """The world's MjData (stepped by the episode)."""
        return self.world.data

    @property
    def robot(self) -> Robot:
        """The robot: its parts, dimensions, pose, velocity and wheels."""
        return self.world.robot

    @property
    def grid(self) -> InflatedGrid:
        """The world's inflated grid."""
        return self.world.grid

    @property
    def guard(self) -> ProximityGuard:
        """The world's proximity guard."""
        return self.world.guard

    @property
    def steps_per_tick(self) -> int:
        """Physics steps per control tick."""
        return self.world.steps_per_tick


_ENDPOINTS = {"start": "start", "goal": "goal_xy_m"}
"""The task's endpoints: name -> the Scenario field holding it."""


def _endpoint_error(endpoint: str, problem: str, mentions: tuple[Mention, ...] = ()) -> ParameterError:
    """The error of the scenario's start or goal (:func:`plan_episode` names its file and key)."""
    return field_error(Scenario, _ENDPOINTS[endpoint], problem, mentions=mentions)


_Endpoint = tuple[tuple[float, float], tuple[int, int]]
"""A start or goal: the point the user wrote (x, y) in metres, and the (row, col) it falls in."""

_STATES = {
    CellClass.OCCUPIED: "an obstacle",
    CellClass.INFLATED: "occupied after inflation",
    CellClass.UNKNOWN: "unknown space",
}
"""What a start or goal cell the planner refused is, by its class on the inflated grid."""


def _coordinate(value_m: float) -> str:
    """A coordinate as the user wrote it: two decimals, more where two would round it."""
    return f"{value_m:.2f}" if round(value_m, 2) == value_m else f"{value_m:g}"


def _where(endpoint: str, point_m: tuple[float, float], cell: tuple[int, int]) -> str:
    """``start (-2.25, 3.00) falls in cell (row 20, col 15)``: the point as written, and its cell."""
    x_m, y_m = point_m
    return f"{endpoint} ({_coordinate(x_m)}, {_coordinate(y_m)}) falls in cell (row {cell[0]}, col {cell[1]})"


def _refused(
    world: World, endpoint: str, point_m: tuple[float, float], cell: tuple[int, int], exc: Exception
) -> str:
    """Why the planner refused the start or goal at ``point_m``: the point as written, its
    cell and the cell's class (the planner's own words where the cell is free, as when a
    footprint overlaps an obstacle), and what to do."""
    cell_class = world.grid.class_at(*cell)
    state = _STATES.get(cell_class, f"where the planner refuses it: {exc}")
    remedy = f"move the {endpoint} to free space" + (
        " or reduce the inflation radius" if cell_class is CellClass.INFLATED else ""
    )
    return f"{_where(endpoint, point_m, cell)}, {state}; {remedy}"


def _endpoint_cell(world: World, x_m: float, y_m: float, key: str) -> tuple[int, int]:
    try:
        return world.cell_of(x_m, y_m)
    except OutOfBounds:
        spec = world.grid.spec
        x_to, y_to = spec.origin_x_m + spec.width_m, spec.origin_y_m + spec.height_m
        problem = (
            f"{key} ({_coordinate(x_m)}, {_coordinate(y_m)}) falls in no cell: it is outside the map, "
            f"which spans x [{spec.origin_x_m:.2f}, {x_to:.2f}] and y [{spec.origin_y_m:.2f}, {y_to:.2f}] m"
        )
        raise _endpoint_error(key, problem) from None


def _check_top_speed(scenario: Scenario, world: World) -> None:
    """Raises ParameterError when the controller's top speed is more than the robot's
    wheels can give on their control range (it would be clipped without a word)."""
    wanted = top_speed(scenario.episode.controller)
    top_speed_mps, robot = world.robot.max_speed_mps, world.robot
    if wanted is None or top_speed_mps is None:
        return
    if wanted.speed_mps > top_speed_mps + 1e-9:
        problem = (
            f"{wanted.speed_mps:g} m/s is more than the robot's wheels can give ({top_speed_mps:.3f} m/s: "
            f"{robot.max_wheel_speed_radps:g} rad/s on wheels of {robot.geometry.wheel_radius_m:g} m, "
            f"from the actuators' ctrlrange in {robot.path.name}); lower it or widen the ctrlrange"
        )
        params_type = type(scenario.episode.controller.resolved().params)
        raise field_error(params_type, wanted.field_name, problem, section=ControllerConfig.SECTION)


def global_planner(world: World, settings: EpisodeSettings) -> GlobalPlanner:
    """The episode settings' global planner (method, node optimisation, smoother),
    searching with the world's planner for that configuration; for a robot that is not
    round, its paths checked for the robot's footprint and repaired with the world's
    ``hybrid_astar`` (:class:`~robot_nav.navigation.global_planner.GlobalPlanner`)."""
    footprint = world.robot.geometry.footprint
    round_robot = footprint.is_circle
    return GlobalPlanner(
        settings.planner,
        settings.smooth,
        settings.shortcut_max_cost,
        settings.smoother,
        world.planner(settings.planner),
        footprint=None if round_robot else footprint,
        repair=None if round_robot else world.planner(REPAIR_PLANNER),
    )


REPAIR_PLANNER = PlannerConfig(HybridAStarPlanner.name)
"""The planner that plans again, for the robot's footprint, where a robot that is not
round cannot follow the scenario planner's path."""


def _check_known_free(world: World, points: dict[str, _Endpoint]) -> None:
    """Raises ParameterError for a start or goal inside an obstacle left off the map."""
    if world.known_grid is world.grid:
        return
    for key, (point_m, cell) in points.items():
        if world.known_grid.classes[cell] == CellClass.OCCUPIED:
            raise _endpoint_error(
                key,
                f"{_where(key, point_m, cell)}, inside an obstacle left off the map (geom group 3); "
                "move it, or draw the boxes "
                f"elsewhere with another {mention(UnmappedSettings, 'seed')}",
                ((UnmappedSettings, "seed"),),
            )


def _check_start_footprint(world: World, scenario: Scenario, start: _Endpoint) -> None:
    """Raises ParameterError naming the start when the footprint of a robot that is not
    round, at the start pose, overlaps an obstacle on the map (the episode would begin
    in a collision); a round robot's is the inflated start cell's check."""
    footprint = world.robot.geometry.footprint
    pose = scenario.start
    if footprint.is_circle or not footprint_collides(world.costmap, pose, footprint):
        return
    point_m, cell = start
    raise _endpoint_error(
        "start",
        f"{_where('start', point_m, cell)}: the robot's footprint facing {pose.yaw_rad:g} rad there "
        "overlaps an obstacle; move the start or turn it",
    )


def plan_episode(world: World, scenario: Scenario) -> EpisodePlan:
    """Check the scenario's task against ``world`` and plan it on the map (the episode
    resets the world to the start pose before its first step).

    Raises ParameterError when the scenario asks for another world than ``world``, and
    ScenarioError for a start or goal off the map or inside an (inflated) obstacle, or a
    controller top speed beyond the robot's wheels, each naming the scenario's file and
    key (the configuration boundary of an episode's set-up). An unreachable goal is not
    an error: ``route`` is None and ``unreachable`` says why.
    """
    with reported(scenario.source):
        return _plan_episode(world, scenario)


def _plan_episode(world: World, scenario: Scenario) -> EpisodePlan:
    """:func:`plan_episode`, its errors naming the parameters (not yet the file and keys)."""
    if scenario.world != world.settings:
        raise ParameterError(f"scenario {scenario.name!r} needs world {scenario.world}, not {world.settings}")
    _check_top_speed(scenario, world)
    start_cell = _endpoint_cell(world, scenario.start.x_m, scenario.start.y_m, "start")
    goal_cell = _endpoint_cell(world, *scenario.goal_xy_m, "goal")
    start_m = (scenario.start.x_m, scenario.start.y_m)
    goal_m = (float(scenario.goal_xy_m[0]), float(scenario.goal_xy_m[1]))
    points = {"start": (start_m, start_cell), "goal": (goal_m, goal_cell)}
    _check_known_free(world, points)
    _check_start_footprint(world, scenario, points["start"])
    begin = work_clock()
    try:
        path = global_planner(world, scenario.episode).plan(world.grid, world.costmap, start_cell, goal_cell)
    except (StartOccupied, GoalOccupied) as exc:
        key = "start" if isinstance(exc, StartOccupied) else "goal"
        point_m, cell = points[key]
        radii = planning_radii(world.robot, scenario.world.robot.footprint_padding_m)
        footprint_m, margin_m = radii.inscribed_m, scenario.world.grid.margin_m
        which = "footprint" if radii.round else "footprint's inscribed radius"
        raise _endpoint_error(
            key,
            f"{_refused(world, key, point_m, cell, exc)} (the inflation radius, {world.grid.radius_m:.2f} m, "
            f"is the robot's {which} {footprint_m:.3f} m plus {mention(GridSettings, 'margin_m')} "
            f"{margin_m:g} m)",
            ((GridSettings, "margin_m"),),
        ) from None
    except NoPathFound as exc:
        ends = " and ".join(_where(key, *points[key]) for key in ("start", "goal"))
        failed = PlanRecord(
            0.0, "initial", False, exc.nodes_expanded or 0, work_clock() - begin, 0.0, f"{ends}: {exc}"
        )
        return EpisodePlan(world, scenario, None, np.zeros((0, 2)), unreachable=failed)
    return EpisodePlan(world, scenario, path.route, path.path_m, path.planning_wall_time_s)
