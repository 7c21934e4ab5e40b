"""The search kernels, ready to call: compiled (or loaded from numba's disk cache) per
heuristic kind and variant, and run once on a tiny grid so that compiling is never
timed with a plan (:func:`search_kernel`).

Compiling: with an empty numba cache the first plan compiles its kernel variant (and the
smaller kernels it calls) before it runs; later processes load the machine code from
numba's on-disk cache. :func:`~robot_nav.planning.compile_events.compile_listener`
(importable from :mod:`robot_nav.planning.kernels` too) tells a caller when a compile
actually happens.

Inputs: a kernel takes the plain tuples of :class:`SearchBuffers`, :class:`SearchCosts`
and :class:`SearchQuery` (:mod:`robot_nav.planning.search_inputs`).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from robot_nav.planning.kernels import HEURISTIC_CODES, SearchKernel, build_search_kernel, pad_mask
from robot_nav.planning.search_inputs import SearchBuffers, SearchCosts, SearchQuery


def _warmed(kernel: SearchKernel) -> SearchKernel:
    """Run ``kernel`` once on a 3 x 3 grid with the argument types the planners use,
    so that compiling (or loading from numba's disk cache) is not timed later."""
    cells = 5 * 5
    passable = np.zeros(cells, dtype=np.bool_)
    pad_mask(np.ones(9, dtype=np.bool_), 3, 3, passable)
    capacity = 32
    buffers = SearchBuffers(
        passable,
        np.empty(2 * cells),
        np.zeros(2 * cells, dtype=np.int32),
        np.zeros(2 * cells, dtype=np.int8),
        np.empty(3 * 2 * capacity),
        capacity,
        2,
    )
    costs = SearchCosts(np.zeros(0, dtype=np.uint8), np.zeros(256), np.zeros(0, dtype=np.int32))
    query = SearchQuery(3, 3, 0, 8, 8, 1.0, np.zeros(4), 0.0, 1.0, math.inf)
    kernel(tuple(buffers), tuple(costs), tuple(query))
    return kernel


@functools.cache
def search_kernel(heuristic_kind: int, bidirectional: bool) -> SearchKernel:
    """The search kernel compiled for one heuristic kind (a ``HEURISTIC_*`` code):
    best-first (A*, Dijkstra, the priority strategy) or bidirectional A*, ready to
    call. Raises KeyError for an unknown kind."""
    if heuristic_kind not in HEURISTIC_CODES:
        raise KeyError(f"unknown heuristic kind {heuristic_kind}")
    return _warmed(build_search_kernel(heuristic_kind, bidirectional))
