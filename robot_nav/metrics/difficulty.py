"""How hard a navigation task is: the difficulty metrics of BARN along its shortest path
and the shortest-path ratio of a task.

BARN (the Benchmark for Autonomous Robot Navigation; D. Perille, A. Truong, X. Xiao and
P. Stone, "Benchmarking Metric Ground Navigation", IEEE SSRR 2020) labels each of its
300 worlds with metrics computed on the configuration-space grid (obstacles inflated by
the robot) along the shortest path, each averaged over the path's cells:

* distance to the closest obstacle: how far the path runs from the nearest obstacle
  (low: tight spaces);
* average visibility: how far one sees from the path, the mean free length of rays cast
  along the grid's 8 directions (low: cluttered, closed spaces);
* dispersion: how many openings surround the path, the number of switches between
  blocked and open among rays cast all round up to a radius (high: many ways out,
  many gaps to choose among);
* characteristic dimension: how wide the narrowest passage through each path cell is,
  the shortest free chord through the cell along the grid's 4 axes (low: narrow);
* tortuosity: how winding the path is, its arc-chord ratio (path length over the
  straight-line distance between its ends; 1 for a straight path).

This module's discretisation of each, on the cells the path passes (the polyline
sampled every half cell, consecutive repeats dropped): obstacles are the grid's cells a
robot's centre may not enter (an :class:`InflatedGrid`'s non-FREE cells, the C-space;
an :class:`OccupancyGrid`'s non-FREE cells); a step along an axis is one cell
(``resolution_m``) and a diagonal step sqrt(2) cells.

* ``closest_obstacle_m``: Euclidean distance from the cell's centre to the nearest
  obstacle cell's centre (the exact distance transform; inf on a grid without
  obstacles).
* ``visibility_m``: along each of the 8 directions, the number of free cells stepped
  over before an obstacle or the grid's edge, times the step length; the mean of the 8.
* ``dispersion``: 16 rays at equal angles (22.5 degrees apart) from the cell's centre,
  each sampled every half cell out to ``dispersion_radius_m``; a ray is blocked when a
  sample falls on an obstacle cell or off the grid; the count of neighbouring rays
  (cyclically) of which one is blocked and the other not. BARN casts 16 rays along
  grid-cell offsets to a radius of 3 cells (0.45 m at its 0.15 m cells); the default
  radius here, 1 m, sees the walls of a corridor or a doorway's jambs.
* ``characteristic_dimension_m``: for each of the 4 axes (x, y and the two diagonals),
  the free cells stepped over in both directions plus the cell itself, times the step
  length; the least of the 4 (0 on an obstacle cell).
* ``tortuosity``: the polyline's length over the distance between its first and last
  points.

The BARN score of a run lives in :mod:`robot_nav.metrics.barn_score` (its names stay
importable from here).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy import ndimage

from robot_nav.errors import OutOfBounds, ParameterError
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass, GridSpec, OccupancyGrid
from robot_nav.metrics.barn_score import BarnScoreParams as BarnScoreParams
from robot_nav.metrics.barn_score import barn_score as barn_score
from robot_nav.metrics.barn_score import optimal_time_s as optimal_time_s
from robot_nav.planning.metrics import sample_polyline

DISPERSION_RAYS = 16
"""Rays of the dispersion, at equal angles."""

_AXIS_STEPS = np.array([[0, 1], [1, 0], [1, 1], [1, -1]], dtype=np.int64)
"""(row, col) steps of the 4 axes: x, y and the two diagonals; the 8 directions are
these and their opposites."""


@dataclass(frozen=True)
class DifficultyParams:
    """``dispersion_radius_m``: how far the dispersion's rays reach (> 0 metres)."""

    dispersion_radius_m: float = 1.0

    def __post_init__(self) -> None:
        if not (
            isinstance(self.dispersion_radius_m, int | float) and math.isfinite(self.dispersion_radius_m)
        ) or (self.dispersion_radius_m <= 0.0):
            raise ParameterError(
                f"dispersion_radius_m must be a positive number, got {self.dispersion_radius_m!r}"
            )


