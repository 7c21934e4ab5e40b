"""The controllers' projection windows, by what they do: a robot where its path passes
close by itself keeps following the part it is on, not the part it is nearest to (the
pure pursuit's window of :data:`PROJECTION_WINDOW_SEGMENTS` segments, the regulated pure
pursuit's ``max_robot_pose_search_dist``)."""

from __future__ import annotations

import dataclasses

import numpy as np

from robot_nav.control import (
    PurePursuitController,
    RegulatedPurePursuitController,
    RegulatedPurePursuitParams,
    VelocityCommand,
)
from robot_nav.control.pure_pursuit import PROJECTION_WINDOW_SEGMENTS
from robot_nav.geometry import Pose2D

STILL = VelocityCommand(0.0, 0.0)


def _hairpin(out_segments: int) -> np.ndarray:
    """1 m segments out along y = 0 to x = ``out_segments``, a 0.3 m step up and the same
    segments back along y = 0.3: the return leg passes 0.3 m from the way out."""
    out = np.column_stack([np.arange(out_segments + 1.0), np.zeros(out_segments + 1)])
    back = np.column_stack([np.arange(out_segments, -1.0, -1.0), np.full(out_segments + 1, 0.3)])
    return np.vstack([out, back])


def test_pure_pursuit_follows_the_leg_it_is_on_beyond_its_window() -> None:
    # the return leg begins beyond the window: searched from segment 0, the robot 0.05 m
    # from the return leg (and 0.25 m from the way out) still drives out, forwards
    path = _hairpin(PROJECTION_WINDOW_SEGMENTS + 1)
    controller = PurePursuitController()
    controller.set_path(path)
    command = controller.command(Pose2D(0.5, 0.25, 0.0), STILL, 0.05)
    assert command.linear_mps > 0.0
    # a path short enough that the return leg lies within the window: the projection
    # lands on the return leg, near the goal behind the robot, which turns in place
    short = PurePursuitController()
    short.set_path(_hairpin(2))
    assert short.command(Pose2D(0.5, 0.25, 0.0), STILL, 0.05).linear_mps == 0.0


def test_regulated_pure_pursuit_searches_no_farther_than_its_search_distance() -> None:
    params = dataclasses.replace(
        RegulatedPurePursuitParams(),
        use_collision_detection=False,
        use_cost_regulated_linear_velocity_scaling=False,
        use_rotate_to_heading=False,
        max_robot_pose_search_dist_m=2.0,
    )
    moving, pose = VelocityCommand(0.5, 0.0), Pose2D(0.5, 0.25, 0.0)
    far = RegulatedPurePursuitController(params)
    far.set_path(_hairpin(4))  # the return leg starts 4 m along: beyond the 2 m window
    assert far.command(pose, moving, 0.05).angular_radps < 0.0  # right, onto the way out
    wide = RegulatedPurePursuitController(dataclasses.replace(params, max_robot_pose_search_dist_m=20.0))
    wide.set_path(_hairpin(4))  # searched to the end: it projects onto the return leg
    assert wide.command(pose, moving, 0.05).angular_radps > 0.0  # left, onto the way back
