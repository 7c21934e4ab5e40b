import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.errors import ParameterError
from robot_nav.grid import CellClass, GridSpec, OccupancyGrid, clearance_map, inflate


def test_single_obstacle_inflates_a_disc() -> None:
    spec = GridSpec(11, 11, 0.1)
    occupied = np.zeros((11, 11), dtype=bool)
    occupied[5, 5] = True
    inflated = inflate(OccupancyGrid.from_masks(spec, occupied), 0.2)
    # cells whose centre is within 2 cells of (5, 5): 12 neighbours + the 4 at distance 2
    assert np.count_nonzero(inflated.classes == CellClass.INFLATED) == 12
    assert inflated.class_at(5, 5) is CellClass.OCCUPIED
    assert inflated.class_at(5, 7) is CellClass.INFLATED
    assert inflated.class_at(6, 7) is CellClass.FREE  # sqrt(5) * 0.1 > 0.2
    assert inflated.clearance_m[6, 7] == pytest.approx(np.sqrt(5) * 0.1)


def test_unknown_cells_stay_unknown_and_are_not_traversable() -> None:
    spec = GridSpec(3, 3, 1.0)
    unknown = np.zeros((3, 3), dtype=bool)
    unknown[0, 0] = True
    inflated = inflate(OccupancyGrid.from_masks(spec, np.zeros((3, 3), bool), unknown), 5.0)
    assert inflated.class_at(0, 0) is CellClass.UNKNOWN
    assert not inflated.traversable[0, 0]
    assert np.isinf(inflated.clearance_m).all()  # nothing occupied
    assert inflated.traversable.sum() == 8


@settings(max_examples=40, deadline=None)
@given(arrays(bool, (9, 12), elements=st.booleans()), st.floats(0.0, 3.0))
def test_clearance_and_inflation_match_brute_force(occupied: np.ndarray, radius_m: float) -> None:
    spec = GridSpec(9, 12, 0.5)
    grid = OccupancyGrid.from_masks(spec, occupied)
    inflated = inflate(grid, radius_m)
    obstacles = np.argwhere(occupied)
    rows, cols = np.indices(occupied.shape)
    if len(obstacles):
        distances = (
            np.sqrt((rows[..., None] - obstacles[:, 0]) ** 2 + (cols[..., None] - obstacles[:, 1]) ** 2).min(
                axis=-1
            )
            * 0.5
        )
    else:
        distances = np.full(occupied.shape, np.inf)
    np.testing.assert_allclose(clearance_map(grid), distances)
    expected_inflated = ~occupied & (distances <= radius_m + 1e-9)
    assert np.array_equal(inflated.classes == CellClass.INFLATED, expected_inflated)
    assert np.array_equal(inflated.classes == CellClass.OCCUPIED, occupied)


def test_negative_radius_raises() -> None:
    grid = OccupancyGrid.from_masks(GridSpec(2, 2, 1.0), np.zeros((2, 2), bool))
    with pytest.raises(ParameterError, match="radius"):
        inflate(grid, -0.1)
