"""Corner smoothing of a waypoint polyline, in the spirit of Nav2's smoothers.

Every sharp corner of the optimised polyline is replaced by a circular arc (a fillet)
tangent to both adjacent segments, as large as the segments, ``max_turn_radius_m`` and
the grid allow: every sample of an arc lies on a traversable (FREE) cell whose clearance
is at least the required clearance, so the smoothed path is never closer to obstacles
than the plan allowed. Deterministic: each corner tries a short, fixed ladder of radii.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real
from typing import ClassVar

import numpy as np

from robot_nav.config.params import check, param
from robot_nav.errors import ParameterError, field_error
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.planning.smoothing_checks import Checker, make_checker, min_clearance

_DUPLICATE_M = 1e-9  # consecutive points closer than this are one point
_COLLINEAR_RAD = 1e-6  # a vertex that turns less than this is no corner
_REVERSAL_RAD = math.pi - 1e-9  # a vertex that turns more than this is a reversal: no arc fits
_SHRINK = 0.7  # ratio of consecutive radii tried at a corner
_BISECTION_STEPS = 4  # refinements between the last failing and the first fitting radius
_TOP_MARGIN = 1.0 - 1e-12  # keeps tangent points inside their segments despite rounding
_ARC = -1  # label of an output segment that lies on an arc


@dataclass(frozen=True)
class SmootherParams:
    """Parameters of :func:`smooth_corners`, in metres.

    A corner gets the largest arc that fits, never wider than ``max_turn_radius_m``; a
    radius of ``min_turn_radius_m`` is always tried, so where an arc that wide fits the
    corner gets at least that. Narrower arcs are used where nothing wider fits, down to
    one grid cell (or ``min_turn_radius_m``, if smaller): the grid cannot tell a narrower
    arc from the corner. ``sample_spacing_m`` is the largest distance between consecutive
    points on an arc.

    Raises ParameterError for a value that is not a positive finite number, or for
    ``max_turn_radius_m`` < ``min_turn_radius_m``.
    """

    SECTION: ClassVar[str] = "smoother"

    min_turn_radius_m: float = param(
        0.4, yaml="min_turn_radius", unit="m", gt=0, doc="an arc this wide is always tried at a corner"
    )
    max_turn_radius_m: float = param(1.5, yaml="max_turn_radius", unit="m", gt=0, doc="the widest arc")
    sample_spacing_m: float = param(
        0.05, yaml="sample_spacing", unit="m", gt=0, doc="largest distance between points on an arc"
    )

    def __post_init__(self) -> None:
        check(self)
        if self.max_turn_radius_m < self.min_turn_radius_m:
            raise field_error(
                type(self),
                "max_turn_radius_m",
                f"{self.max_turn_radius_m} must be >= min_turn_radius_m ({self.min_turn_radius_m})",
            )


@dataclass(frozen=True, eq=False)
class SmoothedPath:
    """A smoothed polyline: ``points_m`` is (M, 2), starting and ending exactly at the
    input's start and goal; ``min_clearance_m`` is its smallest clearance (the grid's
    clearance sampled every half cell, as in :func:`robot_nav.planning.metrics.path_metrics`);
    ``corner_radii_m[i]`` is the arc radius used at interior input vertex ``i + 1``
    (0 where the corner was kept, or the vertex was collinear or a duplicate)."""

    points_m: np.ndarray
    min_clearance_m: float
    corner_radii_m: np.ndarray

    @property
    def length_m(self) -> float:
        """Total length in metres."""
        return float(np.linalg.norm(np.diff(self.points_m, axis=0), axis=1).sum())


@dataclass(frozen=True, eq=False)
class _Corners:
    """The input without duplicate points (``points_m``, from input rows ``input_rows``)
    and its corners: ``key`` indexes the start, every vertex that turns, and the goal.
    Key segment ``k`` runs from key point ``k`` to ``k + 1``, ``lengths_m[k]`` long along
    the unit vector ``directions[k]``; ``turns_rad[j]`` (0..pi) and ``signs[j]`` (+1 left,
    -1 right) describe key point ``j`` (0 at the ends)."""

    points_m: np.ndarray
    input_rows: np.ndarray
    key: np.ndarray
    lengths_m: np.ndarray
    directions: np.ndarray
    turns_rad: np.ndarray
    signs: np.ndarray

    @property
    def key_points_m(self) -> np.ndarray:
        """The key points, (K, 2)."""
        return self.points_m[self.key]


def path_curvature(points_m: np.ndarray) -> np.ndarray:
    """Signed curvature in 1/m (positive turning left) at each interior point of a
    polyline: the inverse radius of the circle through the point and its two neighbours.

    Returns an (N - 2,) array (empty for fewer than three points); 0 where a neighbour
    coincides with the point, ``inf`` where the path reverses onto its previous point.
    """
    points = np.asarray(points_m, dtype=np.float64).reshape(-1, 2)
    if len(points) < 3:
        return np.zeros(0)
    before = points[1:-1] - points[:-2]
    after = points[2:] - points[1:-1]
    chord = points[2:] - points[:-2]
    cross = before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0]
    before_m = np.linalg.norm(before, axis=1)
    after_m = np.linalg.norm(after, axis=1)
    chord_m = np.linalg.norm(chord, axis=1)
    distinct = (before_m > _DUPLICATE_M) & (after_m > _DUPLICATE_M)
    regular = distinct & (chord_m > _DUPLICATE_M)
    curvature = np.zeros(len(cross))
    curvature[regular] = 2.0 * cross[regular] / (before_m * after_m * chord_m)[regular]
    curvature[distinct & ~regular] = np.inf
    return curvature


def smooth_corners(
    grid: InflatedGrid,
    points_m: np.ndarray,
    params: SmootherParams = SmootherParams(),
    min_clearance_m: float | None = None,
) -> SmoothedPath:
    """Round the corners of a waypoint polyline on ``grid`` with circular arcs.

    At each interior vertex that turns (by at least ~1e-6 rad, and not a full reversal)
    the corner becomes an arc tangent to both segments, its radius the largest tried
    that (a) keeps the tangent points on the segments without overlapping the next
    corner's arc (a corner may use a whole end segment, and on a shared segment what
    the previous arc left, keeping back up to half of it for the next corner), and (b)
    keeps every half-cell sample of the arc on a FREE cell with clearance at least the
    required clearance: ``min_clearance_m`` if given, else the smallest clearance the
    input has between the corner's neighbouring key points (sampled every half cell), so
    an arc never comes closer to an obstacle than the plan did around that corner. Where
    no arc fits, the corner is kept.

    Promised: the start and goal are the input's exactly; arcs are sampled at most
    ``params.sample_spacing_m`` apart; the straight parts lie on the input's segments,
    through its collinear points, so the path is never longer than the input and follows
    it in order; every straight part keeps to the clearance the input segment it lies on
    had (capped at the required clearance) and to FREE cells where that segment did. So
    without ``min_clearance_m`` the result's ``min_clearance_m`` is at least the input's,
    and an input on FREE cells gives a result on FREE cells.

    Raises ParameterError for points that are not a non-empty finite (N, 2) array, or a
    negative or NaN ``min_clearance_m``.
    """
    points = _validated_points(points_m)
    input_clearance_m = min_clearance(grid, points)
    required_m = math.inf if min_clearance_m is None else _validated_clearance(min_clearance_m)
    corner_radii_m = np.zeros(max(len(points) - 2, 0))
    if len(points) < 3:
        return SmoothedPath(points.copy(), input_clearance_m, corner_radii_m)
    corners = _find_corners(points)
    checker = make_checker(grid, corners.points_m, required_m)
    radii_m = _choose_radii(corners, checker, params)
    smoothed = _repaired_path(corners, checker, radii_m, params.sample_spacing_m)
    corner_radii_m[corners.input_rows[corners.key[1:-1]] - 1] = radii_m[1:-1]
    return SmoothedPath(smoothed, min_clearance(grid, smoothed), corner_radii_m)


def _validated_points(points_m: np.ndarray) -> np.ndarray:
    try:
        points = np.asarray(points_m, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ParameterError(f"points_m must be an (N, 2) array of metres: {error}") from None
    if points.ndim != 2 or points.shape[1] != 2 or len(points) == 0:
        raise ParameterError(f"points_m must be a non-empty (N, 2) array, got shape {points.shape}")
    if not np.all(np.isfinite(points)):
        raise ParameterError("points_m must be finite")
    return points


def _validated_clearance(min_clearance_m: float) -> float:
    if isinstance(min_clearance_m, bool) or not isinstance(min_clearance_m, Real) or not min_clearance_m >= 0:
        raise ParameterError(f"min_clearance_m must be >= 0 metres or None, got {min_clearance_m!r}")
    return float(min_clearance_m)


def _find_corners(points_m: np.ndarray) -> _Corners:
    """Drop duplicate points (keeping the exact start and goal), then mark the vertices
    that turn. Needs at least two input points."""
    steps_m = np.linalg.norm(np.diff(points_m, axis=0), axis=1)
    rows = np.concatenate([[0], np.flatnonzero(steps_m > _DUPLICATE_M) + 1])
    if rows[-1] != len(points_m) - 1:
        rows = np.append(rows[:-1], len(points_m) - 1) if len(rows) > 1 else np.array([0, len(points_m) - 1])
    points = points_m[rows]
    key = [0]
    for index in range(1, len(points) - 1):
        if _turn_rad(points[key[-1]], points[index], points[index + 1]) >= _COLLINEAR_RAD:
            key.append(index)
    key.append(len(points) - 1)
    key_points = points[key]
    deltas = np.diff(key_points, axis=0)
    lengths_m = np.linalg.norm(deltas, axis=1)
    directions = deltas / np.maximum(lengths_m, _DUPLICATE_M)[:, None]
    cross = directions[:-1, 0] * directions[1:, 1] - directions[:-1, 1] * directions[1:, 0]
    dot = np.einsum("ij,ij->i", directions[:-1], directions[1:])
    turns_rad = np.concatenate([[0.0], np.arctan2(np.abs(cross), dot), [0.0]])
    signs = np.concatenate([[0.0], np.where(cross >= 0.0, 1.0, -1.0), [0.0]])
    return _Corners(points, rows, np.asarray(key), lengths_m, directions, turns_rad, signs)


def _turn_rad(before_m: np.ndarray, vertex_m: np.ndarray, after_m: np.ndarray) -> float:
    incoming = vertex_m - before_m
    outgoing = after_m - vertex_m
    cross = incoming[0] * outgoing[1] - incoming[1] * outgoing[0]
    return math.atan2(abs(cross), float(np.dot(incoming, outgoing)))


def _tangents_m(corners: _Corners, radii_m: np.ndarray) -> np.ndarray:
    """Distance from each key point to its arc's tangent points (0 at the ends)."""
    return radii_m * np.tan(corners.turns_rad / 2.0)


