"""Which parts of a robot file make the differential-drive robot: the scenario's ``robot``
key, read without MuJoCo (the names are checked when a world compiles the robot)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

from robot_nav.config.params import check, param
from robot_nav.errors import field_error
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

    SECTION: ClassVar[str] = "robot"

    file: Path | None = param(None, doc="the MJCF robot file (default: builtin:robots/diffbot.xml)")
    base: str = param(
        "base", meaning="a name in the robot file", doc="the root body (with a free joint, +x forward)"
    )
    left_wheel: str = param(
        "left_wheel", meaning="a name in the robot file", doc="the left wheel's hinge joint"
    )
    right_wheel: str = param(
        "right_wheel", meaning="a name in the robot file", doc="the right wheel's hinge joint"
    )
    left_actuator: str = param(
        "left_motor", meaning="a name in the robot file", doc="the actuator driving the left wheel"
    )
    right_actuator: str = param(
        "right_motor", meaning="a name in the robot file", doc="the actuator driving the right wheel"
    )
    motor_kv: float | None = param(
        None, unit="N m s/rad", gt=0, doc="gain of the wheel-speed servo on motor (torque) actuators only"
    )
    footprint: tuple[tuple[float, float], ...] | None = param(
        None,
        unit="m",
        meaning="x, y in metres",
        doc="the robot's outline on the floor in its base frame, [[x, y], ...], a simple polygon "
        "around the origin (Nav2's footprint; default: the outline of its collision geoms)",
    )
    footprint_padding_m: float = param(
        0.0, yaml="footprint_padding", unit="m", doc="grows the footprint as Nav2's footprint_padding does"
    )

    NAME_KEYS: ClassVar[tuple[str, ...]] = (
        "base",
        "left_wheel",
        "right_wheel",
        "left_actuator",
        "right_actuator",
    )
    """The fields that name a part (besides ``file``)."""

    def __post_init__(self) -> None:
        """Raises ParameterError for an empty name, a motor gain that is not positive, or a
        footprint that is not a simple polygon of 3 or more points around the origin (or one
        its padding makes so)."""
        for name in self.NAME_KEYS:
            if not isinstance(getattr(self, name), str) or not getattr(self, name):
                raise field_error(type(self), name, "expected the name of a part of the robot file")
        check(self)
        if self.footprint is not None:
            try:
                Footprint.polygon(self.footprint).padded(self.footprint_padding_m)
            except FootprintError as exc:
                raise field_error(type(self), exc.field or "footprint", exc.problem) from None
