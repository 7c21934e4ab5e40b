"""Cost-aware planning: cost_weight 0 is today's search, cost_weight > 0 keeps away from
walls, and the optimal methods stay optimal for the weighted cost."""

import heapq
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.costmap import INSCRIBED, Costmap, InflationParams, inflation_costmap
from robot_nav.errors import NoPathFound, ParameterError
from robot_nav.grid import GridSpec, InflatedGrid, OccupancyGrid, inflate
from robot_nav.planning import PlannerConfig, bundled_planner_names, make_planner
from robot_nav.planning.pipeline import plan_route
from robot_nav.planning.planners import step_penalty
from robot_nav.planning.result import cell_path_cost
from tests.helpers import grid_from_mask, grid_from_rows

GRID_PLANNERS = [name for name in bundled_planner_names() if name != "hybrid_astar"]
"""The bundled 2-D grid planners (hybrid_astar, in (x, y, yaw): test_hybrid_astar.py)."""

ROBOT = InflationParams(inscribed_radius_m=0.17)
CORRIDOR_START = (6, 7)
CORRIDOR_GOAL = (6, 52)


def corridor() -> InflatedGrid:
    """A 1.2 m x 3 m walled corridor at 0.05 m, inflated by 0.27 m; start and goal on
    the first free row above the bottom wall, so the shortest path hugs that wall."""
    rows = ["#" * 60] + ["#" + "." * 58 + "#" for _ in range(22)] + ["#" * 60]
    return grid_from_rows(rows, resolution_m=0.05, radius_m=0.27)


def pillar_room() -> InflatedGrid:
    """A 2.5 m square room at 0.05 m with a 0.5 m x 0.7 m block in the middle."""
    rows = [list("#" + "." * 48 + "#") for _ in range(48)]
    rows = [list("#" * 50), *rows, list("#" * 50)]
    for row in range(18, 32):
        rows[row][20:30] = "#" * 10
    return grid_from_rows(["".join(r) for r in rows], resolution_m=0.05, radius_m=0.27)


def random_grid(seed: int, shape: tuple[int, int], density: float) -> InflatedGrid:
    occupied = np.random.default_rng(seed).random(shape) < density
    return grid_from_mask(occupied, resolution_m=0.1)


def _free_pair(grid: InflatedGrid, seed: int) -> tuple[tuple[int, int], tuple[int, int]]:
    free = np.argwhere(grid.traversable)
    rng = np.random.default_rng(seed)
    first, second = rng.choice(len(free), size=2, replace=False)
    return tuple(int(v) for v in free[first]), tuple(int(v) for v in free[second])


def _cases() -> list[tuple[InflatedGrid, tuple[int, int], tuple[int, int]]]:
    cases = [(corridor(), CORRIDOR_START, CORRIDOR_GOAL), (pillar_room(), (25, 8), (25, 41))]
    for seed in range(4):
        grid = random_grid(seed, (30, 40), 0.25)
        cases.append((grid, *_free_pair(grid, seed)))
    return cases


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@pytest.mark.parametrize("name", GRID_PLANNERS)
def test_cost_weight_zero_plans_exactly_as_without_costs(name: str) -> None:
    compared = 0
    for grid, start, goal in _cases():
        costmap = inflation_costmap(grid, InflationParams(0.0, 0.5, 3.0))
        plain = make_planner(PlannerConfig.of(name, cost_weight=0.0, count_expansions=True))
        try:
            expected = plain.plan(grid, start, goal)
        except NoPathFound:
            with pytest.raises(NoPathFound):
                make_planner(PlannerConfig.of(name, cost_weight=0.0)).plan(grid, start, goal, costmap)
            continue
        zero_weight = PlannerConfig.of(name, cost_weight=0.0, count_expansions=True)
        for got in (
            plain.plan(grid, start, goal, costmap),
            make_planner(zero_weight).plan(grid, start, goal, costmap=costmap),
        ):
            np.testing.assert_array_equal(got.cells, expected.cells)
            np.testing.assert_array_equal(got.expansions, expected.expansions)
            assert got.nodes_expanded == expected.nodes_expanded
            assert got.length_cells == expected.length_cells == got.cost_cells
        compared += 1
    assert compared >= 4


