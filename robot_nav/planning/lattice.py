"""The state lattice of :mod:`robot_nav.planning.hybrid_astar`: headings, motion primitives
and the cells each primitive's footprint sweeps.

A lattice state is a cell centre and one of ``bins`` headings. With 4, 8 or 16 bins the
headings are the directions of the grid's 4-, 8- or 16-neighbour moves (east first,
counter-clockwise; the 16 are not evenly spaced: 0, 26.6, 45, 63.4, 90, ... degrees), so a
straight move along a heading lands on a cell centre again and the lattice never drifts.
A differential drive's primitives from heading h:

* ``FORWARD``: one move along h (to the neighbour in direction h), heading kept;
* ``LEFT`` / ``RIGHT``: a turn in place to the next heading counter-clockwise / clockwise;
* ``ARC_LEFT`` / ``ARC_RIGHT`` (with a turning radius > 0): a turning move to the next
  heading, to the cell nearest the end of the circular arc of that radius (at least one
  cell ahead);
* ``REVERSE`` (and ``REVERSE_LEFT`` / ``REVERSE_RIGHT`` with a turning radius), only with
  reverse expansion: the same moves backwards.

A primitive's motion is a straight move of the centre from the start cell's centre to
the end cell's centre while turning at a steady rate from the start to the end heading.

Each primitive carries the *stamp* of its sweep: the cells, relative to the start cell,
whose closed square meets the region the footprint covers during the motion. The region
is over-approximated by a convex polygon: the convex hull of the footprint at the start
and at the end pose (exactly the swept region of a convex footprint translated along a
straight line), grown for a turn by ``rho_max * turn_drift(delta)``, the farthest a point
at ``rho_max`` from the centre strays from the segment between its start and end while
the robot turns by delta (see :func:`turn_drift`). A non-convex footprint is replaced by
its hull, which contains it. A primitive is collision-free if none of its stamp's cells
is lethal: never a false "free".

Besides the primitives, ``bins`` pose stamps (the footprint standing at heading h) test
a start or goal pose. A primitive's stamp leaves out the cells of its start pose's stamp:
a search only ever moves from a pose already found free (a start pose tested, or the end
of a primitive, whose swept region holds the end pose). Everything here is in cells; x
runs along columns, y along rows.
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np

FORWARD, LEFT, RIGHT, REVERSE, ARC_LEFT, ARC_RIGHT, REVERSE_LEFT, REVERSE_RIGHT = range(8)
"""The primitive kinds (see the module docstring)."""

_TOUCH_TOLERANCE = 1e-9
"""Shapes closer than this (cells) count as touching: a lethal cell the footprint only
touches is a collision."""

_DIRECTIONS = {
    4: ((0, 1), (1, 0), (0, -1), (-1, 0)),
    8: ((0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)),
    16: (
        (0, 1),
        (1, 2),
        (1, 1),
        (2, 1),
        (1, 0),
        (2, -1),
        (1, -1),
        (1, -2),
        (0, -1),
        (-1, -2),
        (-1, -1),
        (-2, -1),
        (-1, 0),
        (-2, 1),
        (-1, 1),
        (-1, 2),
    ),
}
"""(row, col) steps of the headings, counter-clockwise from east."""

HEADING_BINS = tuple(sorted(_DIRECTIONS))
"""The heading counts a lattice can have."""


class Lattice(NamedTuple):
    """The compiled search's view of a lattice (see the module docstring).

    Primitive k = ``h * per_heading + kind`` for heading h; entry ``bins * per_heading
    + h`` of the stamp arrays is heading h's pose stamp. Per primitive: ``move_row`` /
    ``move_col`` the cell step, ``to_heading``, ``length`` the distance the centre moves
    (cells), ``kind``, the cells the centre crosses between start and end
    (``mid_rows`` / ``mid_cols``, ``mid_count`` of them, see :func:`crossed_cells`),
    and ``reach`` the farthest the swept region gets from the start cell's centre. The
    stamp of entry k is ``stamp_rows/cols[stamp_start[k]:stamp_start[k + 1]]``.
    ``step_rows/cols/length``: every distinct non-zero step of a primitive, and its
    opposite, with its length (the moves of the distance heuristic).
    """

    bins: int
    per_heading: int
    heading_yaw: np.ndarray
    move_row: np.ndarray
    move_col: np.ndarray
    to_heading: np.ndarray
    length: np.ndarray
    kind: np.ndarray
    mid_rows: np.ndarray
    mid_cols: np.ndarray
    mid_count: np.ndarray
    reach: np.ndarray
    stamp_start: np.ndarray
    stamp_rows: np.ndarray
    stamp_cols: np.ndarray
    step_rows: np.ndarray
    step_cols: np.ndarray
    step_length: np.ndarray


def heading_steps(bins: int) -> tuple[tuple[int, int], ...]:
    """The (row, col) steps of the ``bins`` headings. Raises KeyError for another count."""
    return _DIRECTIONS[bins]


def convex_hull(points: np.ndarray) -> np.ndarray:
    """The convex hull of (N, 2) points, counter-clockwise, without repeated or collinear
    vertices (Andrew's monotone chain). Coordinates are first rounded to 1e-9 (cells):
    a rotation leaves noise of about 1e-16 in coordinates that are equal, and the chain,
    which sorts by x first, would otherwise walk such a column of points out of order and
    drop hull vertices."""
    rounded = np.round(np.asarray(points, dtype=np.float64), 9) + 0.0
    unique = sorted({(float(x), float(y)) for x, y in rounded})
    if len(unique) < 3:
        return np.array(unique, dtype=np.float64).reshape(-1, 2)

    def cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def chain(ordered: list[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for point in ordered:
            while len(out) >= 2 and cross(out[-2], out[-1], point) <= 1e-12:
                out.pop()
            out.append(point)
        return out

    lower, upper = chain(unique), chain(unique[::-1])
    return np.array(lower[:-1] + upper[:-1], dtype=np.float64)


def rotated(points: np.ndarray, yaw_rad: float) -> np.ndarray:
    """(N, 2) points (x, y) rotated by ``yaw_rad`` about the origin."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.column_stack([points[:, 0] * c - points[:, 1] * s, points[:, 0] * s + points[:, 1] * c])


def stamp_cells(hull: np.ndarray, pad: float) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) of the cells, relative to the cell whose centre is the origin, whose
    closed square (side 1, grown by ``pad`` on every side) meets the convex polygon
    ``hull`` (counter-clockwise, x along columns, y along rows): by the separating axis
    test over the two grid axes and the hull's edge normals."""
    half = 0.5 + pad
    lo = np.floor(hull.min(axis=0) - half) - 1
    hi = np.ceil(hull.max(axis=0) + half) + 1
    cols, rows = np.meshgrid(np.arange(lo[0], hi[0] + 1), np.arange(lo[1], hi[1] + 1))
    cols, rows = cols.ravel(), rows.ravel()
    meets = np.ones(cols.shape, dtype=bool)
    edges = np.roll(hull, -1, axis=0) - hull
    normals = np.column_stack([edges[:, 1], -edges[:, 0]])
    axes = np.vstack([[1.0, 0.0], [0.0, 1.0], normals / np.linalg.norm(normals, axis=1, keepdims=True)])
    for axis in axes:
        projected = hull @ axis
        centre = cols * axis[0] + rows * axis[1]
        radius = half * (abs(axis[0]) + abs(axis[1]))
        apart = (centre - radius > projected.max() + _TOUCH_TOLERANCE) | (
            centre + radius < projected.min() - _TOUCH_TOLERANCE
        )
        meets &= ~apart
    return rows[meets].astype(np.int64), cols[meets].astype(np.int64)


