"""Geodesic distance fields: the length of the shortest 8-connected path from every cell
to one goal cell over the passable cells, by one compiled Dijkstra search.

The moves are the planners' (a straight step costs one cell, a diagonal sqrt(2), and a
diagonal never cuts the corner of a blocked cell), so a field's value at a start cell
is the length the A* planners find without costs. What a reward for progress towards a
goal, or anything else that asks "how far along the map from here", reads.
"""

from __future__ import annotations

import heapq
import math

import numba
import numpy as np

from robot_nav.errors import OutOfBounds

Cell = tuple[int, int]
SQRT2 = math.sqrt(2.0)


@numba.njit(cache=True)
def _field(passable: np.ndarray, goal_row: int, goal_col: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    rows, cols = passable.shape
    distance = np.full((rows, cols), np.inf)
    distance[goal_row, goal_col] = 0.0
    heap = [(0.0, goal_row * cols + goal_col)]
    drows = (0, 1, 0, -1, 1, 1, -1, -1)
    dcols = (1, 0, -1, 0, 1, -1, 1, -1)
    while heap:
        here, node = heapq.heappop(heap)
        row, col = node // cols, node % cols
        if here > distance[row, col]:
            continue
        for k in range(8):
            r, c = row + drows[k], col + dcols[k]
            if r < 0 or r >= rows or c < 0 or c >= cols or not passable[r, c]:
                continue
            if k >= 4:
                if not passable[row, c] or not passable[r, col]:
                    continue
                there = here + SQRT2
            else:
                there = here + 1.0
            if there < distance[r, c]:
                distance[r, c] = there
                heapq.heappush(heap, (there, r * cols + c))
    return distance


def distance_field(passable: np.ndarray, goal: Cell, resolution_m: float = 1.0) -> np.ndarray:
    """Metres of the shortest path from every cell of the boolean ``passable`` mask to
    ``goal`` (row, col), ``resolution_m`` metres a cell; ``inf`` where no path joins them
    (and on impassable cells). A goal on an impassable cell is still the field's source.
    Raises OutOfBounds for a goal off the grid."""
    rows, cols = passable.shape
    row, col = goal
    if not (0 <= row < rows and 0 <= col < cols):
        raise OutOfBounds(f"goal cell {goal} is outside the {rows} x {cols} grid")
    return _field(np.ascontiguousarray(passable, dtype=np.bool_), int(row), int(col)) * resolution_m
