"""hybrid_astar: the footprint-aware planner in (x, y, yaw), on hand-built grids.

Footprint collisions are judged here by an independent oracle: the footprint polygon at
a pose against every occupied cell's square by the separating axis test, sampled densely
along each motion between two returned poses.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.costmap import LETHAL, InflationParams, inflation_costmap
from robot_nav.errors import GoalOccupied, NoPathFound, OutOfBounds, ParameterError, StartOccupied
from robot_nav.grid import CellClass, GridSpec, InflatedGrid, OccupancyGrid, inflate
from robot_nav.planning import PlannerConfig, make_planner
from robot_nav.planning.hybrid_astar import HybridAStarParams, HybridAStarPlanner
from robot_nav.planning.lattice import convex_hull, crossed_cells, rotated
from robot_nav.planning.pipeline import plan_route
from robot_nav.planning.planners import AStarPlanner

RESOLUTION_M = 0.05
BOX = ((0.25, 0.15), (-0.25, 0.15), (-0.25, -0.15), (0.25, -0.15))
"""A 0.5 x 0.3 m rectangle: inscribed radius 0.15 m, circumscribed 0.29 m."""
INSCRIBED_M = 0.15
CIRCUMSCRIBED_M = math.hypot(0.25, 0.15)


def _walled(rows: int, cols: int, gap_cols: range, wall_rows: range = range(30, 32)) -> OccupancyGrid:
    """A map with a wall across ``wall_rows``, open over ``gap_cols``."""
    occupied = np.zeros((rows, cols), dtype=bool)
    occupied[wall_rows.start : wall_rows.stop, :] = True
    occupied[wall_rows.start : wall_rows.stop, gap_cols.start : gap_cols.stop] = False
    return OccupancyGrid.from_masks(GridSpec(rows, cols, RESOLUTION_M), occupied)


def _planner(**options: object) -> HybridAStarPlanner:
    return HybridAStarPlanner(HybridAStarParams(footprint=BOX, **options))  # type: ignore[arg-type]


def _footprint_at(pose: np.ndarray, footprint: tuple[tuple[float, float], ...]) -> np.ndarray:
    x, y, yaw = pose
    points = np.array(footprint)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([x + points[:, 0] * c - points[:, 1] * s, y + points[:, 0] * s + points[:, 1] * c])


def _hits(polygon: np.ndarray, occupied: np.ndarray, spec: GridSpec) -> bool:
    """Whether the convex polygon leaves the map or meets (touches included) the square
    of an occupied cell."""
    lo, hi = polygon.min(axis=0), polygon.max(axis=0)
    if lo[0] < spec.origin_x_m or lo[1] < spec.origin_y_m:
        return True
    if hi[0] > spec.origin_x_m + spec.width_m or hi[1] > spec.origin_y_m + spec.height_m:
        return True
    res = spec.resolution_m
    edges = np.roll(polygon, -1, axis=0) - polygon
    axes = np.array([[1.0, 0.0], [0.0, 1.0]] + [[e[1], -e[0]] for e in edges])
    origin = np.array([spec.origin_x_m, spec.origin_y_m])
    col0, row0 = (max(int(v), 0) for v in np.floor((lo - origin) / res) - 1)
    col1, row1 = (int(v) + 2 for v in np.floor((hi - origin) / res))
    near = np.argwhere(occupied[row0:row1, col0:col1])
    if len(near) == 0:
        return False
    near += [row0, col0]
    offsets = np.array([[0, 0], [1, 0], [0, 1], [1, 1]])
    corners = (near[:, None, ::-1] + offsets[None, :, :]) * res  # (cells, 4, xy)
    square = corners @ axes.T  # (cells, 4, axes)
    shape = polygon @ axes.T  # (vertices, axes)
    overlap = (square.min(axis=1) <= shape.max(axis=0)) & (shape.min(axis=0) <= square.max(axis=1))
    return bool(np.any(overlap.all(axis=1)))


def _sweep_samples(poses: np.ndarray, per_motion: int = 12) -> list[np.ndarray]:
    """The poses, and poses between each two: along the segment, or turning in place."""
    samples = [poses[0]]
    for a, b in itertools.pairwise(poses):
        turn = math.remainder(b[2] - a[2], 2 * math.pi)
        for t in np.linspace(0.0, 1.0, per_motion)[1:]:
            samples.append(np.array([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * turn]))
    return samples


def _assert_footprint_free(poses: np.ndarray, occupied: np.ndarray, spec: GridSpec, footprint=BOX) -> None:
    for pose in _sweep_samples(poses):
        assert not _hits(_footprint_at(pose, footprint), occupied, spec), (
            f"footprint hits an obstacle at {pose}"
        )


def _assert_cell_chain(result, grid: InflatedGrid, start, goal) -> None:
    cells = result.cells
    assert tuple(cells[0]) == start and tuple(cells[-1]) == goal
    steps = np.abs(np.diff(cells, axis=0))
    assert np.all(steps.max(axis=1) == 1), "consecutive cells must be neighbours"
    assert grid.traversable[cells[:, 0], cells[:, 1]].all()


def test_the_oracle_sees_a_footprint_touching_a_wall() -> None:
    occupancy = _walled(60, 60, range(26, 34))  # the wall's lower side is at y = 1.50 m
    occupied, spec = occupancy.occupied, occupancy.spec
    assert not _hits(_footprint_at(np.array([0.5, 1.34, 0.0]), BOX), occupied, spec)
    assert _hits(_footprint_at(np.array([0.5, 1.35, 0.0]), BOX), occupied, spec)  # touches
    assert _hits(_footprint_at(np.array([0.5, 1.30, math.pi / 2]), BOX), occupied, spec)
    assert not _hits(_footprint_at(np.array([1.5, 1.55, math.pi / 2]), BOX), occupied, spec)  # in the gap
    assert _hits(_footprint_at(np.array([1.5, 1.55, 0.0]), BOX), occupied, spec)
    assert _hits(_footprint_at(np.array([0.2, 0.5, 0.0]), BOX), occupied, spec)  # off the map


def test_a_rectangle_gets_through_a_gap_its_circumscribed_circle_does_not() -> None:
    occupancy = _walled(60, 60, range(26, 34))  # 0.40 m: wider than 0.30, narrower than 0.58
    start, goal = (10, 30), (50, 30)
    with pytest.raises(NoPathFound):
        AStarPlanner().plan(inflate(occupancy, CIRCUMSCRIBED_M), start, goal)
    grid = inflate(occupancy, INSCRIBED_M)
    result = _planner().plan(grid, start, goal)
    _assert_cell_chain(result, grid, start, goal)
    _assert_footprint_free(result.poses, occupancy.occupied, occupancy.spec)
    in_gap = result.poses[np.abs(result.poses[:, 1] - 1.55) < 0.06]
    assert len(in_gap) > 0 and np.allclose(np.abs(np.sin(in_gap[:, 2])), 1.0), "crosses the wall end on"


@pytest.mark.parametrize("inflation_m", [0.0, INSCRIBED_M])
def test_a_gap_narrower_than_the_width_is_refused(inflation_m: float) -> None:
    occupancy = _walled(60, 60, range(28, 33))  # 0.25 m < 0.30 m
    with pytest.raises(NoPathFound):
        _planner().plan(inflate(occupancy, inflation_m), (10, 30), (50, 30))


def test_on_a_grid_without_inflation_the_footprint_alone_decides() -> None:
    occupancy = _walled(60, 60, range(26, 34))
    grid = inflate(occupancy, 0.0)
    result = _planner().plan(grid, (10, 30), (50, 30))
    _assert_footprint_free(result.poses, occupancy.occupied, occupancy.spec)
    narrow = _walled(60, 60, range(28, 33))
    with pytest.raises(NoPathFound, match="no motion of the footprint"):
        _planner().plan(inflate(narrow, 0.0), (10, 30), (50, 30))


def _clutter() -> OccupancyGrid:
    """Rooms and passages; one passage (0.40 m) the box crosses only end on."""
    occupied = np.zeros((60, 80), dtype=bool)
    occupied[[0, -1], :] = occupied[:, [0, -1]] = True
    occupied[14:60, 20:23] = True
    occupied[30:33, 23:56] = True
    occupied[0:22, 45:48] = True
    occupied[8:12, 60:63] = True
    occupied[40:60, 62:65] = True
    return OccupancyGrid.from_masks(GridSpec(60, 80, RESOLUTION_M), occupied)


def test_every_pose_and_motion_of_a_cluttered_path_is_free() -> None:
    occupancy = _clutter()
    grid = inflate(occupancy, INSCRIBED_M)
    start, goal = (8, 10), (50, 72)
    result = _planner().plan(grid, start, goal)
    _assert_cell_chain(result, grid, start, goal)
    _assert_footprint_free(result.poses, occupancy.occupied, occupancy.spec)
    steps = np.hypot(*np.diff(result.poses[:, :2], axis=0).T)
    assert result.length_m == pytest.approx(float(steps.sum()))
    straight_m = math.dist(grid.spec.cell_to_world(*start), grid.spec.cell_to_world(*goal))
    assert result.length_m >= straight_m - 1e-9
    assert result.cost_cells >= result.length_cells - 1e-9
    assert result.method == "hybrid_astar" and result.nodes_expanded > 0


def test_planning_is_deterministic() -> None:
    grid = inflate(_clutter(), INSCRIBED_M)
    first = _planner().plan(grid, (8, 10), (50, 72))
    again = _planner().plan(grid, (8, 10), (50, 72))
    reused = _planner()
    reused.plan(grid, (50, 72), (8, 10))
    third = reused.plan(grid, (8, 10), (50, 72))
    for other in (again, third):
        np.testing.assert_array_equal(first.poses, other.poses)
        np.testing.assert_array_equal(first.cells, other.cells)
        assert first.nodes_expanded == other.nodes_expanded and first.cost_cells == other.cost_cells


def test_turning_in_place_only_still_gets_through() -> None:
    occupancy = _walled(60, 60, range(26, 34))
    result = _planner(minimum_turning_radius=0.0).plan(inflate(occupancy, INSCRIBED_M), (10, 30), (50, 30))
    _assert_footprint_free(result.poses, occupancy.occupied, occupancy.spec)
    moved = np.hypot(*np.diff(result.poses[:, :2], axis=0).T) > 0
    turned = np.abs(np.diff(result.poses[:, 2])) > 0
    assert not np.any(moved & turned), "without a turning radius the robot turns in place only"


def test_start_or_goal_in_collision_raises_typed_errors() -> None:
    occupancy = _walled(60, 60, range(26, 34))
    grid = inflate(occupancy, INSCRIBED_M)
    planner = _planner()
    with pytest.raises(StartOccupied, match="occupied"):
        planner.plan(grid, (30, 5), (50, 30))
    with pytest.raises(GoalOccupied, match="inflated"):
        planner.plan(grid, (10, 30), (33, 10))
    with pytest.raises(OutOfBounds, match="outside"):
        planner.plan(grid, (10, 30), (60, 30))
    bare = inflate(occupancy, 0.0)  # the centre cell is free, the footprint is not
    with pytest.raises(StartOccupied, match="every heading"):
        planner.plan(bare, (28, 10), (50, 30))
    with pytest.raises(GoalOccupied, match="every heading"):
        planner.plan(bare, (10, 30), (33, 10))
    with pytest.raises(StartOccupied, match="at yaw"):  # end on: the long side reaches the wall
        planner.plan(bare, (25, 10), (50, 30), start_yaw_rad=math.pi / 2)
    result = planner.plan(bare, (25, 10), (50, 30), start_yaw_rad=0.0)
    assert result.poses[0, 2] == 0.0


def test_a_start_and_goal_yaw_are_kept() -> None:
    grid = inflate(_clutter(), INSCRIBED_M)
    result = _planner().plan(grid, (8, 10), (50, 72), start_yaw_rad=math.pi, goal_yaw_rad=-math.pi / 2)
    assert result.poses[0, 2] == pytest.approx(math.pi)
    assert result.poses[-1, 2] == pytest.approx(-math.pi / 2)


def test_reverse_expansion_backs_out_of_a_dead_end_too_narrow_to_turn_in() -> None:
    occupied = np.zeros((40, 60), dtype=bool)
    occupied[[0, -1], :] = occupied[:, [0, -1]] = True
    occupied[15:17, 20:] = True
    occupied[25:27, 20:] = True  # a corridor 0.40 m wide: the box cannot turn in it
    occupancy = OccupancyGrid.from_masks(GridSpec(40, 60, RESOLUTION_M), occupied)
    grid = inflate(occupancy, INSCRIBED_M)
    start, goal = (20, 40), (20, 8)
    with pytest.raises(NoPathFound):
        _planner().plan(grid, start, goal, start_yaw_rad=0.0)
    result = _planner(allow_reverse_expansion=True).plan(grid, start, goal, start_yaw_rad=0.0)
    _assert_footprint_free(result.poses, occupancy.occupied, occupancy.spec)
    moves = np.diff(result.poses[:, :2], axis=0)
    headings = np.column_stack([np.cos(result.poses[:-1, 2]), np.sin(result.poses[:-1, 2])])
    assert np.any(np.sum(moves * headings, axis=1) < 0), "some move runs backwards"


def test_the_costmap_adds_its_lethal_cells_and_prices_cells() -> None:
    occupancy = _walled(60, 60, range(26, 34))
    grid = inflate(occupancy, INSCRIBED_M)
    costmap = inflation_costmap(grid, InflationParams(inscribed_radius_m=INSCRIBED_M))
    marked = costmap.cost.copy()
    marked[30:32, 29:31] = LETHAL  # something the map does not have, in the gap
    blocked = type(costmap)(costmap.spec, marked, costmap.params)
    with pytest.raises(NoPathFound):
        _planner().plan(grid, (10, 30), (50, 30), blocked)
    priced = _planner().plan(grid, (10, 30), (50, 30), costmap)
    assert priced.cost_cells > priced.length_cells
    other = inflate(_walled(61, 60, range(26, 34)), INSCRIBED_M)
    with pytest.raises(ParameterError, match="does not match"):
        _planner().plan(other, (10, 30), (50, 30), costmap)


def test_expansions_are_counted_per_cell_when_asked() -> None:
    grid = inflate(_clutter(), INSCRIBED_M)
    counted = _planner(count_expansions=True).plan(grid, (8, 10), (50, 72))
    assert counted.expansions.shape == grid.spec.shape
    assert int(counted.expansions.sum()) == counted.nodes_expanded
    assert int(counted.expansions.max()) <= 16  # a state is expanded once, 16 headings a cell
    assert _planner().plan(grid, (8, 10), (50, 72)).expansions is None


def test_start_equal_to_goal_is_a_zero_length_path() -> None:
    grid = inflate(_clutter(), INSCRIBED_M)
    result = _planner().plan(grid, (8, 10), (8, 10), start_yaw_rad=0.0)
    assert result.cells.tolist() == [[8, 10]] and result.length_m == 0.0 and len(result.poses) == 1


def test_bind_forgets_a_map_written_in_place() -> None:
    occupancy = _walled(60, 60, range(26, 34))
    grid = inflate(occupancy, INSCRIBED_M)
    planner = _planner()
    planner.plan(grid, (10, 30), (50, 30))
    grid.classes[30:32, 26:34] = CellClass.OCCUPIED  # the gap closed in place
    planner.bind(grid)
    with pytest.raises(NoPathFound):
        planner.plan(grid, (10, 30), (50, 30))


def test_a_new_grid_is_read_again_unless_equal() -> None:
    occupancy = _walled(60, 60, range(26, 34))
    grid = inflate(occupancy, INSCRIBED_M)
    costmap = inflation_costmap(grid, InflationParams(inscribed_radius_m=INSCRIBED_M))
    planner = _planner()
    first = planner.plan(grid, (10, 30), (50, 30), costmap)
    copy = InflatedGrid(grid.spec, grid.classes.copy(), grid.clearance_m.copy(), grid.radius_m)
    again = planner.plan(
        copy, (10, 30), (50, 30), type(costmap)(costmap.spec, costmap.cost.copy(), costmap.params)
    )
    np.testing.assert_array_equal(first.poses, again.poses)
    closed = copy.classes.copy()
    closed[30:32, 26:34] = CellClass.OCCUPIED
    with pytest.raises(NoPathFound):
        planner.plan(
            InflatedGrid(grid.spec, closed, grid.clearance_m, grid.radius_m), (10, 30), (50, 30), costmap
        )
    marked = costmap.cost.copy()
    marked[30:32, 29:31] = LETHAL
    with pytest.raises(NoPathFound):
        planner.plan(copy, (10, 30), (50, 30), type(costmap)(costmap.spec, marked, costmap.params))


def test_allow_unknown_lets_the_robot_through_unknown_cells() -> None:
    unknown = np.zeros((60, 60), dtype=bool)
    unknown[25:35, :] = True  # a band of unknown space across the map
    spec = GridSpec(60, 60, RESOLUTION_M)
    grid = inflate(OccupancyGrid.from_masks(spec, np.zeros((60, 60), dtype=bool), unknown), INSCRIBED_M)
    with pytest.raises(NoPathFound):
        _planner().plan(grid, (10, 30), (50, 30))
    result = _planner(allow_unknown=True).plan(grid, (10, 30), (50, 30))
    assert np.any(unknown[result.cells[:, 0], result.cells[:, 1]])


def test_max_iterations_stops_the_search() -> None:
    grid = inflate(_clutter(), INSCRIBED_M)
    with pytest.raises(NoPathFound, match="max_iterations") as raised:
        _planner(max_iterations=50).plan(grid, (8, 10), (50, 72))
    assert raised.value.nodes_expanded == 50


@pytest.mark.parametrize("yaw_rad", [-math.pi / 2, math.pi / 2, math.pi, 0.0])
def test_the_hull_of_a_rotated_swept_box_has_its_four_corners(yaw_rad: float) -> None:
    box = np.array([[1.2, 0.6], [-0.8, 0.6], [-0.8, -0.6], [1.2, -0.6]])
    start = rotated(box, yaw_rad)
    swept = np.vstack([start, start + np.array([math.cos(yaw_rad), math.sin(yaw_rad)])])
    hull = convex_hull(swept)
    assert len(hull) == 4
    lo, hi = swept.min(axis=0), swept.max(axis=0)
    assert np.allclose(hull.min(axis=0), lo) and np.allclose(hull.max(axis=0), hi)


def test_a_box_driving_down_past_a_corner_cell_is_refused() -> None:
    # found by the random-grid test: the swept hull of a box heading -pi/2 lost a corner
    # (rotation noise), so the box drove 0.01 m into the cell beside its path
    occupied = np.zeros((9, 7), dtype=bool)
    occupied[0, 0] = occupied[4, 2] = True
    spec = GridSpec(9, 7, 0.1)
    occupancy = OccupancyGrid.from_masks(spec, occupied)
    footprint = ((0.12, 0.06), (-0.08, 0.06), (-0.08, -0.06), (0.12, -0.06))
    params = HybridAStarParams(footprint=footprint, angle_quantization_bins=4, minimum_turning_radius=0.0)
    try:
        result = HybridAStarPlanner(params).plan(inflate(occupancy, 0.0), (6, 3), (1, 2))
    except NoPathFound:
        return
    _assert_footprint_free(result.poses, occupancy.occupied, spec, footprint)


@settings(max_examples=60, deadline=None)
@given(
    occupied=arrays(bool, st.tuples(st.integers(6, 16), st.integers(6, 16)), elements=st.booleans()),
    bins=st.sampled_from([4, 8, 16]),
    reverse=st.booleans(),
    radius_m=st.sampled_from([0.0, 0.2, 0.5]),
    data=st.data(),
)
def test_any_path_on_a_random_grid_is_collision_free(occupied, bins, reverse, radius_m, data) -> None:
    spec = GridSpec(occupied.shape[0], occupied.shape[1], 0.1)
    occupancy = OccupancyGrid.from_masks(
        spec, occupied & (np.arange(occupied.size).reshape(occupied.shape) % 3 == 0)
    )
    grid = inflate(occupancy, 0.0)
    free = np.argwhere(grid.traversable)
    if len(free) < 2:
        return
    start = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    goal = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    footprint = ((0.12, 0.06), (-0.08, 0.06), (-0.08, -0.06), (0.12, -0.06))
    params = HybridAStarParams(
        footprint=footprint,
        angle_quantization_bins=bins,
        allow_reverse_expansion=reverse,
        minimum_turning_radius=radius_m,
    )
    try:
        result = HybridAStarPlanner(params).plan(grid, start, goal)
    except (StartOccupied, GoalOccupied, NoPathFound):
        return
    _assert_cell_chain(result, grid, start, goal)
    _assert_footprint_free(result.poses, occupancy.occupied, spec, footprint)


@settings(max_examples=40, deadline=None)
@given(
    occupied=arrays(bool, st.tuples(st.integers(6, 14), st.integers(6, 14)), elements=st.booleans()),
    cost_penalty=st.sampled_from([0.0, 2.0]),
    radius_m=st.sampled_from([0.0, 0.4]),
    data=st.data(),
)
def test_the_heuristic_is_admissible_the_cost_is_uniform_cost_search_s(
    occupied, cost_penalty, radius_m, data
) -> None:
    spec = GridSpec(occupied.shape[0], occupied.shape[1], 0.1)
    sparse = np.arange(occupied.size).reshape(occupied.shape) % 4 == 0
    grid = inflate(OccupancyGrid.from_masks(spec, occupied & sparse), 0.0)
    costmap = inflation_costmap(grid, InflationParams(inscribed_radius_m=0.05, inflation_radius_m=0.4))
    free = np.argwhere(grid.traversable)
    if len(free) < 2:
        return
    start = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    goal = tuple(int(v) for v in free[data.draw(st.integers(0, len(free) - 1))])
    params = HybridAStarParams(
        footprint=((0.12, 0.06), (-0.08, 0.06), (-0.08, -0.06), (0.12, -0.06)),
        minimum_turning_radius=radius_m,
        cost_penalty=cost_penalty,
    )
    informed, uniform = HybridAStarPlanner(params), HybridAStarPlanner(params)
    uniform._heuristic_for = lambda lattice, field, goal_cell: np.zeros(field.centre_ok.shape)  # type: ignore[method-assign]
    try:
        expected = uniform.plan(grid, start, goal, costmap)
    except (StartOccupied, GoalOccupied, NoPathFound):
        with pytest.raises((StartOccupied, GoalOccupied, NoPathFound)):
            informed.plan(grid, start, goal, costmap)
        return
    got = informed.plan(grid, start, goal, costmap)
    assert got.cost_cells == pytest.approx(expected.cost_cells, rel=1e-9)
    assert got.nodes_expanded <= expected.nodes_expanded


@given(step=st.tuples(st.integers(-9, 9), st.integers(-9, 9)))
def test_the_cells_a_move_crosses_form_a_chain_along_its_line(step) -> None:
    chain = [(0, 0), *crossed_cells(step), step]
    if step == (0, 0):
        return
    assert all(max(abs(a - c), abs(b - d)) == 1 for (a, b), (c, d) in itertools.pairwise(chain))
    for row, col in chain:  # each cell's square meets the line between the two centres
        t = np.linspace(0.0, 1.0, 4001)
        assert np.any((np.abs(t * step[0] - row) <= 0.5 + 1e-9) & (np.abs(t * step[1] - col) <= 0.5 + 1e-9))


@pytest.mark.parametrize(
    ("options", "key"),
    [
        ({"footprint": [[0.1, 0.1], [-0.1, 0.1]]}, "footprint"),
        ({"footprint": [[0.3, 0.1], [0.5, 0.1], [0.5, -0.1], [0.3, -0.1]]}, "footprint"),
        ({"footprint": [[0.1, 0.1], [0.0, 0.0], [0.1, -0.1]]}, "footprint"),
        ({"angle_quantization_bins": 64}, "angle_quantization_bins"),
        ({"reverse_penalty": 0.5}, "reverse_penalty"),
        ({"minimum_turning_radius": -0.1}, "minimum_turning_radius"),
        ({"non_straight_penalty": 0.9}, "non_straight_penalty"),
        ({"rotation_penalty": -1.0}, "rotation_penalty"),
        ({"cost_penalty": math.nan}, "cost_penalty"),
        ({"max_iterations": -2}, "max_iterations"),
        ({"allow_unknown": "yes"}, "allow_unknown"),
    ],
)
def test_bad_params_name_their_key(options: dict, key: str) -> None:
    with pytest.raises(ParameterError) as raised:
        HybridAStarParams(**options)
    assert raised.value.key == key


def test_registered_as_hybrid_astar_with_a_footprint_from_yaml_lists() -> None:
    config = PlannerConfig.of("hybrid_astar", footprint=[list(point) for point in BOX])
    assert config.params.footprint == BOX
    planner = make_planner(config)
    assert isinstance(planner, HybridAStarPlanner) and planner.name == "hybrid_astar"
    assert HybridAStarParams(footprint=np.array(BOX)) == config.params


def test_the_route_pipeline_takes_hybrid_astar_plans() -> None:
    occupancy = _walled(60, 60, range(26, 34))
    grid = inflate(occupancy, INSCRIBED_M)
    config = PlannerConfig.of("hybrid_astar", footprint=BOX)
    route = plan_route(grid, (10, 30), (50, 30), config, smooth=False)
    assert route.plan.method == "hybrid_astar" and route.plan.poses is not None
    np.testing.assert_allclose(route.path.points_m, grid.spec.cells_to_world(route.plan.cells))


def test_the_2d_planners_give_no_poses() -> None:
    grid = inflate(_walled(60, 60, range(20, 40)), INSCRIBED_M)
    assert AStarPlanner().plan(grid, (10, 30), (50, 30)).poses is None
