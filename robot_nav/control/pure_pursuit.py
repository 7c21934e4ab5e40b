"""Pure pursuit with Nav2-style regulation.

The geometry lives in pure functions (projection onto the path, the lookahead point,
curvature, speed regulation, rate limits); :class:`PurePursuitController` strings them
together and keeps the little state a controller needs (progress along the path and
the last command, for acceleration limits).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numba
import numpy as np

from robot_nav.control.base import VelocityCommand
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D, wrap_angle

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

    lookahead_m: float = 0.5
    lookahead_time_s: float | None = None
    min_lookahead_m: float = 0.3
    max_lookahead_m: float = 0.9
    max_speed_mps: float = 0.5
    max_angular_speed_radps: float = 1.5
    max_linear_accel_mps2: float = 0.8
    max_angular_accel_radps2: float = 4.0
    min_turn_radius_m: float = 0.8
    approach_distance_m: float = 0.6
    min_approach_speed_mps: float = 0.05
    rotate_threshold_rad: float = 0.9
    rotate_gain: float = 2.0
    corner_angle_rad: float = 0.35
    min_corner_lookahead_m: float = 0.12

    TOP_SPEED_KEY: ClassVar[str] = "max_speed"
    """The scenario key of the fastest forward speed this controller commands."""
    KEYS: ClassVar[dict[str, str]] = {
        "lookahead": "lookahead_m",
        "lookahead_time": "lookahead_time_s",
        "min_lookahead": "min_lookahead_m",
        "max_lookahead": "max_lookahead_m",
        "max_speed": "max_speed_mps",
        "max_angular_speed": "max_angular_speed_radps",
        "max_linear_accel": "max_linear_accel_mps2",
        "max_angular_accel": "max_angular_accel_radps2",
        "min_turn_radius": "min_turn_radius_m",
        "approach_distance": "approach_distance_m",
        "rotate_threshold": "rotate_threshold_rad",
        "corner_angle": "corner_angle_rad",
        "min_approach_speed": "min_approach_speed_mps",
        "rotate_gain": "rotate_gain",
        "min_corner_lookahead": "min_corner_lookahead_m",
    }
    """Scenario key -> field."""

    def __post_init__(self) -> None:
        positive = (
            "lookahead_m",
            "min_lookahead_m",
            "max_lookahead_m",
            "max_speed_mps",
            "min_corner_lookahead_m",
            "max_angular_speed_radps",
            "max_linear_accel_mps2",
            "max_angular_accel_radps2",
            "approach_distance_m",
            "rotate_gain",
        )
        for name in positive:
            value = getattr(self, name)
            if not (value > 0.0 and math.isfinite(value)):
                raise ParameterError(f"controller {name} must be a positive number, got {value}")
        if self.min_lookahead_m > self.max_lookahead_m:
            raise ParameterError("controller min_lookahead_m must not exceed max_lookahead_m")
        if self.lookahead_time_s is not None and not self.lookahead_time_s > 0.0:
            raise ParameterError(f"controller lookahead_time_s must be positive, got {self.lookahead_time_s}")


def project_onto_path(
    points: np.ndarray | list[list[float]],
    x_m: float,
    y_m: float,
    first_segment: int = 0,
    last_vertex: int | None = None,
) -> tuple[int, float]:
    """The segment index and fraction (0..1) of the point of ``points[first_segment :
    last_vertex + 1]`` (to the end by default) nearest to (x, y). Ties go to the earliest
    segment."""
    coords = _path_array(points)
    if not 0 <= first_segment < len(coords) - 1:
        raise ParameterError(f"first_segment {first_segment} is not a segment of a {len(coords)}-point path")
    end = len(coords) - 1 if last_vertex is None else min(last_vertex, len(coords) - 1)
    segment, fraction = _project(coords, x_m, y_m, first_segment, end)
    return int(segment), float(fraction)


def as_polyline(path_points_m: np.ndarray) -> np.ndarray:
    """``path_points_m`` as an (N, 2) float64 array, a one-point path doubled so that it
    has a segment (an empty one stays empty)."""
    points = np.asarray(path_points_m, dtype=np.float64).reshape(-1, 2)
    if len(points) == 1:
        points = np.vstack([points, points])
    return points


def arc_lengths(points: np.ndarray) -> np.ndarray:
    """The cumulative length of the polyline ``points`` at every vertex (0 at the first)."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])