@dataclass(frozen=True, eq=False)
class ObstacleField:
    """A grid prepared for the metrics: ``blocked`` (bool, the cells a robot's centre may
    not enter) and ``distance_m`` (each cell's centre to the nearest blocked cell's
    centre, inf without any). Make one per world with :meth:`of` and reuse it for every
    task."""

    spec: GridSpec
    blocked: np.ndarray
    distance_m: np.ndarray

    @classmethod
    def of(cls, grid: InflatedGrid | OccupancyGrid) -> ObstacleField:
        """The field of ``grid``: an InflatedGrid's non-FREE cells (its C-space
        obstacles), or an OccupancyGrid's non-FREE cells (occupied or unknown)."""
        cells = grid.classes if isinstance(grid, InflatedGrid) else grid.cells
        blocked = np.ascontiguousarray(cells != CellClass.FREE)
        if blocked.any():
            distance_m = ndimage.distance_transform_edt(~blocked) * grid.spec.resolution_m
        else:
            distance_m = np.full(grid.spec.shape, np.inf)
        return cls(grid.spec, blocked, distance_m)


@dataclass(frozen=True)
class Difficulty:
    """BARN's metrics along a path (see the module docstring for each definition), the
    path's length and the number of grid cells they were averaged over."""

    closest_obstacle_m: float
    visibility_m: float
    dispersion: float
    characteristic_dimension_m: float
    tortuosity: float
    path_length_m: float
    path_cells: int

    def to_dict(self) -> dict[str, float | int | None]:
        """A JSON-ready dict (an infinite distance becomes None)."""
        values: dict[str, float | int] = {
            "closest_obstacle_m": self.closest_obstacle_m,
            "visibility_m": self.visibility_m,
            "dispersion": self.dispersion,
            "characteristic_dimension_m": self.characteristic_dimension_m,
            "tortuosity": self.tortuosity,
            "path_length_m": self.path_length_m,
            "path_cells": self.path_cells,
        }
        return {key: (None if isinstance(v, float) and math.isinf(v) else v) for key, v in values.items()}


@numba.njit(cache=True)
def _free_steps(
    blocked: np.ndarray, row: int, col: int, step_row: int, step_col: int
) -> int:  # pragma: no cover
    """Free cells stepped over from (row, col) along the step before a blocked cell or
    the grid's edge (the start cell not counted)."""
    rows, cols = blocked.shape
    count = 0
    row += step_row
    col += step_col
    while 0 <= row < rows and 0 <= col < cols and not blocked[row, col]:
        count += 1
        row += step_row
        col += step_col
    return count


@numba.njit(cache=True)
def _cell_metrics(
    blocked: np.ndarray, cells: np.ndarray, axis_steps: np.ndarray, rays: int, samples: int
) -> np.ndarray:  # pragma: no cover - compiled
    """Per path cell, in cells: (visibility, characteristic dimension, dispersion)."""
    rows, cols = blocked.shape
    out = np.zeros((cells.shape[0], 3))
    sqrt2 = math.sqrt(2.0)
    for index in range(cells.shape[0]):
        row, col = cells[index, 0], cells[index, 1]
        visibility = 0.0
        narrowest = np.inf
        for axis in range(axis_steps.shape[0]):
            step_row, step_col = axis_steps[axis, 0], axis_steps[axis, 1]
            length = sqrt2 if step_row != 0 and step_col != 0 else 1.0
            forward = _free_steps(blocked, row, col, step_row, step_col)
            backward = _free_steps(blocked, row, col, -step_row, -step_col)
            visibility += (forward + backward) * length
            chord = 0.0 if blocked[row, col] else (forward + backward + 1) * length
            narrowest = min(narrowest, chord)
        out[index, 0] = visibility / (2 * axis_steps.shape[0])
        out[index, 1] = narrowest
        first = False
        previous = False
        changes = 0
        for ray in range(rays):
            angle = 2.0 * math.pi * ray / rays
            cos_a, sin_a = math.cos(angle), math.sin(angle)
            hit = False
            for sample in range(1, samples + 1):
                distance = 0.5 * sample
                sample_col = math.floor(col + 0.5 + distance * cos_a)
                sample_row = math.floor(row + 0.5 + distance * sin_a)
                if not (0 <= sample_row < rows and 0 <= sample_col < cols) or blocked[sample_row, sample_col]:
                    hit = True
                    break
            if ray == 0:
                first = hit
            elif hit != previous:
                changes += 1
            previous = hit
        if previous != first:
            changes += 1
        out[index, 2] = changes
    return out


