"""Wheel odometry: the base's pose dead-reckoned from the wheels' rolling angles, read
from the physics' wheel joints (so a wheel that slips or skids moves the estimate as it
would a real robot's), quantised and noised as encoders are, with an optional gyro for
the heading."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from robot_nav.geometry import Pose2D
from robot_nav.geometry.velocity import VelocityCommand
from robot_nav.localization.params import LocalizationParams
from robot_nav.robot.parts import Robot


class WheelOdometry:
    """The odometry of ``robot`` (:class:`~robot_nav.localization.params.LocalizationParams`
    says how its encoders and gyro read). :meth:`reset` starts it at a known pose,
    :meth:`update` integrates one control period."""

    def __init__(self, params: LocalizationParams, robot: Robot) -> None:
        self.params = params
        self.robot = robot
        self._radius_m = robot.geometry.wheel_radius_m
        self._track_m = robot.geometry.track_width_m
        self._tick_rad = 2.0 * math.pi / params.encoder_ticks if params.encoder_ticks else 0.0
        self._rng = np.random.default_rng(params.seed)
        self._last = (0.0, 0.0)
        self.pose = Pose2D(0.0, 0.0, 0.0)
        self.velocity = VelocityCommand(0.0, 0.0)

    def reset(self, pose: Pose2D, data: mujoco.MjData) -> None:
        """Start from ``pose`` (the known initial pose) with the wheels as they are in
        ``data``; the noise is reseeded."""
        self._rng = np.random.default_rng(self.params.seed)
        self._last = self._read(data)
        self.pose = pose
        self.velocity = VelocityCommand(0.0, 0.0)

    def update(self, data: mujoco.MjData, dt_s: float) -> Pose2D:
        """The estimate after ``dt_s`` seconds more of driving (``data`` as it is now);
        ``velocity`` becomes the period's mean body velocity."""
        left, right = self._read(data)
        noise = self.params.encoder_noise_rad
        turned_left, turned_right = left - self._last[0], right - self._last[1]
        if noise > 0.0:
            turned_left += float(self._rng.normal(0.0, noise))
            turned_right += float(self._rng.normal(0.0, noise))
        self._last = (left, right)
        left_m, right_m = turned_left * self._radius_m, turned_right * self._radius_m
        forward_m = 0.5 * (left_m + right_m)
        turn_rad = (right_m - left_m) / self._track_m
        if self.params.gyro:
            rate = self.robot.yaw_rate_radps(data) + self.params.gyro_bias_radps
            if self.params.gyro_noise_radps > 0.0:
                rate += float(self._rng.normal(0.0, self.params.gyro_noise_radps))
            turn_rad = rate * dt_s
        pose = self.pose
        heading = pose.yaw_rad + 0.5 * turn_rad  # the mid-point rule over the period
        yaw_rad = math.remainder(pose.yaw_rad + turn_rad, 2.0 * math.pi)
        self.pose = Pose2D(
            pose.x_m + forward_m * math.cos(heading), pose.y_m + forward_m * math.sin(heading), yaw_rad
        )
        if dt_s > 0.0:
            self.velocity = VelocityCommand(forward_m / dt_s, turn_rad / dt_s)
        return self.pose

    def _read(self, data: mujoco.MjData) -> tuple[float, float]:
        """The wheels' rolling angles (rad, forward positive) as the encoders read them."""
        left, right = self.robot.wheel_angles_rad(data)
        if self._tick_rad:
            left = math.floor(left / self._tick_rad) * self._tick_rad
            right = math.floor(right / self._tick_rad) * self._tick_rad
        return left, right
