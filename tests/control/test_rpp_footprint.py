"""Regulated pure pursuit checking its footprint (``use_footprint``): a motion is allowed
if and only if the footprint along it overlaps no lethal cell, turning in place too."""

from __future__ import annotations

import numpy as np
import pytest

from robot_nav.control import RegulatedPurePursuitController, RegulatedPurePursuitParams, VelocityCommand
from robot_nav.control.footprint_check import arc_collision
from robot_nav.control.regulated_pure_pursuit import COLLISION_AHEAD
from robot_nav.costmap import Costmap, InflationParams, inflation_costmap
from robot_nav.geometry import Pose2D
from robot_nav.robot.footprint import Footprint
from tests.helpers import grid_from_mask

LONG = Footprint.polygon([[0.3, 0.1], [-0.3, 0.1], [-0.3, -0.1], [0.3, -0.1]])
"""A 0.6 m x 0.2 m robot: circumscribed radius 0.316 m, half width 0.1 m."""


def costmap_with(post_xy_m: tuple[float, float]) -> Costmap:
    """A 4 m x 2 m costmap of 0.05 m cells with one post, inscribed as today's world
    inscribes a robot that is not round: its circumscribed radius plus a cell, 0.35 m."""
    occupied = np.zeros((40, 80), dtype=bool)
    occupied[int(post_xy_m[1] / 0.05), int(post_xy_m[0] / 0.05)] = True
    return inflation_costmap(grid_from_mask(occupied, 0.05), InflationParams(0.35, 0.6, 5.0))


def controller(post_xy_m: tuple[float, float], footprint: Footprint | None) -> RegulatedPurePursuitController:
    follower = RegulatedPurePursuitController(RegulatedPurePursuitParams(), costmap_with(post_xy_m))
    if footprint is not None:
        follower.use_footprint(footprint)
    return follower


@pytest.mark.parametrize(("footprint", "stops"), [(None, True), (LONG, False)])
def test_rectangle_drives_past_a_post_beside_it(footprint: Footprint | None, stops: bool) -> None:
    """A post 0.2-0.25 m beside the path, 0.4 m ahead: the centre's check against the
    circumscribed band stops; the footprint, 0.1 m to either side, passes."""
    follower = controller((2.01, 1.21), footprint)
    follower.set_path(np.array([[0.5, 1.0], [3.5, 1.0]]))
    command = follower.command(Pose2D(1.6, 1.0, 0.0), VelocityCommand(0.5, 0.0), 0.05)
    assert (follower.stop_reason == COLLISION_AHEAD) is stops
    assert (command.linear_mps == 0.0) is stops


def test_rectangle_stops_for_a_post_within_its_width() -> None:
    follower = controller((2.01, 1.06), LONG)
    follower.set_path(np.array([[0.5, 1.0], [3.5, 1.0]]))
    command = follower.command(Pose2D(1.6, 1.0, 0.0), VelocityCommand(0.5, 0.0), 0.05)
    assert follower.stop_reason == COLLISION_AHEAD and command.linear_mps == 0.0


@pytest.mark.parametrize(("post", "turns"), [((1.842, 1.274), False), ((1.2, 1.6), True)])
def test_turning_in_place_is_checked_for_a_footprint(post: tuple[float, float], turns: bool) -> None:
    """Turning right towards a path leaving to -y: a post in the sweep of the rear left
    corner stops the turn; one out of reach does not. A round robot's check lets both."""
    for footprint in (None, LONG):
        follower = controller(post, footprint)
        follower.set_path(np.array([[2.0, 1.0], [2.0, 0.2]]))
        command = follower.command(Pose2D(2.0, 1.0, 0.0), VelocityCommand(0.0, -1.0), 0.05)
        expected = turns or footprint is None
        assert (command.angular_radps < 0.0) is expected
        assert (follower.stop_reason == COLLISION_AHEAD) is not expected


@pytest.mark.parametrize(("yaw_rad", "turning_radps"), [(-0.3, 1.0), (-0.15, 0.8)])
def test_footprint_check_replaces_the_escape_rule(yaw_rad: float, turning_radps: float) -> None:
    """The issue's case: a round robot inside a wall's inscribed band, heading towards
    the wall and turning away. The escape rule (centre cells, none lethal, the last out of
    the band) lets it drive an arc on which its outline meets the wall; checking the
    footprint, it turns in place instead (a circle's turn sweeps nothing)."""
    wall = np.zeros((20, 80), dtype=bool)
    wall[0, :] = True  # a wall along y in [0, 0.05] m
    costmap = inflation_costmap(grid_from_mask(wall, 0.05), InflationParams(0.24, 0.6, 5.0))
    robot = Footprint.circle(0.19)
    pose, measured = Pose2D(1.0, 0.24, yaw_rad), VelocityCommand(0.5, turning_radps)
    commands = {}
    for footprint in (None, robot):
        follower = RegulatedPurePursuitController(RegulatedPurePursuitParams(), costmap)
        if footprint is not None:
            follower.use_footprint(footprint)
        follower.set_path(np.array([[1.0, 0.5], [3.5, 0.5]]))
        commands[footprint] = follower.command(pose, measured, 0.05)
    escape, checked = commands[None], commands[robot]
    assert escape.linear_mps > 0.0 and arc_collision(costmap, pose, escape, robot, horizon_s=1.0).collides
    assert checked.linear_mps == 0.0 and checked.angular_radps > 0.0
    assert not arc_collision(costmap, pose, checked, robot, horizon_s=1.0).collides
