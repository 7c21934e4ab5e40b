"""Unmapped clutter: boxes scattered in the free space of a building and left off the map.

A world with ``unmapped: {count, size, seed}`` gets ``count`` static boxes in MuJoCo geom
group :data:`~robot_nav.grid.rasterize.UNMAPPED_GROUP`: the robot collides with them and
the proximity guard and sensors see them, but the rasterised map (``World.grid``) does
not. ``World.known_grid`` is the map with them, on which sweeps draw their tasks, so
every task stays solvable with the boxes on the map.

Placement (:func:`scatter_boxes`) is deterministic: the same grid and settings give the
same boxes. Each box's sides and height are drawn uniformly from ``size_m``, its yaw
uniformly in [0, pi), and its centre uniformly among the cell centres where it fits:

* inside the building: the centre is a FREE cell of a free region that does not reach
  the grid's edge (the notion of :func:`robot_nav.grid.regions.inside_building`, so no
  box lands in the free strip outside the outer walls);
* clear of the map: no OCCUPIED or UNKNOWN cell centre within the box's half diagonal
  plus one cell of its centre, so every cell under the box is FREE or INFLATED;
* clear of the other boxes: centres at least the sum of their half diagonals plus one
  cell apart, so boxes never overlap.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from robot_nav.errors import field_error
from robot_nav.grid.distance_transform import distance_to_mask
from robot_nav.grid.inflate import InflatedGrid, inflate
from robot_nav.grid.occupancy import CellClass, OccupancyGrid
from robot_nav.grid.rasterize import UNMAPPED_GROUP, HeightBand, RasterParams, geom_shape, rasterize_shapes
from robot_nav.grid.regions import inside_building
from robot_nav.grid.shapes import ShapeType
from robot_nav.settings import UnmappedSettings, WorldSettings
from robot_nav.sim.scene import ComposedScene, compose_scene

BOX_NAME_PREFIX = "unmapped_box_"
"""Box ``i`` is the geom ``unmapped_box_<i>`` of the composed model."""

BOX_RGBA = (1.0, 0.35, 0.0, 1.0)
"""The boxes' colour: the bundled scenes' ``hidden_obstacle`` orange (a user scene may
lack that material, so the colour is set directly)."""

BOX_CONTYPE = 1
BOX_CONAFFINITY = 1
"""MuJoCo's default collision bits, those of the bundled scenes and robot: the robot
collides with the boxes."""

MAX_ATTEMPTS = 20
"""Placements started afresh (with the generator running on) before giving up: boxes are
placed one by one, and an unlucky early box can leave no room for a later one."""


@dataclass(frozen=True)
class UnmappedBox:
    """A box standing on the floor: centre (``x_m``, ``y_m``), turned by ``yaw_rad`` about
    the vertical, with full side lengths ``size_m`` = (x side, y side, height)."""

    x_m: float
    y_m: float
    yaw_rad: float
    size_m: tuple[float, float, float]

    @property
    def half_diagonal_m(self) -> float:
        """Distance from the centre to a corner of the footprint."""
        return 0.5 * math.hypot(self.size_m[0], self.size_m[1])

    def footprint_xy_m(self) -> np.ndarray:
        """The footprint's corners, (4, 2) world (x, y), counter-clockwise."""
        half_x, half_y = 0.5 * self.size_m[0], 0.5 * self.size_m[1]
        local = np.array([[-half_x, -half_y], [half_x, -half_y], [half_x, half_y], [-half_x, half_y]])
        cos_yaw, sin_yaw = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        rotation = np.array([[cos_yaw, -sin_yaw], [sin_yaw, cos_yaw]])
        return local @ rotation.T + np.array([self.x_m, self.y_m])


def _blocked_distance_m(grid: InflatedGrid) -> np.ndarray:
    """Distance from every cell centre to the nearest OCCUPIED or UNKNOWN cell centre."""
    unknown = grid.classes == CellClass.UNKNOWN
    if not unknown.any():
        return grid.clearance_m
    blocked = unknown | (grid.classes == CellClass.OCCUPIED)
    return distance_to_mask(blocked) * grid.spec.resolution_m


