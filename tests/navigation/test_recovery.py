"""The recovery behaviours on their own: poses and time given by hand, a live costmap of
a small grid; what each commands and when it is done."""

from __future__ import annotations

import math

import pytest

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.costmap.layers import LiveCostmap, ObstacleLayerParams
from robot_nav.geometry import Pose2D
from robot_nav.navigation.params import NavigationParams
from robot_nav.navigation.recovery import BEHAVIOURS, BackUp, Spin, Wait, start_recovery
from tests.helpers import grid_from_rows

# 4 m x 1 m at 10 cm cells, a wall along the west edge (x < 0.1)
ROOM = ["#" + "." * 39] * 10


def _live() -> LiveCostmap:
    grid = grid_from_rows(ROOM, 0.1, radius_m=0.2)
    return LiveCostmap(grid, inflation_costmap(grid, InflationParams(0.2, 0.5, 5.0)), ObstacleLayerParams())


def test_wait_stands_still_for_its_duration() -> None:
    pose = Pose2D(2.0, 0.5, 0.0)
    wait = Wait(10.0, 1.5)
    assert [wait.command(10.0 + dt, pose, 0) for dt in (0.0, 0.5, 1.45)] == [STOP] * 3
    assert wait.command(11.5, pose, 0) is None


def test_spin_turns_counter_clockwise_until_it_has_turned_its_angle() -> None:
    spin = Spin(0.0, Pose2D(2.0, 0.5, 3.0), angle_rad=math.pi / 2, speed_radps=1.0)
    yaw, time_s, commands = 3.0, 0.0, []
    while (command := spin.command(time_s, Pose2D(2.0, 0.5, yaw), 0)) is not None:
        commands.append(command)
        yaw = math.remainder(yaw + command.angular_radps * 0.05, 2 * math.pi)  # across +-pi too
        time_s += 0.05
    assert commands and all(c.linear_mps == 0.0 and 0.0 < c.angular_radps <= 1.0 for c in commands)
    turned_rad = sum(c.angular_radps for c in commands) * 0.05
    assert turned_rad == pytest.approx(math.pi / 2, abs=0.03)  # slowing as it nears the angle
    assert commands[0].angular_radps == 1.0 and commands[-1].angular_radps < 1.0
    # a robot that cannot turn gives up after twice the time the spin should take, and a second
    stuck = Spin(0.0, Pose2D(2.0, 0.5, 0.0), angle_rad=1.0, speed_radps=1.0)
    assert stuck.command(2.9, Pose2D(2.0, 0.5, 0.0), 0) is not None
    assert stuck.command(3.0, Pose2D(2.0, 0.5, 0.0), 0) is None


def test_backup_reverses_its_distance() -> None:
    live = _live()
    backup = BackUp(0.0, Pose2D(3.0, 0.5, 0.0), live, distance_m=0.3, speed_mps=0.1)
    assert backup.command(0.0, Pose2D(3.0, 0.5, 0.0), 0) == VelocityCommand(-0.1, 0.0)
    assert backup.command(2.0, Pose2D(2.8, 0.5, 0.0), 0) == VelocityCommand(-0.1, 0.0)
    assert backup.command(3.0, Pose2D(2.69, 0.5, 0.0), 0) is None


def test_backup_stops_short_of_an_inscribed_cell_behind_the_robot() -> None:
    live = _live()
    # facing east, 0.45 m from the west wall: the wall's inscribed cells lie 0.2 m behind
    backup = BackUp(0.0, Pose2D(0.6, 0.5, 0.0), live, distance_m=0.3, speed_mps=0.1)
    assert backup.command(0.0, Pose2D(0.6, 0.5, 0.0), 0) == VelocityCommand(-0.1, 0.0)
    assert backup.command(1.0, Pose2D(0.45, 0.5, 0.0), 0) is None
    # facing west, the same spot has the room behind it
    turned = BackUp(0.0, Pose2D(0.45, 0.5, math.pi), live, distance_m=0.3, speed_mps=0.1)
    assert turned.command(0.0, Pose2D(0.45, 0.5, math.pi), 0) == VelocityCommand(-0.1, 0.0)


def test_the_behaviours_take_turns() -> None:
    live, pose = _live(), Pose2D(2.0, 0.5, 0.0)
    names = [start_recovery(i, 0.0, pose, live, NavigationParams(), 0, True).name for i in range(6)]
    assert names == [*BEHAVIOURS, *BEHAVIOURS[:2]] and BEHAVIOURS == ("clear", "wait", "spin", "backup")
