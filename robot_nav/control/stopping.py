"""Safe at speed: the stopping distance from a robot's deceleration limit bounds the speed
a controller commands by the free distance ahead, and the collision check looks at least
that far.

A robot at speed ``v`` braking at ``a`` stops within ``v^2 / (2 a)``. The **free
distance** ahead is how far the robot may drive along the arc it is commanded (its
curvature held) before it meets what it may not enter in the live costmap, the obstacles
its lidar marks included: with a footprint, the first pose whose outline overlaps a lethal
(or unknown) cell (:func:`~robot_nav.control.footprint_check.arc_collision`); without,
the first point of the centre's arc on an inscribed cell, or on a lethal one for a robot
already inside an inscribed band (:func:`~robot_nav.control.collision.arc_blocked_m`). The
commanded speed is bounded by ``sqrt(2 a (free - margin - v dt))`` (the margin kept
between the stopped robot and the obstacle, ``v dt`` the travel before the next command
takes over), so the robot slows in time rather than stopping late; this is the
collision monitor's "approach" idea of Nav2 with a stopping distance for its time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robot_nav.control.base import VelocityCommand
from robot_nav.control.collision import arc_blocked_m
from robot_nav.control.footprint_check import arc_collision
from robot_nav.costmap import Costmap
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.robot.footprint import Footprint

PROBE_SPEED_MPS = 1.0
"""The forward speed of the probe command that traces an arc of a given curvature for
the free-distance search (the arc's shape does not depend on it; at 1 m/s a time is a
distance)."""


def stopping_distance_m(speed_mps: float, decel_mps2: float) -> float:
    """How far a robot at ``speed_mps`` travels braking at ``decel_mps2`` until it stands:
    ``v^2 / (2 a)``; ``inf`` for a moving robot that cannot brake (``a = 0``).

    Raises ParameterError for a negative deceleration."""
    if decel_mps2 < 0.0:
        raise ParameterError(f"stopping distance: deceleration must be >= 0, got {decel_mps2}")
    if speed_mps == 0.0:
        return 0.0
    return math.inf if decel_mps2 == 0.0 else speed_mps * speed_mps / (2.0 * decel_mps2)


def stopping_speed_mps(free_m: float, decel_mps2: float, margin_m: float, latency_m: float = 0.0) -> float:
    """The fastest speed from which braking at ``decel_mps2`` stops ``margin_m`` before
    an obstacle ``free_m`` ahead, after ``latency_m`` of travel before the braking starts:
    ``sqrt(2 a (free - margin - latency))``, 0 when that is not positive, ``inf`` when
    nothing is ahead (``free_m`` infinite)."""
    if math.isinf(free_m):
        return math.inf
    room_m = free_m - margin_m - latency_m
    return math.sqrt(2.0 * decel_mps2 * room_m) if room_m > 0.0 else 0.0


def braking_horizon_m(speed_mps: float, decel_mps2: float, margin_m: float, latency_m: float = 0.0) -> float:
    """How far ahead a check must look for a robot at ``speed_mps`` to stop ``margin_m``
    short of what it finds: the stopping distance plus the margin and ``latency_m``."""
    return stopping_distance_m(abs(speed_mps), decel_mps2) + margin_m + latency_m


def free_distance_m(
    costmap: Costmap,
    pose: Pose2D,
    kappa_per_m: float,
    max_distance_m: float,
    current_cost: int,
    footprint: Footprint | None = None,
) -> float:
    """The free distance along the forward arc of curvature ``kappa_per_m`` from ``pose``
    (module docstring), searched up to ``max_distance_m``: the travel to the first
    blocked pose (0: the robot's own pose is blocked), ``inf`` when none within the
    search. ``current_cost`` is the cost under the robot (the centre check's band rule);
    with ``footprint`` the outline is checked instead."""
    if max_distance_m <= 0.0:
        return math.inf
    probe = VelocityCommand(PROBE_SPEED_MPS, PROBE_SPEED_MPS * kappa_per_m)
    if footprint is not None:
        check = arc_collision(costmap, pose, probe, footprint, max_distance_m / PROBE_SPEED_MPS)
        return math.inf if check.collision_time_s is None else check.collision_time_s * PROBE_SPEED_MPS
    blocked = arc_blocked_m(costmap, pose, kappa_per_m, max_distance_m, current_cost)
    return math.inf if blocked < 0.0 else blocked


@dataclass(frozen=True)
class BrakingArc:
    """The arc a braking bound is asked for: its curvature (1/m, + to the left), the
    speed the robot would drive on it (m/s), the travel before the next command takes
    over (m) and the cost under the robot (the centre check's band rule)."""

    kappa_per_m: float
    speed_mps: float
    latency_m: float
    current_cost: int


def beyond_band_m(costmap: Costmap, footprint: Footprint | None) -> float:
    """How much farther than ``costmap``'s inscribed radius ``footprint`` reaches from the
    robot's centre (0 without one): no inscribed cell within ``d`` plus this of the centre
    proves the outline clear of lethal cells for ``d`` of travel."""
    if footprint is None:
        return 0.0
    return max(0.0, footprint.circumscribed_radius_m - costmap.params.inscribed_radius_m)


def braking_speed_mps(
    costmap: Costmap,
    pose: Pose2D,
    arc: BrakingArc,
    decel_mps2: float,
    margin_m: float,
    footprint: Footprint | None = None,
    shortcut: bool = True,
) -> float:
    """The fastest speed on ``arc`` from which braking at ``decel_mps2`` stops ``margin_m``
    short of the first obstacle on it, ``arc.latency_m`` travelled first. The search looks
    as far as stopping from ``arc.speed_mps`` needs, so the result is ``inf`` (no bound)
    or at most that speed. ``shortcut``: a region the costmap's distance transform proves
    clear is not searched (False where unknown cells, which it does not see, may lie)."""
    if arc.speed_mps <= 0.0:
        return math.inf
    search_m = braking_horizon_m(arc.speed_mps, decel_mps2, margin_m, arc.latency_m)
    if shortcut and costmap.clear_within(pose.x_m, pose.y_m, search_m + beyond_band_m(costmap, footprint)):
        return math.inf
    free_m = free_distance_m(costmap, pose, arc.kappa_per_m, search_m, arc.current_cost, footprint)
    return stopping_speed_mps(free_m, decel_mps2, margin_m, arc.latency_m)


def angular_stopping_time_s(angular_radps: float, decel_radps2: float) -> float:
    """How long a turn at ``angular_radps`` takes to stop braking at ``decel_radps2``
    (``|w| / a``; ``inf`` for a turning robot that cannot brake)."""
    if angular_radps == 0.0:
        return 0.0
    return math.inf if decel_radps2 <= 0.0 else abs(angular_radps) / decel_radps2