@pytest.mark.parametrize("name", GRID_PLANNERS)
def test_cost_weight_moves_the_path_off_the_wall(name: str) -> None:
    # the comparison above would see this: a weight > 0 changes the path and the counts
    grid = corridor()
    costmap = inflation_costmap(grid, ROBOT)
    plain = make_planner(name).plan(grid, CORRIDOR_START, CORRIDOR_GOAL)
    costed = make_planner(PlannerConfig.of(name, cost_weight=2.0)).plan(
        grid, CORRIDOR_START, CORRIDOR_GOAL, costmap
    )
    assert plain.cells[:, 0].tolist() == [CORRIDOR_START[0]] * len(plain.cells)  # hugs the wall
    plain_clearance = grid.clearance_m[plain.cells[:, 0], plain.cells[:, 1]]
    costed_clearance = grid.clearance_m[costed.cells[:, 0], costed.cells[:, 1]]
    assert np.median(costed_clearance) > np.median(plain_clearance) + 0.15
    assert costed.length_cells > plain.length_cells
    penalty = step_penalty(costmap, 2.0)
    assert costed.cost_cells == pytest.approx(cell_path_cost(costed.cells, penalty), rel=1e-9)
    assert costed.cost_cells < cell_path_cost(plain.cells, penalty)


@pytest.mark.parametrize("name", GRID_PLANNERS)
@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("grid_radius_m", [0.17, 0.27])
def test_costed_paths_enter_only_free_cells_below_inscribed(
    name: str, seed: int, grid_radius_m: float
) -> None:
    rng = np.random.default_rng(seed)
    occupied = np.zeros((60, 60), dtype=bool)
    occupied[rng.integers(0, 60, 8), rng.integers(0, 60, 8)] = True
    occupied[rng.integers(0, 60), 10:50] = True
    grid = inflate(OccupancyGrid.from_masks(GridSpec(60, 60, 0.05), occupied), grid_radius_m)
    start, goal = _free_pair(grid, seed)
    costmap = inflation_costmap(grid, ROBOT)
    try:
        result = make_planner(PlannerConfig.of(name, cost_weight=3.0)).plan(grid, start, goal, costmap)
    except NoPathFound:
        return
    assert grid.traversable[result.cells[:, 0], result.cells[:, 1]].all()
    assert (costmap.cost[result.cells[:, 0], result.cells[:, 1]] < INSCRIBED).all()


def reference_cost(free: np.ndarray, penalty: np.ndarray, start, goal) -> float | None:
    """Plain-Python Dijkstra with the planners' rules: 8 neighbours, no corner cutting,
    a step costs its length x (1 + penalty of the cell entered)."""
    rows, cols = free.shape
    best = {start: 0.0}
    heap = [(0.0, start)]
    while heap:
        g, (row, col) = heapq.heappop(heap)
        if (row, col) == goal:
            return g
        if g > best[(row, col)]:
            continue
        for drow in (-1, 0, 1):
            for dcol in (-1, 0, 1):
                nrow, ncol = row + drow, col + dcol
                if (drow, dcol) == (0, 0) or not (0 <= nrow < rows and 0 <= ncol < cols):
                    continue
                if not free[nrow, ncol] or (drow and dcol and not (free[nrow, col] and free[row, ncol])):
                    continue
                step = math.sqrt(2.0) if drow and dcol else 1.0
                g_new = g + step * (1.0 + penalty[nrow, ncol])
                if g_new < best.get((nrow, ncol), math.inf):
                    best[(nrow, ncol)] = g_new
                    heapq.heappush(heap, (g_new, (nrow, ncol)))
    return None


