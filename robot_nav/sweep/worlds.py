"""The worlds of a sweep, each made ready and its tasks drawn: the one scene of a sweep of
one scene, each scene of a list, or each generated building (written into the sweep's
output folder, ``worlds/world_NNNN.xml``, with a record of its floor plan beside it).

Task ``i`` of world ``w`` is drawn on world ``w``'s known grid from
``SeedSequence(tasks.seed, spawn_key=(w, i))`` and numbered ``w * tasks.count + i`` in the
sweep (a sweep of one scene keeps ``spawn_key=(i,)``), so it is reproducible from the
seeds alone, whatever the worker, the backend or the other worlds.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robot_nav.benchmarks.barn_worlds import BarnWorlds
from robot_nav.errors import ParameterError
from robot_nav.settings import WorldSettings
from robot_nav.sim.world import World, build_world_of
from robot_nav.sweep.barn import barn_tasks
from robot_nav.sweep.sampling import TaskSampler
from robot_nav.sweep.settings import GeneratedWorlds, Sweep, Task
from robot_nav.worlds.generate import generate_world
from robot_nav.worlds.metrics import WorldMetrics
from robot_nav.worlds.plan import FloorPlan

WorldProgress = Callable[[int, int], None]
"""Called after each world is ready with (worlds ready, worlds in all)."""

WorldBuilt = Callable[[int, World], None]
"""Called with (world index, the world) for each world of a sweep over many, once built
(e.g. to save its map)."""


@dataclass(frozen=True, eq=False)
class SweepWorld:
    """One world of a sweep: its index, settings and tasks; for a generated building its
    floor plan, metrics and seed."""

    index: int
    settings: WorldSettings
    tasks: tuple[Task, ...]
    floor_plan: FloorPlan | None = None
    metrics: WorldMetrics | None = None
    seed: int | None = None

    def to_dict(self) -> dict[str, Any]:
        """What a summary says of the world."""
        described: dict[str, Any] = {"world": self.index, "scene": str(self.settings.scene)}
        if self.seed is not None:
            described["seed"] = self.seed
        if self.metrics is not None:
            described.update(self.metrics.to_dict())
        return described


def task_sampler(sweep: Sweep, world: World, index: int | None) -> TaskSampler:
    """The task sampler of ``sweep`` on ``world`` (world ``index`` of a sweep over many;
    None: a sweep of one scene), for the world's robot. Raises ScenarioError."""
    source = str(sweep.source or sweep.name)
    return TaskSampler(world.known_grid, sweep.tasks, source, index, world.robot.geometry.footprint)


def sample_tasks(sweep: Sweep, world: World) -> list[Task]:
    """The tasks of a sweep of one scene, drawn on ``world``'s known grid (the map with
    its unmapped boxes on it), so every task is solvable around the boxes. Raises
    ScenarioError."""
    return task_sampler(sweep, world, None).tasks()


def prepare_worlds(
    sweep: Sweep, folder: Path, progress: WorldProgress | None = None, built: WorldBuilt | None = None
) -> tuple[list[SweepWorld], World | None]:
    """Every world of ``sweep`` with its tasks, generated worlds written into ``folder``;
    and, for a sweep of one scene, that world as built (to hand to a backend that runs in
    this process). Raises SceneError for a bad scene or a building no draw could make,
    ParameterError for generator options the robot cannot pass, and ScenarioError when
    tasks cannot be drawn. ``built`` hears of each world of a sweep over many."""
    if sweep.worlds is None:
        world = build_world_of(sweep.world, sweep.source or sweep.name)
        return [SweepWorld(0, sweep.world, tuple(sample_tasks(sweep, world)))], world
    prepared = []
    count = sweep.world_count
    for index in range(count):
        prepared.append(prepare_world(sweep, index, folder, built))
        if progress is not None:
            progress(index + 1, count)
    return prepared, None


def prepare_world(sweep: Sweep, index: int, folder: Path, built: WorldBuilt | None = None) -> SweepWorld:
    """World ``index`` of a sweep over many worlds with its tasks (a generated world
    written into ``folder``). Raises SceneError, ParameterError and ScenarioError as
    :func:`prepare_worlds` does, and ParameterError for an index outside the sweep's
    worlds."""
    if sweep.worlds is None or not 0 <= index < sweep.world_count:
        raise ParameterError(f"{sweep.name} has no world {index}")
    settings = sweep.world_settings(index, folder)
    if isinstance(sweep.worlds, GeneratedWorlds):
        return _generated(sweep, sweep.worlds, index, settings, built)
    if isinstance(sweep.worlds, BarnWorlds):
        return SweepWorld(index, settings, barn_tasks(sweep, sweep.worlds, index, settings))
    world = build_world_of(settings, sweep.source or sweep.name)
    if built is not None:
        built(index, world)
    tasks = task_sampler(sweep, world, index).tasks(index * sweep.tasks.count)
    return SweepWorld(index, settings, tuple(tasks))


def _generated(
    sweep: Sweep, worlds: GeneratedWorlds, index: int, settings: WorldSettings, built: WorldBuilt | None
) -> SweepWorld:
    """Generate world ``index`` into its scene file (and its record beside it), then draw
    its tasks."""
    seed = worlds.world_seed(index)
    settings.scene.parent.mkdir(parents=True, exist_ok=True)
    generated = generate_world(worlds.building, seed, settings.scene, settings)
    record = {"world": index, "seed": seed, **generated.building.record()}
    settings.scene.with_suffix(".json").write_text(json.dumps(record, indent=1) + "\n")
    if built is not None:
        built(index, generated.world)
    tasks = task_sampler(sweep, generated.world, index).tasks(index * sweep.tasks.count)
    return SweepWorld(index, settings, tuple(tasks), generated.building.plan, generated.metrics, seed)


def sweep_task(sweep: Sweep, number: int, folder: Path) -> tuple[Task, WorldSettings]:
    """Task ``number`` of ``sweep`` and the settings of its world, drawn alone (exactly as
    the whole sweep draws it; a generated world is written into ``folder``). Raises
    ParameterError for a number outside the sweep's tasks, and SceneError or
    ScenarioError as :func:`prepare_worlds` does."""
    if not 0 <= number < sweep.task_count:
        raise ParameterError(f"{sweep.name} has tasks 0 to {sweep.task_count - 1}, not {number}")
    if sweep.worlds is None:
        world = build_world_of(sweep.world, sweep.source or sweep.name)
        return task_sampler(sweep, world, None).task(number), sweep.world
    prepared = prepare_world(sweep, number // sweep.tasks.count, folder)
    return prepared.tasks[number % sweep.tasks.count], prepared.settings
