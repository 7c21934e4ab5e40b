"""The exact Euclidean distance transform of a grid, in one compiled kernel: for every
cell, the distance (in cells) from its centre to the centre of the nearest cell of a
mask.

The same values as ``scipy.ndimage.distance_transform_edt(~mask)``, bit for bit: both are
the square root of the exact integer squared distance. Computed here (Felzenszwalb and
Huttenlocher's two passes of lower envelopes of parabolas, in integers) so that building
a world does not import scipy.ndimage, which takes longer to import than the transform
takes to run.
"""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def _squared_distances(mask: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    rows, cols = mask.shape
    far = 4 * (rows + cols) * (rows + cols) + 1  # more than any squared distance on the grid
    # down each column: the squared distance to the nearest mask cell in that column
    column = np.empty((rows, cols), dtype=np.int64)
    for c in range(cols):
        gap = -1
        for r in range(rows):
            gap = 0 if mask[r, c] else (gap + 1 if gap >= 0 else -1)
            column[r, c] = gap * gap if gap >= 0 else far
        gap = -1
        for r in range(rows - 1, -1, -1):
            gap = 0 if mask[r, c] else (gap + 1 if gap >= 0 else -1)
            if gap >= 0 and gap * gap < column[r, c]:
                column[r, c] = gap * gap
    # along each row: the lower envelope of the parabolas (x - q)^2 + column[r, q]
    squared = np.empty((rows, cols), dtype=np.int64)
    apex = np.empty(cols, dtype=np.int64)
    bound = np.empty(cols + 1, dtype=np.float64)
    for r in range(rows):
        count = 0
        apex[0] = 0
        bound[0] = -np.inf
        bound[1] = np.inf
        for q in range(1, cols):
            v = apex[count]
            cross = ((column[r, q] + q * q) - (column[r, v] + v * v)) / (2.0 * (q - v))
            while cross <= bound[count]:  # never past the first: bound[0] is -inf
                count -= 1
                v = apex[count]
                cross = ((column[r, q] + q * q) - (column[r, v] + v * v)) / (2.0 * (q - v))
            count += 1
            apex[count] = q
            bound[count] = cross
            bound[count + 1] = np.inf
        k = 0
        for x in range(cols):
            while bound[k + 1] < x:
                k += 1
            v = apex[k]
            squared[r, x] = (x - v) * (x - v) + column[r, v]
    return squared


def distance_to_mask(mask: np.ndarray) -> np.ndarray:
    """Distance in cells from every cell centre of the 2-D boolean ``mask``'s grid to the
    nearest centre of a True cell (0 on True cells); a mask with no True cell is refused
    (there is no distance to nothing): ValueError."""
    mask = np.ascontiguousarray(mask, dtype=np.bool_)
    if mask.ndim != 2:
        raise ValueError(f"expected a 2-D mask, got {mask.ndim} dimensions")
    if not mask.any():
        raise ValueError("the mask has no True cell to measure a distance to")
    return np.sqrt(_squared_distances(mask).astype(np.float64))
