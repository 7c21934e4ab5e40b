"""Pure pursuit with Nav2-style regulation.

The path geometry (projection onto the path, the lookahead point, turn angles) is
:mod:`robot_nav.geometry.path`'s, the curvature, lookahead distance and rate limits
:mod:`robot_nav.control.pursuit`'s (both controllers share them); this module adds the
corner rule and the speed regulation of the first slice, and
:class:`PurePursuitController` strings them together and keeps the little state a
controller needs (progress along the path and the last command, for acceleration
limits). The names once defined here stay importable from here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from robot_nav.config.params import check, param
from robot_nav.control.base import VelocityCommand
from robot_nav.control.pursuit import curvature, lookahead_distance, rate_limited
from robot_nav.errors import field_error
from robot_nav.geometry import Pose2D, to_robot_frame
from robot_nav.geometry.path import (
    advance_on_path,
    arc_lengths,
    as_polyline,
    lookahead_point,
    project_onto_path,
    turn_angles,
)

__all__ = [
    "PROJECTION_WINDOW_SEGMENTS",
    "PurePursuitController",
    "PurePursuitParams",
    "advance_on_path",
    "arc_lengths",
    "as_polyline",
    "corner_limited_lookahead",
    "curvature",
    "lookahead_distance",
    "lookahead_point",
    "project_onto_path",
    "rate_limited",
    "regulated_speed",
    "to_robot_frame",
    "turn_angles",
]

PROJECTION_WINDOW_SEGMENTS = 8
"""How many path segments, from the one the robot was last projected onto, the
:class:`PurePursuitController` searches each tick for the robot's projection (so its
progress never jumps to a far part of a path that passes close by). The first slice's
fixed window, counted in segments; the regulated controller's is Nav2's
``max_robot_pose_search_dist``, in metres."""


@dataclass(frozen=True)
class PurePursuitParams:
    """Parameters of the pure-pursuit controller.

    Lookahead: fixed ``lookahead_m``, or, if ``lookahead_time_s`` is set, the current
    speed times that time clamped to [``min_lookahead_m``, ``max_lookahead_m``].
    Speed: at most ``max_speed_mps``; scaled by ``turn_radius / min_turn_radius_m`` on
    curves tighter than ``min_turn_radius_m``; scaled by ``distance / approach_distance_m``
    near the goal (never below ``min_approach_speed_mps``). The robot turns in place
    while the heading error to the lookahead point exceeds ``rotate_threshold_rad``.
    Corners: where the path turns by more than ``corner_angle_rad`` at the next vertex,
    the lookahead shrinks to the distance to that vertex (not below
    ``min_corner_lookahead_m``), so the robot drives to the corner instead of cutting it.
    """

    lookahead_m: float = param(
        0.5, yaml="lookahead", unit="m", gt=0, doc="the carrot's distance along the path (fixed lookahead)"
    )
    lookahead_time_s: float | None = param(
        None,
        yaml="lookahead_time",
        unit="s",
        gt=0,
        doc="speed-scaled lookahead: speed times this time (null: fixed)",
    )
    min_lookahead_m: float = param(
        0.3, yaml="min_lookahead", unit="m", gt=0, doc="the shortest speed-scaled lookahead"
    )
    max_lookahead_m: float = param(
        0.9, yaml="max_lookahead", unit="m", gt=0, doc="the longest speed-scaled lookahead"
    )
    max_speed_mps: float = param(0.5, yaml="max_speed", unit="m/s", gt=0, doc="the top speed")
    max_angular_speed_radps: float = param(
        1.5, yaml="max_angular_speed", unit="rad/s", gt=0, doc="the fastest turn rate"
    )
    max_linear_accel_mps2: float = param(
        0.8, yaml="max_linear_accel", unit="m/s^2", gt=0, doc="linear acceleration limit"
    )
    max_angular_accel_radps2: float = param(
        4.0, yaml="max_angular_accel", unit="rad/s^2", gt=0, doc="angular acceleration limit"
    )
    min_turn_radius_m: float = param(
        0.8, yaml="min_turn_radius", unit="m", doc="curves tighter than this slow the robot"
    )
    approach_distance_m: float = param(
        0.6, yaml="approach_distance", unit="m", gt=0, doc="slow down over this last stretch to the goal"
    )
    min_approach_speed_mps: float = param(
        0.05, yaml="min_approach_speed", unit="m/s", doc="the slowest speed near the goal"
    )
    rotate_threshold_rad: float = param(
        0.9,
        yaml="rotate_threshold",
        unit="rad",
        doc="turn in place while the heading error to the carrot exceeds this",
    )
    rotate_gain: float = param(2.0, gt=0, doc="turn rate per radian of heading error")
    corner_angle_rad: float = param(
        0.35,
        yaml="corner_angle",
        unit="rad",
        doc="a turn of the path sharper than this is a corner to drive to",
    )
    min_corner_lookahead_m: float = param(
        0.12, yaml="min_corner_lookahead", unit="m", gt=0, doc="the shortest lookahead at a corner"
    )

    TOP_SPEED_KEY: ClassVar[str] = "max_speed"
    """The scenario key of the fastest forward speed this controller commands."""

    def __post_init__(self) -> None:
        check(self)
        if self.min_lookahead_m > self.max_lookahead_m:
            raise field_error(type(self), "min_lookahead_m", "must not exceed max_lookahead_m")


def corner_limited_lookahead(
    points: np.ndarray,
    angles: np.ndarray,
    segment: int,
    x_m: float,
    y_m: float,
    lookahead_m: float,
    params: PurePursuitParams,
) -> float:
    """``lookahead_m``, shortened to the distance to the next vertex when that vertex is a
    corner sharper than ``params.corner_angle_rad``."""
    vertex = segment + 1
    if vertex >= len(points) - 1 or angles[vertex] <= params.corner_angle_rad:
        return lookahead_m
    to_vertex = math.hypot(points[vertex, 0] - x_m, points[vertex, 1] - y_m)
    return max(params.min_corner_lookahead_m, min(lookahead_m, to_vertex))


def regulated_speed(kappa: float, distance_to_goal_m: float, params: PurePursuitParams) -> float:
    """Linear speed after the curvature and approach regulations."""
    speed = params.max_speed_mps
    radius = math.inf if abs(kappa) < 1e-9 else 1.0 / abs(kappa)
    if radius < params.min_turn_radius_m:
        speed *= radius / params.min_turn_radius_m
    if distance_to_goal_m < params.approach_distance_m:
        speed *= distance_to_goal_m / params.approach_distance_m
    return max(speed, params.min_approach_speed_mps)


class PurePursuitController:
    """Follows a polyline with the first slice's pure pursuit (corner-aware lookahead,
    rotation in place without hysteresis, rate limits on its own last command, no
    costmap). See :class:`PurePursuitParams`; kept as the baseline the regulated pure
    pursuit is measured against."""

    name = "pure_pursuit"

    def __init__(self, params: PurePursuitParams | None = None) -> None:
        self.params = params or PurePursuitParams()
        self.stop_reason: str | None = None
        self.set_path(np.zeros((1, 2)))
        self.reset()

    def reset(self) -> None:
        """Forget the last command (a new episode)."""
        self._last = VelocityCommand(0.0, 0.0)

    def set_path(self, path_points_m: np.ndarray) -> None:
        """Follow ``path_points_m`` ((N, 2), N >= 1) from its beginning; the last command
        (the motion state) is kept."""
        points = as_polyline(path_points_m)
        self._points = points
        self._angles = turn_angles(points)
        self._segment = 0

    def _target(self, pose: Pose2D) -> tuple[tuple[float, float], float]:
        window_end = min(len(self._points), self._segment + PROJECTION_WINDOW_SEGMENTS)
        segment, fraction = project_onto_path(self._points, pose.x_m, pose.y_m, self._segment, window_end)
        self._segment = min(segment, len(self._points) - 2)
        lookahead = corner_limited_lookahead(
            self._points,
            self._angles,
            self._segment,
            pose.x_m,
            pose.y_m,
            self._lookahead_m(),
            self.params,
        )
        target = lookahead_point(self._points, self._segment, fraction, pose.x_m, pose.y_m, lookahead)
        goal_x, goal_y = self._points[-1]
        return target, math.hypot(goal_x - pose.x_m, goal_y - pose.y_m)

    def _lookahead_m(self) -> float:
        """The lookahead distance at the speed of the last command."""
        params = self.params
        return lookahead_distance(
            self._last.linear_mps,
            params.lookahead_m,
            params.lookahead_time_s,
            params.min_lookahead_m,
            params.max_lookahead_m,
        )

    def command(self, pose: Pose2D, measured: VelocityCommand, dt_s: float) -> VelocityCommand:
        """The rate-limited command for the next ``dt_s`` seconds (the limits apply to
        the last command; ``measured`` is not used)."""
        params = self.params
        target, distance_to_goal = self._target(pose)
        local_x, local_y = to_robot_frame(pose, target)
        heading_error = math.atan2(local_y, local_x)
        if abs(heading_error) > params.rotate_threshold_rad:
            linear = 0.0
            angular = math.copysign(
                min(params.max_angular_speed_radps, params.rotate_gain * abs(heading_error)), heading_error
            )
        else:
            kappa = curvature(local_x, local_y)
            linear = regulated_speed(kappa, distance_to_goal, params)
            angular = linear * kappa
            if abs(angular) > params.max_angular_speed_radps:
                scale = params.max_angular_speed_radps / abs(angular)
                linear, angular = linear * scale, angular * scale
        last = self._last
        linear_accel, angular_accel = params.max_linear_accel_mps2, params.max_angular_accel_radps2
        linear = rate_limited(linear, last.linear_mps, linear_accel, linear_accel, dt_s)
        angular = rate_limited(angular, last.angular_radps, angular_accel, angular_accel, dt_s)
        self._last = VelocityCommand(linear, angular)
        return self._last
