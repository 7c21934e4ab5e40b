"""Sensor readings moved into the robot's belief: a scan (and the people it saw) taken at
the true pose, expressed as the robot, believing itself at its estimate, reads them."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from robot_nav.costmap.people_layer import SeenPeople
from robot_nav.geometry import Pose2D
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sensors.people_tracker import Sighting


def into_belief(
    scan: LidarScan | None, sighting: Sighting | None, true_pose: Pose2D, estimate: Pose2D
) -> tuple[LidarScan | None, Sighting | None]:
    """``scan`` and ``sighting`` moved by the rigid motion that takes ``true_pose`` to
    ``estimate`` (nothing moves when they are the same)."""
    if true_pose == estimate:
        return scan, sighting
    turn_rad = estimate.yaw_rad - true_pose.yaw_rad
    cos_turn, sin_turn = math.cos(turn_rad), math.sin(turn_rad)

    def moved(points_m: np.ndarray) -> np.ndarray:
        """World points ``points_m`` (..., 2) as the belief has them."""
        offsets = np.asarray(points_m, dtype=np.float64).reshape(-1, 2) - np.array(
            [true_pose.x_m, true_pose.y_m]
        )
        rotated = offsets @ np.array([[cos_turn, sin_turn], [-sin_turn, cos_turn]])
        return rotated + np.array([estimate.x_m, estimate.y_m])

    if scan is not None:
        ((x_m, y_m),) = moved(np.array([scan.x_m, scan.y_m]))
        scan = replace(
            scan,
            x_m=float(x_m),
            y_m=float(y_m),
            yaw_rad=scan.yaw_rad + turn_rad,
            angles_rad=scan.angles_rad + turn_rad,
        )
    if sighting is not None and sighting.people.count:
        people = sighting.people
        velocities = people.velocities_mps @ np.array([[cos_turn, sin_turn], [-sin_turn, cos_turn]])
        sighting = Sighting(sighting.rays, SeenPeople(moved(people.positions_m), velocities, people.radii_m))
    return scan, sighting
