"""The live costmap: raytrace clearing and endpoint marking on tiny grids, and the
incremental inflation equal to inflating the map's obstacles and the marks from scratch."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.costmap import INSCRIBED, LETHAL, InflationParams, inflation_costmap
from robot_nav.costmap.layers import LiveCostmap, ObstacleLayerParams
from robot_nav.errors import ParameterError
from robot_nav.grid import GridSpec
from robot_nav.grid.inflate import inflate
from robot_nav.grid.occupancy import OccupancyGrid
from tests.helpers import grid_from_rows

RESOLUTION_M = 0.1


# Nav2's ranges and marking in the cell of the return itself
NAV2_LAYER = ObstacleLayerParams(raytrace_max_range_m=3.0, mark_depth_cells=0.0)


def _empty(
    rows: int = 20,
    cols: int = 30,
    walls: list[tuple[int, int]] = (),
    params: ObstacleLayerParams = NAV2_LAYER,
    grid_radius_m: float = 0.25,
    inflation_radius_m: float = 0.5,
) -> LiveCostmap:
    occupied = np.zeros((rows, cols), dtype=bool)
    for row, col in walls:
        occupied[row, col] = True
    grid = inflate(OccupancyGrid.from_masks(GridSpec(rows, cols, RESOLUTION_M), occupied), grid_radius_m)
    costmap = inflation_costmap(grid, InflationParams(0.2, inflation_radius_m, 5.0))
    return LiveCostmap(grid, costmap, params)


def _scan(live: LiveCostmap, origin: tuple[float, float], rays: list[tuple[float, float]]) -> int:
    angles = np.array([angle for angle, _ in rays], dtype=np.float64)
    ranges = np.array([distance for _, distance in rays], dtype=np.float64)
    return live.update(origin, angles, ranges)


def test_a_return_marks_its_cell_and_the_next_scan_clears_it() -> None:
    live = _empty()
    origin = (0.55, 1.05)  # centre of cell (row 10, col 5)
    assert _scan(live, origin, [(0.0, 0.8)]) == 1
    assert np.argwhere(live.marked).tolist() == [[10, 13]]
    assert live.costmap.cost[10, 13] == LETHAL and live.grid.class_at(10, 13).name == "OCCUPIED"
    assert live.costmap.cost[10, 12] == INSCRIBED and live.grid.class_at(10, 12).name == "INFLATED"
    # the same ray now returns farther: the ray passes the old mark and clears it
    assert _scan(live, origin, [(0.0, 1.6)]) == 2
    assert np.argwhere(live.marked).tolist() == [[10, 21]]
    assert live.costmap.cost[10, 13] == 0 and live.grid.class_at(10, 13).name == "FREE"
    # no return clears up to raytrace_max_range (3 m here: past the grid's edge)
    assert _scan(live, origin, [(0.0, math.inf)]) == 1
    assert not live.marked.any()
    np.testing.assert_array_equal(live.costmap.cost, live.static_costmap.cost)


def test_ranges_bound_marking_and_clearing() -> None:
    live = _empty(
        params=ObstacleLayerParams(obstacle_max_range_m=1.0, raytrace_max_range_m=1.2, mark_depth_cells=0.0)
    )
    origin = (0.55, 1.05)
    assert _scan(live, origin, [(0.0, 1.1)]) == 0, "beyond obstacle_max_range: not marked"
    _scan(live, origin, [(0.0, 0.6), (math.pi / 2, 0.6)])
    assert live.marked[10, 11] and live.marked[16, 5]
    # a return at 2 m clears only to raytrace_max_range 1.2 m: both marks lie within it
    _scan(live, origin, [(0.0, 2.0)])
    assert not live.marked[10, 11] and live.marked[16, 5]
    _scan(live, origin, [(math.pi / 2, math.nan)])  # an invalid reading neither clears nor marks
    assert live.marked[16, 5]


def test_diagonal_ray_clears_every_cell_it_crosses() -> None:
    live = _empty()
    origin = (0.55, 0.55)
    angle = math.atan2(1.0, 1.0)
    for distance in (0.3, 0.6, 0.9):
        _scan(live, origin, [(angle, distance)])
    _scan(live, origin, [(angle, 1.4)])
    assert np.argwhere(live.marked).tolist() == [[15, 15]]


def test_the_default_marks_half_a_cell_behind_the_return() -> None:
    origin = (0.55, 1.05)
    for distance_m, column in ((0.78, 13), (0.82, 14)):
        # returns at x 1.33 and 1.37 both lie in column 13; half a cell on, at x 1.38 and
        # 1.42, the first is still in column 13 and the second in column 14
        live = _empty(params=ObstacleLayerParams())
        _scan(live, origin, [(0.0, distance_m)])
        assert np.argwhere(live.marked).tolist() == [[10, column]]
    assert ObstacleLayerParams().raytrace_max_range_m == ObstacleLayerParams().obstacle_max_range_m


def test_a_return_beside_a_mapped_wall_is_the_wall() -> None:
    live = _empty(walls=[(r, 20) for r in range(20)])
    origin = (0.55, 1.05)
    # the wall's cells are column 20 (x 2.0-2.1): a return at x 1.99 lands in column 19
    assert _scan(live, origin, [(0.0, 1.44)]) == 0
    # two cells in front of the wall's cells is still the wall (static_match_cells 2) ...
    assert _scan(live, origin, [(0.0, 1.25)]) == 0
    # ... three cells in front is a new obstacle
    assert _scan(live, origin, [(0.0, 1.2)]) == 1


def test_clear_around_unmarks_a_square() -> None:
    live = _empty()
    origin = (1.55, 1.05)
    _scan(live, origin, [(0.0, 0.5), (math.pi, 0.5), (math.pi / 2, 0.8)])
    assert live.marked.sum() == 3
    assert live.clear_around(1.55, 1.05, 1.2) == 2  # the two marks 0.5 m away, not the one 0.8 m away
    assert live.marked.sum() == 1 and live.marked[18, 15]
    live.reset()
    assert not live.marked.any() and live.version == 0
    np.testing.assert_array_equal(live.grid.classes, live.static_grid.classes)


def test_clear_within_sees_marks() -> None:
    live = _empty(40, 40)
    assert live.costmap.clear_within(2.05, 2.05, 0.5)
    _scan(live, (2.05, 2.05), [(0.0, 0.9)])
    assert not live.costmap.clear_within(2.05, 2.05, 0.5)
    assert live.static_costmap.clear_within(2.05, 2.05, 0.5)


RANGES = st.one_of(st.floats(0.05, 3.5), st.just(math.inf), st.just(math.nan))


@settings(max_examples=60, deadline=None)
@given(
    walls=st.lists(st.tuples(st.integers(0, 14), st.integers(0, 19)), max_size=12),
    scans=st.lists(
        st.tuples(
            st.floats(0.1, 1.9),
            st.floats(0.1, 1.4),
            st.lists(st.tuples(st.floats(-math.pi, math.pi), RANGES), min_size=1, max_size=12),
            st.one_of(st.none(), st.floats(0.2, 1.5)),
        ),
        min_size=1,
        max_size=5,
    ),
    radii=st.sampled_from([(0.25, 0.5), (0.25, 0.62), (0.33, 0.47), (0.15, 0.25)]),
    depth=st.sampled_from([0.0, 0.5]),
)
def test_incremental_layers_equal_inflating_from_scratch(walls, scans, radii, depth) -> None:
    """Also with radii that are no whole number of cells, rays without a return or a
    reading, and clearing around the robot."""
    params = ObstacleLayerParams(raytrace_max_range_m=3.0, mark_depth_cells=depth)
    live = _empty(15, 20, walls, params, grid_radius_m=radii[0], inflation_radius_m=radii[1])
    for x_m, y_m, rays, reset_m in scans:
        _scan(live, (x_m, y_m), rays)
        if reset_m is not None:
            live.clear_around(x_m, y_m, reset_m)
        occupied = live.static_grid.classes == 2
        union = OccupancyGrid.from_masks(live.grid.spec, occupied | live.marked)
        fresh_grid = inflate(union, live.static_grid.radius_m)
        fresh = inflation_costmap(fresh_grid, live.static_costmap.params)
        np.testing.assert_array_equal(live.costmap.cost, fresh.cost)
        np.testing.assert_array_equal(live.grid.classes, fresh_grid.classes)
        near = fresh_grid.clearance_m <= max(radii)
        np.testing.assert_allclose(live.grid.clearance_m[near], fresh_grid.clearance_m[near])
        snapshot_grid, snapshot_costmap = live.snapshot()
        np.testing.assert_array_equal(snapshot_costmap.cost, live.costmap.cost)
        assert snapshot_grid.classes is not live.grid.classes


def test_marks_on_a_static_grid_text_picture() -> None:
    grid = grid_from_rows(["..........", "..........", ".........."], resolution_m=1.0)
    live = LiveCostmap(
        grid,
        inflation_costmap(grid, InflationParams(0.0, 0.0, 1.0)),
        ObstacleLayerParams(obstacle_max_range_m=20.0, raytrace_max_range_m=20.0),
    )
    # the return at x 5.5 (column 5), marked half a cell behind: x 6.0, column 6
    live.update((0.5, 1.5), np.array([0.0]), np.array([5.0]))
    assert live.marked[1].tolist() == [False] * 6 + [True] + [False] * 3


@pytest.mark.parametrize(
    "values",
    [
        {"obstacle_max_range_m": -1.0},
        {"obstacle_min_range_m": 3.0},
        {"raytrace_min_range_m": 4.0},
        {"static_match_cells": math.inf},
    ],
)
def test_bad_layer_parameters_are_errors(values: dict) -> None:
    with pytest.raises(ParameterError):
        ObstacleLayerParams(**values)


def test_a_cell_cleared_and_marked_again_by_one_scan_is_no_change() -> None:
    live = _empty()
    origin = (0.55, 1.05)
    _scan(live, origin, [(0.0, 0.8)])  # marks column 13
    version = live.version
    # one ray passes column 13 (its return is farther), another returns in it again
    assert _scan(live, origin, [(0.0, 1.6), (0.0, 0.8)]) == 1  # only column 21 is new
    assert live.version == version + 1
    assert _scan(live, origin, [(0.0, 1.6), (0.0, 0.8)]) == 0
    assert live.version == version + 1
    assert np.argwhere(live.marked).tolist() == [[10, 13], [10, 21]]
