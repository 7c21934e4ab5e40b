"""A sweep's settings: the recipe for drawing its random start/goal pairs, its verdict, its
tasks, and the sweep itself (a world, episode settings, the recipe and the verdict). Each
checks its own values when made; the reader is :mod:`robot_nav.sweep.spec`."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import ClassVar

import numpy as np

from robot_nav.benchmarks.barn_worlds import BarnWorlds
from robot_nav.config.params import check, param
from robot_nav.errors import ParameterError, field_error
from robot_nav.geometry import Pose2D
from robot_nav.outcomes import Outcome
from robot_nav.settings import EpisodeSettings, Scenario, WorldSettings
from robot_nav.worlds.params import BuildingParams


@dataclass(frozen=True)
class TaskParams:
    """How tasks are drawn: ``count`` tasks (per world, in a sweep over many worlds) from
    ``seed``; start and goal at least ``clearance_m`` from every mapped obstacle and
    ``min_distance_m`` apart; with ``min_path_ratio`` above 1, the shortest path at least
    that many times the straight line (Habitat's filter against trivial tasks); with
    ``path_length_m`` (low, high), the shortest path that long."""

    SECTION: ClassVar[str] = "tasks"

    count: int = param(100, min=1, doc="tasks to draw (per world, in a sweep over many worlds)")
    seed: int = param(0, min=0, doc="seed of the draw")
    min_distance_m: float = param(
        3.0, yaml="min_distance", unit="m", min=0, doc="start and goal at least this far apart"
    )
    clearance_m: float = param(
        0.3,
        yaml="clearance",
        unit="m",
        min=0,
        doc="start and goal at least this far from mapped obstacles (a robot that is not round: at least "
        "its circumscribed radius plus one cell)",
    )
    min_path_ratio: float = param(
        1.0, min=1, doc="the shortest path at least this many times the straight line"
    )
    path_length_m: tuple[float, float] | None = param(
        None, yaml="path_length", unit="m", min=0, meaning="shortest, longest in metres",
        doc="the shortest path's length within this range",
    )  # fmt: skip

    def __post_init__(self) -> None:
        check(self)
        if self.path_length_m is not None and self.path_length_m[0] > self.path_length_m[1]:
            raise field_error(
                type(self), "path_length_m", f"expected shortest <= longest, got {list(self.path_length_m)}"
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

    SECTION: ClassVar[str] = "worlds"

    building: BuildingParams
    count: int = param(min=1, doc="worlds to generate (required)")
    seed: int = param(0, min=0, doc="seed of the worlds' seeds")

    def __post_init__(self) -> None:
        check(self)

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
            raise field_error(type(self), "scenes", "no scene files")


Worlds = GeneratedWorlds | SceneWorlds | BarnWorlds


@dataclass(frozen=True)
class SweepExpect:
    """A sweep's verdict: the success rate at least ``min_success`` and at most
    ``max_collisions`` tasks with a collision (None: not checked)."""

    SECTION: ClassVar[str] = "expect"

    min_success: float | None = param(None, min=0, max=1, doc="the least success rate")
    max_collisions: int | None = param(None, min=0, doc="the most tasks with a collision")

    def __post_init__(self) -> None:
        check(self)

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

    SECTION: ClassVar[str] = ""

    name: str = param(doc="the sweep's name (default: the file name without suffix)")
    source: Path | None
    world: WorldSettings
    tasks: TaskParams = field(default_factory=TaskParams)
    episode: EpisodeSettings = field(default_factory=EpisodeSettings)
    expect: SweepExpect | None = None
    overrides: tuple[str, ...] = ()
    worlds: Worlds | None = None

    def __post_init__(self) -> None:
        check(self)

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
            option = "--tasks" if exc.field == "count" else "--seed"
            raise ParameterError(f"{option}: {exc.problem}") from None
        return replace(self, tasks=tasks)

    def with_worlds(self, count: int | None) -> Sweep:
        """This sweep over its first ``count`` worlds (the CLI's ``--worlds``; None: all).
        Raises ParameterError for a sweep of one scene or a count below 1."""
        if count is None:
            return self
        if self.worlds is None:
            raise ParameterError(f"--worlds applies to a sweep over many worlds; {self.name} has one scene")
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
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