def path_cells(spec: GridSpec, path_xy_m: np.ndarray) -> np.ndarray:
    """The (row, col) of the cells a polyline passes, in order: the cells under points
    sampled every half cell, consecutive repeats dropped. Raises OutOfBounds when the
    path leaves the grid."""
    samples = sample_polyline(np.asarray(path_xy_m, dtype=np.float64).reshape(-1, 2), spec.resolution_m / 2.0)
    cols = np.floor((samples[:, 0] - spec.origin_x_m) / spec.resolution_m).astype(np.int64)
    rows = np.floor((samples[:, 1] - spec.origin_y_m) / spec.resolution_m).astype(np.int64)
    outside = (rows < 0) | (rows >= spec.rows) | (cols < 0) | (cols >= spec.cols)
    if outside.any():
        x_m, y_m = samples[int(np.argmax(outside))]
        spec.world_to_cell(float(x_m), float(y_m))  # raises OutOfBounds naming the point
        raise OutOfBounds(f"path point ({x_m:.3f}, {y_m:.3f}) m is outside the grid")
    cells = np.column_stack([rows, cols])
    keep = np.concatenate([[True], np.any(cells[1:] != cells[:-1], axis=1)])
    return np.ascontiguousarray(cells[keep])


def polyline_length_m(path_xy_m: np.ndarray) -> float:
    """The length of a polyline ((N, 2) metres); 0 for fewer than two points."""
    points = np.asarray(path_xy_m, dtype=np.float64).reshape(-1, 2)
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum()) if len(points) > 1 else 0.0


def shortest_path_ratio(
    path_length_m: float, start_xy_m: tuple[float, float], goal_xy_m: tuple[float, float]
) -> float:
    """A task's shortest-path ratio: the shortest path's length over the straight-line
    distance from start to goal (1 when the goal is in plain sight; Habitat keeps only
    tasks above a minimum ratio, against trivial episodes). Raises ParameterError when
    start and goal coincide or the length is negative."""
    straight_m = math.hypot(goal_xy_m[0] - start_xy_m[0], goal_xy_m[1] - start_xy_m[1])
    if straight_m <= 0.0:
        raise ParameterError("shortest-path ratio: start and goal coincide")
    if not path_length_m >= 0.0:
        raise ParameterError(f"shortest-path ratio: path length must be >= 0, got {path_length_m}")
    return path_length_m / straight_m


def tortuosity(path_xy_m: np.ndarray) -> float:
    """The arc-chord ratio of a polyline: its length over the distance between its ends.
    Raises ParameterError for a path whose ends coincide."""
    points = np.asarray(path_xy_m, dtype=np.float64).reshape(-1, 2)
    chord_m = float(np.linalg.norm(points[-1] - points[0])) if len(points) else 0.0
    if chord_m <= 0.0:
        raise ParameterError("tortuosity: the path's ends coincide (no chord)")
    return polyline_length_m(points) / chord_m


def path_difficulty(
    grid: InflatedGrid | OccupancyGrid | ObstacleField,
    path_xy_m: np.ndarray,
    params: DifficultyParams | None = None,
) -> Difficulty:
    """BARN's metrics of the polyline ``path_xy_m`` ((N, 2) metres, N >= 2, usually the
    task's shortest path) on ``grid`` (or a prepared :class:`ObstacleField`). Raises
    OutOfBounds when the path leaves the grid, ParameterError when its ends coincide."""
    params = params or DifficultyParams()
    field = grid if isinstance(grid, ObstacleField) else ObstacleField.of(grid)
    points = np.asarray(path_xy_m, dtype=np.float64).reshape(-1, 2)
    winding = tortuosity(points)
    cells = path_cells(field.spec, points)
    resolution_m = field.spec.resolution_m
    samples = max(1, math.floor(params.dispersion_radius_m / (resolution_m / 2.0) + 1e-9))
    per_cell = _cell_metrics(field.blocked, cells, _AXIS_STEPS, DISPERSION_RAYS, samples)
    return Difficulty(
        closest_obstacle_m=float(field.distance_m[cells[:, 0], cells[:, 1]].mean()),
        visibility_m=float(per_cell[:, 0].mean() * resolution_m),
        dispersion=float(per_cell[:, 2].mean()),
        characteristic_dimension_m=float(per_cell[:, 1].mean() * resolution_m),
        tortuosity=winding,
        path_length_m=polyline_length_m(points),
        path_cells=len(cells),
    )
