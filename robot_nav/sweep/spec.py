"""Sweep files: a scenario file whose ``start`` and ``goal`` are replaced by ``tasks``, the
recipe for drawing random start/goal pairs, and an optional verdict over all of them.

::

    name: office_random
    scene: ../assets/scenes/office.xml
    tasks: {count: 200, seed: 1, min_distance: 3.0, clearance: 0.3}  # metres
    controller: {desired_linear_vel: 0.5}
    limits: {time: 120}
    expect: {min_success: 0.99, max_collisions: 0}                  # optional

Every other key is a scenario key, validated by the same code with the same defaults.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from robot_nav.errors import ScenarioError
from robot_nav.geometry import Pose2D
from robot_nav.outcomes import Outcome
from robot_nav.scenario import (
    SHARED_KEYS,
    DocumentReader,
    EpisodeSettings,
    Scenario,
    WorldSettings,
    find_scenarios,
    load_document,
    read_name,
    read_settings,
)

_TASK_KEYS = {"count": "count", "seed": "seed", "min_distance": "min_distance_m", "clearance": "clearance_m"}
_EXPECT_KEYS = {"min_success", "max_collisions"}


@dataclass(frozen=True)
class TaskParams:
    """How tasks are drawn: ``count`` tasks from ``seed``; start and goal at least
    ``clearance_m`` from every mapped obstacle and ``min_distance_m`` apart."""

    count: int = 100
    seed: int = 0
    min_distance_m: float = 3.0
    clearance_m: float = 0.3


@dataclass(frozen=True)
class SweepExpect:
    """A sweep's verdict: the success rate at least ``min_success`` and at most
    ``max_collisions`` tasks with a collision (None: not checked)."""

    min_success: float | None = None
    max_collisions: int | None = None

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
    """One start/goal pair of a sweep; ``index`` is its place in the sweep."""

    index: int
    start: Pose2D
    goal_xy_m: tuple[float, float]


@dataclass(frozen=True)
class Sweep:
    """A validated sweep file."""

    name: str
    source: Path | None
    world: WorldSettings
    tasks: TaskParams = field(default_factory=TaskParams)
    episode: EpisodeSettings = field(default_factory=EpisodeSettings)
    expect: SweepExpect | None = None

    def with_overrides(self, count: int | None = None, seed: int | None = None) -> Sweep:
        """This sweep with ``tasks.count`` and/or ``tasks.seed`` replaced (the CLI's
        ``--tasks`` and ``--seed``). Raises ScenarioError for a count below 1 or a
        negative seed."""
        if count is not None and count < 1:
            raise ScenarioError(f"--tasks must be at least 1, got {count}")
        if seed is not None and seed < 0:
            raise ScenarioError(f"--seed must be >= 0, got {seed}")
        tasks = replace(
            self.tasks,
            count=self.tasks.count if count is None else count,
            seed=self.tasks.seed if seed is None else seed,
        )
        return replace(self, tasks=tasks)

    def fingerprint(self) -> str:
        """A short digest of the world and episode settings: rows of one sweep file share
        it, so ``--resume`` can tell rows run with other settings."""
        return hashlib.sha256(repr((self.world, self.episode)).encode()).hexdigest()[:16]

    def task_name(self, index: int) -> str:
        """The scenario name of task ``index`` (its result and video file names)."""
        return f"{self.name}-{index:04d}"

    def scenario(self, task: Task) -> Scenario:
        """The scenario that runs ``task``: this sweep's settings, expecting ``reached``."""
        return Scenario(
            name=self.task_name(task.index),
            source=self.source,
            world=self.world,
            start=task.start,
            goal_xy_m=task.goal_xy_m,
            episode=self.episode,
            expect=Outcome.REACHED,
        )


def is_sweep_document(doc: Any) -> bool:
    """Whether a parsed YAML document is a sweep (it has ``tasks``) rather than a scenario."""
    return isinstance(doc, dict) and "tasks" in doc


def _tasks(reader: DocumentReader, raw: Any) -> TaskParams:
    if raw is None:
        raise reader.fail("tasks", "missing; a sweep needs {count, seed, min_distance, clearance}")
    doc = reader.mapping(raw, "tasks", _TASK_KEYS)
    defaults = TaskParams()
    return TaskParams(
        count=reader.whole(doc["count"], "tasks.count", 1) if "count" in doc else defaults.count,
        seed=reader.whole(doc["seed"], "tasks.seed", 0) if "seed" in doc else defaults.seed,
        min_distance_m=reader.number(doc["min_distance"], "tasks.min_distance", positive=False)
        if "min_distance" in doc
        else defaults.min_distance_m,
        clearance_m=reader.number(doc["clearance"], "tasks.clearance", positive=False)
        if "clearance" in doc
        else defaults.clearance_m,
    )


def _expect(reader: DocumentReader, raw: Any) -> SweepExpect | None:
    if raw is None:
        return None
    doc = reader.mapping(raw, "expect", _EXPECT_KEYS)
    min_success = None
    if "min_success" in doc:
        min_success = reader.number(doc["min_success"], "expect.min_success", positive=False)
        if not 0.0 <= min_success <= 1.0:
            raise reader.fail("expect.min_success", f"a fraction in [0, 1], got {min_success}")
    max_collisions = None
    if "max_collisions" in doc:
        max_collisions = reader.whole(doc["max_collisions"], "expect.max_collisions", 0)
    return SweepExpect(min_success, max_collisions)


def sweep_from_dict(doc: Any, source: Path | None = None) -> Sweep:
    """Validate a parsed sweep document. Raises ScenarioError naming the file and key."""
    reader = DocumentReader(source)
    doc = reader.mapping(doc, "", SHARED_KEYS | {"name", "tasks", "expect"})
    name = read_name(reader, doc, source, "sweep")
    tasks = _tasks(reader, doc.get("tasks"))
    if tasks.min_distance_m < 0 or tasks.clearance_m < 0:
        raise reader.fail("tasks", "min_distance and clearance must be >= 0 metres")
    world, episode = read_settings(reader, doc)
    return Sweep(name, source, world, tasks, episode, _expect(reader, doc.get("expect")))


def load_sweep(path: str | Path) -> Sweep:
    """Read and validate a sweep file. Raises ScenarioError, also for a scenario file
    (one with ``start`` and ``goal`` but no ``tasks``)."""
    path, doc = load_document(path)
    if isinstance(doc, dict) and "tasks" not in doc and ("start" in doc or "goal" in doc):
        raise ScenarioError(
            f"{path}: key 'tasks': missing; this is a scenario file (start/goal), run it with 'robot-nav run'"
        )
    return sweep_from_dict(doc, path)


def find_sweeps(paths: list[str | Path]) -> list[Path]:
    """Sweep files named directly or found (``*.yaml``, sorted) in folders. Raises
    ScenarioError for a path that does not exist or a folder with none."""
    return find_scenarios(paths)
