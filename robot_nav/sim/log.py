"""What an episode records as it runs (a trajectory row per tick, the controller's stops,
the lidar scans) and the :class:`~robot_nav.sim.result.RunResult` built from it."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from robot_nav.control.base import VelocityCommand
from robot_nav.geometry import Pose2D
from robot_nav.navigation.navigator import YIELD, PlanRecord, RecoveryRecord
from robot_nav.outcomes import Outcome
from robot_nav.planning.metrics import clearance_along, path_metrics
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sim.first_plan import EpisodePlan
from robot_nav.sim.monitors import CollisionEvent
from robot_nav.sim.people import EpisodePeople
from robot_nav.sim.result import ControllerStop, NavigationSummary, PlanSummary, RunResult


@dataclass(frozen=True)
class EpisodeEnd:
    """What the task and the agent say of an episode, for its result: the outcome (None
    while it runs), arrival time, collisions, error and end reason (the task's), the
    plans and recoveries (the reference agent's; none without it) and the wall time."""

    outcome: Outcome | None
    arrival_time_s: float | None
    collisions: tuple[CollisionEvent, ...]
    error: str | None
    end_reason: str | None
    plans: tuple[PlanRecord, ...]
    recoveries: tuple[RecoveryRecord, ...]
    wall_time_s: float
    timing: dict[str, object] | None = None
    """The agent's timing summary (None: instant, or no agent)."""
    localization: dict[str, object] | None = None
    """How far the robot's estimate was from the truth (None: it knew the truth)."""


class EpisodeLog:
    """The record of one episode: a row per tick (time, x, y, yaw, measured linear and
    angular velocity), the stops the controller made for known obstacles and the scans."""

    def __init__(self) -> None:
        self.rows: list[tuple[float, ...]] = []
        self.stops: list[ControllerStop] = []
        self.scans: list[LidarScan] = []

    def record(self, time_s: float, pose: Pose2D, measured: VelocityCommand) -> None:
        """Add the row of the state at ``time_s``."""
        row = (time_s, pose.x_m, pose.y_m, pose.yaw_rad, measured.linear_mps, measured.angular_radps)
        self.rows.append(row)

    def scan(self, scan: LidarScan) -> None:
        """Keep a scan taken this episode."""
        self.scans.append(scan)

    def controller_stop(self, time_s: float, pose: Pose2D, reason: str | None) -> None:
        """Note the controller's stop reason for the command it just gave at ``pose``
        (None: no stop): a stop's start, and its end once the reason clears."""
        stops = self.stops
        if reason is not None and (not stops or stops[-1].ended):
            stops.append(ControllerStop(time_s, pose.x_m, pose.y_m, reason))
        elif reason is None and stops and not stops[-1].ended:
            stops[-1] = replace(stops[-1], ended=True)

    def trail_m(self) -> np.ndarray:
        """(N, 2) positions of the base logged so far, one per tick."""
        return np.array([row[1:3] for row in self.rows]).reshape(-1, 2)

    def result(
        self, plan: EpisodePlan, end: EpisodeEnd, final_pose: Pose2D, people: EpisodePeople | None
    ) -> RunResult:
        """The :class:`RunResult` of the episode so far in ``plan``'s world, whose data is
        the state now; ``final_pose`` is the base's pose now."""
        scenario, world = plan.scenario, plan.world
        trajectory = np.array(self.rows, dtype=np.float64).reshape(-1, 6)
        # clearance_m does not depend on the inflation radius: it is the un-inflated distance
        clearance = clearance_along(plan.grid, trajectory[:, 1:3]) if len(trajectory) else np.zeros(0)
        min_clearance_m = float(clearance.min()) if len(clearance) else math.inf
        route = plan.route
        robot = world.robot
        planned_cells_m = route.plan.world_points(plan.grid.spec) if route is not None else np.zeros((0, 2))
        return RunResult(
            scenario=scenario.name,
            outcome=end.outcome,
            expected=scenario.expect,
            arrival_time_s=end.arrival_time_s,
            sim_time_s=float(world.data.time),
            wall_time_s=end.wall_time_s,
            collisions=end.collisions,
            plan=_plan_summary(plan) if route is not None else None,
            distance_travelled_m=_distance(trajectory),
            min_clearance_m=min_clearance_m if math.isfinite(min_clearance_m) else None,
            final_pose=final_pose,
            error=end.error,
            scene=str(scenario.world.scene),
            robot=str(robot.path),
            start=scenario.start,
            goal_xy_m=scenario.goal_xy_m,
            footprint_radius_m=robot.geometry.footprint_radius_m,
            inflation_radius_m=plan.grid.radius_m,
            rasterize_wall_time_s=world.rasterize_wall_time_s,
            planned_cells_m=planned_cells_m,
            path_m=plan.path_m,
            controller_stops=tuple(self.stops),
            trajectory=trajectory,
            navigation=NavigationSummary(
                mode=scenario.episode.navigation.mode,
                plans=end.plans,
                recoveries=end.recoveries,
                end_reason=end.end_reason,
                timing=end.timing,
            ),
            scans=tuple(self.scans),
            overrides=scenario.overrides,
            people=_people_section(people, scenario.goal_xy_m, end.recoveries),
            localization=end.localization,
        )


def _people_section(
    people: EpisodePeople | None, goal_xy_m: tuple[float, float], recoveries: Sequence[RecoveryRecord]
) -> dict[str, object] | None:
    """The result's ``people``: the social metrics and every contact with a person."""
    if people is None:
        return None
    trajectory = people.recorder.trajectory()
    return {
        **people.metrics(goal_xy_m).to_dict(),
        "yields": sum(record.behaviour == YIELD for record in recoveries),
        "contacts": [contact.to_dict() for contact in people.contacts],
        "names": list(people.world.bodies.names),
        "paths_xy": people_paths_xy(trajectory.times_s, trajectory.people_xy_m),
    }


PEOPLE_PATH_SPACING_S = 0.5
"""The result's ``people.paths_xy`` keeps each body's position once per this much sim
time (and the last), for the figures."""


def people_paths_xy(times_s: np.ndarray, people_xy_m: np.ndarray) -> list[list[list[float]]]:
    """Each moving body's path, ``(x, y)`` once per :data:`PEOPLE_PATH_SPACING_S` and the
    last, rounded to the centimetre: one list per body, in the order of ``names``."""
    if len(times_s) == 0:
        return [[] for _ in range(people_xy_m.shape[1] if people_xy_m.ndim == 3 else 0)]
    slots = np.floor(times_s / PEOPLE_PATH_SPACING_S + 1e-9)
    keep = np.flatnonzero(np.diff(slots, prepend=-1.0) > 0)
    if keep[-1] != len(times_s) - 1:
        keep = np.append(keep, len(times_s) - 1)
    kept = np.round(people_xy_m[keep], 2)
    return [kept[:, person].tolist() for person in range(kept.shape[1])]


def _plan_summary(plan: EpisodePlan) -> PlanSummary:
    route = plan.route
    assert route is not None
    followed = path_metrics(plan.grid, plan.path_m)
    return PlanSummary(
        method=route.plan.method,
        heuristic=route.plan.heuristic,
        nodes=route.plan.nodes_expanded,
        search_wall_time_s=route.plan.search_wall_time_s,
        length_m=route.plan.length_m,
        turns=route.grid_metrics.turns,
        smoothed_length_m=route.path.length_m,
        smoothed_turns=route.path_metrics.turns,
        path_length_m=followed.length_m,
        path_min_clearance_m=followed.min_clearance_m,
    )


def _distance(trajectory: np.ndarray) -> float:
    if len(trajectory) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(trajectory[:, 1:3], axis=0), axis=1).sum())
