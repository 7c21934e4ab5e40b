"""A planner keeps its search buffers between queries: reused buffers give the results of
a fresh planner, a new grid is noticed, per-cell counts come only when asked for, and a
replanning loop allocates no buffers."""

from __future__ import annotations

import dataclasses
import tracemalloc

import numpy as np
import pytest

from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.errors import NoPathFound, ParameterError
from robot_nav.grid import CellClass
from robot_nav.planning import PlannerConfig, bundled_planner_names, make_planner
from robot_nav.planning.planners import SearchWorkspace
from tests.helpers import grid_from_mask, grid_from_rows

GRID_PLANNERS = [name for name in bundled_planner_names() if name != "hybrid_astar"]
"""The bundled 2-D grid planners (hybrid_astar, in (x, y, yaw): test_hybrid_astar.py)."""


def _random_grid(seed: int, shape: tuple[int, int], density: float):
    occupied = np.random.default_rng(seed).random(shape) < density
    return grid_from_mask(occupied, resolution_m=0.1)


def _free_cells(grid, count: int, seed: int) -> list[tuple[int, int]]:
    free = np.argwhere(grid.traversable)
    picks = np.random.default_rng(seed).choice(len(free), size=count)
    return [tuple(int(v) for v in free[i]) for i in picks]


def _outcome(planner, grid, start, goal, costmap=None):
    try:
        result = planner.plan(grid, start, goal, costmap)
    except NoPathFound as error:
        return str(error)
    expansions = None if result.expansions is None else result.expansions.tolist()
    return result.cells.tolist(), result.nodes_expanded, expansions, result.length_cells, result.cost_cells


@pytest.mark.parametrize("name", GRID_PLANNERS)
def test_a_reused_planner_gives_a_fresh_planners_results_across_queries_and_grids(name: str) -> None:
    grids = [_random_grid(1, (40, 60), 0.25), _random_grid(2, (12, 9), 0.2), _random_grid(3, (70, 50), 0.3)]
    costmaps = [inflation_costmap(grid, InflationParams(0.0, 0.4, 2.0)) for grid in grids]
    counted = PlannerConfig.of(name, count_expansions=True)
    costed = PlannerConfig.of(name, cost_weight=1.5, count_expansions=True)
    reused = {counted: make_planner(counted), costed: make_planner(costed)}
    compared = 0
    for round_index in range(3):  # alternate grids, methods and endpoints, twice over
        for index, grid in enumerate(grids):
            cells = _free_cells(grid, 4, seed=10 * index + round_index % 2)
            for start, goal in zip(cells[::2], cells[1::2], strict=True):
                for config, costmap in ((counted, None), (costed, costmaps[index])):
                    fresh = _outcome(make_planner(config), grid, start, goal, costmap)
                    assert _outcome(reused[config], grid, start, goal, costmap) == fresh
                    compared += 1
    assert compared == 36


def test_a_new_grid_object_is_noticed() -> None:
    open_room = grid_from_rows(["......", "......", "......"])
    walled = grid_from_rows(["..#...", "..#...", "......"])
    planner = make_planner("astar")
    straight = planner.plan(open_room, (2, 0), (2, 5))
    detour = planner.plan(walled, (2, 0), (2, 5))
    assert len(straight.cells) == 6 and len(detour.cells) > 6
    edited = dataclasses.replace(open_room, classes=walled.classes.copy())  # same spec, other cells
    assert planner.plan(edited, (2, 0), (2, 5)).cells.tolist() == detour.cells.tolist()


def test_cells_written_in_place_are_seen_after_bind() -> None:
    # the rule: a planner recognises a grid by identity; writing into grid.classes in
    # place is not noticed until bind() (inflate() builds a new grid for new cells)
    grid = grid_from_rows(["......", "......", "......"])
    planner = make_planner("astar")
    assert len(planner.plan(grid, (2, 0), (2, 5)).cells) == 6
    grid.classes[1:, 2] = CellClass.OCCUPIED
    planner.bind(grid)
    expected = make_planner("astar").plan(grid, (2, 0), (2, 5))
    assert planner.plan(grid, (2, 0), (2, 5)).cells.tolist() == expected.cells.tolist()
    assert len(expected.cells) > 6


