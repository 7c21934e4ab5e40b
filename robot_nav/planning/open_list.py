"""The search kernels' open lists (numba, cached on disk): binary heaps of (key, tie, node)
entries, three float64 values each, in one flat array that holds two heaps (each from an
entry ``base`` on), ordered on ``(key, tie)``: the lowest key first, the lower tie first
on equal keys (:mod:`robot_nav.planning.kernels` keys on ``(f, -g)``). Stale entries are
dropped lazily (:func:`drop_stale`). Indices are unsigned (numba adds a negative-index
wrap-around to every access with a signed one); the smaller child in a sift is chosen
without a branch. The search inlines every function here."""

from __future__ import annotations

import numba
import numpy as np

_U0 = np.uint64(0)
_U1 = np.uint64(1)
_U2 = np.uint64(2)
_U3 = np.uint64(3)
_U4 = np.uint64(4)


@numba.njit(cache=True, inline="always")
def heap_push(heap, base, size, key, tie, node):  # type: ignore[no-untyped-def]
    """Insert (key, tie, node) into the heap of ``size`` entries that starts at entry
    ``base`` of ``heap``; returns the new size. The caller checks the capacity."""
    first = np.uint64(base)
    position = np.uint64(size)
    while position > _U0:
        parent = (position - _U1) >> _U1
        above = _U3 * (first + parent)
        above_key = heap[above]
        if above_key < key or (above_key == key and heap[above + _U1] <= tie):
            break
        here = _U3 * (first + position)
        heap[here] = above_key
        heap[here + _U1] = heap[above + _U1]
        heap[here + _U2] = heap[above + _U2]
        position = parent
    here = _U3 * (first + position)
    heap[here] = key
    heap[here + _U1] = tie
    heap[here + _U2] = node
    return size + 1


@numba.njit(cache=True, inline="always")
def heap_pop(heap, base, size):  # type: ignore[no-untyped-def]
    """Remove the top entry of the heap of ``size`` entries at entry ``base`` (read it
    before calling); returns the new size."""
    size -= 1
    if size == 0:
        return 0
    first = np.uint64(base)
    count = np.uint64(size)
    last = _U3 * (first + count)
    key = heap[last]
    tie = heap[last + _U1]
    node = heap[last + _U2]
    position = _U0
    while True:
        child = _U2 * position + _U1
        if child >= count:
            break
        below = _U3 * (first + child)
        if child + _U1 < count:
            # the smaller child, chosen without a branch (a mispredicted one per level
            # costs more than the comparison): the right one only if strictly smaller
            left_key = heap[below]
            right_key = heap[below + _U3]
            right_first = (right_key < left_key) | (
                (right_key == left_key) & (heap[below + _U4] < heap[below + _U1])
            )
            child += np.uint64(right_first)
            below += _U3 * np.uint64(right_first)
        below_key = heap[below]
        below_tie = heap[below + _U1]
        if key < below_key or (key == below_key and tie <= below_tie):
            break
        here = _U3 * (first + position)
        heap[here] = below_key
        heap[here + _U1] = below_tie
        heap[here + _U2] = heap[below + _U2]
        position = child
    here = _U3 * (first + position)
    heap[here] = key
    heap[here + _U1] = tie
    heap[here + _U2] = node
    return size


@numba.njit(cache=True, inline="always")
def heap_top(heap, base):  # type: ignore[no-untyped-def]
    """(key, tie, node) of the top entry of the heap at entry ``base``."""
    top = _U3 * np.uint64(base)
    return heap[top], heap[top + _U1], np.uint64(heap[top + _U2])


@numba.njit(cache=True, inline="always")
def drop_stale(heap, base, size, mark, best_g, state, open_mark):  # type: ignore[no-untyped-def]
    """Pop stale tops off the heap at entry ``base`` (its per-cell state at ``state``)
    so that its top key is a true lower bound; returns the new size."""
    while size > 0:
        _, tie, top = heap_top(heap, base)
        if mark[state + top] == open_mark and -tie == best_g[state + top]:
            break
        size = heap_pop(heap, base, size)
    return size
