"""The controllers' named constants are the numbers their behaviour uses."""

from __future__ import annotations

import numpy as np
import pytest

from robot_nav.control import (
    PurePursuitController,
    RegulatedPurePursuitController,
    RegulatedPurePursuitParams,
    VelocityCommand,
    pure_pursuit,
    regulated_pure_pursuit,
)
from robot_nav.control.pure_pursuit import PROJECTION_WINDOW_SEGMENTS
from robot_nav.control.regulated_pure_pursuit import (
    ARC_STEP_M_PER_RAD,
    COLLISION_AHEAD,
    COLLISION_RETRY_LOOKAHEAD_FRACTIONS,
    projected_poses,
)
from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.geometry import Pose2D
from tests.helpers import grid_from_rows

STILL = VelocityCommand(0.0, 0.0)
# twenty 1 m segments along +x
LONG_PATH = np.column_stack([np.arange(21.0), np.zeros(21)])


def _projected_segment(pose: Pose2D) -> int:
    controller = PurePursuitController()
    controller.set_path(LONG_PATH)
    controller.command(pose, STILL, 0.05)
    return controller._segment


def test_pure_pursuit_projection_searches_its_window_of_segments(monkeypatch: pytest.MonkeyPatch) -> None:
    assert PROJECTION_WINDOW_SEGMENTS == 8
    far = Pose2D(12.5, 0.0, 0.0)  # beside segment 12
    assert _projected_segment(far) == PROJECTION_WINDOW_SEGMENTS - 1  # the window's last segment
    assert _projected_segment(Pose2D(3.5, 0.0, 0.0)) == 3  # within the window
    monkeypatch.setattr(pure_pursuit, "PROJECTION_WINDOW_SEGMENTS", 20)
    assert _projected_segment(far) == 12


def test_turns_are_sampled_at_arc_step_per_radian(monkeypatch: pytest.MonkeyPatch) -> None:
    # turning 1 rad on the spot, 0.05 m steps: 1 * 0.2 / 0.05 = 4 points
    assert len(projected_poses(Pose2D(0.0, 0.0, 0.0), 0.0, 1.0, 1.0, 0.05)) == 4
    monkeypatch.setattr(regulated_pure_pursuit, "ARC_STEP_M_PER_RAD", 2 * ARC_STEP_M_PER_RAD)
    assert len(projected_poses(Pose2D(0.0, 0.0, 0.0), 0.0, 1.0, 1.0, 0.05)) == 8


def test_collision_retries_take_the_named_carrots(monkeypatch: pytest.MonkeyPatch) -> None:
    assert COLLISION_RETRY_LOOKAHEAD_FRACTIONS == (1.0, 0.5, 0.25)
    params = InflationParams(inscribed_radius_m=0.17, inflation_radius_m=0.6, cost_scaling_factor=5.0)
    wall = inflation_costmap(grid_from_rows(["." * 20 + "#" + "." * 59] * 40, resolution_m=0.05), params)
    controller = RegulatedPurePursuitController(RegulatedPurePursuitParams(), wall)
    controller.set_path(np.array([[0.5, 0.5], [3.5, 0.5]]))  # through the wall at x = 1.0
    pose, moving = Pose2D(0.525, 0.5, 0.0), VelocityCommand(0.5, 0.0)
    # the full carrot collides, the half one does not (see the regulated pure pursuit tests)
    assert controller.command(pose, moving, 0.05).linear_mps == pytest.approx(0.425)
    assert controller.stop_reason is None
    monkeypatch.setattr(regulated_pure_pursuit, "COLLISION_RETRY_LOOKAHEAD_FRACTIONS", (1.0,))
    assert controller.command(pose, moving, 0.05).linear_mps == 0.0
    assert controller.stop_reason == COLLISION_AHEAD
