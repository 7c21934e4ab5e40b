"""The result of a run, its JSON and its trajectory CSV."""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from robot_nav.geometry import Pose2D
from robot_nav.navigation.navigator import PlanRecord, RecoveryRecord
from robot_nav.records import WALL_CLOCK_FIELDS, RunRecord, without_wall_clock, write_json
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sim.monitors import CollisionEvent

__all__ = [
    "TRAJECTORY_COLUMNS",
    "WALL_CLOCK_FIELDS",
    "ControllerStop",
    "NavigationSummary",
    "PlanSummary",
    "RunResult",
    "scans_arrays",
    "without_wall_clock",
]

TRAJECTORY_COLUMNS = ("time_s", "x_m", "y_m", "yaw_rad", "v_mps", "omega_radps")


@dataclass(frozen=True)
class PlanSummary:
    """What the run's planner did (lengths in metres)."""

    method: str
    heuristic: str
    nodes: int
    search_wall_time_s: float
    length_m: float
    turns: int
    smoothed_length_m: float
    smoothed_turns: int
    path_length_m: float
    path_min_clearance_m: float
    """Length and minimum clearance (cell-centre distance to the nearest mapped obstacle,
    sampled every half cell) of the path the controller follows."""

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return dict(self.__dict__)


@dataclass(frozen=True)
class ControllerStop:
    """The controller stopped the robot short of the goal at ``time_s`` (e.g. a collision
    ahead on the costmap); ``ended`` once it drove on."""

    time_s: float
    x_m: float
    y_m: float
    reason: str
    ended: bool = False

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return {"time_s": self.time_s, "position": [self.x_m, self.y_m], "reason": self.reason}


@dataclass(frozen=True)
class NavigationSummary:
    """How the run navigated: its mode, every plan (the first one included), every
    recovery behaviour (yields to people among them, which ``recovery_count`` leaves
    out), and why the navigator ended the run (None when it did not)."""

    mode: str = "static"
    plans: tuple[PlanRecord, ...] = ()
    recoveries: tuple[RecoveryRecord, ...] = ()
    end_reason: str | None = None
    timing: dict[str, object] | None = None
    """With ``timing`` other than instant: its modes, whether the run is reproducible,
    and the planner's and the controller's latencies added up (s); None otherwise."""

    @property
    def replans(self) -> int:
        """Plans after the first one."""
        return max(0, len(self.plans) - 1)

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return {
            "mode": self.mode,
            "replans": self.replans,
            "recovery_count": sum(r.behaviour != "yield" for r in self.recoveries),
            "end_reason": self.end_reason,
            "plans": [plan.to_dict() for plan in self.plans],
            "recoveries": [recovery.to_dict() for recovery in self.recoveries],
            **({} if self.timing is None else {"timing": dict(self.timing)}),
        }


