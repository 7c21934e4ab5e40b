"""Nav2's collision check of a controller's projected motion against a costmap: the arc a
command drives, sampled about a cell apart, meets a lethal or inscribed cell. One
compiled kernel (:func:`arc_collides`, asked every control tick) and its wrapper for a
:class:`~robot_nav.costmap.Costmap` (:func:`motion_collides`); how far the arc is free
(:func:`arc_blocked_m`, for the stopping distance, :mod:`robot_nav.control.stopping`)."""

from __future__ import annotations

import math

import numba

from robot_nav.control.base import VelocityCommand
from robot_nav.costmap import INSCRIBED, LETHAL, NO_INFORMATION, Costmap
from robot_nav.geometry import Pose2D

ARC_STEP_M_PER_RAD = 0.2
"""Metres of travel one radian of turn counts as when the projected motion is sampled
about a costmap cell apart, so that a tight arc, whose centre travels little while the
robot turns much, is sampled finely too (0.2 m is about the bundled robot's footprint
radius, 0.19 m: how far a point on its rim moves per radian)."""


def motion_collides(
    costmap: Costmap, pose: Pose2D, command: VelocityCommand, horizon_s: float, current_cost: int
) -> bool:
    """Whether the motion ``command`` from ``pose`` for ``horizon_s`` seconds meets a cell
    of ``costmap`` that a robot on a cell of ``current_cost`` may not enter (see
    :func:`arc_collides`); the arc is sampled one costmap cell apart."""
    spec = costmap.spec
    return bool(
        arc_collides(
            costmap.cost,
            spec.origin_x_m,
            spec.origin_y_m,
            spec.resolution_m,
            pose.x_m,
            pose.y_m,
            pose.yaw_rad,
            command.linear_mps,
            command.angular_radps,
            horizon_s,
            spec.resolution_m,
            current_cost,
        )
    )


@numba.njit(cache=True)
def _cost_at(cost, origin_x_m, origin_y_m, resolution_m, x_m, y_m):  # type: ignore[no-untyped-def]
    """The cost of the cell of world point (``x_m``, ``y_m``) on the (rows, cols) ``cost``
    array of a costmap of origin (``origin_x_m``, ``origin_y_m``) and cell size
    ``resolution_m``; NO_INFORMATION off the map."""
    col = math.floor((x_m - origin_x_m) / resolution_m)
    row = math.floor((y_m - origin_y_m) / resolution_m)
    rows, cols = cost.shape
    return int(cost[row, col]) if 0 <= row < rows and 0 <= col < cols else NO_INFORMATION


@numba.njit(cache=True)
def _arc_point(x_m, y_m, yaw_rad, travel_m, turn_rate, speed, turned_rad):  # type: ignore[no-untyped-def]
    """The point ``travel_m`` along the arc from (x, y, yaw) that turns ``turned_rad``
    meanwhile: straight when ``turn_rate`` (per second or per metre) is nearly 0, else
    on the circle of radius ``speed / turn_rate`` (m/s over rad/s, or 1 over 1/m)."""
    if abs(turn_rate) < 1e-9:
        return x_m + travel_m * math.cos(yaw_rad), y_m + travel_m * math.sin(yaw_rad)
    radius = speed / turn_rate
    heading = yaw_rad + turned_rad
    return (
        x_m + radius * (math.sin(heading) - math.sin(yaw_rad)),
        y_m - radius * (math.cos(heading) - math.cos(yaw_rad)),
    )


@numba.njit(cache=True)
def arc_collides(  # type: ignore[no-untyped-def]
    cost,
    origin_x_m,
    origin_y_m,
    resolution_m,
    x_m,
    y_m,
    yaw_rad,
    linear_mps,
    angular_radps,
    horizon_s,
    step_m,
    current_cost,
):
    """Whether the robot driving the arc (``linear_mps``, ``angular_radps``) from (x, y,
    yaw) for ``horizon_s`` meets a cell it may not enter, on the (rows, cols) ``cost``
    array of a costmap of origin (``origin_x_m``, ``origin_y_m``) and cell size
    ``resolution_m``.

    The arc is sampled about ``step_m`` apart (in travel, or in swept angle times
    :data:`ARC_STEP_M_PER_RAD`), the first sample after one step, the last at the
    horizon. A robot below INSCRIBED (``current_cost``) may enter no cell of cost
    INSCRIBED or more, nor leave the map (NO_INFORMATION); one already at INSCRIBED or
    more may cross inscribed cells on a motion that gets it out (its last sample below
    INSCRIBED), never a lethal or unknown cell."""
    turn_m = abs(angular_radps) * horizon_s * ARC_STEP_M_PER_RAD
    count = max(1, math.ceil(max(abs(linear_mps) * horizon_s, turn_m) / step_m))
    last = 0
    for index in range(1, count + 1):
        time_s = index * (horizon_s / count)
        px, py = _arc_point(
            x_m, y_m, yaw_rad, linear_mps * time_s, angular_radps, linear_mps, angular_radps * time_s
        )
        last = _cost_at(cost, origin_x_m, origin_y_m, resolution_m, px, py)
        if last >= (INSCRIBED if current_cost < INSCRIBED else LETHAL):
            return True
    return current_cost >= INSCRIBED and last >= INSCRIBED


def arc_blocked_m(
    costmap: Costmap, pose: Pose2D, kappa_per_m: float, max_distance_m: float, current_cost: int
) -> float:
    """The travel along the forward arc of curvature ``kappa_per_m`` from ``pose`` to the
    first sample (about a cell apart, up to ``max_distance_m``) on a cell a robot on a
    cell of ``current_cost`` may not enter (as :func:`arc_collides` has it: below
    INSCRIBED, no inscribed, lethal or unknown cell; at INSCRIBED or more, no lethal or
    unknown one); -1.0 when none is."""
    spec = costmap.spec
    return float(
        _arc_blocked_m(
            costmap.cost,
            spec.origin_x_m,
            spec.origin_y_m,
            spec.resolution_m,
            pose.x_m,
            pose.y_m,
            pose.yaw_rad,
            kappa_per_m,
            max_distance_m,
            spec.resolution_m,
            current_cost,
        )
    )


@numba.njit(cache=True)
def _arc_blocked_m(  # type: ignore[no-untyped-def]
    cost,
    origin_x_m,
    origin_y_m,
    resolution_m,
    x_m,
    y_m,
    yaw_rad,
    kappa_per_m,
    max_distance_m,
    step_m,
    current_cost,
):
    """:func:`arc_blocked_m` on the raw (rows, cols) ``cost`` array."""
    turn_m = abs(kappa_per_m) * max_distance_m * ARC_STEP_M_PER_RAD
    count = max(1, math.ceil(max(max_distance_m, turn_m) / step_m))
    forbidden = INSCRIBED if current_cost < INSCRIBED else LETHAL
    for index in range(1, count + 1):
        travel_m = index * (max_distance_m / count)
        px, py = _arc_point(x_m, y_m, yaw_rad, travel_m, kappa_per_m, 1.0, kappa_per_m * travel_m)
        value = _cost_at(cost, origin_x_m, origin_y_m, resolution_m, px, py)
        if value >= forbidden:
            return travel_m
    return -1.0
