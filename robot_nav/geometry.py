"""Small geometric value types shared by every stage."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Pose2D:
    """A planar pose in the world frame: metres and radians (yaw 0 faces +x)."""

    x_m: float
    y_m: float
    yaw_rad: float = 0.0

    def distance_to(self, x_m: float, y_m: float) -> float:
        """Euclidean distance in metres from this pose's position to (x_m, y_m)."""
        return math.hypot(x_m - self.x_m, y_m - self.y_m)


def wrap_angle(angle_rad: float) -> float:
    """Return the angle wrapped into [-pi, pi)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi
