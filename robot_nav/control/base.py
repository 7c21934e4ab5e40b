"""The controller interface. The velocity types it speaks in live in
:mod:`robot_nav.geometry.velocity` and are importable from here too."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from robot_nav.geometry import Pose2D
from robot_nav.geometry.velocity import STOP, VelocityCommand, wheel_speeds

__all__ = ["STOP", "Controller", "VelocityCommand", "wheel_speeds"]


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
