"""The controller interface, velocity commands and differential-drive kinematics."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from robot_nav.errors import UnknownName
from robot_nav.geometry import Pose2D


@dataclass(frozen=True)
class VelocityCommand:
    """Body-frame linear (m/s, +x forward) and angular (rad/s, counter-clockwise) speed."""

    linear_mps: float
    angular_radps: float


class Controller(Protocol):
    """A controller follows a path: reset it with the path, then ask for a command at
    each control tick."""

    def reset(self, path_points_m: np.ndarray) -> None:
        """Start following an (N, 2) world polyline from its beginning."""
        ...

    def command(self, pose: Pose2D, dt_s: float) -> VelocityCommand:
        """The command for the next ``dt_s`` seconds, given the robot's pose."""
        ...


def wheel_speeds(
    command: VelocityCommand, wheel_radius_m: float, track_width_m: float
) -> tuple[float, float]:
    """(left, right) wheel angular speeds in rad/s that realise ``command``."""
    half_track = track_width_m / 2.0
    left = (command.linear_mps - command.angular_radps * half_track) / wheel_radius_m
    right = (command.linear_mps + command.angular_radps * half_track) / wheel_radius_m
    return (left, right)


def make_controller(name: str, params: Any = None) -> Controller:
    """A controller by name (``pure_pursuit``). Raises UnknownName."""
    from robot_nav.control.pure_pursuit import PurePursuitController, PurePursuitParams

    if name == "pure_pursuit":
        return PurePursuitController(params if params is not None else PurePursuitParams())
    raise UnknownName(f"unknown controller {name!r}; choose pure_pursuit")
