"""BARN's difficulty metrics on tiny hand-built grids with hand-computed values, and the
shortest-path ratio."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot_nav.errors import OutOfBounds, ParameterError
from robot_nav.grid import GridSpec, OccupancyGrid, inflate
from robot_nav.metrics import (
    DifficultyParams,
    ObstacleField,
    path_difficulty,
    shortest_path_ratio,
    tortuosity,
)
from robot_nav.metrics.difficulty import path_cells
from tests.helpers import grid_from_rows

SQRT2 = math.sqrt(2.0)

# a corridor two cells high and five long, walls all round (1 m cells)
CORRIDOR = [
    "#######",
    "#.....#",
    "#.....#",
    "#######",
]
ALONG = np.array([[1.5, 1.5], [5.5, 1.5]])  # the lower row of the corridor, cells (1, 1) to (1, 5)


def test_the_corridor_by_hand() -> None:
    difficulty = path_difficulty(grid_from_rows(CORRIDOR), ALONG)
    assert difficulty.path_cells == 5 and difficulty.path_length_m == 4.0 and difficulty.tortuosity == 1.0
    # every cell of the lower row has the bottom wall right under it
    assert difficulty.closest_obstacle_m == 1.0
    # visibility, the 8 rays' free cells: end cells (1, 1) and (1, 5): 4 along, 1 up, 1 diagonal
    # (sqrt 2), the rest 0; the middle cells: 3 + 1 along, 1 up, 2 diagonals
    ends, middles = (4 + 1 + SQRT2) / 8, (4 + 1 + 2 * SQRT2) / 8
    assert difficulty.visibility_m == pytest.approx((2 * ends + 3 * middles) / 5)
    # characteristic dimension, the narrowest of the 4 chords: at the ends the diagonal through
    # the corner, 1 cell (sqrt 2), elsewhere the 2 cells across
    assert difficulty.characteristic_dimension_m == pytest.approx((2 * SQRT2 + 3 * 2) / 5)
    # dispersion within 1 m: the rays upwards and along stay in the corridor, those down (and,
    # at the ends, back into the end wall) meet a wall: one open arc, one blocked arc, 2 switches
    assert difficulty.dispersion == 2.0


def test_an_open_floor_has_no_switches_and_an_infinite_distance() -> None:
    spec = GridSpec(21, 21, 0.5)
    grid = inflate(OccupancyGrid.from_masks(spec, np.zeros(spec.shape, dtype=bool)), 0.0)
    difficulty = path_difficulty(grid, np.array([[5.25, 5.25], [5.25, 6.25]]))
    assert difficulty.closest_obstacle_m == math.inf and difficulty.dispersion == 0.0
    assert difficulty.to_dict()["closest_obstacle_m"] is None
    # cells (10, 10), (11, 10), (12, 10) of 21 x 21: the 4 axis rays always add to 40 cells;
    # the diagonals to the edge: 4 x 10, then 9 + 10 + 9 + 10, then 8 + 10 + 8 + 10 cells
    per_cell = [(40 + diagonal * SQRT2) / 8 for diagonal in (40, 38, 36)]
    assert difficulty.visibility_m == pytest.approx(np.mean(per_cell) * 0.5)


def test_a_post_beside_the_path_makes_two_openings() -> None:
    rows = ["." * 9] * 9
    rows[3] = "....#...."  # one post, at row 5 and column 4: just above the path's middle cell
    grid = grid_from_rows(rows)
    path = np.array([[1.5, 4.5], [7.5, 4.5]])  # row 4 (the middle), columns 1 to 7
    field = ObstacleField.of(grid)
    difficulty = path_difficulty(field, path, DifficultyParams(dispersion_radius_m=1.0))
    # only the cells (4, 3), (4, 4), (4, 5) have the post within 1 m: from (4, 4) one ray
    # (straight up) is blocked: 2 switches; from (4, 3) and (4, 5) the ray at 45 (135) degrees
    # samples the post's cell at 1 m: 2 switches each; the grid's edge is beyond every ray
    assert difficulty.dispersion == pytest.approx(3 * 2 / 7)
    assert difficulty.closest_obstacle_m == pytest.approx(
        (SQRT2 * 2 + 1 + 2 * math.hypot(1, 2) + 2 * math.hypot(1, 3)) / 7
    )


def test_inflated_and_unknown_cells_are_obstacles() -> None:
    rows = ["?......", ".......", "...#...", ".......", "......."]
    inflated = grid_from_rows(rows, radius_m=1.0)  # the cells beside the post are INFLATED
    field = ObstacleField.of(inflated)
    assert field.blocked.sum() == 1 + 4 + 1  # the post, its 4 neighbours (1 m away) and the unknown cell
    plain = ObstacleField.of(
        OccupancyGrid.from_masks(inflated.spec, inflated.classes == 2, inflated.classes == 3)
    )
    assert plain.blocked.sum() == 2
    assert plain.distance_m[inflated.spec.world_to_cell(3.5, 0.5)] == 2.0


def test_tortuosity_is_the_arc_chord_ratio() -> None:
    assert tortuosity(np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]])) == pytest.approx(7.0 / 5.0)
    grid = grid_from_rows(["......"] * 6)
    path = np.array([[0.5, 0.5], [4.5, 0.5], [4.5, 3.5]])
    assert path_difficulty(grid, path).tortuosity == pytest.approx(7.0 / 5.0)
    with pytest.raises(ParameterError, match="ends coincide"):
        tortuosity(np.array([[1.0, 1.0], [2.0, 1.0], [1.0, 1.0]]))


def test_path_cells_follow_the_polyline_once_each() -> None:
    spec = GridSpec(4, 4, 1.0)
    cells = path_cells(spec, np.array([[0.5, 0.5], [2.5, 0.5], [2.5, 2.5]]))
    assert cells.tolist() == [[0, 0], [0, 1], [0, 2], [1, 2], [2, 2]]
    with pytest.raises(OutOfBounds, match="outside the map"):
        path_cells(spec, np.array([[0.5, 0.5], [5.5, 0.5]]))


def test_the_shortest_path_ratio() -> None:
    assert shortest_path_ratio(7.0, (0.0, 0.0), (3.0, 4.0)) == pytest.approx(1.4)
    assert shortest_path_ratio(5.0, (1.0, 1.0), (4.0, 5.0)) == 1.0
    with pytest.raises(ParameterError, match="start and goal coincide"):
        shortest_path_ratio(2.0, (1.0, 1.0), (1.0, 1.0))
    with pytest.raises(ParameterError, match="dispersion_radius_m"):
        DifficultyParams(dispersion_radius_m=0.0)