def advance_on_path(
    points: np.ndarray, cumulative_m: np.ndarray, segment: int, x_m: float, y_m: float, search_dist_m: float
) -> tuple[int, float]:
    """Where (x, y) projects onto the polyline ``points`` (cumulative lengths
    ``cumulative_m``), searching from segment ``segment`` onwards no farther than
    ``search_dist_m`` along the path (at least one segment): the segment (clamped to the
    last one) and the fraction along it. A follower calls it every tick with the
    segment it returned last, so its progress never runs backwards."""
    coords = _path_array(points)
    if not 0 <= segment < len(coords) - 1:
        raise ParameterError(f"first_segment {segment} is not a segment of a {len(coords)}-point path")
    found, fraction = _advance(coords, cumulative_m, segment, x_m, y_m, search_dist_m)
    return int(found), float(fraction)


@numba.njit(cache=True)
def _advance(coords, cumulative_m, segment, x_m, y_m, search_dist_m):  # type: ignore[no-untyped-def]
    """Compiled :func:`advance_on_path` (the window by ``searchsorted(..., side="right")``
    on the cumulative lengths, then :func:`_project`), for a path already checked."""
    limit_m = cumulative_m[segment] + search_dist_m
    window_end = np.searchsorted(cumulative_m, limit_m, side="right")
    window_end = min(len(coords) - 1, max(window_end, segment + 1))
    found, fraction = _project(coords, x_m, y_m, segment, window_end)
    return min(found, len(coords) - 2), fraction


def _path_array(points: np.ndarray | list[list[float]]) -> np.ndarray:
    coords = np.asarray(points, dtype=np.float64)
    if coords.ndim != 2 or coords.shape[1] != 2 or len(coords) < 2:
        raise ParameterError(f"a path needs (N >= 2, 2) points, got shape {coords.shape}")
    return coords


@numba.njit(cache=True)
def _project(coords, x_m, y_m, first_segment, last_vertex):  # type: ignore[no-untyped-def]
    best_segment, best_fraction, best_distance_sq = first_segment, 0.0, math.inf
    for index in range(first_segment, last_vertex):
        x0, y0 = coords[index, 0], coords[index, 1]
        dx, dy = coords[index + 1, 0] - x0, coords[index + 1, 1] - y0
        length_sq = dx * dx + dy * dy
        fraction = 0.0
        if length_sq >= 1e-18:
            fraction = min(1.0, max(0.0, ((x_m - x0) * dx + (y_m - y0) * dy) / length_sq))
        near_x, near_y = x0 + fraction * dx - x_m, y0 + fraction * dy - y_m
        distance_sq = near_x * near_x + near_y * near_y
        if distance_sq < best_distance_sq:
            best_segment, best_fraction, best_distance_sq = index, fraction, distance_sq
    return best_segment, best_fraction


def lookahead_point(
    points: np.ndarray | list[list[float]],
    segment: int,
    fraction: float,
    x_m: float,
    y_m: float,
    lookahead_m: float,
) -> np.ndarray:
    """The first point on the path after the projection (segment, fraction) that lies
    ``lookahead_m`` from (x, y); the path's end if the whole rest is closer."""
    coords = _path_array(points)
    if not 0 <= segment < len(coords) - 1:
        raise ParameterError(f"segment {segment} is not a segment of a {len(coords)}-point path")
    point_x, point_y = _lookahead(coords, segment, fraction, x_m, y_m, lookahead_m)
    return np.array([point_x, point_y])


def lookahead_xy(
    points: np.ndarray, segment: int, fraction: float, x_m: float, y_m: float, lookahead_m: float
) -> tuple[float, float]:
    """:func:`lookahead_point` as a pair of floats, without its checks: ``points`` must be
    an (N >= 2, 2) float64 array (as :func:`as_polyline` makes) and ``segment`` one of
    its segments (a controller calls it every tick with its own checked path)."""
    return _lookahead(points, segment, fraction, x_m, y_m, lookahead_m)  # type: ignore[no-any-return]


