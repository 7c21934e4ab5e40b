"""Small occupancy grids for planner, costmap and navigator tests."""

from __future__ import annotations

import numpy as np

from robot_nav.grid import GridSpec, InflatedGrid, OccupancyGrid, inflate


def grid_from_rows(
    rows_top_down: list[str], resolution_m: float = 1.0, radius_m: float = 0.0
) -> InflatedGrid:
    """A grid drawn as text ('#' occupied, '?' unknown, anything else free), first string
    at the top, inflated by ``radius_m``."""
    occupied = np.array([[ch == "#" for ch in row] for row in rows_top_down])[::-1]
    unknown = np.array([[ch == "?" for ch in row] for row in rows_top_down])[::-1]
    spec = GridSpec(len(rows_top_down), len(rows_top_down[0]), resolution_m)
    return inflate(OccupancyGrid.from_masks(spec, occupied, unknown), radius_m)


def grid_from_mask(occupied: np.ndarray, resolution_m: float = 1.0) -> InflatedGrid:
    """A grid from a boolean occupied mask (row 0 at the bottom), not inflated."""
    spec = GridSpec(occupied.shape[0], occupied.shape[1], resolution_m)
    return inflate(OccupancyGrid.from_masks(spec, occupied), 0.0)
