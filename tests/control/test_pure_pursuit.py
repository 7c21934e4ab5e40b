"""Pure-pursuit geometry against hand-derived numbers."""

import math

import numpy as np
import pytest

from robot_nav.control import PurePursuitController, PurePursuitParams, VelocityCommand, wheel_speeds
from robot_nav.control.pure_pursuit import (
    corner_limited_lookahead,
    curvature,
    lookahead_distance,
    lookahead_point,
    project_onto_path,
    rate_limited,
    regulated_speed,
    to_robot_frame,
    turn_angles,
)
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D

STILL = VelocityCommand(0.0, 0.0)
L_PATH = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]])


def test_curvature_is_two_y_over_l_squared() -> None:
    # lookahead point 1 m ahead, 0.5 m left: L^2 = 1.25, kappa = 2 * 0.5 / 1.25 = 0.8
    assert curvature(1.0, 0.5) == pytest.approx(0.8)
    assert curvature(1.0, 0.0) == 0.0
    assert curvature(0.0, -1.0) == pytest.approx(-2.0)  # point straight right: radius 0.5 m


def test_robot_frame_transform() -> None:
    pose = Pose2D(1.0, 1.0, math.pi / 2)  # facing +y
    x, y = to_robot_frame(pose, np.array([1.0, 2.0]))
    assert (x, y) == pytest.approx((1.0, 0.0))
    x, y = to_robot_frame(pose, np.array([0.0, 1.0]))
    assert (x, y) == pytest.approx((0.0, 1.0))  # world -x is the robot's left


def test_projection_and_lookahead_point_on_an_l_path() -> None:
    segment, fraction = project_onto_path(L_PATH, 1.0, 0.3)
    assert (segment, fraction) == (0, pytest.approx(0.5))
    # circle of radius 0.5 around (1, 0.3) meets y = 0 at x = 1 + sqrt(0.25 - 0.09) = 1.4
    point = lookahead_point(L_PATH, segment, fraction, 1.0, 0.3, 0.5)
    assert point == pytest.approx([1.4, 0.0])
    # from (1.9, 0) with L = 0.5 the circle leaves the path on the second leg at y = sqrt(0.25 - 0.01)
    point = lookahead_point(L_PATH, 0, 0.95, 1.9, 0.0, 0.5)
    assert point == pytest.approx([2.0, math.sqrt(0.24)])
    # near the end the goal itself is the target
    assert lookahead_point(L_PATH, 1, 0.9, 2.0, 1.8, 0.5) == pytest.approx([2.0, 2.0])


def test_speed_regulation() -> None:
    params = PurePursuitParams(
        max_speed_mps=0.5, min_turn_radius_m=0.8, approach_distance_m=0.6, min_approach_speed_mps=0.05
    )
    assert regulated_speed(0.0, 5.0, params) == pytest.approx(0.5)
    assert regulated_speed(2.5, 5.0, params) == pytest.approx(0.5 * 0.4 / 0.8)  # radius 0.4 m
    assert regulated_speed(0.0, 0.3, params) == pytest.approx(0.25)  # half the approach distance
    assert regulated_speed(0.0, 0.0, params) == pytest.approx(0.05)


def test_velocity_scaled_lookahead_and_rate_limits() -> None:
    params = PurePursuitParams(lookahead_time_s=1.5, min_lookahead_m=0.3, max_lookahead_m=0.9)
    bounds = (params.min_lookahead_m, params.max_lookahead_m)
    assert lookahead_distance(0.4, params.lookahead_m, params.lookahead_time_s, *bounds) == pytest.approx(0.6)
    assert lookahead_distance(0.1, params.lookahead_m, params.lookahead_time_s, *bounds) == pytest.approx(0.3)
    assert lookahead_distance(1.0, params.lookahead_m, params.lookahead_time_s, *bounds) == pytest.approx(0.9)
    assert lookahead_distance(1.0, 0.45, None, *bounds) == 0.45
    # one rate both ways: a symmetric limit
    assert rate_limited(1.0, 0.0, 0.8, 0.8, 0.05) == pytest.approx(0.04)
    assert rate_limited(-1.0, 0.1, 0.8, 0.8, 0.05) == pytest.approx(0.06)
    assert rate_limited(0.12, 0.1, 0.8, 0.8, 0.05) == pytest.approx(0.12)


def test_corner_shrinks_lookahead_to_the_vertex() -> None:
    angles = turn_angles(L_PATH)
    assert angles == pytest.approx([0.0, math.pi / 2, 0.0])
    params = PurePursuitParams(corner_angle_rad=0.35, min_corner_lookahead_m=0.12)
    assert corner_limited_lookahead(L_PATH, angles, 0, 1.7, 0.0, 0.5, params) == pytest.approx(0.3)
    assert corner_limited_lookahead(L_PATH, angles, 0, 1.95, 0.0, 0.5, params) == pytest.approx(0.12)
    assert corner_limited_lookahead(L_PATH, angles, 1, 2.0, 0.5, 0.5, params) == pytest.approx(0.5)


def test_wheel_speeds_from_unicycle_command() -> None:
    # v = 0.2 m/s, omega = 1 rad/s, track 0.2 m, wheel radius 0.05 m: left 0.1/0.05, right 0.3/0.05
    assert wheel_speeds(VelocityCommand(0.2, 1.0), 0.05, 0.2) == pytest.approx((2.0, 6.0))
    assert wheel_speeds(VelocityCommand(0.0, -1.0), 0.05, 0.2) == pytest.approx((2.0, -2.0))


def test_controller_rotates_in_place_when_facing_away() -> None:
    controller = PurePursuitController(PurePursuitParams(max_angular_accel_radps2=100.0))
    controller.set_path(np.array([[0.0, 0.0], [3.0, 0.0]]))
    command = controller.command(Pose2D(0.0, 0.0, math.pi), STILL, 0.05)  # facing -x, path goes +x
    assert command.linear_mps == 0.0 and abs(command.angular_radps) > 0.0


def test_controller_drives_straight_and_respects_acceleration() -> None:
    params = PurePursuitParams(max_speed_mps=0.5, max_linear_accel_mps2=1.0)
    controller = PurePursuitController(params)
    controller.set_path(np.array([[0.0, 0.0], [5.0, 0.0]]))
    first = controller.command(Pose2D(0.0, 0.0, 0.0), STILL, 0.05)
    assert first.linear_mps == pytest.approx(0.05) and first.angular_radps == pytest.approx(0.0)
    for _ in range(30):
        last = controller.command(Pose2D(0.0, 0.0, 0.0), STILL, 0.05)
    assert last.linear_mps == pytest.approx(0.5)


def test_bad_parameters_raise() -> None:
    with pytest.raises(ParameterError, match="max_speed_mps"):
        PurePursuitParams(max_speed_mps=0.0)
    with pytest.raises(ParameterError, match="min_lookahead_m"):
        PurePursuitParams(min_lookahead_m=1.0, max_lookahead_m=0.5)


def test_path_helpers_reject_segments_outside_the_path() -> None:
    with pytest.raises(ParameterError, match="segment 5"):
        lookahead_point(L_PATH, 5, 0.0, 0.0, 0.0, 0.5)
    with pytest.raises(ParameterError, match="N >= 2"):
        lookahead_point(np.array([[0.0, 0.0]]), 0, 0.0, 0.0, 0.0, 0.5)
    with pytest.raises(ParameterError, match="segment 2 is not a segment"):
        project_onto_path(L_PATH, 0.0, 0.0, first_segment=2)
