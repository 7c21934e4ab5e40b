"""The bundled Jackal-like robot: a 0.508 m x 0.430 m box base that drives straight at BARN's
2 m/s on a flat floor and carries BARN's 270-degree, 720-ray scanner."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from robot_nav.assets import builtin_path
from robot_nav.control.base import VelocityCommand
from robot_nav.geometry import Pose2D
from robot_nav.robot.model import WheelDrive
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import Lidar
from robot_nav.sim.scene import ROBOT_PREFIX, compose_scene
from robot_nav.sweep.spec import load_sweep

REPO_ROOT = Path(__file__).resolve().parents[2]
JACKAL = RobotSpec(file=builtin_path("builtin:robots/jackal.xml"))
FLOOR = (
    "<mujoco><option timestep='0.002' integrator='implicitfast'/>"
    "<worldbody><geom type='plane' size='30 30 0.1'/></worldbody></mujoco>"
)


def test_the_jackal_is_a_box_of_its_size_with_the_builtin_names(tmp_path: Path) -> None:
    floor = tmp_path / "floor.xml"
    floor.write_text(FLOOR)
    geometry = compose_scene(floor, JACKAL).robot.geometry
    assert geometry.footprint_radius_m == pytest.approx(math.hypot(0.254, 0.215))  # the base's corner
    assert geometry.wheel_radius_m == pytest.approx(0.098)
    assert geometry.track_width_m == pytest.approx(0.38)
    assert compose_scene(floor, JACKAL).robot.drive is WheelDrive.VELOCITY


def test_the_jackal_drives_straight_at_two_metres_a_second(tmp_path: Path) -> None:
    floor = tmp_path / "floor.xml"
    floor.write_text(FLOOR)
    composed = compose_scene(floor, JACKAL)
    data = composed.new_data(Pose2D(0.0, 0.0, 0.0))
    command = VelocityCommand(2.0, 0.0)
    step_s = composed.model.opt.timestep
    for _ in range(round(2.0 / step_s)):  # 2 s to reach speed
        composed.robot.apply(data, command)
        mujoco.mj_step(composed.model, data)
    before = composed.robot.pose(data)
    for _ in range(round(3.0 / step_s)):  # 3 s at speed
        composed.robot.apply(data, command)
        mujoco.mj_step(composed.model, data)
    after = composed.robot.pose(data)
    assert (after.x_m - before.x_m) / 3.0 == pytest.approx(2.0, rel=0.03)
    assert abs(after.y_m) < 0.05 and abs(after.yaw_rad) < 0.02


def test_barns_sweeps_give_the_jackal_a_270_degree_720_ray_scanner(tmp_path: Path) -> None:
    floor = tmp_path / "floor.xml"
    floor.write_text(FLOOR)
    for name in ("barn_map.yaml", "barn_lidar.yaml"):
        sweep = load_sweep(REPO_ROOT / "scenarios" / "barn" / name)
        assert sweep.world.robot.file == JACKAL.file
        params = sweep.world.lidar
        assert (params.rays, params.rate_hz) == (720, 20.0)
        assert (params.range_min_m, params.range_max_m) == (0.06, 10.0)
        angles = params.angles_rad
        assert math.degrees(angles[-1] - angles[0]) == pytest.approx(270.0, abs=0.01)
        composed = compose_scene(floor, sweep.world.robot)
        data = composed.new_data(Pose2D(0.0, 0.0, 0.0))
        mujoco.mj_forward(composed.model, data)
        site = mujoco.mj_name2id(composed.model, mujoco.mjtObj.mjOBJ_SITE, ROBOT_PREFIX + params.site)
        assert site >= 0
        scan = Lidar(composed.model, site, composed.robot.body_ids, params).scan(data)
        assert len(scan.ranges_m) == 720
        assert not np.isfinite(scan.ranges_m).any()  # nothing within 10 m on an empty floor