def _place(
    rng: np.random.Generator,
    points_m: np.ndarray,
    room_m: np.ndarray,
    settings: UnmappedSettings,
    cell_m: float,
) -> tuple[UnmappedBox, ...] | None:
    """One placement attempt over the candidate centres ``points_m`` (room_m: their
    distance to the nearest blocked cell centre): the boxes, or None when one found no
    room."""
    low_m, high_m = settings.size_m
    boxes: list[UnmappedBox] = []
    # per candidate: distance to the nearest placed box's footprint circle
    gap_m = np.full(len(points_m), np.inf)
    for _ in range(settings.count):
        sides = rng.uniform(low_m, high_m, size=3)
        yaw_rad = float(rng.uniform(0.0, math.pi))
        reach_m = 0.5 * math.hypot(sides[0], sides[1])
        choices = np.flatnonzero((room_m >= reach_m + cell_m) & (gap_m >= reach_m + cell_m))
        if len(choices) == 0:
            return None
        centre = points_m[choices[rng.integers(len(choices))]]
        box = UnmappedBox(
            float(centre[0]), float(centre[1]), yaw_rad, (float(sides[0]), float(sides[1]), float(sides[2]))
        )
        boxes.append(box)
        offsets = points_m - centre
        gap_m = np.minimum(gap_m, np.sqrt(np.einsum("ij,ij->i", offsets, offsets)) - reach_m)
    return tuple(boxes)


def scatter_boxes(grid: InflatedGrid, settings: UnmappedSettings) -> tuple[UnmappedBox, ...]:
    """``settings.count`` boxes in the free space inside the building on ``grid`` (see the
    module docstring for the promises), drawn from ``numpy.random.default_rng(
    settings.seed)``: the same grid and settings give the same boxes.

    Raises ParameterError naming the key ``unmapped.count`` when the boxes do not fit
    after :data:`MAX_ATTEMPTS` placements (the scenario and sweep runners turn it into a
    ScenarioError naming the file, as for every ParameterError of a world).
    """
    if settings.count <= 0:
        return ()
    cell_m = grid.spec.resolution_m
    rows, cols = np.nonzero(inside_building(grid))
    cells = np.column_stack([rows, cols]).astype(np.int64)
    points_m = grid.spec.cells_to_world(cells)
    room_m = _blocked_distance_m(grid)[rows, cols]
    # only cells where the smallest box fits can ever take one
    smallest_m = 0.5 * math.hypot(settings.size_m[0], settings.size_m[0]) + cell_m
    keep = room_m >= smallest_m
    points_m, room_m = points_m[keep], room_m[keep]
    rng = np.random.default_rng(settings.seed)
    for _ in range(MAX_ATTEMPTS):
        boxes = _place(rng, points_m, room_m, settings, cell_m)
        if boxes is not None:
            return boxes
    low_m, high_m = settings.size_m
    raise field_error(
        UnmappedSettings,
        "count",
        f"could not place {settings.count} boxes of {low_m}-{high_m} m in the free space inside the "
        f"building in {MAX_ATTEMPTS} tries; lower count or size_m",
    )


def add_boxes(spec: mujoco.MjSpec, boxes: Sequence[UnmappedBox]) -> None:
    """Add each box to ``spec``'s worldbody as a static box geom ``unmapped_box_<i>`` in
    group :data:`UNMAPPED_GROUP`, standing on the floor (z = height / 2), coloured
    :data:`BOX_RGBA` and colliding with the robot (:data:`BOX_CONTYPE`,
    :data:`BOX_CONAFFINITY`)."""
    for index, box in enumerate(boxes):
        half_yaw = box.yaw_rad / 2.0
        spec.worldbody.add_geom(
            name=f"{BOX_NAME_PREFIX}{index}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[0.5 * box.size_m[0], 0.5 * box.size_m[1], 0.5 * box.size_m[2]],
            pos=[box.x_m, box.y_m, 0.5 * box.size_m[2]],
            quat=[math.cos(half_yaw), 0.0, 0.0, math.sin(half_yaw)],
            group=UNMAPPED_GROUP,
            rgba=list(BOX_RGBA),
            contype=BOX_CONTYPE,
            conaffinity=BOX_CONAFFINITY,
        )


