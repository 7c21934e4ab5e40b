"""The navigator: between the sensors and the controller in an episode's loop.

In ``static`` mode it hands the controller the episode's one plan and asks it for a
command at every tick. In ``replanning`` mode, at every tick it also updates the live
costmap with the lidar scan the episode took when one was due, replans at once when the
rest of the path crosses a lethal or inscribed cell, replans periodically while the costmap
changes (keeping the path it follows, while that is clear, when the new path goes back
where a path was given up as blocked: a far lidar mark that comes and goes does not swing
the robot between two routes), watches the robot's progress, and runs recovery behaviours when a replan finds
no path or the robot makes no progress; the episode ends ``no_path`` when no path is
found and no recovery is left.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robot_nav.control.base import STOP, Controller, VelocityCommand
from robot_nav.costmap.inflation import INSCRIBED
from robot_nav.costmap.layers import LiveCostmap
from robot_nav.costmap.people_layer import PeopleLayer
from robot_nav.errors import GoalOccupied, NoPathFound, OutOfBounds, StartOccupied
from robot_nav.geometry import Pose2D
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.kernel_clock import work_clock
from robot_nav.navigation.given_up import GivenUpSpots
from robot_nav.navigation.global_planner import GlobalPath, GlobalPlanner
from robot_nav.navigation.params import NavigationParams
from robot_nav.navigation.path_progress import PathProgress
from robot_nav.navigation.recovery import BackUp, Recovery, start_recovery
from robot_nav.outcomes import Outcome
from robot_nav.planning.postprocess import Path
from robot_nav.robot.footprint import Footprint
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sensors.people_tracker import Sighting

Cell = tuple[int, int]

PLAN_REASONS = ("initial", "periodic", "blocked", "recovery")
NO_PATH = "no path"
NO_PROGRESS = "no progress"
KEPT = "kept the current path"
"""The ``detail`` of a periodic plan that found a path but kept the one being followed:
the new path went back where the robot gave a path up as blocked (since its last
recovery)."""
YIELD = "yield"
"""The behaviour (listed with the recoveries) that backs off to let people by."""


@dataclass(frozen=True)
class PlanRecord:
    """One plan of an episode: when (sim time), why (:data:`PLAN_REASONS`), whether a path
    was found (else ``detail`` says why not), the nodes the search expanded (0 when it
    did not run: start or goal blocked), its wall time (``planning_wall_time_s``: search,
    post-processing and smoothing, kernel loading left out), the path's length (0 without)."""

    time_s: float
    reason: str
    found: bool
    nodes: int
    planning_wall_time_s: float
    length_m: float
    detail: str | None = None

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return dict(self.__dict__)


@dataclass(frozen=True)
class RecoveryRecord:
    """A recovery behaviour started at ``time_s`` at (x_m, y_m) because of ``trigger``
    (no path or no progress)."""

    time_s: float
    behaviour: str
    trigger: str
    x_m: float
    y_m: float

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return {
            "time_s": self.time_s,
            "behaviour": self.behaviour,
            "trigger": self.trigger,
            "position": [self.x_m, self.y_m],
        }


@dataclass(frozen=True)
class NavigationEnd:
    """The navigator ends the episode: ``outcome`` with ``reason``."""

    outcome: Outcome
    reason: str


def plan_record(time_s: float, reason: str, path: GlobalPath) -> PlanRecord:
    """The record of a plan that found a path."""
    length_m = Path(path.path_m).length_m
    nodes = path.route.plan.nodes_expanded
    return PlanRecord(time_s, reason, True, nodes, path.planning_wall_time_s, length_m)


