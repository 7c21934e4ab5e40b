"""The controller's collision check as numpy worked it out before it was compiled: the
oracle :func:`robot_nav.control.collision.arc_collides` is checked against (the same
sample points, the same verdict)."""

from __future__ import annotations

import math

import numpy as np

from robot_nav.control.collision import ARC_STEP_M_PER_RAD
from robot_nav.costmap import INSCRIBED, LETHAL, Costmap
from robot_nav.geometry import Pose2D


def projected_poses(
    pose: Pose2D, linear_mps: float, angular_radps: float, horizon_s: float, step_m: float
) -> np.ndarray:
    """(N, 2) positions of the robot driving the arc (linear, angular) from ``pose`` for
    ``horizon_s``, about ``step_m`` apart (in travel or in swept angle times
    :data:`ARC_STEP_M_PER_RAD`), the first after one step, the last at the horizon."""
    travel_m = abs(linear_mps) * horizon_s
    turn_rad = abs(angular_radps) * horizon_s
    count = max(1, math.ceil(max(travel_m, turn_rad * ARC_STEP_M_PER_RAD) / step_m))
    times = np.arange(1, count + 1) * (horizon_s / count)
    headings = pose.yaw_rad + angular_radps * times
    if abs(angular_radps) < 1e-9:
        xs = pose.x_m + linear_mps * times * math.cos(pose.yaw_rad)
        ys = pose.y_m + linear_mps * times * math.sin(pose.yaw_rad)
    else:
        radius = linear_mps / angular_radps
        xs = pose.x_m + radius * (np.sin(headings) - math.sin(pose.yaw_rad))
        ys = pose.y_m - radius * (np.cos(headings) - math.cos(pose.yaw_rad))
    return np.column_stack([xs, ys])


def collision_imminent(costmap: Costmap, points_m: np.ndarray, current_cost: int = 0) -> bool:
    """True when any projected robot centre lies on a cell whose cost is INSCRIBED or
    more (the round footprint may overlap an obstacle there) or off the map. A robot
    already at ``current_cost`` >= INSCRIBED may cross inscribed cells on a motion that
    gets it out (its last point below INSCRIBED), never a lethal or unknown cell."""
    costs = costmap.costs_at_world(points_m)
    if current_cost < INSCRIBED:
        return bool(np.any(costs >= INSCRIBED))
    return bool(np.any(costs >= LETHAL) or costs[-1] >= INSCRIBED)
