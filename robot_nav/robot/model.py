"""The differential-drive robot in a compiled MuJoCo model: the one object that knows which
bodies, geoms, joints and actuators are the robot, its dimensions, its pose and velocity,
and how a velocity command becomes wheel controls.

Everything else (the episode loop, the monitors, the proximity guard, the lidar, videos)
asks a :class:`Robot` instead of indexing ``xpos``, ``qvel`` or ``ctrl`` itself.

Wheel actuators may be velocity servos (``<velocity>``, or ``<general>`` set up as one)
or motors (``<motor>``: torque). A motor is driven as a wheel-speed servo inside the
physics: :func:`bind_robot` gives it the gain ``RobotSpec.motor_kv`` and turns its
control range (a torque range) into a force limit, so that a motor and a velocity
actuator of the same gain and torque limit behave the same.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

import mujoco
import numpy as np

from robot_nav.control.base import VelocityCommand, wheel_speeds
from robot_nav.errors import SceneError
from robot_nav.geometry import Pose2D, yaw_of
from robot_nav.grid.rasterize import HeightBand, geom_shape
from robot_nav.grid.shapes import ShapeType, surface_points
from robot_nav.robot.spec import RobotSpec

FLOOR_CLEARANCE_M = 0.01
"""The height band starts this far above the robot's lowest point (the floor), so rugs
and thresholds lower than this are not obstacles."""

_WHEEL_SHAPES = (ShapeType.CYLINDER, ShapeType.SPHERE, ShapeType.ELLIPSOID)


@dataclass(frozen=True)
class RobotGeometry:
    """The robot's dimensions, read from the compiled model's collision geoms."""

    wheel_radius_m: float
    track_width_m: float
    footprint_radius_m: float
    """Farthest collision surface point from the base's vertical axis."""
    bottom_z_m: float
    top_z_m: float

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
    the reads and writes of its state. Made by :func:`bind_robot`."""

    spec: RobotSpec
    path: Path
    base_body_id: int
    body_ids: frozenset[int]
    geom_ids: tuple[int, ...]
    """Every geom on the robot's bodies (visual ones included)."""
    collision_geom_ids: tuple[int, ...]
    """The robot's geoms that take part in collisions (non-zero contype or conaffinity)."""
    left_joint_id: int
    right_joint_id: int
    left_ctrl_index: int
    right_ctrl_index: int
    left_gear: float
    right_gear: float
    drive: WheelDrive
    qpos_address: int
    """Address of the base's free joint in ``qpos`` (position, then quaternion)."""
    dof_address: int
    """Address of the base's free joint in ``qvel`` (linear, then angular velocity)."""
    geometry: RobotGeometry

    def pose(self, data: mujoco.MjData) -> Pose2D:
        """The base's position on the floor and its heading."""
        base = self.base_body_id
        return Pose2D(float(data.xpos[base, 0]), float(data.xpos[base, 1]), yaw_of(data.xquat[base]))

    def position_xy(self, data: mujoco.MjData) -> tuple[float, float]:
        """The base's position on the floor (m)."""
        position = data.xpos[self.base_body_id]
        return float(position[0]), float(position[1])

    def velocity(self, data: mujoco.MjData, yaw_rad: float) -> VelocityCommand:
        """The base's forward speed along heading ``yaw_rad`` and its yaw rate."""
        velocity = data.qvel[self.dof_address : self.dof_address + 6]
        forward = math.cos(yaw_rad) * velocity[0] + math.sin(yaw_rad) * velocity[1]
        return VelocityCommand(float(forward), float(velocity[5]))

    def planar_speed_mps(self, data: mujoco.MjData) -> float:
        """The base's speed over the floor, whatever its direction."""
        velocity = data.qvel[self.dof_address : self.dof_address + 2]
        return math.hypot(velocity[0], velocity[1])

    def yaw_rate_radps(self, data: mujoco.MjData) -> float:
        """The base's turn rate about the vertical."""
        return float(data.qvel[self.dof_address + 5])

    def apply(self, data: mujoco.MjData, command: VelocityCommand) -> None:
        """Set the wheel controls that drive the base at ``command`` (no slip)."""
        geometry = self.geometry
        left, right = wheel_speeds(command, geometry.wheel_radius_m, geometry.track_width_m)
        data.ctrl[self.left_ctrl_index] = left * self.left_gear
        data.ctrl[self.right_ctrl_index] = right * self.right_gear

    def place(self, model: mujoco.MjModel, data: mujoco.MjData, start: Pose2D) -> None:
        """Put the base at ``start``: its pose in the robot file turned by the start yaw and
        moved to the start position (the height is kept). Call ``mj_forward`` after."""
        address = self.qpos_address
        x0_m, y0_m, z0_m = (float(v) for v in model.qpos0[address : address + 3])
        cos_yaw, sin_yaw = math.cos(start.yaw_rad), math.sin(start.yaw_rad)
        data.qpos[address : address + 3] = (
            start.x_m + cos_yaw * x0_m - sin_yaw * y0_m,
            start.y_m + sin_yaw * x0_m + cos_yaw * y0_m,
            z0_m,
        )
        half_yaw = start.yaw_rad / 2.0
        turn = np.array([math.cos(half_yaw), 0.0, 0.0, math.sin(half_yaw)])
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, turn, model.qpos0[address + 3 : address + 7])
        data.qpos[address + 3 : address + 7] = quat


