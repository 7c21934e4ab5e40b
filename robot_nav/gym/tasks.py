"""Where an environment's tasks come from, and the worlds they run in: a scenario file (its
one task on every reset), a sweep of one scene, or a sweep over many worlds (a list of
scenes, a folder, the generator).

A sweep's task number ``k`` is the sweep's own task ``k`` (row ``k`` of ``robot-nav
sweep``) for ``k`` below the sweep's task count: the draw ``k % tasks.count`` of world
``k // tasks.count``, drawn on that world's known grid exactly as
:mod:`robot_nav.sweep.worlds` draws it. Numbers past the sweep's tasks go on drawing in
turn from each world (:func:`task_place`), so every whole number names one task of one
world, and a sweep of one scene numbers its draws as before. Each world is built (a
generated one generated into a temporary folder) when a task first needs it, and kept
while tasks use it: the :data:`KEPT_WORLDS` used last stay built.
"""

from __future__ import annotations

import tempfile
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.scenario import load_document, scenario_from_dict
from robot_nav.settings import Scenario, WorldSettings
from robot_nav.sim.world import World, build_world_of
from robot_nav.sweep.sampling import TaskSampler
from robot_nav.sweep.settings import GeneratedWorlds, Sweep
from robot_nav.sweep.spec import is_sweep_document, sweep_from_dict
from robot_nav.sweep.worlds import task_sampler
from robot_nav.worlds.generate import generate_world

TASK_INDEX_LIMIT = 2**31 - 1
"""A seeded reset draws the index of its task within its world below this."""
KEPT_WORLDS = 4
"""How many built worlds an environment keeps (the ones used last)."""


@dataclass(frozen=True)
class ChosenTask:
    """A reset's task: its scenario, its number in the sweep (None for a scenario file),
    and the index and the built world it runs in."""

    scenario: Scenario
    index: int | None
    world_index: int
    world: World


def task_place(number: int, per_world: int, worlds: int) -> tuple[int, int]:
    """(world, draw in that world) of task ``number`` of a sweep of ``worlds`` worlds
    with ``per_world`` tasks each: the sweep's own numbering ``world * per_world + draw``
    below ``per_world * worlds``, then the next draw of each world in turn."""
    if number < per_world * worlds:
        return divmod(number, per_world)
    beyond = number - per_world * worlds
    return beyond % worlds, per_world + beyond // worlds


def task_number(world: int, draw: int, per_world: int, worlds: int) -> int:
    """The task number of draw ``draw`` of world ``world`` (the inverse of
    :func:`task_place`)."""
    if draw < per_world:
        return world * per_world + draw
    return per_world * worlds + (draw - per_world) * worlds + world


@dataclass(frozen=True, eq=False)
class _BuiltWorld:
    world: World
    sampler: TaskSampler | None


