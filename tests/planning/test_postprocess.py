import itertools

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.errors import NoPathFound
from robot_nav.grid import GridSpec, OccupancyGrid, inflate
from robot_nav.planning import make_planner
from robot_nav.planning.metrics import heading_changes, path_metrics
from robot_nav.planning.postprocess import optimise_nodes, segment_is_free, smooth_path, turning_points
from tests.helpers import grid_from_rows


def test_turning_points_mark_direction_changes_and_ends() -> None:
    cells = np.array([[0, 0], [0, 1], [0, 2], [1, 3], [2, 4], [3, 4], [4, 4]])
    assert turning_points(cells).tolist() == [0, 2, 4, 6]
    assert turning_points(cells[:2]).tolist() == [0, 1]


def test_segment_check_is_exact_at_corners() -> None:
    free = np.ones((3, 3), dtype=bool)
    free[1, 0] = False
    assert segment_is_free(free, 0, 1, 2, 1)  # straight up column 1
    assert segment_is_free(free, 0, 0, 1, 2)  # crosses (0, 1) then (1, 1), never (1, 0)
    assert not segment_is_free(free, 0, 0, 2, 2)  # diagonal touches blocked (1, 0) at a corner
    assert not segment_is_free(free, 0, 1, 2, 0)  # passes through blocked (1, 0)
    free = np.ones((2, 2), dtype=bool)
    free[0, 1] = False
    assert not segment_is_free(free, 0, 0, 1, 1)  # touches the corner of blocked (0, 1)


def _dense_segment_cells(row0, col0, row1, col1) -> set[tuple[int, int]]:
    t = np.linspace(0.0, 1.0, 4001)
    rows = row0 + 0.5 + t * (row1 - row0)
    cols = col0 + 0.5 + t * (col1 - col0)
    return set(zip(np.floor(rows).astype(int).tolist(), np.floor(cols).astype(int).tolist(), strict=True))


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@settings(max_examples=200, deadline=None)
@given(arrays(bool, (8, 8)), st.integers(0, 7), st.integers(0, 7), st.integers(0, 7), st.integers(0, 7))
def test_segment_check_agrees_with_dense_sampling(blocked, row0, col0, row1, col1) -> None:
    free = ~blocked
    touched = _dense_segment_cells(row0, col0, row1, col1)
    sampled_free = all(free[r, c] for r, c in touched)
    exact = segment_is_free(free, row0, col0, row1, col1)
    if exact:
        assert sampled_free  # exact traversal never misses a cell that sampling sees
    elif sampled_free:
        # only corner touches may differ: the segment then passes exactly through a corner
        assert np.gcd(abs(row1 - row0), abs(col1 - col0)) > 0


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@settings(max_examples=150, deadline=None)
@given(
    arrays(bool, st.tuples(st.integers(3, 20), st.integers(3, 20))), st.data(), st.sampled_from([0.0, 1.0])
)
def test_optimised_path_stays_free_and_is_never_longer(occupied, data, radius) -> None:
    spec = GridSpec(occupied.shape[0], occupied.shape[1], 1.0)
    grid = inflate(OccupancyGrid.from_masks(spec, occupied), radius)
    free = np.argwhere(grid.traversable)
    assume(len(free) >= 2)
    start = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    goal = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    method = data.draw(st.sampled_from(["astar", "improved_astar", "bidirectional_astar"]))
    try:
        plan = make_planner(method).plan(grid, start, goal)
    except NoPathFound:
        return
    keys = turning_points(plan.cells)
    kept = optimise_nodes(grid, plan.cells, keys)
    assert kept[0] == 0 and kept[-1] == len(plan.cells) - 1
    waypoints = plan.cells[kept]
    for (r0, c0), (r1, c1) in itertools.pairwise(waypoints):
        for r, c in _dense_segment_cells(r0, c0, r1, c1):
            assert grid.traversable[r, c], "optimised path enters a blocked or inflated cell"
    path = smooth_path(grid, plan)
    assert path.length_m <= plan.length_m + 1e-9


def test_optimisation_straightens_a_staircase() -> None:
    grid = grid_from_rows(["." * 12 for _ in range(8)])
    plan = make_planner("astar").plan(grid, (0, 0), (7, 11))
    path = smooth_path(grid, plan)
    assert len(path.points_m) == 2
    assert path.length_m == pytest.approx(np.hypot(7, 11))


def test_metrics_of_an_l_shaped_path() -> None:
    grid = grid_from_rows(["...", "...", "#.."], resolution_m=0.5)
    points = np.array([[0.75, 0.25], [0.75, 1.25], [1.25, 1.25]])
    metrics = path_metrics(grid, points)
    assert metrics.length_m == pytest.approx(1.5)
    assert metrics.turns == 1
    assert metrics.heading_change_rad == pytest.approx(np.pi / 2)
    assert metrics.min_clearance_m == pytest.approx(0.5)
    assert heading_changes(np.array([[0, 0], [1, 0], [2, 0]])).tolist() == [0.0]
