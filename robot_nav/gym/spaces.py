"""The environment's spaces and how an episode's observation fills them.

Observation (a ``Dict``):

* ``scan`` (float32, one entry per lidar ray, first to last as the scanner sweeps
  counter-clockwise): the range in metres; a ray with no return within ``range_max``
  reads ``range_max``, a ray with no valid reading (closer than ``range_min``, or on the
  robot or the floor) reads 0. All zeros before the first scan.
* ``goal`` (float64): the goal in the robot's frame, distance (m) and bearing (rad,
  counter-clockwise from the heading, in [-pi, pi]).
* ``velocity`` (float64): the measured body velocity, linear (m/s) and angular (rad/s),
  clipped to twice the action bounds (a bump can jolt the base beyond what its wheels
  give).
* ``pose`` (float64): x, y (m) clipped to the map and yaw (rad) in [-pi, pi].

Action: ``Box`` (float64) of the linear (m/s) and angular (rad/s) command, bounded by
what the robot's wheels can give on their control range (straight at top speed, or
turning on the spot with both wheels at it): an action outside the box is clipped to
it, and each wheel's speed is then held to its actuator's control range by MuJoCo, as
for any command. A robot whose wheel actuators have no control range takes the
reference controller's top speed instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from robot_nav.config.reader import located
from robot_nav.control.base import VelocityCommand
from robot_nav.control.registry import top_speed
from robot_nav.errors import ScenarioError, field_error
from robot_nav.geometry import wrap_angle
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import LidarParams, LidarScan
from robot_nav.settings import Scenario
from robot_nav.sim.episode import Observation
from robot_nav.sim.world import World

VELOCITY_BOUND_FACTOR = 2.0
"""The observed velocity's bounds over the action's."""


def _clamp(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


@dataclass(frozen=True, eq=False)
class SpaceLayout:
    """The bounds of one world's spaces, and the conversions between an episode's
    observation and the environment's arrays."""

    lidar: LidarParams
    top_linear_mps: float
    top_angular_radps: float
    extent_m: tuple[float, float, float, float]
    """The map's (x0, y0, x1, y1)."""

    @property
    def action_space(self) -> spaces.Box:
        """(linear m/s, angular rad/s)."""
        high = np.array([self.top_linear_mps, self.top_angular_radps])
        return spaces.Box(-high, high, dtype=np.float64)

    @property
    def observation_space(self) -> spaces.Dict:
        """The ``Dict`` of the module docstring."""
        x0, y0, x1, y1 = self.extent_m
        diagonal_m = math.hypot(x1 - x0, y1 - y0)
        velocity = VELOCITY_BOUND_FACTOR * np.array([self.top_linear_mps, self.top_angular_radps])
        return spaces.Dict(
            {
                "scan": spaces.Box(0.0, self.lidar.range_max_m, (self.lidar.rays,), dtype=np.float32),
                "goal": spaces.Box(
                    np.array([0.0, -math.pi]), np.array([diagonal_m, math.pi]), dtype=np.float64
                ),
                "velocity": spaces.Box(-velocity, velocity, dtype=np.float64),
                "pose": spaces.Box(
                    np.array([x0, y0, -math.pi]), np.array([x1, y1, math.pi]), dtype=np.float64
                ),
            }
        )

    def command(self, action: np.ndarray) -> VelocityCommand:
        """The command of an action, clipped to the action box."""
        linear, angular = np.asarray(action, dtype=np.float64).reshape(2).tolist()
        top_linear, top_angular = self.top_linear_mps, self.top_angular_radps
        return VelocityCommand(
            _clamp(linear, -top_linear, top_linear), _clamp(angular, -top_angular, top_angular)
        )

    def scan(self, scan: LidarScan | None) -> np.ndarray:
        """The ``scan`` entry of a scan (zeros for None)."""
        if scan is None:
            return np.zeros(self.lidar.rays, dtype=np.float32)
        ranges = np.minimum(scan.ranges_m, self.lidar.range_max_m)
        return np.nan_to_num(ranges, nan=0.0, copy=False).astype(np.float32)

    def observe(
        self, observation: Observation, goal_xy_m: tuple[float, float], scan: np.ndarray
    ) -> dict[str, np.ndarray]:
        """The environment's observation of an episode's, with its :meth:`scan` entry."""
        pose = observation.pose
        dx, dy = goal_xy_m[0] - pose.x_m, goal_xy_m[1] - pose.y_m
        bearing = float(wrap_angle(math.atan2(dy, dx) - pose.yaw_rad))
        x0, y0, x1, y1 = self.extent_m
        top_linear = VELOCITY_BOUND_FACTOR * self.top_linear_mps
        top_angular = VELOCITY_BOUND_FACTOR * self.top_angular_radps
        measured = observation.velocity
        return {
            "scan": scan,
            "goal": np.array([min(math.hypot(dx, dy), math.hypot(x1 - x0, y1 - y0)), bearing]),
            "velocity": np.array(
                [
                    _clamp(measured.linear_mps, -top_linear, top_linear),
                    _clamp(measured.angular_radps, -top_angular, top_angular),
                ]
            ),
            "pose": np.array(
                [_clamp(pose.x_m, x0, x1), _clamp(pose.y_m, y0, y1), float(wrap_angle(pose.yaw_rad))]
            ),
        }


def space_layout(world: World, scenario: Scenario) -> SpaceLayout:
    """The spaces of ``world`` for the settings of ``scenario``. Raises ScenarioError when
    the lidar is off (the observation holds its scan), or when neither the wheels nor
    the controller bound the speed."""
    if not world.settings.lidar.enabled or world.lidar is None:
        problem = "the environment observes the lidar scan; switch the lidar on"
        raise located(scenario.source, field_error(LidarParams, "enabled", problem))
    robot = world.robot
    speed_mps = robot.max_speed_mps
    if speed_mps is None:
        wanted = top_speed(scenario.episode.controller)
        if wanted is None:
            raise ScenarioError(
                f"{scenario.source}: key '{RobotSpec.SECTION}': the environment's action space needs a "
                "speed bound; give the wheel actuators a ctrlrange"
            )
        speed_mps = wanted.speed_mps
    turn_radps = 2.0 * speed_mps / robot.geometry.track_width_m
    spec = world.grid.spec
    return SpaceLayout(
        lidar=world.settings.lidar,
        top_linear_mps=speed_mps,
        top_angular_radps=turn_radps,
        extent_m=(
            spec.origin_x_m,
            spec.origin_y_m,
            spec.origin_x_m + spec.width_m,
            spec.origin_y_m + spec.height_m,
        ),
    )
