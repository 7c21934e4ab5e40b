"""Recovery behaviours in Nav2's spirit: clear the obstacle layer, wait, spin, back up.

Each behaviour is started at a sim time and pose, then asked for a command at every
control tick until it says it is done (it returns None). None of them drives into a
cell the live costmap calls lethal or inscribed: spinning sweeps nothing for a round
robot, and backing up stops short of such a cell. Given the robot's footprint (a robot
that is not round), spinning and backing up instead stop where the
footprint, turned or moved on by :data:`CHECK_CELLS` cells, would overlap a lethal or
unknown cell (:func:`~robot_nav.control.footprint_check.arc_collision`).
"""

from __future__ import annotations

import math
from typing import Protocol

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.control.footprint_check import arc_collision
from robot_nav.costmap.inflation import INSCRIBED, NO_INFORMATION
from robot_nav.costmap.layers import LiveCostmap
from robot_nav.costmap.people_layer import PeopleLayer
from robot_nav.geometry import Pose2D
from robot_nav.navigation.params import NavigationParams
from robot_nav.robot.footprint import Footprint

BEHAVIOURS = ("clear", "wait", "spin", "backup")
"""The recovery behaviours, in the order they take turns."""
CHECK_CELLS = 2.0
"""How far ahead a recovery checks its motion, in costmap cells (of travel backing up, of
the footprint's farthest point spinning)."""


def _footprint_blocked(
    costmap: LiveCostmap | PeopleLayer, pose: Pose2D, command: VelocityCommand, footprint: Footprint
) -> bool:
    """Whether ``footprint`` moving by ``command`` from ``pose`` would overlap a lethal or
    unknown cell within :data:`CHECK_CELLS` cells of motion (the current pose left out:
    a robot overlapping a cell now may move out of it)."""
    reach_m = CHECK_CELLS * costmap.costmap.spec.resolution_m
    speed_mps = abs(command.linear_mps) or abs(command.angular_radps) * footprint.circumscribed_radius_m
    horizon_s = reach_m / speed_mps + 1e-9  # the pose at the reach included
    return arc_collision(costmap.costmap, pose, command, footprint, horizon_s, include_current=False).collides


class Recovery(Protocol):
    """A running recovery behaviour."""

    name: str

    def command(self, time_s: float, pose: Pose2D, scans_taken: int) -> VelocityCommand | None:
        """The command for the next tick, or None when the behaviour is done."""
        ...


class ClearAround:
    """Clear the obstacle layer around the robot, then stand still until a new scan has
    been taken (so the replan that follows sees what is really there); without a
    scanner, done at once."""

    name = "clear"

    def __init__(
        self, costmap: LiveCostmap, pose: Pose2D, reset_distance_m: float, scans_taken: int, scanning: bool
    ) -> None:
        costmap.clear_around(pose.x_m, pose.y_m, reset_distance_m)
        self._scans_at_start = scans_taken
        self._scanning = scanning

    def command(self, time_s: float, pose: Pose2D, scans_taken: int) -> VelocityCommand | None:
        return STOP if self._scanning and scans_taken <= self._scans_at_start else None


class Wait:
    """Stand still for a while."""

    name = "wait"

    def __init__(self, time_s: float, duration_s: float) -> None:
        self._until_s = time_s + duration_s

    def command(self, time_s: float, pose: Pose2D, scans_taken: int) -> VelocityCommand | None:
        return STOP if time_s + 1e-9 < self._until_s else None


