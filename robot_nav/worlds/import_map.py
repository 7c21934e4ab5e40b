"""ROS map_server maps turned into MJCF worlds: the map's walls as boxes.

Reading: :func:`robot_nav.grid.ros_map.read_ros_map`, with map_server's (Nav2's)
trinary thresholds and ``negate``, and the origin's yaw: the world's boxes sit in a body
placed at the origin and turned by the yaw, so world coordinates are the map's.

Unknown cells (the documented choice, ``MapImportParams.unknown``): ``wall`` (the
default) makes them walls, so a scan whose walls are faint (Willow Garage's are mostly
grey, unknown in trinary terms) is closed, and nothing outside the scanned space is
drivable; ``free`` drops them (floor), for maps whose unknown cells are only the margin
outside closed walls.

Cleaning the scan, in this order (each step with a parameter, 0 switching it off):

1. specks: connected groups (8-connected) of wall cells smaller than
   ``min_speck_cells`` become free, so single-cell returns from people, chair legs or
   noise in free space are dropped;
2. gaps: a morphological closing of the walls with a disk ``close_gaps_m`` across fills
   gaps in walls narrower than that (walls only grow);
3. laser spray: a morphological opening of the free space with a disk
   ``spray_width_m`` across turns free structures narrower than that into walls: the
   thin fans of rays that leak through doorways into unscanned rooms (free cells in a
   ray are bordered by unknown cells on both sides). Keep it below the robot's inflated
   diameter and nothing the robot could pass is removed;
4. pockets: 4-connected free regions smaller than ``min_free_region_m2`` become walls
   (the inside of a closed box, fragments of spray the opening cut off), so no task
   lands in a space nothing can reach;
5. unreachable space (off by default): with ``reachable_width_m`` > 0, only the free
   space a disk that wide reaches from the largest open area stays free: the cells
   within its radius of the largest 4-connected group of cells where it fits (exact
   Euclidean distances); the rest becomes walls: the tips of spray fans beyond a
   neck, rooms seen only through a half-closed door, alcoves and concave corners the
   disk cannot fill. Set it to the robot's inflated diameter plus a cell and the
   robot's free space in the world is one region.

Cropping: the world covers the bounding box of the cleaned free cells plus
``crop_margin_m`` of wall all round (None: the whole map), so the unknown expanse around
a small scan (Nav2's sandbox is 1.5 % free) does not become acres of solid wall.

Boxes: the cleaned wall cells are partitioned into rectangles
(:func:`~robot_nav.grid.rectangles.cover_with_rectangles`), one box each from the
floor to ``wall_height_m``, never one mesh (MuJoCo collides a mesh as its convex hull).
Box edges lie on cell edges, so the world rasterised at the map's resolution on a grid
aligned with the map's gives back the cleaned walls exactly (:func:`map_agreement`).
"""

from __future__ import annotations

import enum
import math
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage

from robot_nav.config.params import check, param
from robot_nav.errors import ParameterError, field_error
from robot_nav.grid.occupancy import CellClass, GridSpec, OccupancyGrid
from robot_nav.grid.rasterize import UNMAPPED_GROUP
from robot_nav.grid.rectangles import cover_with_rectangles
from robot_nav.grid.ros_map import RosMap, read_ros_map
from robot_nav.worlds.mjcf import Floor, number, numbers, world_xml
from robot_nav.worlds.params import FLOOR_MATERIALS


class UnknownAs(enum.StrEnum):
    """What unknown cells of a map become in the world."""

    WALL = "wall"
    FREE = "free"


