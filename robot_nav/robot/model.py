"""Binding the differential-drive robot in a compiled MuJoCo model: :func:`bind_robot`
finds the bodies, geoms, joints and actuators a robot spec names, checks the wheels'
layout and measures the robot, giving a :class:`~robot_nav.robot.parts.Robot`: the one
object that knows which parts are the robot, its dimensions, its pose and velocity, and
how a velocity command becomes wheel controls (:mod:`robot_nav.robot.parts`, whose names
are importable from here too).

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
from collections.abc import Mapping, Sequence
from pathlib import Path

import mujoco
import numpy as np

from robot_nav.config.reader import located
from robot_nav.errors import Mention, ParameterError, SceneError, field_error, fields_error, mention
from robot_nav.geometry import yaw_of
from robot_nav.grid.rasterize import geom_shape
from robot_nav.grid.shapes import ShapeType, surface_points
from robot_nav.robot.footprint import FootprintError, robot_footprint
from robot_nav.robot.parts import FLOOR_CLEARANCE_M, Robot, RobotGeometry, RobotReader, WheelDrive
from robot_nav.robot.spec import RobotSpec

__all__ = [
    "AXIS_ALIGNMENT_MIN",
    "AXLE_TOLERANCE_M",
    "FLOOR_CLEARANCE_M",
    "PART_KINDS",
    "WHEEL_RADIUS_TOLERANCE_M",
    "Robot",
    "RobotGeometry",
    "RobotReader",
    "WheelDrive",
    "bind_robot",
    "check_part_names",
    "missing_part",
]

AXLE_TOLERANCE_M = 0.005
"""How far the wheels' axle (the line through the tyres' centres) may pass from the
base's origin (the point whose pose the robot reports and about which a differential
drive turns), along and across the robot; and how far a tyre's centre may lie off its
hinge's line."""
AXIS_ALIGNMENT_MIN = math.cos(math.radians(1.0))
"""Least cosine (1 degree) between the base's +z and the vertical, between a wheel's
hinge axis and the base's +y (either way), and between a cylinder wheel's own axis and
its hinge: a hinge turned further would make the robot crab sideways."""
WHEEL_RADIUS_TOLERANCE_M = 1e-6
"""Two wheel radii closer than this are the same radius."""


PART_KINDS: dict[str, str] = {
    "base": "body",
    "left_wheel": "joint",
    "right_wheel": "joint",
    "left_actuator": "actuator",
    "right_actuator": "actuator",
}
"""The kind of part each name key under ``robot`` names (RobotSpec.NAME_KEYS)."""


def _listing(noun: str, known: Sequence[str]) -> str:
    return ", ".join(known) if known else "none (no " + noun + " has a name)"


def _missing(key: str, name: str, noun: str, known: Sequence[str]) -> ParameterError:
    """The field error of a robot file without the part RobotSpec's ``key`` names."""
    return field_error(
        RobotSpec,
        key,
        f"this robot file has no {noun} named {name!r}; "
        f"set {mention(RobotSpec, key)} in the scenario to one of: {_listing(noun, known)}",
        mentions=((RobotSpec, key),),
    )


def missing_part(path: Path, key: str, name: str, noun: str, known: Sequence[str]) -> SceneError:
    """The error for a robot file without the part a ``robot.`` key names, listing the
    names the file has for that kind of part (the file and key written by the
    configuration layer, :func:`robot_nav.config.located`)."""
    return located(path, _missing(key, name, noun, known), kind=SceneError)