@pytest.mark.parametrize("name", GRID_PLANNERS)
def test_per_cell_counts_only_when_asked_for(name: str) -> None:
    grid = _random_grid(4, (30, 30), 0.2)
    start, goal = _free_cells(grid, 2, seed=4)
    plain = make_planner(name).plan(grid, start, goal)
    counted = make_planner(PlannerConfig.of(name, count_expansions=True)).plan(grid, start, goal)
    assert plain.expansions is None
    assert counted.expansions.shape == grid.spec.shape and counted.expansions.dtype == np.int32
    assert int(counted.expansions.sum()) == counted.nodes_expanded == plain.nodes_expanded
    assert counted.cells.tolist() == plain.cells.tolist()
    with pytest.raises(ParameterError, match="count_expansions"):
        make_planner(PlannerConfig.of(name, count_expansions=1))


def test_count_expansions_stays_out_of_the_config_repr() -> None:
    # a sweep's settings fingerprint is the repr of its settings: asking for counts
    # changes no search, so it must not change the fingerprint
    assert repr(PlannerConfig.of("astar", count_expansions=True)) == repr(PlannerConfig.of("astar"))


@pytest.mark.parametrize("name", GRID_PLANNERS)
def test_a_replanning_loop_allocates_no_buffers(name: str) -> None:
    grid = _random_grid(5, (300, 300), 0.05)
    costmap = inflation_costmap(grid, InflationParams(0.0, 0.4, 2.0))
    planner = make_planner(PlannerConfig.of(name, cost_weight=1.0))
    start, goal = _free_cells(grid, 2, seed=5)
    free = np.argwhere(grid.traversable)
    near = next(tuple(int(v) for v in cell) for cell in free if grid.traversable[cell[0], cell[1] + 1])
    beside = (near[0], near[1] + 1)
    planner.plan(grid, start, goal, costmap)
    workspace = planner.workspace
    buffers = [workspace.passable, workspace.best_g, workspace.mark, workspace.parent_step, workspace.heap]
    tracemalloc.start()
    try:
        for _ in range(20):
            planner.plan(grid, near, beside, costmap)
            planner.plan(grid, start, goal, costmap)
        before, _ = tracemalloc.get_traced_memory()
        tracemalloc.reset_peak()
        planner.plan(grid, near, beside, costmap)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    now = [workspace.passable, workspace.best_g, workspace.mark, workspace.parent_step, workspace.heap]
    assert all(a is b for a, b in zip(buffers, now, strict=True))
    # a per-query buffer of the grid's size would be 90 kB (bool) to 720 kB (float64)
    assert peak - before < 16_000


def test_a_full_heap_is_searched_again_with_bigger_heaps() -> None:
    grid = _random_grid(6, (40, 40), 0.2)
    start, goal = _free_cells(grid, 2, seed=6)
    for name in GRID_PLANNERS:
        config = PlannerConfig.of(name, count_expansions=True)
        expected = _outcome(make_planner(config), grid, start, goal)
        planner = make_planner(config)
        planner.workspace = SearchWorkspace(heap_capacity=1)
        assert _outcome(planner, grid, start, goal) == expected
        assert planner.workspace.heap_capacity > 1
    with pytest.raises(ParameterError, match="heap_capacity"):
        SearchWorkspace(heap_capacity=0)


def test_generation_stamps_wrap_around_safely() -> None:
    grid = _random_grid(7, (25, 25), 0.2)
    start, goal = _free_cells(grid, 2, seed=7)
    config = PlannerConfig.of("bidirectional_astar", count_expansions=True)
    expected = _outcome(make_planner(config), grid, start, goal)
    planner = make_planner(config)
    planner.plan(grid, start, goal)
    planner.workspace.generation = np.iinfo(np.int32).max - 3  # the next query would overflow
    assert _outcome(planner, grid, start, goal) == expected
    assert planner.workspace.generation == 2
    assert _outcome(planner, grid, start, goal) == expected
