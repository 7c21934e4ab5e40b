"""The environment's spaces and how an episode's observation fills them.

Observation (a ``Dict``; with ``dtype="float32"`` or ``"float64"`` every entry has that
dtype, by default ``scan`` is float32 and the rest float64):

* ``scan`` (one entry per lidar ray, first to last as the scanner sweeps
  counter-clockwise): the range in metres; a ray with no return within ``range_max``
  reads ``range_max``, a ray with no valid reading (closer than ``range_min``, or on the
  robot or the floor) reads 0. All zeros before the first scan.
* ``goal``: the goal in the robot's frame, the straight-line distance (m; ``info`` has
  the distance along the map as well) and the bearing (rad, counter-clockwise from the
  heading, in [-pi, pi]).
* ``velocity``: the measured body velocity, linear (m/s) and angular (rad/s), clipped to
  twice the action bounds (a bump can jolt the base beyond what its wheels give).
* ``pose``: x, y (m) and yaw (rad, in [-pi, pi]); with ``pose="map"`` (the default) on
  the map, clipped to its bounds; with ``pose="start"`` in the frame of the episode's
  start pose (x ahead of the start, yaw from the start's heading).
* ``path`` (only with ``path_waypoints=N`` above 0): the next N waypoints of the plan the
  robot follows (the expert's path, replanned as it replans; the first plan without the
  expert), ``path_spacing_m`` apart along it from the path's point nearest the robot, as
  (x ahead, y to the left) in the robot's frame (m), shape (N, 2); past the path's end,
  its last point; with no path, the goal.

The map's bounds bound ``goal``'s distance, ``pose`` and ``path`` in a sweep of one
world; in a sweep over many worlds those entries are unbounded (``-inf`` to ``inf``), so
that one space holds every world (the worlds are built as tasks need them, their bounds
unknown when the space is made).

Action: ``Box`` (float64) of the linear (m/s) and angular (rad/s) command, bounded by
what the robot's wheels can give on their control range (straight at top speed, or
turning on the spot with both wheels at it); with ``action_space="normalized"`` a box
of [-1, 1] for each, scaled to those bounds. An action outside the box is clipped to it,
and each wheel's speed is then held to its actuator's control range by MuJoCo, as for
any command; a NaN or infinite action raises ParameterError. A robot whose wheel
actuators have no control range takes the reference controller's top speed instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from gymnasium import spaces

from robot_nav.config.reader import located
from robot_nav.control.base import VelocityCommand
from robot_nav.control.registry import top_speed
from robot_nav.errors import ParameterError, field_error, section_error
from robot_nav.geometry import Pose2D, wrap_angle
from robot_nav.gym.path import PathWaypoints
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import LidarParams, LidarScan
from robot_nav.settings import Scenario
from robot_nav.sim.observation import Observation
from robot_nav.sim.world import World

VELOCITY_BOUND_FACTOR = 2.0
"""The observed velocity's bounds over the action's."""
ACTION_SPACES = ("velocity", "normalized")
"""``action_space``: m/s and rad/s, or [-1, 1] scaled to them."""
POSE_FRAMES = ("map", "start")
"""``pose``: on the map, or in the frame of the episode's start pose."""
DTYPES = (None, "float32", "float64")
"""``dtype``: None (scan float32, the rest float64), or one float dtype for all."""


