"""Compiled search kernels (numba, cached on disk), specialised per heuristic and variant.

Cells are flat indices ``row * cols + col``; inside a kernel they live on a padded layout
(a one-cell blocked border, padded node ``(row + 1) * (cols + 2) + col + 1``) so that
neighbour steps need no bounds checks. Open lists are binary heaps keyed on ``(f, -g)``
(lowest f first, deeper node first on ties) with lazy deletion: an entry is stale when
its g no longer equals the node's best g or the node is closed, and stale entries are
dropped without counting as expansions. A closed node is reopened when a cheaper way to
it (by more than COST_EPSILON) is found, so an admissible but inconsistent heuristic
still yields an optimal path; the per-cell expansion count records re-expansions.

Step costs: a straight step costs 1 and a diagonal sqrt(2) (cells). Given a non-empty
``cost`` array (flat uint8, one value per cell) and its ``cost_penalty`` table (256
values >= 0), a step costs its length times ``1 + cost_penalty[cost[entered cell]]``,
the cell the step moves into (the start cell is never charged, the goal cell is). With
an empty ``cost`` the kernels take exactly the uncosted branch, so paths, costs and
expansion counts are bit-for-bit those of a search without costs. Every step still
costs at least its length, so the octile, euclidean and chebyshev heuristics stay
admissible and consistent.

Workspaces: the kernels keep no state of their own; the caller passes the buffers and a
generation number (see :mod:`robot_nav.planning.workspace`).

Speed: each kernel is compiled per heuristic and per variant (best-first or
bidirectional) with both as constants, so the loop holds one heuristic's arithmetic and
no dispatch; the heap operations (:mod:`robot_nav.planning.open_list`) are inlined into
it; indices into the big arrays are unsigned, because numba adds a negative-index
wrap-around to every access with a signed index (about 15 % of the search time here).

This module holds the heuristics and the search loop; the open lists are in
:mod:`robot_nav.planning.open_list`, the step directions and the walk back along a found
chain in :mod:`robot_nav.planning.search_chain`. Compiling and inputs: see
:mod:`robot_nav.planning.search` (the kernels ready to call) and
:mod:`robot_nav.planning.search_inputs` (their named inputs). robot_nav's cache locator
stamps a cached kernel with those files too (:func:`robot_nav.kernel_cache.kernel_source_files`),
so an edit of any of them recompiles the search.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numba
import numpy as np

from robot_nav.planning.compile_events import COMPILE_EVENT, compile_listener
from robot_nav.planning.open_list import drop_stale, heap_pop, heap_push, heap_top
from robot_nav.planning.search_chain import STEP_COLS, STEP_ROWS, chain_length, write_chain
from robot_nav.planning.search_inputs import SearchBuffers, SearchCosts, SearchQuery
from robot_nav.planning.workspace import pad_mask

__all__ = ["COMPILE_EVENT", "compile_listener", "pad_mask"]


HEURISTIC_ZERO = 0
HEURISTIC_MANHATTAN = 1
HEURISTIC_EUCLIDEAN = 2
HEURISTIC_OCTILE = 3
HEURISTIC_CHEBYSHEV = 4
HEURISTIC_LINE_EUCLIDEAN = 5

STATUS_FOUND = 0
"""A kernel found a path."""
STATUS_NO_PATH = 1
"""A kernel exhausted its open lists: start and goal are not connected."""
STATUS_HEAP_FULL = 2
"""A kernel stopped because a heap reached its capacity; repeat with bigger heaps."""

SQRT2 = math.sqrt(2.0)
COST_EPSILON = 1e-9
"""A new g must beat the old one by more than this: sums of 1 and sqrt(2) taken in
different orders differ in the last bits, and such a tie is not a cheaper path."""
_U0 = np.uint64(0)

SearchKernel = Callable[..., tuple[int, int, np.ndarray, int]]
"""A compiled kernel: the plain tuples of a :class:`SearchBuffers`, a :class:`SearchCosts`
and a :class:`SearchQuery` in; (status, nodes expanded, path cells (N, 2), diagonal
steps) out."""


@numba.njit(cache=True, inline="always")
def heuristic_value(
    kind: int,
    row: int,
    col: int,
    target_row: int,
    target_col: int,
    line: tuple[float, float, float, float],
    d1: float,
    d2: float,
) -> float:
    """Heuristic distance in cells from (row, col) to the target. ``line`` is
    ``(a, b, c, norm)`` of the start-goal line ``a*x + b*y + c = 0`` with x = col,
    y = row (used by the combined heuristic only; an array or a 4-tuple). The kernels are compiled with
    ``kind`` a constant, so only that heuristic's branch is left in the search loop."""
    drow = abs(row - target_row)
    dcol = abs(col - target_col)
    if kind == HEURISTIC_MANHATTAN:
        return float(drow + dcol)
    if kind == HEURISTIC_EUCLIDEAN:
        return math.sqrt(drow * drow + dcol * dcol)
    if kind == HEURISTIC_OCTILE:
        return max(drow, dcol) + (SQRT2 - 1.0) * min(drow, dcol)
    if kind == HEURISTIC_CHEBYSHEV:
        return float(max(drow, dcol))
    if kind == HEURISTIC_LINE_EUCLIDEAN:
        to_line = 0.0
        if line[3] > 0.0:
            to_line = abs(line[0] * col + line[1] * row + line[2]) / line[3]
        return d1 * to_line + d2 * math.sqrt(drow * drow + dcol * dcol)
    return 0.0


