"""Regulated pure pursuit at Nav2 parity (nav2_regulated_pure_pursuit_controller), as
small pure functions (:mod:`robot_nav.control.regulation`, the collision check
:mod:`robot_nav.control.collision`, the path geometry :mod:`robot_nav.geometry.path`)
strung together by :class:`RegulatedPurePursuitController`.

Per control tick: project the robot onto the path (searching at most
``max_robot_pose_search_dist_m`` ahead of the last projection), take the carrot
interpolated on the path at the (optionally velocity-scaled) lookahead distance, rotate
in place towards it while the heading error is large, otherwise drive the pure-pursuit arc
at a speed regulated by curvature, by the cost under the robot and by the remaining path
length, and bounded by the stopping distance (:mod:`robot_nav.control.stopping`: braking
at ``max_decel`` stops ``braking_margin_dist`` short of the first obstacle along the
commanded arc); check the projected motion against the costmap, at least as far as the
robot needs to stop, and stop rather than drive into a known obstacle; finally limit
accelerations against the measured velocity.

Beyond Nav2: rotation in place has hysteresis (it starts above
``rotate_to_heading_min_angle_rad`` and goes on until the error is below
``rotate_to_heading_done_angle_rad``), so the robot never drives off on an arc towards
what it faces; and rotation slows down so as to stop at the heading it turns to.
"""

from __future__ import annotations

import math

import numpy as np

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.control.collision import ARC_STEP_M_PER_RAD, arc_collides, motion_collides
from robot_nav.control.footprint_check import arc_collision, collision_horizon
from robot_nav.control.pursuit import curvature, rate_limited
from robot_nav.control.regulated_params import RegulatedPurePursuitParams
from robot_nav.control.regulation import (
    approach_limited_speed,
    cost_limited_speed,
    curvature_limited_speed,
    obstacle_distance_from_cost,
    regulated_linear_speed,
    regulated_lookahead_m,
    rotation_speed,
    sharp_corner_ahead,
    should_rotate,
)
from robot_nav.control.stopping import (
    BrakingArc,
    angular_stopping_time_s,
    beyond_band_m,
    braking_horizon_m,
    braking_speed_mps,
)
from robot_nav.costmap import INSCRIBED, NO_INFORMATION, Costmap
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D, to_robot_frame
from robot_nav.geometry.path import (
    advance_on_path,
    arc_lengths,
    as_polyline,
    lookahead_point,
    remaining_length,
    turn_angles,
)
from robot_nav.robot.footprint import Footprint

__all__ = [
    "ARC_STEP_M_PER_RAD",
    "COLLISION_AHEAD",
    "COLLISION_RETRY_LOOKAHEAD_FRACTIONS",
    "RegulatedPurePursuitController",
    "RegulatedPurePursuitParams",
    "approach_limited_speed",
    "arc_collides",
    "cost_limited_speed",
    "curvature_limited_speed",
    "obstacle_distance_from_cost",
    "rate_limited",
    "regulated_linear_speed",
    "regulated_lookahead_m",
    "remaining_length",
    "rotation_speed",
    "sharp_corner_ahead",
    "should_rotate",
]

COLLISION_AHEAD = "collision ahead"
"""The stop reason when the projected motion meets a lethal or inscribed cell."""

COLLISION_RETRY_LOOKAHEAD_FRACTIONS = (1.0, 0.5, 0.25)
"""The carrots tried, as fractions of the lookahead, while the motion towards the
previous one would meet a known obstacle (with ``use_collision_detection``); when the last
one collides too, the robot stops driving and turns towards it."""


