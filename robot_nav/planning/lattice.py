"""The state lattice of :mod:`robot_nav.planning.hybrid_astar`: headings, motion primitives
and the cells each primitive's footprint sweeps.

A lattice state is a cell centre and one of ``bins`` headings. With 4, 8 or 16 bins the
headings are the directions of the grid's 4-, 8- or 16-neighbour moves (east first,
counter-clockwise; the 16 are not evenly spaced: 0, 26.6, 45, 63.4, 90, ... degrees), so a
straight move along a heading lands on a cell centre again and the lattice never drifts.
A differential drive's primitives from heading h, in this order:

* ``FORWARD``: one move along h (to the neighbour in direction h), heading kept;
* ``LEFT`` / ``RIGHT``: a turn in place to the next heading counter-clockwise / clockwise;
* ``REVERSE`` (only with reverse expansion): one move against h, heading kept.

Each primitive carries the *stamp* of its sweep: the cells, relative to the start cell,
whose closed square meets the region the footprint covers during the motion. The region
is over-approximated by a convex polygon: the convex hull of the footprint at the start
and at the end pose (exactly the swept region of a convex footprint translated along a
straight line), grown for a turn in place by the largest sagitta of a footprint point's
arc, ``rho_max * (1 - cos(delta / 2))`` (every point's arc lies within that distance of its
chord). A non-convex footprint is replaced by its hull, which contains it. A primitive
is collision-free if none of its stamp's cells is lethal: never a false "free".

Besides the primitives, ``bins`` pose stamps (the footprint standing at heading h) test
a start or goal pose. Everything here is in cells; x runs along columns, y along rows.
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np

FORWARD, LEFT, RIGHT, REVERSE = 0, 1, 2, 3
"""The primitive kinds, in their order within a heading."""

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
    (cells), ``kind``, the up to two cells the centre passes between start and end
    (``mid_rows`` / ``mid_cols``, ``mid_count`` of them: a 16-neighbour move crosses two),
    and ``reach`` the farthest the swept region gets from the start cell's centre. The
    stamp of entry k is ``stamp_rows/cols[stamp_start[k]:stamp_start[k + 1]]``.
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


def heading_steps(bins: int) -> tuple[tuple[int, int], ...]:
    """The (row, col) steps of the ``bins`` headings. Raises KeyError for another count."""
    return _DIRECTIONS[bins]


def convex_hull(points: np.ndarray) -> np.ndarray:
    """The convex hull of (N, 2) points, counter-clockwise, without repeated or collinear
    vertices (Andrew's monotone chain)."""
    unique = sorted({(float(x), float(y)) for x, y in np.asarray(points, dtype=np.float64)})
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


def _swept(
    footprint: np.ndarray, yaws: np.ndarray, steps: tuple[tuple[int, int], ...], bins: int, k: int, kind: int
) -> tuple[np.ndarray, float, tuple[int, int], int]:
    """(hull, pad, (row, col) step, end heading) of heading k's primitive ``kind``."""
    start = rotated(footprint, float(yaws[k]))
    if kind in (FORWARD, REVERSE):
        sign = 1 if kind == FORWARD else -1
        step = (sign * steps[k][0], sign * steps[k][1])
        moved = start + np.array([step[1], step[0]], dtype=np.float64)
        return convex_hull(np.vstack([start, moved])), 0.0, step, k
    end_heading = (k + 1) % bins if kind == LEFT else (k - 1) % bins
    turn = abs(math.remainder(float(yaws[end_heading] - yaws[k]), 2 * math.pi))
    rho = float(np.max(np.hypot(footprint[:, 0], footprint[:, 1])))
    end = rotated(footprint, float(yaws[end_heading]))
    return convex_hull(np.vstack([start, end])), rho * (1.0 - math.cos(turn / 2)), (0, 0), end_heading


def crossed_cells(step: tuple[int, int]) -> list[tuple[int, int]]:
    """The cells a centre crosses between a cell and its ``step`` neighbour: none for a
    4- or 8-neighbour, the two beside the midpoint for a 16-neighbour (the move runs
    through the middle of their shared side)."""
    row, col = step
    if abs(col) == 2:
        return [(0, col // 2), (row, col // 2)]
    if abs(row) == 2:
        return [(row // 2, 0), (row // 2, col)]
    return []


@functools.lru_cache(maxsize=32)
def build_lattice(footprint_cells: tuple[tuple[float, float], ...], bins: int, reverse: bool) -> Lattice:
    """The lattice of ``bins`` headings for a footprint given in cells (x, y in the base
    frame), with or without ``REVERSE`` primitives. Raises KeyError for a heading count
    not in :data:`HEADING_BINS`."""
    steps = heading_steps(bins)
    footprint = convex_hull(np.array(footprint_cells, dtype=np.float64))
    yaws = np.array([math.atan2(row, col) for row, col in steps])
    kinds = (FORWARD, LEFT, RIGHT, REVERSE) if reverse else (FORWARD, LEFT, RIGHT)
    count = bins * len(kinds)
    move = np.zeros((count, 2), dtype=np.int64)
    to_heading = np.zeros(count, dtype=np.int64)
    length = np.zeros(count)
    kind_of = np.zeros(count, dtype=np.int64)
    mids = np.zeros((count, 2, 2), dtype=np.int64)
    mid_count = np.zeros(count, dtype=np.int64)
    reach = np.zeros(count + bins)
    stamps: list[tuple[np.ndarray, np.ndarray]] = []
    for k in range(bins):
        for j, kind in enumerate(kinds):
            index = k * len(kinds) + j
            hull, pad, step, end_heading = _swept(footprint, yaws, steps, bins, k, kind)
            move[index], to_heading[index], kind_of[index] = step, end_heading, kind
            length[index] = math.hypot(*step)
            crossed = crossed_cells(step)
            mid_count[index] = len(crossed)
            for m, cell in enumerate(crossed):
                mids[index, m] = cell
            reach[index] = float(np.max(np.hypot(hull[:, 0], hull[:, 1]))) + pad
            stamps.append(stamp_cells(hull, pad))
    for k in range(bins):
        hull = convex_hull(rotated(footprint, float(yaws[k])))
        reach[count + k] = float(np.max(np.hypot(hull[:, 0], hull[:, 1])))
        stamps.append(stamp_cells(hull, 0.0))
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
        mid_count=mid_count,
        reach=reach,
        stamp_start=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        stamp_rows=np.concatenate([rows for rows, _ in stamps]),
        stamp_cols=np.concatenate([cols for _, cols in stamps]),
    )
