"""Path geometry on polylines, the one implementation the navigator and both controllers
use: a path as an (N, 2) float64 array, its cumulative and turn lengths, where a point
projects onto it, how far a follower has got along it and the lookahead point (carrot)
ahead of that.

The projection and the lookahead point are compiled (numba, cached on disk): a follower
asks for them every control tick.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numba
import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.geometry.pose import wrap_angle

_FLOAT64 = np.dtype(np.float64)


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


def turn_angles(points: np.ndarray) -> np.ndarray:
    """Absolute turn (rad) at every vertex of a polyline; 0 at both ends."""
    angles = np.zeros(len(points))
    if len(points) < 3:
        return angles
    segments = np.diff(points, axis=0)
    headings = np.arctan2(segments[:, 1], segments[:, 0])
    angles[1:-1] = np.abs(wrap_angle(np.diff(headings)))
    return angles


def distance_along(cumulative_m: np.ndarray | Sequence[float], segment: int, fraction: float) -> float:
    """Path length from the start to the projection (segment, fraction), given the
    cumulative length at every vertex (:func:`arc_lengths`)."""
    return cumulative_m[segment] + fraction * (cumulative_m[segment + 1] - cumulative_m[segment])  # type: ignore[no-any-return]


def remaining_length(cumulative_m: np.ndarray | Sequence[float], segment: int, fraction: float) -> float:
    """Path length from the projection (segment, fraction) to the end, given the
    cumulative length at every vertex."""
    return float(cumulative_m[-1] - distance_along(cumulative_m, segment, fraction))


def project_onto_path(
    points: np.ndarray | list[list[float]],
    x_m: float,
    y_m: float,
    first_segment: int = 0,
    last_vertex: int | None = None,
) -> tuple[int, float]:
    """The segment index and fraction (0..1) of the point of ``points[first_segment :
    last_vertex + 1]`` (to the end by default) nearest to (x, y). Ties go to the earliest
    segment. Raises ParameterError for a path of fewer than two points or a
    ``first_segment`` that is not one of its segments."""
    coords = _checked(points, first_segment)
    end = len(coords) - 1 if last_vertex is None else min(last_vertex, len(coords) - 1)
    segment, fraction = _project(coords, x_m, y_m, first_segment, end)
    return int(segment), float(fraction)


def advance_on_path(
    points: np.ndarray, cumulative_m: np.ndarray, segment: int, x_m: float, y_m: float, search_dist_m: float
) -> tuple[int, float]:
    """Where (x, y) projects onto the polyline ``points`` (cumulative lengths
    ``cumulative_m``), searching from segment ``segment`` onwards no farther than
    ``search_dist_m`` along the path (at least one segment): the segment (clamped to the
    last one) and the fraction along it. A follower calls it every tick with the
    segment it returned last, so its progress never runs backwards. Raises
    ParameterError as :func:`project_onto_path` does."""
    coords = _checked(points, segment)
    found, fraction = _advance(coords, cumulative_m, segment, x_m, y_m, search_dist_m)
    return int(found), float(fraction)


def lookahead_point(
    points: np.ndarray | list[list[float]],
    segment: int,
    fraction: float,
    x_m: float,
    y_m: float,
    lookahead_m: float,
) -> tuple[float, float]:
    """The first point (x, y) on the path after the projection (segment, fraction) that
    lies ``lookahead_m`` from (x, y); the path's end if the whole rest is closer.
    Raises ParameterError as :func:`project_onto_path` does."""
    coords = _checked(points, segment)
    return _lookahead(coords, segment, fraction, x_m, y_m, lookahead_m)  # type: ignore[no-any-return]


def _checked(points: np.ndarray | list[list[float]], segment: int) -> np.ndarray:
    """``points`` as a float64 array (the same object when it is one), checked to be a
    path of at least two points of which ``segment`` is a segment. (A follower asks every
    tick: the float64 array it keeps is taken as it is, and checked in a few
    comparisons.)"""
    if type(points) is np.ndarray and points.dtype is _FLOAT64:
        coords = points
    else:
        coords = np.asarray(points, dtype=np.float64)
    shape = coords.shape
    if len(shape) != 2 or shape[1] != 2 or shape[0] < 2:
        raise ParameterError(f"a path needs (N >= 2, 2) points, got shape {shape}")
    if not 0 <= segment < shape[0] - 1:
        raise ParameterError(f"segment {segment} is not a segment of a {shape[0]}-point path")
    return coords


@numba.njit(cache=True)
def _advance(coords, cumulative_m, segment, x_m, y_m, search_dist_m):  # type: ignore[no-untyped-def]
    """Compiled :func:`advance_on_path` (the window by ``searchsorted(..., side="right")``
    on the cumulative lengths, then :func:`_project`), for a path already checked."""
    limit_m = cumulative_m[segment] + search_dist_m
    window_end = np.searchsorted(cumulative_m, limit_m, side="right")
    window_end = min(len(coords) - 1, max(window_end, segment + 1))
    found, fraction = _project(coords, x_m, y_m, segment, window_end)
    return min(found, len(coords) - 2), fraction


@numba.njit(cache=True)
def _project(coords, x_m, y_m, first_segment, last_vertex):  # type: ignore[no-untyped-def]
    """Compiled :func:`project_onto_path` on the segments ``first_segment`` up to (not
    including) vertex ``last_vertex``."""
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


@numba.njit(cache=True)
def _lookahead(coords, segment, fraction, x_m, y_m, lookahead_m):  # type: ignore[no-untyped-def]
    """Compiled :func:`lookahead_point`: where the path, walked from the projection,
    first leaves the circle of radius ``lookahead_m`` about (x, y)."""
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
