"""Running sweep tasks: one episode per task in a world built once per process, each
finished episode turned into one result row.

The row of a task depends on nothing but the sweep and the task: not on the worker, the
backend or what ran before in the same world (each episode starts from a reset).
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robot_nav.benchmarks.barn_worlds import BarnWorlds
from robot_nav.control.registry import controller_registry
from robot_nav.errors import ParameterError
from robot_nav.metrics.barn_score import BarnScoreParams
from robot_nav.metrics.difficulty import ObstacleField, path_difficulty
from robot_nav.outcomes import Outcome
from robot_nav.planning.registry import planner_registry
from robot_nav.planning.result import PlanResult
from robot_nav.records import SweepRow
from robot_nav.records import task_row as record_row
from robot_nav.render.video import VideoSpec
from robot_nav.settings import WorldSettings
from robot_nav.sim.barn_score import YARDSTICK_PLANNER as YARDSTICK_PLANNER
from robot_nav.sim.barn_score import score_of
from robot_nav.sim.barn_score import yardstick_plan as shortest_plan
from robot_nav.sim.episode import StepObserver, run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.result import RunResult
from robot_nav.sim.world import World, build_world
from robot_nav.sweep.metrics import spl
from robot_nav.sweep.settings import Sweep, Task
from robot_nav.worlds.metrics import path_crossings
from robot_nav.worlds.plan import FloorPlan

TRAJECTORY_SPACING_S = 0.25
"""A row's ``trajectory_xy`` keeps one pose per this much sim time (and the last)."""

WORLDS_KEPT = 3
"""Worlds a worker keeps built at once (a sweep over many worlds sends their tasks world
by world, so each worker builds each world once)."""


Plugin = tuple[str, str, Any]
"""A plugin registered in the sweep's process: (``planner`` or ``controller``, name, entry)."""


@dataclass(frozen=True)
class TaskRequest:
    """What a worker needs to run one task (picklable): the sweep, the task, and when
    this task is recorded where its video goes. The plugins registered in the process
    that runs the sweep reach a worker once, when it starts (:class:`TaskRunner`'s
    ``plugins``), not with every task."""

    sweep: Sweep
    task: Task
    video: VideoSpec | None = None
    video_dir: Path | None = None
    world: WorldSettings | None = None
    """The settings of the task's world (None: the sweep's one world)."""
    floor_plan: FloorPlan | None = None
    """The floor plan of a generated world (its rows name the rooms and doors crossed)."""


def registered_plugins() -> tuple[Plugin, ...]:
    """The planners and controllers registered in this process (not bundled)."""
    return tuple(
        (noun, name, entry)
        for noun, registry in (("planner", planner_registry()), ("controller", controller_registry()))
        for name, entry in registry.registered.items()
    )


def install_plugins(plugins: tuple[Plugin, ...]) -> None:
    """Register in this process the ``plugins`` it does not know yet."""
    registries = {"planner": planner_registry(), "controller": controller_registry()}
    for noun, name, entry in plugins:
        registry = registries[noun]
        if name not in registry.bundled_names():
            registry.register(name, entry)


class TaskRunner:
    """Runs tasks, building each world the first time a task needs it and keeping the
    last :data:`WORLDS_KEPT` worlds built (with their obstacle fields, for the tasks'
    difficulty). ``plugins`` (:func:`registered_plugins` of the process that runs the
    sweep) are registered in this process once, as the runner is made; plugins named by
    entry point or import string need nothing: they resolve in any process."""

    def __init__(self, worlds: Sequence[World] = (), plugins: tuple[Plugin, ...] = ()) -> None:
        install_plugins(plugins)
        self._worlds: OrderedDict[WorldSettings, tuple[World, ObstacleField]] = OrderedDict()
        for world in worlds:
            self.keep(world)

    def keep(self, world: World) -> None:
        """Keep ``world`` (built elsewhere in this process) for the tasks of its settings."""
        if world.settings not in self._worlds:
            self._worlds[world.settings] = (world, ObstacleField.of(world.known_grid))
            while len(self._worlds) > WORLDS_KEPT:
                self._worlds.popitem(last=False)

    def _entry(self, settings: WorldSettings) -> tuple[World, ObstacleField]:
        if settings not in self._worlds:
            self.keep(build_world(settings))
        self._worlds.move_to_end(settings)
        return self._worlds[settings]

    def world(self, settings: WorldSettings) -> World:
        """The world for ``settings``, built on first use. Raises SceneError."""
        return self._entry(settings)[0]

    def run(self, request: TaskRequest) -> SweepRow:
        """Run one task and return its result row. Raises ScenarioError for a task
        whose start or goal is not free (sampled tasks always are)."""
        sweep, task = request.sweep, request.task
        settings = request.world if request.world is not None else sweep.world
        world, field = self._entry(settings)
        plan = plan_episode(world, sweep.scenario(task, settings))
        observers: list[StepObserver] = []
        if request.video is not None and request.video_dir is not None:
            observers = list(request.video.observers(request.video_dir))
        result = run_episode(plan, observers)
        shortest = yardstick_plan(world, task)
        row = task_row(sweep, task, result, shortest.length_m if shortest is not None else None)
        keys = task_difficulty(world, field, sweep, result, shortest, request.floor_plan)
        keys["barn_score"] = task_barn_score(sweep, task, result, shortest)
        return row.with_keys(**keys)