@dataclass(frozen=True, eq=False)
class RunResult:
    """Everything a run produced. ``trajectory`` is (N, 6) with TRAJECTORY_COLUMNS."""

    scenario: str
    outcome: str | None
    """How the run ended (an :class:`~robot_nav.outcomes.Outcome`); None while it runs."""
    expected: str
    arrival_time_s: float | None
    sim_time_s: float
    wall_time_s: float
    collisions: tuple[CollisionEvent, ...]
    plan: PlanSummary | None
    distance_travelled_m: float
    min_clearance_m: float | None
    final_pose: Pose2D
    error: str | None
    scene: str
    robot: str
    """The robot's MJCF file."""
    start: Pose2D
    goal_xy_m: tuple[float, float]
    footprint_radius_m: float
    inflation_radius_m: float
    rasterize_wall_time_s: float
    planned_cells_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    path_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    trajectory: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    controller_stops: tuple[ControllerStop, ...] = ()
    navigation: NavigationSummary = field(default_factory=NavigationSummary)
    scans: tuple[LidarScan, ...] = ()
    """The lidar scans the navigator took, at the lidar's rate (written to
    ``<scenario>.scans.npz``)."""
    overrides: tuple[str, ...] = ()
    """The ``--set KEY=VALUE`` overrides the scenario was read with."""
    people: dict[str, object] | None = None
    """With people: the social metrics (:class:`robot_nav.people.SocialMetrics`) and every
    contact with a person, who caused it included (None without people)."""
    barn_score: float | None = None
    """The run's BARN score, where its scenario names ``barn_score``
    (:mod:`robot_nav.sim.barn_score`; None otherwise)."""
    localization: dict[str, object] | None = None
    """With a ``localization`` mode other than ground truth: how far the estimate was from
    the truth (:class:`~robot_nav.localization.errors.LocalizationLog`; None otherwise)."""

    @property
    def passed(self) -> bool:
        """True when the outcome is the one the scenario expects."""
        return self.outcome == self.expected

    def record(self) -> RunRecord:
        """The run as its result file holds it (:class:`~robot_nav.records.RunRecord`)."""
        return RunRecord(
            scenario=self.scenario,
            outcome=self.outcome,
            expected=self.expected,
            arrival_time_s=self.arrival_time_s,
            sim_time_s=self.sim_time_s,
            wall_time_s=self.wall_time_s,
            collisions=tuple(c.to_dict() for c in self.collisions),
            plan=self.plan.to_dict() if self.plan is not None else None,
            distance_travelled_m=self.distance_travelled_m,
            min_clearance_m=self.min_clearance_m,
            final_pose=(self.final_pose.x_m, self.final_pose.y_m, self.final_pose.yaw_rad),
            error=self.error,
            scene=self.scene,
            robot=self.robot,
            start=(self.start.x_m, self.start.y_m, self.start.yaw_rad),
            goal=(self.goal_xy_m[0], self.goal_xy_m[1]),
            footprint_radius_m=self.footprint_radius_m,
            inflation_radius_m=self.inflation_radius_m,
            rasterize_wall_time_s=self.rasterize_wall_time_s,
            path_m=tuple(tuple(point) for point in self.path_m.tolist()),
            controller_stops=tuple(stop.to_dict() for stop in self.controller_stops),
            navigation=self.navigation.to_dict(),
            scans=len(self.scans),
            overrides=tuple(self.overrides),
            people=self.people,
            barn_score=self.barn_score,
            localization=self.localization,
        )

    def to_dict(self) -> dict[str, object]:
        """The result file's content (:meth:`~robot_nav.records.RunRecord.to_dict`)."""
        return self.record().to_dict()

    def write(self, folder: str | Path) -> tuple[Path, Path]:
        """Write ``<scenario>.json`` and ``<scenario>.trajectory.csv`` into ``folder``, and
        ``<scenario>.scans.npz`` when the run took scans (see :func:`scans_arrays`)."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        json_path = write_json(folder / f"{self.scenario}.json", self.to_dict())
        csv_path = folder / f"{self.scenario}.trajectory.csv"
        with csv_path.open("w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(TRAJECTORY_COLUMNS)
            writer.writerows([[f"{value:.6f}" for value in row] for row in self.trajectory])
        if self.scans:
            np.savez_compressed(folder / f"{self.scenario}.scans.npz", **scans_arrays(self.scans))
        return json_path, csv_path


def scans_arrays(scans: tuple[LidarScan, ...]) -> dict[str, np.ndarray]:
    """The scans as arrays: ``time_s`` (N,), ``pose`` (N, 3) of the sensor's x, y (m) and
    yaw (rad), ``angles_rad`` (N, rays) world ray angles and ``ranges_m`` (N, rays)
    (``inf``: no return, ``nan``: closer than the scanner's minimum range)."""
    return {
        "time_s": np.array([scan.time_s for scan in scans]),
        "pose": np.array([[scan.x_m, scan.y_m, scan.yaw_rad] for scan in scans]).reshape(-1, 3),
        "angles_rad": np.array([scan.angles_rad for scan in scans]),
        "ranges_m": np.array([scan.ranges_m for scan in scans]),
    }
