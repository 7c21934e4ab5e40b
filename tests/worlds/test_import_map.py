"""ROS maps as worlds: Nav2's thresholds and negate, the origin's yaw, the cleaning steps,
and the world's own rasterised grid against the map's cells."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from robot_nav.errors import MapFormatError, ParameterError
from robot_nav.grid import GridSpec, OccupancyGrid, load_ros_map
from robot_nav.grid.images import ThresholdParams
from robot_nav.grid.occupancy import CellClass
from robot_nav.grid.rasterize import HeightBand, RasterParams, geom_shape, rasterize_model
from robot_nav.grid.ros_map import RosMap, read_ros_map
from robot_nav.grid.shapes import ShapeType, vertical_hits
from robot_nav.worlds import MapImportParams, UnknownAs, clean_map, import_ros_map, map_agreement
from tests.helpers import MAPS_DIR

F, X, U = CellClass.FREE, CellClass.OCCUPIED, CellClass.UNKNOWN
BAND = HeightBand(0.01, 0.19)
NO_CLEANING = MapImportParams(
    min_speck_cells=0, spray_width_m=0.0, min_free_region_m2=0.0, crop_margin_m=None
)

# image rows top to bottom: a walled room, a grey 100 and a grey 205 inside, a gap in the
# bottom wall
PIXELS = [
    [0, 0, 0, 0, 0, 0],
    [0, 254, 254, 254, 254, 0],
    [0, 254, 100, 254, 205, 0],
    [0, 254, 254, 254, 254, 0],
    [0, 0, 0, 254, 0, 0],
]
YAW_RAD = math.radians(30.0)


def write_map(folder: Path, negate: int = 0, yaw_rad: float = YAW_RAD) -> Path:
    header = f"P5\n# tiny\n{len(PIXELS[0])} {len(PIXELS)}\n255\n".encode()
    (folder / "tiny.pgm").write_bytes(header + bytes(v for row in PIXELS for v in row))
    path = folder / f"tiny_{negate}.yaml"
    path.write_text(
        f"image: tiny.pgm\nresolution: 0.5\norigin: [1.0, 2.0, {yaw_rad!r}]\nnegate: {negate}\n"
        "occupied_thresh: 0.55\nfree_thresh: 0.25\n"
    )
    return path


def test_thresholds_negate_and_the_yaw_are_read(tmp_path: Path) -> None:
    plain = read_ros_map(write_map(tmp_path))
    # occ = 1 - p/255: 0 -> 1 occupied, 254 -> 0.004 free, 100 -> 0.61 occupied (> 0.55), 205 -> 0.196 free
    np.testing.assert_array_equal(
        plain.grid.cells,
        [
            [X, X, X, F, X, X],
            [X, F, F, F, F, X],
            [X, F, X, F, F, X],
            [X, F, F, F, F, X],
            [X, X, X, X, X, X],
        ],
    )
    assert plain.yaw_rad == pytest.approx(YAW_RAD) and plain.origin_xy_m == (1.0, 2.0)
    negated = read_ros_map(write_map(tmp_path, negate=1))
    # occ = p/255: 0 -> free, 254 -> occupied, 100 -> 0.39 unknown, 205 -> 0.80 occupied
    np.testing.assert_array_equal(
        negated.grid.cells,
        [
            [F, F, F, X, F, F],
            [F, X, X, X, X, F],
            [F, X, U, X, X, F],
            [F, X, X, X, X, F],
            [F, F, F, F, F, F],
        ],
    )
    assert negated.thresholds == ThresholdParams(negate=True, occupied_thresh=0.55, free_thresh=0.25)


def test_a_turned_map_is_no_plain_grid_but_imports(tmp_path: Path) -> None:
    with pytest.raises(MapFormatError, match=r"tiny_0\.yaml: key 'origin': yaw .* import the map as a world"):
        load_ros_map(write_map(tmp_path))
    ros_map = read_ros_map(write_map(tmp_path))
    corner = ros_map.map_to_world(np.array([[1.0 + 0.5, 2.0]]))  # half a metre along the map's x
    np.testing.assert_allclose(corner, [[1.0 + 0.5 * math.cos(YAW_RAD), 2.0 + 0.5 * math.sin(YAW_RAD)]])
    np.testing.assert_allclose(ros_map.world_to_map(corner), [[1.5, 2.0]])


def _compiled(xml: str) -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def _boxes_at(model: mujoco.MjModel, data: mujoco.MjData, points_xy_m: np.ndarray) -> np.ndarray:
    """Which world points lie under a wall box (within the robot's height band)."""
    hit = np.zeros(len(points_xy_m), dtype=bool)
    for geom in range(model.ngeom):
        if int(model.geom_type[geom]) == ShapeType.BOX:
            shape = geom_shape(model, data, geom)
            hit |= vertical_hits(shape, points_xy_m[:, 0], points_xy_m[:, 1], BAND.z_low_m, BAND.z_high_m)
    return hit


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_the_boxes_of_a_turned_map_cover_its_occupied_cells_where_the_yaw_puts_them(tmp_path: Path) -> None:
    imported = import_ros_map(write_map(tmp_path), NO_CLEANING)
    model, data = _compiled(imported.xml)
    ros_map = imported.cleaned.source
    spec = ros_map.grid.spec
    np.testing.assert_array_equal(imported.cleaned.walls, ros_map.grid.cells == X)
    xs, ys = spec.cell_centres()  # the map's own (unturned) frame
    world = ros_map.map_to_world(np.column_stack([xs.ravel(), ys.ravel()]))
    np.testing.assert_array_equal(_boxes_at(model, data, world).reshape(spec.shape), imported.cleaned.walls)
    # by hand: the grey 100 (row 2, col 2) is at (1, 2) + R(30 deg) (1.25, 1.25), a free cell at (0.75, 0.75)
    cos_yaw, sin_yaw = math.cos(YAW_RAD), math.sin(YAW_RAD)
    grey = [1.0 + 1.25 * cos_yaw - 1.25 * sin_yaw, 2.0 + 1.25 * sin_yaw + 1.25 * cos_yaw]
    free = [1.0 + 0.75 * cos_yaw - 0.75 * sin_yaw, 2.0 + 0.75 * sin_yaw + 0.75 * cos_yaw]
    assert _boxes_at(model, data, np.array([grey, free])).tolist() == [True, False]
    assert imported.box_count == len(imported.rectangles) < int(imported.cleaned.walls.sum())


def test_a_turned_world_rasterised_matches_the_map_but_along_wall_edges(tmp_path: Path) -> None:
    imported = import_ros_map(write_map(tmp_path), NO_CLEANING)
    model, data = _compiled(imported.xml)
    centres = rasterize_model(model, data, BAND, params=RasterParams(resolution_m=0.1, supersample=1))
    agreement = map_agreement(imported.cleaned, centres)
    assert agreement.compared_cells > 0.9 * (2.5 * 3.0) / 0.01  # the map's 7.5 m2 in 0.1 m cells
    assert agreement.mismatched_cells == 0  # a cell centre in a box is a centre in a wall cell
    supersampled = rasterize_model(model, data, BAND, params=RasterParams(resolution_m=0.1, supersample=3))
    agreement = map_agreement(imported.cleaned, supersampled)
    assert 0 < agreement.mismatched_cells < 0.2 * agreement.compared_cells  # cells a wall's edge crosses
    assert agreement.interior_mismatches == 0


def test_unknown_cells_as_walls_or_as_floor(tmp_path: Path) -> None:
    path = write_map(tmp_path, negate=1)
    as_walls = import_ros_map(path, NO_CLEANING).cleaned.walls
    as_floor = import_ros_map(
        path,
        MapImportParams(
            unknown=UnknownAs.FREE,
            min_speck_cells=0,
            spray_width_m=0.0,
            min_free_region_m2=0.0,
            crop_margin_m=None,
        ),
    ).cleaned.walls
    assert as_walls[2, 2] and not as_floor[2, 2]
    assert int(as_walls.sum()) == int(as_floor.sum()) + 1


def _ros_map(rows_top_down: list[str], resolution_m: float = 0.1) -> RosMap:
    """'#' occupied, '?' unknown, anything else free."""
    occupied = np.array([[ch == "#" for ch in row] for row in rows_top_down])[::-1]
    unknown = np.array([[ch == "?" for ch in row] for row in rows_top_down])[::-1]
    spec = GridSpec(occupied.shape[0], occupied.shape[1], resolution_m)
    grid = OccupancyGrid.from_masks(spec, occupied, unknown)
    return RosMap(Path("hand.yaml"), Path("hand.pgm"), grid, 0.0, ThresholdParams())


def _only(**step: float) -> MapImportParams:
    off = {"min_speck_cells": 0, "spray_width_m": 0.0, "min_free_region_m2": 0.0, "crop_margin_m": None}
    return MapImportParams(**{**off, **step})


ROOM = [
    "##########",
    "#........#",
    "#.#......#",
    "#.....##.#",
    "#........#",
    "##########",
]


def test_specks_smaller_than_the_limit_are_dropped() -> None:
    cleaned = clean_map(_ros_map(ROOM), _only(min_speck_cells=2))
    walls = cleaned.walls[::-1]
    assert not walls[2, 2] and walls[3, 6] and walls[3, 7] and cleaned.counts.speck_cells == 1


def test_laser_spray_into_unknown_space_becomes_wall() -> None:
    rows = [
        "??????????????",
        "??????.???????",  # a one-cell ray of free cells leaking out through the wall
        "??????.???????",
        "###### #######",
        "#............#",
        "#............#",
        "#............#",
        "##############",
    ]
    cleaned = clean_map(_ros_map(rows), _only(spray_width_m=0.3))
    walls = cleaned.walls[::-1]
    assert walls[1, 6] and walls[2, 6] and walls[3, 6]  # the ray and its way through the wall closed
    assert not walls[4:7, 1:13].any()  # the room is kept, corners and all
    assert cleaned.counts.spray_cells == 3


def test_narrow_gaps_in_walls_close_and_doors_stay() -> None:
    rows = ["##############"] + ["#............#"] * 4 + ["####.####...##"] + ["#............#"] * 4
    rows += ["##############"]  # a one-cell gap and a three-cell door in the wall of row 5
    cleaned = clean_map(_ros_map(rows), _only(close_gaps_m=0.2))
    walls = cleaned.walls[::-1]
    assert walls[5, 4] and not walls[5, 9:12].any() and cleaned.counts.gap_cells == 1


def test_small_free_pockets_are_filled() -> None:
    rows = ["#######", "#..#..#", "#..#..#", "####..#", "#.....#", "#######"]
    cleaned = clean_map(_ros_map(rows), _only(min_free_region_m2=0.05))  # 4 cells of 0.01 m2
    walls = cleaned.walls[::-1]
    assert walls[1:3, 1:3].all() and not walls[4, 1:6].any() and cleaned.counts.pocket_cells == 4


def test_space_behind_a_neck_narrower_than_the_robot_is_filled() -> None:
    # a room 0.9 m wide (left) and one 0.6 m wide (right) behind a 0.4 m thick wall
    rows = ["#" * 21] + ["#" + "." * 9 + "####" + "." * 6 + "#"] * 13 + ["#" * 21]
    rows[7] = "#" + "." * 19 + "#"  # a 0.1 m neck through the wall
    cleaned = clean_map(_ros_map(rows), _only(reachable_width_m=0.6))
    walls = cleaned.walls[::-1]
    assert walls[1:14, 10:20].all()  # the smaller room behind the neck is filled, the neck too
    assert not walls[2:13, 2:9].any()  # the larger one is kept (less the corners the disk misses)
    assert walls[1, 1] and cleaned.counts.unreachable_cells > 13 * 6
    for row in range(3, 12):  # a 0.9 m door instead: both rooms stay
        rows[row] = "#" + "." * 19 + "#"
    walls = clean_map(_ros_map(rows), _only(reachable_width_m=0.6)).walls[::-1]
    assert not walls[4:11, 15:19].any() and not walls[4:11, 10:14].any()


def test_the_world_is_cropped_to_the_free_space_and_a_margin() -> None:
    rows = (
        ["?" * 30] * 10
        + ["?" * 10 + "#" * 6 + "?" * 14]
        + ["?" * 10 + "#....#" + "?" * 14] * 3
        + ["?" * 10 + "#" * 6 + "?" * 14]
        + ["?" * 30] * 10
    )
    cleaned = clean_map(_ros_map(rows), _only(crop_margin_m=0.2))
    assert cleaned.window == (9, 9, 16, 17)  # rows 11-13 and columns 11-14 free, two cells round
    assert cleaned.spec.origin_x_m == pytest.approx(0.9) and cleaned.spec.shape == (7, 8)


@pytest.mark.parametrize(
    ("changes", "option"),
    [
        ({"unknown": "maybe"}, "unknown"),
        ({"min_speck_cells": -1}, "min_speck_cells"),
        ({"spray_width_m": -0.1}, "spray_width_m"),
        ({"crop_margin_m": float("inf")}, "crop_margin_m"),
        ({"wall_height_m": 0.1}, "wall_height_m"),
        ({"floor_material": "grass"}, "floor_material"),
    ],
)
def test_bad_import_options_are_named(changes: dict, option: str) -> None:
    with pytest.raises(ParameterError, match=rf"^MapImportParams\.{option}: ") as raised:
        MapImportParams(**changes)
    assert (raised.value.owner, raised.value.field) == (MapImportParams, option)


BUNDLED = MapImportParams(reachable_width_m=0.6)


@pytest.mark.parametrize("name", ["tb3_sandbox", "depot", "willow-2010-02-18-0.10"])
def test_a_real_map_world_rasterised_at_the_map_resolution_is_the_cleaned_map(name: str) -> None:
    imported = import_ros_map(MAPS_DIR / "ros_maps" / f"{name}.yaml", BUNDLED)
    model, data = _compiled(imported.xml)
    resolution_m = imported.cleaned.source.grid.spec.resolution_m
    grid = rasterize_model(model, data, BAND, params=RasterParams(resolution_m, 0.5, supersample=1))
    agreement = map_agreement(imported.cleaned, grid)
    assert agreement.compared_cells == imported.cleaned.walls.size
    assert agreement.mismatched_cells == 0  # tolerance: none, cell for cell
    # and the map's own occupied cells are all walls but the specks dropped (under 4 % of them)
    row0, col0, row1, col1 = imported.cleaned.window
    occupied = imported.cleaned.source.grid.occupied[row0:row1, col0:col1]
    dropped = int(np.count_nonzero(occupied & ~imported.cleaned.walls))
    assert dropped <= imported.cleaned.counts.speck_cells and dropped <= 0.04 * int(occupied.sum())