class _Binder:
    """Looks up the spec's names in a compiled model; every failure names its key."""

    def __init__(self, model: mujoco.MjModel, spec: RobotSpec, path: Path, prefix: str) -> None:
        self.model, self.spec, self.path, self.prefix = model, spec, path, prefix

    def fail(self, key: str, problem: str) -> SceneError:
        return SceneError(f"{self.path}: key 'robot.{key}': {problem}")

    def named(self, kind: mujoco.mjtObj, key: str) -> int:
        name = getattr(self.spec, key)
        index = mujoco.mj_name2id(self.model, kind, self.prefix + name)
        if index >= 0:
            return index
        noun = kind.name[6:].lower()
        count = {"body": self.model.nbody, "joint": self.model.njnt, "actuator": self.model.nu}[noun]
        known = [
            full[len(self.prefix) :]
            for full in (mujoco.mj_id2name(self.model, kind, i) or "" for i in range(count))
            if full.startswith(self.prefix) and len(full) > len(self.prefix)
        ]
        listing = ", ".join(known) if known else "none with a name"
        raise self.fail(key, f"the robot has no {noun} named {name!r} (its {noun} names: {listing})")

    def base(self) -> tuple[int, int]:
        """The base body and its free joint."""
        body = self.named(mujoco.mjtObj.mjOBJ_BODY, "base")
        joint = int(self.model.body_jntadr[body])
        if joint < 0 or int(self.model.jnt_type[joint]) != mujoco.mjtJoint.mjJNT_FREE:
            raise self.fail(
                "base",
                f"body {self.spec.base!r} needs a free joint (<freejoint/>): "
                "a world puts the robot at each start through it",
            )
        return body, joint

    def wheel(self, key: str, body_ids: frozenset[int]) -> int:
        joint = self.named(mujoco.mjtObj.mjOBJ_JOINT, key)
        if int(self.model.jnt_type[joint]) != mujoco.mjtJoint.mjJNT_HINGE:
            raise self.fail(
                key, f"joint {getattr(self.spec, key)!r} is not a hinge; a wheel turns on a hinge"
            )
        if int(self.model.jnt_bodyid[joint]) not in body_ids:
            raise self.fail(key, f"joint {getattr(self.spec, key)!r} is not on a body under the robot's base")
        return joint

    def actuator(self, key: str, joint: int, wheel_key: str) -> tuple[int, WheelDrive]:
        model = self.model
        actuator = self.named(mujoco.mjtObj.mjOBJ_ACTUATOR, key)
        name = getattr(self.spec, key)
        if (
            int(model.actuator_trntype[actuator]) != mujoco.mjtTrn.mjTRN_JOINT
            or int(model.actuator_trnid[actuator, 0]) != joint
        ):
            raise self.fail(key, f"actuator {name!r} does not drive the joint of robot.{wheel_key}")
        drive = _drive_of(model, actuator)
        if drive is None:
            raise self.fail(
                key,
                f"actuator {name!r} is neither a velocity nor a motor actuator; "
                "drive each wheel with a <velocity> or <motor> actuator",
            )
        if drive is WheelDrive.MOTOR and self.spec.motor_kv is None:
            raise self.fail(
                "motor_kv",
                f"actuator {name!r} is a motor (torque): give robot.motor_kv, the wheel-speed "
                "servo gain in N m s/rad, or drive the wheel with a <velocity> actuator",
            )
        return actuator, drive