def _turn_step(yaw_from: float, yaw_to: float, radius_cells: float) -> tuple[int, int]:
    """The (row, col) step nearest the end of a circular arc of ``radius_cells`` from
    heading ``yaw_from`` to ``yaw_to`` (the neighbour nearest the arc's chord direction
    when the arc ends in the start cell)."""
    turn = math.remainder(yaw_to - yaw_from, 2 * math.pi)
    chord = 2.0 * radius_cells * abs(math.sin(turn / 2))
    direction = yaw_from + turn / 2
    step = (math.floor(chord * math.sin(direction) + 0.5), math.floor(chord * math.cos(direction) + 0.5))
    if step == (0, 0):
        return (round(math.sin(direction)), round(math.cos(direction)))
    return step


def _primitive(
    footprint: np.ndarray,
    yaws: np.ndarray,
    steps: tuple[tuple[int, int], ...],
    k: int,
    kind: int,
    radius: float,
) -> tuple[np.ndarray, float, tuple[int, int], int]:
    """(hull, pad, (row, col) step, end heading) of heading k's primitive ``kind``: the
    footprint moving from the start pose to the end pose along a straight line of its
    centre while turning at a steady rate (none for a move, all of it for a turn in place)."""
    bins = len(steps)
    end_heading = k
    if kind in (LEFT, ARC_LEFT, REVERSE_LEFT):
        end_heading = (k + 1) % bins
    elif kind in (RIGHT, ARC_RIGHT, REVERSE_RIGHT):
        end_heading = (k - 1) % bins
    sign = -1 if kind in (REVERSE, REVERSE_LEFT, REVERSE_RIGHT) else 1
    if kind in (LEFT, RIGHT):
        step = (0, 0)
    elif kind in (FORWARD, REVERSE):
        step = steps[k]
    else:
        step = _turn_step(float(yaws[k]), float(yaws[end_heading]), radius)
    step = (sign * step[0], sign * step[1])
    start = rotated(footprint, float(yaws[k]))
    end = rotated(footprint, float(yaws[end_heading])) + np.array([step[1], step[0]], dtype=np.float64)
    turn = abs(math.remainder(float(yaws[end_heading] - yaws[k]), 2 * math.pi))
    rho = float(np.max(np.hypot(footprint[:, 0], footprint[:, 1])))
    return convex_hull(np.vstack([start, end])), rho * turn_drift(turn), step, end_heading


