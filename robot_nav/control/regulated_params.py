"""The regulated pure pursuit's parameters, with Nav2's names (see
:mod:`robot_nav.control.regulated_pure_pursuit`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from robot_nav.config.params import check, param
from robot_nav.errors import field_error


@dataclass(frozen=True)
class RegulatedPurePursuitParams:
    """Parameters, with Nav2's names (and units in the field names).

    Defaults suit the bundled robot (footprint radius 0.19 m) at 0.5 m/s. Each field
    declares its scenario key (Nav2's parameter name) and bound.
    """

    desired_linear_vel_mps: float = param(
        0.5, yaml="desired_linear_vel", unit="m/s", gt=0, doc="the cruising speed (the top speed)"
    )
    lookahead_dist_m: float = param(
        0.6,
        yaml="lookahead_dist",
        unit="m",
        gt=0,
        doc="the carrot's distance along the path (without velocity scaling)",
    )
    min_lookahead_dist_m: float = param(
        0.3, yaml="min_lookahead_dist", unit="m", gt=0, doc="the shortest velocity-scaled lookahead"
    )
    max_lookahead_dist_m: float = param(
        0.9, yaml="max_lookahead_dist", unit="m", min=0, doc="the longest velocity-scaled lookahead"
    )
    lookahead_time_s: float = param(
        1.5, yaml="lookahead_time", unit="s", min=0, doc="velocity-scaled lookahead: speed times this time"
    )
    use_velocity_scaled_lookahead_dist: bool = param(False, doc="scale the lookahead with the speed")
    rotate_to_heading_angular_vel_radps: float = param(
        1.8,
        yaml="rotate_to_heading_angular_vel",
        unit="rad/s",
        min=0,
        doc="turn rate when rotating in place to the path's heading",
    )
    rotate_to_heading_min_angle_rad: float = param(
        0.785,
        yaml="rotate_to_heading_min_angle",
        unit="rad",
        min=0,
        doc="rotate in place while the heading error exceeds this",
    )
    rotate_to_heading_done_angle_rad: float = param(
        0.1,
        yaml="rotate_to_heading_done_angle",
        unit="rad",
        min=0,
        doc="an in-place rotation ends below this heading error",
    )
    rotate_to_heading_gain_per_s: float = param(
        3.0,
        yaml="rotate_to_heading_gain",
        unit="1/s",
        min=0,
        doc="turn rate per radian of heading error while rotating in place",
    )
    use_rotate_to_heading: bool = param(
        True, doc="rotate in place towards the path at the start and at sharp turns"
    )
    max_angular_vel_radps: float = param(
        1.8, yaml="max_angular_vel", unit="rad/s", gt=0, doc="the fastest turn rate"
    )
    max_angular_accel_radps2: float = param(
        3.2, yaml="max_angular_accel", unit="rad/s^2", min=0, doc="angular acceleration limit"
    )
    max_linear_accel_mps2: float = param(
        1.0, yaml="max_linear_accel", unit="m/s^2", min=0, doc="linear acceleration limit"
    )
    max_linear_decel_mps2: float = param(
        1.5, yaml="max_linear_decel", unit="m/s^2", min=0, doc="linear deceleration limit"
    )
    max_decel: tuple[float, float] = param(
        (2.5, 3.2),
        unit="m/s^2, rad/s^2",
        gt=0,
        meaning="linear, angular deceleration",
        doc="the robot's braking limits (Nav2's velocity-smoother max_decel, as magnitudes): "
        "the stopping distance bounding the speed by the free distance ahead, and the "
        "deceleration allowed while that bound brakes",
    )
    use_braking_speed_limit: bool = param(
        True,
        doc="with use_collision_detection, bound the speed so that braking at max_decel stops "
        "braking_margin_dist short of the first obstacle along the commanded arc, and check "
        "the motion at least that far",
    )
    braking_margin_dist_m: float = param(
        0.1,
        yaml="braking_margin_dist",
        unit="m",
        min=0,
        doc="the distance the braking speed limit keeps between the stopped robot and an obstacle",
    )
    use_regulated_linear_velocity_scaling: bool = param(True, doc="slow down on tight curves")
    regulated_linear_scaling_min_radius_m: float = param(
        0.9,
        yaml="regulated_linear_scaling_min_radius",
        unit="m",
        min=0,
        doc="curves tighter than this radius slow the robot",
    )
    regulated_linear_scaling_min_speed_mps: float = param(
        0.25,
        yaml="regulated_linear_scaling_min_speed",
        unit="m/s",
        min=0,
        doc="the regulations slow the robot to no less than this",
    )
    use_cost_regulated_linear_velocity_scaling: bool = param(
        True, doc="slow down near obstacles (by the costmap)"
    )
    cost_scaling_dist_m: float = param(
        0.6, yaml="cost_scaling_dist", unit="m", min=0, doc="obstacles nearer than this slow the robot"
    )
    cost_scaling_gain: float = param(1.0, min=0, doc="how strongly nearby obstacles slow the robot")
    approach_velocity_scaling_dist_m: float = param(
        0.6,
        yaml="approach_velocity_scaling_dist",
        unit="m",
        min=0,
        doc="slow down over this last stretch to the goal",
    )
    min_approach_linear_velocity_mps: float = param(
        0.05, yaml="min_approach_linear_velocity", unit="m/s", min=0, doc="the slowest speed near the goal"
    )
    sharp_corner_angle_rad: float = param(
        0.6,
        yaml="sharp_corner_angle",
        unit="rad",
        min=0,
        doc="a turn of the path sharper than this at the carrot is a corner to stop at",
    )
    use_collision_detection: bool = param(True, doc="stop when the projected motion meets an obstacle")
    max_allowed_time_to_collision_up_to_carrot_s: float = param(
        1.0,
        yaml="max_allowed_time_to_collision_up_to_carrot",
        unit="s",
        min=0,
        doc="how far ahead (in time) the motion is checked",
    )
    min_collision_check_dist_m: float = param(
        0.6,
        yaml="min_collision_check_dist",
        unit="m",
        min=0,
        doc="the motion is checked at least this far ahead",
    )
    max_robot_pose_search_dist_m: float = param(
        2.0,
        yaml="max_robot_pose_search_dist",
        unit="m",
        min=0,
        doc="how far ahead along the path the robot's progress is searched",
    )

    TOP_SPEED_KEY: ClassVar[str] = "desired_linear_vel"
    """The scenario key of the fastest forward speed this controller commands."""

    @property
    def braking(self) -> tuple[float, float]:
        """The braking limit's deceleration (m/s^2, ``max_decel``'s linear one) and margin (m)."""
        return self.max_decel[0], self.braking_margin_dist_m

    def __post_init__(self) -> None:
        check(self)
        if self.min_lookahead_dist_m > self.max_lookahead_dist_m:
            raise field_error(type(self), "min_lookahead_dist_m", "must not exceed max_lookahead_dist_m")
        if self.rotate_to_heading_done_angle_rad > self.rotate_to_heading_min_angle_rad:
            raise field_error(
                type(self),
                "rotate_to_heading_done_angle_rad",
                "must not exceed rotate_to_heading_min_angle_rad",
            )