class Spin:
    """Turn in place, counter-clockwise, by an angle (given up after twice the time it
    should take)."""

    name = "spin"

    def __init__(
        self,
        time_s: float,
        pose: Pose2D,
        angle_rad: float,
        speed_radps: float,
        costmap: LiveCostmap | None = None,
        footprint: Footprint | None = None,
    ) -> None:
        self._costmap = costmap
        self._footprint = footprint
        self._angle_rad = angle_rad
        self._speed_radps = speed_radps
        self._turned_rad = 0.0
        self._last_yaw_rad = pose.yaw_rad
        self._give_up_s = time_s + 2.0 * angle_rad / speed_radps + 1.0

    def command(self, time_s: float, pose: Pose2D, scans_taken: int) -> VelocityCommand | None:
        step = math.remainder(pose.yaw_rad - self._last_yaw_rad, 2.0 * math.pi)
        self._turned_rad += abs(step)
        self._last_yaw_rad = pose.yaw_rad
        remaining_rad = self._angle_rad - self._turned_rad
        if remaining_rad <= 0.02 or time_s >= self._give_up_s:
            return None
        command = VelocityCommand(0.0, min(self._speed_radps, max(0.3, 2.0 * remaining_rad)))
        footprint, costmap = self._footprint, self._costmap
        if (
            footprint is not None
            and costmap is not None
            and _footprint_blocked(costmap, pose, command, footprint)
        ):
            return None
        return command


class BackUp:
    """Drive straight backwards by a distance, stopping early where the costmap (the
    live costmap, or the people layer over it) shows a lethal, inscribed or unknown cell
    within ``check_m`` behind the robot."""

    name = "backup"

    def __init__(
        self,
        time_s: float,
        pose: Pose2D,
        costmap: LiveCostmap | PeopleLayer,
        distance_m: float,
        speed_mps: float,
        footprint: Footprint | None = None,
    ) -> None:
        self._footprint = footprint
        self._start = pose
        self._distance_m = distance_m
        self._speed_mps = speed_mps
        self._costmap = costmap
        self._check_m = 2.0 * costmap.grid.spec.resolution_m
        self._give_up_s = time_s + 2.0 * distance_m / speed_mps + 1.0

    def command(self, time_s: float, pose: Pose2D, scans_taken: int) -> VelocityCommand | None:
        travelled_m = math.hypot(pose.x_m - self._start.x_m, pose.y_m - self._start.y_m)
        if travelled_m >= self._distance_m or time_s >= self._give_up_s or self._blocked_behind(pose):
            return None
        return VelocityCommand(-self._speed_mps, 0.0)

    def _blocked_behind(self, pose: Pose2D) -> bool:
        if self._footprint is not None:
            return _footprint_blocked(
                self._costmap, pose, VelocityCommand(-self._speed_mps, 0.0), self._footprint
            )
        costmap = self._costmap.costmap
        resolution_m = costmap.spec.resolution_m
        steps = max(1, math.ceil(self._check_m / resolution_m))
        for step in range(1, steps + 1):
            back_m = step * self._check_m / steps
            x_m = pose.x_m - back_m * math.cos(pose.yaw_rad)
            y_m = pose.y_m - back_m * math.sin(pose.yaw_rad)
            if costmap.cell_value(costmap.cost, x_m, y_m, NO_INFORMATION) >= INSCRIBED:
                return True
        return False


def start_recovery(
    index: int,
    time_s: float,
    pose: Pose2D,
    costmap: LiveCostmap,
    params: NavigationParams,
    scans_taken: int,
    scanning: bool,
    footprint: Footprint | None = None,
) -> Recovery:
    """Start the ``index``-th recovery of an episode (behaviours take turns in
    :data:`BEHAVIOURS` order); ``scanning``: whether a scanner takes scans; ``footprint``:
    the footprint spinning and backing up check (None: the round robot's checks)."""
    name = BEHAVIOURS[index % len(BEHAVIOURS)]
    if name == "clear":
        return ClearAround(costmap, pose, params.reset_distance_m, scans_taken, scanning)
    if name == "wait":
        return Wait(time_s, params.wait_duration_s)
    if name == "spin":
        return Spin(time_s, pose, params.spin_dist_rad, params.spin_speed_radps, costmap, footprint)
    return BackUp(time_s, pose, costmap, params.backup_dist_m, params.backup_speed_mps, footprint)
