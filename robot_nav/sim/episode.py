"""One episode in a world: reset to the task's start, plan, then drive the robot with the
controller at a fixed control rate while monitors watch every physics step.

Sim time decides everything (control ticks, arrival, time limit), so an episode gives
the same result every time, wall-clock fields aside, whatever episodes ran before it in
the same world. ``robot-nav run``, sweeps and videos all run episodes through
:func:`start_episode` and :func:`run_episode`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Protocol

import mujoco
import numpy as np

from robot_nav.control.base import VelocityCommand
from robot_nav.control.registry import make_controller, top_speed
from robot_nav.errors import (
    GoalOccupied,
    NoPathFound,
    OutOfBounds,
    ParameterError,
    ScenarioError,
    StartOccupied,
)
from robot_nav.geometry import Pose2D
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.navigation.global_planner import GlobalPath, GlobalPlanner
from robot_nav.navigation.navigator import NavigationEnd, Navigator, PlanRecord
from robot_nav.outcomes import Outcome
from robot_nav.planning.metrics import clearance_along, path_metrics
from robot_nav.planning.pipeline import PlannedRoute
from robot_nav.robot.model import Robot
from robot_nav.scenario import EpisodeSettings, Scenario
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sim.guard import ProximityGuard
from robot_nav.sim.monitors import (
    CollisionEvent,
    CollisionMonitor,
    GoalMonitor,
    StabilityMonitor,
)
from robot_nav.sim.result import ControllerStop, NavigationSummary, PlanSummary, RunResult
from robot_nav.sim.scene import ComposedScene
from robot_nav.sim.world import World


@dataclass(frozen=True, eq=False)
class Episode:
    """A scenario's episode in a world, with its plan: everything before the first step.
    The properties read through to the world."""

    world: World
    scenario: Scenario
    route: PlannedRoute | None
    path_m: np.ndarray
    """The first path the controller follows: the route's polyline, corners rounded by the
    smoother when it is on; (0, 2) without a route."""
    planning_time_s: float = 0.0
    """Wall time of the first plan, smoothing included."""
    unreachable: PlanRecord | None = None
    """Without a route: the failed first plan (its search's nodes and time, and why)."""

    @property
    def scene(self) -> ComposedScene:
        """The compiled scene with the robot."""
        return self.world.scene

    @property
    def data(self) -> mujoco.MjData:
        """The world's MjData (stepped by this episode)."""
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


@dataclass
class RunState:
    """What observers see at each physics step (mutable, updated in place): the outcome
    once known, the last command, the collisions so far, the path being followed and
    the latest scan."""

    outcome: Outcome | None = None
    command: VelocityCommand = field(default_factory=lambda: VelocityCommand(0.0, 0.0))
    collisions: list[CollisionEvent] = field(default_factory=list)
    path_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    scan: LidarScan | None = None


class StepObserver(Protocol):
    """Called after every physics step (and once at the start); must not change data."""

    def on_step(self, episode: Episode, state: RunState) -> None:
        """Observe the current step."""
        ...

    def on_end(self, episode: Episode, state: RunState) -> None:
        """Observe the end of the episode (the outcome is set)."""
        ...


def _endpoint_cell(scenario: Scenario, world: World, x_m: float, y_m: float, key: str) -> tuple[int, int]:
    try:
        return world.cell_of(x_m, y_m)
    except OutOfBounds as exc:
        raise ScenarioError(f"{scenario.source}: key '{key}': {exc}") from None


def _check_top_speed(scenario: Scenario, world: World) -> None:
    """Raises ScenarioError when the controller's top speed is more than the robot's
    wheels can give on their control range (it would be clipped without a word)."""
    wanted = top_speed(scenario.episode.controller)
    top_speed_mps, robot = world.robot.max_speed_mps, world.robot
    if wanted is None or top_speed_mps is None:
        return
    if wanted.speed_mps > top_speed_mps + 1e-9:
        raise ScenarioError(
            f"{scenario.source}: key 'controller.{wanted.key}': {wanted.speed_mps:g} m/s is more "
            f"than the robot's wheels can give ({top_speed_mps:.3f} m/s: "
            f"{robot.max_wheel_speed_radps:g} rad/s on wheels of {robot.geometry.wheel_radius_m:g} m, "
            f"from the actuators' ctrlrange in {robot.path.name}); lower it or widen the ctrlrange"
        )


def global_planner(world: World, settings: EpisodeSettings) -> GlobalPlanner:
    """The episode settings' global planner (method, node optimisation, smoother),
    searching with the world's planner for that configuration."""
    return GlobalPlanner(
        settings.planner,
        settings.smooth,
        settings.shortcut_max_cost,
        settings.smoother,
        world.planner(settings.planner),
    )


def start_episode(world: World, scenario: Scenario) -> Episode:
    """Plan the scenario's episode in ``world`` (:func:`run_episode` resets the world to the
    start pose before the first step).

    Raises ParameterError when the scenario asks for another world than ``world``, and
    ScenarioError for a start or goal off the map or inside an (inflated) obstacle, or a
    controller top speed beyond the robot's wheels. An
    unreachable goal is not an error: ``route`` is None.
    """
    if scenario.world != world.settings:
        raise ParameterError(f"scenario {scenario.name!r} needs world {scenario.world}, not {world.settings}")
    _check_top_speed(scenario, world)
    start_cell = _endpoint_cell(scenario, world, scenario.start.x_m, scenario.start.y_m, "start")
    goal_cell = _endpoint_cell(scenario, world, *scenario.goal_xy_m, "goal")
    for key, cell in (("start", start_cell), ("goal", goal_cell)):
        if world.known_grid is not world.grid and world.known_grid.classes[cell] == CellClass.OCCUPIED:
            raise ScenarioError(
                f"{scenario.source}: key '{key}': it lies inside an obstacle left off the map "
                "(geom group 3); move it, or draw the boxes elsewhere with another unmapped.seed"
            )
    begin = time.perf_counter()
    try:
        path = global_planner(world, scenario.episode).plan(world.grid, world.costmap, start_cell, goal_cell)
    except (StartOccupied, GoalOccupied) as exc:
        key = "start" if isinstance(exc, StartOccupied) else "goal"
        footprint_m, margin_m = world.robot.geometry.footprint_radius_m, scenario.world.grid.margin_m
        raise ScenarioError(
            f"{scenario.source}: key '{key}': {exc} (the inflation radius is the robot's footprint "
            f"{footprint_m:.3f} m plus grid.margin {margin_m:g} m)"
        ) from None
    except NoPathFound as exc:
        failed = PlanRecord(
            0.0, "initial", False, exc.nodes_expanded or 0, time.perf_counter() - begin, 0.0, str(exc)
        )
        return Episode(world, scenario, None, np.zeros((0, 2)), unreachable=failed)
    return Episode(world, scenario, path.route, path.path_m, path.planning_time_s)


def _pose(episode: Episode) -> Pose2D:
    return episode.robot.pose(episode.data)


def _plan_summary(episode: Episode) -> PlanSummary:
    route = episode.route
    assert route is not None
    followed = path_metrics(episode.grid, episode.path_m)
    return PlanSummary(
        method=route.plan.method,
        heuristic=route.plan.heuristic,
        nodes=route.plan.nodes_expanded,
        time_s=route.plan.time_s,
        length_m=route.plan.length_m,
        turns=route.grid_metrics.turns,
        smoothed_length_m=route.path.length_m,
        smoothed_turns=route.path_metrics.turns,
        path_length_m=followed.length_m,
        path_min_clearance_m=followed.min_clearance_m,
    )


class _Driver:
    """The control loop of one run."""

    def __init__(self, episode: Episode, observers: Sequence[StepObserver]) -> None:
        settings, scene = episode.scenario.episode, episode.scene
        self.episode = episode
        self.observers = list(observers)
        self.state = RunState()
        self.collisions = CollisionMonitor(scene)
        self.goal = GoalMonitor(scene, episode.scenario.goal_xy_m, settings.goal_tolerance_m)
        self.stability = StabilityMonitor()
        world = episode.world
        replanning = settings.navigation.replanning
        costmap = world.live_costmap.costmap if replanning else world.costmap
        self.controller = make_controller(settings.controller, costmap)
        self.navigator = Navigator(
            settings.navigation,
            global_planner(world, settings),
            self.controller,
            world.cell_of(*episode.scenario.goal_xy_m),
            world.live_costmap if replanning else None,
            world.lidar if replanning else None,
        )
        self.end_reason: str | None = None
        self.stops: list[ControllerStop] = []
        timestep = float(scene.model.opt.timestep)
        self.steps_per_tick = episode.steps_per_tick
        self.tick_s = episode.world.tick_s
        self.max_steps = math.ceil(settings.time_limit_s / timestep - 1e-9)
        self.rows: list[tuple[float, ...]] = []
        self.measured = VelocityCommand(0.0, 0.0)
        """Body velocity at the last logged row (what the controller is given)."""
        self.arrival_time_s: float | None = None
        self.error: str | None = None

    def _log(self, pose: Pose2D | None = None) -> Pose2D:
        """Append a trajectory row for the current state; returns the pose."""
        data = self.episode.data
        pose = _pose(self.episode) if pose is None else pose
        self.measured = self.episode.robot.velocity(data, pose.yaw_rad)
        measured = self.measured
        self.rows.append(
            (float(data.time), pose.x_m, pose.y_m, pose.yaw_rad, measured.linear_mps, measured.angular_radps)
        )
        return pose

    def _command(self, pose: Pose2D) -> VelocityCommand | NavigationEnd:
        """Ask the navigator, with the body velocity measured when ``pose`` was logged;
        log the start of each stop the controller makes for a known obstacle."""
        data = self.episode.data
        command = self.navigator.command(float(data.time), pose, self.measured, self.tick_s, data)
        self.state.path_m = self.navigator.path_m
        self.state.scan = self.navigator.last_scan
        if isinstance(command, NavigationEnd):
            return command
        reason = self.controller.stop_reason
        if reason is not None and (not self.stops or self.stops[-1].ended):
            self.stops.append(ControllerStop(float(data.time), pose.x_m, pose.y_m, reason))
        elif reason is None and self.stops and not self.stops[-1].ended:
            self.stops[-1] = replace(self.stops[-1], ended=True)
        return command

    def _apply(self, command: VelocityCommand) -> None:
        self.episode.robot.apply(self.episode.data, command)
        self.state.command = command

    def _notify(self) -> None:
        for observer in self.observers:
            observer.on_step(self.episode, self.state)

    def _goal_possible_this_tick(self, pose: Pose2D) -> bool:
        """Whether the base could reach the goal within the next control tick: false while
        it is farther than the tolerance plus the most it can travel in a tick, so the
        per-step goal test can be skipped."""
        goal = self.episode.scenario.goal_xy_m
        travel = self.episode.guard.travel_m(self.episode.data, whole_robot=False)
        reach = self.episode.scenario.episode.goal_tolerance_m + travel
        return math.hypot(pose.x_m - goal[0], pose.y_m - goal[1]) <= reach

    def _run_tick(self, steps: int, pose: Pose2D) -> str | None:
        """``steps`` physics steps with every monitor checked after each; the outcome if
        the run ends during them."""
        model, data = self.episode.scene.model, self.episode.data
        quiet = self.collisions.quiet
        check_collisions = self.collisions.check
        near_goal = self.arrival_time_s is None and self._goal_possible_this_tick(pose)
        goal_reached = self.goal.reached if near_goal else None
        stop_on_collision = self.episode.scenario.episode.stop_on_collision
        observers = self.observers
        if (
            not observers
            and goal_reached is None
            and self.collisions.idle
            and self.episode.guard.clear(data, pose.x_m, pose.y_m)
        ):
            # far from every obstacle and the goal: nothing can happen this tick
            mujoco.mj_step(model, data, steps)
            return None
        step = mujoco.mj_step
        for _ in range(steps):
            step(model, data)
            events = None if quiet(data) else check_collisions(data)
            if events:
                self.state.collisions.extend(events)
                if stop_on_collision:
                    if observers:
                        self._notify()
                    return Outcome.COLLISION
            if goal_reached is not None and goal_reached(data):
                self.arrival_time_s = float(data.time)
                if observers:
                    self._notify()
                return Outcome.REACHED
            if observers:
                self._notify()
        return None

    def drive(self) -> str:
        episode = self.episode
        assert episode.route is not None
        self.controller.reset()
        pose = _pose(episode)
        first = GlobalPath(episode.route, episode.path_m, episode.planning_time_s)
        self.navigator.start(float(episode.data.time), pose, first)
        self.state.path_m = self.navigator.path_m
        self._log(pose)
        if self.observers:
            self._notify()
        if self.goal.reached(episode.data):
            self.arrival_time_s = float(episode.data.time)
            return Outcome.REACHED
        steps = 0
        while steps < self.max_steps:
            command = self._command(pose)
            if isinstance(command, NavigationEnd):
                self.end_reason = command.reason
                return command.outcome
            self._apply(command)
            count = min(self.steps_per_tick, self.max_steps - steps)
            outcome = self._run_tick(count, pose)
            steps += count
            if outcome is not None:
                self._log()
                return outcome
            self.error = self.stability.problem(episode.data)
            if self.error is not None:
                self._log()
                return Outcome.ERROR
            pose = self._log()
        return Outcome.TIMEOUT


def _distance(trajectory: np.ndarray) -> float:
    if len(trajectory) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(trajectory[:, 1:3], axis=0), axis=1).sum())