class RegulatedPurePursuitController:
    """Regulated pure pursuit on a costmap. See the module docstring."""

    name = "regulated_pure_pursuit"

    def __init__(self, params: RegulatedPurePursuitParams, costmap: Costmap | None = None) -> None:
        if costmap is None and (
            params.use_collision_detection or params.use_cost_regulated_linear_velocity_scaling
        ):
            raise ParameterError(
                "regulated_pure_pursuit needs a costmap for collision detection and cost regulation"
            )
        self.params = params
        self.costmap = costmap
        self._has_unknown = costmap is not None and bool(np.any(costmap.cost == NO_INFORMATION))
        self.stop_reason: str | None = None
        self.footprint: Footprint | None = None
        """The footprint the collision check projects (:meth:`use_footprint`); None: the
        robot's centre against inscribed cells, with the escape rule."""
        self.set_path(np.zeros((1, 2)))
        self.reset()

    def use_footprint(self, footprint: Footprint) -> None:
        """Check motions with ``footprint``: a motion is allowed if and only if the
        footprint along it overlaps no lethal (or unknown) cell
        (:func:`~robot_nav.control.footprint_check.arc_collision`), turning in place too;
        the escape rule for a robot inside an inscribed band goes."""
        self.footprint = footprint

    def reset(self) -> None:
        """Forget the motion state (a new episode): the robot first turns to the path's
        heading (until within ``rotate_to_heading_done_angle``) before driving off."""
        self._rotating = self.params.use_rotate_to_heading
        self._last_error_rad = 0.0
        self.stop_reason = None

    def set_path(self, path_points_m: np.ndarray) -> None:
        """Follow a new (N, 2) polyline from its beginning; the motion state is kept."""
        points = as_polyline(path_points_m)
        self._points = points
        self._cumulative = arc_lengths(points)
        self._turns = turn_angles(points)
        # for the per-tick arithmetic in Python: the same floats, read faster
        self._points_list = points.tolist()
        self._turns_list = self._turns.tolist()
        self._cumulative_list = self._cumulative.tolist()
        self._segment = 0

    def _project(self, pose: Pose2D) -> tuple[int, float]:
        self._segment, fraction = advance_on_path(
            self._points,
            self._cumulative,
            self._segment,
            pose.x_m,
            pose.y_m,
            self.params.max_robot_pose_search_dist_m,
        )
        return self._segment, fraction

    def command(self, pose: Pose2D, measured: VelocityCommand, dt_s: float) -> VelocityCommand:
        """The command for the next ``dt_s`` seconds, from the pose and the measured
        body velocity.

        When the motion towards the carrot would meet a known obstacle, the carrot is
        taken closer (half, then a quarter of the lookahead), which steers back onto the
        path; when every one collides the robot stops driving (``stop_reason`` says why)
        and turns in place towards the nearest of them, to drive on once it faces it.
        """
        params = self.params
        segment, fraction = self._project(pose)
        lookahead_m = sharp_corner_ahead(
            self._points_list,
            self._turns_list,
            segment,
            pose.x_m,
            pose.y_m,
            regulated_lookahead_m(params, measured.linear_mps),
            params,
        )
        fractions = COLLISION_RETRY_LOOKAHEAD_FRACTIONS if params.use_collision_detection else (1.0,)
        cost_here = self._cost_under(pose) if self.costmap is not None else 0
        obstacle_m = (
            obstacle_distance_from_cost(cost_here, self.costmap) if self.costmap is not None else math.inf
        )
        remaining_m = remaining_length(self._cumulative_list, segment, fraction)
        for lookahead_fraction in fractions:  # the carrot distances tried, in turn
            distance_m = lookahead_m * lookahead_fraction if params.use_collision_detection else lookahead_m
            command, rotating, carrot_m, error_rad, blocked = self._pursue(
                pose, measured, dt_s, segment, fraction, distance_m, obstacle_m, remaining_m, cost_here
            )
            if not params.use_collision_detection or not (
                blocked or self._collision_ahead(pose, command, carrot_m, cost_here)
            ):
                self._rotating = rotating
                self._last_error_rad = error_rad
                self.stop_reason = None
                return command
        # every arc meets an obstacle: stop driving and turn in place (which sweeps
        # nothing for a round robot) towards the nearest carrot, then drive straight to it
        self.stop_reason = COLLISION_AHEAD
        self._rotating = params.use_rotate_to_heading
        if not self._rotating:
            return STOP
        nearest_m = lookahead_m * fractions[-1]
        carrot = lookahead_point(self._points, segment, fraction, pose.x_m, pose.y_m, nearest_m)
        local_x, local_y = to_robot_frame(pose, carrot)
        self._last_error_rad = math.atan2(local_y, local_x) if abs(local_x) + abs(local_y) > 1e-9 else 0.0
        angular = rate_limited(
            rotation_speed(self._last_error_rad, params),
            measured.angular_radps,
            params.max_angular_accel_radps2,
            params.max_angular_accel_radps2,
            dt_s,
        )
        turn = VelocityCommand(0.0, float(angular))
        if self.footprint is not None and self._footprint_ahead(pose, turn, 0.0):
            return STOP  # a footprint that is not round may not turn here either
        return turn

    def _pursue(
        self,
        pose: Pose2D,
        measured: VelocityCommand,
        dt_s: float,
        segment: int,
        fraction: float,
        lookahead_m: float,
        obstacle_m: float,
        remaining_m: float,
        cost_here: int,
    ) -> tuple[VelocityCommand, bool, float, float, bool]:
        """The rate-limited command towards the carrot ``lookahead_m`` ahead, whether it
        turns in place, the carrot's distance, the heading error to it and whether the
        arc is blocked (the braking limit allows no speed on it).
        ``obstacle_m`` and ``remaining_m`` are what the speed regulation needs that does
        not depend on the carrot: the obstacle distance the cost under the robot stands
        for and the remaining path length; ``cost_here`` the cost under the robot."""
        params = self.params
        carrot = lookahead_point(self._points, segment, fraction, pose.x_m, pose.y_m, lookahead_m)
        local_x, local_y = to_robot_frame(pose, carrot)
        carrot_m = math.hypot(local_x, local_y)
        heading_error = math.atan2(local_y, local_x) if carrot_m > 1e-9 else 0.0
        crossed = heading_error * self._last_error_rad < 0.0
        rotating = should_rotate(heading_error, self._rotating, params, crossed)
        decel = params.max_linear_decel_mps2
        blocked = False
        if rotating:
            linear, angular = 0.0, rotation_speed(heading_error, params)
        else:
            kappa = curvature(local_x, local_y)
            linear = regulated_linear_speed(kappa, obstacle_m, remaining_m, params)
            if params.use_collision_detection and params.use_braking_speed_limit:
                assert self.costmap is not None
                arc = BrakingArc(kappa, linear, abs(measured.linear_mps) * dt_s, cost_here)
                braking = braking_speed_mps(
                    self.costmap, pose, arc, *params.braking, self.footprint, shortcut=not self._has_unknown
                )
                if braking < linear:  # the stopping distance bites: brake as hard as the robot can
                    linear, decel = braking, max(decel, params.max_decel[0])
                    blocked = braking <= 0.0
            angular = linear * kappa
            if abs(angular) > params.max_angular_vel_radps:
                scale = params.max_angular_vel_radps / abs(angular)
                linear, angular = linear * scale, angular * scale
        linear = rate_limited(linear, measured.linear_mps, params.max_linear_accel_mps2, decel, dt_s)
        angular = rate_limited(
            angular,
            measured.angular_radps,
            params.max_angular_accel_radps2,
            params.max_angular_accel_radps2,
            dt_s,
        )
        return VelocityCommand(float(linear), float(angular)), rotating, carrot_m, heading_error, blocked

    def _grown_horizon(self, linear_mps: float, distance_m: float) -> float:
        """``distance_m``, grown to cover the stopping distance from ``linear_mps`` plus
        ``braking_margin_dist`` (with ``use_braking_speed_limit``)."""
        stop_m = braking_horizon_m(abs(linear_mps), *self.params.braking)
        return max(distance_m, stop_m) if self.params.use_braking_speed_limit else distance_m

    def _cost_under(self, pose: Pose2D) -> int:
        assert self.costmap is not None
        return int(self.costmap.cell_value(self.costmap.cost, pose.x_m, pose.y_m, NO_INFORMATION))

    def _surely_clear(self, pose: Pose2D, distance_m: float) -> bool:
        """True when the costmap proves no inscribed cell within ``distance_m`` of the
        robot, so the projection need not be looked up."""
        assert self.costmap is not None
        if self._has_unknown:
            return False  # the distance transform does not see unknown cells
        return self.costmap.clear_within(pose.x_m, pose.y_m, distance_m)

    def _collision_ahead(
        self, pose: Pose2D, command: VelocityCommand, carrot_m: float, cost_here: int
    ) -> bool:
        """Nav2's check: the motion projected for ``max_allowed_time_to_collision_up_to_carrot``
        seconds, but at least ``min_collision_check_dist`` metres (so a slow robot cannot
        creep towards an obstacle) and no farther than the carrot, meets a lethal or
        inscribed cell.

        A robot whose cell is inscribed may cross inscribed cells to get out (see
        :func:`~robot_nav.control.collision.arc_collides`), but only those of the layer it is inscribed in: on
        a costmap over a ``base`` (the people layer over the live costmap), a robot that
        is inscribed only because a person stands close is checked against the base's
        inscribed cells as before, so a person beside it never lets it cut into a
        wall's inscribed band. Where the layer on top adds nothing under the robot (no
        person close, or none in view) the base check decides nothing new."""
        assert self.costmap is not None
        params = self.params
        if self.footprint is not None:
            return self._footprint_ahead(pose, command, carrot_m)
        linear = command.linear_mps
        if abs(linear) < 1e-6 or carrot_m < 1e-6:
            return False  # turning in place sweeps nothing for a round robot
        distance_m = abs(linear) * params.max_allowed_time_to_collision_up_to_carrot_s
        distance_m = min(carrot_m, max(distance_m, params.min_collision_check_dist_m))
        distance_m = self._grown_horizon(linear, distance_m)
        if self._surely_clear(pose, distance_m):
            return False
        horizon_s = distance_m / abs(linear)
        if motion_collides(self.costmap, pose, command, horizon_s, cost_here):
            return True
        base = self.costmap.base
        if cost_here < INSCRIBED or base is None:
            return False
        base_here = int(base.cell_value(base.cost, pose.x_m, pose.y_m, NO_INFORMATION))
        return base_here < INSCRIBED and motion_collides(base, pose, command, horizon_s, base_here)

    def _footprint_ahead(self, pose: Pose2D, command: VelocityCommand, carrot_m: float) -> bool:
        """Whether the footprint along ``command`` (as far as
        :func:`~robot_nav.control.footprint_check.collision_horizon` says) overlaps a
        lethal or unknown cell; a region the costmap proves clear is not looked up."""
        assert self.costmap is not None and self.footprint is not None
        params = self.params
        horizon_s, distance_m = collision_horizon(
            command,
            carrot_m,
            params.max_allowed_time_to_collision_up_to_carrot_s,
            params.min_collision_check_dist_m,
        )
        if distance_m > 0.0:  # driving: look at least as far as stopping needs
            distance_m = self._grown_horizon(command.linear_mps, distance_m)
            horizon_s = distance_m / abs(command.linear_mps)
        elif params.use_braking_speed_limit:  # turning in place: as long as stopping the turn takes
            horizon_s = max(horizon_s, angular_stopping_time_s(command.angular_radps, params.max_decel[1]))
        if self._surely_clear(pose, distance_m + beyond_band_m(self.costmap, self.footprint)):
            return False
        return arc_collision(self.costmap, pose, command, self.footprint, horizon_s, distance_m).collides
