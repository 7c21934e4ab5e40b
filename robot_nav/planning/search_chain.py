"""Walking a search's chains back (numba, cached on disk): the eight grid steps a search
takes (:data:`STEP_ROWS`, :data:`STEP_COLS`: the four straight ones first, then the four
diagonal ones), and the path of a found search read off the stored direction of the step
that reached each padded node (:func:`chain_length`, :func:`write_chain`)."""

from __future__ import annotations

import numba
import numpy as np

STEP_ROWS = np.array([0, 1, 0, -1, 1, 1, -1, -1], dtype=np.int64)
"""Row change of each step direction (0-3 straight, 4-7 diagonal)."""
STEP_COLS = np.array([1, 0, -1, 0, 1, -1, 1, -1], dtype=np.int64)
"""Column change of each step direction."""


@numba.njit(cache=True, inline="always")
def step_back(parent_step, base, width, node):  # type: ignore[no-untyped-def]
    """(the node before ``node`` on its chain, whether the step to it was diagonal)."""
    direction = parent_step[base + node]
    return node - np.uint64(STEP_ROWS[direction] * width + STEP_COLS[direction]), direction >= 4


@numba.njit(cache=True)
def chain_length(parent_step, base, width, origin, end):  # type: ignore[no-untyped-def]
    """(nodes, diagonal steps) of the chain from ``origin`` to ``end``, walking back
    from ``end`` against the stored direction of the step that reached each node."""
    count = 1
    diagonal = 0
    node = end
    while node != origin:
        node, was_diagonal = step_back(parent_step, base, width, node)
        diagonal += was_diagonal
        count += 1
    return count, diagonal


@numba.njit(cache=True)
def write_chain(parent_step, base, width, origin, end, cells, index, stride):  # type: ignore[no-untyped-def]
    """Write the chain's (row, col) into ``cells``: ``end`` at row ``index``, then each
    node back towards ``origin`` at ``index + stride``, ``index + 2 * stride``, ..."""
    row_stride = np.uint64(width)
    node = end
    while True:
        cells[index, 0] = np.int64(node // row_stride) - 1
        cells[index, 1] = np.int64(node % row_stride) - 1
        if node == origin:
            return
        node, _ = step_back(parent_step, base, width, node)
        index += stride
