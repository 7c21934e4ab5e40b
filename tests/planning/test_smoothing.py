import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.errors import ParameterError
from robot_nav.grid import GridSpec, InflatedGrid
from robot_nav.grid.inflate import inflate
from robot_nav.grid.occupancy import OccupancyGrid
from robot_nav.planning import make_planner
from robot_nav.planning.metrics import clearance_along, path_metrics, sample_polyline
from robot_nav.planning.postprocess import smooth_path
from robot_nav.planning.smoothing import SmootherParams, path_curvature, smooth_corners
from robot_nav.planning.smoothing_checks import Checker, make_checker
from tests.helpers import grid_from_mask, grid_from_rows

RESOLUTION_M = 0.1


def _open_grid(cells: int = 40) -> InflatedGrid:
    return grid_from_rows(["." * cells for _ in range(cells)], RESOLUTION_M)


def _centre_m(index: int, resolution_m: float = RESOLUTION_M) -> float:
    return (index + 0.5) * resolution_m


def _length_m(points_m: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(points_m, axis=0), axis=1).sum())


def _project(polyline_m: np.ndarray, points_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance from each point to the polyline, and the distance along the polyline of
    the nearest point on it."""
    starts = polyline_m[:-1]
    deltas = np.diff(polyline_m, axis=0)
    lengths = np.linalg.norm(deltas, axis=1)
    offsets = points_m[:, None, :] - starts[None, :, :]
    fractions = np.clip(np.einsum("psk,sk->ps", offsets, deltas) / np.maximum(lengths**2, 1e-30), 0.0, 1.0)
    nearest = starts[None] + fractions[..., None] * deltas[None]
    distances = np.linalg.norm(points_m[:, None, :] - nearest, axis=2)
    best = np.argmin(distances, axis=1)
    rows = np.arange(len(points_m))
    along = np.concatenate([[0.0], np.cumsum(lengths)])[best] + fractions[rows, best] * lengths[best]
    return distances[rows, best], along


def _on_free_cells(grid: InflatedGrid, points_m: np.ndarray) -> np.ndarray:
    samples = sample_polyline(points_m, grid.spec.resolution_m / 2.0)
    cols = np.floor(samples[:, 0] / grid.spec.resolution_m).astype(int)
    rows = np.floor(samples[:, 1] / grid.spec.resolution_m).astype(int)
    return grid.traversable[rows, cols]


def _min_clearance_m(grid: InflatedGrid, points_m: np.ndarray) -> float:
    return float(clearance_along(grid, sample_polyline(points_m, grid.spec.resolution_m / 2.0)).min())


def _assert_long_segments_follow_the_input(points_m: np.ndarray, smoothed_m: np.ndarray, spacing_m: float):
    """Segments longer than the arc spacing are straight parts: both ends on the input."""
    long = np.linalg.norm(np.diff(smoothed_m, axis=0), axis=1) > spacing_m + 1e-9
    ends = np.vstack([smoothed_m[:-1][long], smoothed_m[1:][long]])
    if len(ends):
        distances, _ = _project(points_m, ends)
        assert distances.max() < 1e-6


@pytest.mark.parametrize(
    "kwargs",
    [
        {"min_turn_radius_m": 0.0},
        {"max_turn_radius_m": -1.0},
        {"sample_spacing_m": math.nan},
        {"max_turn_radius_m": math.inf},
        {"min_turn_radius_m": 0.8, "max_turn_radius_m": 0.5},
        {"sample_spacing_m": "0.05"},
    ],
)
def test_bad_parameters_raise_one_line(kwargs) -> None:
    with pytest.raises(ParameterError) as error:
        SmootherParams(**kwargs)
    assert "\n" not in str(error.value)


def test_bad_inputs_raise() -> None:
    grid = _open_grid()
    with pytest.raises(ParameterError, match="points_m"):
        smooth_corners(grid, np.zeros((0, 2)))
    with pytest.raises(ParameterError, match="points_m"):
        smooth_corners(grid, np.zeros((3, 3)))
    with pytest.raises(ParameterError, match="points_m"):
        smooth_corners(grid, [["a", "b"]])
    with pytest.raises(ParameterError, match="finite"):
        smooth_corners(grid, np.array([[0.5, 0.5], [np.nan, 1.0]]))
    with pytest.raises(ParameterError, match="min_clearance_m"):
        smooth_corners(grid, np.array([[0.5, 0.5], [1.0, 1.0]]), min_clearance_m=-0.1)


def test_right_angle_in_open_space_gets_the_widest_arc() -> None:
    points = np.array([[0.5, 0.5], [3.5, 0.5], [3.5, 3.5]])
    params = SmootherParams()
    smoothed = smooth_corners(_open_grid(), points, params)
    assert smoothed.corner_radii_m.tolist() == [pytest.approx(1.5)]
    assert np.array_equal(smoothed.points_m[0], points[0])
    assert np.array_equal(smoothed.points_m[-1], points[-1])
    # the fillet is tangent at (2.0, 0.5) and (3.5, 2.0): centre (2.0, 2.0)
    on_arc = smoothed.points_m[1:-1]
    assert np.allclose(np.linalg.norm(on_arc - [2.0, 2.0], axis=1), 1.5)
    assert np.allclose(on_arc[0], [2.0, 0.5]) and np.allclose(on_arc[-1], [3.5, 2.0])
    assert np.linalg.norm(np.diff(on_arc, axis=0), axis=1).max() <= params.sample_spacing_m + 1e-12
    curvature = np.abs(path_curvature(smoothed.points_m))
    assert curvature.max() <= 1.0 / 1.5 + 1e-9
    assert curvature.max() == pytest.approx(1.0 / 1.5)
    expected_m = 2 * 1.5 + math.pi / 2 * 1.5
    assert smoothed.length_m == pytest.approx(expected_m, rel=1e-3)
    assert smoothed.length_m <= expected_m


def test_a_short_end_segment_limits_the_radius() -> None:
    points = np.array([[0.5, 0.5], [1.0, 0.5], [1.0, 3.0]])
    smoothed = smooth_corners(_open_grid(), points)
    # the start is no corner, so the whole 0.5 m first segment is available
    assert smoothed.corner_radii_m[0] == pytest.approx(0.5)
    assert np.abs(path_curvature(smoothed.points_m)).max() <= 1.0 / 0.5 + 1e-6


def test_consecutive_corners_share_their_segment_without_overlap() -> None:
    u_turn = np.array([[0.5, 0.5], [2.5, 0.5], [2.5, 1.0], [0.5, 1.0]])
    smoothed = smooth_corners(_open_grid(), u_turn)
    assert smoothed.corner_radii_m == pytest.approx([0.25, 0.25])  # half the 0.5 m segment each
    assert smoothed.length_m == pytest.approx(2 * 1.75 + math.pi * 0.25, rel=1e-3)
    zigzag = np.array([[0.5, 0.5], [1.5, 0.5], [1.8, 1.2], [2.6, 0.9], [2.9, 2.5], [3.5, 2.6]])
    for points in (u_turn, zigzag):
        smoothed = smooth_corners(_open_grid(), points)
        assert smoothed.length_m <= _length_m(points) + 1e-9
        _, along = _project(points, smoothed.points_m)
        assert np.all(np.diff(along) >= -1e-9), "the smoothed path runs back along the input"
        radii = smoothed.corner_radii_m
        assert np.all(radii > 0.0)
        _assert_long_segments_follow_the_input(points, smoothed.points_m, SmootherParams().sample_spacing_m)


def _l_corridor(inflation_m: float) -> InflatedGrid:
    """38 x 38 cells of 5 cm. Free: a horizontal leg, rows 2..14 and columns 2..34 (13
    cells, 0.65 m wide), and a vertical leg, columns 21..33 and rows 2..34. The inner
    corner of the L is the occupied cell (15, 20)."""
    rows = [
        "".join(
            "." if (2 <= r <= 14 and 2 <= c <= 34) or (21 <= c <= 33 and 2 <= r <= 34) else "#"
            for c in range(38)
        )
        for r in range(38)
    ]
    return grid_from_rows(rows[::-1], 0.05, inflation_m)


def test_narrow_l_corridor_corner_is_rounded_but_keeps_the_plans_clearance() -> None:
    grid = _l_corridor(inflation_m=0.15)
    # along the centre lines (row 8, column 27): 7 cells = 0.35 m from the outer walls
    points = np.array(
        [
            [_centre_m(9, 0.05), _centre_m(8, 0.05)],
            [_centre_m(27, 0.05), _centre_m(8, 0.05)],
            [_centre_m(27, 0.05), _centre_m(27, 0.05)],
        ]
    )
    input_clearance_m = _min_clearance_m(grid, points)
    assert input_clearance_m == pytest.approx(0.35)
    smoothed = smooth_corners(grid, points)
    # Ignoring clearance the arc would be 0.9 m (the whole first segment) and cut through
    # the inner corner. A fillet of radius r, centred at (1.375 - r, 0.425 + r), passes
    # sqrt(2) * 0.35 - (sqrt(2) - 1) * r from the inner corner (1.025, 0.775): >= 0.35 m
    # only for r <= 0.35 m (up to the grid's discretisation).
    radius_m = smoothed.corner_radii_m[0]
    assert 0.2 < radius_m < 0.45
    assert smoothed.min_clearance_m >= input_clearance_m
    assert _min_clearance_m(grid, smoothed.points_m) == smoothed.min_clearance_m
    assert _on_free_cells(grid, smoothed.points_m).all()
    # without a clearance floor only the FREE cells (clearance > 0.15 m) limit the arc
    wider = smooth_corners(grid, points, min_clearance_m=0.0)
    assert wider.corner_radii_m[0] > radius_m + 0.2
    assert _on_free_cells(grid, wider.points_m).all()
    assert wider.min_clearance_m > 0.15


def _one_cell_corridor(points_m: np.ndarray, cells: int = 30) -> InflatedGrid:
    """Everything occupied but the cells the polyline passes through."""
    dense = sample_polyline(points_m, 0.001)
    occupied = np.ones((cells, cells), dtype=bool)
    occupied[
        np.floor(dense[:, 1] / RESOLUTION_M).astype(int), np.floor(dense[:, 0] / RESOLUTION_M).astype(int)
    ] = False
    return grid_from_mask(occupied, RESOLUTION_M)


def test_sharp_corner_in_a_one_cell_corridor_is_kept() -> None:
    # in along row 5, then back at 162 degrees: any arc of at least one cell leaves the corridor
    points = np.array(
        [[_centre_m(3), _centre_m(5)], [_centre_m(20), _centre_m(5)], [_centre_m(2), _centre_m(11)]]
    )
    grid = _one_cell_corridor(points)
    smoothed = smooth_corners(grid, points)
    assert smoothed.corner_radii_m.tolist() == [0.0]
    assert np.array_equal(smoothed.points_m, points)
    assert smooth_corners(_open_grid(), points).corner_radii_m[0] > 0.0
    # a right angle in the same kind of corridor still gets a small arc inside its cells
    right_angle = np.array(
        [[_centre_m(3), _centre_m(5)], [_centre_m(20), _centre_m(5)], [_centre_m(20), _centre_m(20)]]
    )
    grid = _one_cell_corridor(right_angle)
    smoothed = smooth_corners(grid, right_angle)
    assert smoothed.corner_radii_m[0] >= RESOLUTION_M
    assert _on_free_cells(grid, smoothed.points_m).all()


def test_corner_beside_a_pillar_is_kept_when_the_required_clearance_cannot_be_met() -> None:
    rows = ["." * 20 for _ in range(20)]
    rows[20 - 1 - 6] = "." * 9 + "#" + "." * 10  # pillar at cell (6, 9), inside the corner
    grid = grid_from_rows(rows, RESOLUTION_M)
    points = np.array(
        [[_centre_m(2), _centre_m(5)], [_centre_m(10), _centre_m(5)], [_centre_m(10), _centre_m(15)]]
    )
    assert _min_clearance_m(grid, points) == pytest.approx(0.1)
    kept = smooth_corners(grid, points, min_clearance_m=0.3)
    assert kept.corner_radii_m.tolist() == [0.0]
    assert np.array_equal(kept.points_m, points)
    rounded = smooth_corners(grid, points)
    assert rounded.corner_radii_m[0] > 0.0
    assert rounded.min_clearance_m >= 0.1 - 1e-12


def test_straight_and_short_paths_are_unchanged() -> None:
    grid = _open_grid()
    two = np.array([[0.5, 0.5], [3.0, 2.0]])
    smoothed = smooth_corners(grid, two)
    assert np.array_equal(smoothed.points_m, two)
    assert smoothed.corner_radii_m.shape == (0,)
    straight = np.array([[0.5, 0.5], [1.0, 0.8], [2.0, 1.4], [3.0, 2.0]])
    smoothed = smooth_corners(grid, straight)
    assert smoothed.corner_radii_m.tolist() == [0.0, 0.0]
    assert smoothed.length_m == pytest.approx(_length_m(straight))
    distances, _ = _project(straight, smoothed.points_m)
    assert distances.max() < 1e-12
    assert np.array_equal(smoothed.points_m[[0, -1]], straight[[0, -1]])
    single = smooth_corners(grid, np.array([[1.0, 1.0]]))
    assert single.points_m.tolist() == [[1.0, 1.0]]
    with_duplicates = np.array([[0.5, 0.5], [0.5, 0.5], [2.0, 0.5], [2.0, 0.5], [2.0, 2.0], [2.0, 2.0]])
    smoothed = smooth_corners(grid, with_duplicates)
    assert np.array_equal(smoothed.points_m[[0, -1]], with_duplicates[[0, -1]])
    assert smoothed.corner_radii_m.tolist() == [0.0, pytest.approx(1.5), 0.0, 0.0]  # at the first copy


def test_reversal_keeps_its_corner() -> None:
    points = np.array([[0.5, 0.5], [2.5, 0.5], [1.0, 0.5]])
    smoothed = smooth_corners(_open_grid(), points)
    assert smoothed.corner_radii_m.tolist() == [0.0]
    assert np.array_equal(smoothed.points_m, points)


def test_path_curvature_of_circle_line_and_turns() -> None:
    angles = np.linspace(0.0, math.pi, 20)
    circle = 2.0 * np.column_stack([np.cos(angles), np.sin(angles)])
    assert path_curvature(circle) == pytest.approx(np.full(18, 0.5))
    assert path_curvature(circle[::-1]) == pytest.approx(np.full(18, -0.5))
    assert path_curvature(np.array([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]])).tolist() == [0.0]
    assert path_curvature(np.array([[0.0, 0.0], [1.0, 0.0]])).shape == (0,)
    assert path_curvature(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]])).tolist() == [math.inf]


def test_planned_path_through_a_room_is_rounded_and_keeps_its_clearance() -> None:
    grid = _room_with_pillars()
    plan = make_planner("improved_astar").plan(grid, (3, 3), (36, 36))
    points = smooth_path(grid, plan).points_m
    assert len(points) > 2
    smoothed = smooth_corners(grid, points)
    assert np.all(smoothed.corner_radii_m > 0.0)
    assert smoothed.min_clearance_m >= path_metrics(grid, points).min_clearance_m
    assert _on_free_cells(grid, smoothed.points_m).all()
    assert smoothed.length_m <= _length_m(points) + 1e-9
    heading = path_metrics(grid, smoothed.points_m).heading_change_rad
    assert heading == pytest.approx(path_metrics(grid, points).heading_change_rad, abs=1e-6)


_POLYLINES = st.lists(st.tuples(st.integers(0, 74), st.integers(0, 74)), min_size=2, max_size=8).map(
    lambda cells: 0.1 + 0.05 * np.array(cells, dtype=np.float64)
)


@settings(max_examples=80, deadline=None)
@given(_POLYLINES)
def test_random_polylines_in_open_space(points) -> None:
    params = SmootherParams(min_turn_radius_m=0.2, max_turn_radius_m=1.0, sample_spacing_m=0.04)
    smoothed = smooth_corners(_open_grid(), points, params)
    assert np.array_equal(smoothed.points_m[0], points[0])
    assert np.array_equal(smoothed.points_m[-1], points[-1])
    assert smoothed.length_m <= _length_m(points) + 1e-9
    assert smoothed.min_clearance_m >= _min_clearance_m(_open_grid(), points)
    assert smoothed.corner_radii_m.shape == (len(points) - 2,)
    assert np.all((smoothed.corner_radii_m >= 0.0) & (smoothed.corner_radii_m <= 1.0))
    _assert_long_segments_follow_the_input(points, smoothed.points_m, params.sample_spacing_m)
    if not np.array_equal(points[0], points[-1]):
        assert np.all(np.linalg.norm(np.diff(smoothed.points_m, axis=0), axis=1) > 0.0)


def _room_with_pillars() -> InflatedGrid:
    occupied = np.zeros((40, 40), dtype=bool)
    occupied[[0, -1], :] = occupied[:, [0, -1]] = True
    occupied[10:14, 12:16] = True
    occupied[24:30, 22:25] = True
    occupied[30:40, 8] = True
    rows = ["".join("#" if cell else "." for cell in row) for row in occupied[::-1]]
    return grid_from_rows(rows, RESOLUTION_M, radius_m=0.1)


_ROOM = _room_with_pillars()
_ROOM_FREE = np.argwhere(_ROOM.traversable)


@settings(max_examples=80, deadline=None)
@given(
    st.lists(st.integers(0, len(_ROOM_FREE) - 1), min_size=2, max_size=7),
    st.one_of(st.none(), st.floats(0.0, 0.6)),
)
def test_random_polylines_in_a_room_never_lose_clearance(indices, min_clearance_m) -> None:
    cells = _ROOM_FREE[indices]
    points = np.column_stack([(cells[:, 1] + 0.5) * RESOLUTION_M, (cells[:, 0] + 0.5) * RESOLUTION_M])
    smoothed = smooth_corners(_ROOM, points, min_clearance_m=min_clearance_m)
    input_clearance_m = _min_clearance_m(_ROOM, points)
    required_m = input_clearance_m if min_clearance_m is None else min_clearance_m
    assert np.array_equal(smoothed.points_m[[0, -1]], points[[0, -1]])
    assert smoothed.length_m <= _length_m(points) + 1e-9
    assert smoothed.min_clearance_m == _min_clearance_m(_ROOM, smoothed.points_m)
    assert smoothed.min_clearance_m >= min(required_m, input_clearance_m)
    if _on_free_cells(_ROOM, points).all():
        assert _on_free_cells(_ROOM, smoothed.points_m).all()


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    points=st.lists(st.tuples(st.floats(-0.5, 6.5), st.floats(-0.5, 4.5)), min_size=1, max_size=6),
    floor_m=st.floats(0.0, 1.0),
    need_free=st.booleans(),
)
def test_compiled_checks_sample_as_sample_polyline_does(seed, points, floor_m, need_free) -> None:
    """The compiled checks of the smoother see the samples the numpy metrics see."""
    rng = np.random.default_rng(seed)
    occupied = rng.random((40, 60)) < 0.05
    grid = inflate(OccupancyGrid.from_masks(GridSpec(40, 60, 0.1), occupied), 0.15)
    polyline = np.array(points, dtype=np.float64)
    free = grid.traversable
    samples = sample_polyline(polyline, 0.05)
    cols = np.floor(samples[:, 0] / 0.1).astype(int)
    rows = np.floor(samples[:, 1] / 0.1).astype(int)
    inside = (rows >= 0) & (rows < 40) & (cols >= 0) & (cols < 60)
    on_free = np.zeros(len(samples), dtype=bool)
    on_free[inside] = free[rows[inside], cols[inside]]
    expected = bool(np.all(clearance_along(grid, samples) >= floor_m)) and (
        not need_free or bool(on_free.all())
    )
    checker = Checker(grid, free, math.inf, np.zeros(0), np.zeros(0, dtype=bool))
    assert checker.passes(polyline, floor_m, need_free) == expected
    if len(polyline) >= 2:
        made = make_checker(grid, polyline, 0.7)
        for segment in range(len(polyline) - 1):
            part = sample_polyline(polyline[segment : segment + 2], 0.05)
            assert made.segment_floor_m[segment] == min(0.7, float(clearance_along(grid, part).min()))
            part_cols = np.floor(part[:, 0] / 0.1).astype(int)
            part_rows = np.floor(part[:, 1] / 0.1).astype(int)
            part_inside = (part_rows >= 0) & (part_rows < 40) & (part_cols >= 0) & (part_cols < 60)
            part_free = part_inside.all() and bool(free[part_rows, part_cols].all())
            assert made.segment_free[segment] == part_free