class TaskSource:
    """The tasks of one scenario or sweep file and their worlds (see the module
    docstring); a reset without ``options={"task": k}`` draws a world, then a draw in
    it, from the environment's generator, so the same seed gives the same task."""

    def __init__(self, path: str | Path, kept_worlds: int = KEPT_WORLDS) -> None:
        """Read and validate the file. Raises ScenarioError, and ParameterError for
        ``kept_worlds`` below 1."""
        if isinstance(kept_worlds, bool) or not isinstance(kept_worlds, int) or kept_worlds < 1:
            raise ParameterError(f"kept_worlds must be a whole number >= 1, got {kept_worlds!r}")
        source, document = load_document(path)
        self.path = source
        self._sweep: Sweep | None = None
        self._scenario: Scenario | None = None
        if is_sweep_document(document):
            self._sweep = sweep_from_dict(document, source)
        else:
            self._scenario = scenario_from_dict(document, source)
        self._kept_worlds = kept_worlds
        self._built: OrderedDict[int, _BuiltWorld] = OrderedDict()
        self._written: set[int] = set()
        self._folder: tempfile.TemporaryDirectory[str] | None = None

    @property
    def is_sweep(self) -> bool:
        """Whether the tasks are drawn from a sweep's distribution."""
        return self._sweep is not None

    @property
    def world_count(self) -> int:
        """How many worlds the tasks run in."""
        return 1 if self._sweep is None else self._sweep.world_count

    @property
    def many_worlds(self) -> bool:
        """Whether the tasks run in several worlds (a sweep with ``worlds``)."""
        return self._sweep is not None and self._sweep.worlds is not None

    @property
    def task_count(self) -> int:
        """The sweep's tasks (``robot-nav sweep``'s rows; 1 for a scenario file)."""
        return 1 if self._sweep is None else self._sweep.task_count

    def world(self, index: int) -> World:
        """World ``index``, built (or generated) on first use and kept while it is used.
        Raises SceneError, ScenarioError or ParameterError as building it does."""
        return self._built_world(index).world

    def choose(self, rng: np.random.Generator, index: int | None) -> ChosenTask:
        """Task number ``index``, or (None) one drawn with ``rng``. Raises
        ParameterError for an index given to a scenario file or below 0, and
        ScenarioError when the task cannot be drawn."""
        if self._sweep is None:
            assert self._scenario is not None
            if index not in (None, 0):
                raise ParameterError(f"{self.path}: a scenario file has one task (0); got task {index!r}")
            return ChosenTask(self._scenario, None, 0, self.world(0))
        if index is not None and (isinstance(index, bool) or not isinstance(index, int) or index < 0):
            raise ParameterError(
                f"{self.path}: reset option 'task' must be a whole number >= 0, got {index!r}"
            )
        sweep, worlds = self._sweep, self.world_count
        per_world = sweep.tasks.count
        if index is None:
            world_index = int(rng.integers(worlds)) if worlds > 1 else 0
            draw = int(rng.integers(TASK_INDEX_LIMIT))
            index = task_number(world_index, draw, per_world, worlds)
        else:
            world_index, draw = task_place(index, per_world, worlds)
        built = self._built_world(world_index)
        assert built.sampler is not None
        task = built.sampler.task(draw, index)
        settings = built.world.settings if self.many_worlds else None
        return ChosenTask(sweep.scenario(task, settings), index, world_index, built.world)

    def _built_world(self, index: int) -> _BuiltWorld:
        built = self._built.pop(index, None)
        if built is None:
            built = self._build(index)
        self._built[index] = built
        while len(self._built) > self._kept_worlds:
            self._built.popitem(last=False)
        return built

    def _build(self, index: int) -> _BuiltWorld:
        """Build world ``index`` and, for a sweep, its task sampler."""
        sweep = self._sweep
        if sweep is None:
            assert self._scenario is not None
            return _BuiltWorld(build_world_of(self._scenario.world, self.path), None)
        if sweep.worlds is None:
            world = build_world_of(sweep.world, self.path)
            return _BuiltWorld(world, task_sampler(sweep, world, None))
        settings = self._world_settings(sweep, index)
        if isinstance(sweep.worlds, GeneratedWorlds) and index not in self._written:
            settings.scene.parent.mkdir(parents=True, exist_ok=True)
            seed = sweep.worlds.world_seed(index)
            world = generate_world(sweep.worlds.building, seed, settings.scene, settings).world
            self._written.add(index)
        else:
            world = build_world_of(settings, self.path)
        return _BuiltWorld(world, task_sampler(sweep, world, index))

    def _world_settings(self, sweep: Sweep, index: int) -> WorldSettings:
        """World ``index``'s settings; a generated world's scene file is in a temporary
        folder of this source's own (removed with it)."""
        if self._folder is None and isinstance(sweep.worlds, GeneratedWorlds):
            self._folder = tempfile.TemporaryDirectory(prefix="robot_nav_gym_worlds_")
        folder = Path(self._folder.name) if self._folder is not None else self.path.parent
        return sweep.world_settings(index, folder)
