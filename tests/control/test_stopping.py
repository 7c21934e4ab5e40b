"""Safe at speed: the stopping distance bounds regulated pure pursuit's speed by the free
distance ahead, and its collision check looks at least as far as it needs to stop.

Hand-built 8 m x 2 m costmaps of 0.05 m cells; the robot is simulated kinematically: it
drives what the controller commands, but brakes no harder than ``ROBOT_DECEL`` (the
default ``max_decel``, 2.5 m/s^2), so a late stop shows as driving on.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from robot_nav.config.reader import error_key
from robot_nav.control import RegulatedPurePursuitController, RegulatedPurePursuitParams, VelocityCommand
from robot_nav.control.collision import arc_blocked_m
from robot_nav.control.footprint_check import footprint_collides
from robot_nav.control.regulated_pure_pursuit import COLLISION_AHEAD
from robot_nav.control.stopping import (
    braking_horizon_m,
    free_distance_m,
    stopping_distance_m,
    stopping_speed_mps,
)
from robot_nav.costmap import Costmap, InflationParams, inflation_costmap
from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.geometry import Pose2D
from robot_nav.robot.footprint import Footprint
from robot_nav.scenario import load_scenario
from tests.helpers import REPO_ROOT, grid_from_rows

DT = 0.05
FAST = dataclasses.replace(RegulatedPurePursuitParams(), desired_linear_vel_mps=2.0)
ROBOT_DECEL = FAST.max_decel[0]
BAND_X_M = 4.85
"""The wall fills column 100 (x in [5.00, 5.05) m); with an inscribed radius of 0.17 m the
cells from column 97 (x >= 4.85, centre 4.875, 0.15 m from the wall's centre line) are
INSCRIBED, those from 4.80 (0.2 m) are not: a round robot's centre may not pass 4.85."""
WALL = inflation_costmap(
    grid_from_rows(["." * 100 + "#" + "." * 59] * 40, resolution_m=0.05),
    InflationParams(inscribed_radius_m=0.17, inflation_radius_m=0.6, cost_scaling_factor=5.0),
)
OPEN = inflation_costmap(
    grid_from_rows(["." * 160] * 40, resolution_m=0.05),
    InflationParams(inscribed_radius_m=0.17, inflation_radius_m=0.6, cost_scaling_factor=5.0),
)
JACKAL = Footprint.polygon([[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]])
"""A 0.508 m x 0.430 m box: its front edge is 0.254 m ahead of the centre."""
LINE = np.array([[0.3, 1.0], [7.8, 1.0]])
"""A straight path along y = 1 m, through the wall."""


def _follower(
    costmap: Costmap, footprint: Footprint | None = None, **changes: object
) -> RegulatedPurePursuitController:
    follower = RegulatedPurePursuitController(dataclasses.replace(FAST, **changes), costmap)
    if footprint is not None:
        follower.use_footprint(footprint)
    follower.set_path(LINE)
    follower.reset()
    return follower


def _drive(
    follower: RegulatedPurePursuitController, x_m: float, speed_mps: float, ticks: int = 120
) -> tuple[list[float], list[float], float]:
    """The robot's x before each tick, the speed commanded at each, and its last speed:
    it drives the command, braking at most ROBOT_DECEL (the rate limits of the controller
    bound its acceleration)."""
    pose, measured = Pose2D(x_m, 1.0, 0.0), VelocityCommand(speed_mps, 0.0)
    xs: list[float] = []
    commanded: list[float] = []
    for _ in range(ticks):
        command = follower.command(pose, measured, DT)
        xs.append(pose.x_m)
        commanded.append(command.linear_mps)
        speed = max(command.linear_mps, measured.linear_mps - ROBOT_DECEL * DT)
        yaw = pose.yaw_rad + command.angular_radps * DT
        pose = Pose2D(pose.x_m + speed * math.cos(pose.yaw_rad) * DT, pose.y_m, yaw)
        measured = VelocityCommand(speed, command.angular_radps)
    xs.append(pose.x_m)
    return xs, commanded, measured.linear_mps


# --------------------------------------------------------------------------- the arithmetic


def test_stopping_distance_and_speed_invert_each_other() -> None:
    assert stopping_distance_m(2.0, 2.5) == pytest.approx(0.8)  # 4 / 5
    assert stopping_distance_m(0.0, 0.0) == 0.0
    assert stopping_distance_m(1.0, 0.0) == math.inf
    assert stopping_speed_mps(0.8, 2.5, 0.0) == pytest.approx(2.0)
    assert stopping_speed_mps(1.0, 2.5, 0.1, 0.1) == pytest.approx(2.0)  # 0.8 m of room left
    assert stopping_speed_mps(0.15, 2.5, 0.1, 0.1) == 0.0  # no room: stand
    assert stopping_speed_mps(math.inf, 2.5, 0.1) == math.inf
    with pytest.raises(ParameterError):
        stopping_distance_m(1.0, -1.0)


def test_braking_horizon_grows_with_speed() -> None:
    horizons = [braking_horizon_m(v, 2.5, 0.1) for v in (0.0, 0.5, 1.0, 2.0)]
    assert horizons == pytest.approx([0.1, 0.15, 0.3, 0.9])


def test_free_distance_along_the_arc_to_the_band_or_the_outline() -> None:
    # the centre's first sample on an inscribed cell: within a sample (0.05 m) of 4.85 - 3.0
    assert 1.85 <= arc_blocked_m(WALL, Pose2D(3.0, 1.0, 0.0), 0.0, 3.0, 0) <= 1.9 + 1e-9
    assert arc_blocked_m(WALL, Pose2D(3.0, 1.0, 0.0), 0.0, 1.5, 0) == -1.0  # not within the search
    assert free_distance_m(WALL, Pose2D(3.0, 1.0, math.pi), 0.0, 2.5, 0) == math.inf  # facing away
    # the box's front edge reaches the wall's column (x = 5.0) after 5.0 - 0.254 - 3.0 m
    box = free_distance_m(WALL, Pose2D(3.0, 1.0, 0.0), 0.0, 3.0, 0, JACKAL)
    assert 1.746 - 1e-9 <= box <= 1.746 + 0.05
    # a turning arc (radius 0.5 m, to the left) circles short of the wall; off the map blocks
    assert free_distance_m(WALL, Pose2D(3.0, 0.5, 0.0), 2.0, 3.0, 0) == math.inf
    assert 1.0 < free_distance_m(WALL, Pose2D(3.0, 0.5, 0.0), 1.0, 3.0, 0) < 3.0


# --------------------------------------------------------------------------- stopping at 2 m/s


@pytest.mark.parametrize("footprint", [None, JACKAL])
def test_a_robot_at_2_mps_stops_before_a_wall(footprint: Footprint | None) -> None:
    """Cruising at 2 m/s towards a wall across the path: each command is at most
    sqrt(2 a d) for the free distance d left, and braking at a brings the robot to rest
    before the wall (the centre outside the inscribed band, or the box's outline off the
    wall's cells), not far short of it."""
    follower = _follower(WALL, footprint)
    xs, commanded, last_speed = _drive(follower, 1.0, 2.0)
    limit_x_m = BAND_X_M if footprint is None else 5.0 - 0.254
    for x_m, speed in zip(xs, commanded, strict=False):
        assert speed <= math.sqrt(2.0 * ROBOT_DECEL * max(0.0, limit_x_m - x_m)) + 1e-9
    assert last_speed == pytest.approx(0.0, abs=1e-9)
    assert limit_x_m - 0.4 < xs[-1] < limit_x_m
    if footprint is not None:
        assert not footprint_collides(WALL, Pose2D(xs[-1], 1.0, 0.0), footprint)
    assert max(commanded) == pytest.approx(2.0)  # it did cruise at 2 m/s before braking


@pytest.mark.parametrize("footprint", [None, JACKAL])
def test_without_the_braking_limit_the_same_robot_stops_too_late(footprint: Footprint | None) -> None:
    """The check that only looks up to the carrot (0.6 m) sees the wall within less than
    the 0.8 m the robot needs to stop from 2 m/s: it ends inside the band (or the wall)."""
    follower = _follower(WALL, footprint, use_braking_speed_limit=False)
    xs, _, _ = _drive(follower, 1.0, 2.0)
    limit_x_m = BAND_X_M if footprint is None else 5.0 - 0.254
    assert max(xs) >= limit_x_m


# --------------------------------------------------------------------------- the horizon


def test_the_collision_horizon_covers_the_stopping_distance() -> None:
    """A wall's band 0.72 m ahead, beyond the 0.6 m carrot: at 2 m/s the robot, which
    cannot slow below 1.875 m/s in this tick, needs 0.70 + 0.1 m to stop and sees a
    collision ahead; at 1 m/s (needing 0.32 m) it drives on, faster; without the limit the
    check stops at the carrot and the robot at 2 m/s drives on unaware."""
    pose = Pose2D(BAND_X_M - 0.72, 1.0, 0.0)
    fast = _follower(WALL)
    assert fast.command(pose, VelocityCommand(2.0, 0.0), DT).linear_mps == 0.0
    assert fast.stop_reason == COLLISION_AHEAD
    slow = _follower(WALL)
    assert slow.command(pose, VelocityCommand(1.0, 0.0), DT).linear_mps == pytest.approx(1.05)
    assert slow.stop_reason is None
    unaware = _follower(WALL, use_braking_speed_limit=False)
    assert unaware.command(pose, VelocityCommand(2.0, 0.0), DT).linear_mps == pytest.approx(2.0)
    assert unaware.stop_reason is None


def test_the_braking_limit_brakes_at_max_decel() -> None:
    """Once the limit bites the command may fall by max_decel * dt (2.5 * 0.05), not only
    by max_linear_decel * dt (1.5 * 0.05)."""
    follower = _follower(WALL)
    command = follower.command(Pose2D(BAND_X_M - 0.85, 1.0, 0.0), VelocityCommand(2.0, 0.0), DT)
    # free about 0.85 m: the bound sqrt(5 * (0.85 - 0.1 - 0.1)) = 1.80 lies within one tick's 0.125
    assert command.linear_mps < 2.0 - 1.5 * DT
    assert command.linear_mps >= 2.0 - ROBOT_DECEL * DT - 1e-9


# --------------------------------------------------------------------------- no effect


@pytest.mark.parametrize("footprint", [None, JACKAL])
@pytest.mark.parametrize("speed", [0.0, 0.5, 2.0])
@pytest.mark.parametrize("yaw", [0.0, 0.3, -1.2])
def test_no_effect_in_free_space(footprint: Footprint | None, speed: float, yaw: float) -> None:
    on = _follower(OPEN, footprint)
    off = _follower(OPEN, footprint, use_braking_speed_limit=False)
    pose, measured = Pose2D(2.0, 1.1, yaw), VelocityCommand(speed, 0.0)
    for _ in range(5):
        command = on.command(pose, measured, DT)
        assert command == off.command(pose, measured, DT)
        measured = command


def test_no_effect_at_the_default_speed_before_a_wall() -> None:
    """At 0.5 m/s the stopping distance (0.05 m) is far inside the collision check's 0.6 m:
    the robot drives as it did without the limit, up to its collision-ahead stop."""
    params = {"desired_linear_vel_mps": 0.5}
    on, off = _follower(WALL, **params), _follower(WALL, use_braking_speed_limit=False, **params)
    assert _drive(on, 3.5, 0.5, 80) == _drive(off, 3.5, 0.5, 80)


# --------------------------------------------------------------------------- parameters


def test_max_decel_is_nav2s_velocity_smoother_key() -> None:
    params = RegulatedPurePursuitParams(max_decel=(2.0, 3.0))
    assert params.max_decel == (2.0, 3.0)
    with pytest.raises(ParameterError) as info:
        RegulatedPurePursuitParams(max_decel=(-2.5, 3.2))
    assert error_key(info.value, "controller") == "controller.max_decel"
    with pytest.raises(ParameterError):
        RegulatedPurePursuitParams(braking_margin_dist_m=-0.1)


def test_a_scenario_sets_the_braking_keys(tmp_path: Path) -> None:
    scene = REPO_ROOT / "assets" / "scenes" / "apartment.xml"
    body = f"scene: {scene}\nstart: [1, 2, 0]\ngoal: [3, 4]\n"
    body += "controller: {max_decel: [2.0, 3.0], braking_margin_dist: 0.2}\n"
    (tmp_path / "case.yaml").write_text(body)
    params = load_scenario(tmp_path / "case.yaml").episode.controller.params
    assert (params.max_decel, params.braking_margin_dist_m) == ((2.0, 3.0), 0.2)
    (tmp_path / "case.yaml").write_text(body.replace("[2.0, 3.0]", "[-2.5, -3.2]"))
    with pytest.raises(ScenarioError, match="controller.max_decel"):
        load_scenario(tmp_path / "case.yaml")
