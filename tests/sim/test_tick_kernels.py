"""The per-tick shortcuts (issue 20) return exactly what the code they replaced returned
(kept as oracles in ``tests/oracles/``): the compiled path projection against the numpy
searchsorted and projection, the guard's travel bounds from one read of the velocity
against the robot's speed readings, the compiled stability check against numpy's sums, and the
lidar's compiled readings against its numpy ones."""

from __future__ import annotations

import math

import mujoco
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.geometry.path import advance_on_path, arc_lengths
from robot_nav.scenario import load_scenario
from robot_nav.sensors.lidar import finish_ranges
from robot_nav.sim.monitors import StabilityMonitor
from robot_nav.sim.world import build_world
from tests.helpers import REPO_ROOT
from tests.oracles.guard import robot_travel_m
from tests.oracles.lidar import numpy_ranges
from tests.oracles.path import numpy_advance

FREE_BODY = "<mujoco><worldbody><body><freejoint/><geom size='0.1'/></body></worldbody></mujoco>"


@settings(max_examples=200, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    vertices=st.integers(2, 30),
    search_m=st.floats(0.0, 5.0),
    repeat_vertices=st.booleans(),
)
def test_advance_on_path_matches_searchsorted_and_projection(
    seed: int, vertices: int, search_m: float, repeat_vertices: bool
) -> None:
    rng = np.random.default_rng(seed)
    points = np.cumsum(rng.normal(0.0, 0.5, (vertices, 2)), axis=0)
    if repeat_vertices:  # zero-length segments: equal cumulative lengths, ties in searchsorted
        points[rng.integers(vertices)] = points[0]
    cumulative = arc_lengths(points)
    for _ in range(20):
        segment = int(rng.integers(vertices - 1))
        x_m, y_m = rng.normal(points.mean(axis=0), 1.0)
        assert advance_on_path(points, cumulative, segment, x_m, y_m, search_m) == numpy_advance(
            points, cumulative, segment, x_m, y_m, search_m
        )


def test_the_guards_travel_bounds_are_the_robots_speed_readings() -> None:
    scenario = load_scenario(REPO_ROOT / "scenarios" / "apartment_living_to_study.yaml")
    world = build_world(scenario.world)
    world.reset(scenario.start)
    data, guard = world.data, world.guard
    address = world.robot.dof_address
    rng = np.random.default_rng(0)
    for _ in range(200):
        data.qvel[address : address + 6] = rng.normal(0.0, 1.0, 6) * rng.choice([1e-6, 1.0, 30.0])
        base_m, whole_m = guard.travels_m(data)
        assert base_m == robot_travel_m(world.robot, data, guard.tick_s, whole_robot=False)
        assert whole_m == robot_travel_m(world.robot, data, guard.tick_s, whole_robot=True)
        assert (guard.travel_m(data, whole_robot=False), guard.travel_m(data)) == (base_m, whole_m)


def test_stability_sums_fall_back_to_numpy_near_overflow() -> None:
    model = mujoco.MjModel.from_xml_string(FREE_BODY)
    data = mujoco.MjData(model)
    monitor = StabilityMonitor()
    data.qvel[:] = [1.0, -2.0, 3.5, 0.0, 0.5, -0.25]
    assert monitor.problem(data) is None
    for bad in (math.nan, math.inf, -math.inf):
        data.qvel[1] = bad
        assert monitor.problem(data) == "non-finite state at t = 0.000 s"
    data.qvel[1] = -2.0
    assert monitor.problem(data) is None
    data.warning[mujoco.mjtWarning.mjWARN_BADQVEL].number += 1  # a new warning is counted
    assert (monitor.problem(data) or "").startswith("MuJoCo warning mjWARN_BADQVEL")
    assert monitor.problem(data) is None  # once
    data.qvel[:] = 1e308  # finite, and plain by no means: numpy's sum overflows, as before
    with np.errstate(over="ignore"):
        assert monitor.problem(data) == "non-finite state at t = 0.000 s"
    data.qvel[:] = 1e301  # not plain, but its sum is finite
    assert monitor.problem(data) is None


def test_the_warning_handler_nests() -> None:
    monitor = StabilityMonitor()
    before = mujoco.get_mju_user_warning()
    with monitor.capturing():
        with monitor.capturing():
            pass
        assert mujoco.get_mju_user_warning() is not before  # the inner exit left it routed
    assert mujoco.get_mju_user_warning() is before


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), noise_std_m=st.sampled_from([0.0, 0.01, 0.3]))
def test_lidar_readings_match_the_numpy_version(seed: int, noise_std_m: float) -> None:
    rng = np.random.default_rng(seed)
    rays, geoms = 360, 12
    geom_ids = rng.integers(-1, geoms, rays).astype(np.int32)
    distances = np.where(geom_ids >= 0, rng.uniform(0.0, 13.0, rays), -1.0)
    distances[:5] = (0.12, 12.0, 0.0, 11.999, 0.1200001)
    dropped = rng.random(geoms) < 0.3
    replay = np.random.default_rng(seed)
    expected = numpy_ranges(distances, geom_ids, replay, noise_std_m, 0.12, 12.0, dropped)
    draws = np.random.default_rng(seed).standard_normal(rays) if noise_std_m > 0.0 else np.zeros(rays)
    ranges = np.empty(rays)
    finish_ranges(distances, geom_ids, draws, noise_std_m, 0.12, 12.0, dropped, ranges)
    np.testing.assert_array_equal(ranges, expected)
    assert ranges.tobytes() == expected.tobytes()
