"""Planar poses and angles: the small value types every stage shares."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Pose2D:
    """A planar pose in the world frame: metres and radians (yaw 0 faces +x)."""

    x_m: float
    y_m: float
    yaw_rad: float = 0.0


def wrap_angle(angle_rad: float | np.ndarray) -> float | np.ndarray:
    """Return the angle (or each angle of an array) wrapped into [-pi, pi)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def yaw_of(quat_wxyz: np.ndarray) -> float:
    """Heading (rad) of a body from its world quaternion (w, x, y, z)."""
    w, x, y, z = quat_wxyz.tolist() if isinstance(quat_wxyz, np.ndarray) else (float(v) for v in quat_wxyz)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def to_robot_frame(pose: Pose2D, point: Sequence[float] | np.ndarray) -> tuple[float, float]:
    """The world point ``point`` (x, y) expressed in the frame of a robot at ``pose``
    (x forward, y left)."""
    dx, dy = point[0] - pose.x_m, point[1] - pose.y_m
    cos_yaw, sin_yaw = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    return (cos_yaw * dx + sin_yaw * dy, -sin_yaw * dx + cos_yaw * dy)
