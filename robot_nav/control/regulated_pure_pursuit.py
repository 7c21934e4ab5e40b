"""Regulated pure pursuit at Nav2 parity (nav2_regulated_pure_pursuit_controller), as
small pure functions strung together by :class:`RegulatedPurePursuitController`.

Per control tick: project the robot onto the path (searching at most
``max_robot_pose_search_dist_m`` ahead of the last projection), take the carrot
interpolated on the path at the (optionally velocity-scaled) lookahead distance, rotate
in place towards it while the heading error is large, otherwise drive the pure-pursuit arc
at a speed regulated by curvature, by the cost under the robot and by the remaining path
length; check the projected motion against the costmap and stop rather than drive into a
known obstacle; finally limit accelerations against the measured velocity.

Beyond Nav2: rotation in place has hysteresis (it starts above
``rotate_to_heading_min_angle_rad`` and goes on until the error is below
``rotate_to_heading_done_angle_rad``), so the robot never drives off on an arc towards
what it faces; and rotation slows down so as to stop at the heading it turns to.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numba
import numpy as np

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.control.pure_pursuit import (
    advance_on_path,
    arc_lengths,
    as_polyline,
    curvature,
    lookahead_point,
    lookahead_xy,
    to_robot_frame,
    turn_angles,
)
from robot_nav.costmap import INSCRIBED, LETHAL, MAX_NON_OBSTACLE, NO_INFORMATION, Costmap
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.validation import require_non_negative

COLLISION_AHEAD = "collision ahead"
"""The stop reason when the projected motion meets a lethal or inscribed cell."""

COLLISION_RETRY_LOOKAHEAD_FRACTIONS = (1.0, 0.5, 0.25)
"""The carrots tried, as fractions of the lookahead, while the motion towards the
previous one would meet a known obstacle (with ``use_collision_detection``); when the last
one collides too, the robot stops driving and turns towards it."""

ARC_STEP_M_PER_RAD = 0.2
"""Metres of travel one radian of turn counts as when the projected motion is sampled
about a costmap cell apart, so that a tight arc, whose centre travels little while the
robot turns much, is sampled finely too (0.2 m is about the bundled robot's footprint
radius, 0.19 m: how far a point on its rim moves per radian)."""


@dataclass(frozen=True)
class RegulatedPurePursuitParams:
    """Parameters, with Nav2's names (and units in the field names).

    Defaults suit the bundled robot (footprint radius 0.19 m) at 0.5 m/s. ``KEYS`` maps each scenario key
    (Nav2's parameter name) to its field.
    """

    desired_linear_vel_mps: float = 0.5
    lookahead_dist_m: float = 0.6
    min_lookahead_dist_m: float = 0.3
    max_lookahead_dist_m: float = 0.9
    lookahead_time_s: float = 1.5
    use_velocity_scaled_lookahead_dist: bool = False
    rotate_to_heading_angular_vel_radps: float = 1.8
    rotate_to_heading_min_angle_rad: float = 0.785
    rotate_to_heading_done_angle_rad: float = 0.1
    rotate_to_heading_gain_per_s: float = 3.0
    use_rotate_to_heading: bool = True
    max_angular_vel_radps: float = 1.8
    max_angular_accel_radps2: float = 3.2
    max_linear_accel_mps2: float = 1.0
    max_linear_decel_mps2: float = 1.5
    use_regulated_linear_velocity_scaling: bool = True
    regulated_linear_scaling_min_radius_m: float = 0.9
    regulated_linear_scaling_min_speed_mps: float = 0.25
    use_cost_regulated_linear_velocity_scaling: bool = True
    cost_scaling_dist_m: float = 0.6
    cost_scaling_gain: float = 1.0
    approach_velocity_scaling_dist_m: float = 0.6
    min_approach_linear_velocity_mps: float = 0.05
    sharp_corner_angle_rad: float = 0.6
    use_collision_detection: bool = True
    max_allowed_time_to_collision_up_to_carrot_s: float = 1.0
    min_collision_check_dist_m: float = 0.6
    max_robot_pose_search_dist_m: float = 2.0

    TOP_SPEED_KEY: ClassVar[str] = "desired_linear_vel"
    """The scenario key of the fastest forward speed this controller commands."""
    KEYS: ClassVar[dict[str, str]] = {
        "desired_linear_vel": "desired_linear_vel_mps",
        "lookahead_dist": "lookahead_dist_m",
        "min_lookahead_dist": "min_lookahead_dist_m",
        "max_lookahead_dist": "max_lookahead_dist_m",
        "lookahead_time": "lookahead_time_s",
        "use_velocity_scaled_lookahead_dist": "use_velocity_scaled_lookahead_dist",
        "rotate_to_heading_angular_vel": "rotate_to_heading_angular_vel_radps",
        "rotate_to_heading_min_angle": "rotate_to_heading_min_angle_rad",
        "rotate_to_heading_done_angle": "rotate_to_heading_done_angle_rad",
        "rotate_to_heading_gain": "rotate_to_heading_gain_per_s",
        "use_rotate_to_heading": "use_rotate_to_heading",
        "max_angular_vel": "max_angular_vel_radps",
        "max_angular_accel": "max_angular_accel_radps2",
        "max_linear_accel": "max_linear_accel_mps2",
        "max_linear_decel": "max_linear_decel_mps2",
        "use_regulated_linear_velocity_scaling": "use_regulated_linear_velocity_scaling",
        "regulated_linear_scaling_min_radius": "regulated_linear_scaling_min_radius_m",
        "regulated_linear_scaling_min_speed": "regulated_linear_scaling_min_speed_mps",
        "use_cost_regulated_linear_velocity_scaling": "use_cost_regulated_linear_velocity_scaling",
        "cost_scaling_dist": "cost_scaling_dist_m",
        "cost_scaling_gain": "cost_scaling_gain",
        "approach_velocity_scaling_dist": "approach_velocity_scaling_dist_m",
        "min_approach_linear_velocity": "min_approach_linear_velocity_mps",
        "sharp_corner_angle": "sharp_corner_angle_rad",
        "use_collision_detection": "use_collision_detection",
        "max_allowed_time_to_collision_up_to_carrot": "max_allowed_time_to_collision_up_to_carrot_s",
        "min_collision_check_dist": "min_collision_check_dist_m",
        "max_robot_pose_search_dist": "max_robot_pose_search_dist_m",
    }

    def __post_init__(self) -> None:
        numbers = {key: name for key, name in self.KEYS.items() if not isinstance(getattr(self, name), bool)}
        require_non_negative("controller", self, numbers)
        for key in ("desired_linear_vel", "lookahead_dist", "min_lookahead_dist", "max_angular_vel"):
            if getattr(self, self.KEYS[key]) <= 0.0:
                raise ParameterError(f"controller {key} must be positive")
        if self.min_lookahead_dist_m > self.max_lookahead_dist_m:
            raise ParameterError("controller min_lookahead_dist must not exceed max_lookahead_dist")
        if self.rotate_to_heading_done_angle_rad > self.rotate_to_heading_min_angle_rad:
            raise ParameterError(
                "controller rotate_to_heading_done_angle must not exceed rotate_to_heading_min_angle"
            )


def lookahead_distance(params: RegulatedPurePursuitParams, speed_mps: float) -> float:
    """``lookahead_dist``, or with velocity scaling ``|speed| * lookahead_time`` clamped to
    [min_lookahead_dist, max_lookahead_dist]."""
    if not params.use_velocity_scaled_lookahead_dist:
        return params.lookahead_dist_m
    scaled = abs(speed_mps) * params.lookahead_time_s
    return min(max(scaled, params.min_lookahead_dist_m), params.max_lookahead_dist_m)


def curvature_limited_speed(speed_mps: float, kappa: float, params: RegulatedPurePursuitParams) -> float:
    """Nav2's curvature regulation: on a turn of radius below
    ``regulated_linear_scaling_min_radius`` the speed scales by radius / min radius."""
    if not params.use_regulated_linear_velocity_scaling or abs(kappa) < 1e-9:
        return speed_mps
    radius = 1.0 / abs(kappa)
    if radius < params.regulated_linear_scaling_min_radius_m:
        return speed_mps * radius / params.regulated_linear_scaling_min_radius_m
    return speed_mps


def obstacle_distance_from_cost(cost: int, costmap: Costmap) -> float:
    """The distance (m) to the nearest obstacle that a cost stands for, inverting the
    costmap's own inflation: ``inscribed - ln(cost / 252) / cost_scaling_factor``.
    ``inf`` for cost 0 (beyond the inflation radius); the inscribed radius for costs at
    or above INSCRIBED."""
    params = costmap.params
    if cost <= 0:
        return math.inf
    if cost >= INSCRIBED:
        return params.inscribed_radius_m
    if params.cost_scaling_factor == 0.0:
        return params.inscribed_radius_m
    return params.inscribed_radius_m - math.log(cost / MAX_NON_OBSTACLE) / params.cost_scaling_factor


def cost_limited_speed(
    speed_mps: float, obstacle_distance_m: float, params: RegulatedPurePursuitParams
) -> float:
    """Nav2's cost regulation: closer than ``cost_scaling_dist`` to an obstacle, the speed
    scales by ``cost_scaling_gain * distance / cost_scaling_dist``."""
    if not params.use_cost_regulated_linear_velocity_scaling:
        return speed_mps
    if obstacle_distance_m < params.cost_scaling_dist_m:
        return speed_mps * params.cost_scaling_gain * obstacle_distance_m / params.cost_scaling_dist_m
    return speed_mps


def approach_limited_speed(speed_mps: float, remaining_m: float, params: RegulatedPurePursuitParams) -> float:
    """Nav2's approach scaling on the remaining path length: within
    ``approach_velocity_scaling_dist`` of the end the speed scales by remaining / that
    distance, never below ``min_approach_linear_velocity``."""
    if remaining_m >= params.approach_velocity_scaling_dist_m:
        return speed_mps
    scaled = speed_mps * remaining_m / params.approach_velocity_scaling_dist_m
    return min(speed_mps, max(scaled, params.min_approach_linear_velocity_mps))


def regulated_linear_speed(
    kappa: float, obstacle_distance_m: float, remaining_m: float, params: RegulatedPurePursuitParams
) -> float:
    """The desired speed after the curvature and cost regulations (their minimum, not
    below ``regulated_linear_scaling_min_speed``) and the approach scaling."""
    desired = params.desired_linear_vel_mps
    regulated = min(
        curvature_limited_speed(desired, kappa, params),
        cost_limited_speed(desired, obstacle_distance_m, params),
    )
    if regulated < desired:
        regulated = max(regulated, min(params.regulated_linear_scaling_min_speed_mps, desired))
    return approach_limited_speed(regulated, remaining_m, params)


def should_rotate(
    heading_error_rad: float, rotating: bool, params: RegulatedPurePursuitParams, crossed: bool = False
) -> bool:
    """Rotate in place when the heading error exceeds ``rotate_to_heading_min_angle``;
    once rotating, go on until it is below ``rotate_to_heading_done_angle`` or the turn
    ``crossed`` the heading (the error changed sign) within the min angle."""
    if not params.use_rotate_to_heading:
        return False
    if not rotating:
        return abs(heading_error_rad) > params.rotate_to_heading_min_angle_rad
    if crossed and abs(heading_error_rad) <= params.rotate_to_heading_min_angle_rad:
        return False
    return abs(heading_error_rad) > params.rotate_to_heading_done_angle_rad


def rotation_speed(heading_error_rad: float, params: RegulatedPurePursuitParams) -> float:
    """The in-place turn rate towards a heading error: ``rotate_to_heading_angular_vel``,
    slowed near the target so that at ``max_angular_accel`` it could stop there
    (``sqrt(2 a |error|)``) and, closer still, proportional to the error
    (``rotate_to_heading_gain * |error|``), so it settles instead of overshooting."""
    error = abs(heading_error_rad)
    braking = math.sqrt(2.0 * params.max_angular_accel_radps2 * error)
    settling = params.rotate_to_heading_gain_per_s * error
    return math.copysign(
        min(params.rotate_to_heading_angular_vel_radps, braking, settling), heading_error_rad
    )


def rate_limited(
    target: float, measured: float, max_increase: float, max_decrease: float, dt_s: float
) -> float:
    """``target``, moved from the ``measured`` value by at most ``max_increase * dt``
    away from zero and ``max_decrease * dt`` towards zero."""
    if abs(target) >= abs(measured) and target * measured >= 0.0:
        step = max_increase * dt_s
    else:
        step = max_decrease * dt_s
    return measured + min(max(target - measured, -step), step)


def projected_poses(
    pose: Pose2D, linear_mps: float, angular_radps: float, horizon_s: float, step_m: float
) -> np.ndarray:
    """(N, 2) positions of the robot driving the arc (linear, angular) from ``pose`` for
    ``horizon_s``, about ``step_m`` apart (in travel or in swept angle times
    :data:`ARC_STEP_M_PER_RAD`), the first after one step, the last at the horizon."""
    travel_m = abs(linear_mps) * horizon_s
    turn_rad = abs(angular_radps) * horizon_s
    count = max(1, math.ceil(max(travel_m, turn_rad * ARC_STEP_M_PER_RAD) / step_m))
    times = np.arange(1, count + 1) * (horizon_s / count)
    headings = pose.yaw_rad + angular_radps * times
    if abs(angular_radps) < 1e-9:
        xs = pose.x_m + linear_mps * times * math.cos(pose.yaw_rad)
        ys = pose.y_m + linear_mps * times * math.sin(pose.yaw_rad)
    else:
        radius = linear_mps / angular_radps
        xs = pose.x_m + radius * (np.sin(headings) - math.sin(pose.yaw_rad))
        ys = pose.y_m - radius * (np.cos(headings) - math.cos(pose.yaw_rad))
    return np.column_stack([xs, ys])


def collision_imminent(costmap: Costmap, points_m: np.ndarray, current_cost: int = 0) -> bool:
    """True when any projected robot centre lies on a cell whose cost is INSCRIBED or
    more (the round footprint may overlap an obstacle there) or off the map. A robot
    already at ``current_cost`` >= INSCRIBED may cross inscribed cells on a motion that
    gets it out (its last point below INSCRIBED), never a lethal or unknown cell."""
    costs = costmap.costs_at_world(points_m)
    if current_cost < INSCRIBED:
        return bool(np.any(costs >= INSCRIBED))
    return bool(np.any(costs >= LETHAL) or costs[-1] >= INSCRIBED)


def sharp_corner_ahead(
    points: np.ndarray | Sequence[Sequence[float]],
    turn_angles_rad: np.ndarray | Sequence[float],
    segment: int,
    x_m: float,
    y_m: float,
    lookahead_m: float,
    params: RegulatedPurePursuitParams,
) -> float:
    """The lookahead, shortened to the distance to the first vertex after the robot's
    segment that turns by more than ``sharp_corner_angle`` and lies within the lookahead,
    so the robot drives to a corner the smoother could not round instead of cutting it;
    once within ``min_lookahead_dist`` of that vertex, the full lookahead (past it)."""
    for vertex in range(segment + 1, len(points) - 1):
        vertex_x_m, vertex_y_m = points[vertex]
        distance_m = math.hypot(vertex_x_m - x_m, vertex_y_m - y_m)
        if distance_m > lookahead_m:
            break
        if turn_angles_rad[vertex] > params.sharp_corner_angle_rad:
            return lookahead_m if distance_m < params.min_lookahead_dist_m else distance_m
    return lookahead_m


@numba.njit(cache=True)
def arc_collides(  # type: ignore[no-untyped-def]
    cost,
    origin_x_m,
    origin_y_m,
    resolution_m,
    x_m,
    y_m,
    yaw_rad,
    linear_mps,
    angular_radps,
    horizon_s,
    step_m,
    current_cost,
):
    """Compiled ``collision_imminent(costmap, projected_poses(...), current_cost)``: the
    same points, the same verdict, without building arrays (the controller asks every
    tick). ``cost`` is the costmap's (rows, cols) array."""
    turn_m = abs(angular_radps) * horizon_s * ARC_STEP_M_PER_RAD
    count = max(1, math.ceil(max(abs(linear_mps) * horizon_s, turn_m) / step_m))
    rows, cols = cost.shape
    last = 0
    for index in range(1, count + 1):
        time_s = index * (horizon_s / count)
        if abs(angular_radps) < 1e-9:
            px = x_m + linear_mps * time_s * math.cos(yaw_rad)
            py = y_m + linear_mps * time_s * math.sin(yaw_rad)
        else:
            radius = linear_mps / angular_radps
            heading = yaw_rad + angular_radps * time_s
            px = x_m + radius * (math.sin(heading) - math.sin(yaw_rad))
            py = y_m - radius * (math.cos(heading) - math.cos(yaw_rad))
        col = math.floor((px - origin_x_m) / resolution_m)
        row = math.floor((py - origin_y_m) / resolution_m)
        last = int(cost[row, col]) if 0 <= row < rows and 0 <= col < cols else NO_INFORMATION
        if last >= (INSCRIBED if current_cost < INSCRIBED else LETHAL):
            return True
    return current_cost >= INSCRIBED and last >= INSCRIBED


def remaining_length(cumulative_m: np.ndarray | Sequence[float], segment: int, fraction: float) -> float:
    """Path length from the projection (segment, fraction) to the end, given the
    cumulative length at every vertex."""
    at = cumulative_m[segment] + fraction * (cumulative_m[segment + 1] - cumulative_m[segment])
    return float(cumulative_m[-1] - at)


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
        self.set_path(np.zeros((1, 2)))
        self.reset()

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
            lookahead_distance(params, measured.linear_mps),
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
            command, rotating, carrot_m, error_rad = self._pursue(
                pose, measured, dt_s, segment, fraction, distance_m, obstacle_m, remaining_m
            )
            if not params.use_collision_detection or not self._collision_ahead(
                pose, command, carrot_m, cost_here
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
        return VelocityCommand(0.0, float(angular))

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
    ) -> tuple[VelocityCommand, bool, float, float]:
        """The rate-limited command towards the carrot ``lookahead_m`` ahead, whether it
        turns in place, the carrot's distance and the heading error to it.
        ``obstacle_m`` and ``remaining_m`` are what the speed regulation needs that does
        not depend on the carrot: the obstacle distance the cost under the robot stands
        for and the remaining path length."""
        params = self.params
        carrot = lookahead_xy(self._points, segment, fraction, pose.x_m, pose.y_m, lookahead_m)
        local_x, local_y = to_robot_frame(pose, carrot)
        carrot_m = math.hypot(local_x, local_y)
        heading_error = math.atan2(local_y, local_x) if carrot_m > 1e-9 else 0.0
        crossed = heading_error * self._last_error_rad < 0.0
        rotating = should_rotate(heading_error, self._rotating, params, crossed)
        if rotating:
            linear, angular = 0.0, rotation_speed(heading_error, params)
        else:
            kappa = curvature(local_x, local_y)
            linear = regulated_linear_speed(kappa, obstacle_m, remaining_m, params)
            angular = linear * kappa
            if abs(angular) > params.max_angular_vel_radps:
                scale = params.max_angular_vel_radps / abs(angular)
                linear, angular = linear * scale, angular * scale
        linear = rate_limited(
            linear, measured.linear_mps, params.max_linear_accel_mps2, params.max_linear_decel_mps2, dt_s
        )
        angular = rate_limited(
            angular,
            measured.angular_radps,
            params.max_angular_accel_radps2,
            params.max_angular_accel_radps2,
            dt_s,
        )
        return VelocityCommand(float(linear), float(angular)), rotating, carrot_m, heading_error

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
        :func:`collision_imminent`), but only those of the layer it is inscribed in: on
        a costmap over a ``base`` (the people layer over the live costmap), a robot that
        is inscribed only because a person stands close is checked against the base's
        inscribed cells as before, so a person beside it never lets it cut into a
        wall's inscribed band. Where the layer on top adds nothing under the robot (no
        person close, or none in view) the base check decides nothing new."""
        assert self.costmap is not None
        params = self.params
        linear = command.linear_mps
        if abs(linear) < 1e-6 or carrot_m < 1e-6:
            return False  # turning in place sweeps nothing for a round robot
        distance_m = abs(linear) * params.max_allowed_time_to_collision_up_to_carrot_s
        distance_m = min(carrot_m, max(distance_m, params.min_collision_check_dist_m))
        if self._surely_clear(pose, distance_m):
            return False
        horizon_s = distance_m / abs(linear)
        if self._arc_collides(self.costmap, pose, command, horizon_s, cost_here):
            return True
        base = self.costmap.base
        if cost_here < INSCRIBED or base is None:
            return False
        base_here = int(base.cell_value(base.cost, pose.x_m, pose.y_m, NO_INFORMATION))
        return base_here < INSCRIBED and self._arc_collides(base, pose, command, horizon_s, base_here)

    @staticmethod
    def _arc_collides(
        costmap: Costmap, pose: Pose2D, command: VelocityCommand, horizon_s: float, current_cost: int
    ) -> bool:
        """:func:`arc_collides` of the motion ``command`` from ``pose`` for ``horizon_s``
        on ``costmap``, for a robot on a cell of ``current_cost``."""
        spec = costmap.spec
        return bool(
            arc_collides(
                costmap.cost,
                spec.origin_x_m,
                spec.origin_y_m,
                spec.resolution_m,
                pose.x_m,
                pose.y_m,
                pose.yaw_rad,
                command.linear_mps,
                command.angular_radps,
                horizon_s,
                spec.resolution_m,
                current_cost,
            )
        )