_MAPPABLE = frozenset(t for t in ShapeType if t not in (ShapeType.PLANE, ShapeType.HFIELD))


def known_occupancy(
    scene: ComposedScene, data: mujoco.MjData, band: HeightBand, occupancy: OccupancyGrid, supersample: int
) -> OccupancyGrid:
    """``occupancy`` (the rasterised map) with every unmapped geom of the scene added
    (group :data:`UNMAPPED_GROUP`, not the robot's; planes, height fields and other
    shapes that cannot be rasterised are skipped): ``occupancy`` itself when the scene
    has none."""
    model = scene.model
    hidden = [
        g
        for g in np.flatnonzero(model.geom_group == UNMAPPED_GROUP).tolist()
        if int(model.geom_bodyid[g]) not in scene.robot.body_ids and int(model.geom_type[g]) in _MAPPABLE
    ]
    if not hidden:
        return occupancy
    shapes = [geom_shape(model, data, g) for g in hidden]
    added = rasterize_shapes(shapes, occupancy.spec, band, supersample).occupied
    return OccupancyGrid.from_masks(
        occupancy.spec, occupancy.occupied | added, occupancy.cells == CellClass.UNKNOWN
    )


@dataclass(frozen=True, eq=False)
class Clutter:
    """A world's scene with its unmapped boxes: the composed scene and its data (those
    given when there are no boxes), the boxes, and the known grid (the map with every
    unmapped geom on it, inflated like the map)."""

    scene: ComposedScene
    data: mujoco.MjData
    boxes: tuple[UnmappedBox, ...]
    known_grid: InflatedGrid


def scatter_clutter(
    settings: WorldSettings,
    scene: ComposedScene,
    data: mujoco.MjData,
    band: HeightBand,
    occupancy: OccupancyGrid,
    grid: InflatedGrid,
    edit_scene: Callable[[mujoco.MjSpec], None] | None = None,
) -> Clutter:
    """Scatter ``settings.unmapped`` boxes over a world's scene.

    ``scene`` is the world's scene composed without boxes (robot at the origin),
    ``occupancy`` its rasterised map and ``grid`` that map inflated. The boxes are placed
    on the grid with the scene's own unmapped geoms added (so they overlap none), the
    scene is composed again with them (a new model and MjData; body and robot geom ids
    are unchanged, the boxes being worldbody geoms) and the known grid is the map with
    the scene's unmapped geoms and the boxes on it, inflated by ``grid.radius_m``. With no
    boxes asked for, ``scene`` and ``data`` come back as given and the known grid is
    ``grid`` itself when the scene has no unmapped geom. ``edit_scene`` is the world's
    own edit of the scene (its people, whose geoms are in no mapped group), made again
    when the boxes are added.

    Raises ParameterError (naming ``unmapped.count``) when the boxes do not fit,
    SceneError when the scene cannot be composed with them (a geom of the scene already
    named ``unmapped_box_<i>``).
    """
    supersample = RasterParams(settings.grid.resolution_m, settings.grid.border_m).supersample
    known = known_occupancy(scene, data, band, occupancy, supersample)
    known_grid = grid if known is occupancy else inflate(known, grid.radius_m)
    unmapped = settings.unmapped
    if unmapped is None or unmapped.count <= 0:
        return Clutter(scene, data, (), known_grid)
    boxes = scatter_boxes(known_grid, unmapped)

    def edit(spec: mujoco.MjSpec) -> None:
        add_boxes(spec, boxes)
        if edit_scene is not None:
            edit_scene(spec)

    scene = compose_scene(settings.scene, settings.robot, edit)
    data = scene.new_data()
    known_grid = inflate(known_occupancy(scene, data, band, occupancy, supersample), grid.radius_m)
    return Clutter(scene, data, boxes, known_grid)
