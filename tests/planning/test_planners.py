"""Conformance of every registered planner, and the optimality claims."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.errors import (
    GoalOccupied,
    NoPathFound,
    OutOfBounds,
    ParameterError,
    StartOccupied,
    UnknownName,
)
from robot_nav.planning import PlannerConfig, bundled_planner_names, make_planner
from robot_nav.planning.result import cell_path_length
from tests.helpers import grid_from_mask, grid_from_rows

GRID_PLANNERS = [name for name in bundled_planner_names() if name != "hybrid_astar"]
"""The bundled 2-D grid planners (hybrid_astar, in (x, y, yaw): test_hybrid_astar.py)."""

OPTIMAL_CONFIGS = [
    PlannerConfig.of("dijkstra"),
    PlannerConfig.of("astar", heuristic="octile"),
    PlannerConfig.of("astar", heuristic="euclidean"),
    PlannerConfig.of("astar", heuristic="chebyshev"),
    PlannerConfig.of("bidirectional_astar", heuristic="octile"),
    PlannerConfig.of("bidirectional_astar", heuristic="euclidean"),
]


def assert_valid_path(grid, cells: np.ndarray, start, goal) -> None:
    assert tuple(cells[0]) == tuple(start) and tuple(cells[-1]) == tuple(goal)
    steps = np.diff(cells, axis=0)
    assert np.all(np.abs(steps).max(axis=1) == 1), "every step moves to a neighbour"
    assert grid.traversable[cells[:, 0], cells[:, 1]].all(), "path enters a blocked cell"
    diagonal = (steps[:, 0] != 0) & (steps[:, 1] != 0)
    for (row, col), (drow, dcol) in zip(cells[:-1][diagonal], steps[diagonal], strict=True):
        assert grid.traversable[row + drow, col] and grid.traversable[row, col + dcol], "corner cut"


def _endpoints(data, occupied: np.ndarray):
    free = np.argwhere(~occupied)
    assume(len(free) >= 2)
    start = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    goal = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    return start, goal


@settings(max_examples=150, deadline=None)
@given(occupied=arrays(bool, st.tuples(st.integers(2, 14), st.integers(2, 14))), data=st.data())
def test_every_planner_returns_a_valid_path_or_raises_no_path(occupied: np.ndarray, data) -> None:
    grid = grid_from_mask(occupied)
    start, goal = _endpoints(data, occupied)
    try:
        optimum = make_planner("dijkstra").plan(grid, start, goal).length_cells
    except NoPathFound:
        optimum = None
    for name in GRID_PLANNERS:
        planner = make_planner(PlannerConfig.of(name, count_expansions=True))
        if optimum is None:
            with pytest.raises(NoPathFound):
                planner.plan(grid, start, goal)
            continue
        result = planner.plan(grid, start, goal)
        assert_valid_path(grid, result.cells, start, goal)
        assert result.length_cells == pytest.approx(cell_path_length(result.cells))
        assert result.length_cells >= optimum - 1e-9
        assert result.nodes_expanded == int(result.expansions.sum())
        assert result.nodes_expanded > 0 or start == goal
        assert result.expansions.shape == occupied.shape
        assert result.search_wall_time_s >= 0.0


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@settings(max_examples=150, deadline=None)
@given(occupied=arrays(bool, st.tuples(st.integers(2, 16), st.integers(2, 16))), data=st.data())
def test_optimal_methods_agree_on_length(occupied: np.ndarray, data) -> None:
    grid = grid_from_mask(occupied)
    start, goal = _endpoints(data, occupied)
    lengths = []
    for config in OPTIMAL_CONFIGS:
        try:
            lengths.append(make_planner(config).plan(grid, start, goal).length_cells)
        except NoPathFound:
            lengths.append(None)
    if lengths[0] is None:
        assert all(length is None for length in lengths)
    else:
        assert lengths == pytest.approx([lengths[0]] * len(lengths), rel=1e-9)


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@settings(max_examples=100, deadline=None)
@given(
    occupied=arrays(bool, st.tuples(st.integers(2, 16), st.integers(2, 16))),
    data=st.data(),
    heuristic=st.sampled_from(["octile", "manhattan", "line_euclidean", "euclidean"]),
)
def test_improved_astar_with_infinite_limit_is_astar(occupied, data, heuristic) -> None:
    grid = grid_from_mask(occupied)
    start, goal = _endpoints(data, occupied)
    astar = make_planner(PlannerConfig.of("astar", heuristic=heuristic, count_expansions=True))
    improved = make_planner(
        PlannerConfig.of(
            "improved_astar", heuristic=heuristic, increment_limit=math.inf, count_expansions=True
        )
    )
    try:
        expected = astar.plan(grid, start, goal)
    except NoPathFound:
        with pytest.raises(NoPathFound):
            improved.plan(grid, start, goal)
        return
    got = improved.plan(grid, start, goal)
    np.testing.assert_array_equal(got.cells, expected.cells)
    np.testing.assert_array_equal(got.expansions, expected.expansions)
    assert got.nodes_expanded == expected.nodes_expanded


def test_four_connected_paths_use_straight_moves_only() -> None:
    grid = grid_from_rows(["....", ".##.", "...."])
    for name in GRID_PLANNERS:
        result = make_planner(PlannerConfig.of(name, neighbours=4)).plan(grid, (0, 0), (2, 3))
        assert np.all(np.abs(np.diff(result.cells, axis=0)).sum(axis=1) == 1)
        assert result.length_cells == 5


def test_no_corner_cutting_between_diagonal_obstacles() -> None:
    grid = grid_from_rows([".#", "#."])
    for name in GRID_PLANNERS:
        with pytest.raises(NoPathFound, match="separate free regions"):
            make_planner(name).plan(grid, (0, 1), (1, 0))


def test_endpoint_errors_say_what_to_do() -> None:
    grid = grid_from_rows(["....#", ".....", "....."], resolution_m=0.1, radius_m=0.1)
    planner = make_planner("improved_astar")
    with pytest.raises(OutOfBounds, match="outside"):
        planner.plan(grid, (0, 0), (3, 0))
    with pytest.raises(StartOccupied, match="obstacle"):
        planner.plan(grid, (2, 4), (0, 0))
    with pytest.raises(GoalOccupied, match="inflation radius"):
        planner.plan(grid, (0, 0), (2, 3))
    unknown = grid_from_rows(["?.", ".."])
    with pytest.raises(GoalOccupied, match="unknown"):
        planner.plan(unknown, (0, 0), (1, 0))


def test_start_equal_to_goal_is_a_zero_length_path() -> None:
    grid = grid_from_rows(["..."])
    for name in GRID_PLANNERS:
        result = make_planner(name).plan(grid, (0, 1), (0, 1))
        assert result.cells.tolist() == [[0, 1]] and result.length_cells == 0.0


def test_unknown_names_raise() -> None:
    with pytest.raises(UnknownName, match="choose one of"):
        make_planner("rrt")
    with pytest.raises(ParameterError, match=r"^AStarParams\.heuristic: expected one of .*got 'taxicab'"):
        make_planner(PlannerConfig.of("astar", heuristic="taxicab"))
    with pytest.raises(ParameterError, match="takes no 'heuristic'"):
        make_planner(PlannerConfig.of("dijkstra", heuristic="octile"))


def test_priority_strategy_defers_and_still_finds_detours() -> None:
    rows = ["." * 30 for _ in range(20)]
    rows = [r[:15] + "#" + r[16:] if 2 <= i <= 19 else r for i, r in enumerate(rows)]
    grid = grid_from_rows(rows)
    start, goal = (10, 2), (10, 27)
    improved = make_planner("improved_astar").plan(grid, start, goal)
    plain = make_planner(PlannerConfig.of("improved_astar", increment_limit=math.inf)).plan(grid, start, goal)
    assert_valid_path(grid, improved.cells, start, goal)
    assert improved.nodes_expanded != plain.nodes_expanded


def test_weighted_astar_is_bounded_suboptimal() -> None:
    rng = np.random.default_rng(3)
    occupied = rng.random((40, 40)) < 0.3
    occupied[0, :] = occupied[:, 39] = False  # guarantees a path along two edges
    grid = grid_from_mask(occupied)
    optimum = make_planner("dijkstra").plan(grid, (0, 0), (39, 39)).length_cells
    weighted = make_planner(PlannerConfig.of("astar", heuristic="octile", weight=2.0)).plan(
        grid, (0, 0), (39, 39)
    )
    assert optimum - 1e-9 <= weighted.length_cells <= 2.0 * optimum + 1e-9
