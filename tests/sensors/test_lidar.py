"""The lidar: ranges in a hand-built room against distances computed by hand, what it
sees and leaves out, its range limits, rate and seeded noise."""

import math

import mujoco
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.errors import ParameterError
from robot_nav.sensors.lidar import Lidar, LidarParams, find_lidar_site, robot_site_names

SENSOR_X, SENSOR_Y, SENSOR_YAW = 0.5, -0.3, 0.4
HALF_ROOM = 2.0  # inner faces of the walls at x, y = +-2

ROOM = f"""
<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom name="east" type="box" size="0.1 2.2 0.5" pos="2.1 0 0.5"/>
    <geom name="west" type="box" size="0.1 2.2 0.5" pos="-2.1 0 0.5"/>
    <geom name="north" type="box" size="2.2 0.1 0.5" pos="0 2.1 0.5"/>
    <geom name="south" type="box" size="2.2 0.1 0.5" pos="0 -2.1 0.5"/>
    {{extra}}
    <body name="robot/base" pos="{SENSOR_X} {SENSOR_Y} 0" euler="0 0 {SENSOR_YAW}">
      <freejoint/>
      <geom name="shell" type="cylinder" size="0.15 0.2" pos="0 0 0.2"/>
      <site name="robot/lidar" pos="0 0 0.2"/>
      {{child}}
    </body>
  </worldbody>
</mujoco>
"""


def _lidar(params: LidarParams, extra: str = "", child: str = "") -> tuple[Lidar, mujoco.MjData]:
    model = mujoco.MjModel.from_xml_string(ROOM.format(extra=extra, child=child))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    base = int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "robot/base"))
    robot = frozenset(b for b in range(model.nbody) if int(model.body_rootid[b]) == base)
    site = find_lidar_site(model, params.site, "robot/")
    return Lidar(model, site, robot, params), data


def _distance_to_walls(angle_rad: float) -> float:
    """Where the ray from the sensor meets the square room, by hand."""
    dx, dy = math.cos(angle_rad), math.sin(angle_rad)
    hits = []
    if dx > 1e-12:
        hits.append((HALF_ROOM - SENSOR_X) / dx)
    if dx < -1e-12:
        hits.append((-HALF_ROOM - SENSOR_X) / dx)
    if dy > 1e-12:
        hits.append((HALF_ROOM - SENSOR_Y) / dy)
    if dy < -1e-12:
        hits.append((-HALF_ROOM - SENSOR_Y) / dy)
    return min(hits)


def test_scan_matches_the_room_computed_by_hand() -> None:
    lidar, data = _lidar(LidarParams(rays=72, noise_std_m=0.0))
    scan = lidar.scan(data)
    assert scan.x_m == pytest.approx(SENSOR_X) and scan.y_m == pytest.approx(SENSOR_Y)
    assert scan.yaw_rad == pytest.approx(SENSOR_YAW)
    expected = [_distance_to_walls(angle) for angle in scan.angles_rad]
    np.testing.assert_allclose(scan.ranges_m, expected, atol=1e-9)
    # the fan is centred on the heading: ray 36 of 72 over 360 degrees points straight ahead
    assert scan.angles_rad[36] == pytest.approx(SENSOR_YAW)
    hits = scan.hits_m()
    assert np.all(np.isclose(np.abs(hits).max(axis=1), HALF_ROOM, atol=1e-9))


def test_own_body_and_floor_are_not_seen_unmapped_geoms_are() -> None:
    # the shell around the sensor is excluded; a box in group 3 (off the map) is seen
    # a box 1.1 m straight ahead, turned with the robot: its near face is 1.0 m away
    centre = (SENSOR_X + 1.1 * math.cos(SENSOR_YAW), SENSOR_Y + 1.1 * math.sin(SENSOR_YAW))
    box = (
        f'<geom name="hidden" type="box" size="0.1 0.1 0.5" pos="{centre[0]} {centre[1]} 0.5" '
        f'euler="0 0 {SENSOR_YAW}" group="3"/>'
    )
    lidar, data = _lidar(LidarParams(rays=4, fov_rad=2 * math.pi, noise_std_m=0.0), extra=box)
    scan = lidar.scan(data)
    ahead = int(np.argmin(np.abs(scan.angles_rad - SENSOR_YAW)))
    assert scan.ranges_m[ahead] == pytest.approx(1.0, abs=1e-9)
    assert np.all(np.isfinite(scan.ranges_m)) and np.all(scan.ranges_m > 0.15)


def test_returns_on_the_robots_other_bodies_are_no_reading() -> None:
    # no reading (nan), not "no return" (inf): a live costmap must not clear through a mast
    mast = '<body name="robot/arm" pos="0.3 0 0"><geom type="box" size="0.02 0.02 0.3" pos="0 0 0.3"/></body>'
    lidar, data = _lidar(LidarParams(rays=8, noise_std_m=0.0), child=mast)
    scan = lidar.scan(data)
    ahead = int(np.argmin(np.abs(scan.angles_rad - SENSOR_YAW)))
    assert math.isnan(scan.ranges_m[ahead])
    others = np.delete(scan.ranges_m, ahead)
    assert np.all(np.isfinite(others))


