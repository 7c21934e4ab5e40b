"""The compiled planners search exactly as a plain-Python transcription of their rules:
same paths, same node counts, same per-cell counts, for every method, heuristic,
increment limit and cost weight (so speed-ups of the kernels cannot change a search)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.costmap import Costmap, InflationParams
from robot_nav.errors import NoPathFound
from robot_nav.planning import PlannerConfig, make_planner
from robot_nav.planning.heuristics import HeuristicParams, start_goal_line
from robot_nav.planning.planners import step_penalty
from tests.helpers import grid_from_mask

SQRT2 = math.sqrt(2.0)
EPSILON = 1e-9
# (drow, dcol) in the kernels' order: 4 straight steps, then 4 diagonal ones
STEPS = [(0, 1), (1, 0), (0, -1), (-1, 0), (1, 1), (1, -1), (-1, 1), (-1, -1)]


def heap_push(heap: list, entry: tuple) -> None:
    """Binary heap insert on (key, tie); an entry stops below an equal one."""
    heap.append(entry)
    position = len(heap) - 1
    while position > 0:
        parent = (position - 1) // 2
        if heap[parent][:2] <= entry[:2]:
            break
        heap[position] = heap[parent]
        position = parent
    heap[position] = entry


def heap_pop(heap: list) -> tuple:
    """Binary heap removal: the last entry sifts down from the top, taking the right
    child only when it is strictly smaller, and stopping above an equal child."""
    top = heap[0]
    last = heap.pop()
    if heap:
        position = 0
        while 2 * position + 1 < len(heap):
            child = 2 * position + 1
            if child + 1 < len(heap) and heap[child + 1][:2] < heap[child][:2]:
                child += 1
            if last[:2] <= heap[child][:2]:
                break
            heap[position] = heap[child]
            position = child
        heap[position] = last
    return top


def heuristic(name: str, line: np.ndarray, d1: float, d2: float):
    a, b, c, norm = (float(v) for v in line)

    def value(row: int, col: int, target: tuple[int, int]) -> float:
        drow, dcol = abs(row - target[0]), abs(col - target[1])
        if name == "manhattan":
            return float(drow + dcol)
        if name == "euclidean":
            return math.sqrt(drow * drow + dcol * dcol)
        if name == "octile":
            return max(drow, dcol) + (SQRT2 - 1.0) * min(drow, dcol)
        if name == "chebyshev":
            return float(max(drow, dcol))
        if name == "line_euclidean":
            to_line = abs(a * col + b * row + c) / norm if norm > 0.0 else 0.0
            return d1 * to_line + d2 * math.sqrt(drow * drow + dcol * dcol)
        return 0.0

    return value


def neighbours_of(free: np.ndarray, cell: tuple[int, int], count: int):
    """(neighbour, step length) in the kernels' order, without corner cutting."""
    rows, cols = free.shape

    def open_cell(row: int, col: int) -> bool:
        return 0 <= row < rows and 0 <= col < cols and bool(free[row, col])

    row, col = cell
    for index, (drow, dcol) in enumerate(STEPS[:count]):
        if not open_cell(row + drow, col + dcol):
            continue
        if index >= 4 and not (open_cell(row + drow, col) and open_cell(row, col + dcol)):
            continue
        yield (row + drow, col + dcol), SQRT2 if index >= 4 else 1.0


def chain(parent: dict, origin, end) -> list:
    cells = [end]
    while cells[-1] != origin:
        cells.append(parent[cells[-1]])
    return cells[::-1]


def best_first(free, penalty, start, goal, count, h, weight, limit):
    """A* with the priority strategy (limit inf: plain A*), lazy deletion, reopening."""
    best, closed, parent = {start: 0.0}, set(), {}
    counts = np.zeros(free.shape, dtype=np.int32)
    open_heap, deferred = [], []
    heap_push(open_heap, (weight * h(*start, goal), 0.0, start))
    expanded = 0
    while open_heap or deferred:
        f_node, tie, node = heap_pop(open_heap if open_heap else deferred)
        if node in closed or -tie != best[node]:
            continue
        closed.add(node)
        counts[node] += 1
        expanded += 1
        if node == goal:
            return chain(parent, start, goal), expanded, counts
        for nxt, step in neighbours_of(free, node, count):
            g_new = -tie + step
            if penalty is not None:
                g_new += step * penalty[nxt]
            if g_new >= best.get(nxt, math.inf) - EPSILON:
                continue
            best[nxt], parent[nxt] = g_new, node
            closed.discard(nxt)
            f_new = g_new + weight * h(*nxt, goal)
            heap_push(open_heap if f_new - f_node <= limit else deferred, (f_new, -g_new, nxt))
    return None, expanded, counts