@dataclass(frozen=True)
class MapImportParams:
    """How a map becomes a world; see the module docstring for each step. Defaults:
    unknown cells are walls, single-cell specks dropped, free structures narrower than
    0.3 m (rays) closed, no gap closing, free regions under 2 m2 filled, every free cell
    kept (no reachability filter), the world cropped to the free space plus 1 m, walls
    1.2 m high (above the scanner, low enough to see over in a render) on a concrete
    floor.
    Raises ParameterError naming the option."""

    unknown: UnknownAs = param(UnknownAs.WALL, doc="what unknown cells become: wall or free")
    min_speck_cells: int = param(2, min=0, doc="occupied specks of fewer cells are dropped")
    close_gaps_m: float = param(
        0.0, yaml="close_gaps", unit="m", min=0, doc="close gaps in walls narrower than this"
    )
    spray_width_m: float = param(
        0.3,
        yaml="spray_width",
        unit="m",
        min=0,
        doc="close free spray (rays through doorways) narrower than this",
    )
    min_free_region_m2: float = param(
        2.0, yaml="min_free_region", unit="m^2", min=0, doc="fill free regions smaller than this"
    )
    reachable_width_m: float = param(
        0.0, yaml="reachable_width", unit="m", min=0, doc="keep only the free space a disk this wide reaches"
    )
    crop_margin_m: float | None = param(
        1.0,
        yaml="crop_margin",
        unit="m",
        min=0,
        doc="crop to the free space plus this margin (None: no crop)",
    )
    wall_height_m: float = param(1.2, yaml="wall_height", unit="m", gt=0.2, doc="wall boxes' height")
    floor_material: str = param("concrete_floor", choices=FLOOR_MATERIALS, doc="the floor's material")
    unmapped: bool = param(
        False, doc="put the wall boxes in geom group 3: seen by the lidar and collided with, never mapped"
    )

    def __post_init__(self) -> None:
        """Raises ParameterError naming the field (:func:`~robot_nav.errors.field_error`;
        ``robot-nav import-map`` names the map file and the option) for a value its
        declaration refuses."""
        try:
            check(self)
        except ParameterError as exc:
            if exc.field != "wall_height_m":
                raise
            problem = f"{self.wall_height_m!r} m is below a scanner's height; use at least 0.2"
            raise field_error(type(self), "wall_height_m", problem) from None


@dataclass(frozen=True)
class CleaningCounts:
    """Cells each cleaning step changed: specks dropped (walls to free), gap, spray,
    pocket and unreachable cells added (free to walls)."""

    speck_cells: int
    gap_cells: int
    spray_cells: int
    pocket_cells: int
    unreachable_cells: int


@dataclass(frozen=True, eq=False)
class CleanedMap:
    """A map after cleaning and cropping: ``walls`` (bool, row 0 at the bottom) are the
    cells that become boxes, the map's cells ``window`` = (row0, col0, row1, col1)
    (half-open) of the whole map; ``counts`` what each cleaning step changed."""

    source: RosMap
    walls: np.ndarray
    window: tuple[int, int, int, int]
    counts: CleaningCounts

    @property
    def spec(self) -> GridSpec:
        """The window's grid in the map's unturned frame (see :class:`RosMap`)."""
        whole = self.source.grid.spec
        row0, col0, row1, col1 = self.window
        return GridSpec(
            row1 - row0,
            col1 - col0,
            whole.resolution_m,
            whole.origin_x_m + col0 * whole.resolution_m,
            whole.origin_y_m + row0 * whole.resolution_m,
        )

    def grid(self) -> OccupancyGrid:
        """The cleaned window as a grid in the map's frame (walls OCCUPIED, the rest FREE)."""
        return OccupancyGrid.from_masks(self.spec, self.walls)


def _disk(width_m: float, resolution_m: float) -> np.ndarray:
    """A digital disk the odd number of cells across nearest ``width_m`` (ties up; at
    least 3): the offsets within the radius plus half a cell, so the 3-cell disk is the
    3 x 3 square (a room's right-angled corners survive an opening with it)."""
    radius = max(1, math.floor((width_m / resolution_m - 1.0) / 2.0 + 0.5))
    offsets = np.arange(-radius, radius + 1)
    return offsets[:, None] ** 2 + offsets[None, :] ** 2 <= (radius + 0.5) ** 2