def test_a_tilted_robot_still_scans_level_and_never_sees_the_floor() -> None:
    lidar, data = _lidar(LidarParams(rays=72, noise_std_m=0.0))
    base = int(mujoco.mj_name2id(lidar.model, mujoco.mjtObj.mjOBJ_BODY, "robot/base"))
    address = int(lidar.model.jnt_qposadr[int(lidar.model.body_jntadr[base])])
    # pitch the base by 0.3 rad about its own y axis (yaw kept): a tilted scan plane would
    # reach the floor within 0.7 m
    yaw = np.array([math.cos(SENSOR_YAW / 2), 0.0, 0.0, math.sin(SENSOR_YAW / 2)])
    pitch = np.array([math.cos(0.15), 0.0, math.sin(0.15), 0.0])
    quat = np.empty(4)
    mujoco.mju_mulQuat(quat, yaw, pitch)
    data.qpos[address + 3 : address + 7] = quat
    mujoco.mj_forward(lidar.model, data)
    scan = lidar.scan(data)
    assert scan.yaw_rad == pytest.approx(SENSOR_YAW, abs=1e-9)
    hits = scan.hits_m()
    assert len(hits) == 72, "every ray meets a wall, none the floor"
    assert np.all(np.abs(hits).max(axis=1) > HALF_ROOM - 0.05)


def test_range_limits_give_inf_and_nan() -> None:
    lidar, data = _lidar(LidarParams(rays=72, noise_std_m=0.0, range_max_m=2.0))
    scan = lidar.scan(data)
    expected = np.array([_distance_to_walls(angle) for angle in scan.angles_rad])
    assert np.all(np.isinf(scan.ranges_m[expected > 2.0]))
    np.testing.assert_allclose(scan.ranges_m[expected <= 2.0], expected[expected <= 2.0], atol=1e-9)
    lidar, data = _lidar(LidarParams(rays=72, noise_std_m=0.0, range_min_m=1.6))
    scan = lidar.scan(data)
    expected = np.array([_distance_to_walls(angle) for angle in scan.angles_rad])
    assert np.all(np.isnan(scan.ranges_m[expected < 1.6]))


def test_partial_field_of_view_spans_it_evenly() -> None:
    params = LidarParams(rays=5, fov_rad=math.pi / 2)
    np.testing.assert_allclose(params.angles_rad, np.linspace(-math.pi / 4, math.pi / 4, 5))


def test_scans_are_due_at_the_rate_on_sim_time() -> None:
    lidar, data = _lidar(LidarParams(rays=8, rate_hz=10.0))
    taken = []
    for tick in range(21):  # a 20 Hz control loop over one second
        data.time = tick * 0.05
        if lidar.due(data.time):
            taken.append(round(lidar.scan(data).time_s, 6))
    assert taken == [round(0.1 * k, 6) for k in range(11)]


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_noisy_scans_repeat_with_their_seed(seed: int) -> None:
    params = LidarParams(rays=90, noise_std_m=0.02, seed=seed)
    first, data = _lidar(params)
    scans = [first.scan(data).ranges_m for _ in range(3)]
    second, data2 = _lidar(params)
    again = [second.scan(data2).ranges_m for _ in range(3)]
    for one, other in zip(scans, again, strict=True):
        np.testing.assert_array_equal(one, other)
    first.reset()
    np.testing.assert_array_equal(first.scan(data).ranges_m, scans[0])
    assert not np.array_equal(scans[0], scans[1]), "each scan draws new noise"
    truth = np.array([_distance_to_walls(angle) for angle in first.scan(data).angles_rad])
    assert np.abs(scans[0] - truth).max() < 0.02 * 6
    other_seed, data3 = _lidar(LidarParams(rays=90, noise_std_m=0.02, seed=seed + 1))
    assert not np.array_equal(other_seed.scan(data3).ranges_m, scans[0])


@pytest.mark.parametrize(
    "values",
    [
        {"rays": 0},
        {"fov_rad": 0.0},
        {"fov_rad": 7.0},
        {"range_min_m": 5.0, "range_max_m": 4.0},
        {"rate_hz": 0.0},
        {"noise_std_m": -0.1},
        {"seed": -1},
    ],
)
def test_bad_parameters_are_errors(values: dict) -> None:
    with pytest.raises(ParameterError):
        LidarParams(**values)


def test_the_robots_site_names_are_its_own_without_the_prefix() -> None:
    extra = '<site name="door_marker" pos="1 1 0"/>'
    model = mujoco.MjModel.from_xml_string(ROOM.format(extra=extra, child='<site name="robot/camera"/>'))
    assert robot_site_names(model, "robot/") == ["lidar", "camera"]
    assert find_lidar_site(model, "door_marker", "robot/") == -1