def _choose_radii(corners: _Corners, checker: Checker, params: SmootherParams) -> np.ndarray:
    """Radius of the arc at each key point (0 at the ends and where no arc fits), from
    the start forwards: each corner may use what the previous arc left of its incoming
    segment and its outgoing segment less what the next corner could use of it, at most
    half (nothing is kept back for the goal)."""
    count = len(corners.key)
    radii_m = np.zeros(count)
    tangents_m = np.zeros(count)
    for index in range(1, count - 1):
        half_turn_rad = corners.turns_rad[index] / 2.0
        if 2.0 * half_turn_rad > _REVERSAL_RAD:
            continue
        available_in_m = max(corners.lengths_m[index - 1] - tangents_m[index - 1], 0.0)
        available_out_m = corners.lengths_m[index] - _kept_back_m(corners, index + 1, params)
        top_m = min(params.max_turn_radius_m, min(available_in_m, available_out_m) / math.tan(half_turn_rad))
        radii_m[index] = _fitting_radius(corners, index, top_m * _TOP_MARGIN, checker, params)
        tangents_m[index] = radii_m[index] * math.tan(half_turn_rad)
    return radii_m


def _kept_back_m(corners: _Corners, index: int, params: SmootherParams) -> float:
    """How much of its incoming segment key point ``index`` may claim before the
    previous corner chooses: nothing for the goal or a reversal (which gets no arc),
    else the tangent length of its widest arc, at most half the segment."""
    if index == len(corners.key) - 1 or corners.turns_rad[index] > _REVERSAL_RAD:
        return 0.0
    widest_m = params.max_turn_radius_m * math.tan(corners.turns_rad[index] / 2.0)
    return min(corners.lengths_m[index - 1] / 2.0, widest_m)