def build_search_kernel(kind: int, bidirectional: bool) -> SearchKernel:
    """The search kernel with the heuristic ``kind`` and the variant a compile-time
    constant each, so that only the variant's branches are left in its loops; numba
    compiles it (or loads it from its disk cache) at its first call
    (:func:`robot_nav.planning.search.search_kernel` gives it ready to call).

    Each variant gets a qualified name of its own (``...search_best_first_h3``): numba
    names a compiled function's symbols after its qualified name and a per-process
    counter, so variants sharing one name, compiled in different processes and then
    loaded from the disk cache into one process, could take each other's symbols (a
    crash, "'descr' is NULL", when a benchmark loads two variants)."""

    def search(  # type: ignore[no-untyped-def]
        buffer_values, cost_values, query_values
    ):
        """Best-first search: A* (and so Dijkstra with the zero heuristic) with the
        priority search strategy, or bidirectional A*; on the padded ``passable`` mask.

        Best-first: each generated neighbour whose f exceeds the expanding node's f by
        more than ``increment_limit`` goes to the deferred heap (heap 1, entries from
        ``capacity`` on in ``heap``) instead of the open heap (heap 0); whenever the
        open heap runs dry, the cheapest deferred node is moved back and the search
        resumes. With ``increment_limit = inf`` nothing is deferred and this is plain
        A*. The search ends when the goal is expanded.

        Bidirectional: a forward search towards the goal (heap 0, per-cell state from
        0) and a backward search towards the start (heap 1, per-cell state from
        ``cells``, the padded grid's size), expanding whichever side has the lower top
        f. ``mu`` is the cheapest start-goal path seen where the two searches touch;
        the search stops when either side's lowest f reaches ``mu``: with consistent
        heuristics no path through that side's frontier can be cheaper, so the path
        is optimal. ``increment_limit`` is not used.

        ``cost`` (empty for none) prices the cell entered in the start-to-goal
        direction (see the module docstring): the neighbour on the forward side, the
        node being expanded on the backward side. ``counts`` (flat rows * cols, zeroed
        by the caller; empty for none) gets the expansions per cell.

        The inputs are the plain tuples of a :class:`SearchBuffers`, a
        :class:`SearchCosts` and a :class:`SearchQuery` (numba types a plain tuple at
        the call in C, a NamedTuple in Python, element by element), named again here.
        Returns (status, nodes expanded, path cells (N, 2) as (row, col), empty
        unless found; diagonal steps of the path).
        """
        buffers = SearchBuffers(*buffer_values)
        costs = SearchCosts(*cost_values)
        query = SearchQuery(*query_values)
        passable, best_g, mark, parent_step = (
            buffers.passable,
            buffers.best_g,
            buffers.mark,
            buffers.parent_step,
        )
        heap, capacity, generation = buffers.heap, buffers.capacity, buffers.generation
        cost, cost_penalty, counts = costs.cost, costs.cost_penalty, costs.counts
        rows, cols, start, goal = query.rows, query.cols, query.start, query.goal
        neighbours, weight, line = query.neighbours, query.weight, query.line
        d1, d2, increment_limit = query.line_weight, query.goal_weight, query.increment_limit
        width = cols + 2
        row_stride = np.uint64(width)
        cells = np.uint64((rows + 2) * width)
        start_goal = (line[0], line[1], line[2], line[3])  # in registers, not re-read per step
        costed = cost.shape[0] > 0
        counting = counts.shape[0] > 0
        open_mark = generation
        closed_mark = generation + 1
        start_p = np.uint64((start // cols + 1) * width + start % cols + 1)
        goal_p = np.uint64((goal // cols + 1) * width + goal % cols + 1)
        second = capacity  # the first entry of heap 1
        best_g[start_p] = 0.0
        mark[start_p] = open_mark
        h_start = heuristic_value(
            kind, start // cols, start % cols, goal // cols, goal % cols, start_goal, d1, d2
        )
        size0 = heap_push(heap, 0, 0, weight * h_start, 0.0, start_p)
        size1 = 0
        if bidirectional:
            best_g[cells + goal_p] = 0.0
            mark[cells + goal_p] = open_mark
            h_goal = heuristic_value(
                kind, goal // cols, goal % cols, start // cols, start % cols, start_goal, d1, d2
            )
            size1 = heap_push(heap, second, 0, weight * h_goal, 0.0, goal_p)
        mu = 0.0 if start == goal else np.inf
        meet = start_p
        met = bidirectional and start == goal
        expanded = 0
        status = STATUS_NO_PATH
        while True:
            if bidirectional:
                # both tops are valid (stale ones are dropped after each expansion, which
                # leaves the other side's heap as it was): both keys are lower bounds
                if size0 == 0 or size1 == 0:
                    break
                key0 = heap_top(heap, 0)[0]
                key1 = heap_top(heap, second)[0]
                if max(key0, key1) >= mu:
                    break
                forward = key0 <= key1
                from0 = forward
            else:
                # an open heap run dry takes the cheapest deferred node, which as its
                # only entry comes straight off it again
                if size0 == 0 and size1 == 0:
                    break
                forward = True
                from0 = size0 > 0
            f_node, tie, node = heap_top(heap, 0 if from0 else second)
            if from0:
                size0 = heap_pop(heap, 0, size0)
            else:
                size1 = heap_pop(heap, second, size1)
            g_node = -tie
            state = _U0 if forward else cells
            if not bidirectional and (mark[node] != open_mark or g_node != best_g[node]):
                continue
            mark[state + node] = closed_mark
            expanded += 1
            row = np.int64(node // row_stride) - 1
            col = np.int64(node % row_stride) - 1
            if counting:
                counts[row * cols + col] += 1
            if not bidirectional and node == goal_p:
                met = True
                meet = node
                break
            other = cells if forward else _U0
            target = goal if forward else start
            target_row = target // cols
            target_col = target % cols
            for direction in range(neighbours):
                row_step = np.uint64(STEP_ROWS[direction] * width)  # wraps: unsigned sums still step back
                col_step = np.uint64(STEP_COLS[direction])
                neighbour = node + row_step + col_step
                if not passable[neighbour]:
                    continue
                if direction >= 4:
                    # no corner cutting: both cells beside a diagonal move must be free
                    if not passable[node + row_step] or not passable[node + col_step]:
                        continue
                    step = SQRT2
                else:
                    step = 1.0
                g_new = g_node + step
                if costed:
                    # the forward step neighbour -> node of the backward side enters node
                    entered = row * cols + col
                    if forward:
                        entered += STEP_ROWS[direction] * cols + STEP_COLS[direction]
                    g_new += step * cost_penalty[cost[np.uint64(entered)]]
                if mark[state + neighbour] >= open_mark and g_new >= best_g[state + neighbour] - COST_EPSILON:
                    continue
                best_g[state + neighbour] = g_new
                parent_step[state + neighbour] = direction
                mark[state + neighbour] = open_mark
                if (
                    bidirectional
                    and mark[other + neighbour] >= open_mark
                    and g_new + best_g[other + neighbour] < mu
                ):
                    mu = g_new + best_g[other + neighbour]
                    meet = neighbour
                    met = True
                h = heuristic_value(
                    kind,
                    row + STEP_ROWS[direction],
                    col + STEP_COLS[direction],
                    target_row,
                    target_col,
                    start_goal,
                    d1,
                    d2,
                )
                f_new = g_new + weight * h
                into0 = forward if bidirectional else f_new - f_node <= increment_limit
                if into0:
                    if size0 == capacity:
                        status = STATUS_HEAP_FULL
                        break
                    size0 = heap_push(heap, 0, size0, f_new, -g_new, neighbour)
                else:
                    if size1 == capacity:
                        status = STATUS_HEAP_FULL
                        break
                    size1 = heap_push(heap, second, size1, f_new, -g_new, neighbour)
            if status == STATUS_HEAP_FULL:
                break
            if bidirectional and forward:
                size0 = drop_stale(heap, 0, size0, mark, best_g, _U0, open_mark)
            elif bidirectional:
                size1 = drop_stale(heap, second, size1, mark, best_g, cells, open_mark)
        if status == STATUS_HEAP_FULL or not met:
            return status, expanded, np.empty((0, 2), dtype=np.int64), 0
        forward_count, diagonal = chain_length(parent_step, _U0, width, start_p, meet)
        backward_count = 1
        if bidirectional:
            backward_count, backward_diagonal = chain_length(parent_step, cells, width, goal_p, meet)
            diagonal += backward_diagonal
        path = np.empty((forward_count + backward_count - 1, 2), dtype=np.int64)
        write_chain(parent_step, _U0, width, start_p, meet, path, forward_count - 1, -1)
        if bidirectional:
            write_chain(parent_step, cells, width, goal_p, meet, path, forward_count - 1, 1)
        return STATUS_FOUND, expanded, path, diagonal

    name = f"search_{'bidirectional' if bidirectional else 'best_first'}_h{kind}"
    search.__name__ = name
    search.__qualname__ = f"build_search_kernel.<locals>.{name}"
    return numba.njit(cache=True)(search)


HEURISTIC_CODES = frozenset(
    (
        HEURISTIC_ZERO,
        HEURISTIC_MANHATTAN,
        HEURISTIC_EUCLIDEAN,
        HEURISTIC_OCTILE,
        HEURISTIC_CHEBYSHEV,
        HEURISTIC_LINE_EUCLIDEAN,
    )
)
"""Every ``HEURISTIC_*`` code a search kernel is built for."""