@numba.njit(cache=True)
def _lookahead(coords, segment, fraction, x_m, y_m, lookahead_m):  # type: ignore[no-untyped-def]
    x0, y0, x1, y1 = coords[segment, 0], coords[segment, 1], coords[segment + 1, 0], coords[segment + 1, 1]
    begin_x, begin_y = x0 + fraction * (x1 - x0), y0 + fraction * (y1 - y0)
    radius_sq = lookahead_m * lookahead_m
    for index in range(segment, len(coords) - 1):
        if index > segment:
            begin_x, begin_y = coords[index, 0], coords[index, 1]
        end_x, end_y = coords[index + 1, 0], coords[index + 1, 1]
        dx, dy = end_x - begin_x, end_y - begin_y
        a = dx * dx + dy * dy
        if a < 1e-18:
            continue
        offset_x, offset_y = begin_x - x_m, begin_y - y_m
        b = 2.0 * (offset_x * dx + offset_y * dy)
        c = offset_x * offset_x + offset_y * offset_y - radius_sq
        disc = b * b - 4.0 * a * c
        if disc < 0.0:
            continue
        t = (-b + math.sqrt(disc)) / (2.0 * a)  # where the segment leaves the circle
        if 0.0 <= t <= 1.0:
            return begin_x + t * dx, begin_y + t * dy
    return coords[-1, 0], coords[-1, 1]


def turn_angles(points: np.ndarray) -> np.ndarray:
    """Absolute turn (rad) at every vertex of a polyline; 0 at both ends."""
    angles = np.zeros(len(points))
    if len(points) < 3:
        return angles
    segments = np.diff(points, axis=0)
    headings = np.arctan2(segments[:, 1], segments[:, 0])
    angles[1:-1] = np.abs(wrap_angle(np.diff(headings)))
    return angles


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


def to_robot_frame(pose: Pose2D, point: np.ndarray) -> tuple[float, float]:
    """World point expressed in the robot frame (x forward, y left)."""
    dx, dy = point[0] - pose.x_m, point[1] - pose.y_m
    cos_yaw, sin_yaw = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    return (cos_yaw * dx + sin_yaw * dy, -sin_yaw * dx + cos_yaw * dy)


def curvature(x_m: float, y_m: float) -> float:
    """Pure-pursuit curvature ``2 y / L^2`` towards a robot-frame point (x, y)."""
    distance_sq = x_m * x_m + y_m * y_m
    return 0.0 if distance_sq < 1e-18 else 2.0 * y_m / distance_sq


def regulated_speed(kappa: float, distance_to_goal_m: float, params: PurePursuitParams) -> float:
    """Linear speed after the curvature and approach regulations."""
    speed = params.max_speed_mps
    radius = math.inf if abs(kappa) < 1e-9 else 1.0 / abs(kappa)
    if radius < params.min_turn_radius_m:
        speed *= radius / params.min_turn_radius_m
    if distance_to_goal_m < params.approach_distance_m:
        speed *= distance_to_goal_m / params.approach_distance_m
    return max(speed, params.min_approach_speed_mps)


def rate_limited(target: float, current: float, max_rate: float, dt_s: float) -> float:
    """``target`` moved towards from ``current`` by at most ``max_rate * dt_s``."""
    step = max_rate * dt_s
    return current + min(max(target - current, -step), step)


def lookahead_distance(params: PurePursuitParams, speed_mps: float) -> float:
    """Fixed or velocity-scaled lookahead distance."""
    if params.lookahead_time_s is None:
        return params.lookahead_m
    return min(max(abs(speed_mps) * params.lookahead_time_s, params.min_lookahead_m), params.max_lookahead_m)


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

    def _target(self, pose: Pose2D) -> tuple[np.ndarray, float]:
        window_end = min(len(self._points), self._segment + PROJECTION_WINDOW_SEGMENTS)
        segment, fraction = project_onto_path(self._points, pose.x_m, pose.y_m, self._segment, window_end)
        self._segment = min(segment, len(self._points) - 2)
        lookahead = corner_limited_lookahead(
            self._points,
            self._angles,
            self._segment,
            pose.x_m,
            pose.y_m,
            lookahead_distance(self.params, self._last.linear_mps),
            self.params,
        )
        target = lookahead_point(self._points, self._segment, fraction, pose.x_m, pose.y_m, lookahead)
        goal_x, goal_y = self._points[-1]
        return target, math.hypot(goal_x - pose.x_m, goal_y - pose.y_m)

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
        linear = rate_limited(linear, self._last.linear_mps, params.max_linear_accel_mps2, dt_s)
        angular = rate_limited(angular, self._last.angular_radps, params.max_angular_accel_radps2, dt_s)
        self._last = VelocityCommand(linear, angular)
        return self._last