def _fitting_radius(
    corners: _Corners, index: int, top_m: float, checker: Checker, params: SmootherParams
) -> float:
    """The largest radius tried, at most ``top_m``, whose arc at key point ``index``
    passes the checks; 0 if none does. Tries a descending ladder that includes
    ``params.min_turn_radius_m``, then bisects between the first radius that fits and
    the failing one tried before it."""
    smallest_m = min(params.min_turn_radius_m, checker.grid.spec.resolution_m)
    if top_m < smallest_m:
        return 0.0

    # an arc keeps the clearance the input had around its corner (both runs of segments
    # between the neighbouring key points), or the clearance asked for
    required_m = checker.required_m
    if not math.isfinite(required_m):
        first, last = corners.key[index - 1], corners.key[index + 1]
        required_m = float(checker.segment_floor_m[first:last].min())

    def fits(radius_m: float) -> bool:
        arc_m = _arc_points(corners, index, radius_m, params.sample_spacing_m)
        return checker.passes(arc_m, required_m, need_free=True)

    failed_m = None
    for radius_m in _radius_ladder(top_m, smallest_m, params.min_turn_radius_m):
        if fits(radius_m):
            break
        failed_m = radius_m
    else:
        return 0.0
    if failed_m is None:
        return radius_m
    for _ in range(_BISECTION_STEPS):
        middle_m = (radius_m + failed_m) / 2.0
        if fits(middle_m):
            radius_m = middle_m
        else:
            failed_m = middle_m
    return radius_m


