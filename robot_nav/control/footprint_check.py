"""Footprint collision checks against a costmap, with the semantics of Nav2's
``FootprintCollisionChecker`` and regulated pure pursuit's collision checker.

The footprint's outline is laid down in the grid at a pose: each edge, from the cell of
one vertex to the cell of the next, is rasterised as a Bresenham line, and the footprint
**collides** when one of those cells is :data:`~robot_nav.costmap.LETHAL` (or
:data:`~robot_nav.costmap.NO_INFORMATION`, unless unknown space may be driven), or a
vertex lies off the grid (Nav2's ``footprintCost`` is lethal there). Only the outline is
tested, as in Nav2: a motion checked in steps of at most a cell meets an obstacle with
the outline before the obstacle can be inside it.

Along a commanded arc (a velocity command held) the poses are projected as Nav2's
``isCollisionImminent`` does: every ``resolution / |v|`` seconds, or when turning in
place (``|v| < 0.01`` m/s) every ``2 sin(resolution / 2 / r) / |w|`` seconds (``r`` the
circumscribed radius: its farthest point moves one cell), the pose advanced by an Euler
step, from the current pose up to the time horizon (Nav2's
``max_allowed_time_to_collision_up_to_carrot``) and no farther from the start than a
distance limit (the carrot's distance).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from robot_nav.control.base import VelocityCommand
from robot_nav.costmap.inflation import LETHAL, Costmap
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.robot.footprint import Footprint

MIN_LINEAR_MPS = 0.01
"""Below this forward speed a command that turns counts as turning in place (Nav2's)."""
MIN_ANGULAR_RADPS = 0.01
"""A command slower than :data:`MIN_LINEAR_MPS` and this turn rate does not move: only
the current pose is checked."""


@dataclass(frozen=True)
class ArcCheck:
    """The outcome of checking a footprint along an arc: ``collision_time_s`` is the time
    of the first projected pose whose footprint collides (0: the current pose), None when
    none does; ``poses_checked`` counts the poses tested (the current one included)."""

    collision_time_s: float | None
    poses_checked: int

    @property
    def collides(self) -> bool:
        """Whether a pose along the arc collides."""
        return self.collision_time_s is not None


@numba.njit(cache=True)
def _outline_collides(cost, origin_x_m, origin_y_m, resolution_m, xs_m, ys_m, unknown_collides):  # type: ignore[no-untyped-def]
    """Whether the polygon of world vertices (xs_m, ys_m) collides in ``cost``: a vertex
    off the grid, or a cell of an edge's Bresenham line lethal (or unknown, when
    ``unknown_collides``)."""
    rows, cols = cost.shape
    count = len(xs_m)
    vertex_cols = np.empty(count, dtype=np.int64)
    vertex_rows = np.empty(count, dtype=np.int64)
    for i in range(count):
        col = math.floor((xs_m[i] - origin_x_m) / resolution_m)
        row = math.floor((ys_m[i] - origin_y_m) / resolution_m)
        if not (0 <= row < rows and 0 <= col < cols):
            return True
        vertex_cols[i] = col
        vertex_rows[i] = row
    for i in range(count):
        col, row = vertex_cols[i], vertex_rows[i]
        end_col, end_row = vertex_cols[(i + 1) % count], vertex_rows[(i + 1) % count]
        step_col = 1 if end_col > col else -1
        step_row = 1 if end_row > row else -1
        span_col, span_row = abs(end_col - col), abs(end_row - row)
        error = span_col - span_row
        while True:
            value = cost[row, col]
            if value == LETHAL or (unknown_collides and value > LETHAL):
                return True
            if col == end_col and row == end_row:
                break
            doubled = 2 * error
            if doubled >= -span_row:
                error -= span_row
                col += step_col
            if doubled <= span_col:
                error += span_col
                row += step_row
    return False


@numba.njit(cache=True)
def _first_collision(  # type: ignore[no-untyped-def]
    cost,
    origin_x_m,
    origin_y_m,
    resolution_m,
    outline_x_m,
    outline_y_m,
    x_m,
    y_m,
    yaw_rad,
    linear_mps,
    angular_radps,
    step_s,
    horizon_s,
    max_distance_m,
    unknown_collides,
    first_pose,
):
    """The index of the first pose along the arc whose footprint collides (pose 0 the
    current one, pose k after k steps of ``step_s``; poses from ``first_pose`` on, while
    ``k * step_s`` is below ``horizon_s`` and within ``max_distance_m`` of the start) or
    -1, and how many poses were checked."""
    count = len(outline_x_m)
    xs = np.empty(count)
    ys = np.empty(count)
    x, y, yaw = x_m, y_m, yaw_rad
    k = 0
    while True:
        cos_yaw, sin_yaw = math.cos(yaw), math.sin(yaw)
        for i in range(count):
            xs[i] = x + outline_x_m[i] * cos_yaw - outline_y_m[i] * sin_yaw
            ys[i] = y + outline_x_m[i] * sin_yaw + outline_y_m[i] * cos_yaw
        if k >= first_pose and _outline_collides(
            cost, origin_x_m, origin_y_m, resolution_m, xs, ys, unknown_collides
        ):
            return k, k + 1 - first_pose
        if step_s <= 0.0 or (k + 1) * step_s >= horizon_s:
            return -1, max(0, k + 1 - first_pose)
        x += step_s * linear_mps * math.cos(yaw)
        y += step_s * linear_mps * math.sin(yaw)
        yaw += step_s * angular_radps
        if math.hypot(x - x_m, y - y_m) > max_distance_m:
            return -1, max(0, k + 1 - first_pose)
        k += 1


def footprint_collides(
    costmap: Costmap, pose: Pose2D, footprint: Footprint, unknown_collides: bool = True
) -> bool:
    """Whether ``footprint`` with the base at ``pose`` collides in ``costmap`` (see the
    module docstring); ``unknown_collides`` False lets it overlap unknown cells."""
    return arc_collision(
        costmap, pose, VelocityCommand(0.0, 0.0), footprint, 0.0, unknown_collides=unknown_collides
    ).collides


def projection_step_s(command: VelocityCommand, footprint: Footprint, resolution_m: float) -> float:
    """The time between projected poses for ``command`` (module docstring); 0 for a
    command that does not move."""
    linear, angular = abs(command.linear_mps), abs(command.angular_radps)
    if linear < MIN_LINEAR_MPS:
        if angular <= MIN_ANGULAR_RADPS:
            return 0.0
        radius_m = footprint.circumscribed_radius_m
        return 2.0 * math.sin(min(1.0, resolution_m / 2.0 / radius_m)) / angular
    return resolution_m / linear


def arc_collision(
    costmap: Costmap,
    pose: Pose2D,
    command: VelocityCommand,
    footprint: Footprint,
    horizon_s: float,
    max_distance_m: float = math.inf,
    unknown_collides: bool = True,
    include_current: bool = True,
) -> ArcCheck:
    """Check ``footprint`` along the arc ``command`` drives from ``pose`` for up to
    ``horizon_s`` seconds and ``max_distance_m`` from the start, as the module docstring
    says; the current pose first unless ``include_current`` is False (a recovery moving
    out of an overlap it is in).

    Raises ParameterError for a negative or non-finite horizon or a negative distance.
    """
    if not (math.isfinite(horizon_s) and horizon_s >= 0.0) or not max_distance_m >= 0.0:
        raise ParameterError(
            f"footprint check: horizon_s and max_distance_m must be >= 0, "
            f"got {horizon_s} and {max_distance_m}"
        )
    spec = costmap.spec
    outline = footprint.vertices_m()
    step_s = projection_step_s(command, footprint, spec.resolution_m)
    index, checked = _first_collision(
        cost=costmap.cost,
        origin_x_m=float(spec.origin_x_m),
        origin_y_m=float(spec.origin_y_m),
        resolution_m=float(spec.resolution_m),
        outline_x_m=np.ascontiguousarray(outline[:, 0]),
        outline_y_m=np.ascontiguousarray(outline[:, 1]),
        x_m=float(pose.x_m),
        y_m=float(pose.y_m),
        yaw_rad=float(pose.yaw_rad),
        linear_mps=float(command.linear_mps),
        angular_radps=float(command.angular_radps),
        step_s=float(step_s),
        horizon_s=float(horizon_s),
        max_distance_m=float(max_distance_m),
        unknown_collides=bool(unknown_collides),
        first_pose=0 if include_current else 1,
    )
    return ArcCheck(None if index < 0 else index * step_s, int(checked))


def collision_horizon(
    command: VelocityCommand, carrot_m: float, max_time_s: float, min_check_dist_m: float
) -> tuple[float, float]:
    """How far a controller's footprint check looks along ``command``: (time horizon s,
    distance limit m). Driving, regulated pure pursuit's: ``max_time_s`` (Nav2's
    ``max_allowed_time_to_collision_up_to_carrot``) of travel, but at least
    ``min_check_dist_m`` and no farther than the carrot; turning in place (below
    :data:`MIN_LINEAR_MPS`), the turn for ``max_time_s`` where the centre stays."""
    linear = abs(command.linear_mps)
    if linear < MIN_LINEAR_MPS:
        return max_time_s, 0.0
    distance_m = min(carrot_m, max(linear * max_time_s, min_check_dist_m))
    return distance_m / linear, distance_m


@dataclass(frozen=True)
class PathCollision:
    """Where a footprint following a path first collides: the pose (its heading that of
    the segment driven, or on the way there turning in place at a vertex) and the index
    of the path segment (points ``segment`` to ``segment + 1``) it was on or turning to."""

    segment: int
    pose: Pose2D


@numba.njit(cache=True)
def _path_first_collision(  # type: ignore[no-untyped-def]
    cost,
    origin_x_m,
    origin_y_m,
    resolution_m,
    outline_x_m,
    outline_y_m,
    xs_m,
    ys_m,
    turn_step_rad,
    unknown_collides,
):
    """The first pose along the polyline (xs_m, ys_m) whose footprint collides: each
    segment driven at its own heading, sampled every half cell from its start to its
    end, and at every vertex the turn in place from the heading before to the next, in
    steps of ``turn_step_rad``. Returns (segment, x, y, yaw), segment -1 when none does."""
    count = len(outline_x_m)
    px = np.empty(count)
    py = np.empty(count)
    spacing_m = 0.5 * resolution_m
    heading = math.nan
    for segment in range(len(xs_m) - 1):
        x0, y0 = xs_m[segment], ys_m[segment]
        dx, dy = xs_m[segment + 1] - x0, ys_m[segment + 1] - y0
        length_m = math.hypot(dx, dy)
        if length_m <= 1e-9:
            continue
        target = math.atan2(dy, dx)
        turns = 0
        turn_rad = 0.0
        if not math.isnan(heading):
            turn_rad = math.atan2(math.sin(target - heading), math.cos(target - heading))
            turns = math.ceil(abs(turn_rad) / turn_step_rad)
        samples = max(1, math.ceil(length_m / spacing_m))
        for k in range(turns + samples + 1):
            if k < turns:
                yaw = heading + turn_rad * k / turns
                x, y = x0, y0
            else:
                yaw = target
                fraction = (k - turns) / samples
                x, y = x0 + fraction * dx, y0 + fraction * dy
            cos_yaw, sin_yaw = math.cos(yaw), math.sin(yaw)
            for i in range(count):
                px[i] = x + outline_x_m[i] * cos_yaw - outline_y_m[i] * sin_yaw
                py[i] = y + outline_x_m[i] * sin_yaw + outline_y_m[i] * cos_yaw
            if _outline_collides(cost, origin_x_m, origin_y_m, resolution_m, px, py, unknown_collides):
                return segment, x, y, yaw
        heading = target
    return -1, 0.0, 0.0, 0.0


def path_collision(
    costmap: Costmap, points_m: np.ndarray, footprint: Footprint, unknown_collides: bool = True
) -> PathCollision | None:
    """The first pose at which ``footprint``, following the polyline ``points_m`` (N, 2)
    at the path's heading, collides in ``costmap`` as :func:`footprint_collides` tests it
    (the controller's test): every segment driven at its own heading, sampled every half
    cell, and at every vertex the turn in place from one segment's heading to the next,
    in steps that move the footprint's farthest point at most a cell. The heading at the
    start is the first segment's (the turn onto it is the controller's). None: the
    footprint can follow the whole path. A path of one point checks nothing."""
    points = np.ascontiguousarray(np.asarray(points_m, dtype=np.float64).reshape(-1, 2))
    spec = costmap.spec
    outline = footprint.vertices_m()
    radius_m = max(footprint.circumscribed_radius_m, spec.resolution_m)
    turn_step_rad = 2.0 * math.asin(min(1.0, spec.resolution_m / 2.0 / radius_m))
    segment, x_m, y_m, yaw_rad = _path_first_collision(
        costmap.cost,
        float(spec.origin_x_m),
        float(spec.origin_y_m),
        float(spec.resolution_m),
        np.ascontiguousarray(outline[:, 0]),
        np.ascontiguousarray(outline[:, 1]),
        np.ascontiguousarray(points[:, 0]),
        np.ascontiguousarray(points[:, 1]),
        float(turn_step_rad),
        bool(unknown_collides),
    )
    if segment < 0:
        return None
    return PathCollision(int(segment), Pose2D(float(x_m), float(y_m), float(yaw_rad)))
