"""The regulated pure pursuit's rules, as pure functions of its params: Nav2's speed
regulations (curvature, cost, approach), rotation to heading with hysteresis and the
sharp-corner lookahead. :class:`~robot_nav.control.regulated_pure_pursuit.RegulatedPurePursuitController`
strings them together."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from robot_nav.control.pursuit import lookahead_distance
from robot_nav.control.regulated_params import RegulatedPurePursuitParams
from robot_nav.costmap import INSCRIBED, MAX_NON_OBSTACLE, Costmap


def regulated_lookahead_m(params: RegulatedPurePursuitParams, speed_mps: float) -> float:
    """``lookahead_dist``, or with ``use_velocity_scaled_lookahead_dist`` ``|speed| *
    lookahead_time`` clamped to [min_lookahead_dist, max_lookahead_dist]."""
    return lookahead_distance(
        speed_mps,
        params.lookahead_dist_m,
        params.lookahead_time_s if params.use_velocity_scaled_lookahead_dist else None,
        params.min_lookahead_dist_m,
        params.max_lookahead_dist_m,
    )


def curvature_limited_speed(speed_mps: float, kappa: float, params: RegulatedPurePursuitParams) -> float:
    """Nav2's curvature regulation: on a turn of radius below
    ``regulated_linear_scaling_min_radius`` the speed scales by radius / min radius."""
    if not params.use_regulated_linear_velocity_scaling or abs(kappa) < 1e-9:
        return speed_mps
    radius = 1.0 / abs(kappa)
    if radius < params.regulated_linear_scaling_min_radius_m:
        return speed_mps * radius / params.regulated_linear_scaling_min_radius_m
    return speed_mps


def obstacle_distance_from_cost(cost: int, costmap: Costmap) -> float:
    """The distance (m) to the nearest obstacle that a cost stands for, inverting the
    costmap's own inflation: ``inscribed - ln(cost / 252) / cost_scaling_factor``.
    ``inf`` for cost 0 (beyond the inflation radius); the inscribed radius for costs at
    or above INSCRIBED."""
    params = costmap.params
    if cost <= 0:
        return math.inf
    if cost >= INSCRIBED:
        return params.inscribed_radius_m
    if params.cost_scaling_factor == 0.0:
        return params.inscribed_radius_m
    return params.inscribed_radius_m - math.log(cost / MAX_NON_OBSTACLE) / params.cost_scaling_factor


def cost_limited_speed(
    speed_mps: float, obstacle_distance_m: float, params: RegulatedPurePursuitParams
) -> float:
    """Nav2's cost regulation: closer than ``cost_scaling_dist`` to an obstacle, the speed
    scales by ``cost_scaling_gain * distance / cost_scaling_dist``."""
    if not params.use_cost_regulated_linear_velocity_scaling:
        return speed_mps
    if obstacle_distance_m < params.cost_scaling_dist_m:
        return speed_mps * params.cost_scaling_gain * obstacle_distance_m / params.cost_scaling_dist_m
    return speed_mps


def approach_limited_speed(speed_mps: float, remaining_m: float, params: RegulatedPurePursuitParams) -> float:
    """Nav2's approach scaling on the remaining path length: within
    ``approach_velocity_scaling_dist`` of the end the speed scales by remaining / that
    distance, never below ``min_approach_linear_velocity``."""
    if remaining_m >= params.approach_velocity_scaling_dist_m:
        return speed_mps
    scaled = speed_mps * remaining_m / params.approach_velocity_scaling_dist_m
    return min(speed_mps, max(scaled, params.min_approach_linear_velocity_mps))


def regulated_linear_speed(
    kappa: float, obstacle_distance_m: float, remaining_m: float, params: RegulatedPurePursuitParams
) -> float:
    """The desired speed after the curvature and cost regulations (their minimum, not
    below ``regulated_linear_scaling_min_speed``) and the approach scaling."""
    desired = params.desired_linear_vel_mps
    regulated = min(
        curvature_limited_speed(desired, kappa, params),
        cost_limited_speed(desired, obstacle_distance_m, params),
    )
    if regulated < desired:
        regulated = max(regulated, min(params.regulated_linear_scaling_min_speed_mps, desired))
    return approach_limited_speed(regulated, remaining_m, params)


def should_rotate(
    heading_error_rad: float, rotating: bool, params: RegulatedPurePursuitParams, crossed: bool = False
) -> bool:
    """Rotate in place when the heading error exceeds ``rotate_to_heading_min_angle``;
    once rotating, go on until it is below ``rotate_to_heading_done_angle`` or the turn
    ``crossed`` the heading (the error changed sign) within the min angle."""
    if not params.use_rotate_to_heading:
        return False
    if not rotating:
        return abs(heading_error_rad) > params.rotate_to_heading_min_angle_rad
    if crossed and abs(heading_error_rad) <= params.rotate_to_heading_min_angle_rad:
        return False
    return abs(heading_error_rad) > params.rotate_to_heading_done_angle_rad


def rotation_speed(heading_error_rad: float, params: RegulatedPurePursuitParams) -> float:
    """The in-place turn rate towards a heading error: ``rotate_to_heading_angular_vel``,
    slowed near the target so that at ``max_angular_accel`` it could stop there
    (``sqrt(2 a |error|)``) and, closer still, proportional to the error
    (``rotate_to_heading_gain * |error|``), so it settles instead of overshooting."""
    error = abs(heading_error_rad)
    braking = math.sqrt(2.0 * params.max_angular_accel_radps2 * error)
    settling = params.rotate_to_heading_gain_per_s * error
    return math.copysign(
        min(params.rotate_to_heading_angular_vel_radps, braking, settling), heading_error_rad
    )


def sharp_corner_ahead(
    points: np.ndarray | Sequence[Sequence[float]],
    turn_angles_rad: np.ndarray | Sequence[float],
    segment: int,
    x_m: float,
    y_m: float,
    lookahead_m: float,
    params: RegulatedPurePursuitParams,
) -> float:
    """The lookahead, shortened to the distance to the first vertex after the robot's
    segment that turns by more than ``sharp_corner_angle`` and lies within the lookahead,
    so the robot drives to a corner the smoother could not round instead of cutting it;
    once within ``min_lookahead_dist`` of that vertex, the full lookahead (past it)."""
    for vertex in range(segment + 1, len(points) - 1):
        vertex_x_m, vertex_y_m = points[vertex]
        distance_m = math.hypot(vertex_x_m - x_m, vertex_y_m - y_m)
        if distance_m > lookahead_m:
            break
        if turn_angles_rad[vertex] > params.sharp_corner_angle_rad:
            return lookahead_m if distance_m < params.min_lookahead_dist_m else distance_m
    return lookahead_m
