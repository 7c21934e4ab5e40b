"""What the corner smoother checks a piece of path against: the clearance and FREE cells
of its half-cell samples on the grid (:class:`Checker`, made by :func:`make_checker`),
worked out by compiled kernels that sample a polyline as
:func:`~robot_nav.planning.metrics.sample_polyline` does."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from robot_nav.grid.inflate import InflatedGrid
from robot_nav.planning.metrics import clearance_along, sample_polyline


@dataclass(frozen=True, eq=False)
class Checker:
    """What a piece of the smoothed path must satisfy on ``grid`` (``free`` is its FREE
    mask): clearance at least ``required_m`` on arcs (``inf``: what the input had around
    the corner, see :func:`~robot_nav.planning.smoothing._fitting_radius`); on straight parts of deduplicated
    input segment ``m``, clearance at least ``segment_floor_m[m]`` and, where
    ``segment_free[m]``, FREE cells."""

    grid: InflatedGrid
    free: np.ndarray
    required_m: float
    segment_floor_m: np.ndarray
    segment_free: np.ndarray

    def passes(self, polyline_m: np.ndarray, floor_m: float, need_free: bool) -> bool:
        """True if every half-cell sample of the polyline (those of
        :func:`~robot_nav.planning.metrics.sample_polyline`) has clearance >= ``floor_m``
        and, with ``need_free``, lies on a FREE cell (a sample off the grid has clearance
        0 and no FREE cell)."""
        spec = self.grid.spec
        return bool(
            _samples_pass(
                np.ascontiguousarray(polyline_m, dtype=np.float64).reshape(-1, 2),
                spec.resolution_m / 2.0,
                spec.origin_x_m,
                spec.origin_y_m,
                spec.resolution_m,
                self.grid.clearance_m,
                self.free,
                float(floor_m),
                need_free,
            )
        )


@numba.njit(cache=True)
def _sample_passes(x_m, y_m, origin_x_m, origin_y_m, resolution_m, clearance_m, free, floor_m, need_free):  # type: ignore[no-untyped-def]
    rows, cols = clearance_m.shape
    col = math.floor((x_m - origin_x_m) / resolution_m)
    row = math.floor((y_m - origin_y_m) / resolution_m)
    if not (0 <= row < rows and 0 <= col < cols):
        return floor_m <= 0.0 and not need_free
    return clearance_m[row, col] >= floor_m and (not need_free or free[row, col])


@numba.njit(cache=True)
def _segment_checks(
    points, spacing_m, origin_x_m, origin_y_m, resolution_m, clearance_m, free, floors_m, all_free
):  # type: ignore[no-untyped-def]
    """Per segment of ``points``: the smallest clearance of its half-cell samples (those
    of sample_polyline on the segment alone, both ends included; 0 off the grid) into
    ``floors_m``, and whether all lie on FREE cells into ``all_free``."""
    rows, cols = clearance_m.shape
    for segment in range(len(points) - 1):
        dx = points[segment + 1, 0] - points[segment, 0]
        dy = points[segment + 1, 1] - points[segment, 1]
        count = max(1, math.ceil(math.sqrt(dx * dx + dy * dy) / spacing_m))
        lowest = math.inf
        on_free = True
        for step in range(count + 1):
            x_m, y_m = points[segment, 0], points[segment, 1]
            if step > 0:
                fraction = step / count
                x_m = points[segment, 0] + fraction * dx
                y_m = points[segment, 1] + fraction * dy
            col = math.floor((x_m - origin_x_m) / resolution_m)
            row = math.floor((y_m - origin_y_m) / resolution_m)
            if 0 <= row < rows and 0 <= col < cols:
                lowest = min(lowest, clearance_m[row, col])
                on_free = on_free and free[row, col]
            else:
                lowest = min(lowest, 0.0)
                on_free = False
        floors_m[segment] = lowest
        all_free[segment] = on_free


@numba.njit(cache=True)
def _samples_pass(
    points, spacing_m, origin_x_m, origin_y_m, resolution_m, clearance_m, free, floor_m, need_free
):  # type: ignore[no-untyped-def]
    """:meth:`Checker.passes` compiled: the samples are computed as sample_polyline
    computes them (the same arithmetic, so the same points) and checked one by one."""
    if len(points) == 0:
        return True
    if not _sample_passes(
        points[0, 0],
        points[0, 1],
        origin_x_m,
        origin_y_m,
        resolution_m,
        clearance_m,
        free,
        floor_m,
        need_free,
    ):
        return False
    for segment in range(len(points) - 1):
        dx = points[segment + 1, 0] - points[segment, 0]
        dy = points[segment + 1, 1] - points[segment, 1]
        count = max(1, math.ceil(math.sqrt(dx * dx + dy * dy) / spacing_m))
        for step in range(count):
            fraction = (step + 1) / count
            x_m = points[segment, 0] + fraction * dx
            y_m = points[segment, 1] + fraction * dy
            if not _sample_passes(
                x_m, y_m, origin_x_m, origin_y_m, resolution_m, clearance_m, free, floor_m, need_free
            ):
                return False
    return True


def min_clearance(grid: InflatedGrid, points_m: np.ndarray) -> float:
    """The smallest clearance (m) of the half-cell samples of the polyline ``points_m``
    on ``grid``."""
    samples = sample_polyline(points_m, grid.spec.resolution_m / 2.0)
    return float(clearance_along(grid, samples).min())


def make_checker(grid: InflatedGrid, points_m: np.ndarray, required_m: float) -> Checker:
    """The checks of the smoothed path; straight parts are held to each deduplicated
    input segment's own clearance (capped at ``required_m``) and FREE cells."""
    free = grid.traversable
    spec = grid.spec
    floors_m = np.empty(len(points_m) - 1)
    segment_free = np.empty(len(points_m) - 1, dtype=np.bool_)
    _segment_checks(
        np.ascontiguousarray(points_m, dtype=np.float64),
        spec.resolution_m / 2.0,
        spec.origin_x_m,
        spec.origin_y_m,
        spec.resolution_m,
        grid.clearance_m,
        free,
        floors_m,
        segment_free,
    )
    np.minimum(floors_m, required_m, out=floors_m)
    return Checker(grid, free, required_m, floors_m, segment_free)