def _clamp(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


@dataclass(frozen=True)
class SpaceOptions:
    """How the environment shapes its spaces (its keyword arguments of the same names;
    see the module docstring). Raises ParameterError for a value not offered."""

    action_space: str = "velocity"
    dtype: str | None = None
    pose: str = "map"
    path_waypoints: int = 0
    path_spacing_m: float = 0.5

    def __post_init__(self) -> None:
        for name, value, offered in (
            ("action_space", self.action_space, ACTION_SPACES),
            ("dtype", self.dtype, DTYPES),
            ("pose", self.pose, POSE_FRAMES),
        ):
            if value not in offered:
                raise ParameterError(f"{name} {value!r} is not offered; choose one of {list(offered)}")
        count = self.path_waypoints
        if isinstance(count, bool) or not isinstance(count, int) or count < 0:
            raise ParameterError(f"path_waypoints must be a whole number >= 0, got {count!r}")
        spacing = self.path_spacing_m
        if isinstance(spacing, bool) or not (math.isfinite(spacing) and spacing > 0):
            raise ParameterError(f"path_spacing_m must be a number of metres > 0, got {spacing!r}")


@dataclass(frozen=True, eq=False)
class SpaceLayout:
    """The bounds of the spaces of the environment's worlds, and the conversions between
    an episode's observation and the environment's arrays."""

    lidar: LidarParams
    top_linear_mps: float
    top_angular_radps: float
    extent_m: tuple[float, float, float, float] | None
    """The map's (x0, y0, x1, y1); None for a sweep over many worlds (unbounded)."""
    options: SpaceOptions = field(default_factory=SpaceOptions)

    @property
    def _reach_m(self) -> float:
        """The longest distance on the map (its diagonal; inf over many worlds)."""
        if self.extent_m is None:
            return math.inf
        x0, y0, x1, y1 = self.extent_m
        return math.hypot(x1 - x0, y1 - y0)

    def _dtype(self, default: type) -> type:
        return default if self.options.dtype is None else np.dtype(self.options.dtype).type

    @property
    def action_space(self) -> spaces.Box:
        """(linear m/s, angular rad/s), or [-1, 1] for each with ``normalized``."""
        if self.options.action_space == "normalized":
            return spaces.Box(-1.0, 1.0, (2,), dtype=np.float64)
        high = np.array([self.top_linear_mps, self.top_angular_radps])
        return spaces.Box(-high, high, dtype=np.float64)

    @property
    def observation_space(self) -> spaces.Dict:
        """The ``Dict`` of the module docstring."""
        real, reach_m = self._dtype(np.float64), self._reach_m
        velocity = VELOCITY_BOUND_FACTOR * np.array([self.top_linear_mps, self.top_angular_radps])
        if self.extent_m is None or self.options.pose == "start":
            low_xy, high_xy = [-reach_m, -reach_m], [reach_m, reach_m]
        else:
            low_xy, high_xy = list(self.extent_m[:2]), list(self.extent_m[2:])

        def box(low: object, high: object, shape: tuple[int, ...] = ()) -> spaces.Box:
            low, high = np.asarray(low, dtype=real), np.asarray(high, dtype=real)
            shape = shape or low.shape
            return spaces.Box(np.broadcast_to(low, shape), np.broadcast_to(high, shape), dtype=real)

        scan = self._dtype(np.float32)
        entries = {
            "scan": spaces.Box(scan(0.0), scan(self.lidar.range_max_m), (self.lidar.rays,), dtype=scan),
            "goal": box([0.0, -math.pi], [reach_m, math.pi]),
            "velocity": box(-velocity, velocity),
            "pose": box([*low_xy, -math.pi], [*high_xy, math.pi]),
        }
        if self.options.path_waypoints:
            entries["path"] = box(-reach_m, reach_m, (self.options.path_waypoints, 2))
        return spaces.Dict(entries)

    def command(self, action: np.ndarray) -> VelocityCommand:
        """The command of an action, clipped to the action box. Raises ParameterError
        for an action that is not two finite numbers."""
        try:
            values = np.asarray(action, dtype=np.float64).reshape(2)
        except (TypeError, ValueError):
            raise ParameterError(f"an action is two numbers (linear, angular), got {action!r}") from None
        if not np.isfinite(values).all():
            raise ParameterError(f"an action must be finite, got {values.tolist()}")
        linear, angular = values.tolist()
        top_linear, top_angular = self.top_linear_mps, self.top_angular_radps
        if self.options.action_space == "normalized":
            return VelocityCommand(
                _clamp(linear, -1.0, 1.0) * top_linear, _clamp(angular, -1.0, 1.0) * top_angular
            )
        return VelocityCommand(
            _clamp(linear, -top_linear, top_linear), _clamp(angular, -top_angular, top_angular)
        )

    def scan(self, scan: LidarScan | None) -> np.ndarray:
        """The ``scan`` entry of a scan (zeros for None)."""
        dtype = self._dtype(np.float32)
        if scan is None:
            return np.zeros(self.lidar.rays, dtype=dtype)
        ranges = np.minimum(scan.ranges_m, self.lidar.range_max_m)
        return np.nan_to_num(ranges, nan=0.0, copy=False).astype(dtype)

    def observe(
        self,
        observation: Observation,
        goal_xy_m: tuple[float, float],
        scan: np.ndarray,
        start: Pose2D,
        path_m: np.ndarray | None = None,
    ) -> dict[str, np.ndarray]:
        """The environment's observation of an episode's, with its :meth:`scan` entry;
        ``start`` is the episode's start pose and ``path_m`` the path followed (for the
        ``path`` entry)."""
        pose, real, reach_m = observation.pose, self._dtype(np.float64), self._reach_m
        dx, dy = goal_xy_m[0] - pose.x_m, goal_xy_m[1] - pose.y_m
        bearing = float(wrap_angle(math.atan2(dy, dx) - pose.yaw_rad))
        top_linear = VELOCITY_BOUND_FACTOR * self.top_linear_mps
        top_angular = VELOCITY_BOUND_FACTOR * self.top_angular_radps
        measured = observation.velocity
        entries = {
            "scan": scan,
            "goal": np.array([min(math.hypot(dx, dy), reach_m), bearing], dtype=real),
            "velocity": np.array(
                [
                    _clamp(measured.linear_mps, -top_linear, top_linear),
                    _clamp(measured.angular_radps, -top_angular, top_angular),
                ],
                dtype=real,
            ),
            "pose": np.array(self._pose(pose, start), dtype=real),
        }
        if self.options.path_waypoints:
            waypoints = PathWaypoints(self.options.path_waypoints, self.options.path_spacing_m)
            ahead = waypoints.ahead(path_m, (pose.x_m, pose.y_m), goal_xy_m)
            entries["path"] = np.clip(to_frame(ahead, pose), -reach_m, reach_m).astype(real)
        return entries

    def _pose(self, pose: Pose2D, start: Pose2D) -> list[float]:
        """The ``pose`` entry: on the map (clipped to it), or in the start's frame."""
        if self.options.pose == "start":
            (x_m, y_m), reach_m = to_frame(np.array([[pose.x_m, pose.y_m]]), start)[0].tolist(), self._reach_m
            yaw_rad = float(wrap_angle(pose.yaw_rad - start.yaw_rad))
            return [_clamp(x_m, -reach_m, reach_m), _clamp(y_m, -reach_m, reach_m), yaw_rad]
        yaw_rad = float(wrap_angle(pose.yaw_rad))
        if self.extent_m is None:
            return [pose.x_m, pose.y_m, yaw_rad]
        x0, y0, x1, y1 = self.extent_m
        return [_clamp(pose.x_m, x0, x1), _clamp(pose.y_m, y0, y1), yaw_rad]


def to_frame(points_m: np.ndarray, frame: Pose2D) -> np.ndarray:
    """World points (n, 2) in the frame of ``frame``: x ahead of it, y to its left."""
    cos, sin = math.cos(frame.yaw_rad), math.sin(frame.yaw_rad)
    offsets = np.asarray(points_m, dtype=np.float64) - (frame.x_m, frame.y_m)
    return offsets @ np.array([[cos, -sin], [sin, cos]])


def space_layout(
    world: World, scenario: Scenario, options: SpaceOptions | None = None, bounded: bool = True
) -> SpaceLayout:
    """The spaces of ``world`` for the settings of ``scenario`` (unbounded on the map,
    without ``bounded``, for every world of a sweep over many). Raises ScenarioError
    when the lidar is off (the observation holds its scan), or when neither the wheels
    nor the controller bound the speed."""
    if not world.settings.lidar.enabled or world.lidar is None:
        problem = "the environment observes the lidar scan; switch the lidar on"
        raise located(scenario.source, field_error(LidarParams, "enabled", problem))
    robot = world.robot
    speed_mps = robot.max_speed_mps
    if speed_mps is None:
        wanted = top_speed(scenario.episode.controller)
        if wanted is None:
            problem = (
                "the environment's action space needs a speed bound; give the wheel actuators a ctrlrange"
            )
            raise located(scenario.source, section_error(RobotSpec, problem))
        speed_mps = wanted.speed_mps
    turn_radps = 2.0 * speed_mps / robot.geometry.track_width_m
    spec = world.grid.spec
    extent_m = (
        spec.origin_x_m,
        spec.origin_y_m,
        spec.origin_x_m + spec.width_m,
        spec.origin_y_m + spec.height_m,
    )
    return SpaceLayout(
        lidar=world.settings.lidar,
        top_linear_mps=speed_mps,
        top_angular_radps=turn_radps,
        extent_m=extent_m if bounded else None,
        options=options if options is not None else SpaceOptions(),
    )
