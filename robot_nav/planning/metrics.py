"""Metrics of a path: length, turning points, heading change and clearance."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot_nav.geometry import wrap_angle
from robot_nav.grid.inflate import InflatedGrid


@dataclass(frozen=True)
class PathMetrics:
    """``turns`` counts interior vertices where the heading changes;
    ``heading_change_rad`` sums the absolute heading changes; ``min_clearance_m`` is the
    smallest clearance of the cells the path passes (sampled every half cell)."""

    length_m: float
    turns: int
    heading_change_rad: float
    min_clearance_m: float


def heading_changes(points_m: np.ndarray) -> np.ndarray:
    """Absolute heading change in radians at each interior vertex of a polyline
    (zero-length segments are dropped first)."""
    points = np.asarray(points_m, dtype=np.float64)
    segments = np.diff(points, axis=0)
    segments = segments[np.linalg.norm(segments, axis=1) > 1e-12]
    if len(segments) < 2:
        return np.zeros(0)
    headings = np.arctan2(segments[:, 1], segments[:, 0])
    return np.abs(wrap_angle(np.diff(headings)))


def sample_polyline(points_m: np.ndarray, spacing_m: float) -> np.ndarray:
    """Points along a polyline no farther apart than ``spacing_m``, vertices included."""
    points = np.asarray(points_m, dtype=np.float64).reshape(-1, 2)
    if len(points) < 2:
        return points.copy()
    deltas = np.diff(points, axis=0)
    counts = np.maximum(1, np.ceil(np.linalg.norm(deltas, axis=1) / spacing_m).astype(np.int64))
    segment = np.repeat(np.arange(len(deltas)), counts)
    offsets = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    fractions = (offsets + 1) / counts[segment]
    return np.vstack([points[:1], points[segment] + fractions[:, None] * deltas[segment]])


def clearance_along(grid: InflatedGrid, points_m: np.ndarray) -> np.ndarray:
    """Clearance in metres of the cell under each point (points off the grid give 0)."""
    spec = grid.spec
    points = np.asarray(points_m, dtype=np.float64).reshape(-1, 2)
    cols = np.floor((points[:, 0] - spec.origin_x_m) / spec.resolution_m).astype(np.int64)
    rows = np.floor((points[:, 1] - spec.origin_y_m) / spec.resolution_m).astype(np.int64)
    inside = (rows >= 0) & (rows < spec.rows) & (cols >= 0) & (cols < spec.cols)
    clearance = np.zeros(len(points))
    clearance[inside] = grid.clearance_m[rows[inside], cols[inside]]
    return clearance


def path_metrics(grid: InflatedGrid, points_m: np.ndarray) -> PathMetrics:
    """Metrics of a world-coordinate polyline on ``grid``."""
    points = np.asarray(points_m, dtype=np.float64)
    changes = heading_changes(points)
    length_m = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum()) if len(points) > 1 else 0.0
    samples = sample_polyline(points, grid.spec.resolution_m / 2.0)
    return PathMetrics(
        length_m=length_m,
        turns=int(np.count_nonzero(changes > 1e-9)),
        heading_change_rad=float(changes.sum()),
        min_clearance_m=float(clearance_along(grid, samples).min()) if len(samples) else float("inf"),
    )