def _radius_ladder(top_m: float, smallest_m: float, preferred_m: float) -> list[float]:
    """Radii from ``top_m`` down by ``_SHRINK``, through ``preferred_m`` when it lies
    between, ending with ``smallest_m`` (assumes ``top_m >= smallest_m``)."""
    radii_m = []
    radius_m = top_m
    while radius_m > smallest_m:
        radii_m.append(radius_m)
        following_m = radius_m * _SHRINK
        if following_m < preferred_m < radius_m:
            following_m = preferred_m
        radius_m = following_m
    radii_m.append(smallest_m)
    return radii_m


def _arc_points(corners: _Corners, index: int, radius_m: float, spacing_m: float) -> np.ndarray:
    """Points of the arc of ``radius_m`` at key point ``index``, from its tangent point on
    the incoming segment to that on the outgoing one, at most ``spacing_m`` apart."""
    vertex_m = corners.key_points_m[index]
    incoming = corners.directions[index - 1]
    outgoing = corners.directions[index]
    turn_rad = corners.turns_rad[index]
    sign = corners.signs[index]
    tangent_m = radius_m * math.tan(turn_rad / 2.0)
    first_m = vertex_m - tangent_m * incoming
    centre_m = first_m + radius_m * sign * np.array([-incoming[1], incoming[0]])
    start_rad = math.atan2(first_m[1] - centre_m[1], first_m[0] - centre_m[0])
    steps = max(1, math.ceil(radius_m * turn_rad / spacing_m))
    angles_rad = start_rad + sign * turn_rad * np.arange(steps + 1) / steps
    arc_m = centre_m + radius_m * np.column_stack([np.cos(angles_rad), np.sin(angles_rad)])
    arc_m[0] = first_m
    arc_m[-1] = vertex_m + tangent_m * outgoing
    return arc_m


def _repaired_path(corners: _Corners, checker: Checker, radii_m: np.ndarray, spacing_m: float) -> np.ndarray:
    """The smoothed polyline; where a straight part misses its segment's checks (a
    sub-segment is sampled at other places than the whole), the arcs at both its ends
    are dropped and the path rebuilt. Ends when every straight part passes: one with no
    arc at either end is a whole input segment, which passes by construction."""
    radii_m = radii_m.copy()
    while True:
        points_m, labels = _assemble(corners, radii_m, spacing_m)
        failing = _failing_segments(checker, points_m, labels)
        key_segments = np.searchsorted(corners.key, failing, side="right") - 1
        ends = np.unique(np.concatenate([key_segments, key_segments + 1]))
        ends = ends[(ends > 0) & (ends < len(corners.key) - 1)]
        ends = ends[radii_m[ends] > 0.0]
        if len(ends) == 0:
            return points_m
        radii_m[ends] = 0.0


