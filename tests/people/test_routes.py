"""Where people walk: the person's grid, its walkable region, seeded starts and goals,
routes through doorways and the patrol check."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.config import error_key
from robot_nav.errors import ParameterError
from robot_nav.grid import GridSpec, OccupancyGrid
from robot_nav.people.routes import (
    GRID_SLACK_CELLS,
    ROUTE_CELLS,
    RoutePlanner,
    check_patrol,
    disc_clearance_m,
    draw_goal,
    draw_starts,
    people_space,
)
from robot_nav.people.settings import BodyKind, PatrolMode, PatrolParams
from tests.people.buildings import RESOLUTION_M, two_rooms

SPACE = people_space(two_rooms(), 0.25)


def test_the_grid_is_inflated_by_the_radius_and_a_cell_diagonal() -> None:
    assert SPACE.inflated_radius_m == pytest.approx(0.25 + GRID_SLACK_CELLS * RESOLUTION_M)
    clearance = SPACE.grid.clearance_m[SPACE.walkable]
    assert clearance.min() > SPACE.inflated_radius_m


@settings(max_examples=200, deadline=None)
@given(
    cell=st.integers(0, len(SPACE.cells) - 1), fraction=st.tuples(st.floats(0, 0.999), st.floats(0, 0.999))
)
def test_a_disc_centred_anywhere_in_a_walkable_cell_overlaps_no_blocked_cell(cell: int, fraction) -> None:
    row, col = SPACE.cells[cell]
    spec = SPACE.spec
    point = np.array(
        [
            spec.origin_x_m + (col + fraction[0]) * spec.resolution_m,
            spec.origin_y_m + (row + fraction[1]) * spec.resolution_m,
        ]
    )
    assert SPACE.walkable_at(*point)
    assert disc_clearance_m(SPACE.occupancy, point)[0] >= 0.25


def test_people_use_the_largest_region_inside_the_building() -> None:
    """A closet with no door (x 6.6-7.9, y 3-3.9 behind walls) is free but unreachable:
    no start or goal there; outside the outer walls is not the building either."""
    occupancy = two_rooms()
    spec = occupancy.spec
    xs, ys = spec.cell_centres()
    closet_walls = ((np.abs(xs - 6.55) < 0.05) | (np.abs(ys - 2.95) < 0.05)) & (xs > 6.5) & (ys > 2.9)
    closed = OccupancyGrid.from_masks(spec, occupancy.occupied | closet_walls)
    space = people_space(closed, 0.25)
    assert not ((space.points_m[:, 0] > 6.6) & (space.points_m[:, 1] > 3.0)).any()
    assert (
        (space.points_m >= 0.0).all()
        and (space.points_m[:, 0] <= 8.0).all()
        and (space.points_m[:, 1] <= 4.0).all()
    )
    # both rooms are in the region: the doorway joins them
    assert (space.points_m[:, 0] < 4.0).any() and (space.points_m[:, 0] > 4.0).any()


def test_unknown_cells_are_blocked_for_people() -> None:
    occupancy = two_rooms()
    xs, ys = occupancy.spec.cell_centres()
    unknown = np.hypot(xs - 2.0, ys - 1.0) < 0.3
    space = people_space(OccupancyGrid.from_masks(occupancy.spec, occupancy.occupied, unknown), 0.25)
    assert not space.walkable_at(2.0, 1.0) and not space.walkable_at(2.5, 1.0)
    assert space.walkable_at(2.7, 1.0)


def test_a_radius_too_wide_for_the_building_is_refused() -> None:
    for radius_m in (2.5, 0.0):
        with pytest.raises(ParameterError, match=r"^CrowdParams\.radius_m: ") as info:
            people_space(two_rooms(), radius_m)
        assert error_key(info.value) == "people.crowd.radius"


def test_routes_go_through_the_doorway_and_stay_walkable() -> None:
    planner = RoutePlanner(SPACE)
    route = planner.route(np.array([1.0, 1.0]), np.array([7.0, 3.0]))
    assert route[0].tolist() == [1.0, 1.0] and route[-1].tolist() == [7.0, 3.0]
    assert all(SPACE.walkable_at(x, y) for x, y in route)
    at_wall = np.abs(route[:, 0] - 4.0) < 0.1
    assert at_wall.any() and ((route[at_wall, 1] > 1.5) & (route[at_wall, 1] < 2.4)).all()
    steps = np.hypot(*np.diff(route, axis=0).T)  # neighbouring route cells, but the ends
    assert steps[1:-1].max() <= ROUTE_CELLS * RESOLUTION_M * np.sqrt(2.0) + 1e-9
    assert planner.route(np.array([1.0, 1.0]), np.array([1.01, 1.01])).tolist() == [
        [1.0, 1.0],
        [1.05, 1.05],
        [1.01, 1.01],
    ]


@settings(max_examples=60, deadline=None)
@given(start=st.integers(0, len(SPACE.cells) - 1), goal=st.integers(0, len(SPACE.cells) - 1))
def test_every_route_point_is_walkable(start: int, goal: int) -> None:
    here, there = SPACE.points_m[start], SPACE.points_m[goal]
    route = RoutePlanner(SPACE).route(here, there)
    assert np.array_equal(route[0], here) and np.array_equal(route[-1], there)
    assert all(SPACE.walkable_at(x, y) for x, y in route)


def test_a_passage_too_narrow_for_route_cells_is_planned_on_the_fine_grid() -> None:
    """Narrowed to 0.65 m, the doorway is one walkable cell wide: no route cell fits, the
    route is planned on the fine grid and still gets through."""
    occupancy = two_rooms()
    xs, ys = occupancy.spec.cell_centres()
    narrowed = occupancy.occupied | ((np.abs(xs - 4.0) < 0.05) & (ys > 1.5) & (ys < 1.75))
    space = people_space(OccupancyGrid.from_masks(occupancy.spec, narrowed), 0.25)
    assert space.walkable[:, space.spec.world_to_cell(4.0, 2.0)[1]].sum() == 1
    route_column = space.route_grid.classes[:, space.route_grid.spec.world_to_cell(4.0, 2.0)[1]]
    assert (route_column != 0).all()
    route = RoutePlanner(space).route(np.array([1.0, 2.0]), np.array([7.0, 2.0]))
    assert all(space.walkable_at(x, y) for x, y in route)
    assert np.hypot(*np.diff(route, axis=0).T)[1:-1].max() <= RESOLUTION_M * np.sqrt(2.0) + 1e-9


def test_starts_and_goals_are_seeded_and_walkable() -> None:
    def draw(seed: int) -> tuple[np.ndarray, np.ndarray]:
        rng = np.random.default_rng(seed)
        starts = draw_starts(SPACE, rng, 6, (1.0, 1.0), 1.5, 0.1, keep_clear=[(6.0, 3.0, 0.4)])
        goals = np.array([draw_goal(SPACE, rng, start, 3.0) for start in starts])
        return starts, goals

    starts, goals = draw(4)
    again_starts, again_goals = draw(4)
    assert np.array_equal(starts, again_starts) and np.array_equal(goals, again_goals)
    assert not np.array_equal(starts, draw(5)[0])
    assert all(SPACE.walkable_at(x, y) for x, y in np.vstack([starts, goals]))
    assert (np.hypot(starts[:, 0] - 1.0, starts[:, 1] - 1.0) >= 1.5).all()
    assert (np.hypot(starts[:, 0] - 6.0, starts[:, 1] - 3.0) >= 0.25 + 0.4 + 0.1).all()
    assert (np.hypot(*(goals - starts).T) >= 3.0).all()


def test_a_goal_farther_than_the_building_is_the_farthest_cell() -> None:
    goal = draw_goal(SPACE, np.random.default_rng(0), np.array([1.0, 1.0]), 100.0)
    distances = np.hypot(SPACE.points_m[:, 0] - 1.0, SPACE.points_m[:, 1] - 1.0)
    assert np.hypot(goal[0] - 1.0, goal[1] - 1.0) == pytest.approx(distances.max())


def test_patrols_running_into_walls_are_refused() -> None:
    occupancy = two_rooms()
    check_patrol(occupancy, PatrolParams(((1.0, 2.0), (7.0, 2.0))), 0)  # through the doorway
    check_patrol(occupancy, PatrolParams(((1.0, 1.0), (3.0, 1.0), (3.0, 2.0)), mode=PatrolMode.LOOP), 0)
    with pytest.raises(ParameterError, match=r"^PatrolParams\[2\]\.waypoints: ") as info:
        check_patrol(occupancy, PatrolParams(((1.0, 1.0), (7.0, 1.0))), 2)  # through the wall at x = 4
    assert error_key(info.value) == "people.patrols[2].waypoints"
    with pytest.raises(ParameterError, match=r"PatrolParams\[0\]"):  # the crate at (6, 1)
        check_patrol(occupancy, PatrolParams(((5.0, 1.0), (7.0, 1.0)), kind=BodyKind.BOX), 0)
    with pytest.raises(ParameterError, match="off the map"):
        check_patrol(occupancy, PatrolParams(((1.0, 1.0), (1.0, 9.0))), 0)


def test_disc_clearance_without_obstacles_is_infinite() -> None:
    empty = OccupancyGrid.from_masks(GridSpec(10, 10, 0.1), np.zeros((10, 10), dtype=bool))
    assert disc_clearance_m(empty, np.array([[0.5, 0.5]])).tolist() == [np.inf]
