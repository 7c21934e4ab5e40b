import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from robot_nav.errors import MapFormatError, OutOfBounds
from robot_nav.grid import CellClass, GridSpec, OccupancyGrid

SPEC = GridSpec(rows=4, cols=6, resolution_m=0.5, origin_x_m=-1.0, origin_y_m=2.0)


def test_rows_run_along_y_and_columns_along_x() -> None:
    assert SPEC.world_to_cell(-1.0, 2.0) == (0, 0)
    assert SPEC.world_to_cell(-0.51, 2.49) == (0, 0)
    assert SPEC.world_to_cell(-0.5, 2.0) == (0, 1)
    assert SPEC.world_to_cell(-1.0, 2.5) == (1, 0)
    assert SPEC.cell_to_world(1, 2) == pytest.approx((0.25, 2.75))


@given(st.integers(0, 3), st.integers(0, 5))
def test_cell_centre_round_trips(row: int, col: int) -> None:
    assert SPEC.world_to_cell(*SPEC.cell_to_world(row, col)) == (row, col)


@pytest.mark.parametrize("point", [(-1.01, 2.5), (2.0, 2.5), (0.0, 1.99), (0.0, 4.0)])
def test_points_off_the_grid_raise(point: tuple[float, float]) -> None:
    with pytest.raises(OutOfBounds, match="outside the map"):
        SPEC.world_to_cell(*point)


def test_vectorised_centres_match_scalar() -> None:
    cells = np.array([[0, 0], [3, 5], [2, 1]])
    expected = [SPEC.cell_to_world(r, c) for r, c in cells]
    np.testing.assert_allclose(SPEC.cells_to_world(cells), expected)
    xs, ys = SPEC.cell_centres()
    assert (xs[2, 1], ys[2, 1]) == pytest.approx(SPEC.cell_to_world(2, 1))


def test_bad_specs_and_cells_raise() -> None:
    with pytest.raises(MapFormatError):
        GridSpec(0, 3, 1.0)
    with pytest.raises(MapFormatError):
        GridSpec(3, 3, -1.0)
    with pytest.raises(MapFormatError):
        OccupancyGrid(GridSpec(2, 2, 1.0), np.full((2, 2), CellClass.INFLATED, dtype=np.uint8))
    with pytest.raises(MapFormatError):
        OccupancyGrid(GridSpec(2, 2, 1.0), np.zeros((3, 2), dtype=np.uint8))