def bidirectional(free, penalty, start, goal, count, h, weight):
    """Bidirectional A*: the side with the lower top f expands; stop when a top f
    reaches the best meeting cost."""
    best, closed, parent = [{start: 0.0}, {goal: 0.0}], [set(), set()], [{}, {}]
    targets = [goal, start]
    counts = np.zeros(free.shape, dtype=np.int32)
    heaps: list[list] = [[], []]
    for side, origin in enumerate((start, goal)):
        heap_push(heaps[side], (weight * h(*origin, targets[side]), 0.0, origin))
    mu, meet = (0.0, start) if start == goal else (math.inf, None)
    expanded = 0
    while True:
        for side in range(2):
            while heaps[side] and (
                heaps[side][0][2] in closed[side] or -heaps[side][0][1] != best[side][heaps[side][0][2]]
            ):
                heap_pop(heaps[side])
        if not heaps[0] or not heaps[1] or max(heaps[0][0][0], heaps[1][0][0]) >= mu:
            break
        side = 0 if heaps[0][0][0] <= heaps[1][0][0] else 1
        _, tie, node = heap_pop(heaps[side])
        closed[side].add(node)
        counts[node] += 1
        expanded += 1
        for nxt, step in neighbours_of(free, node, count):
            g_new = -tie + step
            if penalty is not None:
                g_new += step * penalty[nxt if side == 0 else node]
            if g_new >= best[side].get(nxt, math.inf) - EPSILON:
                continue
            best[side][nxt], parent[side][nxt] = g_new, node
            closed[side].discard(nxt)
            if g_new + best[1 - side].get(nxt, math.inf) < mu:
                mu, meet = g_new + best[1 - side][nxt], nxt
            heap_push(heaps[side], (g_new + weight * h(*nxt, targets[side]), -g_new, nxt))
    if meet is None:
        return None, expanded, counts
    return chain(parent[0], start, meet) + chain(parent[1], goal, meet)[::-1][1:], expanded, counts


CONFIGS = [
    PlannerConfig.of("dijkstra"),
    PlannerConfig.of("dijkstra", neighbours=4),
    *(
        PlannerConfig.of("astar", heuristic=h)
        for h in ("octile", "manhattan", "euclidean", "chebyshev", "line_euclidean")
    ),
    PlannerConfig.of("astar", heuristic="octile", weight=1.7),
    PlannerConfig.of("astar", heuristic="euclidean", neighbours=4),
    PlannerConfig.of("improved_astar"),
    PlannerConfig.of("improved_astar", increment_limit=0.0),
    PlannerConfig.of("improved_astar", heuristic="octile", increment_limit=1.0),
    PlannerConfig.of("improved_astar", line_weight=1.0, goal_weight=0.5, increment_limit=2.0),
    PlannerConfig.of("bidirectional_astar", heuristic="octile"),
    PlannerConfig.of("bidirectional_astar", heuristic="manhattan"),
    PlannerConfig.of("bidirectional_astar", heuristic="line_euclidean", neighbours=4),
]

SHARED: dict[PlannerConfig, object] = {}
"""One planner per config for every example, so reused workspaces are exercised too."""


def shared_planner(config: PlannerConfig):
    if config not in SHARED:
        SHARED[config] = make_planner(config)
    return SHARED[config]


def reference(config: PlannerConfig, grid, penalty, start, goal):
    chosen = config.params
    params = HeuristicParams("zero") if config.method == "dijkstra" else chosen.heuristic_params
    h = heuristic(params.name, start_goal_line(start, goal), params.line_weight, params.goal_weight)
    free = grid.traversable
    if config.method == "bidirectional_astar":
        return bidirectional(free, penalty, start, goal, chosen.neighbours, h, params.weight)
    limit = chosen.increment_limit if config.method == "improved_astar" else math.inf
    return best_first(free, penalty, start, goal, chosen.neighbours, h, params.weight, limit)


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@settings(max_examples=120, deadline=None)
@given(
    occupied=arrays(bool, st.tuples(st.integers(1, 11), st.integers(1, 11))),
    data=st.data(),
    config=st.sampled_from(CONFIGS),
    cost_weight=st.sampled_from([0.0, 0.0, 0.7, 4.0]),
)
def test_planners_search_exactly_as_the_plain_reference(occupied, data, config, cost_weight) -> None:
    grid = grid_from_mask(occupied)
    free = np.argwhere(~occupied)
    assume(len(free) >= 1)
    start = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    goal = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    costmap, penalty = None, None
    if cost_weight > 0.0:
        costmap = Costmap(grid.spec, data.draw(arrays(np.uint8, occupied.shape)), InflationParams(0.0))
        penalty = step_penalty(costmap, cost_weight)
    counted = config.with_params(cost_weight=cost_weight, count_expansions=True)
    cells, expanded, counts = reference(config, grid, penalty, start, goal)
    for planner in (make_planner(counted), shared_planner(counted)):
        if cells is None:
            try:
                planner.plan(grid, start, goal, costmap)
            except NoPathFound as error:
                assert f"expanded {expanded} nodes" in str(error)
                continue
            raise AssertionError("the reference found no path")
        result = planner.plan(grid, start, goal, costmap)
        assert result.cells.tolist() == [list(cell) for cell in cells]
        assert result.nodes_expanded == expanded
        if result.expansions is not None:
            np.testing.assert_array_equal(result.expansions, counts)
