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
from dataclasses import replace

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
from robot_nav.navigation.records import (
    KEPT,
    NO_PATH,
    NO_PROGRESS,
    PLAN_REASONS,
    YIELD,
    NavigationEnd,
    PlanRecord,
    RecoveryRecord,
    plan_record,
)
from robot_nav.navigation.recovery import BackUp, Recovery, start_recovery
from robot_nav.navigation.timing import PlanInbox, PlannerTimingParams
from robot_nav.navigation.yielding import YieldWatch
from robot_nav.outcomes import Outcome
from robot_nav.robot.footprint import Footprint
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sensors.people_tracker import Sighting

Cell = tuple[int, int]

__all__ = [
    "KEPT",
    "NO_PATH",
    "NO_PROGRESS",
    "PLAN_REASONS",
    "YIELD",
    "NavigationEnd",
    "Navigator",
    "PlanRecord",
    "RecoveryRecord",
    "nearest_free_cell",
    "plan_record",
]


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
    periodic rate while people are in view. ``timing``: how long a plan takes to arrive
    (``inbox`` holds the one on its way; :mod:`robot_nav.navigation.timing`)."""

    def __init__(
        self,
        params: NavigationParams,
        planner: GlobalPlanner,
        controller: Controller,
        goal_cell: Cell,
        costmap: LiveCostmap | None = None,
        scanning: bool = False,
        people_layer: PeopleLayer | None = None,
        timing: PlannerTimingParams | None = None,
    ) -> None:
        self.params = params
        self.inbox = PlanInbox(PlannerTimingParams() if timing is None else timing)
        self.planner = planner
        self.controller = controller
        self.goal_cell = goal_cell
        self.costmap = costmap
        self.scanning = scanning
        self.people_layer = people_layer
        self._layered_version = -1
        self._recoveries_used = 0
        self._yield_watch = YieldWatch(params, people_layer) if people_layer is not None else None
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
        """Begin an episode along its first plan (once it arrives: ``timing``)."""
        self._anchor = (time_s, pose.x_m, pose.y_m)
        self._last_plan_s = time_s
        if self.costmap is not None:
            self._checked_version = self._planned_version = self.costmap.version
        record = plan_record(time_s, "initial", path)
        if not self.inbox.hold(time_s, "initial", record, path.path_m):
            self._take(time_s, "initial", record, path.path_m)

    def _take(self, time_s: float, reason: str, record: PlanRecord, path_m: np.ndarray | None) -> bool:
        """Record a plan that has arrived and follow its path (a periodic one keeps the path
        followed where it goes back to a spot given up as blocked); whether it found one."""
        if path_m is None:
            self.plans.append(record)
            return False
        if reason == "periodic" and self._returns_to_abandoned(path_m):
            self.plans.append(replace(record, detail=KEPT))
            return True
        if reason == "recovery":  # the recovery cleared or waited: start afresh
            self._given_up.forget()
        self.plans.append(record)
        self._follow(path_m)
        return True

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
        arrived = self.inbox.arrived(time_s)
        if arrived is not None and not self._take(time_s, arrived.reason, arrived.record, arrived.path_m):
            return self._recover(time_s, pose, NO_PATH) or STOP
        waiting = not len(self.path_m)  # for the first plan: hold still, sensing meanwhile
        if not self.params.replanning or self.costmap is None:
            return STOP if waiting else self.controller.command(pose, measured, dt_s)
        if not waiting:
            self._progress.advance(pose, self.params.max_robot_pose_search_dist_m)
        if scan is not None:
            self.scans_taken += 1
            people_rays = None if sighting is None or self.people_layer is None else ~sighting.rays
            self.costmap.update((scan.x_m, scan.y_m), scan.angles_rad, scan.ranges_m, people_rays)
            if self.people_layer is not None and sighting is not None:
                self.people_layer.update(sighting.people)
                self._layered_version = self.costmap.version
        if waiting:
            return STOP
        if self._recovery is not None:
            step = self._recovery.command(time_s, pose, self.scans_taken)
            if step is not None:
                return step
            self._recovery = None
            self._anchor = (time_s, pose.x_m, pose.y_m)
            if not self._replan(time_s, pose, "recovery"):
                return self._recover(time_s, pose, NO_PATH) or STOP
        elif self.inbox.pending is None and self.costmap.version != self._checked_version:
            self._checked_version = self.costmap.version
            blocking_m = self._blocking_points()
            if len(blocking_m):
                self._given_up.remember(blocking_m)
                if not self._replan(time_s, pose, "blocked"):
                    return self._recover(time_s, pose, NO_PATH) or STOP
        if (
            self._recovery is None
            and self.inbox.pending is None
            and (self.costmap.version != self._planned_version or self._people_in_view())
            and time_s + 1e-9 >= self._last_plan_s + 1.0 / self.params.replan_rate_hz
            and not self._replan(time_s, pose, "periodic")
        ):
            return self._recover(time_s, pose, NO_PATH) or STOP
        watch = self._yield_watch
        if self._recovery is None and watch is not None and watch.due(time_s, pose, self._last_linear_mps):
            return self._yield_to_people(time_s, pose)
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

    def _yield_to_people(self, time_s: float, pose: Pose2D) -> VelocityCommand:
        """Start backing off to let people by (:mod:`robot_nav.navigation.yielding`);
        its first command."""
        assert self.people_layer is not None
        params = self.params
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

    def _follow(self, path_m: np.ndarray) -> None:
        self.path_m = path_m
        self.controller.set_path(path_m)
        # static mode checks nothing along the path
        sample_step_m = None if self.costmap is None else self.costmap.grid.spec.resolution_m / 2.0
        self._progress.follow(path_m, sample_step_m)

    def _replan(self, time_s: float, pose: Pose2D, reason: str) -> bool:
        """Plan from the robot to the goal on the live costmap; follow the new path when
        one is found (once it arrives: ``timing``). Returns False when none was found and
        the plan took no time, True otherwise."""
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
            return self.inbox.hold(time_s, reason, record, None) or self._take(time_s, reason, record, None)
        path_m = np.vstack([[pose.x_m, pose.y_m], path.path_m])
        record = plan_record(time_s, reason, GlobalPath(path.route, path_m, work_clock() - begin))
        return self.inbox.hold(time_s, reason, record, path_m) or self._take(time_s, reason, record, path_m)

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
