"""Covering the set cells of a boolean grid exactly with non-overlapping rectangles.

Greedy, anchored maximal rectangles: cells are visited row by row (row 0 first, then
along the row); at the first set cell not yet covered, the rectangle anchored at that
cell (its lower-left corner) with the largest area among those of uncovered set cells
is taken: for every height ``h`` the widest run the rows up to ``h`` share is measured,
and the best width x height kept (ties: the lower one). The result is a partition: every
set cell lies in exactly one rectangle, no unset cell in any. Not a minimum partition
(that is NP-hard for grids with holes in general), but long walls become one box each
and solid blocks a few, which is what keeps world files small.
"""

from __future__ import annotations

import numba
import numpy as np

from robot_nav.errors import ParameterError


@numba.njit(cache=True)
def _anchored_rectangles(mask: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    rows, cols = mask.shape
    covered = np.zeros((rows, cols), dtype=np.bool_)
    out = np.empty((16, 4), dtype=np.int64)
    count = 0
    for row in range(rows):
        for col in range(cols):
            if not mask[row, col] or covered[row, col]:
                continue
            best_area = 0
            best_top = row
            best_right = col
            width = cols - col
            top = row
            while top < rows and width > 0:
                run = 0
                while run < width and mask[top, col + run] and not covered[top, col + run]:
                    run += 1
                width = run
                if width == 0:
                    break
                area = width * (top - row + 1)
                if area > best_area:
                    best_area = area
                    best_top = top
                    best_right = col + width - 1
                top += 1
            for fill_row in range(row, best_top + 1):
                for fill_col in range(col, best_right + 1):
                    covered[fill_row, fill_col] = True
            if count == out.shape[0]:
                grown = np.empty((2 * out.shape[0], 4), dtype=np.int64)
                grown[:count] = out[:count]
                out = grown
            out[count, 0] = row
            out[count, 1] = col
            out[count, 2] = best_top + 1
            out[count, 3] = best_right + 1
            count += 1
    return out[:count].copy()


def cover_with_rectangles(mask: np.ndarray) -> np.ndarray:
    """Rectangles that partition the True cells of the 2-D boolean ``mask``: an
    ``(K, 4)`` int64 array of ``(row0, col0, row1, col1)``, half-open (rows ``row0`` to
    ``row1 - 1``), in the order they were found (by their lower-left cell, row-major)."""
    grid = np.ascontiguousarray(np.asarray(mask, dtype=np.bool_))
    if grid.ndim != 2:
        raise ParameterError(f"expected a 2-D mask, got shape {grid.shape}")
    if grid.size == 0 or not grid.any():
        return np.zeros((0, 4), dtype=np.int64)
    return _anchored_rectangles(grid)


def rectangles_mask(rectangles: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """How many rectangles cover each cell of a grid of ``shape`` (``int64``): 1 on the
    cells of a partition's mask, 0 elsewhere."""
    boxes = np.asarray(rectangles, dtype=np.int64).reshape(-1, 4)
    corners = np.zeros((shape[0] + 1, shape[1] + 1), dtype=np.int64)
    np.add.at(corners, (boxes[:, 0], boxes[:, 1]), 1)
    np.add.at(corners, (boxes[:, 0], boxes[:, 3]), -1)
    np.add.at(corners, (boxes[:, 2], boxes[:, 1]), -1)
    np.add.at(corners, (boxes[:, 2], boxes[:, 3]), 1)
    return corners.cumsum(axis=0).cumsum(axis=1)[: shape[0], : shape[1]]
