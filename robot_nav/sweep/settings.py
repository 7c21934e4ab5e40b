"""A sweep's settings: the recipe for drawing its random start/goal pairs, its verdict, its
tasks, and the sweep itself (a world, episode settings, the recipe and the verdict). Each
checks its own values when made; the reader is :mod:`robot_nav.sweep.spec`."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from robot_nav.benchmarks.barn_worlds import BarnWorlds
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.outcomes import Outcome
from robot_nav.settings import EpisodeSettings, Scenario, WorldSettings
from robot_nav.worlds.params import BuildingParams


def _whole(value: object, minimum: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= minimum


@dataclass(frozen=True)
class TaskParams:
    """How tasks are drawn: ``count`` tasks (per world, in a sweep over many worlds) from
    ``seed``; start and goal at least ``clearance_m`` from every mapped obstacle and
    ``min_distance_m`` apart; with ``min_path_ratio`` above 1, the shortest path at least
    that many times the straight line (Habitat's filter against trivial tasks); with
    ``path_length_m`` (low, high), the shortest path that long."""

    count: int = 100
    seed: int = 0
    min_distance_m: float = 3.0
    clearance_m: float = 0.3
    min_path_ratio: float = 1.0
    path_length_m: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if not _whole(self.count, 1):
            raise ParameterError(f"expected a whole number >= 1, got {self.count!r}", key="tasks.count")
        if not _whole(self.seed, 0):
            raise ParameterError(f"expected a whole number >= 0, got {self.seed!r}", key="tasks.seed")
        for key, value in (("min_distance", self.min_distance_m), ("clearance", self.clearance_m)):
            if isinstance(value, bool) or not (math.isfinite(value) and value >= 0):
                raise ParameterError(f"must be >= 0 metres, got {value!r}", key=f"tasks.{key}")
        ratio = self.min_path_ratio
        if isinstance(ratio, bool) or not (math.isfinite(ratio) and ratio >= 1.0):
            raise ParameterError(f"must be a number >= 1, got {ratio!r}", key="tasks.min_path_ratio")
        if self.path_length_m is not None:
            low, high = self.path_length_m
            if not (math.isfinite(low) and math.isfinite(high) and 0.0 <= low <= high):
                raise ParameterError(
                    f"expected [shortest, longest] metres with 0 <= shortest <= longest, got [{low}, {high}]",
                    key="tasks.path_length",
                )

    @property
    def filters_paths(self) -> bool:
        """Whether tasks are drawn by their shortest path's length (ratio or range)."""
        return self.min_path_ratio > 1.0 or self.path_length_m is not None


@dataclass(frozen=True)
class GeneratedWorlds:
    """``count`` buildings drawn by the generator with the options ``building``, world
    ``w`` from its own seed (:meth:`world_seed`), written into the sweep's output folder
    (:meth:`scene_of`)."""

    building: BuildingParams
    count: int
    seed: int = 0

    def __post_init__(self) -> None:
        if not _whole(self.count, 1):
            raise ParameterError(f"expected a whole number >= 1, got {self.count!r}", key="worlds.count")
        if not _whole(self.seed, 0):
            raise ParameterError(f"expected a whole number >= 0, got {self.seed!r}", key="worlds.seed")

    def world_seed(self, index: int) -> int:
        """The generator's seed of world ``index``."""
        return int(np.random.SeedSequence(self.seed, spawn_key=(index,)).generate_state(1)[0])

    @staticmethod
    def scene_of(index: int, folder: Path) -> Path:
        """Where world ``index`` of a sweep writing into ``folder`` is written."""
        return folder / "worlds" / f"world_{index:04d}.xml"


@dataclass(frozen=True)
class SceneWorlds:
    """Worlds given as scene files (a list, or every ``*.xml`` of a folder)."""

    scenes: tuple[Path, ...]

    def __post_init__(self) -> None:
        if not self.scenes:
            raise ParameterError("no scene files", key="worlds")


Worlds = GeneratedWorlds | SceneWorlds | BarnWorlds


@dataclass(frozen=True)
class SweepExpect:
    """A sweep's verdict: the success rate at least ``min_success`` and at most
    ``max_collisions`` tasks with a collision (None: not checked)."""

    min_success: float | None = None
    max_collisions: int | None = None

    def __post_init__(self) -> None:
        success = self.min_success
        if success is not None and (isinstance(success, bool) or not 0.0 <= success <= 1.0):
            raise ParameterError(f"a fraction in [0, 1], got {success!r}", key="expect.min_success")
        if self.max_collisions is not None and not _whole(self.max_collisions, 0):
            raise ParameterError(
                f"expected a whole number >= 0, got {self.max_collisions!r}", key="expect.max_collisions"
            )

    def met(self, success_rate: float, collided_tasks: int) -> bool:
        """Whether a sweep with these results meets the expectation."""
        if self.min_success is not None and success_rate < self.min_success:
            return False
        return self.max_collisions is None or collided_tasks <= self.max_collisions

    def to_dict(self) -> dict[str, float | int | None]:
        """A JSON-ready dict."""
        return {"min_success": self.min_success, "max_collisions": self.max_collisions}


@dataclass(frozen=True)
class Task:
    """One start/goal pair of a sweep; ``index`` is its place in the sweep, ``world`` the
    world it runs in (0 for a sweep of one scene)."""

    index: int
    start: Pose2D
    goal_xy_m: tuple[float, float]
    world: int = 0


@dataclass(frozen=True)
class Sweep:
    """A validated sweep file, with the ``--set`` overrides it was read with.

    A sweep of one scene runs every task in ``world``; a sweep over many ``worlds``
    runs ``tasks.count`` tasks in each, each world's settings being ``world`` with its
    own scene (:meth:`world_settings`; ``world.scene`` is then world 0's, or, for
    generated worlds, unused)."""

    name: str
    source: Path | None
    world: WorldSettings
    tasks: TaskParams = field(default_factory=TaskParams)
    episode: EpisodeSettings = field(default_factory=EpisodeSettings)
    expect: SweepExpect | None = None
    overrides: tuple[str, ...] = ()
    worlds: Worlds | None = None

    @property
    def world_count(self) -> int:
        """How many worlds the sweep runs in."""
        if self.worlds is None:
            return 1
        return len(self.worlds.scenes) if isinstance(self.worlds, SceneWorlds) else self.worlds.count

    @property
    def task_count(self) -> int:
        """Tasks in all: ``tasks.count`` per world."""
        return self.world_count * self.tasks.count

    def world_settings(self, index: int, folder: Path) -> WorldSettings:
        """The settings of world ``index`` (generated worlds are written into ``folder``)."""
        if self.worlds is None:
            return self.world
        if isinstance(self.worlds, GeneratedWorlds | BarnWorlds):
            return replace(self.world, scene=self.worlds.scene_of(index, Path(folder).resolve()))
        return replace(self.world, scene=self.worlds.scenes[index])

    def with_tasks(self, count: int | None = None, seed: int | None = None) -> Sweep:
        """This sweep with ``tasks.count`` and/or ``tasks.seed`` replaced (the CLI's
        ``--tasks`` and ``--seed``). Raises ParameterError for a count below 1 or a
        negative seed."""
        try:
            tasks = replace(
                self.tasks,
                count=self.tasks.count if count is None else count,
                seed=self.tasks.seed if seed is None else seed,
            )
        except ParameterError as exc:
            option = "--tasks" if exc.key == "tasks.count" else "--seed"
            raise ParameterError(f"{option}: {exc}") from None
        return replace(self, tasks=tasks)

    def with_worlds(self, count: int | None) -> Sweep:
        """This sweep over its first ``count`` worlds (the CLI's ``--worlds``; None: all).
        Raises ParameterError for a sweep of one scene or a count below 1."""
        if count is None:
            return self
        if self.worlds is None:
            raise ParameterError(f"--worlds applies to a sweep over many worlds; {self.name} has one scene")
        if not _whole(count, 1):
            raise ParameterError(f"--worlds must be at least 1, got {count!r}")
        if isinstance(self.worlds, GeneratedWorlds | BarnWorlds):
            return replace(self, worlds=replace(self.worlds, count=count))
        return replace(self, worlds=SceneWorlds(self.worlds.scenes[:count]))

    def fingerprint(self) -> str:
        """A short digest of the world and episode settings (the planner's and the
        controller's names and params included): rows of one sweep file share it, so
        ``--resume`` and ``compare`` can tell rows run with other settings."""
        settings = (
            (self.world, self.episode) if self.worlds is None else (self.world, self.episode, self.worlds)
        )
        return hashlib.sha256(repr(settings).encode()).hexdigest()[:16]

    def task_name(self, index: int) -> str:
        """The scenario name of task ``index`` (its result and video file names)."""
        return f"{self.name}-{index:04d}"

    def scenario(self, task: Task, world: WorldSettings | None = None) -> Scenario:
        """The scenario that runs ``task`` in ``world`` (the settings of its world; None:
        :attr:`world`): this sweep's settings, expecting ``reached``."""
        return Scenario(
            name=self.task_name(task.index),
            source=self.source,
            world=self.world if world is None else world,
            start=task.start,
            goal_xy_m=task.goal_xy_m,
            episode=self.episode,
            expect=Outcome.REACHED,
            overrides=self.overrides,
            crowd_seed=self.crowd_seed(task),
        )

    def crowd_seed(self, task: Task) -> tuple[int, ...] | None:
        """The seed of ``task``'s crowd: ``(people.crowd.seed, world, task)``, the
        entropy and spawn key of its seed sequence (None without a crowd)."""
        people = self.world.people
        if people is None or people.crowd is None:
            return None
        return (people.crowd.seed, task.world, task.index)
