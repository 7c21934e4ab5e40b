"""Sweeps with unmapped clutter: tasks are drawn on the known grid (the map with the
boxes on it), so every task is solvable around the boxes and never starts in one."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy import ndimage

from robot_nav.grid.occupancy import CellClass
from robot_nav.planning.registry import make_planner
from robot_nav.settings import UnmappedSettings
from robot_nav.sim.clutter import UnmappedBox
from robot_nav.sim.world import World, build_world
from robot_nav.sweep.settings import Sweep, Task
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worlds import sample_tasks
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import write_room_sweep

CLUTTER = "unmapped: {count: 4, size: [0.3, 0.5], seed: 2}\n"


@pytest.fixture(scope="module")
def cluttered_sweep(tmp_path_factory: pytest.TempPathFactory) -> tuple[Sweep, World, list[Task]]:
    """A 30-task sweep of the walled room with 4 unmapped boxes, its world and its tasks."""
    folder = tmp_path_factory.mktemp("clutter")
    sweep = load_sweep(
        write_room_sweep(folder, "tasks: {count: 30, seed: 5, min_distance: 1.5, clearance: 0.3}\n" + CLUTTER)
    )
    world = build_world(sweep.world)
    return sweep, world, sample_tasks(sweep, world)


def distance_to_box_m(box: UnmappedBox, x_m: float, y_m: float) -> float:
    """Distance from a point to a box's footprint (0 inside it)."""
    cos_yaw, sin_yaw = math.cos(box.yaw_rad), math.sin(box.yaw_rad)
    dx, dy = x_m - box.x_m, y_m - box.y_m
    local_x, local_y = cos_yaw * dx + sin_yaw * dy, -sin_yaw * dx + cos_yaw * dy
    out_x = max(abs(local_x) - box.size_m[0] / 2, 0.0)
    out_y = max(abs(local_y) - box.size_m[1] / 2, 0.0)
    return math.hypot(out_x, out_y)


def test_the_sweep_carries_its_boxes_into_every_task(
    cluttered_sweep: tuple[Sweep, World, list[Task]],
) -> None:
    sweep, world, tasks = cluttered_sweep
    assert sweep.world.unmapped == UnmappedSettings(4, (0.3, 0.5), 2)
    assert len(world.boxes) == 4
    assert sweep.scenario(tasks[0]).world == sweep.world  # a task run alone gets the same boxes
    assert build_world(sweep.scenario(tasks[0]).world).boxes == world.boxes


def test_tasks_are_solvable_on_the_known_grid_and_never_in_a_box(
    cluttered_sweep: tuple[Sweep, World, list[Task]],
) -> None:
    sweep, world, tasks = cluttered_sweep
    known = world.known_grid
    labels, _ = ndimage.label(known.traversable)
    planner = make_planner("astar")
    cell_m = known.spec.resolution_m
    for task in tasks:
        start = known.spec.world_to_cell(task.start.x_m, task.start.y_m)
        goal = known.spec.world_to_cell(*task.goal_xy_m)
        for row, col in (start, goal):
            assert known.traversable[row, col]
            assert known.clearance_m[row, col] >= sweep.tasks.clearance_m
        assert labels[start] == labels[goal] != 0
        assert planner.plan(known, start, goal).length_m > 0  # raises NoPathFound otherwise
        for box in world.boxes:
            for x_m, y_m in ((task.start.x_m, task.start.y_m), task.goal_xy_m):
                # clearance is measured to occupied cell centres: allow one cell
                assert distance_to_box_m(box, x_m, y_m) >= sweep.tasks.clearance_m - cell_m


def test_tasks_differ_from_the_uncluttered_sweep_only_where_boxes_are(
    tmp_path: Path, cluttered_sweep: tuple[Sweep, World, list[Task]]
) -> None:
    _, world, tasks = cluttered_sweep
    bare_sweep = load_sweep(
        write_room_sweep(tmp_path, "tasks: {count: 30, seed: 5, min_distance: 1.5, clearance: 0.3}\n")
    )
    bare_world = build_world(bare_sweep.world)
    assert np.array_equal(bare_world.grid.classes, world.grid.classes)  # boxes are off the map
    boxed = (world.known_grid.classes == CellClass.OCCUPIED) & (world.grid.classes != CellClass.OCCUPIED)
    assert boxed.any()
    plain = sample_tasks(bare_sweep, bare_world)
    assert plain != tasks


@pytest.mark.parametrize("scene", ["apartment", "office", "warehouse"])
def test_bundled_clutter_sweeps_place_five_boxes_and_draw_their_tasks(scene: str) -> None:
    sweep = load_sweep(REPO_ROOT / "scenarios" / "sweeps" / f"{scene}_clutter.yaml")
    random = load_sweep(REPO_ROOT / "scenarios" / "sweeps" / f"{scene}_random.yaml")
    assert sweep.world.unmapped == UnmappedSettings(5, (0.3, 0.6), 3)
    assert sweep.tasks == random.tasks and sweep.world.scene == random.world.scene
    assert sweep.episode == random.episode
    assert sweep.expect is not None and sweep.expect.min_success == 0.98 and sweep.expect.max_collisions == 0
    world = build_world(sweep.world)
    assert len(world.boxes) == 5
    tasks = sample_tasks(sweep.with_tasks(count=20), world)
    for task in tasks:
        for box in world.boxes:
            assert distance_to_box_m(box, task.start.x_m, task.start.y_m) > 0.0
            assert distance_to_box_m(box, *task.goal_xy_m) > 0.0
