"""Exactness of the vertical-line shape tests against MuJoCo's ray casting, for random
shapes, sizes and rotations."""

import mujoco
import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from robot_nav.grid.occupancy import GridSpec
from robot_nav.grid.rasterize import HeightBand, geom_shape, rasterize_shapes
from robot_nav.grid.shapes import dilated, surface_points, vertical_hits

BAND = HeightBand(0.05, 0.3)
TYPES = ["box", "sphere", "ellipsoid", "cylinder", "capsule"]


def _model(kind: str, size: list[float], quat: list[float], z: float) -> tuple[mujoco.MjModel, mujoco.MjData]:
    size_text = " ".join(f"{v:.4f}" for v in size)
    quat_text = " ".join(f"{v:.6f}" for v in quat)
    xml = (
        f"<mujoco><worldbody><geom type='{kind}' size='{size_text}' pos='0.013 -0.021 {z:.4f}' "
        f"quat='{quat_text}'/></worldbody></mujoco>"
    )
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def _ray_interval_hits(model, data, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    hits = np.zeros(xs.shape, dtype=bool)
    pos, mat, size, kind = data.geom_xpos[0], data.geom_xmat[0], model.geom_size[0], model.geom_type[0]
    for index, (x, y) in enumerate(zip(xs, ys, strict=True)):
        down = mujoco.mju_rayGeom(pos, mat, size, np.array([x, y, 10.0]), np.array([0.0, 0.0, -1.0]), kind)
        up = mujoco.mju_rayGeom(pos, mat, size, np.array([x, y, -10.0]), np.array([0.0, 0.0, 1.0]), kind)
        if down >= 0 and up >= 0:
            top, bottom = 10.0 - down, -10.0 + up
            hits[index] = max(bottom, BAND.z_low_m) <= min(top, BAND.z_high_m)
    return hits


quaternions = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.2)


@settings(max_examples=60, deadline=None)
@given(
    st.sampled_from(TYPES),
    st.lists(st.floats(0.03, 0.4), min_size=3, max_size=3),
    quaternions,
    st.floats(-0.2, 0.6),
)
def test_vertical_hits_match_ray_casting(kind, size, quat, z) -> None:
    model, data = _model(kind, size, quat, z)
    shape = geom_shape(model, data, 0)
    heights = surface_points(shape)[:, 2]
    # a face lying in a band plane touches it everywhere: either rounding is right there
    assume(
        all(
            abs(h - plane) > 1e-6
            for h in (heights.min(), heights.max())
            for plane in (BAND.z_low_m, BAND.z_high_m)
        )
    )
    spec = GridSpec(40, 40, 0.025, -0.5, -0.5)
    xs, ys = spec.cell_centres()
    ours = vertical_hits(shape, xs.ravel(), ys.ravel(), BAND.z_low_m, BAND.z_high_m)
    rays = _ray_interval_hits(model, data, xs.ravel(), ys.ravel())
    # cells within a hair of a boundary may round either way
    assert np.count_nonzero(ours != rays) <= max(2, int(0.01 * rays.sum()))
    grid = rasterize_shapes([shape], spec, BAND)
    assert np.array_equal(grid.occupied.ravel(), ours)


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(TYPES), st.lists(st.floats(0.03, 0.4), min_size=3, max_size=3), quaternions)
def test_dilated_shape_contains_the_shape_grown_by_the_distance(kind, size, quat) -> None:
    model, data = _model(kind, size, quat, 0.2)
    shape = geom_shape(model, data, 0)
    grown = dilated(shape, 0.05)
    points = surface_points(shape)
    rng = np.random.default_rng(0)
    directions = rng.normal(size=points.shape)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    pushed = points + 0.049 * directions
    # every point within 0.049 m of the surface lies on a vertical line that meets the grown shape
    hits = vertical_hits(grown, pushed[:, 0], pushed[:, 1], pushed[:, 2] - 1e-9, pushed[:, 2] + 1e-9)
    assert hits.all()


@settings(max_examples=30, deadline=None)
@given(st.lists(st.lists(st.floats(-0.3, 0.3), min_size=3, max_size=3), min_size=5, max_size=12), quaternions)
def test_dilated_mesh_contains_the_mesh_grown_by_the_distance(vertices, quat) -> None:
    points = np.array(vertices)
    if np.linalg.matrix_rank(points - points.mean(axis=0)) < 3:
        return  # MuJoCo needs a mesh with volume
    vertex_text = " ".join(f"{v:.5f}" for v in points.ravel())
    quat_text = " ".join(f"{v:.6f}" for v in quat)
    xml = (
        f"<mujoco><asset><mesh name='m' vertex='{vertex_text}'/></asset><worldbody>"
        f"<geom type='mesh' mesh='m' pos='0 0 0.5' quat='{quat_text}'/></worldbody></mujoco>"
    )
    try:
        model = mujoco.MjModel.from_xml_string(xml)
    except ValueError:
        return  # degenerate hull rejected by MuJoCo
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    shape = geom_shape(model, data, 0)
    grown = dilated(shape, 0.05)
    directions = np.random.default_rng(1).normal(size=shape.vertices.shape)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    pushed = shape.vertices + 0.049 * directions
    for x, y, z in pushed:
        assert vertical_hits(grown, np.array([x]), np.array([y]), z - 1e-9, z + 1e-9).all()
