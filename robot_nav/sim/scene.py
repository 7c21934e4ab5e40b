"""Composing an MJCF scene and a robot into one MuJoCo model, and reading the robot's
dimensions from that model.

Robot files follow one convention: the root body is ``base`` (with a free joint, +x
forward), the wheel hinges are ``left_wheel`` and ``right_wheel`` and their velocity
actuators ``left_motor`` and ``right_motor``. In the composed model every robot name
gets the prefix ``robot/``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from robot_nav.errors import SceneError
from robot_nav.geometry import Pose2D
from robot_nav.grid.rasterize import HeightBand, geom_shape
from robot_nav.grid.shapes import ShapeType, surface_points

ROBOT_PREFIX = "robot/"
BUILTIN_ROBOT = Path(__file__).resolve().parents[2] / "assets" / "robots" / "diffbot.xml"
FLOOR_CLEARANCE_M = 0.01
"""The height band starts this far above the robot's lowest point (the floor), so rugs
and thresholds lower than this are not obstacles."""


@dataclass(frozen=True)
class RobotGeometry:
    """The robot's dimensions, read from the compiled model."""

    wheel_radius_m: float
    track_width_m: float
    footprint_radius_m: float
    bottom_z_m: float
    top_z_m: float

    @property
    def height_band(self) -> HeightBand:
        """Heights at which an obstacle blocks the robot."""
        return HeightBand(self.bottom_z_m + FLOOR_CLEARANCE_M, self.top_z_m)


@dataclass(frozen=True, eq=False)
class ComposedScene:
    """A compiled scene with the robot placed at its start pose."""

    model: mujoco.MjModel
    scene_path: Path
    robot_path: Path
    base_body_id: int
    robot_body_ids: frozenset[int]
    left_actuator_id: int
    right_actuator_id: int
    left_joint_id: int
    right_joint_id: int

    def new_data(self) -> mujoco.MjData:
        """A fresh MjData at the start pose, with positions propagated (mj_forward)."""
        data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, data)
        return data

    def robot_geom_ids(self) -> list[int]:
        """Ids of every geom that belongs to the robot."""
        return [g for g in range(self.model.ngeom) if int(self.model.geom_bodyid[g]) in self.robot_body_ids]


def _load_spec(path: Path, role: str) -> mujoco.MjSpec:
    if not path.is_file():
        raise SceneError(f"{path}: {role} file not found")
    try:
        return mujoco.MjSpec.from_file(str(path))
    except Exception as exc:  # MuJoCo raises ValueError with the parser's message
        message = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise SceneError(f"{path}: invalid MJCF {role}: {message}") from None


def _named_id(model: mujoco.MjModel, kind: mujoco.mjtObj, name: str, path: Path) -> int:
    index = mujoco.mj_name2id(model, kind, ROBOT_PREFIX + name)
    if index < 0:
        raise SceneError(
            f"{path}: the robot has no {kind.name[6:].lower()} named {name!r} (see the robot file convention)"
        )
    return index


def compose_scene(
    scene_path: str | Path,
    robot_path: str | Path | None,
    start: Pose2D,
    edit_scene: Callable[[mujoco.MjSpec], None] | None = None,
) -> ComposedScene:
    """Attach the robot's ``base`` body to the scene's world at the start pose and compile.

    ``edit_scene``, when given, is called with the scene's MjSpec before the robot is
    attached (to add geoms such as unmapped clutter). The scene's options (timestep,
    integrator) apply. Raises SceneError for a missing or invalid file, a robot without
    the conventional names, or a compile error.
    """
    scene_path = Path(scene_path)
    if robot_path is None and not BUILTIN_ROBOT.is_file():
        raise SceneError(
            f"the built-in robot {BUILTIN_ROBOT} is missing (robot_nav installed without its assets/); "
            "install from a checkout with 'pip install -e .' or set 'robot:' in the scenario"
        )
    robot_path = Path(robot_path) if robot_path is not None else BUILTIN_ROBOT
    scene = _load_spec(scene_path, "scene")
    robot = _load_spec(robot_path, "robot")
    base = robot.body("base")
    if base is None:
        raise SceneError(f"{robot_path}: the robot's root body must be named 'base'")
    if edit_scene is not None:
        edit_scene(scene)
    half_yaw = start.yaw_rad / 2.0
    frame = scene.worldbody.add_frame(
        pos=[start.x_m, start.y_m, 0.0], quat=[math.cos(half_yaw), 0.0, 0.0, math.sin(half_yaw)]
    )
    frame.attach_body(base, ROBOT_PREFIX, "")
    try:
        model = scene.compile()
    except Exception as exc:
        raise SceneError(f"{scene_path}: cannot compile scene with robot {robot_path.name}: {exc}") from None
    base_id = _named_id(model, mujoco.mjtObj.mjOBJ_BODY, "base", robot_path)
    robot_bodies = frozenset(b for b in range(model.nbody) if int(model.body_rootid[b]) == base_id)
    return ComposedScene(
        model=model,
        scene_path=scene_path,
        robot_path=robot_path,
        base_body_id=base_id,
        robot_body_ids=robot_bodies,
        left_actuator_id=_named_id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "left_motor", robot_path),
        right_actuator_id=_named_id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "right_motor", robot_path),
        left_joint_id=_named_id(model, mujoco.mjtObj.mjOBJ_JOINT, "left_wheel", robot_path),
        right_joint_id=_named_id(model, mujoco.mjtObj.mjOBJ_JOINT, "right_wheel", robot_path),
    )


def _wheel_radius(scene: ComposedScene, joint_id: int) -> float:
    model = scene.model
    body = int(model.jnt_bodyid[joint_id])
    radii = [
        float(model.geom_size[g][0])
        for g in range(model.ngeom)
        if int(model.geom_bodyid[g]) == body
        and int(model.geom_type[g]) in (ShapeType.CYLINDER, ShapeType.SPHERE, ShapeType.ELLIPSOID)
    ]
    if not radii:
        raise SceneError(
            f"{scene.robot_path}: wheel body of joint {model.joint(joint_id).name!r} has no cylinder geom"
        )
    return max(radii)


def robot_geometry(scene: ComposedScene, data: mujoco.MjData) -> RobotGeometry:
    """Wheel radius (the wheel geoms), track width (distance between the wheel joints'
    anchors), footprint radius (farthest robot surface point from the base's vertical
    axis) and the robot's lowest and highest points, at the current state."""
    model = scene.model
    left_radius = _wheel_radius(scene, scene.left_joint_id)
    right_radius = _wheel_radius(scene, scene.right_joint_id)
    if abs(left_radius - right_radius) > 1e-9:
        raise SceneError(f"{scene.robot_path}: left and right wheels differ in radius")
    track = float(np.linalg.norm(data.xanchor[scene.left_joint_id] - data.xanchor[scene.right_joint_id]))
    points = np.concatenate([surface_points(geom_shape(model, data, g)) for g in scene.robot_geom_ids()])
    centre = data.xpos[scene.base_body_id]
    footprint = float(np.hypot(points[:, 0] - centre[0], points[:, 1] - centre[1]).max())
    return RobotGeometry(left_radius, track, footprint, float(points[:, 2].min()), float(points[:, 2].max()))