def run_episode(
    episode: Episode, observers: Sequence[StepObserver] = (), wall_start: float | None = None
) -> RunResult:
    """Drive an episode to its end and collect the result. ``wall_start`` (a
    ``time.perf_counter()`` reading) is when its wall time began, by default now."""
    wall_start = time.perf_counter() if wall_start is None else wall_start
    scenario = episode.scenario
    episode.world.reset(scenario.start)
    driver = _Driver(episode, observers)
    if episode.route is None:
        outcome = Outcome.NO_PATH
        driver.end_reason = "no path from the start to the goal on the map"
        if episode.unreachable is not None:
            driver.navigator.plans.append(episode.unreachable)
        driver._log()
    else:
        with driver.stability.capturing():
            outcome = driver.drive()
        if driver.state.collisions and outcome in (Outcome.REACHED, Outcome.TIMEOUT):
            outcome = Outcome.COLLISION  # with stop_on_collision off, a collision still decides the outcome
    driver.state.outcome = outcome
    for observer in observers:
        observer.on_end(episode, driver.state)
    trajectory = np.array(driver.rows, dtype=np.float64).reshape(-1, 6)
    # clearance_m does not depend on the inflation radius: it is the un-inflated distance
    clearance = clearance_along(episode.grid, trajectory[:, 1:3]) if len(trajectory) else np.zeros(0)
    final = _pose(episode)
    route = episode.route
    return RunResult(
        scenario=scenario.name,
        outcome=outcome,
        expected=scenario.expect,
        arrival_time_s=driver.arrival_time_s,
        sim_time_s=float(episode.data.time),
        wall_time_s=time.perf_counter() - wall_start,
        collisions=tuple(driver.state.collisions),
        plan=_plan_summary(episode) if route is not None else None,
        distance_travelled_m=_distance(trajectory),
        min_clearance_m=float(clearance.min()) if len(clearance) and np.isfinite(clearance.min()) else None,
        final_pose=final,
        error=driver.error,
        scene=str(scenario.world.scene),
        robot=str(episode.robot.path),
        start=scenario.start,
        goal_xy_m=scenario.goal_xy_m,
        footprint_radius_m=episode.robot.geometry.footprint_radius_m,
        inflation_radius_m=episode.grid.radius_m,
        rasterize_time_s=episode.world.rasterize_time_s,
        planned_cells_m=route.plan.world_points(episode.grid.spec) if route is not None else np.zeros((0, 2)),
        path_m=episode.path_m,
        controller_stops=tuple(driver.stops),
        trajectory=trajectory,
        navigation=NavigationSummary(
            mode=scenario.episode.navigation.mode,
            plans=tuple(driver.navigator.plans),
            recoveries=tuple(driver.navigator.recoveries),
            end_reason=driver.end_reason,
        ),
        scans=tuple(driver.navigator.scans),
    )