def turn_drift(turn_rad: float) -> float:
    """The farthest (per unit radius) a point turning steadily by ``turn_rad`` about a
    centre gets from the point that moves at the same rate along its chord: how far a
    footprint point of a primitive (a straight move of the centre while turning at a
    steady rate) strays from the segment between its start and end positions. Sampled
    finely and grown by 1 % and 1e-9."""
    t = np.linspace(0.0, 1.0, 2001)
    arc = np.exp(1j * t * turn_rad)
    chord = (1.0 - t) + t * np.exp(1j * turn_rad)
    return float(np.max(np.abs(arc - chord))) * 1.01 + 1e-9


def crossed_cells(step: tuple[int, int]) -> list[tuple[int, int]]:
    """The cells, start and end left out, that the straight line between the centres of
    a cell and the cell ``step`` (row, col) from it crosses, in order, each a neighbour of
    the one before (a line through a corner of four cells goes diagonally). Exact: the
    crossings are compared in integers."""
    rows, cols = abs(step[0]), abs(step[1])
    row_sign, col_sign = (1 if step[0] > 0 else -1), (1 if step[1] > 0 else -1)
    cells: list[tuple[int, int]] = []
    row = col = crossed_cols = crossed_rows = 0
    while crossed_cols < cols or crossed_rows < rows:
        # the next column boundary lies at t = (2i + 1) / (2 cols), the next row one at (2j + 1) / (2 rows)
        col_at = (2 * crossed_cols + 1) * rows if crossed_cols < cols else math.inf
        row_at = (2 * crossed_rows + 1) * cols if crossed_rows < rows else math.inf
        if col_at <= row_at:
            col, crossed_cols = col + col_sign, crossed_cols + 1
        if row_at <= col_at:
            row, crossed_rows = row + row_sign, crossed_rows + 1
        cells.append((row, col))
    return cells[:-1]


