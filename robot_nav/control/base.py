"""The controller interface, velocity commands and differential-drive kinematics."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from robot_nav.geometry import Pose2D


@dataclass(frozen=True)
class VelocityCommand:
    """Body-frame linear (m/s, +x forward) and angular (rad/s, counter-clockwise) speed."""

    linear_mps: float
    angular_radps: float


STOP = VelocityCommand(0.0, 0.0)
"""The command that stands still (one shared instance: commands are frozen)."""


class Controller(Protocol):
    """A controller follows a path: ``reset`` it for an episode, give it a path with
    ``set_path`` (again whenever the path changes; its motion state is kept), then ask
    for a command at each control tick. ``stop_reason`` says why the last command
    stopped the robot short of the goal (None when it did not)."""

    name: str
    stop_reason: str | None

    def reset(self) -> None:
        """Forget the motion state: a new episode begins."""
        ...

    def set_path(self, path_points_m: np.ndarray) -> None:
        """Follow an (N, 2) world polyline from its beginning."""
        ...

    def command(self, pose: Pose2D, measured: VelocityCommand, dt_s: float) -> VelocityCommand:
        """The command for the next ``dt_s`` seconds, given the robot's pose and its
        measured body velocity."""
        ...


def wheel_speeds(
    command: VelocityCommand, wheel_radius_m: float, track_width_m: float
) -> tuple[float, float]:
    """(left, right) wheel angular speeds in rad/s that realise ``command``."""
    half_track = track_width_m / 2.0
    left = (command.linear_mps - command.angular_radps * half_track) / wheel_radius_m
    right = (command.linear_mps + command.angular_radps * half_track) / wheel_radius_m
    return (left, right)
