"""The moving discs a crowd steers around and never overlaps: the robot and, beside it,
whatever else moves (patrols, carts), laid out each tick as the crowd's kernel reads them
(:class:`~robot_nav.people.crowd_inputs.MovingDiscs`)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.people.crowd_inputs import MovingDiscs

BUMP_DEPTH_M = 0.03
"""How far inside the robot's footprint disc a person who ignores the robot stops when
walking into it: deep enough that their legs touch it (a contact, which the episode
judges), shallow enough that they do not shove it across the room."""


@dataclass(frozen=True, eq=False)
class Discs:
    """Moving discs the crowd steers around and never overlaps (patrols, carts): centres
    ``xy_m`` (K, 2), velocities ``velocity_mps`` (K, 2) and radii ``radius_m`` (K,), kept
    as float64 arrays (the given ones when they are contiguous float64, so a caller may
    update them in place between ticks). Raises ParameterError for other shapes."""

    xy_m: np.ndarray
    velocity_mps: np.ndarray
    radius_m: np.ndarray

    def __post_init__(self) -> None:
        # the kernel reads contiguous float64 arrays (the same objects when they are)
        for name in ("xy_m", "velocity_mps", "radius_m"):
            object.__setattr__(self, name, np.ascontiguousarray(getattr(self, name), dtype=np.float64))
        count = len(self.radius_m)
        if self.xy_m.shape != (count, 2) or self.velocity_mps.shape != (count, 2):
            raise ParameterError(
                f"discs need (K, 2) centres and velocities and (K,) radii, got {self.xy_m.shape}, "
                f"{self.velocity_mps.shape} and {self.radius_m.shape}"
            )

    @classmethod
    def empty(cls) -> Discs:
        """No discs."""
        return cls(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0))


class TickDiscs:
    """The moving discs of each tick, robot first, in buffers kept between ticks (made
    anew only when the number of other discs changes). ``robot_disc_m`` is the radius of
    the robot's disc: its footprint radius for people who steer around it, less
    :data:`BUMP_DEPTH_M` for people who ignore it."""

    def __init__(self, robot_disc_m: float) -> None:
        self._robot_disc_m = robot_disc_m
        self._discs = MovingDiscs(np.zeros((1, 2)), np.zeros((1, 2)), np.array([robot_disc_m]))
        self._values = tuple(self._discs)

    def write(
        self,
        robot_xy_m: Sequence[float] | np.ndarray,
        robot_velocity_mps: Sequence[float] | np.ndarray,
        others: Discs | None,
    ) -> tuple[np.ndarray, ...]:
        """Write this tick's discs, (K, 2), (K, 2), (K,) float64 arrays: the robot at
        ``robot_xy_m`` moving at ``robot_velocity_mps`` first, then ``others``; returns
        them as the kernel's plain tuple of a :class:`MovingDiscs`. People who ignore
        the robot do not steer around it, but bump into it: they stop at its disc,
        where their legs touch it, rather than walk through it."""
        extra = 0 if others is None else len(others.radius_m)
        xy, velocity, radius = self._discs
        if len(radius) != 1 + extra:
            xy, velocity, radius = np.zeros((1 + extra, 2)), np.zeros((1 + extra, 2)), np.zeros(1 + extra)
            radius[0] = self._robot_disc_m
            self._discs = MovingDiscs(xy, velocity, radius)
            self._values = tuple(self._discs)
        xy[0] = robot_xy_m
        velocity[0] = robot_velocity_mps
        if others is not None and extra:
            xy[1:] = others.xy_m
            velocity[1:] = others.velocity_mps
            radius[1:] = others.radius_m
        return self._values