def primitive_kinds(reverse: bool, arcs: bool) -> tuple[int, ...]:
    """The primitive kinds of every heading, in order."""
    kinds = (FORWARD, LEFT, RIGHT) + ((ARC_LEFT, ARC_RIGHT) if arcs else ())
    if reverse:
        kinds += (REVERSE,) + ((REVERSE_LEFT, REVERSE_RIGHT) if arcs else ())
    return kinds


@functools.lru_cache(maxsize=32)
def build_lattice(
    footprint_cells: tuple[tuple[float, float], ...], bins: int, reverse: bool, turning_radius_cells: float
) -> Lattice:
    """The lattice of ``bins`` headings for a footprint given in cells (x, y in the base
    frame): with ``REVERSE`` primitives or not, with turning moves of about
    ``turning_radius_cells`` (none for 0). Raises KeyError for a heading count not in
    :data:`HEADING_BINS`."""
    steps = heading_steps(bins)
    footprint = convex_hull(np.array(footprint_cells, dtype=np.float64))
    yaws = np.array([math.atan2(row, col) for row, col in steps])
    kinds = primitive_kinds(reverse, turning_radius_cells > 0.0)
    count = bins * len(kinds)
    move = np.zeros((count, 2), dtype=np.int64)
    to_heading = np.zeros(count, dtype=np.int64)
    length = np.zeros(count)
    kind_of = np.zeros(count, dtype=np.int64)
    crossings: list[list[tuple[int, int]]] = []
    reach = np.zeros(count + bins)
    poses = [stamp_cells(convex_hull(rotated(footprint, float(yaw))), 0.0) for yaw in yaws]
    stamps: list[tuple[np.ndarray, np.ndarray]] = []
    for k in range(bins):
        standing = set(zip(poses[k][0].tolist(), poses[k][1].tolist(), strict=True))
        for j, kind in enumerate(kinds):
            index = k * len(kinds) + j
            hull, pad, step, end_heading = _primitive(footprint, yaws, steps, k, kind, turning_radius_cells)
            move[index], to_heading[index], kind_of[index] = step, end_heading, kind
            length[index] = math.hypot(*step)
            crossings.append(crossed_cells(step))
            reach[index] = float(np.max(np.hypot(hull[:, 0], hull[:, 1]))) + pad
            swept = stamp_cells(hull, pad)
            keep = np.array([cell not in standing for cell in zip(*(a.tolist() for a in swept), strict=True)])
            stamps.append((swept[0][keep], swept[1][keep]))
    for k in range(bins):
        hull = convex_hull(rotated(footprint, float(yaws[k])))
        reach[count + k] = float(np.max(np.hypot(hull[:, 0], hull[:, 1])))
        stamps.append(poses[k])
    width = max(1, max(len(cells) for cells in crossings))
    mids = np.zeros((count, width, 2), dtype=np.int64)
    for index, cells in enumerate(crossings):
        mids[index, : len(cells)] = np.array(cells, dtype=np.int64).reshape(-1, 2)
    moves = sorted(
        {(int(r), int(c)) for r, c in move if (r, c) != (0, 0)}
        | {(-int(r), -int(c)) for r, c in move if (r, c) != (0, 0)}
    )
    sizes = np.array([len(rows) for rows, _ in stamps], dtype=np.int64)
    return Lattice(
        bins=bins,
        per_heading=len(kinds),
        heading_yaw=yaws,
        move_row=np.ascontiguousarray(move[:, 0]),
        move_col=np.ascontiguousarray(move[:, 1]),
        to_heading=to_heading,
        length=length,
        kind=kind_of,
        mid_rows=np.ascontiguousarray(mids[:, :, 0]),
        mid_cols=np.ascontiguousarray(mids[:, :, 1]),
        mid_count=np.array([len(cells) for cells in crossings], dtype=np.int64),
        reach=reach,
        stamp_start=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        stamp_rows=np.concatenate([rows for rows, _ in stamps]),
        stamp_cols=np.concatenate([cols for _, cols in stamps]),
        step_rows=np.array([r for r, _ in moves], dtype=np.int64),
        step_cols=np.array([c for _, c in moves], dtype=np.int64),
        step_length=np.array([math.hypot(r, c) for r, c in moves]),
    )
