"""The ``localization`` section: which estimate the robot's stack sees, and its sensors'
imperfections."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from robot_nav.config.params import check, param

LOCALIZATION_MODES = ("ground_truth", "odometry")
"""The localisation modes: the simulator's pose, or wheel odometry."""


@dataclass(frozen=True)
class LocalizationParams:
    """How the robot knows where it is. ``odometry`` integrates the wheels' rolling angles
    as encoders read them (``encoder_ticks`` a turn, 0: exact; Gaussian noise of
    ``encoder_noise`` radians on every reading's increment) and, with ``gyro``, takes the
    heading from a gyro's yaw rate (with ``gyro_bias`` and Gaussian ``gyro_noise``) as
    robot_localization users fuse one; the noise is drawn from ``seed`` at every reset."""

    SECTION: ClassVar[str] = "localization"

    mode: str = param("ground_truth", choices=LOCALIZATION_MODES, doc="ground_truth or odometry")
    encoder_ticks: int = param(0, min=0, doc="odometry: encoder ticks a wheel turn (0: exact angles)")
    encoder_noise_rad: float = param(
        0.0,
        yaml="encoder_noise",
        unit="rad",
        min=0,
        doc="odometry: Gaussian noise on each wheel reading's increment",
    )
    gyro: bool = param(False, doc="odometry: the heading from a gyro's yaw rate, not the wheels")
    gyro_bias_radps: float = param(
        0.0, yaml="gyro_bias", unit="rad/s", doc="odometry: the gyro's constant bias"
    )
    gyro_noise_radps: float = param(
        0.0, yaml="gyro_noise", unit="rad/s", min=0, doc="odometry: Gaussian noise on each gyro reading"
    )
    seed: int = param(0, min=0, doc="odometry: seed of the encoder and gyro noise")

    def __post_init__(self) -> None:
        check(self)

    @property
    def estimated(self) -> bool:
        """Whether the robot sees an estimate rather than its true pose."""
        return self.mode != "ground_truth"
