"""What an episode shows at each tick (:class:`Observation`, :class:`StepResult`) and at
each physics step (:class:`RunState`, to :class:`StepObserver` s such as a video
recorder). Importable from :mod:`robot_nav.sim.episode` too."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.geometry import Pose2D
from robot_nav.outcomes import Outcome
from robot_nav.people import PeopleState
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sim.monitors import CollisionEvent

if TYPE_CHECKING:
    from robot_nav.sim.first_plan import EpisodePlan


@dataclass
class RunState:
    """What observers see at each physics step (mutable, updated in place): the outcome
    once known, the last command applied, the collisions so far (contacts a person
    caused aside), the path being followed, the latest scan and the people."""

    outcome: Outcome | None = None
    command: VelocityCommand = STOP
    collisions: list[CollisionEvent] = field(default_factory=list)
    path_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    scan: LidarScan | None = None
    people: PeopleState | None = None
    """Where the people and moving boxes are (None in a world without)."""


class StepObserver(Protocol):
    """Called after every physics step (and once at the start); must not change data."""

    def on_step(self, plan: EpisodePlan, state: RunState) -> None:
        """Observe the current step."""
        ...

    def on_end(self, plan: EpisodePlan, state: RunState) -> None:
        """Observe the end of the episode (the outcome is set)."""
        ...


@dataclass(frozen=True, slots=True)
class Observation:
    """The episode's state after a reset or a tick: sim time, the base's pose and its
    measured body velocity, the latest lidar scan (None before the first or without a
    scanner), and the reference command: what the scenario's navigator and controller
    would command for the next tick (None once the episode has ended, and in an episode
    made without the reference agent)."""

    time_s: float
    pose: Pose2D
    velocity: VelocityCommand
    scan: LidarScan | None
    reference: VelocityCommand | None
    estimated_pose: Pose2D | None = None
    """Where the robot's localisation believes it is (None: it knows ``pose``, the
    ``ground_truth`` mode)."""
    estimated_velocity: VelocityCommand | None = None
    """The body velocity its localisation believes (None with ``ground_truth``)."""


@dataclass(frozen=True, slots=True)
class StepResult:
    """One tick: the observation after it, the outcome when the episode ended during it
    (None while it runs), the collisions that began during it and the command applied."""

    observation: Observation
    outcome: Outcome | None
    collisions: tuple[CollisionEvent, ...]
    command: VelocityCommand

    @property
    def ended(self) -> bool:
        """Whether the episode ended at this tick."""
        return self.outcome is not None