def check_part_names(path: Path, spec: RobotSpec, known: Mapping[str, Sequence[str]]) -> None:
    """Check every name ``spec`` gives (base, wheels, actuators) against ``known``, the
    robot file's names of each kind of part (``body``, ``joint``, ``actuator``). Raises
    one SceneError naming every ``robot.`` key whose name the file lacks, each with the
    names it could be (:func:`missing_part`'s line when only one is wrong)."""
    missing = [key for key in RobotSpec.NAME_KEYS if getattr(spec, key) not in known[PART_KINDS[key]]]
    if len(missing) == 1:
        key = missing[0]
        raise missing_part(path, key, getattr(spec, key), PART_KINDS[key], known[PART_KINDS[key]])
    if missing:
        parts = tuple(
            field_error(
                RobotSpec,
                key,
                f"no {PART_KINDS[key]} named {getattr(spec, key)!r} "
                f"(set it to one of: {_listing(PART_KINDS[key], known[PART_KINDS[key]])})",
            )
            for key in missing
        )
        problem = f"{len(missing)} names under {mention(RobotSpec)} are not in this robot file"
        raise located(path, fields_error(RobotSpec, problem, parts, ((RobotSpec, None),)), kind=SceneError)


class _Binder:
    """Looks up the spec's names in a compiled model; every failure is one SceneError
    naming the robot file and the ``robot.`` key."""

    def __init__(self, model: mujoco.MjModel, spec: RobotSpec, path: Path, prefix: str) -> None:
        self.model, self.spec, self.path, self.prefix = model, spec, path, prefix

    def fail(self, key: str, problem: str, mentions: tuple[Mention, ...] = ()) -> SceneError:
        """A SceneError about the part RobotSpec's ``key`` names (``mentions``: the other
        fields ``problem`` names, see :class:`~robot_nav.errors.ParameterError`)."""
        return located(self.path, field_error(RobotSpec, key, problem, mentions=mentions), kind=SceneError)

    def known_names(self) -> dict[str, list[str]]:
        """The robot's names (without the prefix) of each kind of part, by noun (``body``,
        ``joint``, ``actuator``)."""
        model = self.model
        known: dict[str, list[str]] = {}
        for noun, kind, count in (
            ("body", mujoco.mjtObj.mjOBJ_BODY, model.nbody),
            ("joint", mujoco.mjtObj.mjOBJ_JOINT, model.njnt),
            ("actuator", mujoco.mjtObj.mjOBJ_ACTUATOR, model.nu),
        ):
            names = (mujoco.mj_id2name(model, kind, i) or "" for i in range(count))
            ours = (full for full in names if full.startswith(self.prefix) and full != self.prefix)
            known[noun] = [full[len(self.prefix) :] for full in ours]
        return known

    def named(self, kind: mujoco.mjtObj, key: str) -> int:
        """The id of the part of ``kind`` that ``robot.<key>`` names. Raises SceneError
        listing the robot's names for that kind when it has none of that name."""
        name = getattr(self.spec, key)
        index = mujoco.mj_name2id(self.model, kind, self.prefix + name)
        if index >= 0:
            return index
        noun = PART_KINDS[key]
        raise missing_part(self.path, key, name, noun, self.known_names()[noun])

    def base(self) -> tuple[int, int]:
        """The base body and its free joint. Raises SceneError for a base without one."""
        body = self.named(mujoco.mjtObj.mjOBJ_BODY, "base")
        joint = int(self.model.body_jntadr[body])
        if joint < 0 or int(self.model.jnt_type[joint]) != mujoco.mjtJoint.mjJNT_FREE:
            raise self.fail(
                "base",
                f"body {self.spec.base!r} needs a free joint (<freejoint/>): "
                "a world puts the robot at each start through it",
            )
        return body, joint

    def wheel(self, key: str) -> int:
        """The hinge ``robot.<key>`` names (the robot's names are those of the base's
        subtree, the only part of the file attached). Raises SceneError for another
        joint type."""
        joint = self.named(mujoco.mjtObj.mjOBJ_JOINT, key)
        if int(self.model.jnt_type[joint]) != mujoco.mjtJoint.mjJNT_HINGE:
            raise self.fail(
                key, f"joint {getattr(self.spec, key)!r} is not a hinge; a wheel turns on a hinge"
            )
        return joint

    def actuator(self, key: str, joint: int, wheel_key: str) -> tuple[int, WheelDrive]:
        """The actuator ``robot.<key>`` names and how it drives. Raises SceneError for one
        that does not drive the wheel's joint or is neither a velocity nor a motor
        actuator."""
        model = self.model
        actuator = self.named(mujoco.mjtObj.mjOBJ_ACTUATOR, key)
        name = getattr(self.spec, key)
        if (
            int(model.actuator_trntype[actuator]) != mujoco.mjtTrn.mjTRN_JOINT
            or int(model.actuator_trnid[actuator, 0]) != joint
        ):
            raise self.fail(
                key,
                f"actuator {name!r} does not drive the joint of {mention(RobotSpec, wheel_key)}",
                ((RobotSpec, wheel_key),),
            )
        drive = _drive_of(model, actuator)
        if drive is None:
            raise self.fail(
                key,
                f"actuator {name!r} is neither a velocity nor a motor actuator; "
                "drive each wheel with a <velocity> or <motor> actuator",
            )
        return actuator, drive

    def check_motor_gain(self, drive: WheelDrive) -> None:
        """Raises SceneError when ``motor_kv`` is missing for motors or given for
        velocity actuators (where it would do nothing)."""
        if drive is WheelDrive.MOTOR and self.spec.motor_kv is None:
            raise self.fail(
                "motor_kv",
                f"the wheels have motor (torque) actuators: give {mention(RobotSpec, 'motor_kv')}, the "
                "wheel-speed servo gain in N m s/rad, or drive them with <velocity> actuators",
                ((RobotSpec, "motor_kv"),),
            )
        if drive is WheelDrive.VELOCITY and self.spec.motor_kv is not None:
            raise self.fail(
                "motor_kv",
                "the wheels have velocity actuators, whose own kv applies; motor_kv is for "
                "motor actuators only: remove it",
            )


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
    """Make a motor a velocity servo of gain ``kv`` at its joint (N m s/rad: ``kv / gear**2``
    at the actuator, whose control is ``gear`` times the joint's target speed), whose force
    is limited to the torque the motor's control range allowed."""
    gain = float(model.actuator_gainprm[actuator, 0])
    actuator_kv = kv / float(model.actuator_gear[actuator, 0]) ** 2
    if model.actuator_ctrllimited[actuator]:
        low, high = sorted(gain * model.actuator_ctrlrange[actuator])
        if model.actuator_forcelimited[actuator]:
            low = max(low, float(model.actuator_forcerange[actuator, 0]))
            high = min(high, float(model.actuator_forcerange[actuator, 1]))
        model.actuator_forcerange[actuator] = (low, high)
        model.actuator_forcelimited[actuator] = True
    model.actuator_ctrllimited[actuator] = False
    model.actuator_gainprm[actuator, 0] = actuator_kv
    model.actuator_biastype[actuator] = mujoco.mjtBias.mjBIAS_AFFINE
    model.actuator_biasprm[actuator, :3] = (0.0, 0.0, -actuator_kv)


