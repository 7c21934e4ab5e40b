"""The robot's belief over one episode: the estimate its stack sees at every control tick
(wheel odometry from the known start) and how far it was from the truth."""

from __future__ import annotations

import mujoco

from robot_nav.geometry import Pose2D
from robot_nav.geometry.velocity import VelocityCommand
from robot_nav.localization.errors import LocalizationLog
from robot_nav.localization.odometry import WheelOdometry
from robot_nav.localization.params import LocalizationParams
from robot_nav.robot.parts import Robot


class Belief:
    """Where the robot believes it is (``pose``) and how fast it believes it moves
    (``velocity``), updated by :meth:`observe` once a control tick."""

    def __init__(self, params: LocalizationParams, robot: Robot) -> None:
        self.odometry = WheelOdometry(params, robot)
        self.log = LocalizationLog(params.mode)
        self.pose: Pose2D | None = None
        self.velocity = VelocityCommand(0.0, 0.0)
        self._time_s: float | None = None

    def observe(self, time_s: float, true_pose: Pose2D, data: mujoco.MjData) -> None:
        """Update the estimate for ``data`` at ``time_s`` (the first call, at the episode's
        start, starts it at ``true_pose``: the initial pose is known) and log its error."""
        if self._time_s is None:
            self.odometry.reset(true_pose, data)
            self.pose = true_pose
        else:
            self.pose = self.odometry.update(data, time_s - self._time_s)
            self.velocity = self.odometry.velocity
        self._time_s = time_s
        self.log.record(true_pose, self.pose)