def _failing_segments(checker: Checker, points_m: np.ndarray, labels: np.ndarray) -> np.ndarray:
    """The deduplicated input segments whose straight parts in the path miss their checks."""
    failing = set()
    for index in np.flatnonzero(labels != _ARC):
        segment = int(labels[index])
        floor_m = float(checker.segment_floor_m[segment])
        if not checker.passes(points_m[index : index + 2], floor_m, bool(checker.segment_free[segment])):
            failing.add(segment)
    return np.array(sorted(failing), dtype=np.int64)


def _assemble(corners: _Corners, radii_m: np.ndarray, spacing_m: float) -> tuple[np.ndarray, np.ndarray]:
    """The polyline with the given arcs, and for each of its segments the deduplicated
    input segment it lies on (``_ARC`` for a segment of an arc)."""
    tangents_m = _tangents_m(corners, radii_m)
    key_points_m = corners.key_points_m
    points: list[np.ndarray] = [key_points_m[:1]]
    labels: list[np.ndarray] = []
    last = len(corners.key) - 1
    for segment in range(last):
        inner_m, inner_labels, end_label = _straight_inner(
            corners, segment, tangents_m[segment], corners.lengths_m[segment] - tangents_m[segment + 1]
        )
        _append(points, labels, inner_m, inner_labels, is_goal=False)
        if segment + 1 == last:
            piece_m = key_points_m[last:]
        elif radii_m[segment + 1] > 0.0:
            piece_m = _arc_points(corners, segment + 1, radii_m[segment + 1], spacing_m)
        else:
            piece_m = key_points_m[segment + 1 : segment + 2]
        piece_labels = np.full(len(piece_m), _ARC)
        piece_labels[0] = end_label
        _append(points, labels, piece_m, piece_labels, is_goal=segment + 1 == last)
    return np.vstack(points), np.concatenate(labels)


def _straight_inner(
    corners: _Corners, segment: int, from_m: float, to_m: float
) -> tuple[np.ndarray, np.ndarray, int]:
    """The input points strictly between distances ``from_m`` and ``to_m`` along key
    segment ``segment``, the input segment each ends, and the input segment the part
    after the last of them (or after ``from_m``) lies on."""
    first, final = int(corners.key[segment]), int(corners.key[segment + 1])
    inner_m = corners.points_m[first + 1 : final]
    along_m = (inner_m - corners.points_m[first]) @ corners.directions[segment]
    keep = (along_m > from_m + _DUPLICATE_M) & (along_m < to_m - _DUPLICATE_M)
    rows = np.flatnonzero(keep) + first + 1
    start_segment = first + int(np.count_nonzero(along_m <= from_m + _DUPLICATE_M))
    labels = np.concatenate([[start_segment], rows[:-1]]) if len(rows) else np.zeros(0, dtype=np.int64)
    end_segment = int(rows[-1]) if len(rows) else start_segment
    return corners.points_m[rows], labels.astype(np.int64), end_segment


def _append(
    points: list[np.ndarray],
    labels: list[np.ndarray],
    piece_m: np.ndarray,
    piece_labels: np.ndarray,
    is_goal: bool,
) -> None:
    """Append a piece whose ``piece_labels[i]`` labels the segment ending at its point
    ``i``; a first point that repeats the path's last is merged into it (the goal
    replaces it, so the goal stays exact)."""
    if len(piece_m) == 0:
        return
    if np.linalg.norm(piece_m[0] - points[-1][-1]) <= _DUPLICATE_M:
        if is_goal and (len(points) > 1 or len(points[0]) > 1):
            points[-1] = np.vstack([points[-1][:-1], piece_m[:1]])
        elif is_goal:
            points.append(piece_m[:1])
            labels.append(piece_labels[:1])
        piece_m, piece_labels = piece_m[1:], piece_labels[1:]
    if len(piece_m):
        points.append(piece_m)
        labels.append(piece_labels)
