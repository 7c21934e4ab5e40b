"""One headless run: compose, rasterise, plan, then drive the robot with the controller
at a fixed control rate while monitors watch every physics step.

Sim time decides everything (control ticks, arrival, time limit), so a scenario run
twice gives the same result, wall-clock fields aside.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import mujoco
import numpy as np

from robot_nav.control.base import VelocityCommand, make_controller, wheel_speeds
from robot_nav.errors import GoalOccupied, NoPathFound, OutOfBounds, ScenarioError, StartOccupied
from robot_nav.geometry import Pose2D, yaw_of
from robot_nav.grid.inflate import InflatedGrid, inflate
from robot_nav.grid.rasterize import RasterParams, rasterize_model
from robot_nav.planning.metrics import clearance_along
from robot_nav.planning.pipeline import PlannedRoute, plan_route
from robot_nav.scenario import Scenario
from robot_nav.sim.monitors import (
    CollisionEvent,
    CollisionMonitor,
    GoalMonitor,
    ProximityGuard,
    StabilityMonitor,
)
from robot_nav.sim.result import PlanSummary, RunResult
from robot_nav.sim.scene import ComposedScene, RobotGeometry, compose_scene, robot_geometry


@dataclass(frozen=True, eq=False)
class PreparedRun:
    """A scenario composed, rasterised and planned: everything before the first step."""

    scenario: Scenario
    scene: ComposedScene
    data: mujoco.MjData
    robot: RobotGeometry
    grid: InflatedGrid
    route: PlannedRoute | None
    rasterize_time_s: float
    guard: ProximityGuard
    steps_per_tick: int


@dataclass
class RunState:
    """What observers see at each physics step (mutable, updated in place)."""

    outcome: str | None = None
    command: VelocityCommand = field(default_factory=lambda: VelocityCommand(0.0, 0.0))
    collisions: list[CollisionEvent] = field(default_factory=list)


class StepObserver(Protocol):
    """Called after every physics step (and once at the start); must not change data."""

    def on_step(self, prepared: PreparedRun, state: RunState) -> None:
        """Observe the current step."""
        ...

    def on_end(self, prepared: PreparedRun, state: RunState) -> None:
        """Observe the end of the run (the outcome is set)."""
        ...


def _check_endpoint(
    scenario: Scenario, grid: InflatedGrid, x_m: float, y_m: float, role: str
) -> tuple[int, int]:
    key = "start" if role == "start" else "goal"
    try:
        cell = grid.spec.world_to_cell(x_m, y_m)
    except OutOfBounds as exc:
        raise ScenarioError(f"{scenario.source}: key '{key}': {exc}") from None
    return cell


def prepare_run(scenario: Scenario) -> PreparedRun:
    """Compose, rasterise, inflate and plan.

    Raises SceneError for a bad scene or robot, and ScenarioError for a start or goal
    off the map or inside an (inflated) obstacle. An unreachable goal is not an error:
    ``route`` is None.
    """
    scene = compose_scene(scenario.scene, scenario.robot, scenario.start)
    data = scene.new_data()
    robot = robot_geometry(scene, data)
    begin = time.perf_counter()
    occupancy = rasterize_model(
        scene.model,
        data,
        robot.height_band,
        scene.robot_body_ids,
        RasterParams(scenario.grid.resolution_m, scenario.grid.border_m),
    )
    rasterize_time_s = time.perf_counter() - begin
    grid = inflate(occupancy, robot.footprint_radius_m + scenario.grid.margin_m)
    start_cell = _check_endpoint(scenario, grid, scenario.start.x_m, scenario.start.y_m, "start")
    goal_cell = _check_endpoint(scenario, grid, *scenario.goal_xy_m, "goal")
    try:
        route = plan_route(grid, start_cell, goal_cell, scenario.planner, scenario.smooth)
    except (StartOccupied, GoalOccupied) as exc:
        key = "start" if isinstance(exc, StartOccupied) else "goal"
        raise ScenarioError(f"{scenario.source}: key '{key}': {exc}") from None
    except NoPathFound:
        route = None
    timestep = float(scene.model.opt.timestep)
    steps_per_tick = max(1, round(1.0 / (scenario.control_rate_hz * timestep)))
    guard = ProximityGuard(scene, data, robot, grid.spec, steps_per_tick * timestep)
    return PreparedRun(scenario, scene, data, robot, grid, route, rasterize_time_s, guard, steps_per_tick)


def _pose(prepared: PreparedRun) -> Pose2D:
    data, base = prepared.data, prepared.scene.base_body_id
    return Pose2D(float(data.xpos[base, 0]), float(data.xpos[base, 1]), yaw_of(data.xquat[base]))


def _plan_summary(route: PlannedRoute) -> PlanSummary:
    return PlanSummary(
        method=route.plan.method,
        heuristic=route.plan.heuristic,
        nodes=route.plan.nodes_expanded,
        time_s=route.plan.time_s,
        length_m=route.plan.length_m,
        turns=route.grid_metrics.turns,
        smoothed_length_m=route.path.length_m,
        smoothed_turns=route.path_metrics.turns,
    )


class _Driver:
    """The control loop of one run."""

    def __init__(self, prepared: PreparedRun, observers: Sequence[StepObserver]) -> None:
        scenario, scene = prepared.scenario, prepared.scene
        self.prepared = prepared
        self.observers = list(observers)
        self.state = RunState()
        self.collisions = CollisionMonitor(scene)
        self.goal = GoalMonitor(scene, scenario.goal_xy_m, scenario.goal_tolerance_m)
        self.stability = StabilityMonitor()
        self.controller = make_controller("pure_pursuit", scenario.controller)
        timestep = float(scene.model.opt.timestep)
        self.steps_per_tick = prepared.steps_per_tick
        self.tick_s = self.steps_per_tick * timestep
        self.max_steps = math.ceil(scenario.time_limit_s / timestep - 1e-9)
        dof = int(scene.model.jnt_dofadr[int(scene.model.body_jntadr[scene.base_body_id])])
        self.free_dof = dof
        self.rows: list[tuple[float, ...]] = []
        self.arrival_time_s: float | None = None
        self.error: str | None = None

    def _log(self, pose: Pose2D | None = None) -> Pose2D:
        """Append a trajectory row for the current state; returns the pose."""
        data = self.prepared.data
        pose = _pose(self.prepared) if pose is None else pose
        velocity = data.qvel[self.free_dof : self.free_dof + 6]
        forward = math.cos(pose.yaw_rad) * velocity[0] + math.sin(pose.yaw_rad) * velocity[1]
        self.rows.append(
            (float(data.time), pose.x_m, pose.y_m, pose.yaw_rad, float(forward), float(velocity[5]))
        )
        return pose

    def _apply(self, command: VelocityCommand) -> None:
        robot, scene, data = self.prepared.robot, self.prepared.scene, self.prepared.data
        left, right = wheel_speeds(command, robot.wheel_radius_m, robot.track_width_m)
        data.ctrl[scene.left_actuator_id] = left
        data.ctrl[scene.right_actuator_id] = right
        self.state.command = command

    def _notify(self) -> None:
        for observer in self.observers:
            observer.on_step(self.prepared, self.state)

    def _goal_possible_this_tick(self, pose: Pose2D) -> bool:
        """Whether the base could reach the goal within the next control tick: false while
        it is farther than the tolerance plus the most it can travel in a tick, so the
        per-step goal test can be skipped."""
        goal = self.prepared.scenario.goal_xy_m
        travel = self.prepared.guard.travel_m(self.prepared.data, whole_robot=False)
        reach = self.prepared.scenario.goal_tolerance_m + travel
        return math.hypot(pose.x_m - goal[0], pose.y_m - goal[1]) <= reach

    def _run_tick(self, steps: int, pose: Pose2D) -> str | None:
        """``steps`` physics steps with every monitor checked after each; the outcome if
        the run ends during them."""
        model, data = self.prepared.scene.model, self.prepared.data
        quiet = self.collisions.quiet
        check_collisions = self.collisions.check
        near_goal = self.arrival_time_s is None and self._goal_possible_this_tick(pose)
        goal_reached = self.goal.reached if near_goal else None
        stop_on_collision = self.prepared.scenario.stop_on_collision
        observers = self.observers
        if (
            not observers
            and goal_reached is None
            and self.collisions.idle
            and self.prepared.guard.clear(data, pose.x_m, pose.y_m)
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
                    return "collision"
            if goal_reached is not None and goal_reached(data):
                self.arrival_time_s = float(data.time)
                if observers:
                    self._notify()
                return "reached"
            if observers:
                self._notify()
        return None

    def drive(self) -> str:
        prepared = self.prepared
        assert prepared.route is not None
        self.controller.reset(prepared.route.path.points_m)
        self._log()
        if self.observers:
            self._notify()
        if self.goal.reached(prepared.data):
            self.arrival_time_s = float(prepared.data.time)
            return "reached"
        steps = 0
        pose = _pose(prepared)
        while steps < self.max_steps:
            self._apply(self.controller.command(pose, self.tick_s))
            count = min(self.steps_per_tick, self.max_steps - steps)
            outcome = self._run_tick(count, pose)
            steps += count
            if outcome is not None:
                self._log()
                return outcome
            self.error = self.stability.problem(prepared.data)
            if self.error is not None:
                self._log()
                return "error"
            pose = self._log()
        return "timeout"


def _distance(trajectory: np.ndarray) -> float:
    if len(trajectory) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(trajectory[:, 1:3], axis=0), axis=1).sum())


def execute(
    prepared: PreparedRun, observers: Sequence[StepObserver] = (), wall_start: float | None = None
) -> RunResult:
    """Drive a prepared run to its end and collect the result."""
    wall_start = time.perf_counter() if wall_start is None else wall_start
    scenario = prepared.scenario
    driver = _Driver(prepared, observers)
    if prepared.route is None:
        outcome = "no_path"
        driver._log()
    else:
        with driver.stability.capturing():
            outcome = driver.drive()
        if driver.state.collisions and outcome in ("reached", "timeout"):
            outcome = "collision"  # with stop_on_collision off, a collision still decides the outcome
    driver.state.outcome = outcome
    for observer in observers:
        observer.on_end(prepared, driver.state)
    trajectory = np.array(driver.rows, dtype=np.float64).reshape(-1, 6)
    # clearance_m does not depend on the inflation radius: it is the un-inflated distance
    clearance = clearance_along(prepared.grid, trajectory[:, 1:3]) if len(trajectory) else np.zeros(0)
    final = _pose(prepared)
    route = prepared.route
    return RunResult(
        scenario=scenario.name,
        outcome=outcome,
        expected=scenario.expect,
        arrival_time_s=driver.arrival_time_s,
        sim_time_s=float(prepared.data.time),
        wall_time_s=time.perf_counter() - wall_start,
        collisions=tuple(driver.state.collisions),
        plan=_plan_summary(route) if route is not None else None,
        distance_travelled_m=_distance(trajectory),
        min_clearance_m=float(clearance.min()) if len(clearance) and np.isfinite(clearance.min()) else None,
        final_pose=final,
        error=driver.error,
        scene=str(scenario.scene),
        start=scenario.start,
        goal_xy_m=scenario.goal_xy_m,
        footprint_radius_m=prepared.robot.footprint_radius_m,
        inflation_radius_m=prepared.grid.radius_m,
        rasterize_time_s=prepared.rasterize_time_s,
        planned_cells_m=route.plan.world_points(prepared.grid.spec)
        if route is not None
        else np.zeros((0, 2)),
        path_m=route.path.points_m if route is not None else np.zeros((0, 2)),
        trajectory=trajectory,
    )


def run_scenario(scenario: Scenario, observers: Sequence[StepObserver] = ()) -> RunResult:
    """Prepare and execute one scenario. Raises SceneError or ScenarioError for bad
    inputs; every simulated outcome (including no_path and error) is a result."""
    wall_start = time.perf_counter()
    return execute(prepare_run(scenario), observers, wall_start)
