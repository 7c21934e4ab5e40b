"""The inflation costmap: Nav2's cost bands, checked against hand-computed values."""

import math

import numpy as np
import pytest

from robot_nav.costmap import (
    FREE,
    INSCRIBED,
    LETHAL,
    MAX_NON_OBSTACLE,
    NO_INFORMATION,
    Costmap,
    InflationParams,
    inflation_cost,
    inflation_costmap,
)
from robot_nav.errors import MapFormatError, OutOfBounds, ParameterError
from robot_nav.grid import GridSpec
from tests.helpers import grid_from_rows


def test_constants_are_nav2s() -> None:
    assert (FREE, MAX_NON_OBSTACLE, INSCRIBED, LETHAL, NO_INFORMATION) == (0, 252, 253, 254, 255)


def test_one_row_matches_hand_computed_costs() -> None:
    # distances 4 3 2 1 0 1 2 3 4 cells; inscribed 1, radius 3, scaling 1 (all per cell = metre)
    grid = grid_from_rows(["....#...."])
    costmap = inflation_costmap(grid, InflationParams(1.0, 3.0, 1.0))
    band2 = math.floor(252 * math.exp(-1.0))  # 92
    band3 = math.floor(252 * math.exp(-2.0))  # 34
    expected = [0, band3, band2, INSCRIBED, LETHAL, INSCRIBED, band2, band3, 0]
    assert costmap.cost.dtype == np.uint8
    assert costmap.cost[0].tolist() == expected
    assert (band2, band3) == (92, 34)


def test_diagonal_distance_and_unknown_cells() -> None:
    grid = grid_from_rows(["?..", ".#.", "..."])
    costmap = inflation_costmap(grid, InflationParams(1.0, 3.0, 1.0))
    diagonal = math.floor(252 * math.exp(-(math.sqrt(2.0) - 1.0)))  # 166, rounded down
    # row 0 is the bottom row: the drawing's first string is row 2
    expected = [
        [diagonal, INSCRIBED, diagonal],
        [INSCRIBED, LETHAL, INSCRIBED],
        [NO_INFORMATION, INSCRIBED, diagonal],
    ]
    assert costmap.cost.tolist() == expected
    assert diagonal == 166


def test_radii_of_whole_cells_include_the_cells_at_that_distance() -> None:
    # 0.15 m = 3 cells of 0.05 m: cells exactly 3 away are inscribed despite rounding
    grid = grid_from_rows(["#......."], resolution_m=0.05)
    costmap = inflation_costmap(grid, InflationParams(0.15, 0.30, 10.0))
    band = [math.floor(252 * math.exp(-10.0 * 0.05 * k)) for k in (1, 2, 3)]
    assert costmap.cost[0].tolist() == [LETHAL, INSCRIBED, INSCRIBED, INSCRIBED, *band, FREE]


def test_map_without_obstacles_is_free_except_unknown() -> None:
    grid = grid_from_rows(["....", "....", "...."], resolution_m=0.05)
    assert not inflation_costmap(grid, InflationParams(0.17)).cost.any()
    grid = grid_from_rows(["..??", "....", "...."], resolution_m=0.05)
    cost = inflation_costmap(grid, InflationParams(0.17)).cost
    assert (cost == NO_INFORMATION).sum() == 2 and (cost[cost != NO_INFORMATION] == FREE).all()


def test_cost_never_rises_with_distance_and_bands_hold() -> None:
    params = InflationParams(0.17, 0.6, 5.0)
    distance_m = np.linspace(0.0, 1.0, 2001)
    cost = inflation_cost(distance_m, params, 0.05).astype(int)
    assert np.all(np.diff(cost) <= 0)
    assert cost[0] == LETHAL
    assert (cost[(distance_m > 0) & (distance_m <= 0.17)] == INSCRIBED).all()
    band = cost[(distance_m > 0.17 + 1e-9) & (distance_m <= 0.6)]
    assert band.max() <= MAX_NON_OBSTACLE and band.min() > 0
    assert (cost[distance_m > 0.6 + 1e-9] == FREE).all()
    assert inflation_cost(np.array([np.inf]), params, 0.05).tolist() == [FREE]


def test_costmap_grid_layout_and_world_lookup() -> None:
    grid = grid_from_rows(["#...", "...."], resolution_m=0.5)
    costmap = inflation_costmap(grid, InflationParams(0.5, 1.5, 1.0))
    assert costmap.spec == grid.spec
    assert costmap.cost_at_world(0.25, 0.75) == LETHAL  # top-left cell, row 1 col 0
    assert costmap.cost_at_world(0.25, 0.25) == INSCRIBED
    assert costmap.cost_at(1, 0) == LETHAL
    assert costmap.costs_at_world(np.array([[0.25, 0.75], [-1.0, 0.0], [1.9, 0.9]])).tolist() == [
        LETHAL,
        NO_INFORMATION,
        math.floor(252 * math.exp(-1.0)),  # 1.5 m away: the last cell of the band
    ]
    with pytest.raises(OutOfBounds):
        costmap.cost_at_world(2.5, 0.1)
    with pytest.raises(IndexError):
        costmap.cost_at(2, 0)


def test_costmap_rejects_a_cost_array_of_the_wrong_shape_or_type() -> None:
    spec = GridSpec(2, 3, 0.05)
    params = InflationParams(0.17)
    with pytest.raises(MapFormatError):
        Costmap(spec, np.zeros((3, 2), dtype=np.uint8), params)
    with pytest.raises(MapFormatError):
        Costmap(spec, np.zeros((2, 3)), params)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"inscribed_radius_m": -0.1},
        {"inscribed_radius_m": math.nan},
        {"inscribed_radius_m": 0.17, "inflation_radius_m": math.inf},
        {"inscribed_radius_m": 0.17, "inflation_radius_m": 0.1},
        {"inscribed_radius_m": 0.17, "cost_scaling_factor": -1.0},
        {"inscribed_radius_m": "0.17"},
    ],
)
def test_bad_params_raise_one_line(kwargs) -> None:
    with pytest.raises(ParameterError) as error:
        InflationParams(**kwargs)
    assert "\n" not in str(error.value)


def test_params_defaults_and_required_inscribed_radius() -> None:
    params = InflationParams(0.17)
    assert (params.inflation_radius_m, params.cost_scaling_factor) == (0.6, 5.0)
    with pytest.raises(TypeError):
        InflationParams()  # type: ignore[call-arg]
    with pytest.raises(AttributeError):
        params.inscribed_radius_m = 0.2  # type: ignore[misc]
