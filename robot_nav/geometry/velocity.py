"""Body-frame velocities of a differential-drive robot: the command a controller gives
and the speed it measures, and the wheel speeds that realise one."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class VelocityCommand:
    """Body-frame linear (m/s, +x forward) and angular (rad/s, counter-clockwise) speed."""

    linear_mps: float
    angular_radps: float


STOP = VelocityCommand(0.0, 0.0)
"""The command that stands still (one shared instance: commands are frozen)."""


def wheel_speeds(
    command: VelocityCommand, wheel_radius_m: float, track_width_m: float
) -> tuple[float, float]:
    """(left, right) wheel angular speeds in rad/s that realise ``command``."""
    half_track = track_width_m / 2.0
    left = (command.linear_mps - command.angular_radps * half_track) / wheel_radius_m
    right = (command.linear_mps + command.angular_radps * half_track) / wheel_radius_m
    return (left, right)
