"""Regulated pure pursuit (Nav2 parity) against hand-derived numbers.

Defaults used throughout unless a test says otherwise (RegulatedPurePursuitParams()):
desired 0.5 m/s, lookahead 0.6 m (min 0.3 m), rotate min/done 0.785/0.1 rad, rotate speed
1.8 rad/s, rotate gain 3.0 /s, angular accel 3.2 rad/s^2, linear accel/decel 1.0/1.5 m/s^2,
min radius 0.9 m, min regulated speed 0.25 m/s, cost scaling dist 0.6 m gain 1, approach
dist 0.6 m, min approach speed 0.05 m/s, sharp corner 0.6 rad, collision time 1.0 s and at
least 0.6 m (capped at the carrot). A fresh or reset controller starts in the rotating state,
so poses that should drive at once face the carrot within the done angle 0.1 rad.
Costmaps: inscribed 0.17 m, inflation 0.6 m, factor 5.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.config.params import yaml_keys
from robot_nav.config.reader import error_key, problem_of
from robot_nav.control import RegulatedPurePursuitController, RegulatedPurePursuitParams, VelocityCommand
from robot_nav.control.regulated_pure_pursuit import (
    COLLISION_AHEAD,
    approach_limited_speed,
    cost_limited_speed,
    curvature_limited_speed,
    obstacle_distance_from_cost,
    rate_limited,
    regulated_linear_speed,
    regulated_lookahead_m,
    remaining_length,
    rotation_speed,
    sharp_corner_ahead,
    should_rotate,
)
from robot_nav.costmap import INSCRIBED, LETHAL, NO_INFORMATION, Costmap, InflationParams, inflation_costmap
from robot_nav.costmap.inflation import inflation_cost
from robot_nav.errors import MapFormatError, ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.grid import GridSpec
from tests.helpers import grid_from_rows
from tests.oracles.arc import collision_imminent, projected_poses

P = RegulatedPurePursuitParams()
DT = 0.05
STILL = VelocityCommand(0.0, 0.0)
COSTMAP_PARAMS = InflationParams(inscribed_radius_m=0.17, inflation_radius_m=0.6, cost_scaling_factor=5.0)
RES = 0.05  # m per cell of the controller-test costmaps: 40 rows x 80 cols = 2 m x 4 m


def _costmap(rows: list[str], resolution_m: float = RES) -> Costmap:
    return inflation_costmap(grid_from_rows(rows, resolution_m=resolution_m), COSTMAP_PARAMS)


FREE_MAP = _costmap(["." * 80] * 40)
# a wall filling column 20 (x in [1.00, 1.05) m), top to bottom: its centre line is x = 1.025,
# so cells whose centres are within 0.17 m (x from 0.85 m) are INSCRIBED, and the cell
# [0.80, 0.85) (centre 0.825, 0.2 m away) costs floor(252 exp(-5 * 0.03)) = 216
WALL_MAP = _costmap(["." * 20 + "#" + "." * 59] * 40)


def _controller(costmap: Costmap = FREE_MAP, **changes: object) -> RegulatedPurePursuitController:
    return RegulatedPurePursuitController(dataclasses.replace(P, **changes), costmap)


# --------------------------------------------------------------------------- lookahead


def test_fixed_lookahead_ignores_speed() -> None:
    assert regulated_lookahead_m(P, 0.0) == 0.6
    assert regulated_lookahead_m(P, 2.0) == 0.6


def test_velocity_scaled_lookahead_is_speed_times_time_clamped() -> None:
    params = dataclasses.replace(P, use_velocity_scaled_lookahead_dist=True)  # time 1.5 s, [0.3, 0.9]
    assert regulated_lookahead_m(params, 0.4) == pytest.approx(0.6)  # 0.4 * 1.5
    assert regulated_lookahead_m(params, -0.4) == pytest.approx(0.6)  # |speed|: reversing looks as far
    assert regulated_lookahead_m(params, 0.1) == pytest.approx(0.3)  # 0.15 -> clamped up to min 0.3
    assert regulated_lookahead_m(params, 0.0) == pytest.approx(0.3)
    assert regulated_lookahead_m(params, 1.0) == pytest.approx(0.9)  # 1.5 -> clamped down to max 0.9


# --------------------------------------------------------------------------- regulations


def test_curvature_regulation_scales_by_radius_below_min_radius() -> None:
    # kappa 2.5 -> radius 0.4 < 0.9: 0.5 * 0.4 / 0.9 = 0.2222
    assert curvature_limited_speed(0.5, 2.5, P) == pytest.approx(0.5 * 0.4 / 0.9)
    assert curvature_limited_speed(0.5, -2.5, P) == pytest.approx(0.5 * 0.4 / 0.9)  # right turns too
    assert curvature_limited_speed(0.5, 1.0, P) == 0.5  # radius 1.0 >= 0.9: unchanged
    assert curvature_limited_speed(0.5, 1.0 / 0.9, P) == pytest.approx(0.5)  # exactly the min radius
    assert curvature_limited_speed(0.5, 0.0, P) == 0.5  # straight line
    off = dataclasses.replace(P, use_regulated_linear_velocity_scaling=False)
    assert curvature_limited_speed(0.5, 2.5, off) == 0.5


def test_obstacle_distance_of_free_and_inscribed_costs() -> None:
    costmap = FREE_MAP
    assert obstacle_distance_from_cost(0, costmap) == math.inf  # beyond the inflation radius
    for cost in (INSCRIBED, LETHAL, NO_INFORMATION):
        assert obstacle_distance_from_cost(cost, costmap) == pytest.approx(0.17)
    assert obstacle_distance_from_cost(252, costmap) == pytest.approx(0.17)  # ln(252/252) = 0


def test_obstacle_distance_inverts_a_mid_cost_within_one_cost_step() -> None:
    # d = 0.4: cost = floor(252 exp(-5 * (0.4 - 0.17))) = floor(252 * 0.31664) = floor(79.79) = 79
    cost = math.floor(252 * math.exp(-5 * (0.4 - 0.17)))
    assert cost == 79
    assert inflation_cost(np.array([0.4]), COSTMAP_PARAMS, RES)[0] == 79  # the costmap agrees
    # back: 0.17 - ln(79 / 252) / 5 = 0.17 + 1.16000 / 5 = 0.40200; cost 80 gives 0.39948
    back = obstacle_distance_from_cost(cost, FREE_MAP)
    assert back == pytest.approx(0.17 + math.log(252 / 79) / 5)
    one_step = back - obstacle_distance_from_cost(cost + 1, FREE_MAP)
    assert obstacle_distance_from_cost(cost + 1, FREE_MAP) <= 0.4 <= back  # floor: never nearer
    assert abs(back - 0.4) < one_step


def test_obstacle_distance_round_trips_the_inflation_band() -> None:
    # every distance in the band: cost(d) inverted is d or a little more, never beyond cost - 1's
    distances = np.linspace(0.18, 0.6, 43)
    for d, cost in zip(distances, inflation_cost(distances, COSTMAP_PARAMS, RES), strict=True):
        assert obstacle_distance_from_cost(int(cost) + 1, FREE_MAP) <= d + 1e-9
        assert d <= obstacle_distance_from_cost(int(cost), FREE_MAP) + 1e-9


def test_obstacle_distance_without_cost_decay_is_the_inscribed_radius() -> None:
    flat = Costmap(GridSpec(1, 1, 0.05), np.zeros((1, 1), np.uint8), InflationParams(0.17, 0.6, 0.0))
    assert obstacle_distance_from_cost(100, flat) == pytest.approx(0.17)


def test_cost_regulation_scales_by_distance_within_scaling_dist() -> None:
    assert cost_limited_speed(0.5, 0.3, P) == pytest.approx(0.25)  # 0.5 * 1.0 * 0.3 / 0.6
    assert cost_limited_speed(0.5, 0.6, P) == 0.5  # not closer than 0.6: unchanged
    assert cost_limited_speed(0.5, math.inf, P) == 0.5
    half_gain = dataclasses.replace(P, cost_scaling_gain=0.5)
    assert cost_limited_speed(0.5, 0.3, half_gain) == pytest.approx(0.125)  # 0.5 * 0.5 * 0.3 / 0.6
    off = dataclasses.replace(P, use_cost_regulated_linear_velocity_scaling=False)
    assert cost_limited_speed(0.5, 0.3, off) == 0.5


def test_approach_scaling_on_remaining_length() -> None:
    assert approach_limited_speed(0.5, 0.3, P) == pytest.approx(0.25)  # 0.5 * 0.3 / 0.6
    assert approach_limited_speed(0.5, 0.6, P) == 0.5  # at the approach distance: unchanged
    assert approach_limited_speed(0.5, 5.0, P) == 0.5
    assert approach_limited_speed(0.5, 0.03, P) == pytest.approx(0.05)  # 0.025 -> floor 0.05
    assert approach_limited_speed(0.5, 0.0, P) == pytest.approx(0.05)
    # the floor never lifts a slower speed: 0.02 * 0.03 / 0.6 = 0.001 -> min(0.02, 0.05) = 0.02
    assert approach_limited_speed(0.02, 0.03, P) == pytest.approx(0.02)


def test_regulated_speed_is_the_min_of_regulations_then_approach() -> None:
    assert regulated_linear_speed(0.0, math.inf, 5.0, P) == 0.5  # nothing regulates
    # radius 0.6 -> 0.5 * 0.6 / 0.9 = 0.3333; obstacle 0.36 m -> 0.5 * 0.36 / 0.6 = 0.3: min 0.3
    assert regulated_linear_speed(1.0 / 0.6, 0.36, 5.0, P) == pytest.approx(0.3)
    # obstacle 0.5 m -> 0.4167 > 0.3333: the curvature wins
    assert regulated_linear_speed(1.0 / 0.6, 0.5, 5.0, P) == pytest.approx(0.5 * 0.6 / 0.9)
    # radius 0.4 -> 0.2222, below the min regulated speed: floored to 0.25
    assert regulated_linear_speed(2.5, math.inf, 5.0, P) == pytest.approx(0.25)
    # obstacle 0.17 m -> 0.1417, floored to 0.25 as well
    assert regulated_linear_speed(0.0, 0.17, 5.0, P) == pytest.approx(0.25)


def test_regulated_speed_applies_approach_after_the_min_speed_floor() -> None:
    assert regulated_linear_speed(0.0, math.inf, 0.3, P) == pytest.approx(0.25)  # 0.5 * 0.3 / 0.6
    # floored 0.25, then approach: 0.25 * 0.3 / 0.6 = 0.125 (below the 0.25 floor)
    assert regulated_linear_speed(2.5, math.inf, 0.3, P) == pytest.approx(0.125)
    # 0.25 * 0.03 / 0.6 = 0.0125 -> min approach speed 0.05
    assert regulated_linear_speed(2.5, math.inf, 0.03, P) == pytest.approx(0.05)


def test_regulated_speed_floor_never_exceeds_desired() -> None:
    slow = dataclasses.replace(P, desired_linear_vel_mps=0.2)  # desired below the 0.25 floor
    # 0.2 * 0.4 / 0.9 = 0.0889 -> floor min(0.25, 0.2) = 0.2
    assert regulated_linear_speed(2.5, math.inf, 5.0, slow) == pytest.approx(0.2)


# --------------------------------------------------------------------------- rotation


def test_rotation_hysteresis() -> None:
    assert should_rotate(0.8, False, P)  # 0.8 > min 0.785: start
    assert should_rotate(-0.8, False, P)
    assert not should_rotate(0.785, False, P)  # strictly above
    assert not should_rotate(0.5, False, P)  # between done and min: do not start
    assert should_rotate(0.5, True, P)  # ... but go on once rotating
    assert should_rotate(-0.11, True, P)
    assert not should_rotate(0.05, True, P)  # below done 0.1: stop
    off = dataclasses.replace(P, use_rotate_to_heading=False)
    assert not should_rotate(3.0, False, off)
    assert not should_rotate(3.0, True, off)
    assert not should_rotate(3.0, True, off, crossed=True)


def test_rotation_stops_when_the_turn_crosses_the_heading_within_the_min_angle() -> None:
    # rotating, the error changed sign: stop at once if |error| <= min 0.785, done angle or not
    assert not should_rotate(0.5, True, P, crossed=True)
    assert not should_rotate(-0.2, True, P, crossed=True)
    assert not should_rotate(0.785, True, P, crossed=True)  # <= the min angle: stops
    assert should_rotate(0.5, True, P)  # the same errors without the crossing go on
    assert should_rotate(-0.2, True, P)
    # crossed, but still beyond the min angle (an overshoot past +-pi): goes on
    assert should_rotate(0.9, True, P, crossed=True)
    assert should_rotate(-2.0, True, P, crossed=True)
    # crossed below the done angle: stops, as without the crossing
    assert not should_rotate(0.05, True, P, crossed=True)
    # not rotating, the crossing changes nothing: start above the min angle only
    assert should_rotate(0.9, False, P, crossed=True)
    assert not should_rotate(0.5, False, P, crossed=True)


def test_rotation_speed_cap_settling_and_braking() -> None:
    # min(cap 1.8, braking sqrt(2 * 3.2 * |e|), settling 3.0 * |e|)
    # error 1.0: braking 2.53, settling 3.0 -> capped at 1.8
    assert rotation_speed(1.0, P) == pytest.approx(1.8)
    assert rotation_speed(-1.0, P) == pytest.approx(-1.8)
    # error 0.6: settling 3.0 * 0.6 = 1.8 meets the cap (braking sqrt(3.84) = 1.96)
    assert rotation_speed(0.6, P) == pytest.approx(1.8)
    # error 0.5: braking sqrt(3.2) = 1.789 < 1.8, but settling 1.5 is lower still
    assert rotation_speed(0.5, P) == pytest.approx(1.5)
    # error 0.2: braking sqrt(1.28) = 1.131, settling 0.6: 0.6
    assert rotation_speed(0.2, P) == pytest.approx(0.6)
    assert rotation_speed(-0.2, P) == pytest.approx(-0.6)
    assert rotation_speed(0.05, P) == pytest.approx(0.15)  # 3.0 * 0.05
    assert rotation_speed(0.0, P) == 0.0
    # with the defaults the braking curve never binds: settling 3 |e| < sqrt(6.4 |e|) for
    # |e| < 6.4 / 9 = 0.711, and the cap takes over from |e| = 0.6. A lower accel 0.5 makes
    # it bind: error 0.25 -> braking sqrt(2 * 0.5 * 0.25) = 0.5 < settling 0.75 < cap 1.8
    gentle = dataclasses.replace(P, max_angular_accel_radps2=0.5)
    assert rotation_speed(0.25, gentle) == pytest.approx(0.5)
    assert rotation_speed(-0.25, gentle) == pytest.approx(-0.5)
    # a higher gain 10 /s: error 0.1 -> settling 1.0 > braking sqrt(0.64) = 0.8: 0.8;
    # error 0.01 -> settling 0.1 < braking sqrt(0.064) = 0.253: 0.1
    stiff = dataclasses.replace(P, rotate_to_heading_gain_per_s=10.0)
    assert rotation_speed(0.1, stiff) == pytest.approx(0.8)
    assert rotation_speed(0.01, stiff) == pytest.approx(0.1)


# --------------------------------------------------------------------------- rate limits


def test_rate_limit_increase_and_decrease() -> None:
    # increase 1.0, decrease 1.5, dt 0.1: steps 0.1 away from zero, 0.15 towards zero
    assert rate_limited(0.5, 0.0, 1.0, 1.5, 0.1) == pytest.approx(0.1)
    assert rate_limited(0.5, 0.3, 1.0, 1.5, 0.1) == pytest.approx(0.4)
    assert rate_limited(0.0, 0.5, 1.0, 1.5, 0.1) == pytest.approx(0.35)
    assert rate_limited(0.45, 0.5, 1.0, 1.5, 0.1) == pytest.approx(0.45)  # within a step: reached
    assert rate_limited(0.55, 0.5, 1.0, 1.5, 0.1) == pytest.approx(0.55)
    # mirrored for negative speeds
    assert rate_limited(-0.5, 0.0, 1.0, 1.5, 0.1) == pytest.approx(-0.1)
    assert rate_limited(0.0, -0.5, 1.0, 1.5, 0.1) == pytest.approx(-0.35)


def test_rate_limit_across_a_sign_change_uses_the_decrease_limit() -> None:
    # 0.1 -> -0.5: the step counts as a decrease, 0.15: 0.1 - 0.15 = -0.05
    assert rate_limited(-0.5, 0.1, 1.0, 1.5, 0.1) == pytest.approx(-0.05)
    assert rate_limited(0.5, -0.1, 1.0, 1.5, 0.1) == pytest.approx(0.05)
    # starting from rest is an increase in either direction
    assert rate_limited(-0.5, 0.0, 1.0, 1.5, 0.1) == pytest.approx(-0.1)


# --------------------------------------------------------------------------- projection / collision
# (the numpy oracle, tests/oracles/arc.py, against hand-derived numbers; the compiled check
# against the oracle at the end of this file)


def test_projected_poses_straight_line() -> None:
    # facing +y at 0.5 m/s for 1 s, 0.1 m steps: 0.5 / 0.1 = 5 points 0.1 m apart
    points = projected_poses(Pose2D(1.0, 2.0, math.pi / 2), 0.5, 0.0, 1.0, 0.1)
    assert points.shape == (5, 2)
    assert points == pytest.approx(np.array([[1.0, 2.0 + 0.1 * k] for k in range(1, 6)]))
    # 0.45 m in 0.1 m steps: ceil(4.5) = 5 points 0.09 m apart, the last at the horizon
    points = projected_poses(Pose2D(0.0, 0.0, 0.0), 0.45, 0.0, 1.0, 0.1)
    assert len(points) == 5
    assert np.diff(points[:, 0]) == pytest.approx(np.full(4, 0.09))
    assert points[-1] == pytest.approx([0.45, 0.0])
    # reversing projects backwards
    assert projected_poses(Pose2D(0.0, 0.0, 0.0), -0.5, 0.0, 1.0, 0.1)[-1] == pytest.approx([-0.5, 0.0])


def test_projected_poses_quarter_circle() -> None:
    # v = 1, w = 1: radius 1 about (0, 1); after pi/2 s the heading is +y at (1, 1)
    points = projected_poses(Pose2D(0.0, 0.0, 0.0), 1.0, 1.0, math.pi / 2, 0.1)
    assert points[-1] == pytest.approx([1.0, 1.0])
    assert len(points) == math.ceil((math.pi / 2) / 0.1)  # travel pi/2 m in 0.1 m steps: 16
    assert np.hypot(points[:, 0], points[:, 1] - 1.0) == pytest.approx(np.ones(len(points)))
    # turning right (w = -1) mirrors it to (1, -1)
    assert projected_poses(Pose2D(0.0, 0.0, 0.0), 1.0, -1.0, math.pi / 2, 0.1)[-1] == pytest.approx(
        [1.0, -1.0]
    )


def test_projected_poses_turning_in_place_stays_put() -> None:
    # 1 rad/s for 1 s: swept 1 rad * 0.2 m / 0.05 m = 4 points, all at the pose
    points = projected_poses(Pose2D(0.3, 0.4, 1.0), 0.0, 1.0, 1.0, 0.05)
    assert points == pytest.approx(np.tile([0.3, 0.4], (4, 1)))


def test_collision_imminent_on_a_hand_built_costmap() -> None:
    # one row of 0.1 m cells: unknown, 3 free, a wall, 5 free
    costmap = _costmap(["?...#....."], resolution_m=0.1)
    # distances from the wall centre 0.45: 0.4 -> 79, 0.3 -> 252 exp(-0.65) = 131.6 -> 131,
    # 0.2 -> 252 exp(-0.15) = 216.9 -> 216, 0.1 <= 0.17 -> INSCRIBED
    assert costmap.cost[0].tolist() == [
        NO_INFORMATION,
        131,
        216,
        INSCRIBED,
        LETHAL,
        INSCRIBED,
        216,
        131,
        79,
        48,
    ]
    assert not collision_imminent(costmap, np.array([[0.25, 0.05], [0.65, 0.05], [0.95, 0.05]]))
    assert collision_imminent(costmap, np.array([[0.25, 0.05], [0.35, 0.05]]))  # inscribed cell
    assert collision_imminent(costmap, np.array([[0.45, 0.05]]))  # the wall itself
    assert collision_imminent(costmap, np.array([[0.05, 0.05]]))  # unknown cell
    assert collision_imminent(costmap, np.array([[1.05, 0.05]]))  # off the map
    assert collision_imminent(costmap, np.array([[0.25, -0.01]]))


def test_collision_imminent_lets_a_robot_in_the_inscribed_band_get_out() -> None:
    # the same row: cells 0.05 unknown, 0.15 131, 0.25 216, 0.35 INSCRIBED, 0.45 LETHAL, ...
    costmap = _costmap(["?...#....."], resolution_m=0.1)
    inscribed_cells = np.array([[0.35, 0.05], [0.55, 0.05]])
    assert collision_imminent(costmap, inscribed_cells)  # current cost 0 (default): 253 collides
    assert collision_imminent(costmap, inscribed_cells, current_cost=216)
    # a robot already at INSCRIBED may cross inscribed cells only on a motion that gets out
    assert not collision_imminent(costmap, np.array([[0.35, 0.05], [0.25, 0.05]]), INSCRIBED)
    assert collision_imminent(costmap, np.array([[0.25, 0.05], [0.35, 0.05]]), INSCRIBED)  # back in
    assert collision_imminent(costmap, inscribed_cells, current_cost=INSCRIBED)  # ends inscribed
    # ... and never the wall, an unknown cell or off the map
    assert collision_imminent(costmap, np.array([[0.45, 0.05], [0.65, 0.05]]), INSCRIBED)
    assert collision_imminent(costmap, np.array([[0.05, 0.05]]), INSCRIBED)
    assert collision_imminent(costmap, np.array([[1.05, 0.05]]), INSCRIBED)
    # a robot on the wall itself (LETHAL) may leave it away from it, not cross it
    assert not collision_imminent(costmap, np.array([[0.35, 0.05], [0.25, 0.05]]), LETHAL)
    assert collision_imminent(costmap, np.array([[0.45, 0.05], [0.65, 0.05]]), LETHAL)


# --------------------------------------------------------------------------- sharp corners

# an L: 1 m along +x, then 1 m along +y; the vertex (1, 0) turns by pi/2 > 0.6
L_PATH = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
L_TURNS = np.array([0.0, math.pi / 2, 0.0])  # as turn_angles gives them


def test_sharp_corner_beyond_the_lookahead_keeps_it() -> None:
    # robot at (0.2, 0): the vertex is 0.8 m away, beyond the 0.6 m lookahead
    assert sharp_corner_ahead(L_PATH, L_TURNS, 0, 0.2, 0.0, 0.6, P) == 0.6
    # past the vertex (on segment 1) there is no vertex left to look at
    assert sharp_corner_ahead(L_PATH, L_TURNS, 1, 1.0, 0.2, 0.6, P) == 0.6


def test_sharp_corner_within_the_lookahead_shortens_it_to_the_vertex() -> None:
    # robot at (0.6, 0): the vertex is 0.4 m away (>= min lookahead 0.3): lookahead 0.4
    assert sharp_corner_ahead(L_PATH, L_TURNS, 0, 0.6, 0.0, 0.6, P) == pytest.approx(0.4)
    # exactly at the lookahead: 0.6 m from (0.4, 0) is still within it
    assert sharp_corner_ahead(L_PATH, L_TURNS, 0, 0.4, 0.0, 0.6, P) == pytest.approx(0.6)
    # straight-line distance, not along the path: from (0.7, 0.3) it is hypot(0.3, 0.3) = 0.4243
    assert sharp_corner_ahead(L_PATH, L_TURNS, 0, 0.7, 0.3, 0.6, P) == pytest.approx(math.hypot(0.3, 0.3))
    # at the min lookahead itself (0.3 m) it still stops at the vertex
    assert sharp_corner_ahead(L_PATH, L_TURNS, 0, 0.7, 0.0, 0.6, P) == pytest.approx(0.3)


def test_sharp_corner_within_min_lookahead_looks_past_it() -> None:
    # robot at (0.8, 0): the vertex is 0.2 m away, < min lookahead 0.3: the full lookahead
    assert sharp_corner_ahead(L_PATH, L_TURNS, 0, 0.8, 0.0, 0.6, P) == 0.6
    assert sharp_corner_ahead(L_PATH, L_TURNS, 0, 1.0, 0.0, 0.6, P) == 0.6  # at the vertex


def test_gentle_corners_are_ignored_and_later_sharp_ones_found() -> None:
    # a vertex turning by atan(0.5) = 0.4636 < 0.6 keeps the lookahead
    gentle = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.5]])
    assert sharp_corner_ahead(gentle, np.array([0.0, math.atan(0.5), 0.0]), 0, 0.6, 0.0, 0.6, P) == 0.6
    # (0.5, 0) turns by 0.4636, then (1.0, 0.25) by pi/2 - 0.4636 = 1.107 > 0.6: from
    # (0.45, 0) the second is hypot(0.55, 0.25) = 0.6042 away, inside a 0.8 m lookahead
    zigzag = np.array([[0.0, 0.0], [0.5, 0.0], [1.0, 0.25], [1.0, 1.0]])
    turns = np.array([0.0, math.atan(0.5), math.pi / 2 - math.atan(0.5), 0.0])
    assert sharp_corner_ahead(zigzag, turns, 0, 0.45, 0.0, 0.8, P) == pytest.approx(math.hypot(0.55, 0.25))
    assert sharp_corner_ahead(zigzag, turns, 0, 0.45, 0.0, 0.6, P) == 0.6  # 0.6042 > 0.6
    # the angle threshold is a parameter: 0.4 makes the first vertex sharp, 0.05 m away
    # (< min lookahead 0.3: the full lookahead)
    strict = dataclasses.replace(P, sharp_corner_angle_rad=0.4)
    assert sharp_corner_ahead(zigzag, turns, 0, 0.45, 0.0, 0.8, strict) == 0.8
    assert sharp_corner_ahead(zigzag, turns, 0, 0.1, 0.0, 0.8, strict) == pytest.approx(0.4)


def test_remaining_length() -> None:
    cumulative = np.array([0.0, 1.0, 3.0, 6.0])
    assert remaining_length(cumulative, 0, 0.0) == pytest.approx(6.0)
    assert remaining_length(cumulative, 1, 0.25) == pytest.approx(4.5)  # 6 - (1 + 0.25 * 2)
    assert remaining_length(cumulative, 2, 1.0) == pytest.approx(0.0)


# --------------------------------------------------------------------------- controller

STRAIGHT = np.array([[0.5, 0.5], [3.5, 0.5]])


def test_accelerates_at_max_linear_accel_against_measured_velocity() -> None:
    controller = _controller()
    controller.set_path(STRAIGHT)
    pose = Pose2D(0.5, 0.5, 0.0)
    # 0 + 1.0 * 0.05 = 0.05, then from the measured 0.05: 0.10
    cmd = controller.command(pose, STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (pytest.approx(0.05), pytest.approx(0.0))
    assert controller.command(pose, VelocityCommand(0.05, 0.0), DT).linear_mps == pytest.approx(0.10)
    # the limit follows the measured speed, not the last command: measured 0.3 -> 0.35
    assert controller.command(pose, VelocityCommand(0.3, 0.0), DT).linear_mps == pytest.approx(0.35)
    # capped at desired 0.5, and decelerates at 1.5 m/s^2 from above it: 0.8 - 0.075 = 0.725
    assert controller.command(pose, VelocityCommand(0.48, 0.0), DT).linear_mps == pytest.approx(0.5)
    assert controller.command(pose, VelocityCommand(0.8, 0.0), DT).linear_mps == pytest.approx(0.725)
    assert controller.stop_reason is None


def test_rotates_in_place_with_hysteresis() -> None:
    controller = _controller()
    controller.set_path(STRAIGHT)
    # carrot at (1.1, 0.5), straight ahead of yaw 0, so the heading error is -yaw
    cmd = controller.command(Pose2D(0.5, 0.5, math.pi / 2), STILL, DT)  # error -pi/2
    assert cmd.linear_mps == 0.0
    assert cmd.angular_radps == pytest.approx(-3.2 * DT)  # towards -1.8, accel 3.2: -0.16
    cmd = controller.command(Pose2D(0.5, 0.5, math.pi / 2), VelocityCommand(0.0, -1.8), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-1.8))
    # error -0.6 < min angle, but rotating: goes on
    cmd = controller.command(Pose2D(0.5, 0.5, 0.6), VelocityCommand(0.0, -1.8), DT)
    assert cmd.linear_mps == 0.0
    assert cmd.angular_radps < 0.0
    # error -0.3: target -min(1.8, sqrt(2 * 3.2 * 0.3) = 1.386, 3.0 * 0.3 = 0.9) = -0.9,
    # from -1.8 by 0.16: -1.64; from -1.0 it is reached: -0.9
    cmd = controller.command(Pose2D(0.5, 0.5, 0.3), VelocityCommand(0.0, -1.8), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-1.64))
    cmd = controller.command(Pose2D(0.5, 0.5, 0.3), VelocityCommand(0.0, -1.0), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-0.9))
    # error -0.05 < done 0.1: drives off, 0 + 1.0 * 0.05
    cmd = controller.command(Pose2D(0.5, 0.5, 0.05), STILL, DT)
    assert cmd.linear_mps == pytest.approx(0.05)
    # error -0.5 again: below the min angle, so it does not start rotating again
    cmd = controller.command(Pose2D(0.5, 0.5, 0.5), VelocityCommand(0.05, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.10)
    assert controller.stop_reason is None


def test_rotate_to_heading_off_never_rotates() -> None:
    controller = _controller(use_rotate_to_heading=False)
    controller.set_path(STRAIGHT)
    cmd = controller.command(Pose2D(0.5, 0.5, math.pi / 2), STILL, DT)
    assert cmd.linear_mps == pytest.approx(0.05)


def test_starts_by_turning_to_the_path_heading() -> None:
    controller = _controller()
    controller.set_path(STRAIGHT)
    # error -0.3, between done 0.1 and min 0.785: a fresh controller turns first;
    # target -min(1.8, 1.386, 0.9) = -0.9, from rest by 3.2 * 0.05: -0.16
    cmd = controller.command(Pose2D(0.5, 0.5, 0.3), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-0.16))
    # error -0.2: target -0.6, from -0.16 by 0.16: -0.32
    cmd = controller.command(Pose2D(0.5, 0.5, 0.2), VelocityCommand(0.0, -0.16), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-0.32))
    # error -0.05 < done 0.1: drives off, 0 + 1.0 * 0.05
    assert controller.command(Pose2D(0.5, 0.5, 0.05), STILL, DT).linear_mps == pytest.approx(0.05)
    assert controller.stop_reason is None
    # facing the carrot within the done angle already, a fresh controller drives at once
    fresh = _controller()
    fresh.set_path(STRAIGHT)
    assert fresh.command(Pose2D(0.5, 0.5, 0.05), STILL, DT).linear_mps == pytest.approx(0.05)
    # and without rotate-to-heading it never turns in place first
    no_turn = _controller(use_rotate_to_heading=False)
    no_turn.set_path(STRAIGHT)
    assert no_turn.command(Pose2D(0.5, 0.5, 0.3), STILL, DT).linear_mps == pytest.approx(0.05)


def test_set_path_keeps_rotation_state_and_reset_restarts_it() -> None:
    controller = _controller()
    controller.set_path(STRAIGHT)
    # error -0.05: the initial turn is done at once, it drives; then error -0.3 (between
    # done and min) does not start a rotation
    assert controller.command(Pose2D(0.5, 0.5, 0.05), STILL, DT).linear_mps == pytest.approx(0.05)
    assert controller.command(Pose2D(0.5, 0.5, 0.3), STILL, DT).linear_mps == pytest.approx(0.05)
    # a new path along +x from the same place keeps the driving state: error -0.3 drives
    controller.set_path(np.array([[0.5, 0.5], [2.5, 0.5]]))
    assert controller.command(Pose2D(0.5, 0.5, 0.3), STILL, DT).linear_mps == pytest.approx(0.05)
    # ... and the rotating state: error -pi/2 starts a rotation, error -0.3 on a new path goes on
    assert controller.command(Pose2D(0.5, 0.5, math.pi / 2), STILL, DT).linear_mps == 0.0
    controller.set_path(STRAIGHT)
    cmd = controller.command(Pose2D(0.5, 0.5, 0.3), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-0.16))  # still rotating
    # drive again (error -0.05 < done), then reset: back to the initial turn, so error -0.3,
    # which did not start a rotation while driving, rotates
    assert controller.command(Pose2D(0.5, 0.5, 0.05), STILL, DT).linear_mps == pytest.approx(0.05)
    assert controller.command(Pose2D(0.5, 0.5, 0.3), STILL, DT).linear_mps == pytest.approx(0.05)
    controller.reset()
    cmd = controller.command(Pose2D(0.5, 0.5, 0.3), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-0.16))
    assert controller.stop_reason is None


def test_rotation_stops_once_the_turn_crosses_the_heading() -> None:
    controller = _controller()
    controller.set_path(STRAIGHT)
    # error +0.3 (yaw -0.3): the initial turn, target +0.9, from rest: +0.16
    cmd = controller.command(Pose2D(0.5, 0.5, -0.3), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(0.16))
    # it overshoots to yaw 0.2, error -0.2: the sign changed within the min angle, so it
    # drives although 0.2 > done 0.1. Carrot (1.1, 0.5) in the robot frame: (0.6 cos 0.2,
    # -0.6 sin 0.2) = (0.588, -0.119), kappa = 2 * -0.119 / 0.36 = -0.662 (radius 1.51 > 0.9):
    # 0.5 m/s, -0.331 rad/s, from rest: 0.05 and -0.16
    cmd = controller.command(Pose2D(0.5, 0.5, 0.2), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (pytest.approx(0.05), pytest.approx(-0.16))
    # without the crossing (a fresh controller at the same pose) it goes on turning: -0.6 -> -0.16
    fresh = _controller()
    fresh.set_path(STRAIGHT)
    cmd = fresh.command(Pose2D(0.5, 0.5, 0.2), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(-0.16))


def test_set_path_follows_the_new_path_from_its_beginning() -> None:
    controller = _controller()
    controller.set_path(STRAIGHT)
    controller.command(Pose2D(2.0, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)  # progress to 1.5 m
    # a new path 0.3 m long from the robot: remaining 0.3, approach 0.5 * 0.3 / 0.6 = 0.25
    controller.set_path(np.array([[2.0, 0.5], [2.3, 0.5]]))
    cmd = controller.command(Pose2D(2.0, 0.5, 0.0), VelocityCommand(0.25, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.25)


def test_approach_slows_with_remaining_path_length() -> None:
    controller = _controller()
    controller.set_path(np.array([[0.5, 0.5], [1.5, 0.5]]))  # 1 m long
    # remaining 0.7 >= 0.6: full speed
    assert controller.command(Pose2D(0.8, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT).linear_mps == 0.5
    # remaining 0.3: 0.5 * 0.3 / 0.6 = 0.25 (fed at that speed, so the rate limit is idle)
    cmd = controller.command(Pose2D(1.2, 0.5, 0.0), VelocityCommand(0.25, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.25)
    # remaining 0.06: 0.05 floor; decelerating from 0.1 by 1.5 * 0.05 = 0.075 reaches it
    cmd = controller.command(Pose2D(1.44, 0.5, 0.0), VelocityCommand(0.1, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.05)


def test_approach_uses_path_length_not_straight_line_distance() -> None:
    # a U: 3 m out along y = 0.5, 0.4 m up, 3 m back; its end (0.5, 0.9) is 0.4 m from the
    # robot in a straight line (0.5 * 0.4 / 0.6 = 0.333 if that were used) but 6.4 m along it
    u_path = np.array([[0.5, 0.5], [3.5, 0.5], [3.5, 0.9], [0.5, 0.9]])
    controller = _controller()
    controller.set_path(u_path)
    cmd = controller.command(Pose2D(0.5, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.5)
    assert cmd.angular_radps == pytest.approx(0.0)


def test_projection_search_window_does_not_jump_to_a_nearby_path_end() -> None:
    # a loop whose end (0.5, 0.6) is 0.02 m from the robot, 0.08 m from the first leg; cumulative
    # lengths 0, 3, 4, 7, 7.9: the 2 m search window holds only the first leg, so the robot
    # stays at its beginning with 7.9 m to go. Carrot: y = 0.5 at x = 0.5 + sqrt(0.36 - 0.0064)
    # = 1.0946, local (0.5946, -0.08), kappa = 2 * -0.08 / 0.36 = -0.444: radius 2.25 > 0.9
    loop = np.array([[0.5, 0.5], [3.5, 0.5], [3.5, 1.5], [0.5, 1.5], [0.5, 0.6]])
    controller = _controller()
    controller.set_path(loop)
    # first a tick on the first leg facing along it, so that the initial turn is done (the
    # error atan2(-0.08, 0.5946) = -0.134 exceeds the done angle 0.1 but not the min 0.785)
    assert controller.command(Pose2D(0.5, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT).linear_mps == 0.5
    angular = 0.5 * -0.08 * 2 / 0.36  # v * kappa = -0.2222, fed as measured: no rate limit
    cmd = controller.command(Pose2D(0.5, 0.58, 0.0), VelocityCommand(0.5, angular), DT)
    assert cmd.linear_mps == pytest.approx(0.5)
    assert cmd.angular_radps == pytest.approx(angular, rel=1e-6)


def test_drives_to_a_sharp_corner_then_turns_there() -> None:
    controller = _controller()
    controller.set_path(np.array([[0.5, 0.5], [1.5, 0.5], [1.5, 1.9]]))  # an L, vertex (1.5, 0.5)
    # at (1.1, 0.5) the vertex is 0.4 m away: lookahead 0.4, carrot on the vertex, straight
    # ahead (not at (1.5, 0.5 + sqrt(0.36 - 0.16)) = (1.5, 0.947) on the second leg, which would
    # be atan2(0.447, 0.4) = 0.841 > 0.785 off and start a rotation); remaining 1.8 m: 0.5 m/s
    cmd = controller.command(Pose2D(1.1, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (pytest.approx(0.5), pytest.approx(0.0))
    # at (1.3, 0.5) it is 0.2 m < min lookahead 0.3: the full 0.6 m, carrot (1.5, 0.5 +
    # sqrt(0.36 - 0.04)) = (1.5, 1.066), error atan2(0.566, 0.2) = 1.23 > 0.785: turns in place,
    # target 1.8, from rest 0.16
    cmd = controller.command(Pose2D(1.3, 0.5, 0.0), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(0.16))


def test_cost_under_the_robot_slows_it() -> None:
    controller = _controller(WALL_MAP, use_collision_detection=False)
    controller.set_path(np.array([[0.3, 0.5], [0.3, 1.9]]))  # along +y, parallel to the wall
    # robot at x = 0.325 (cell centre): 0.7 m from the wall centre 1.025, beyond inflation: cost 0
    assert (
        controller.command(Pose2D(0.325, 0.5, math.pi / 2), VelocityCommand(0.5, 0.0), DT).linear_mps == 0.5
    )
    controller.set_path(np.array([[0.525, 0.5], [0.525, 1.9]]))
    # x = 0.525: 0.5 m away, cost floor(252 exp(-5 * 0.33)) = 48, read back as
    # 0.17 + ln(252 / 48) / 5 = 0.5016 m: 0.5 * 0.5016 / 0.6 = 0.418 (fed that, so no rate limit)
    expected = 0.5 * (0.17 + math.log(252 / 48) / 5) / 0.6
    cmd = controller.command(Pose2D(0.525, 0.5, math.pi / 2), VelocityCommand(expected, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(expected)


def test_half_lookahead_retry_drives_on_towards_a_wall() -> None:
    controller = _controller(WALL_MAP)
    controller.set_path(STRAIGHT)  # through the wall at x = 1.0
    # cost at x = 0.525 (0.5 m from the wall): 48 -> 0.418 m/s; decel from 0.5 by 0.075 -> 0.425.
    # carrot 0.6 m ahead at x = 1.125: max(0.425 * 1 s, 0.6) = 0.6 m, to 1.125, through the
    # INSCRIBED band from 0.85 and the wall: collides. Half (0.3 m, x = 0.825): 0.3 m, to the
    # cost-216 cell [0.80, 0.85): free, so it drives on straight at 0.425
    cmd = controller.command(Pose2D(0.525, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (pytest.approx(0.425), 0.0)
    assert controller.stop_reason is None


def test_stops_for_a_wall_ahead_and_clears_when_free() -> None:
    controller = _controller(WALL_MAP)
    controller.set_path(STRAIGHT)  # through the wall at x = 1.0
    # from x = 0.725 every carrot collides: 0.6 m to 1.325, 0.3 m to 1.025 (the wall), and
    # the quarter 0.15 m to 0.875, in the INSCRIBED cell [0.85, 0.90): stop, no deceleration
    # limit; the quarter carrot is straight ahead, so no turn either
    cmd = controller.command(Pose2D(0.725, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, 0.0)
    assert controller.stop_reason == COLLISION_AHEAD == "collision ahead"
    # the way is free again (the wall has gone from the costmap): it drives, the reason clears
    # (error 0 ends the rotation it entered at once)
    controller.costmap = FREE_MAP
    cmd = controller.command(Pose2D(0.725, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.5)
    assert controller.stop_reason is None
    # and with the wall back, a path turned away from it drives too: cost 131 at x = 0.725
    # (0.3 m from the wall) reads back as 0.17 + ln(252 / 131) / 5 = 0.3008 m -> 0.2507 m/s,
    # decelerating from 0.5 by 0.075: 0.425; 0.6 m up along x = 0.725 stays at cost 131
    controller.costmap = WALL_MAP
    controller.command(Pose2D(0.725, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert controller.stop_reason == COLLISION_AHEAD
    controller.set_path(np.array([[0.725, 0.5], [0.725, 1.9]]))
    cmd = controller.command(Pose2D(0.725, 0.5, math.pi / 2), VelocityCommand(0.5, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.425)
    assert controller.stop_reason is None


# a post (one cell, x in [1.00, 1.05), y in [0.50, 0.55), centre (1.025, 0.525)) beside a
# path along y = 0.425, 0.1 m from the post's centre: the path crosses the post's INSCRIBED
# cells (centres within 0.17 m) about x = 0.9-1.15 and is clear again by x = 1.2
POST_MAP = _costmap(["." * 80] * 29 + ["." * 20 + "#" + "." * 59] + ["." * 80] * 10)
BESIDE_POST = np.array([[0.0, 0.425], [3.0, 0.425]])


def _person_over(base: Costmap, x_m: float, y_m: float, with_base: bool) -> Costmap:
    """``base`` with a person's INSCRIBED cost over the cells round (x_m, y_m) (a person
    standing close), as the people layer lays it over the live costmap."""
    cost = base.cost.copy()
    row, col = base.spec.world_to_cell(x_m, y_m)
    cost[row - 1 : row + 2, col - 1 : col + 2] = np.maximum(
        cost[row - 1 : row + 2, col - 1 : col + 2], INSCRIBED
    )
    return Costmap(base.spec, cost, base.params, base.obstacle_distance_m, base=base if with_base else None)


def test_a_person_close_by_does_not_let_the_robot_cut_into_a_walls_inscribed_band() -> None:
    # robot at (0.75, 0.425) facing +x (cell centre (0.775, 0.425), 0.27 m from the post:
    # cost 153). Carrots 0.6 m (x 1.35), 0.3 m (1.05) and 0.15 m (0.9) all cross or end in
    # the post's INSCRIBED cells: on the map alone it stops
    pose, moving = Pose2D(0.75, 0.425, 0.0), VelocityCommand(0.5, 0.0)
    alone = _controller(POST_MAP)
    alone.set_path(BESIDE_POST)
    assert alone.command(pose, moving, DT) == VelocityCommand(0.0, 0.0)
    assert alone.stop_reason == COLLISION_AHEAD
    # a person's INSCRIBED cost under the robot, on a one-layer costmap: the robot counts
    # as inside an inscribed band, and the full carrot's motion (through the post's band,
    # ending clear of it, never lethal) counts as getting out: it drives (at 0.25 m/s, the
    # cost regulation's least at an INSCRIBED cost, reached from 0.5 at 1.5 m/s^2: 0.425)
    flat = _controller(_person_over(POST_MAP, 0.775, 0.425, with_base=False))
    flat.set_path(BESIDE_POST)
    assert flat.command(pose, moving, DT).linear_mps == pytest.approx(0.425)
    assert flat.stop_reason is None
    # the same costs as a layer over the map (the people layer over the live costmap): on
    # the map the robot is not inscribed, so the post's band stops it as on the map alone
    layered = _controller(_person_over(POST_MAP, 0.775, 0.425, with_base=True))
    layered.set_path(BESIDE_POST)
    assert layered.command(pose, moving, DT) == VelocityCommand(0.0, 0.0)
    assert layered.stop_reason == COLLISION_AHEAD


def test_a_robot_inside_a_walls_inscribed_band_may_still_leave_it_under_a_person() -> None:
    # robot at (1.125, 0.425) facing +x, in the post's INSCRIBED cells on the map itself
    # (cell centre 0.14 m from the post's): the motion out (ending at x 1.725) is allowed
    # with or without a person's cost on top
    pose, moving = Pose2D(1.125, 0.425, 0.0), VelocityCommand(0.5, 0.0)
    assert int(POST_MAP.cost_at_world(pose.x_m, pose.y_m)) == INSCRIBED
    for costmap in (POST_MAP, _person_over(POST_MAP, 1.125, 0.425, with_base=True)):
        controller = _controller(costmap)
        controller.set_path(BESIDE_POST)
        # (slowed by the cost regulation as above)
        assert controller.command(pose, moving, DT).linear_mps == pytest.approx(0.425)
        assert controller.stop_reason is None


def test_a_costmap_base_must_share_its_grid() -> None:
    with pytest.raises(MapFormatError):
        Costmap(FREE_MAP.spec, FREE_MAP.cost.copy(), COSTMAP_PARAMS, base=_costmap(["." * 10] * 10))


def test_min_collision_check_distance_stops_a_slow_robot_creeping_into_a_wall() -> None:
    # from rest at x = 0.725: 0.05 m/s, so 1 s of travel is only 0.05 m (to 0.775, cost 168).
    # The check covers max(0.05, 0.6) = 0.6 m capped at each carrot (0.6, 0.3, 0.15 m): as
    # above, all collide, so it stops
    controller = _controller(WALL_MAP)
    controller.set_path(STRAIGHT)
    cmd = controller.command(Pose2D(0.725, 0.5, 0.0), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, 0.0)
    assert controller.stop_reason == COLLISION_AHEAD
    # projecting only the 1 s of travel, it would creep on towards the wall
    creeping = _controller(WALL_MAP, min_collision_check_dist_m=0.0)
    creeping.set_path(STRAIGHT)
    assert creeping.command(Pose2D(0.725, 0.5, 0.0), STILL, DT).linear_mps == pytest.approx(0.05)
    assert creeping.stop_reason is None


def test_quarter_lookahead_retry_steers_back_along_the_path() -> None:
    # a wall along row y in [1.00, 1.05) (centre 1.025): INSCRIBED from y = 0.85, cost 216 in
    # [0.80, 0.85), 168 in [0.75, 0.80). Path along y = 0.775; the robot on it heads 0.7 rad
    # towards the wall. Lookahead 1.2 m; high accelerations so that each command is its arc
    # (no rate limit); no rotate-to-heading, so the initial turn does not intervene.
    rows = ["." * 80] * 40
    rows[19] = "#" * 80  # row 19 from the top: y in [1.00, 1.05)
    costmap = _costmap(rows)
    controller = _controller(
        costmap,
        lookahead_dist_m=1.2,
        use_rotate_to_heading=False,
        max_linear_accel_mps2=100.0,
        max_linear_decel_mps2=100.0,
        max_angular_accel_radps2=100.0,
    )
    controller.set_path(np.array([[0.5, 0.775], [3.5, 0.775]]))
    pose = Pose2D(0.5, 0.775, 0.7)
    # carrot at distance L on the path, 0.7 rad to the right: kappa = -2 sin(0.7) / L, and the
    # arc, leaving at 0.7 rad and turning right with radius R = L / (2 sin 0.7), rises at most
    # R (1 - cos 0.7) = (L / 2) tan(0.35) = 0.1825 L. Speeds: cost 168 under the robot reads back
    # as 0.2511 m -> 0.209 m/s, floored to 0.25 (every try: curvature regulation is lower
    # still or off), so each check covers max(0.25, 0.6) = 0.6 m capped at the carrot.
    # L = 1.2: R = 0.931, 0.6 m of it rises 0.217 m, to y = 0.99: collides.
    # L = 0.6: R = 0.466, peak 0.109 m at 0.33 m, to y = 0.884, INSCRIBED: collides.
    half_kappa = -2 * math.sin(0.7) / 0.6
    half_arc = projected_poses(pose, 0.25, 0.25 * half_kappa, 0.6 / 0.25, RES)
    assert half_arc[:, 1].max() == pytest.approx(0.775 + 0.1088, abs=1e-3)
    assert collision_imminent(costmap, half_arc)
    # L = 0.3: R = 0.233, 0.3 m of it peaks 0.055 m up, at y = 0.830 (cost 216): free. It
    # drives that arc: 0.25 m/s, 0.25 * -2 sin(0.7) / 0.3 = -1.0737 rad/s (< 1.8), back to the path
    cmd = controller.command(pose, STILL, DT)
    assert controller.stop_reason is None
    assert cmd.linear_mps == pytest.approx(0.25)
    assert cmd.angular_radps == pytest.approx(-0.25 * 2 * math.sin(0.7) / 0.3)


def test_turns_in_place_towards_the_nearest_carrot_when_every_arc_collides() -> None:
    controller = _controller(WALL_MAP)
    controller.set_path(STRAIGHT)
    # a first tick from x = 0.5 drives on (half-lookahead carrot, as above): the initial turn
    # is done and the error is 0
    assert controller.command(Pose2D(0.5, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT).linear_mps == (
        pytest.approx(0.425)
    )
    # at x = 0.725 heading 0.3 rad to the right of the path, at 0.5 m/s: error +0.3 < min angle,
    # so it drives arcs. Targets 0.2507 m/s (cost 131) or 0.25 (floor), all decelerated to
    # 0.425; turn targets 0.25 * kappa > 0.16, all limited to 0 + 0.16. The arc (0.425, 0.16)
    # has radius 2.66; even the quarter carrot's 0.15 m of it reaches x = 0.725 + 2.66
    # (sin(-0.3 + 0.15 / 2.66) - sin(-0.3)) = 0.8695, INSCRIBED: every try collides.
    # It stops and turns towards the quarter carrot (0.875, 0.5), error +0.3: target 0.9,
    # from rest 0.16
    cmd = controller.command(Pose2D(0.725, 0.5, -0.3), VelocityCommand(0.5, 0.0), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(0.16))
    assert controller.stop_reason == COLLISION_AHEAD
    # it is in the rotating state now: error +0.5 (between done and min, which would not
    # start a rotation) goes on turning, target 1.5 -> 0.16, with nothing to collide
    cmd = controller.command(Pose2D(0.725, 0.5, -0.5), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, pytest.approx(0.16))
    assert controller.stop_reason is None
    # without rotate-to-heading it just stops
    still = _controller(WALL_MAP, use_rotate_to_heading=False)
    still.set_path(STRAIGHT)
    cmd = still.command(Pose2D(0.725, 0.5, -0.3), VelocityCommand(0.5, 0.0), DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, 0.0)
    assert still.stop_reason == COLLISION_AHEAD


def test_a_robot_in_the_inscribed_band_may_drive_out_but_not_in() -> None:
    # x = 0.925: cell [0.90, 0.95), 0.1 m from the wall centre: INSCRIBED under the robot.
    # Cost regulation: 0.17 m -> 0.1417, floored to 0.25; from rest 0.05
    controller = _controller(WALL_MAP)
    controller.set_path(np.array([[0.925, 0.5], [0.1, 0.5]]))  # away from the wall (-x)
    # 0.6 m back to x = 0.325 starts through INSCRIBED cells (0.875), passable from INSCRIBED
    cmd = controller.command(Pose2D(0.925, 0.5, math.pi), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (pytest.approx(0.05), pytest.approx(0.0, abs=1e-9))
    assert controller.stop_reason is None
    assert collision_imminent(WALL_MAP, np.array([[0.875, 0.5]]))  # which a free robot may not
    # towards the wall, even the quarter carrot's 0.15 m (to 1.075) crosses the LETHAL wall
    towards = _controller(WALL_MAP)
    towards.set_path(np.array([[0.925, 0.5], [3.5, 0.5]]))
    cmd = towards.command(Pose2D(0.925, 0.5, 0.0), STILL, DT)
    assert (cmd.linear_mps, cmd.angular_radps) == (0.0, 0.0)
    assert towards.stop_reason == COLLISION_AHEAD


def test_a_robot_on_an_unknown_cell_still_stops_for_a_wall() -> None:
    # an unknown column at x in [0.70, 0.75) in front of WALL_MAP's wall; the robot stands on it
    # at x = 0.725, heading for the wall 0.275 m ahead: standing on a cell >= INSCRIBED lets it
    # cross inscribed cells, but every carrot's arc still reaches the lethal wall
    controller = _controller(_costmap(["." * 14 + "?" + "." * 5 + "#" + "." * 59] * 40))
    controller.set_path(STRAIGHT)
    cmd = controller.command(Pose2D(0.725, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert controller.stop_reason == COLLISION_AHEAD
    assert cmd.linear_mps == 0.0


def test_a_wall_beyond_the_projection_does_not_stop() -> None:
    # wall at column 40 (x = 2.0): 1 s at 0.5 m/s from x = 0.5 ends at 1.0, INSCRIBED only from 1.85
    controller = _controller(_costmap(["." * 40 + "#" + "." * 39] * 40))
    controller.set_path(STRAIGHT)
    cmd = controller.command(Pose2D(0.5, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert cmd.linear_mps == pytest.approx(0.5)
    assert controller.stop_reason is None


def test_turning_in_place_next_to_a_wall_is_not_a_collision() -> None:
    controller = _controller(WALL_MAP)
    controller.set_path(STRAIGHT)
    cmd = controller.command(Pose2D(0.8, 0.5, math.pi / 2), STILL, DT)  # rotating, linear 0
    assert cmd.linear_mps == 0.0
    assert cmd.angular_radps == pytest.approx(-0.16)
    assert controller.stop_reason is None


def test_collision_check_stops_at_the_carrot_near_the_path_end() -> None:
    # the path ends at (0.8, 0.5), 0.3 m ahead, in the cost-216 cell just outside the wall's
    # INSCRIBED band (from x = 0.85). Cost 48 -> 0.418, approach 0.418 * 0.3 / 0.6 = 0.209;
    # decelerating from 0.5: 0.425 m/s. The check covers max(0.425 * 1 s, 0.6) = 0.6 m capped
    # at the carrot's 0.3 m, to x = 0.8: free. (Capped at the lookahead 0.6 m instead, it
    # would reach x = 1.1, through the wall.)
    controller = _controller(WALL_MAP)
    controller.set_path(np.array([[0.5, 0.5], [0.8, 0.5]]))
    cmd = controller.command(Pose2D(0.5, 0.5, 0.0), VelocityCommand(0.5, 0.0), DT)
    assert controller.stop_reason is None
    assert cmd.linear_mps == pytest.approx(0.425)


def test_needs_a_costmap_for_collision_detection_or_cost_regulation() -> None:
    with pytest.raises(ParameterError, match="costmap"):
        RegulatedPurePursuitController(P)
    with pytest.raises(ParameterError, match="costmap"):
        RegulatedPurePursuitController(
            dataclasses.replace(P, use_cost_regulated_linear_velocity_scaling=False)
        )
    # neither: no costmap needed, and it drives
    bare = RegulatedPurePursuitController(
        dataclasses.replace(
            P, use_collision_detection=False, use_cost_regulated_linear_velocity_scaling=False
        )
    )
    bare.set_path(STRAIGHT)
    assert bare.command(Pose2D(0.5, 0.5, 0.0), STILL, DT).linear_mps == pytest.approx(0.05)


# --------------------------------------------------------------------------- parameters

NUMERIC_KEYS = [
    key
    for key, name in yaml_keys(RegulatedPurePursuitParams).items()
    if not isinstance(getattr(P, name), bool)
]


def test_keys_cover_every_field() -> None:
    fields = {f.name for f in dataclasses.fields(RegulatedPurePursuitParams)}
    assert set(yaml_keys(RegulatedPurePursuitParams).values()) == fields
    assert "desired_linear_vel" in NUMERIC_KEYS


@pytest.mark.parametrize("bad", [-1.0, math.nan, math.inf])
@pytest.mark.parametrize("key", NUMERIC_KEYS)
def test_invalid_numbers_name_the_field_and_the_reader_the_nav2_key(key: str, bad: float) -> None:
    name = yaml_keys(RegulatedPurePursuitParams)[key]
    with pytest.raises(ParameterError) as info:
        RegulatedPurePursuitParams(**{name: bad})
    message = str(info.value)
    assert "\n" not in message and message.startswith(f"RegulatedPurePursuitParams.{name}: ")
    assert (info.value.owner, info.value.field) == (RegulatedPurePursuitParams, name)
    assert error_key(info.value, "controller") == f"controller.{key}"


@pytest.mark.parametrize(
    "key", ["desired_linear_vel", "lookahead_dist", "min_lookahead_dist", "max_angular_vel"]
)
def test_zero_is_refused_where_a_positive_value_is_needed(key: str) -> None:
    name = yaml_keys(RegulatedPurePursuitParams)[key]
    with pytest.raises(ParameterError, match=rf"^RegulatedPurePursuitParams\.{name}: must be > 0 "):
        RegulatedPurePursuitParams(**{name: 0.0})


def test_inconsistent_pairs_name_both_keys() -> None:
    with pytest.raises(ParameterError, match="min_lookahead_dist_m.*max_lookahead_dist_m") as info:
        RegulatedPurePursuitParams(min_lookahead_dist_m=1.0, max_lookahead_dist_m=0.5)
    assert problem_of(info.value) == "must not exceed max_lookahead_dist"
    with pytest.raises(ParameterError, match="rotate_to_heading_done_angle.*rotate_to_heading_min_angle"):
        RegulatedPurePursuitParams(rotate_to_heading_done_angle_rad=1.0, rotate_to_heading_min_angle_rad=0.5)
    # zero is fine where it only switches a regulation off
    RegulatedPurePursuitParams(approach_velocity_scaling_dist_m=0.0, cost_scaling_dist_m=0.0)


@settings(max_examples=200, deadline=None)
@given(
    x_m=st.floats(-0.2, 1.2),
    y_m=st.floats(-0.2, 1.2),
    yaw_rad=st.floats(-math.pi, math.pi),
    linear_mps=st.floats(-1.0, 1.0),
    angular_radps=st.sampled_from([0.0, 1e-12]) | st.floats(-2.0, 2.0),
    horizon_s=st.floats(0.05, 2.0),
    current_cost=st.sampled_from([0, 131, INSCRIBED, LETHAL, 255]),
)
def test_compiled_arc_check_equals_the_numpy_oracle(
    x_m: float,
    y_m: float,
    yaw_rad: float,
    linear_mps: float,
    angular_radps: float,
    horizon_s: float,
    current_cost: int,
) -> None:
    from robot_nav.control.collision import arc_collides

    costmap = _costmap(["....#....?"] * 3 + ["...#......"] * 7, resolution_m=0.1)
    pose = Pose2D(x_m, y_m, yaw_rad)
    expected = collision_imminent(
        costmap, projected_poses(pose, linear_mps, angular_radps, horizon_s, 0.05), current_cost
    )
    spec = costmap.spec
    compiled = arc_collides(
        costmap.cost,
        spec.origin_x_m,
        spec.origin_y_m,
        spec.resolution_m,
        x_m,
        y_m,
        yaw_rad,
        linear_mps,
        angular_radps,
        horizon_s,
        0.05,
        current_cost,
    )
    assert compiled == expected
