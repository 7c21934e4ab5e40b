"""Node optimisation with a cost threshold: never shortcuts into high-cost space."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.costmap import Costmap, InflationParams, inflation_costmap
from robot_nav.errors import NoPathFound, ParameterError
from robot_nav.planning import PlannerConfig, make_planner
from robot_nav.planning.metrics import path_metrics, sample_polyline
from robot_nav.planning.pipeline import plan_route
from robot_nav.planning.postprocess import optimise_nodes, smooth_path, turning_points
from tests.helpers import grid_from_mask, grid_from_rows

START = (25, 8)
GOAL = (25, 41)


def pillar_room():
    """A 2.5 m square room at 0.05 m with a 0.5 m x 0.7 m block in the middle, inflated
    by 0.27 m; start and goal on either side of the block."""
    rows = [list("#" + "." * 48 + "#") for _ in range(48)]
    rows = [list("#" * 50), *rows, list("#" * 50)]
    for row in range(18, 32):
        rows[row][20:30] = "#" * 10
    return grid_from_rows(["".join(r) for r in rows], resolution_m=0.05, radius_m=0.27)


@settings(max_examples=100, deadline=None)
@given(arrays(bool, st.tuples(st.integers(3, 16), st.integers(3, 16))), st.data())
def test_without_a_threshold_the_costmap_changes_nothing(occupied, data) -> None:
    grid = grid_from_mask(occupied)
    free = np.argwhere(~occupied)
    assume(len(free) >= 2)
    start = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    goal = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    try:
        cells = make_planner("astar").plan(grid, start, goal).cells
    except NoPathFound:
        return
    keys = turning_points(cells)
    costmap = Costmap(grid.spec, data.draw(arrays(np.uint8, occupied.shape)), InflationParams(0.0))
    expected = optimise_nodes(grid, cells, keys)
    np.testing.assert_array_equal(optimise_nodes(grid, cells, keys, costmap), expected)
    np.testing.assert_array_equal(optimise_nodes(grid, cells, keys, costmap, None), expected)
    np.testing.assert_array_equal(optimise_nodes(grid, cells, keys, costmap, 255), expected)


def test_threshold_keeps_the_smoothed_path_clear_of_the_block() -> None:
    grid = pillar_room()
    costmap = inflation_costmap(grid, InflationParams(0.17))
    plan = make_planner(PlannerConfig.of("astar", cost_weight=2.0)).plan(grid, START, GOAL, costmap)
    keys = turning_points(plan.cells)
    loose = plan.cells[optimise_nodes(grid, plan.cells, keys)]
    bounded_kept = optimise_nodes(grid, plan.cells, keys, costmap, max_cost=100)
    bounded = plan.cells[bounded_kept]
    assert set(bounded_kept) <= set(keys.tolist())
    assert len(bounded) > len(loose)
    clearance_loose = path_metrics(grid, grid.spec.cells_to_world(loose)).min_clearance_m
    clearance_bounded = path_metrics(grid, grid.spec.cells_to_world(bounded)).min_clearance_m
    grid_clearance = path_metrics(grid, grid.spec.cells_to_world(plan.cells)).min_clearance_m
    assert clearance_bounded > clearance_loose + 0.03
    assert clearance_bounded >= grid_clearance - 1e-9
    samples = sample_polyline(grid.spec.cells_to_world(bounded), grid.spec.resolution_m / 4)
    path_cost = costmap.cost[plan.cells[:, 0], plan.cells[:, 1]].max()
    assert costmap.costs_at_world(samples).max() <= max(100, path_cost)
    smoothed = smooth_path(grid, plan, costmap, 100)
    np.testing.assert_allclose(smoothed.points_m, grid.spec.cells_to_world(bounded))


def test_plan_route_applies_the_threshold() -> None:
    grid = pillar_room()
    costmap = inflation_costmap(grid, InflationParams(0.17))
    config = PlannerConfig.of("improved_astar", cost_weight=2.0)
    loose = plan_route(grid, START, GOAL, config, costmap=costmap)
    bounded = plan_route(grid, START, GOAL, config, costmap=costmap, max_cost=100)
    assert bounded.path_metrics.min_clearance_m > loose.path_metrics.min_clearance_m
    np.testing.assert_array_equal(bounded.plan.cells, loose.plan.cells)


@pytest.mark.parametrize("max_cost", [-1, 256, 1.5, True, "100"])
def test_bad_threshold_is_a_parameter_error(max_cost) -> None:
    grid = pillar_room()
    costmap = inflation_costmap(grid, InflationParams(0.17))
    cells = np.array([START, (25, 9), (26, 10)])
    with pytest.raises(ParameterError, match="max_cost"):
        optimise_nodes(grid, cells, np.arange(3), costmap, max_cost)


def test_threshold_without_a_costmap_is_a_parameter_error() -> None:
    grid = pillar_room()
    with pytest.raises(ParameterError, match="needs a costmap"):
        optimise_nodes(grid, np.array([START, (25, 9)]), np.arange(2), None, 100)
