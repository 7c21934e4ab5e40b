"""Recoveries with the robot's footprint: spinning and backing up stop where the footprint,
turned or moved on, would overlap a lethal cell; a round robot's checks stay as they were."""

from __future__ import annotations

import numpy as np

from robot_nav.control.base import VelocityCommand
from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.costmap.layers import LiveCostmap, ObstacleLayerParams
from robot_nav.geometry import Pose2D
from robot_nav.navigation.recovery import BackUp, Spin
from robot_nav.robot.footprint import Footprint
from tests.helpers import grid_from_mask

LONG = Footprint.polygon([[0.3, 0.1], [-0.3, 0.1], [-0.3, -0.1], [0.3, -0.1]])
"""A 0.6 m x 0.2 m robot: circumscribed radius 0.316 m, half width 0.1 m."""


def live_with(*posts_xy_m: tuple[float, float]) -> LiveCostmap:
    """A 4 m x 2 m live costmap of 0.05 m cells with lethal posts (a round robot of
    0.1 m, so its own checks see only cells within 0.1 m)."""
    occupied = np.zeros((40, 80), dtype=bool)
    for x_m, y_m in posts_xy_m:
        occupied[int(y_m / 0.05), int(x_m / 0.05)] = True
    grid = grid_from_mask(occupied, 0.05)
    return LiveCostmap(grid, inflation_costmap(grid, InflationParams(0.1, 0.6, 5.0)), ObstacleLayerParams())


def test_spin_stops_before_a_corner_would_hit_a_post() -> None:
    """A post just outside the front left corner, in its way as the robot turns
    counter-clockwise: the spin ends at once; a round robot spins."""
    live, pose = live_with((2.27, 1.18)), Pose2D(2.0, 1.01, 0.0)
    assert Spin(0.0, pose, 1.5, 1.0, live, LONG).command(0.0, pose, 0) is None
    assert Spin(0.0, pose, 1.5, 1.0).command(0.0, pose, 0) == VelocityCommand(0.0, 1.0)
    clear = live_with((3.5, 1.8))
    assert Spin(0.0, pose, 1.5, 1.0, clear, LONG).command(0.0, pose, 0) == VelocityCommand(0.0, 1.0)


def test_backup_stops_before_the_rear_edge_meets_a_post() -> None:
    """A post just behind the rear edge (0.3 m behind the centre): backing up with the
    footprint stops at once, while the round robot's check (its centre's two cells behind
    it) backs on; a robot touching a post in front may still back away from it."""
    pose = Pose2D(2.01, 1.01, 0.0)
    behind = live_with((1.68, 1.01))
    assert BackUp(0.0, pose, behind, 0.3, 0.1, LONG).command(0.0, pose, 0) is None
    assert BackUp(0.0, pose, behind, 0.3, 0.1).command(0.0, pose, 0) == VelocityCommand(-0.1, 0.0)
    in_front = live_with((2.31, 1.01))  # under the front edge now
    assert BackUp(0.0, pose, in_front, 0.3, 0.1, LONG).command(0.0, pose, 0) == VelocityCommand(-0.1, 0.0)
