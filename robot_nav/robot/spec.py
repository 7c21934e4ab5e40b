"""Which parts of a robot file make the differential-drive robot: the scenario's ``robot``
key, read without MuJoCo (the names are checked when a world compiles the robot)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

from robot_nav.errors import ParameterError
from robot_nav.robot.footprint import Footprint, FootprintError


@dataclass(frozen=True)
class RobotSpec:
    """A robot file and the names of its parts.

    ``file`` is the MJCF file (None: the built-in diffbot). ``base`` is the robot's root
    body, which needs a free joint (+x forward); ``left_wheel`` and ``right_wheel`` are
    the wheels' hinge joints and ``left_actuator`` and ``right_actuator`` the velocity
    (or motor) actuators that drive them. The defaults are the built-in robot's names.
    ``motor_kv`` (N m s/rad at the wheel, whatever the actuator's gear) is the gain of the
    wheel-speed servo robot_nav runs on motor (torque) actuators; it is needed only for
    those, and an error for velocity actuators. ``footprint`` (Nav2's key) is the robot's
    outline on the floor in the base frame, [x, y] points in metres (None: the outline of
    its collision geoms, :mod:`robot_nav.robot.footprint`); ``footprint_padding_m`` (key
    ``footprint_padding``) grows either as Nav2's ``padFootprint`` does.
    """

    file: Path | None = None
    base: str = "base"
    left_wheel: str = "left_wheel"
    right_wheel: str = "right_wheel"
    left_actuator: str = "left_motor"
    right_actuator: str = "right_motor"
    motor_kv: float | None = None
    footprint: tuple[tuple[float, float], ...] | None = None
    footprint_padding_m: float = 0.0

    NAME_KEYS: ClassVar[tuple[str, ...]] = (
        "base",
        "left_wheel",
        "right_wheel",
        "left_actuator",
        "right_actuator",
    )
    """The scenario keys under ``robot`` that name a part (besides ``file``)."""

    def __post_init__(self) -> None:
        """Raises ParameterError for an empty name or a motor gain that is not positive, and
        FootprintError (one line naming ``robot.footprint`` or ``robot.footprint_padding``)
        for a footprint that is not a simple polygon of 3 or more points around the origin."""
        for key in self.NAME_KEYS:
            if not getattr(self, key):
                raise ParameterError(f"robot.{key}: expected the name of a part of the robot file")
        if self.motor_kv is not None and not self.motor_kv > 0.0:
            raise ParameterError(f"robot.motor_kv: must be positive, got {self.motor_kv}")
        if self.footprint is not None:
            Footprint.polygon(self.footprint).padded(self.footprint_padding_m)
        elif not math.isfinite(self.footprint_padding_m):
            raise FootprintError(
                "robot.footprint_padding", f"expected a length in metres, got {self.footprint_padding_m}"
            )
