"""The proximity guard's travel bound as it was worked out from the robot's own speed
readings, one call per bound: the oracle :meth:`ProximityGuard.travels_m
<robot_nav.sim.guard.ProximityGuard.travels_m>` (one read of the velocity) is checked
against."""

from __future__ import annotations

import mujoco

from robot_nav.robot.model import Robot
from robot_nav.sim.guard import ProximityGuard


def robot_travel_m(robot: Robot, data: mujoco.MjData, tick_s: float, whole_robot: bool) -> float:
    """An upper bound on how far the base (or, with ``whole_robot``, any point of the
    robot) can move during a tick of ``tick_s``, from the robot's planar speed and yaw
    rate."""
    speed = robot.planar_speed_mps(data)
    if whole_robot:
        speed += abs(robot.yaw_rate_radps(data)) * robot.geometry.footprint_radius_m
    return speed * tick_s + 0.5 * ProximityGuard.ACCELERATION_BOUND_MPS2 * tick_s * tick_s
