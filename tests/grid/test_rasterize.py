"""The rasteriser against MuJoCo's own ray casting, and the properties scenes rely on."""

from pathlib import Path

import mujoco
import numpy as np
import pytest

from robot_nav.grid.rasterize import HeightBand, RasterParams, rasterize_model
from tests.helpers import REPO_ROOT

SCENES = sorted((REPO_ROOT / "assets" / "scenes").glob("*.xml"))
SCENES = [s for s in SCENES if s.name != "common.xml"]
BAND = HeightBand(0.01, 0.19)
DOWN = np.array([0.0, 0.0, -1.0])


def _compiled(xml_path: Path):
    model = mujoco.MjModel.from_xml_path(str(xml_path))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def ray_grid(model, data, xs: np.ndarray, ys: np.ndarray, band: HeightBand) -> np.ndarray:
    """Occupancy from MuJoCo's own ray casting: for every mapped geom and every cell centre
    within its bounding radius, one ray straight down from above and one straight up from
    below give the top and bottom of the (convex) geom on that vertical line; the cell is
    occupied if that interval meets the band."""
    occupied = np.zeros(xs.shape, dtype=bool)
    up = np.array([0.0, 0.0, 1.0])
    for gid in range(model.ngeom):
        if model.geom_type[gid] == mujoco.mjtGeom.mjGEOM_PLANE or model.geom_group[gid] == 3:
            continue
        centre, radius = data.geom_xpos[gid], float(model.geom_rbound[gid])
        near = np.argwhere((np.abs(xs - centre[0]) <= radius) & (np.abs(ys - centre[1]) <= radius))
        above, below = centre[2] + radius + 1.0, centre[2] - radius - 1.0
        for row, col in near:
            x, y = xs[row, col], ys[row, col]
            if model.geom_type[gid] == mujoco.mjtGeom.mjGEOM_MESH:
                down_hit = mujoco.mj_rayMesh(model, data, gid, np.array([x, y, above]), DOWN)
                up_hit = mujoco.mj_rayMesh(model, data, gid, np.array([x, y, below]), up)
            else:
                pos, mat, size = data.geom_xpos[gid], data.geom_xmat[gid], model.geom_size[gid]
                down_hit = mujoco.mju_rayGeom(
                    pos, mat, size, np.array([x, y, above]), DOWN, model.geom_type[gid]
                )
                up_hit = mujoco.mju_rayGeom(pos, mat, size, np.array([x, y, below]), up, model.geom_type[gid])
            if down_hit < 0 or up_hit < 0:
                continue
            top, bottom = above - down_hit, below + up_hit
            if max(bottom, band.z_low_m) <= min(top, band.z_high_m):
                occupied[row, col] = True
    return occupied


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@pytest.mark.parametrize("scene", SCENES, ids=[s.stem for s in SCENES])
def test_rasteriser_matches_ray_casting_on_asset_scenes(scene: Path) -> None:
    model, data = _compiled(scene)
    grid = rasterize_model(model, data, BAND, params=RasterParams(resolution_m=0.1, supersample=1))
    xs, ys = grid.spec.cell_centres()
    rays = ray_grid(model, data, xs, ys, BAND)
    mismatch = np.argwhere(rays != grid.occupied)
    assert len(mismatch) == 0, f"{len(mismatch)} cells differ, e.g. row/col {mismatch[:5].tolist()}"
    assert grid.occupied.any()


TABLE = """
<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="table" pos="1 1 0" euler="0 0 0.4">
      <geom name="top" type="box" size="0.6 0.4 0.02" pos="0 0 0.75"/>
      <geom name="leg_a" type="cylinder" size="0.02 0.36" pos="0.55 0.35 0.36"/>
      <geom name="leg_b" type="cylinder" size="0.02 0.36" pos="-0.55 -0.35 0.36"/>
    </body>
    <geom name="hidden" type="box" size="0.3 0.3 0.3" pos="3 3 0.3" group="3"/>
    <geom name="rug" type="box" size="0.5 0.5 0.004" pos="3 1 0.004"/>
    <geom name="lying" type="capsule" size="0.05" fromto="0.6 2.7 0.1 1.4 3.3 0.1"/>
    <geom name="ball" type="ellipsoid" size="0.2 0.1 0.3" pos="2 2 0.25"/>
  </worldbody>
</mujoco>
"""


def test_table_legs_block_and_space_under_the_top_is_free() -> None:
    model = mujoco.MjModel.from_xml_string(TABLE)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    grid = rasterize_model(model, data, BAND, params=RasterParams(resolution_m=0.02))
    spec = grid.spec
    rotation = np.array([[np.cos(0.4), -np.sin(0.4)], [np.sin(0.4), np.cos(0.4)]])
    for leg in ([0.55, 0.35], [-0.55, -0.35]):
        x, y = np.array([1.0, 1.0]) + rotation @ leg
        assert grid.occupied[spec.world_to_cell(x, y)], "thin table leg missing"
    assert not grid.occupied[spec.world_to_cell(1.0, 1.0)], "space under the table top must be free"
    assert not grid.occupied[spec.world_to_cell(3.0, 3.0)], "group-3 geoms are unmapped"
    assert not grid.occupied[spec.world_to_cell(3.0, 1.0)], "a rug below the band is not an obstacle"
    assert grid.occupied[spec.world_to_cell(2.0, 2.0)]
    # the lying capsule covers its axis, not the floor beside it
    assert grid.occupied[spec.world_to_cell(0.8, 2.85)] and grid.occupied[spec.world_to_cell(1.0, 3.0)]
    assert not grid.occupied[spec.world_to_cell(1.0, 2.7)]
    # the hidden box still counts for the grid's extent (it lies on the map's area)
    assert spec.origin_x_m + spec.width_m >= 3.3


def test_supersampling_keeps_thin_obstacles_and_contains_centre_sampling() -> None:
    xml = '<mujoco><worldbody><geom type="box" size="0.008 0.5 0.3" pos="0.537 0 0.3"/></worldbody></mujoco>'
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    centre = rasterize_model(model, data, BAND, params=RasterParams(0.05, 0.5, supersample=1))
    fine = rasterize_model(model, data, BAND, params=RasterParams(0.05, 0.5, supersample=4))
    assert not centre.occupied.any()  # 1.6 cm thick: between two cell centres
    assert fine.occupied.any()
    assert np.all(fine.occupied | ~centre.occupied)
