"""The footprint collision check on hand-made arcs: the polygon's outline against lethal
cells, where a circle of the circumscribed radius would say otherwise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot_nav.control.base import VelocityCommand
from robot_nav.control.collision import arc_collides
from robot_nav.control.footprint_check import arc_collision, footprint_collides, projection_step_s
from robot_nav.costmap import INSCRIBED, LETHAL, NO_INFORMATION, Costmap, InflationParams, inflation_costmap
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.grid import GridSpec
from robot_nav.robot.footprint import Footprint
from tests.helpers import grid_from_mask

RESOLUTION_M = 0.05
LONG = Footprint.polygon([[0.3, 0.1], [-0.3, 0.1], [-0.3, -0.1], [0.3, -0.1]])
"""A 0.6 m x 0.2 m robot: circumscribed radius 0.316 m, half width 0.1 m."""
AHEAD = VelocityCommand(0.5, 0.0)


def costmap_with(*cells_xy_m: tuple[float, float], value: int = LETHAL) -> Costmap:
    """A 4 m x 2 m costmap of 0.05 m cells, free but for the cells holding the points."""
    spec = GridSpec(40, 80, RESOLUTION_M)
    cost = np.zeros(spec.shape, dtype=np.uint8)
    for x_m, y_m in cells_xy_m:
        cost[spec.world_to_cell(x_m, y_m)] = value
    return Costmap(spec, cost, InflationParams(0.1, 0.6, 5.0, circumscribed_radius_m=0.35))


def test_rectangle_clears_a_post_its_circumscribed_circle_would_hit() -> None:
    costmap = costmap_with((2.01, 1.21))  # 0.2-0.25 m beside the line the centre drives
    start = Pose2D(0.5, 1.0, 0.0)
    check = arc_collision(costmap, start, AHEAD, LONG, horizon_s=5.0)
    assert not check.collides and check.poses_checked == 50  # 2.5 m in 0.05 m steps
    circle = Footprint.circle(LONG.circumscribed_radius_m)
    assert arc_collision(costmap, start, AHEAD, circle, horizon_s=5.0).collides


def test_rectangle_hits_a_post_within_its_width_when_its_front_reaches_it() -> None:
    costmap = costmap_with((2.01, 1.06))  # 0.05-0.1 m beside the centre line
    check = arc_collision(costmap, Pose2D(0.5, 1.0, 0.0), AHEAD, LONG, horizon_s=5.0)
    # the front edge (0.3 m ahead of the centre) reaches x = 2.0 m after 1.2 m: 2.4 s
    assert check.collides and check.collision_time_s == pytest.approx(2.4, abs=0.1 + 1e-9)
    # a horizon short of that, or a distance limit (the carrot) before it, sees nothing
    assert not arc_collision(costmap, Pose2D(0.5, 1.0, 0.0), AHEAD, LONG, horizon_s=2.0).collides
    assert not arc_collision(costmap, Pose2D(0.5, 1.0, 0.0), AHEAD, LONG, 5.0, max_distance_m=1.0).collides


def test_turning_in_place_sweeps_the_corners() -> None:
    costmap = costmap_with((2.01, 1.26))  # 0.26 m to the robot's left: inside its corners' circle
    pose = Pose2D(2.0, 1.0, 0.0)
    assert not footprint_collides(costmap, pose, LONG)
    check = arc_collision(costmap, pose, VelocityCommand(0.0, 1.0), LONG, horizon_s=2.0)
    assert check.collides and 0.5 < check.collision_time_s < math.pi / 2  # before it is broadside
    # steps are the turn that moves the farthest corner about one cell (Nav2's 2 sin(res / 2r))
    step_s = projection_step_s(VelocityCommand(0.0, 2.0), LONG, RESOLUTION_M)
    radius_m = LONG.circumscribed_radius_m
    assert step_s == pytest.approx(math.sin(RESOLUTION_M / 2.0 / radius_m))
    assert 2.0 * radius_m * step_s == pytest.approx(RESOLUTION_M, rel=0.01)


def test_curved_arc_meets_what_is_on_it_and_clears_what_is_ahead() -> None:
    # 0.5 m/s, 0.5 rad/s: a circle of 1 m about (1.0, 1.5) from (1.0, 0.5) facing +x
    start, curve = Pose2D(1.0, 0.5, 0.0), VelocityCommand(0.5, 0.5)
    on_arc = (1.0 + math.sin(math.pi / 4), 1.5 - math.cos(math.pi / 4))
    assert arc_collision(costmap_with(on_arc), start, curve, LONG, horizon_s=3.0).collides
    straight_ahead = costmap_with((2.6, 0.5))
    assert not arc_collision(straight_ahead, start, curve, LONG, horizon_s=3.0).collides
    assert arc_collision(straight_ahead, start, AHEAD, LONG, horizon_s=5.0).collides


def test_pose_checks_off_the_grid_and_unknown_cells() -> None:
    free = costmap_with()
    assert not footprint_collides(free, Pose2D(2.0, 1.0, 0.3), LONG)
    assert footprint_collides(free, Pose2D(0.2, 1.0, 0.0), LONG)  # the rear corners off the grid
    unknown = costmap_with((2.31, 1.01), value=NO_INFORMATION)  # under the front edge
    assert footprint_collides(unknown, Pose2D(2.01, 1.0, 0.0), LONG)
    assert not footprint_collides(unknown, Pose2D(2.01, 1.0, 0.0), LONG, unknown_collides=False)


def test_outline_on_a_lethal_cell_collides_at_the_current_pose() -> None:
    costmap = costmap_with((2.0, 0.91))  # under the right side
    check = arc_collision(costmap, Pose2D(2.0, 1.01, 0.0), AHEAD, LONG, horizon_s=1.0)
    assert check.collides and check.collision_time_s == 0.0 and check.poses_checked == 1


def test_negative_horizon_is_refused() -> None:
    with pytest.raises(ParameterError, match="horizon_s"):
        arc_collision(costmap_with(), Pose2D(2.0, 1.0), AHEAD, LONG, horizon_s=-1.0)


def test_footprint_check_refuses_the_corner_cut_the_escape_rule_allows() -> None:
    """The issue's escape-rule case: a round robot inside a wall's inscribed band may, by
    the rule (its centre's cells, none lethal, the last out of the band), take an arc
    that dips towards the wall; its outline along that arc overlaps the wall."""
    wall = np.zeros((20, 80), dtype=bool)
    wall[0, :] = True  # a wall along y in [0, 0.05] m
    # the inscribed band: the robot's radius 0.19 m plus a cell, as the world's costmap has it
    grid = inflation_costmap(grid_from_mask(wall, RESOLUTION_M), InflationParams(0.24, 0.6, 5.0))
    robot = Footprint.circle(0.19)
    start = Pose2D(1.0, 0.24, -0.3)  # its cell 0.2 m from the wall cells: inscribed
    dip = VelocityCommand(0.5, 1.0)  # the centre dips to y = 0.218 m, then turns away
    here = grid.cost_at_world(start.x_m, start.y_m)
    assert here == INSCRIBED
    centre = (start.x_m, start.y_m, start.yaw_rad, dip.linear_mps, dip.angular_radps)
    assert not arc_collides(
        grid.cost, 0.0, 0.0, RESOLUTION_M, *centre, 1.0, RESOLUTION_M, here
    )  # the rule allows it
    assert arc_collision(grid, start, dip, robot, horizon_s=1.0).collides  # the outline meets the wall