def bind_robot(model: mujoco.MjModel, spec: RobotSpec, path: Path, prefix: str) -> Robot:
    """Find the robot named by ``spec`` (every name carries ``prefix`` in ``model``) and
    measure it at the model's initial state. Motor wheel actuators become velocity
    servos in ``model`` (see the module docstring).

    Raises SceneError naming the ``robot.`` key for a missing name (every missing name at
    once, :func:`check_part_names`), a base without a free joint, a wheel that is not a
    hinge with its axis across the robot, on its side, with the axle under the base's
    origin, an actuator that does not drive its
    wheel or is neither a velocity nor a motor actuator, wheels driven differently, a
    ``motor_kv`` missing for motors or given for velocity actuators, wheels of different
    radii, a wheel body without a round collision geom turning with it, or a robot with
    no collision geom.
    """
    binder = _Binder(model, spec, path, prefix)
    check_part_names(path, spec, binder.known_names())
    base, free_joint = binder.base()
    bodies = np.flatnonzero(model.body_rootid == base)
    on_robot = np.flatnonzero(np.isin(model.geom_bodyid, bodies))
    colliding = on_robot[(model.geom_contype[on_robot] != 0) | (model.geom_conaffinity[on_robot] != 0)]
    if not len(colliding):
        raise SceneError(f"{path}: the robot has no collision geom (all have contype and conaffinity 0)")
    joints = {side: binder.wheel(f"{side}_wheel") for side in ("left", "right")}
    actuators = {
        side: binder.actuator(f"{side}_actuator", joints[side], f"{side}_wheel") for side in ("left", "right")
    }
    drives = {drive for _, drive in actuators.values()}
    if len(drives) > 1:
        raise binder.fail(
            "right_actuator", "the two wheels must be driven the same way (both velocity or motor)"
        )
    drive = drives.pop()
    binder.check_motor_gain(drive)
    if drive is WheelDrive.MOTOR:
        assert spec.motor_kv is not None
        for actuator, _ in actuators.values():
            _as_velocity_servo(model, actuator, spec.motor_kv)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    wheels = _Wheels(model, data, binder, base, joints, colliding)
    (left, _), (right, _) = actuators["left"], actuators["right"]
    return Robot(
        path=path,
        base_body_id=base,
        body_ids=frozenset(bodies.tolist()),
        geom_ids=tuple(on_robot.tolist()),
        collision_geom_ids=tuple(colliding.tolist()),
        left_ctrl_index=int(model.actuator_ctrladr[left]),
        right_ctrl_index=int(model.actuator_ctrladr[right]),
        left_ctrl_per_radps=wheels.forward_sign["left"] * float(model.actuator_gear[left, 0]),
        right_ctrl_per_radps=wheels.forward_sign["right"] * float(model.actuator_gear[right, 0]),
        drive=drive,
        max_wheel_speed_radps=_max_wheel_speed(model, [left, right]),
        qpos_address=int(model.jnt_qposadr[free_joint]),
        dof_address=int(model.jnt_dofadr[free_joint]),
        geometry=_measure(model, data, base, colliding, wheels.radius_m, wheels.track_m, spec),
        wheel_qpos_addresses=tuple(int(model.jnt_qposadr[joints[side]]) for side in ("left", "right")),
        wheel_forward_signs=(wheels.forward_sign["left"], wheels.forward_sign["right"]),
    )


