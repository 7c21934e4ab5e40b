"""What both pure-pursuit controllers share: the curvature of the arc to a carrot, the
(optionally velocity-scaled) lookahead distance and rate limits on a command."""

from __future__ import annotations


def curvature(x_m: float, y_m: float) -> float:
    """Pure-pursuit curvature ``2 y / L^2`` towards a robot-frame point (x, y); 0 for the
    robot's own position."""
    distance_sq = x_m * x_m + y_m * y_m
    return 0.0 if distance_sq < 1e-18 else 2.0 * y_m / distance_sq


def lookahead_distance(
    speed_mps: float,
    lookahead_m: float,
    lookahead_time_s: float | None,
    min_lookahead_m: float,
    max_lookahead_m: float,
) -> float:
    """The fixed ``lookahead_m`` when ``lookahead_time_s`` is None, else the velocity-scaled
    lookahead ``|speed| * lookahead_time_s`` clamped to [min_lookahead_m, max_lookahead_m]."""
    if lookahead_time_s is None:
        return lookahead_m
    return min(max(abs(speed_mps) * lookahead_time_s, min_lookahead_m), max_lookahead_m)


def rate_limited(
    target: float, current: float, max_increase: float, max_decrease: float, dt_s: float
) -> float:
    """``target``, moved from ``current`` by at most ``max_increase * dt`` away from zero
    and ``max_decrease * dt`` towards zero (pass the same rate twice for a symmetric
    limit)."""
    if abs(target) >= abs(current) and target * current >= 0.0:
        step = max_increase * dt_s
    else:
        step = max_decrease * dt_s
    return current + min(max(target - current, -step), step)
