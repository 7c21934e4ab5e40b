"""Task sampling: reproducible, prefix-stable, every task valid and solvable, and a clear
error when the free space is too small."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.errors import ScenarioError
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.planning.registry import make_planner
from robot_nav.robot.footprint import Footprint
from robot_nav.sweep.sampling import TaskSampler, free_regions, start_clearance_m
from robot_nav.sweep.settings import TaskParams
from tests.helpers import grid_from_rows

# Two rooms joined by a door, a closed-off closet (top right) and free space outside the
# outer walls, which is no part of the building.
BUILDING = [
    "......................",
    ".####################.",
    ".#........#.....#...#.",
    ".#........#.....#...#.",
    ".#..............#...#.",
    ".#........#.....#####.",
    ".#........#.........#.",
    ".#........#.........#.",
    ".####################.",
    "......................",
]


def building(radius_m: float = 0.0) -> InflatedGrid:
    return grid_from_rows(BUILDING, resolution_m=1.0, radius_m=radius_m)


def test_tasks_are_reproducible_and_prefix_stable() -> None:
    grid = building()
    params = TaskParams(count=12, seed=5, min_distance_m=3.0, clearance_m=1.0)
    many = TaskSampler(grid, params).tasks()
    again = TaskSampler(grid, params).tasks()
    few = TaskSampler(grid, TaskParams(count=5, seed=5, min_distance_m=3.0, clearance_m=1.0)).tasks()
    assert many == again
    assert few == many[:5]
    other_seed = TaskSampler(grid, TaskParams(count=12, seed=6, min_distance_m=3.0, clearance_m=1.0)).tasks()
    assert other_seed != many


def _cell(grid: InflatedGrid, x_m: float, y_m: float) -> tuple[int, int]:
    return grid.spec.world_to_cell(x_m, y_m)


def check_task_valid(grid: InflatedGrid, params: TaskParams, task) -> None:
    start = _cell(grid, task.start.x_m, task.start.y_m)
    goal = _cell(grid, *task.goal_xy_m)
    for row, col in (start, goal):
        assert grid.traversable[row, col]
        assert grid.clearance_m[row, col] >= params.clearance_m
        # never in the free border around the outer walls
        assert 0 < row < grid.spec.rows - 1 and 0 < col < grid.spec.cols - 1
        assert not (row in (0, grid.spec.rows - 1) or col in (0, grid.spec.cols - 1))
    distance = math.hypot(task.start.x_m - task.goal_xy_m[0], task.start.y_m - task.goal_xy_m[1])
    assert distance >= params.min_distance_m - 1e-9
    assert -math.pi <= task.start.yaw_rad <= math.pi
    plan = make_planner("astar").plan(grid, start, goal)  # solvable: raises NoPathFound otherwise
    assert plan.length_m > 0


def test_every_task_is_valid_solvable_and_inside_the_building() -> None:
    grid = building()
    params = TaskParams(count=40, seed=1, min_distance_m=2.0, clearance_m=1.0)
    tasks = TaskSampler(grid, params).tasks()
    for task in tasks:
        check_task_valid(grid, params, task)

    # the closet (top right) is a region of its own, inside the building: tasks there
    # pair a closet start with a closet goal, never with a room
    def in_closet(x_m: float, y_m: float) -> bool:
        return x_m > 17.0 and y_m > 5.0

    assert any(in_closet(t.start.x_m, t.start.y_m) for t in tasks)
    for task in tasks:
        assert in_closet(task.start.x_m, task.start.y_m) == in_closet(*task.goal_xy_m)
    ys = {round(t.start.y_m) for t in tasks} | {round(t.goal_xy_m[1]) for t in tasks}
    assert 0 not in ys and 9 not in ys  # never on the outside strip


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    clearance_m=st.sampled_from([0.0, 1.0, 1.5]),
    min_distance_m=st.floats(0.0, 6.0),
)
def test_random_recipes_give_valid_tasks(seed: int, clearance_m: float, min_distance_m: float) -> None:
    grid = building()
    params = TaskParams(count=6, seed=seed, min_distance_m=min_distance_m, clearance_m=clearance_m)
    for task in TaskSampler(grid, params).tasks():
        check_task_valid(grid, params, task)


def test_regions_leave_out_the_border_and_inflated_cells() -> None:
    grid = building(radius_m=1.0)
    regions = free_regions(grid, 0.0)
    assert len(regions.cells)
    rows, cols = regions.cells[:, 0], regions.cells[:, 1]
    assert np.all(grid.traversable[rows, cols])
    assert rows.min() > 1 and cols.min() > 1  # walls are inflated by one cell


def test_too_little_free_space_is_a_clear_error() -> None:
    grid = building()
    with pytest.raises(ScenarioError, match=r"tasks\.clearance"):
        TaskSampler(grid, TaskParams(count=1, clearance_m=10.0), "x.yaml")
    with pytest.raises(ScenarioError, match=r"x\.yaml: key 'tasks\.min_distance'"):
        TaskSampler(grid, TaskParams(count=1, min_distance_m=50.0), "x.yaml").task(0)


def test_a_robot_that_is_not_round_needs_a_clearance_it_fits_at_any_yaw() -> None:
    """Start yaws are drawn at random: a box robot's tasks need its circumscribed radius
    plus a cell of clearance, and a recipe with less is one line naming the key and the
    least value; a round robot needs none beyond its inflated grid."""
    grid = grid_from_rows(BUILDING, resolution_m=0.25, radius_m=0.0)
    box = Footprint.polygon([(0.25, 0.2), (-0.25, 0.2), (-0.25, -0.2), (0.25, -0.2)])
    least_m = start_clearance_m(box, 0.25)
    assert least_m == pytest.approx(math.hypot(0.25, 0.2) + 0.25)
    assert start_clearance_m(Footprint.circle(0.3), 0.1) == start_clearance_m(None, 0.1) == 0.0
    with pytest.raises(ScenarioError, match=r"x\.yaml: key 'tasks\.clearance'.*at least 0\.58") as caught:
        TaskSampler(grid, TaskParams(count=1, clearance_m=0.3), "x.yaml", footprint=box)
    assert "\n" not in str(caught.value)
    TaskSampler(grid, TaskParams(count=1, clearance_m=0.3), "x.yaml", footprint=Footprint.circle(0.3))
    sampler = TaskSampler(grid, TaskParams(count=3, clearance_m=least_m), "x.yaml", footprint=box)
    cells = sampler.regions.cells  # every candidate cell is that far from the walls
    assert len(cells) and all(grid.clearance_m[row, col] >= least_m for row, col in cells)