def _max_wheel_speed(model: mujoco.MjModel, actuators: list[int]) -> float | None:
    """The wheel speed (rad/s, either way) every one of ``actuators`` can be told: its
    control range over its gear; None when no control is limited."""
    limits = [
        min(abs(float(low)), abs(float(high))) / abs(float(model.actuator_gear[a, 0]))
        for a in actuators
        if model.actuator_ctrllimited[a]
        for low, high in [model.actuator_ctrlrange[a]]
    ]
    return min(limits) if limits else None


class _Wheels:
    """The two wheels in the base's frame at the model's initial state: their tyres (the
    round collision geoms that roll), which way each hinge rolls the robot, the track and
    the radius. Construction checks the layout and raises SceneError naming the key."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        binder: _Binder,
        base: int,
        joints: dict[str, int],
        colliding: np.ndarray,
    ) -> None:
        self.model, self.data, self.binder = model, data, binder
        frame = data.xmat[base].reshape(3, 3)  # columns: the base's +x (forward), +y (left), +z
        if float(frame[2, 2]) < AXIS_ALIGNMENT_MIN:
            raise binder.fail("base", "the base's +z must point up; the robot file rolls or pitches it")
        self.forward_sign: dict[str, float] = {}
        radii: dict[str, float] = {}
        centres: dict[str, np.ndarray] = {}
        for side, joint in joints.items():
            alignment = float(np.dot(data.xaxis[joint], frame[:, 1]))
            if abs(alignment) < AXIS_ALIGNMENT_MIN:
                raise binder.fail(
                    f"{side}_wheel", "the wheel's hinge axis must point across the robot (along its y)"
                )
            self.forward_sign[side] = 1.0 if alignment > 0 else -1.0
            tyre = self._tyre(side, joint, colliding)
            radii[side] = float(model.geom_size[tyre, 0])
            centres[side] = frame.T @ (data.geom_xpos[tyre] - data.xpos[base])
            if (centres[side][1] > 0.0) != (side == "left"):
                other = "right" if side == "left" else "left"
                raise binder.fail(
                    f"{side}_wheel", f"this wheel is on the robot's {other} (+x is forward, +y left)"
                )
        left, right = centres["left"], centres["right"]
        if max(abs(left[0]), abs(right[0]), abs(left[1] + right[1])) > AXLE_TOLERANCE_M:
            raise binder.fail(
                "left_wheel",
                f"the wheels' axle must pass under the base's origin, the point a differential drive "
                f"turns about (tyres at x, y = ({left[0]:.3f}, {left[1]:.3f}) and ({right[0]:.3f}, "
                f"{right[1]:.3f}) m in the base's frame): put the base's origin midway between the wheels",
            )
        if abs(radii["left"] - radii["right"]) > WHEEL_RADIUS_TOLERANCE_M:
            raise binder.fail(
                "right_wheel", f"the wheels differ in radius ({radii['left']:g} m and {radii['right']:g} m)"
            )
        self.radius_m = radii["left"]
        self.track_m = float(left[1] - right[1])

    def _tyre(self, side: str, joint: int, colliding: np.ndarray) -> int:
        """The largest collision geom on the wheel's body that rolls about its hinge: a
        sphere, or a cylinder along the hinge, centred on the hinge's line."""
        model, data = self.model, self.data
        axis, anchor = data.xaxis[joint], data.xanchor[joint]
        rolling = []
        for geom in colliding[model.geom_bodyid[colliding] == model.jnt_bodyid[joint]].tolist():
            offset = data.geom_xpos[geom] - anchor
            off_axis_m = float(np.linalg.norm(offset - np.dot(offset, axis) * axis))
            shape = int(model.geom_type[geom])
            along = abs(float(np.dot(data.geom_xmat[geom].reshape(3, 3)[:, 2], axis))) >= AXIS_ALIGNMENT_MIN
            if off_axis_m <= AXLE_TOLERANCE_M and (
                shape == ShapeType.SPHERE or (shape == ShapeType.CYLINDER and along)
            ):
                rolling.append(geom)
        if not rolling:
            name = getattr(self.binder.spec, f"{side}_wheel")
            raise self.binder.fail(
                f"{side}_wheel",
                f"the body of joint {name!r} has no sphere, nor a cylinder along the hinge, centred on the "
                "hinge among its collision geoms: nothing rolls",
            )
        return max(rolling, key=lambda geom: float(model.geom_size[geom, 0]))


def _measure(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    base: int,
    colliding: np.ndarray,
    wheel_radius_m: float,
    track_m: float,
    spec: RobotSpec,
) -> RobotGeometry:
    """The geometry: footprint radius, outline and height span from the collision geoms'
    surfaces (the outline the spec's ``footprint`` where it gives one)."""
    shapes = [geom_shape(model, data, g) for g in colliding.tolist()]
    points = np.concatenate([surface_points(shape) for shape in shapes])
    centre = data.xpos[base]
    footprint = float(np.hypot(points[:, 0] - centre[0], points[:, 1] - centre[1]).max())
    try:
        outline = robot_footprint(
            shapes,
            (float(centre[0]), float(centre[1])),
            yaw_of(data.xquat[base]),
            spec.footprint,
            spec.footprint_padding_m,
        )
    except FootprintError as exc:  # the spec's field, which the boundary names by its key
        raise field_error(RobotSpec, exc.field or "footprint", exc.problem) from None
    return RobotGeometry(
        wheel_radius_m, track_m, footprint, float(points[:, 2].min()), float(points[:, 2].max()), outline
    )