def _unreachable(walls: np.ndarray, resolution_m: float, radius_m: float) -> np.ndarray:
    """The free cells no disk of ``radius_m`` covers whose centre is in the largest
    4-connected group of cells where such a disk fits (its centre at least ``radius_m``
    from the near edge of every wall cell: the distance between cell centres less half a
    cell)."""
    free = ~walls
    if not free.any():
        return np.zeros_like(walls)
    clearance_m = ndimage.distance_transform_edt(free) * resolution_m - resolution_m / 2.0
    labels, count = ndimage.label(clearance_m >= radius_m)
    if count == 0:
        return free
    largest = 1 + int(np.argmax(np.bincount(labels.ravel())[1:]))
    reach_m = ndimage.distance_transform_edt(labels != largest) * resolution_m
    return free & (reach_m > radius_m + 1e-9)


def clean_map(ros_map: RosMap, params: MapImportParams | None = None) -> CleanedMap:
    """The wall cells of ``ros_map`` after the cleaning steps of the module docstring."""
    params = params or MapImportParams()
    cells = ros_map.grid.cells
    resolution_m = ros_map.grid.spec.resolution_m
    walls = cells == CellClass.OCCUPIED
    if UnknownAs(params.unknown) is UnknownAs.WALL:
        walls = walls | (cells == CellClass.UNKNOWN)
    speck_cells = gap_cells = spray_cells = pocket_cells = unreachable_cells = 0
    if params.min_speck_cells > 1:
        labels, _ = ndimage.label(walls, structure=np.ones((3, 3), dtype=bool))
        small = np.bincount(labels.ravel()) < params.min_speck_cells
        small[0] = False
        specks = small[labels]
        speck_cells = int(np.count_nonzero(specks))
        walls = walls & ~specks
    if params.close_gaps_m > 0.0:
        disk = _disk(params.close_gaps_m, resolution_m)
        pad = disk.shape[0]
        closed = ndimage.binary_closing(np.pad(walls, pad, mode="edge"), structure=disk)[pad:-pad, pad:-pad]
        gap_cells = int(np.count_nonzero(closed & ~walls))
        walls = walls | closed
    if params.spray_width_m > 0.0:
        free = ~walls
        opened = ndimage.binary_opening(free, structure=_disk(params.spray_width_m, resolution_m))
        spray = free & ~opened
        spray_cells = int(np.count_nonzero(spray))
        walls = walls | spray
    if params.min_free_region_m2 > 0.0:
        labels, _ = ndimage.label(~walls)
        small = np.bincount(labels.ravel()) * resolution_m**2 < params.min_free_region_m2
        small[0] = False
        pockets = small[labels]
        pocket_cells = int(np.count_nonzero(pockets))
        walls = walls | pockets
    if params.reachable_width_m > 0.0:
        unreachable = _unreachable(walls, resolution_m, params.reachable_width_m / 2.0)
        unreachable_cells = int(np.count_nonzero(unreachable))
        walls = walls | unreachable
    counts = CleaningCounts(speck_cells, gap_cells, spray_cells, pocket_cells, unreachable_cells)
    window = _window(walls, resolution_m, params.crop_margin_m)
    row0, col0, row1, col1 = window
    return CleanedMap(ros_map, np.ascontiguousarray(walls[row0:row1, col0:col1]), window, counts)


def _window(walls: np.ndarray, resolution_m: float, margin_m: float | None) -> tuple[int, int, int, int]:
    """The bounding box of the free cells grown by ``margin_m`` (whole cells, rounded
    up), within the map; the whole map when there is no margin or no free cell."""
    rows, cols = walls.shape
    free_rows, free_cols = np.nonzero(~walls)
    if margin_m is None or len(free_rows) == 0:
        return (0, 0, rows, cols)
    margin = math.ceil(margin_m / resolution_m - 1e-9)
    return (
        max(0, int(free_rows.min()) - margin),
        max(0, int(free_cols.min()) - margin),
        min(rows, int(free_rows.max()) + 1 + margin),
        min(cols, int(free_cols.max()) + 1 + margin),
    )


