"""Unmapped clutter: boxes placed deterministically inside the building, clear of walls
and of each other, in the compiled model in group 3, off the map but on the known grid."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.config import error_key
from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.geometry import Pose2D
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.grid.rasterize import UNMAPPED_GROUP
from robot_nav.grid.regions import inside_building
from robot_nav.scenario import load_scenario
from robot_nav.settings import UnmappedSettings, WorldSettings
from robot_nav.sim.clutter import BOX_NAME_PREFIX, UnmappedBox, add_boxes, scatter_boxes
from robot_nav.sim.runner import prepare_run
from robot_nav.sim.world import World, build_world
from tests.helpers import grid_from_rows
from tests.sweep.scenes import ROOM_XML

# the room of tests/sweep/scenes.py: inner walls at |x| = 3.0, |y| = 2.0, a 0.8 m crate
# in the middle
ROOM_HALF_X_M, ROOM_HALF_Y_M, CRATE_HALF_M = 3.0, 2.0, 0.4

# a building of two rooms joined by a door, a closed closet, and free space outside
BUILDING = [
    "..........................",
    ".########################.",
    ".#..........#.......#...#.",
    ".#..........#.......#...#.",
    ".#..........#.......#...#.",
    ".#..................#...#.",
    ".#..........#.......#####.",
    ".#..........#...........#.",
    ".#..........#...........#.",
    ".########################.",
    "..........................",
]


def rectangle(x_m: float, y_m: float, yaw_rad: float, half_x_m: float, half_y_m: float) -> np.ndarray:
    """The corners (4, 2) of a rectangle."""
    return UnmappedBox(x_m, y_m, yaw_rad, (2 * half_x_m, 2 * half_y_m, 1.0)).footprint_xy_m()


def overlap(first: np.ndarray, second: np.ndarray) -> bool:
    """Whether two convex polygons (corners counter-clockwise) overlap (separating axes)."""
    for polygon in (first, second):
        edges = np.roll(polygon, -1, axis=0) - polygon
        for normal in np.column_stack([-edges[:, 1], edges[:, 0]]):
            a, b = first @ normal, second @ normal
            if a.max() <= b.min() or b.max() <= a.min():
                return False
    return True


def cells_under(corners: np.ndarray, grid: InflatedGrid) -> np.ndarray:
    """Boolean mask of the cells whose square overlaps a convex polygon (separating
    axes, all cells at once)."""
    rows, cols = np.indices(grid.spec.shape)
    res = grid.spec.resolution_m
    centres = grid.spec.cells_to_world(np.column_stack([rows.ravel(), cols.ravel()]))
    offsets = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * res / 2
    squares = centres[:, None, :] + offsets[None, :, :]  # (N, 4, 2)
    edges = np.roll(corners, -1, axis=0) - corners
    axes = np.vstack([np.column_stack([-edges[:, 1], edges[:, 0]]), [[1.0, 0.0], [0.0, 1.0]]])
    separated = np.zeros(len(centres), dtype=bool)
    for axis in axes:
        box_proj = corners @ axis
        cell_proj = squares @ axis
        separated |= (cell_proj.max(axis=1) <= box_proj.min()) | (box_proj.max() <= cell_proj.min(axis=1))
    return ~separated.reshape(grid.spec.shape)


def overlaps_cells(corners: np.ndarray, grid: InflatedGrid, mask: np.ndarray) -> bool:
    """Whether a convex polygon overlaps any cell square of ``mask``."""
    return bool((cells_under(corners, grid) & mask).any())


def room_world(tmp_path: Path, unmapped: UnmappedSettings | None) -> World:
    scene = tmp_path / "room.xml"
    scene.write_text(ROOM_XML)
    return build_world(WorldSettings(scene, unmapped=unmapped))


@pytest.fixture(scope="module")
def cluttered(tmp_path_factory: pytest.TempPathFactory) -> World:
    return room_world(tmp_path_factory.mktemp("room"), UnmappedSettings(4, (0.3, 0.5), 7))


def test_boxes_are_deterministic_per_seed(tmp_path: Path, cluttered: World) -> None:
    again = room_world(tmp_path, UnmappedSettings(4, (0.3, 0.5), 7))
    other = room_world(tmp_path, UnmappedSettings(4, (0.3, 0.5), 8))
    assert len(cluttered.boxes) == 4
    assert again.boxes == cluttered.boxes
    assert other.boxes != cluttered.boxes
    grid = cluttered.known_grid
    assert scatter_boxes(grid, UnmappedSettings(3, (0.2, 0.3), 1)) == scatter_boxes(
        grid, UnmappedSettings(3, (0.2, 0.3), 1)
    )


def test_boxes_are_inside_the_room_clear_of_walls_crate_and_each_other(cluttered: World) -> None:
    crate = rectangle(0.0, 0.0, 0.0, CRATE_HALF_M, CRATE_HALF_M)
    footprints = [box.footprint_xy_m() for box in cluttered.boxes]
    for box, corners in zip(cluttered.boxes, footprints, strict=True):
        assert min(box.size_m) >= 0.3 and max(box.size_m) <= 0.5
        assert np.all(np.abs(corners[:, 0]) < ROOM_HALF_X_M) and np.all(np.abs(corners[:, 1]) < ROOM_HALF_Y_M)
        assert not overlap(corners, crate)
        assert not overlaps_cells(corners, cluttered.grid, cluttered.grid.classes == CellClass.OCCUPIED)
    for i, first in enumerate(footprints):
        for second in footprints[i + 1 :]:
            assert not overlap(first, second)


def test_boxes_are_group_3_box_geoms_on_the_floor(cluttered: World) -> None:
    model, data = cluttered.scene.model, cluttered.data
    for index, box in enumerate(cluttered.boxes):
        geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"{BOX_NAME_PREFIX}{index}")
        assert geom >= 0
        assert int(model.geom_group[geom]) == UNMAPPED_GROUP
        assert int(model.geom_type[geom]) == mujoco.mjtGeom.mjGEOM_BOX
        assert int(model.geom_bodyid[geom]) == 0  # static, on the worldbody
        assert model.geom_size[geom] == pytest.approx(np.array(box.size_m) / 2)
        assert data.geom_xpos[geom] == pytest.approx([box.x_m, box.y_m, box.size_m[2] / 2])
        assert model.geom_rgba[geom][3] == 1.0
        assert model.geom_contype[geom] == 1 and model.geom_conaffinity[geom] == 1


def test_boxes_are_off_the_map_but_on_the_known_grid(tmp_path: Path, cluttered: World) -> None:
    bare = room_world(tmp_path, None)
    assert bare.boxes == () and bare.known_grid is bare.grid
    assert cluttered.grid.spec == bare.grid.spec
    assert np.array_equal(cluttered.grid.classes, bare.grid.classes)
    assert cluttered.known_grid.spec == bare.grid.spec
    assert cluttered.known_grid.radius_m == bare.grid.radius_m
    known = cluttered.known_grid.classes
    for box in cluttered.boxes:
        row, col = cluttered.cell_of(box.x_m, box.y_m)
        assert known[row, col] == CellClass.OCCUPIED
        assert cluttered.grid.classes[row, col] != CellClass.OCCUPIED
    added = (known == CellClass.OCCUPIED) & (bare.grid.classes != CellClass.OCCUPIED)
    assert added.any()
    # every newly occupied cell is under a box
    under = np.zeros_like(added)
    for box in cluttered.boxes:
        under |= cells_under(box.footprint_xy_m(), cluttered.grid)
    assert not (added & ~under).any()


def test_the_robot_collides_with_a_box_and_the_guard_sees_it(tmp_path: Path, cluttered: World) -> None:
    box = cluttered.boxes[0]
    cluttered.reset(Pose2D(box.x_m, box.y_m, 0.0))
    model, data = cluttered.scene.model, cluttered.data
    geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"{BOX_NAME_PREFIX}0")
    robot_geoms = set(cluttered.scene.robot.geom_ids)
    pairs = {tuple(pair) for pair in data.contact.geom[: data.ncon].tolist()}
    assert any(geom in pair and robot_geoms & set(pair) for pair in pairs)
    assert not cluttered.guard.clear(data, box.x_m, box.y_m)


def test_too_many_boxes_name_unmapped_count(tmp_path: Path) -> None:
    with pytest.raises(ParameterError, match=r"^UnmappedSettings\.count: ") as info:
        room_world(tmp_path, UnmappedSettings(50, (0.6, 0.6), 0))
    assert "could not place 50 boxes" in str(info.value) and "\n" not in str(info.value)
    # run as a scenario, it is a ScenarioError naming the file and the key
    path = tmp_path / "crowded.yaml"
    path.write_text(
        "scene: room.xml\nstart: [-2.0, -1.2, 0.0]\ngoal: [2.0, 1.2]\n"
        "unmapped: {count: 50, size: [0.6, 0.6]}\n"
    )
    with pytest.raises(ScenarioError, match=r"crowded\.yaml: key 'unmapped\.count': could not place 50"):
        prepare_run(load_scenario(path))


def test_no_boxes_with_count_zero(tmp_path: Path) -> None:
    world = room_world(tmp_path, UnmappedSettings(0))
    assert world.boxes == () and world.known_grid is world.grid
    assert not any(
        (mujoco.mj_id2name(world.scene.model, mujoco.mjtObj.mjOBJ_GEOM, g) or "").startswith(BOX_NAME_PREFIX)
        for g in range(world.scene.model.ngeom)
    )


def test_add_boxes_rests_them_on_the_floor_with_their_yaw() -> None:
    spec = mujoco.MjSpec.from_string(ROOM_XML)
    box = UnmappedBox(1.0, -1.0, math.pi / 6, (0.4, 0.2, 0.5))
    add_boxes(spec, [box])
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    geom = model.geom(f"{BOX_NAME_PREFIX}0").id
    assert data.geom_xpos[geom] == pytest.approx([1.0, -1.0, 0.25])
    x_axis = data.geom_xmat[geom].reshape(3, 3)[:, 0]
    assert math.atan2(x_axis[1], x_axis[0]) == pytest.approx(math.pi / 6)


def check_box_valid(grid: InflatedGrid, boxes: tuple[UnmappedBox, ...], low_m: float, high_m: float) -> None:
    inside = inside_building(grid)
    blocked = (grid.classes == CellClass.OCCUPIED) | (grid.classes == CellClass.UNKNOWN)
    footprints = [box.footprint_xy_m() for box in boxes]
    for box, corners in zip(boxes, footprints, strict=True):
        assert all(low_m <= side <= high_m for side in box.size_m)
        row, col = grid.spec.world_to_cell(box.x_m, box.y_m)
        assert inside[row, col]
        assert not overlaps_cells(corners, grid, blocked)
    for i, first in enumerate(footprints):
        for second in footprints[i + 1 :]:
            assert not overlap(first, second)


@settings(max_examples=30, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    count=st.integers(0, 8),
    size=st.sampled_from([(0.3, 0.6), (0.5, 0.5), (0.2, 1.2)]),
    radius_m=st.sampled_from([0.0, 0.5]),
)
def test_every_placed_box_is_valid(seed: int, count: int, size: tuple[float, float], radius_m: float) -> None:
    grid = grid_from_rows(BUILDING, resolution_m=0.5, radius_m=radius_m)
    try:
        boxes = scatter_boxes(grid, UnmappedSettings(count, size, seed))
    except ParameterError as exc:
        assert error_key(exc) == "unmapped.count"
        return
    assert len(boxes) == count
    check_box_valid(grid, boxes, *size)
    # boxes never land in the free strip outside the outer walls
    for box in boxes:
        assert 0.5 < box.x_m < grid.spec.cols * 0.5 - 0.5 and 0.5 < box.y_m < grid.spec.rows * 0.5 - 0.5


def test_boxes_avoid_unknown_cells_and_the_outside() -> None:
    rows = [
        "............",
        ".##########.",
        ".#????....#.",
        ".#????....#.",
        ".#????....#.",
        ".##########.",
        "............",
    ]
    grid = grid_from_rows(rows, resolution_m=0.5)
    for seed in range(10):
        boxes = scatter_boxes(grid, UnmappedSettings(1, (0.3, 0.3), seed))
        check_box_valid(grid, boxes, 0.3, 0.3)
        assert boxes[0].x_m > 3.0  # right of the unknown block
    with pytest.raises(ParameterError, match=r"^UnmappedSettings\.count: "):
        scatter_boxes(grid, UnmappedSettings(1, (3.0, 3.0), 0))
