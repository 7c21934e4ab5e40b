"""Compiled search kernels (numba, cached on disk).

Cells are flat indices ``row * cols + col``. Open lists are binary heaps keyed on
``(f, -g)`` (lowest f first, deeper node first on ties) with lazy deletion: an entry is
stale when its g no longer equals the node's best g or the node is closed, and stale
entries are dropped without counting as expansions. A closed node is reopened when a
cheaper way to it (by more than COST_EPSILON) is found, so an admissible but
inconsistent heuristic still yields an optimal path; the per-cell expansion count records re-expansions.

Step costs: a straight step costs 1 and a diagonal sqrt(2) (cells). Given a non-empty
``penalty`` array (flat, one value >= 0 per cell), a step costs its length times
``1 + penalty[entered cell]``, the cell the step moves into (the start cell is never
charged, the goal cell is). With an empty ``penalty`` the kernels take exactly the
uncosted branch, so paths, costs and expansion counts are bit-for-bit those of a search
without costs. Every step still costs at least its length, so the octile, euclidean and
chebyshev heuristics stay admissible and consistent.
"""

from __future__ import annotations

import math

import numba
import numpy as np

HEURISTIC_ZERO = 0
HEURISTIC_MANHATTAN = 1
HEURISTIC_EUCLIDEAN = 2
HEURISTIC_OCTILE = 3
HEURISTIC_CHEBYSHEV = 4
HEURISTIC_LINE_EUCLIDEAN = 5

SQRT2 = math.sqrt(2.0)
COST_EPSILON = 1e-9
"""A new g must beat the old one by more than this: sums of 1 and sqrt(2) taken in
different orders differ in the last bits, and such a tie is not a cheaper path."""
_DROWS = np.array([0, 1, 0, -1, 1, 1, -1, -1], dtype=np.int64)
_DCOLS = np.array([1, 0, -1, 0, 1, -1, 1, -1], dtype=np.int64)


@numba.njit(cache=True, inline="always")
def heuristic_value(
    kind: int,
    row: int,
    col: int,
    target_row: int,
    target_col: int,
    line: np.ndarray,
    d1: float,
    d2: float,
) -> float:
    """Heuristic distance in cells from (row, col) to the target. ``line`` is
    ``(a, b, c, norm)`` of the start-goal line ``a*x + b*y + c = 0`` with x = col,
    y = row (used by the combined heuristic only)."""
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


@numba.njit(cache=True)
def _heap_push(keys, ties, nodes, size, key, tie, node):  # type: ignore[no-untyped-def]
    position = size
    while position > 0:
        parent = (position - 1) >> 1
        if keys[parent] < key or (keys[parent] == key and ties[parent] <= tie):
            break
        keys[position] = keys[parent]
        ties[position] = ties[parent]
        nodes[position] = nodes[parent]
        position = parent
    keys[position] = key
    ties[position] = tie
    nodes[position] = node
    return size + 1


@numba.njit(cache=True)
def _heap_pop(keys, ties, nodes, size):  # type: ignore[no-untyped-def]
    """Remove the top entry (read it before calling); returns the new size."""
    size -= 1
    if size == 0:
        return 0
    key = keys[size]
    tie = ties[size]
    node = nodes[size]
    position = 0
    while True:
        child = 2 * position + 1
        if child >= size:
            break
        right = child + 1
        if right < size and (
            keys[right] < keys[child] or (keys[right] == keys[child] and ties[right] < ties[child])
        ):
            child = right
        if key < keys[child] or (key == keys[child] and tie <= ties[child]):
            break
        keys[position] = keys[child]
        ties[position] = ties[child]
        nodes[position] = nodes[child]
        position = child
    keys[position] = key
    ties[position] = tie
    nodes[position] = node
    return size


@numba.njit(cache=True)
def _grown(array):  # type: ignore[no-untyped-def]
    bigger = np.empty(2 * array.shape[0], dtype=array.dtype)
    bigger[: array.shape[0]] = array
    return bigger


@numba.njit(cache=True)
def _trace_steps(parent_step, offsets, start, end):  # type: ignore[no-untyped-def]
    """Nodes from ``start`` to ``end``, walking back from ``end`` against the stored
    direction of the step that reached each node."""
    count = 1
    node = end
    while node != start:
        node -= offsets[parent_step[node]]
        count += 1
    path = np.empty(count, dtype=np.int64)
    node = end
    for index in range(count - 1, -1, -1):
        path[index] = node
        if index > 0:
            node -= offsets[parent_step[node]]
    return path