def nearest_free_cell(grid: InflatedGrid, x_m: float, y_m: float, search_m: float) -> Cell | None:
    """The FREE cell whose centre is nearest to (x_m, y_m) within ``search_m`` rows and
    columns (ties: lowest row, then column), or None."""
    spec = grid.spec
    row, col = spec.world_to_cell(x_m, y_m)
    if grid.classes[row, col] == CellClass.FREE:
        return (row, col)
    reach = max(1, math.ceil(search_m / spec.resolution_m))
    row_lo, row_hi = max(0, row - reach), min(spec.rows, row + reach + 1)
    col_lo, col_hi = max(0, col - reach), min(spec.cols, col + reach + 1)
    rows, cols = np.nonzero(grid.classes[row_lo:row_hi, col_lo:col_hi] == CellClass.FREE)
    if len(rows) == 0:
        return None
    centres = spec.cells_to_world(np.column_stack([rows + row_lo, cols + col_lo]))
    best = int(np.argmin(np.hypot(centres[:, 0] - x_m, centres[:, 1] - y_m)))
    return (int(rows[best] + row_lo), int(cols[best] + col_lo))


class Navigator:
    """Runs one episode's navigation (see the module docstring). ``costmap`` is needed in
    replanning mode; ``scanning`` says whether a scanner feeds it (without one the
    costmap stays the map's, and recoveries wait for no scan). ``people_layer`` (in a
    world with people) holds the people each scan sees, over the live costmap: the
    controller's costmap; the planner plans on the live costmap with the people priced in
    but never blocking (a person in a doorway makes it dear, not closed), again at the
    periodic rate while people are in view."""

    def __init__(
        self,
        params: NavigationParams,
        planner: GlobalPlanner,
        controller: Controller,
        goal_cell: Cell,
        costmap: LiveCostmap | None = None,
        scanning: bool = False,
        people_layer: PeopleLayer | None = None,
    ) -> None:
        self.params = params
        self.planner = planner
        self.controller = controller
        self.goal_cell = goal_cell
        self.costmap = costmap
        self.scanning = scanning
        self.people_layer = people_layer
        self._layered_version = -1
        self._recoveries_used = 0
        self._crowded_since_s: float | None = None
        self._last_linear_mps = 0.0
        self.plans: list[PlanRecord] = []
        self.recoveries: list[RecoveryRecord] = []
        self.scans_taken = 0
        """Scans the navigator has been given this episode."""
        self.path_m = np.zeros((0, 2))
        self._recovery: Recovery | None = None
        self._checked_version = 0
        self._planned_version = 0
        self._last_plan_s = 0.0
        self._anchor: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self._progress = PathProgress()
        self._given_up = GivenUpSpots()

    def start(self, time_s: float, pose: Pose2D, path: GlobalPath) -> None:
        """Begin an episode along its first plan."""
        self.plans.append(plan_record(time_s, "initial", path))
        self._follow(time_s, path.path_m)
        self._anchor = (time_s, pose.x_m, pose.y_m)
        if self.costmap is not None:
            self._checked_version = self._planned_version = self.costmap.version

    def command(
        self,
        time_s: float,
        pose: Pose2D,
        measured: VelocityCommand,
        dt_s: float,
        scan: LidarScan | None = None,
        sighting: Sighting | None = None,
    ) -> VelocityCommand | NavigationEnd:
        """The command for the next tick, or the end of the episode; ``scan`` is the
        scan taken at this tick, if one was, and ``sighting`` what it saw of the people
        (static mode ignores both)."""
        if not self.params.replanning or self.costmap is None:
            return self.controller.command(pose, measured, dt_s)
        self._progress.advance(pose, self.params.max_robot_pose_search_dist_m)
        if scan is not None:
            self.scans_taken += 1
            people_rays = None if sighting is None or self.people_layer is None else ~sighting.rays
            self.costmap.update((scan.x_m, scan.y_m), scan.angles_rad, scan.ranges_m, people_rays)
            if self.people_layer is not None and sighting is not None:
                self.people_layer.update(sighting.people)
                self._layered_version = self.costmap.version
        if self._recovery is not None:
            step = self._recovery.command(time_s, pose, self.scans_taken)
            if step is not None:
                return step
            self._recovery = None
            self._anchor = (time_s, pose.x_m, pose.y_m)
            if not self._replan(time_s, pose, "recovery"):
                return self._recover(time_s, pose, NO_PATH) or STOP
        elif self.costmap.version != self._checked_version:
            self._checked_version = self.costmap.version
            blocking_m = self._blocking_points()
            if len(blocking_m):
                self._given_up.remember(blocking_m)
                if not self._replan(time_s, pose, "blocked"):
                    return self._recover(time_s, pose, NO_PATH) or STOP
        if (
            self._recovery is None
            and (self.costmap.version != self._planned_version or self._people_in_view())
            and time_s + 1e-9 >= self._last_plan_s + 1.0 / self.params.replan_rate_hz
            and not self._replan(time_s, pose, "periodic")
        ):
            return self._recover(time_s, pose, NO_PATH) or STOP
        if self._recovery is None and self.people_layer is not None:
            step = self._yield_to_people(time_s, pose)
            if step is not None:
                return step
        if self._no_progress(time_s, pose):
            step = self._recover(time_s, pose, NO_PROGRESS)
            if step is not None:
                return step
        if self.people_layer is not None and self._layered_version != self.costmap.version:
            self.people_layer.refresh()  # the live costmap changed under the people's marks
            self._layered_version = self.costmap.version
        command = self.controller.command(pose, measured, dt_s)
        self._last_linear_mps = command.linear_mps
        return command

    def _people_in_view(self) -> bool:
        """Whether the last scan saw people (who move: the path round them is planned
        again at the periodic rate while they are in view)."""
        return self.people_layer is not None and self.people_layer.last_seen.count > 0

    def _yield_to_people(self, time_s: float, pose: Pose2D) -> VelocityCommand | None:
        """Back off to let people by when the robot has stood still for ``yield_wait``
        with one of them within ``yield_distance`` of its footprint (see
        :class:`~robot_nav.navigation.params.NavigationParams`); the first command of the
        yield, or None."""
        assert self.people_layer is not None
        seen = self.people_layer.last_seen
        params = self.params
        close = False
        if seen.count and abs(self._last_linear_mps) < 0.02:
            footprint_m = self.people_layer.costmap.params.inscribed_radius_m
            gaps_m = np.hypot(seen.positions_m[:, 0] - pose.x_m, seen.positions_m[:, 1] - pose.y_m)
            close = bool((gaps_m - seen.radii_m - footprint_m <= params.yield_distance_m).any())
        if not close:
            self._crowded_since_s = None
            return None
        if self._crowded_since_s is None:
            self._crowded_since_s = time_s
        if time_s - self._crowded_since_s + 1e-9 < params.yield_wait_s:
            return None
        self._crowded_since_s = None
        self._recovery = BackUp(
            time_s,
            pose,
            self.people_layer,
            params.yield_backup_dist_m,
            params.yield_speed_mps,
            self._footprint(),
        )
        self.recoveries.append(RecoveryRecord(time_s, YIELD, "person", pose.x_m, pose.y_m))
        self._anchor = (time_s, pose.x_m, pose.y_m)
        return self._recovery.command(time_s, pose, self.scans_taken) or STOP

    def _footprint(self) -> Footprint | None:
        """The footprint the controller checks (its ``footprint``), which recoveries check
        too; None for a controller that checks none."""
        footprint = getattr(self.controller, "footprint", None)
        return footprint if isinstance(footprint, Footprint) else None

    def _follow(self, time_s: float, path_m: np.ndarray) -> None:
        self.path_m = path_m
        self.controller.set_path(path_m)
        self._last_plan_s = time_s
        # static mode checks nothing along the path
        sample_step_m = None if self.costmap is None else self.costmap.grid.spec.resolution_m / 2.0
        self._progress.follow(path_m, sample_step_m)

    def _replan(self, time_s: float, pose: Pose2D, reason: str) -> bool:
        """Plan from the robot to the goal on the live costmap; follow the new path when
        one is found. Returns whether one was."""
        assert self.costmap is not None
        begin = work_clock()
        grid, costmap = self.costmap.snapshot()
        if self.people_layer is not None:
            self.people_layer.price_people(costmap.cost)
        self._planned_version = self.costmap.version
        self._last_plan_s = time_s
        try:
            start_cell = nearest_free_cell(grid, pose.x_m, pose.y_m, grid.radius_m + grid.spec.resolution_m)
            if start_cell is None:
                raise StartOccupied("no free cell near the robot on the live costmap")
            path = self.planner.plan(grid, costmap, start_cell, self.goal_cell)
        except (NoPathFound, StartOccupied, GoalOccupied, OutOfBounds) as exc:
            nodes = getattr(exc, "nodes_expanded", None) or 0
            record = PlanRecord(time_s, reason, False, nodes, work_clock() - begin, 0.0, str(exc))
            self.plans.append(record)
            return False
        path_m = np.vstack([[pose.x_m, pose.y_m], path.path_m])
        record = plan_record(time_s, reason, GlobalPath(path.route, path_m, work_clock() - begin))
        if reason == "periodic" and self._returns_to_abandoned(path_m):
            self.plans.append(PlanRecord(**{**record.to_dict(), "detail": KEPT}))
            return True
        if reason == "recovery":  # the recovery cleared or waited: start afresh
            self._given_up.forget()
        self.plans.append(record)
        self._follow(time_s, path_m)
        return True

    def _returns_to_abandoned(self, path_m: np.ndarray) -> bool:
        """Whether ``path_m`` passes within the robot's inscribed radius of where a path
        was given up as blocked since the last recovery, while the path the robot
        follows is clear (Nav2 keeps its path unless the new one is clearly better or the
        current one is blocked)."""
        assert self.costmap is not None
        if len(self._blocking_points()):
            return False
        radius_m = self.costmap.costmap.params.inscribed_radius_m
        return self._given_up.near(path_m, radius_m, self.costmap.grid.spec.resolution_m / 2.0)

    def _blocking_points(self) -> np.ndarray:
        """The samples (K, 2) of the rest of the path, beyond the robot's inscribed
        radius, in lethal or inscribed cells of the live costmap (none: it is clear)."""
        assert self.costmap is not None
        skip_m = self.costmap.costmap.params.inscribed_radius_m
        ahead = self._progress.ahead(skip_m)
        if len(ahead) == 0:
            return ahead
        return ahead[self.costmap.costmap.costs_at_world(ahead) >= INSCRIBED]

    def _no_progress(self, time_s: float, pose: Pose2D) -> bool:
        since_s, x_m, y_m = self._anchor
        if math.hypot(pose.x_m - x_m, pose.y_m - y_m) >= self.params.required_movement_radius_m:
            self._anchor = (time_s, pose.x_m, pose.y_m)
            return False
        return time_s - since_s > self.params.movement_time_allowance_s

    def _recover(self, time_s: float, pose: Pose2D, trigger: str) -> VelocityCommand | NavigationEnd | None:
        """Start the next recovery behaviour and return its first command. With none
        left: the end of the episode when there is no path, else None (drive on)."""
        assert self.costmap is not None
        self._anchor = (time_s, pose.x_m, pose.y_m)
        if self._recoveries_used >= self.params.max_recoveries:
            if trigger == NO_PATH:
                last = self.plans[-1].detail or "no path"
                return NavigationEnd(
                    Outcome.NO_PATH, f"no path to the goal after {self._recoveries_used} recoveries: {last}"
                )
            return None
        self._recovery = start_recovery(
            self._recoveries_used,
            time_s,
            pose,
            self.costmap,
            self.params,
            self.scans_taken,
            self.scanning,
            self._footprint(),
        )
        self.recoveries.append(RecoveryRecord(time_s, self._recovery.name, trigger, pose.x_m, pose.y_m))
        self._recoveries_used += 1
        step = self._recovery.command(time_s, pose, self.scans_taken)
        return step if step is not None else STOP