def _drive_of(model: mujoco.MjModel, actuator: int) -> WheelDrive | None:
    """Velocity servo, motor, or neither (dynamics, a position term, another gain)."""
    if int(model.actuator_dyntype[actuator]) != mujoco.mjtDyn.mjDYN_NONE:
        return None
    if int(model.actuator_gaintype[actuator]) != mujoco.mjtGain.mjGAIN_FIXED:
        return None
    gain = float(model.actuator_gainprm[actuator, 0])
    bias_type = int(model.actuator_biastype[actuator])
    bias = model.actuator_biasprm[actuator, :3]
    if bias_type == mujoco.mjtBias.mjBIAS_NONE and gain != 0.0:
        return WheelDrive.MOTOR
    servo = bias_type == mujoco.mjtBias.mjBIAS_AFFINE and bias[0] == 0.0 and bias[1] == 0.0
    if servo and gain > 0.0 and math.isclose(float(bias[2]), -gain):
        return WheelDrive.VELOCITY
    return None


def _as_velocity_servo(model: mujoco.MjModel, actuator: int, kv: float) -> None:
    """Make a motor a velocity servo of gain ``kv`` whose force is limited to the torque
    the motor's control range allowed."""
    gain = float(model.actuator_gainprm[actuator, 0])
    if model.actuator_ctrllimited[actuator]:
        low, high = sorted(gain * model.actuator_ctrlrange[actuator])
        if model.actuator_forcelimited[actuator]:
            low = max(low, float(model.actuator_forcerange[actuator, 0]))
            high = min(high, float(model.actuator_forcerange[actuator, 1]))
        model.actuator_forcerange[actuator] = (low, high)
        model.actuator_forcelimited[actuator] = True
    model.actuator_ctrllimited[actuator] = False
    model.actuator_gainprm[actuator, 0] = kv
    model.actuator_biastype[actuator] = mujoco.mjtBias.mjBIAS_AFFINE
    model.actuator_biasprm[actuator, :3] = (0.0, 0.0, -kv)


def bind_robot(model: mujoco.MjModel, spec: RobotSpec, path: Path, prefix: str) -> Robot:
    """Find the robot named by ``spec`` (every name carries ``prefix`` in ``model``) and
    measure it at the model's initial state. Motor wheel actuators become velocity
    servos in ``model`` (see the module docstring).

    Raises SceneError naming the ``robot.`` key for a missing name, a base without a free
    joint, a wheel that is not a hinge under the base, an actuator that does not drive its
    wheel or is neither a velocity nor a motor actuator, a motor without ``motor_kv``,
    wheels of different radii, or a wheel body without a round collision geom.
    """
    binder = _Binder(model, spec, path, prefix)
    base, free_joint = binder.base()
    bodies = frozenset(b for b in range(model.nbody) if int(model.body_rootid[b]) == base)
    geoms = tuple(g for g in range(model.ngeom) if int(model.geom_bodyid[g]) in bodies)
    colliding = tuple(g for g in geoms if model.geom_contype[g] or model.geom_conaffinity[g])
    if not colliding:
        raise SceneError(f"{path}: the robot has no collision geom (all have contype and conaffinity 0)")
    joints = {key: binder.wheel(key, bodies) for key in ("left_wheel", "right_wheel")}
    actuators = {
        side: binder.actuator(f"{side}_actuator", joints[f"{side}_wheel"], f"{side}_wheel")
        for side in ("left", "right")
    }
    drives = {drive for _, drive in actuators.values()}
    if len(drives) > 1:
        raise binder.fail(
            "right_actuator", "the two wheels must be driven the same way (both velocity or motor)"
        )
    drive = drives.pop()
    for actuator, _ in actuators.values():
        if drive is WheelDrive.MOTOR:
            assert spec.motor_kv is not None
            _as_velocity_servo(model, actuator, spec.motor_kv)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    geometry = _measure(model, data, binder, colliding, joints, base)
    forward = {side: _forward_sign(model, data, binder, joints, base, side) for side in ("left", "right")}
    (left, _), (right, _) = actuators["left"], actuators["right"]
    return Robot(
        spec=spec,
        path=path,
        base_body_id=base,
        body_ids=bodies,
        geom_ids=geoms,
        collision_geom_ids=colliding,
        left_joint_id=joints["left_wheel"],
        right_joint_id=joints["right_wheel"],
        left_ctrl_index=int(model.actuator_ctrladr[left]),
        right_ctrl_index=int(model.actuator_ctrladr[right]),
        left_gear=forward["left"] * float(model.actuator_gear[left, 0]),
        right_gear=forward["right"] * float(model.actuator_gear[right, 0]),
        drive=drive,
        qpos_address=int(model.jnt_qposadr[free_joint]),
        dof_address=int(model.jnt_dofadr[free_joint]),
        geometry=geometry,
    )


