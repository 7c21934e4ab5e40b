"""The compiled kernels of :mod:`robot_nav.planning.hybrid_astar`: the footprint test of a
primitive, the obstacle-aware distance heuristic and the A* search over lattice states.

States are numbered ``(row * cols + col) * bins + heading``. The open list is a binary
heap (``heapq`` on a typed list: O(log n) per push and pop) of ``(f, h, state)``, so ties
in f go to the state nearer the goal and then to the lower state number: the search is
deterministic.
"""

from __future__ import annotations

import heapq
from typing import NamedTuple

import numba
import numpy as np

from robot_nav.planning.lattice import (
    ARC_LEFT,
    ARC_RIGHT,
    LEFT,
    REVERSE,
    REVERSE_LEFT,
    REVERSE_RIGHT,
    RIGHT,
    Lattice,
)

STATUS_FOUND = 0
STATUS_NO_PATH = 1
STATUS_ITERATION_LIMIT = 2

_CELL_HALF_DIAGONAL = 0.7072
"""Just over sqrt(2) / 2: a point of a cell's square is at most this far (cells) from
the cell's centre."""


class LatticeField(NamedTuple):
    """What the search reads of the map, (rows, cols) arrays: ``centre_ok`` where the
    robot's centre may be, ``lethal`` the cells no footprint may touch, ``lethal_distance``
    the distance in cells from each cell centre to the nearest lethal cell centre (the
    map's border counts as lethal) and ``cost`` the costmap's cost / 252 (at most 1; 0
    without a costmap)."""

    centre_ok: np.ndarray
    lethal: np.ndarray
    lethal_distance: np.ndarray
    cost: np.ndarray


class LatticeQuery(NamedTuple):
    """One search: the candidate ``start_states`` (cost 0 each), the goal cell and heading
    (``goal_heading`` -1: any), the ``heuristic`` distance field (cells, ``inf`` where the
    goal cannot be reached), the penalties (see :func:`_move_cost`), ``max_iterations``
    (-1: no limit) and ``counts``: the per-cell expansion counts to add to (rows * cols
    int32), or an empty array for none."""

    start_states: np.ndarray
    goal_row: int
    goal_col: int
    goal_heading: int
    heuristic: np.ndarray
    max_iterations: int
    rotation_penalty: float
    reverse_penalty: float
    non_straight_penalty: float
    change_penalty: float
    cost_penalty: float
    counts: np.ndarray


@numba.njit(cache=True)
def stamp_free(lattice: Lattice, field: LatticeField, entry: int, row: int, col: int) -> bool:
    """True when stamp ``entry`` (a primitive, or ``bins * per_heading + h`` for heading
    h's pose) placed at cell (row, col) touches no lethal cell and stays on the map.
    Where the nearest lethal cell is too far for the swept region to reach, the stamp
    is not walked (Nav2's collision checker skips the footprint where the robot's cell
    is cheaper than the "possibly inscribed" cost, for the same reason)."""
    if field.lethal_distance[row, col] > lattice.reach[entry] + _CELL_HALF_DIAGONAL:
        return True
    rows, cols = field.lethal.shape
    for i in range(lattice.stamp_start[entry], lattice.stamp_start[entry + 1]):
        r = row + lattice.stamp_rows[i]
        c = col + lattice.stamp_cols[i]
        if r < 0 or r >= rows or c < 0 or c >= cols or field.lethal[r, c]:
            return False
    return True


@numba.njit(cache=True)
def distance_heuristic(
    lattice: Lattice, field: LatticeField, cost_penalty: float, goal_row: int, goal_col: int
) -> np.ndarray:
    """Cells of the cheapest path from every cell to the goal cell over ``centre_ok``
    cells, moving by the lattice's primitive steps (and their opposites), a step into cell
    v costing its length times ``1 + cost_penalty * cost[v]``, with no other test (``inf``
    where none joins them). Every search move is such a step between such cells and costs
    at least that, so the field is an admissible and consistent heuristic of every path's
    cost (Nav2's obstacle heuristic, a dynamic programme over the costmap, likewise)."""
    centre_ok = field.centre_ok
    rows, cols = centre_ok.shape
    distance = np.full((rows, cols), np.inf)
    distance[goal_row, goal_col] = 0.0
    heap = [(0.0, goal_row * cols + goal_col)]
    while heap:
        here, node = heapq.heappop(heap)
        row, col = node // cols, node % cols
        if here > distance[row, col]:
            continue
        pricing = 1.0 + cost_penalty * field.cost[row, col]
        for m in range(len(lattice.step_rows)):
            r, c = row + lattice.step_rows[m], col + lattice.step_cols[m]
            if r < 0 or r >= rows or c < 0 or c >= cols or not centre_ok[r, c]:
                continue
            there = here + lattice.step_length[m] * pricing
            if there < distance[r, c]:
                distance[r, c] = there
                heapq.heappush(heap, (there, r * cols + c))
    return distance


@numba.njit(cache=True)
def _turn_sign(kind: int) -> int:
    """+1 for a move turning left, -1 turning right, 0 for a straight move or a turn in
    place."""
    if kind in (ARC_LEFT, REVERSE_LEFT):
        return 1
    if kind in (ARC_RIGHT, REVERSE_RIGHT):
        return -1
    return 0


