"""The differential-drive robot bound to a compiled model (:class:`Robot`, made by
:func:`robot_nav.robot.model.bind_robot`): which bodies, geoms, joints and actuators are
the robot, its dimensions, and the one implementation of the reads and writes of its
state (pose, body velocity, wheel controls) that the episode loop, the monitors, the
guard and videos use.

The reads and writes go through views of one MjData's arrays made once
(:class:`RobotReader`); :meth:`Robot.pose`, :meth:`Robot.velocity` and
:meth:`Robot.apply` use the reader of the data they are given, kept until another data
is asked for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path

import mujoco
import numpy as np

from robot_nav.geometry import Pose2D, yaw_of
from robot_nav.geometry.velocity import VelocityCommand, wheel_speeds
from robot_nav.grid.rasterize import HeightBand
from robot_nav.robot.footprint import Footprint

FLOOR_CLEARANCE_M = 0.01
"""The height band starts this far above the robot's lowest point (the floor), so rugs
and thresholds lower than this are not obstacles."""


@dataclass(frozen=True)
class RobotGeometry:
    """The robot's dimensions, read from the compiled model's collision geoms."""

    wheel_radius_m: float
    track_width_m: float
    footprint_radius_m: float
    """Farthest collision surface point from the base's vertical axis."""
    bottom_z_m: float
    top_z_m: float
    footprint: Footprint
    """The outline on the floor in the base frame, padded (:mod:`robot_nav.robot.footprint`):
    the scenario's ``robot.footprint`` or the collision geoms' outline."""

    @property
    def height_band(self) -> HeightBand:
        """Heights at which an obstacle blocks the robot."""
        return HeightBand(self.bottom_z_m + FLOOR_CLEARANCE_M, self.top_z_m)


class WheelDrive(StrEnum):
    """How a wheel actuator turns its control into torque."""

    VELOCITY = "velocity"
    """A velocity servo: the control is the actuator's target velocity."""
    MOTOR = "motor"
    """A torque motor, driven by robot_nav as a velocity servo of gain ``motor_kv``."""