def _forward_sign(
    model: mujoco.MjModel, data: mujoco.MjData, binder: _Binder, joints: dict[str, int], base: int, side: str
) -> float:
    """+1 when turning the wheel's hinge positively rolls the robot forward (+x of the
    base), -1 when it rolls it backward. Raises SceneError for a wheel whose axle is not
    across the robot or that sits on the other side."""
    base_frame = data.xmat[base].reshape(3, 3)
    across = base_frame[:, 1]  # the base's +y: its left
    joint = joints[f"{side}_wheel"]
    alignment = float(np.dot(data.xaxis[joint], across))
    if abs(alignment) < 0.9:
        raise binder.fail(f"{side}_wheel", "the wheel's hinge axis must point across the robot (along its y)")
    offset = float(np.dot(data.xanchor[joint] - data.xpos[base], across))
    if (offset <= 0.0) == (side == "left"):
        other = "right" if side == "left" else "left"
        raise binder.fail(f"{side}_wheel", f"this wheel is on the robot's {other} (+x is forward, +y left)")
    return 1.0 if alignment > 0 else -1.0


def _wheel_radius(model: mujoco.MjModel, binder: _Binder, key: str, joint: int, colliding: set[int]) -> float:
    body = int(model.jnt_bodyid[joint])
    radii = [
        float(model.geom_size[g][0])
        for g in colliding
        if int(model.geom_bodyid[g]) == body and int(model.geom_type[g]) in _WHEEL_SHAPES
    ]
    if not radii:
        raise binder.fail(
            key, f"the body of joint {getattr(binder.spec, key)!r} has no cylinder or sphere collision geom"
        )
    return max(radii)


def _measure(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    binder: _Binder,
    colliding: tuple[int, ...],
    joints: dict[str, int],
    base: int,
) -> RobotGeometry:
    """Wheel radius (the wheel bodies' round collision geoms), track width (distance
    between the wheel joints' anchors), footprint radius and height span (the collision
    geoms' surfaces)."""
    colliding_set = set(colliding)
    left_radius = _wheel_radius(model, binder, "left_wheel", joints["left_wheel"], colliding_set)
    right_radius = _wheel_radius(model, binder, "right_wheel", joints["right_wheel"], colliding_set)
    if abs(left_radius - right_radius) > 1e-9:
        raise binder.fail(
            "right_wheel", f"the wheels differ in radius ({left_radius:g} m and {right_radius:g} m)"
        )
    track = float(np.linalg.norm(data.xanchor[joints["left_wheel"]] - data.xanchor[joints["right_wheel"]]))
    if track <= 0.0:
        raise binder.fail(
            "right_wheel", "the two wheel joints sit at the same point; a track needs two sides"
        )
    points = np.concatenate([surface_points(geom_shape(model, data, g)) for g in colliding])
    centre = data.xpos[base]
    footprint = float(np.hypot(points[:, 0] - centre[0], points[:, 1] - centre[1]).max())
    return RobotGeometry(left_radius, track, footprint, float(points[:, 2].min()), float(points[:, 2].max()))