@numba.njit(cache=True)
def _move_cost(
    lattice: Lattice, field: LatticeField, query: LatticeQuery, k: int, row: int, col: int, previous: int
) -> float:
    """The cost (cells) of primitive k ending at cell (row, col) after a primitive of
    kind ``previous`` (-1 at a start), Nav2's penalties: ``pricing = 1 + cost_penalty *
    cost`` of the end cell; a turn in place ``rotation_penalty * pricing``; a move its
    length times ``pricing``, times ``non_straight_penalty`` for a turning move (plus
    ``change_penalty`` unless the move before turned the same way), times
    ``reverse_penalty`` backwards. Never less than the length (penalties >= 1)."""
    pricing = 1.0 + query.cost_penalty * field.cost[row, col]
    kind = lattice.kind[k]
    if kind in (LEFT, RIGHT):
        return query.rotation_penalty * pricing
    travel = lattice.length[k] * pricing
    turn = _turn_sign(kind)
    if turn != 0:
        same = previous >= 0 and _turn_sign(previous) == turn
        travel *= query.non_straight_penalty if same else query.non_straight_penalty + query.change_penalty
    if kind in (REVERSE, REVERSE_LEFT, REVERSE_RIGHT):
        travel *= query.reverse_penalty
    return travel


@numba.njit(cache=True)
def _centre_passes(lattice: Lattice, field: LatticeField, k: int, row: int, col: int) -> bool:
    """True when primitive k from (row, col) ends on the map on a ``centre_ok`` cell,
    every cell its centre crosses being ``centre_ok`` too."""
    rows, cols = field.centre_ok.shape
    r, c = row + lattice.move_row[k], col + lattice.move_col[k]
    if r < 0 or r >= rows or c < 0 or c >= cols or not field.centre_ok[r, c]:
        return False
    for m in range(lattice.mid_count[k]):
        if not field.centre_ok[row + lattice.mid_rows[k, m], col + lattice.mid_cols[k, m]]:
            return False
    return True


@numba.njit(cache=True)
def _chain(parent: np.ndarray, state: int) -> np.ndarray:
    """The states from a start state to ``state``, start first."""
    count = 1
    node = state
    while parent[node] >= 0:
        node = parent[node]
        count += 1
    states = np.empty(count, dtype=np.int64)
    node = state
    for i in range(count - 1, -1, -1):
        states[i] = node
        node = parent[node]
    return states


@numba.njit(cache=True)
def lattice_search(
    lattice: Lattice, field: LatticeField, query: LatticeQuery
) -> tuple[int, int, np.ndarray, float]:
    """A* from the start states to the goal: (status, states expanded, the path's states
    start first (empty without a path), the path's cost in cells). A state is expanded
    once (the heuristic is consistent) and a primitive is taken only when its stamp is
    free and its centre passes (see :func:`stamp_free`)."""
    rows, cols = field.centre_ok.shape
    bins, per = lattice.bins, lattice.per_heading
    g = np.full(rows * cols * bins, np.inf)
    parent = np.full(rows * cols * bins, -1, dtype=np.int32)
    via = np.full(rows * cols * bins, -1, dtype=np.int8)
    closed = np.zeros(rows * cols * bins, dtype=np.bool_)
    heap = [(0.0, 0.0, np.int64(0))]
    heap.pop()
    for state in query.start_states:
        cell = state // bins
        h = query.heuristic[cell // cols, cell % cols]
        if h == np.inf:
            continue
        g[state] = 0.0
        heapq.heappush(heap, (h, h, np.int64(state)))
    expanded = 0
    while heap:
        _, _, state = heapq.heappop(heap)
        if closed[state]:
            continue
        cell, heading = state // bins, state % bins
        row, col = cell // cols, cell % cols
        if (
            row == query.goal_row
            and col == query.goal_col
            and (query.goal_heading < 0 or heading == query.goal_heading)
        ):
            return STATUS_FOUND, expanded, _chain(parent, state), g[state]
        if query.max_iterations >= 0 and expanded >= query.max_iterations:
            return STATUS_ITERATION_LIMIT, expanded, np.zeros(0, dtype=np.int64), np.inf
        closed[state] = True
        expanded += 1
        if len(query.counts) > 0:
            query.counts[cell] += 1
        for j in range(per):
            k = heading * per + j
            if not _centre_passes(lattice, field, k, row, col):
                continue
            r, c = row + lattice.move_row[k], col + lattice.move_col[k]
            child = (r * cols + c) * bins + lattice.to_heading[k]
            if closed[child]:
                continue
            tentative = g[state] + _move_cost(lattice, field, query, k, r, c, via[state])
            h = query.heuristic[r, c]
            if h == np.inf or tentative >= g[child] or not stamp_free(lattice, field, k, row, col):
                continue
            g[child] = tentative
            parent[child] = state
            via[child] = lattice.kind[k]
            heapq.heappush(heap, (tentative + h, h, np.int64(child)))
    return STATUS_NO_PATH, expanded, np.zeros(0, dtype=np.int64), np.inf
