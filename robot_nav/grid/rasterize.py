"""Rasterising a compiled MuJoCo model into an occupancy grid.

Every geom that is not part of the robot, is not a floor (plane) and is not in the
unmapped geom group meets the grid wherever the vertical line through a cell centre
meets it within the robot's height band; see :mod:`robot_nav.grid.shapes`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from robot_nav.errors import SceneError
from robot_nav.grid.occupancy import GridSpec, OccupancyGrid
from robot_nav.grid.shapes import Shape, ShapeType, surface_points, vertical_hits

UNMAPPED_GROUP = 3
"""Geoms in this MuJoCo geom group are left off the grid (obstacles hidden from the map)."""


@dataclass(frozen=True)
class HeightBand:
    """Heights (world z, metres) an obstacle must reach into to block the robot."""

    z_low_m: float
    z_high_m: float

    def __post_init__(self) -> None:
        if not self.z_low_m < self.z_high_m:
            raise SceneError(f"height band needs z_low < z_high, got {self.z_low_m} and {self.z_high_m}")


@dataclass(frozen=True)
class RasterParams:
    """Grid resolution, the free border added around the scene's extent, and
    supersampling: each cell is tested at ``supersample`` x ``supersample`` evenly spaced
    points (its sub-cell centres) and is occupied if any point is, so obstacles thinner
    than a cell (chair legs) are not lost between cell centres. ``supersample = 1``
    tests the cell centre only."""

    resolution_m: float = 0.05
    border_m: float = 0.5
    supersample: int = 3

    def __post_init__(self) -> None:
        if self.supersample < 1:
            raise SceneError(f"supersample must be >= 1, got {self.supersample}")


def geom_shape(model: mujoco.MjModel, data: mujoco.MjData, geom_id: int) -> Shape:
    """The world-frame shape of one geom (``mj_forward`` must have run)."""
    shape_type = ShapeType(int(model.geom_type[geom_id]))
    rotation = data.geom_xmat[geom_id].reshape(3, 3).copy()
    position = data.geom_xpos[geom_id].copy()
    vertices = None
    if shape_type is ShapeType.MESH:
        mesh_id = int(model.geom_dataid[geom_id])
        start = int(model.mesh_vertadr[mesh_id])
        local = model.mesh_vert[start : start + int(model.mesh_vertnum[mesh_id])].astype(np.float64)
        vertices = position + local @ rotation.T
    name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, geom_id) or f"geom {geom_id}"
    return Shape(name, shape_type, position, rotation, model.geom_size[geom_id].copy(), vertices)


def obstacle_geoms(
    model: mujoco.MjModel, excluded_bodies: Iterable[int], include_unmapped: bool = False
) -> list[int]:
    """Ids of geoms that are obstacles: not in an excluded body, not a plane, and (unless
    ``include_unmapped``) not in the unmapped group."""
    excluded = set(excluded_bodies)
    geoms = []
    for geom_id in range(model.ngeom):
        if int(model.geom_bodyid[geom_id]) in excluded:
            continue
        if int(model.geom_type[geom_id]) == ShapeType.PLANE:
            continue
        if not include_unmapped and int(model.geom_group[geom_id]) == UNMAPPED_GROUP:
            continue
        geoms.append(geom_id)
    return geoms


def _check_mappable(shape: Shape) -> None:
    if shape.shape_type in (ShapeType.PLANE, ShapeType.HFIELD) or shape.shape_type > ShapeType.MESH:
        raise SceneError(
            f"geom {shape.name!r}: type {shape.shape_type.name.lower()} cannot be rasterised; "
            f"use a box, cylinder, capsule, sphere, ellipsoid or mesh, or put it in group {UNMAPPED_GROUP}"
        )


def model_extent(
    model: mujoco.MjModel, data: mujoco.MjData, excluded_bodies: Iterable[int] = ()
) -> tuple[float, float, float, float]:
    """(x_min, y_min, x_max, y_max) of the scene: every geom but infinite planes and the
    geoms of ``excluded_bodies`` (unmapped geoms included, so hidden obstacles lie on the
    map), and the rectangle of every plane with a finite size (the floor)."""
    excluded = set(excluded_bodies)
    shapes = [
        geom_shape(model, data, g)
        for g in range(model.ngeom)
        if int(model.geom_type[g]) != ShapeType.PLANE and int(model.geom_bodyid[g]) not in excluded
    ]
    points = [surface_points(s)[:, :2] for s in shapes]
    for g in range(model.ngeom):
        half_x, half_y = float(model.geom_size[g][0]), float(model.geom_size[g][1])
        if int(model.geom_type[g]) == ShapeType.PLANE and half_x > 0 and half_y > 0:
            corners = np.array([[sx * half_x, sy * half_y, 0.0] for sx in (-1, 1) for sy in (-1, 1)])
            rotation = data.geom_xmat[g].reshape(3, 3)
            points.append((data.geom_xpos[g] + corners @ rotation.T)[:, :2])
    if not points:
        raise SceneError("the scene has no geoms to map")
    stacked = np.concatenate(points)
    return (
        float(stacked[:, 0].min()),
        float(stacked[:, 1].min()),
        float(stacked[:, 0].max()),
        float(stacked[:, 1].max()),
    )


def grid_spec_for(extent: tuple[float, float, float, float], params: RasterParams) -> GridSpec:
    """A grid covering ``extent`` plus the border, its origin on a multiple of the
    resolution so cell edges fall on round coordinates."""
    res = params.resolution_m
    x0 = math.floor((extent[0] - params.border_m) / res) * res
    y0 = math.floor((extent[1] - params.border_m) / res) * res
    cols = math.ceil((extent[2] + params.border_m - x0) / res)
    rows = math.ceil((extent[3] + params.border_m - y0) / res)
    return GridSpec(rows, cols, res, x0, y0)


def rasterize_shapes(
    shapes: Sequence[Shape], spec: GridSpec, band: HeightBand, supersample: int = 1
) -> OccupancyGrid:
    """Mark every cell with a test point whose vertical line meets a shape inside the
    band; the test points are the centres of the cell's ``supersample`` squared
    sub-cells (the cell centre alone when 1)."""
    if supersample > 1:
        fine_spec = GridSpec(
            spec.rows * supersample,
            spec.cols * supersample,
            spec.resolution_m / supersample,
            spec.origin_x_m,
            spec.origin_y_m,
        )
        fine = rasterize_shapes(shapes, fine_spec, band).occupied
        coarse = np.asarray(fine.reshape(spec.rows, supersample, spec.cols, supersample).any(axis=(1, 3)))
        return OccupancyGrid.from_masks(spec, coarse)
    occupied = np.zeros(spec.shape, dtype=bool)
    res = spec.resolution_m
    for shape in shapes:
        _check_mappable(shape)
        points = surface_points(shape)
        if points[:, 2].max() < band.z_low_m or points[:, 2].min() > band.z_high_m:
            continue
        col0 = max(0, math.floor((points[:, 0].min() - spec.origin_x_m) / res))
        col1 = min(spec.cols, math.ceil((points[:, 0].max() - spec.origin_x_m) / res) + 1)
        row0 = max(0, math.floor((points[:, 1].min() - spec.origin_y_m) / res))
        row1 = min(spec.rows, math.ceil((points[:, 1].max() - spec.origin_y_m) / res) + 1)
        if col0 >= col1 or row0 >= row1:
            continue
        xs = spec.origin_x_m + (np.arange(col0, col1) + 0.5) * res
        ys = spec.origin_y_m + (np.arange(row0, row1) + 0.5) * res
        grid_x, grid_y = np.meshgrid(xs, ys)
        hits = vertical_hits(shape, grid_x.ravel(), grid_y.ravel(), band.z_low_m, band.z_high_m)
        occupied[row0:row1, col0:col1] |= hits.reshape(grid_x.shape)
    return OccupancyGrid.from_masks(spec, occupied)


def rasterize_model(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    band: HeightBand,
    excluded_bodies: Iterable[int] = (),
    params: RasterParams | None = None,
) -> OccupancyGrid:
    """The occupancy grid of a compiled model in its current state.

    The grid spans the whole scene but the excluded bodies (see :func:`model_extent`)
    plus ``params.border_m``. Raises SceneError for a geom type that cannot be mapped.
    """
    params = params or RasterParams()
    excluded = list(excluded_bodies)
    spec = grid_spec_for(model_extent(model, data, excluded), params)
    mapped = [geom_shape(model, data, g) for g in obstacle_geoms(model, excluded)]
    return rasterize_shapes(mapped, spec, band, params.supersample)