@dataclass(frozen=True, eq=False)
class Robot:
    """The robot's parts in one compiled model, its dimensions at the composed pose, and
    the reads and writes of its state. Made by :func:`~robot_nav.robot.model.bind_robot`."""

    path: Path
    base_body_id: int
    body_ids: frozenset[int]
    geom_ids: tuple[int, ...]
    """Every geom on the robot's bodies (visual ones included)."""
    collision_geom_ids: tuple[int, ...]
    """The robot's geoms that take part in collisions (non-zero contype or conaffinity)."""
    left_ctrl_index: int
    right_ctrl_index: int
    left_ctrl_per_radps: float
    """Control units per rad/s of the left wheel rolling forward: the actuator's gear,
    negative when the hinge's positive turn rolls the robot backward."""
    right_ctrl_per_radps: float
    drive: WheelDrive
    max_wheel_speed_radps: float | None
    """The fastest both wheels can be told to turn (velocity actuators' control range over
    their gear); None when the controls are unlimited (and for motors, held only by torque)."""
    qpos_address: int
    """Address of the base's free joint in ``qpos`` (position, then quaternion)."""
    dof_address: int
    """Address of the base's free joint in ``qvel`` (linear, then angular velocity)."""
    geometry: RobotGeometry
    wheel_qpos_addresses: tuple[int, int] = (-1, -1)
    """Addresses of the left and right wheel hinges in ``qpos`` (what encoders read)."""
    wheel_forward_signs: tuple[float, float] = (1.0, 1.0)
    """+1 where a wheel hinge's positive turn rolls the robot forward, -1 where backward."""
    _reader: list[RobotReader] = field(default_factory=list, init=False, repr=False, compare=False)
    """The reader of the data last asked about (none yet, or one)."""

    def __getstate__(self) -> dict[str, object]:
        """The fields without the reader (views of one process's data)."""
        return {**self.__dict__, "_reader": []}

    @property
    def max_speed_mps(self) -> float | None:
        """The fastest the robot can drive straight on its wheels' control range (None:
        no such limit)."""
        if self.max_wheel_speed_radps is None:
            return None
        return self.max_wheel_speed_radps * self.geometry.wheel_radius_m

    def reader(self, data: mujoco.MjData) -> RobotReader:
        """The reads and writes of this robot's state in ``data`` (see
        :class:`RobotReader`), made once per data: the same reader until another data
        is asked about."""
        readers = self._reader
        if readers and readers[0].data is data:
            return readers[0]
        reader = RobotReader(self, data)
        readers[:] = [reader]
        return reader

    def pose(self, data: mujoco.MjData) -> Pose2D:
        """The base's position on the floor and its heading."""
        return self.reader(data).pose()

    def position_xy(self, data: mujoco.MjData) -> tuple[float, float]:
        """The base's position on the floor (m)."""
        position = data.xpos[self.base_body_id]
        return float(position[0]), float(position[1])

    def velocity(self, data: mujoco.MjData, yaw_rad: float) -> VelocityCommand:
        """The base's forward speed along heading ``yaw_rad`` and its yaw rate."""
        return self.reader(data).velocity(yaw_rad)

    def planar_speed_mps(self, data: mujoco.MjData) -> float:
        """The base's speed over the floor, whatever its direction."""
        velocity = data.qvel[self.dof_address : self.dof_address + 2]
        return math.hypot(velocity[0], velocity[1])

    def wheel_angles_rad(self, data: mujoco.MjData) -> tuple[float, float]:
        """How far the left and right wheels have turned (rad, rolling forward positive)."""
        (left, right), (left_sign, right_sign) = self.wheel_qpos_addresses, self.wheel_forward_signs
        return left_sign * float(data.qpos[left]), right_sign * float(data.qpos[right])

    def yaw_rate_radps(self, data: mujoco.MjData) -> float:
        """The base's turn rate about the vertical."""
        return float(data.qvel[self.dof_address + 5])

    def apply(self, data: mujoco.MjData, command: VelocityCommand) -> None:
        """Set the wheel controls that drive the base at ``command`` (no slip)."""
        self.reader(data).apply(command)

    def place(self, model: mujoco.MjModel, data: mujoco.MjData, start: Pose2D) -> None:
        """Put the base's origin at ``start``'s position, heading along its yaw; the height
        and any roll or pitch are those of the robot file. Call ``mj_forward`` after."""
        address = self.qpos_address
        data.qpos[address : address + 3] = (start.x_m, start.y_m, float(model.qpos0[address + 2]))
        file_quat = model.qpos0[address + 3 : address + 7]
        half_turn = (start.yaw_rad - yaw_of(file_quat)) / 2.0
        turn = np.array([math.cos(half_turn), 0.0, 0.0, math.sin(half_turn)])
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, turn, file_quat)
        data.qpos[address + 3 : address + 7] = quat


class RobotReader:
    """The one implementation of the robot's per-tick reads and writes in one data (the
    base's pose, its body velocity, the wheel controls of a command), through views of
    the data's arrays made once. ``data`` and ``robot`` are the data it reads and the
    robot it reads it for; :meth:`Robot.reader` makes it."""

    __slots__ = ("_ctrl", "_left", "_qvel", "_right", "_xpos", "_xquat", "data", "robot")

    def __init__(self, robot: Robot, data: mujoco.MjData) -> None:
        self.data = data
        self.robot = robot
        base = robot.base_body_id
        self._xpos = data.xpos[base]
        self._xquat = data.xquat[base]
        self._qvel = data.qvel[robot.dof_address : robot.dof_address + 6]
        self._ctrl = data.ctrl
        self._left = (robot.left_ctrl_index, robot.left_ctrl_per_radps)
        self._right = (robot.right_ctrl_index, robot.right_ctrl_per_radps)

    def pose(self) -> Pose2D:
        """The base's position on the floor and its heading now."""
        x_m, y_m, _ = self._xpos.tolist()
        return Pose2D(x_m, y_m, yaw_of(self._xquat))

    def velocity(self, yaw_rad: float) -> VelocityCommand:
        """The base's forward speed along heading ``yaw_rad`` and its yaw rate now."""
        vx, vy, _, _, _, yaw_rate = self._qvel.tolist()
        return VelocityCommand(math.cos(yaw_rad) * vx + math.sin(yaw_rad) * vy, yaw_rate)

    def apply(self, command: VelocityCommand) -> None:
        """Set the wheel controls that drive the base at ``command`` (no slip)."""
        geometry = self.robot.geometry
        left, right = wheel_speeds(command, geometry.wheel_radius_m, geometry.track_width_m)
        (left_index, left_per_radps), (right_index, right_per_radps) = self._left, self._right
        self._ctrl[left_index] = left * left_per_radps
        self._ctrl[right_index] = right * right_per_radps