@numba.njit(cache=True)
def _padded(free, rows, cols):  # type: ignore[no-untyped-def]
    """The free mask with a one-cell blocked border, so neighbour steps need no bounds
    checks; padded node = (row + 1) * (cols + 2) + col + 1."""
    padded = np.zeros((rows + 2) * (cols + 2), dtype=np.bool_)
    for row in range(rows):
        base = (row + 1) * (cols + 2) + 1
        for col in range(cols):
            padded[base + col] = free[row * cols + col]
    return padded


@numba.njit(cache=True)
def _padded_penalty(penalty, rows, cols):  # type: ignore[no-untyped-def]
    """The per-cell penalty on the padded layout (0 on the border); empty stays empty."""
    if penalty.shape[0] == 0:
        return penalty
    padded = np.zeros((rows + 2) * (cols + 2))
    for row in range(rows):
        base = (row + 1) * (cols + 2) + 1
        for col in range(cols):
            padded[base + col] = penalty[row * cols + col]
    return padded


@numba.njit(cache=True)
def _unpad_path(path, cols):  # type: ignore[no-untyped-def]
    out = np.empty_like(path)
    for index in range(path.shape[0]):
        out[index] = (path[index] // (cols + 2) - 1) * cols + path[index] % (cols + 2) - 1
    return out


@numba.njit(cache=True)
def _unpad_counts(counts, rows, cols):  # type: ignore[no-untyped-def]
    out = np.empty((rows, cols), dtype=np.int32)
    for row in range(rows):
        base = (row + 1) * (cols + 2) + 1
        for col in range(cols):
            out[row, col] = counts[base + col]
    return out


@numba.njit(cache=True)
def best_first_search(
    free: np.ndarray,
    penalty: np.ndarray,
    rows: int,
    cols: int,
    start: int,
    goal: int,
    neighbours: int,
    heuristic_kind: int,
    weight: float,
    line: np.ndarray,
    d1: float,
    d2: float,
    increment_limit: float,
) -> tuple[np.ndarray, int, np.ndarray]:
    """A* (and so Dijkstra with the zero heuristic) with the priority search strategy.

    Each generated neighbour whose f exceeds the expanding node's f by more than
    ``increment_limit`` goes to a deferred heap instead of the open heap; whenever the
    open heap runs dry, the cheapest deferred node is moved back and the search resumes.
    With ``increment_limit = inf`` nothing is deferred and this is plain A*.
    ``penalty`` (empty for none) prices the cell entered, see the module docstring.

    Returns (path as flat nodes, empty if none; nodes expanded; expansions per cell).
    """
    width = cols + 2
    cells = (rows + 2) * width
    passable = _padded(free, rows, cols)
    cell_penalty = _padded_penalty(penalty, rows, cols)
    costed = cell_penalty.shape[0] > 0
    offsets = _DROWS * width + _DCOLS
    start_p = (start // cols + 1) * width + start % cols + 1
    goal_p = (goal // cols + 1) * width + goal % cols + 1
    goal_row = goal // cols
    goal_col = goal % cols
    best_g = np.full(cells, np.inf)
    parent_step = np.zeros(cells, dtype=np.int8)
    closed = np.zeros(cells, dtype=np.bool_)
    expansions = np.zeros(cells, dtype=np.int32)
    open_keys = np.empty(1024)
    open_ties = np.empty(1024)
    open_nodes = np.empty(1024, dtype=np.int64)
    deferred_keys = np.empty(16)
    deferred_ties = np.empty(16)
    deferred_nodes = np.empty(16, dtype=np.int64)
    open_size = 0
    deferred_size = 0
    start_h = weight * heuristic_value(
        heuristic_kind, start // cols, start % cols, goal_row, goal_col, line, d1, d2
    )
    best_g[start_p] = 0.0
    open_size = _heap_push(open_keys, open_ties, open_nodes, open_size, start_h, 0.0, start_p)
    expanded = 0
    found = False
    while True:
        if open_size == 0:
            if deferred_size == 0:
                break
            key = deferred_keys[0]
            tie = deferred_ties[0]
            node = deferred_nodes[0]
            deferred_size = _heap_pop(deferred_keys, deferred_ties, deferred_nodes, deferred_size)
            if closed[node] or -tie != best_g[node]:
                continue
            open_size = _heap_push(open_keys, open_ties, open_nodes, open_size, key, tie, node)
        f_node = open_keys[0]
        g_node = -open_ties[0]
        node = open_nodes[0]
        open_size = _heap_pop(open_keys, open_ties, open_nodes, open_size)
        if closed[node] or g_node != best_g[node]:
            continue
        closed[node] = True
        expansions[node] += 1
        expanded += 1
        if node == goal_p:
            found = True
            break
        row = node // width - 1
        col = node % width - 1
        for direction in range(neighbours):
            # the step rule, written out in both kernels: a helper costs 20 % of the speed
            neighbour = node + offsets[direction]
            if not passable[neighbour]:
                continue
            if direction >= 4:
                # no corner cutting: both cells beside a diagonal move must be free
                if not passable[node + _DROWS[direction] * width] or not passable[node + _DCOLS[direction]]:
                    continue
                step = SQRT2
            else:
                step = 1.0
            g_new = g_node + step
            if costed:
                g_new += step * cell_penalty[neighbour]
            if g_new >= best_g[neighbour] - COST_EPSILON:
                continue
            best_g[neighbour] = g_new
            parent_step[neighbour] = direction
            closed[neighbour] = False
            f_new = g_new + weight * heuristic_value(
                heuristic_kind,
                row + _DROWS[direction],
                col + _DCOLS[direction],
                goal_row,
                goal_col,
                line,
                d1,
                d2,
            )
            if f_new - f_node <= increment_limit:
                if open_size == open_keys.shape[0]:
                    open_keys = _grown(open_keys)
                    open_ties = _grown(open_ties)
                    open_nodes = _grown(open_nodes)
                open_size = _heap_push(open_keys, open_ties, open_nodes, open_size, f_new, -g_new, neighbour)
            else:
                if deferred_size == deferred_keys.shape[0]:
                    deferred_keys = _grown(deferred_keys)
                    deferred_ties = _grown(deferred_ties)
                    deferred_nodes = _grown(deferred_nodes)
                deferred_size = _heap_push(
                    deferred_keys, deferred_ties, deferred_nodes, deferred_size, f_new, -g_new, neighbour
                )
    counts = _unpad_counts(expansions, rows, cols)
    if not found:
        return np.empty(0, dtype=np.int64), expanded, counts
    return _unpad_path(_trace_steps(parent_step, offsets, start_p, goal_p), cols), expanded, counts


@numba.njit(cache=True)
def bidirectional_search(
    free: np.ndarray,
    penalty: np.ndarray,
    rows: int,
    cols: int,
    start: int,
    goal: int,
    neighbours: int,
    heuristic_kind: int,
    weight: float,
    line: np.ndarray,
    d1: float,
    d2: float,
) -> tuple[np.ndarray, int, np.ndarray]:
    """Bidirectional A*: a forward search towards the goal and a backward search
    towards the start, expanding whichever side has the lower top f.

    ``mu`` is the cheapest start-goal path seen where the two searches touch. The search
    stops when either side's lowest f reaches ``mu``: with consistent heuristics no
    path through that side's frontier can be cheaper, so the path is optimal.
    ``penalty`` (empty for none) prices the cell entered in the start-to-goal direction:
    the neighbour on the forward side, the node being expanded on the backward side.

    Returns (path as flat nodes, empty if none; nodes expanded; expansions per cell).
    """
    width = cols + 2
    cells = (rows + 2) * width
    passable = _padded(free, rows, cols)
    cell_penalty = _padded_penalty(penalty, rows, cols)
    costed = cell_penalty.shape[0] > 0
    offsets = _DROWS * width + _DCOLS
    start_p = (start // cols + 1) * width + start % cols + 1
    goal_p = (goal // cols + 1) * width + goal % cols + 1
    targets = np.array([goal, start], dtype=np.int64)
    best_g = np.full((2, cells), np.inf)
    parent_step = np.zeros((2, cells), dtype=np.int8)
    closed = np.zeros((2, cells), dtype=np.bool_)
    expansions = np.zeros(cells, dtype=np.int32)
    capacity = 1024
    keys = np.empty((2, capacity))
    ties = np.empty((2, capacity))
    nodes = np.empty((2, capacity), dtype=np.int64)
    sizes = np.zeros(2, dtype=np.int64)
    for side in range(2):
        origin = start if side == 0 else goal
        origin_p = start_p if side == 0 else goal_p
        best_g[side, origin_p] = 0.0
        h0 = weight * heuristic_value(
            heuristic_kind,
            origin // cols,
            origin % cols,
            targets[side] // cols,
            targets[side] % cols,
            line,
            d1,
            d2,
        )
        sizes[side] = _heap_push(keys[side], ties[side], nodes[side], sizes[side], h0, 0.0, origin_p)
    mu = 0.0 if start == goal else np.inf
    meet = start_p if start == goal else -1
    expanded = 0
    while True:
        # drop stale tops so both keys are true lower bounds
        for side in range(2):
            while sizes[side] > 0:
                top = nodes[side, 0]
                if not closed[side, top] and -ties[side, 0] == best_g[side, top]:
                    break
                sizes[side] = _heap_pop(keys[side], ties[side], nodes[side], sizes[side])
        if sizes[0] == 0 or sizes[1] == 0:
            break
        if max(keys[0, 0], keys[1, 0]) >= mu:
            break
        side = 0 if keys[0, 0] <= keys[1, 0] else 1
        other = 1 - side
        node = nodes[side, 0]
        g_node = -ties[side, 0]
        sizes[side] = _heap_pop(keys[side], ties[side], nodes[side], sizes[side])
        closed[side, node] = True
        expansions[node] += 1
        expanded += 1
        row = node // width - 1
        col = node % width - 1
        target_row = targets[side] // cols
        target_col = targets[side] % cols
        for direction in range(neighbours):
            # the step rule, written out in both kernels: a helper costs 20 % of the speed
            neighbour = node + offsets[direction]
            if not passable[neighbour]:
                continue
            if direction >= 4:
                # no corner cutting: both cells beside a diagonal move must be free
                if not passable[node + _DROWS[direction] * width] or not passable[node + _DCOLS[direction]]:
                    continue
                step = SQRT2
            else:
                step = 1.0
            g_new = g_node + step
            if costed:
                # the forward step neighbour -> node of the backward side enters node
                g_new += step * cell_penalty[neighbour if side == 0 else node]
            if g_new >= best_g[side, neighbour] - COST_EPSILON:
                continue
            best_g[side, neighbour] = g_new
            parent_step[side, neighbour] = direction
            closed[side, neighbour] = False
            if g_new + best_g[other, neighbour] < mu:
                mu = g_new + best_g[other, neighbour]
                meet = neighbour
            f_new = g_new + weight * heuristic_value(
                heuristic_kind,
                row + _DROWS[direction],
                col + _DCOLS[direction],
                target_row,
                target_col,
                line,
                d1,
                d2,
            )
            if sizes[side] == keys.shape[1]:
                keys = _grown_rows(keys)
                ties = _grown_rows(ties)
                nodes = _grown_rows(nodes)
            sizes[side] = _heap_push(
                keys[side], ties[side], nodes[side], sizes[side], f_new, -g_new, neighbour
            )
    counts = _unpad_counts(expansions, rows, cols)
    if meet < 0:
        return np.empty(0, dtype=np.int64), expanded, counts
    forward = _trace_steps(parent_step[0], offsets, start_p, meet)
    backward = _trace_steps(parent_step[1], offsets, goal_p, meet)
    path = np.empty(forward.shape[0] + backward.shape[0] - 1, dtype=np.int64)
    path[: forward.shape[0]] = forward
    for index in range(backward.shape[0] - 1):
        path[forward.shape[0] + index] = backward[backward.shape[0] - 2 - index]
    return _unpad_path(path, cols), expanded, counts


@numba.njit(cache=True)
def _grown_rows(array):  # type: ignore[no-untyped-def]
    bigger = np.empty((array.shape[0], 2 * array.shape[1]), dtype=array.dtype)
    bigger[:, : array.shape[1]] = array
    return bigger


def ensure_compiled() -> None:
    """Compile (or load from numba's disk cache) every kernel by running it once on a
    3 x 3 grid, so that the first timed search measures searching, not compiling."""
    if best_first_search.signatures and bidirectional_search.signatures:
        return
    free = np.ones(9, dtype=np.bool_)
    no_penalty = np.zeros(0)
    line = np.zeros(4)
    best_first_search(free, no_penalty, 3, 3, 0, 8, 8, HEURISTIC_OCTILE, 1.0, line, 0.0, 1.0, np.inf)
    bidirectional_search(free, no_penalty, 3, 3, 0, 8, 8, HEURISTIC_OCTILE, 1.0, line, 0.0, 1.0)