@dataclass(frozen=True, eq=False)
class ImportedMap:
    """A map as a world: the cleaned map, the rectangles of its walls (``(K, 4)`` of
    ``(row0, col0, row1, col1)``, half-open, map cells) and the MJCF text."""

    cleaned: CleanedMap
    rectangles: np.ndarray
    xml: str

    @property
    def box_count(self) -> int:
        """Wall boxes in the world."""
        return len(self.rectangles)


def _box_lines(
    cleaned: CleanedMap, rectangles: np.ndarray, height_m: float, unmapped: bool = False
) -> list[str]:
    """One box line per rectangle (window cells), in the map's frame relative to its
    origin corner when the map has a yaw (the boxes then sit in the turned body) and in
    world coordinates otherwise; with ``unmapped``, each in geom group
    :data:`~robot_nav.grid.rasterize.UNMAPPED_GROUP` (left off the map)."""
    ros_map = cleaned.source
    whole = ros_map.grid.spec
    resolution_m = whole.resolution_m
    turned = abs(ros_map.yaw_rad) > 1e-12
    base_x, base_y = (0.0, 0.0) if turned else (whole.origin_x_m, whole.origin_y_m)
    row0, col0 = cleaned.window[0], cleaned.window[1]
    boxes = np.asarray(rectangles, dtype=np.float64) + np.array([row0, col0, row0, col0])
    centre_x = base_x + 0.5 * (boxes[:, 1] + boxes[:, 3]) * resolution_m
    centre_y = base_y + 0.5 * (boxes[:, 0] + boxes[:, 2]) * resolution_m
    half_x = 0.5 * (boxes[:, 3] - boxes[:, 1]) * resolution_m
    half_y = 0.5 * (boxes[:, 2] - boxes[:, 0]) * resolution_m
    half_z = number(height_m / 2.0)
    group = f' group="{UNMAPPED_GROUP}"' if unmapped else ""
    return [
        f'<geom size="{numbers(sx, sy)} {half_z}" pos="{numbers(x, y)} {half_z}"{group}/>'
        for x, y, sx, sy in zip(
            centre_x.tolist(), centre_y.tolist(), half_x.tolist(), half_y.tolist(), strict=True
        )
    ]


def import_ros_map(
    yaml_path: str | Path, params: MapImportParams | None = None, header: Sequence[str] = ()
) -> ImportedMap:
    """Read, clean and convert the map ``yaml_path`` into an MJCF world (not written:
    save ``ImportedMap.xml`` where you like; the world is standalone). ``header`` lines
    open the file's leading comment (source, licence, command), followed by what the
    import did. Raises MapFormatError for a bad map, ParameterError for bad params."""
    params = params or MapImportParams()
    ros_map = read_ros_map(yaml_path)
    cleaned = clean_map(ros_map, params)
    rectangles = cover_with_rectangles(cleaned.walls)
    spec, window = ros_map.grid.spec, cleaned.spec
    turned = abs(ros_map.yaw_rad) > 1e-12
    shift = (spec.origin_x_m, spec.origin_y_m) if turned else (0.0, 0.0)
    floor = Floor(
        (
            window.origin_x_m - shift[0] + window.width_m / 2.0,
            window.origin_y_m - shift[1] + window.height_m / 2.0,
        ),
        (window.width_m / 2.0, window.height_m / 2.0),
        params.floor_material,
    )
    counts = cleaned.counts
    margin_text = "the whole map" if params.crop_margin_m is None else f"{number(params.crop_margin_m)} m"
    origin = numbers(spec.origin_x_m, spec.origin_y_m, ros_map.yaw_rad)
    group_text = f", geom group {UNMAPPED_GROUP}: seen by the lidar, never mapped" if params.unmapped else ""
    summary = " ".join(
        [
            f"Imported from {ros_map.path.name} ({spec.cols} x {spec.rows} cells of",
            f"{number(spec.resolution_m)} m,",
            f"origin [{origin}]) by robot_nav.worlds.import_map: unknown cells as",
            f"{UnknownAs(params.unknown).value}; specks under {params.min_speck_cells} cells dropped",
            f"({counts.speck_cells} cells), gaps under {number(params.close_gaps_m)} m closed",
            f"({counts.gap_cells}),",
            f"spray under {number(params.spray_width_m)} m closed ({counts.spray_cells}), free regions under",
            f"{number(params.min_free_region_m2)} m2 filled ({counts.pocket_cells}), space a",
            f"{number(params.reachable_width_m)} m disk cannot reach filled ({counts.unreachable_cells});",
            f"cropped to columns {cleaned.window[1]}-{cleaned.window[3]} and",
            f"rows {cleaned.window[0]}-{cleaned.window[2]} (the free space plus {margin_text});",
            f"{len(rectangles)} wall boxes {number(params.wall_height_m)} m high (class wall{group_text}).",
            "World coordinates are the map's.",
        ]
    )
    lines = [*(part for line in header for part in textwrap.wrap(line, 100)), *textwrap.wrap(summary, 100)]
    box_lines = [
        '<body name="walls" childclass="wall">',
        *(f"  {b}" for b in _box_lines(cleaned, rectangles, params.wall_height_m, params.unmapped)),
        "</body>",
    ]
    frame = (spec.origin_x_m, spec.origin_y_m, ros_map.yaw_rad) if turned else None
    name = ros_map.path.stem.replace(" ", "_")
    return ImportedMap(cleaned, rectangles, world_xml(name, lines, floor, box_lines, frame))