@settings(max_examples=60, deadline=None)
@given(
    occupied=arrays(bool, st.tuples(st.integers(2, 12), st.integers(2, 12))),
    data=st.data(),
    weight=st.sampled_from([0.5, 2.0, 10.0]),
)
def test_optimal_methods_find_the_cheapest_weighted_path(occupied, data, weight) -> None:
    grid = grid_from_mask(occupied)
    free = np.argwhere(~occupied)
    assume(len(free) >= 2)
    start = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    goal = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    cost = data.draw(arrays(np.uint8, occupied.shape))
    costmap = Costmap(grid.spec, cost, InflationParams(0.0))
    optimum = reference_cost(grid.traversable, step_penalty(costmap, weight), start, goal)
    for config in (
        PlannerConfig.of("dijkstra", cost_weight=weight),
        PlannerConfig.of("astar", heuristic="octile", cost_weight=weight),
        PlannerConfig.of("bidirectional_astar", heuristic="octile", cost_weight=weight),
    ):
        planner = make_planner(config)
        if optimum is None:
            with pytest.raises(NoPathFound):
                planner.plan(grid, start, goal, costmap)
            continue
        result = planner.plan(grid, start, goal, costmap)
        assert result.cost_cells == pytest.approx(optimum, rel=1e-9, abs=1e-9), config.label


def test_improved_astar_with_infinite_limit_is_astar_on_costs() -> None:
    grid = pillar_room()
    costmap = inflation_costmap(grid, ROBOT)
    for heuristic in ("octile", "line_euclidean"):
        astar = make_planner(PlannerConfig.of("astar", heuristic=heuristic, cost_weight=2.0))
        improved = make_planner(
            PlannerConfig.of("improved_astar", heuristic=heuristic, increment_limit=math.inf, cost_weight=2.0)
        )
        expected = astar.plan(grid, (25, 8), (25, 41), costmap)
        got = improved.plan(grid, (25, 8), (25, 41), costmap)
        np.testing.assert_array_equal(got.cells, expected.cells)
        assert got.nodes_expanded == expected.nodes_expanded


@pytest.mark.parametrize("name", GRID_PLANNERS)
def test_cost_weight_without_a_costmap_prices_nothing_and_out_of_range_is_an_error(name: str) -> None:
    grid = corridor()
    weighted = make_planner(PlannerConfig.of(name, cost_weight=1.0)).plan(grid, CORRIDOR_START, CORRIDOR_GOAL)
    plain = make_planner(PlannerConfig.of(name, cost_weight=0.0)).plan(grid, CORRIDOR_START, CORRIDOR_GOAL)
    np.testing.assert_array_equal(weighted.cells, plain.cells)
    assert weighted.cost_cells == plain.cost_cells == plain.length_cells
    other = inflation_costmap(pillar_room(), ROBOT)
    for weight in (0.0, 1.0):
        with pytest.raises(ParameterError, match="does not match"):
            make_planner(PlannerConfig.of(name, cost_weight=weight)).plan(
                grid, CORRIDOR_START, CORRIDOR_GOAL, other
            )
    for bad in (-0.5, math.nan, math.inf):
        with pytest.raises(ParameterError, match="cost_weight"):
            make_planner(PlannerConfig.of(name, cost_weight=bad))


def test_plan_route_passes_the_costmap_through() -> None:
    grid = corridor()
    costmap = inflation_costmap(grid, ROBOT)
    config = PlannerConfig.of("astar", cost_weight=2.0)
    route = plan_route(grid, CORRIDOR_START, CORRIDOR_GOAL, config, costmap=costmap)
    plain = plan_route(grid, CORRIDOR_START, CORRIDOR_GOAL, "astar")
    assert route.grid_metrics.min_clearance_m == pytest.approx(plain.grid_metrics.min_clearance_m)
    assert route.plan.cost_cells > route.plan.length_cells > plain.plan.length_cells
    uncosted = plan_route(grid, CORRIDOR_START, CORRIDOR_GOAL, config)  # no costmap: nothing to price
    assert uncosted.plan.cost_cells == uncosted.plan.length_cells == plain.plan.length_cells