def yardstick_plan(world: World, task: Task) -> PlanResult | None:
    """The shortest 8-connected path from the task's start cell to its goal cell on the
    world's inflated grid with every unmapped obstacle on it (what a robot that knew the
    whole world could drive; None when there is none)."""
    return shortest_plan(world, task.start, task.goal_xy_m)


def task_barn_score(sweep: Sweep, task: Task, result: RunResult, shortest: PlanResult | None) -> float | None:
    """The task's BARN score with the sweep's ``barn_score`` parameters (BARN's where it
    names none: the optimal time over 2 m/s): against BARN's own path in a BARN world,
    else against ``shortest`` (None without one)."""
    params = sweep.episode.barn_score or BarnScoreParams()
    if isinstance(sweep.worlds, BarnWorlds) and task.world is not None:
        if result.outcome != Outcome.REACHED:
            return 0.0  # a failure scores nothing, whatever the path
        try:
            return score_of(params, result, sweep.worlds.optimal_path_m(task.world))
        except ParameterError:  # a hand-made world with no path through its lattice
            return None
    if shortest is None or len(shortest.cells) < 2:
        return None
    return score_of(params, result, shortest.length_m)


def shortest_path_m(world: World, task: Task) -> float | None:
    """The length of :func:`yardstick_plan` (None without a path)."""
    plan = yardstick_plan(world, task)
    return plan.length_m if plan is not None else None


def task_difficulty(
    world: World,
    field: ObstacleField,
    sweep: Sweep,
    result: RunResult,
    shortest: PlanResult | None,
    floor_plan: FloorPlan | None,
) -> dict[str, Any]:
    """The row keys that say how hard a task was and how well it was done against it:
    ``difficulty`` (BARN's metrics along the shortest path,
    :func:`~robot_nav.metrics.difficulty.path_difficulty`), ``barn_score`` (None here,
    its place among the keys: :func:`task_barn_score` fills it in) and, in a generated
    world, the ``rooms_crossed`` and ``doors_crossed`` of the shortest path. Without a
    shortest path: None for each."""
    keys: dict[str, Any] = {"difficulty": None, "barn_score": None}
    if floor_plan is not None:
        keys.update(rooms_crossed=None, doors_crossed=None)
    if shortest is None or len(shortest.cells) < 2:
        return keys
    path_m = shortest.world_points(world.grid.spec)
    keys["difficulty"] = path_difficulty(field, path_m).to_dict()
    if floor_plan is not None:
        crossings = path_crossings(floor_plan, path_m)
        keys["rooms_crossed"] = list(crossings.space_names(floor_plan))
        keys["doors_crossed"] = list(crossings.doors)
    return keys


def decimated_xy(trajectory: np.ndarray, spacing_s: float = TRAJECTORY_SPACING_S) -> list[list[float]]:
    """(x, y) of a result trajectory, one row per ``spacing_s`` of sim time plus the
    last, rounded to the millimetre."""
    if len(trajectory) == 0:
        return []
    times = trajectory[:, 0]
    slots = np.floor(times / spacing_s + 1e-9)
    keep = np.flatnonzero(np.diff(slots, prepend=-1.0) > 0)
    if keep[-1] != len(trajectory) - 1:
        keep = np.append(keep, len(trajectory) - 1)
    return np.round(trajectory[keep, 1:3], 3).tolist()


def task_row(sweep: Sweep, task: Task, result: RunResult, shortest_m: float | None) -> SweepRow:
    """The results.jsonl row of a finished task, before its difficulty keys
    (:func:`task_difficulty`): the run's record (:func:`robot_nav.records.task_row`)
    with the task's keys, then ``world`` (over many worlds) and ``people`` (with people)."""
    record = result.record()
    reached = record.outcome == Outcome.REACHED
    spl_value = spl(reached, shortest_m, record.distance_travelled_m) if shortest_m is not None else 0.0
    row = record_row(
        record,
        task.index,
        sweep.tasks.seed,
        sweep.fingerprint(),
        decimated_xy(result.trajectory),
        shortest_m,
        spl_value,
    )
    extra: dict[str, Any] = {
        "start": [task.start.x_m, task.start.y_m, task.start.yaw_rad],  # the task's, as drawn
        "goal": list(task.goal_xy_m),
    }
    if sweep.worlds is not None:
        extra["world"] = task.world
    if record.people is not None:
        extra["people"] = record.people
    if record.localization is not None:
        extra["localization"] = record.localization
    return row.with_keys(**extra)