@dataclass(frozen=True)
class MapAgreement:
    """How a world's rasterised grid agrees with the cleaned map it was made from,
    compared at the world grid's cells whose centres fall on the map: ``compared_cells``
    cells, ``mismatched_cells`` of them of the other class (occupied vs wall), and
    ``interior_mismatches`` of those not beside a wall's edge in the map (the map cell
    under the centre and its 8 neighbours are all of one class)."""

    compared_cells: int
    mismatched_cells: int
    interior_mismatches: int

    @property
    def mismatched_fraction(self) -> float:
        """``mismatched_cells / compared_cells``."""
        return self.mismatched_cells / self.compared_cells if self.compared_cells else 0.0


def map_agreement(cleaned: CleanedMap, world_grid: OccupancyGrid) -> MapAgreement:
    """Compare ``world_grid`` (the world rasterised, in world coordinates) with the
    cleaned walls, through the map's pose: each world cell against the map cell under
    its centre. Rasterised with one test point per cell (``supersample = 1``), the two
    agree exactly whatever the yaw and the resolution (a box is a union of wall cells).
    Supersampling also marks cells a wall covers only in part, so those differ along
    wall edges; ``interior_mismatches`` counts any other difference."""
    ros_map = cleaned.source
    spec = cleaned.spec
    xs, ys = world_grid.spec.cell_centres()
    local = ros_map.world_to_map(np.column_stack([xs.ravel(), ys.ravel()]))
    cols = np.floor((local[:, 0] - spec.origin_x_m) / spec.resolution_m).astype(np.int64)
    rows = np.floor((local[:, 1] - spec.origin_y_m) / spec.resolution_m).astype(np.int64)
    on_map = (rows >= 0) & (rows < spec.rows) & (cols >= 0) & (cols < spec.cols)
    expected = cleaned.walls[rows[on_map], cols[on_map]]
    actual = world_grid.occupied.ravel()[on_map]
    mismatched = expected != actual
    solid = ndimage.minimum_filter(cleaned.walls, size=3, mode="nearest")
    hollow = ~ndimage.maximum_filter(cleaned.walls, size=3, mode="nearest")
    uniform = (solid | hollow)[rows[on_map], cols[on_map]]
    return MapAgreement(
        compared_cells=int(np.count_nonzero(on_map)),
        mismatched_cells=int(np.count_nonzero(mismatched)),
        interior_mismatches=int(np.count_nonzero(mismatched & uniform)),
    )
