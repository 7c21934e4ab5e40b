"""Running a sweep: draw its tasks, run them on a backend, write each row as it finishes,
then the summary and the figures.

Output folder: ``results.jsonl`` (one row per task, appended as tasks finish and sorted
by task at the end), ``summary.json``, ``summary.md``, ``trajectories.png`` and
``outcomes.png``; the map the figures draw on, ``map.npz`` (over many worlds one per world
in ``maps/``, :mod:`robot_nav.report.maps`); videos, when asked for, in ``videos/``.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robot_nav.errors import ParameterError, RobotNavError, ScenarioError
from robot_nav.people import SocialMetrics, summarize_social
from robot_nav.records import SweepRow, sweep_rows, without_wall_clock
from robot_nav.render.video import VideoSpec
from robot_nav.runtime import set_up
from robot_nav.settings import stack_description
from robot_nav.sim.scene import robot_file
from robot_nav.sweep.backends import Backend
from robot_nav.sweep.breakdown import barn_score_mean, by_difficulty, by_world, worst_worlds
from robot_nav.sweep.metrics import sweep_stats
from robot_nav.sweep.output import SUMMARY_FILE, save_world_map, write_reports
from robot_nav.sweep.settings import Sweep, Task
from robot_nav.sweep.summary import ArrivalTimes, NavigationFigures, SweepSummary, TaskRecipe
from robot_nav.sweep.worker import TaskRequest
from robot_nav.sweep.worlds import SweepWorld, WorldProgress, prepare_worlds

RESULTS_FILE = "results.jsonl"

__all__ = [
    "RESULTS_FILE",
    "SUMMARY_FILE",
    "SweepRun",
    "SweepSummary",
    "read_finished",
    "run_sweep",
    "summarise",
    "write_reports",
]

Progress = Callable[[int, int, int], None]
"""Called after every finished task with (tasks done, tasks in all, tasks reached)."""


@dataclass(frozen=True, eq=False)
class SweepRun:
    """A finished sweep: its rows sorted by task, its summary and where they are."""

    sweep: Sweep
    folder: Path
    rows: list[SweepRow]
    summary: SweepSummary
    videos: tuple[int, ...] = ()
    """The tasks this run recorded videos of (in ``folder/videos/``), sorted."""

    @property
    def expect_met(self) -> bool:
        """True when the sweep met its ``expect`` (or has none)."""
        return bool(self.summary.expect_met)


def _same_task(row: SweepRow, task: Task) -> bool:
    start = (task.start.x_m, task.start.y_m, task.start.yaw_rad)
    return row.start == start and row.goal == tuple(task.goal_xy_m)


_ROW_KEYS = ("task", "start", "goal", "outcome", "config", "spl", "collisions")


RESUME_HINT = "remove the folder or drop --resume"
"""How to get past a results file that belongs to another sweep, when resuming."""


def read_finished(
    path: Path, tasks: Sequence[Task], config: str, hint: str = RESUME_HINT
) -> dict[int, SweepRow]:
    """The rows already in a results file, by task, for ``--resume`` or a rerun of some
    tasks (tasks beyond this sweep's count included: they are kept in the file, not
    counted).

    A last line cut short by a crash is ignored. Raises ScenarioError (ending in
    ``hint``) when a row does not belong to this sweep: another seed, scene or task
    recipe, or other settings (``config``, the fingerprint of the world and episode
    settings).
    """
    if not path.is_file():
        return {}
    rows: dict[int, SweepRow] = {}
    lines = path.read_text().splitlines()
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            if number == len(lines):
                break  # the line a crash cut short
            raise ScenarioError(f"{path}: line {number} is not JSON; {hint}") from None
        index = row.get("task") if isinstance(row, dict) else None
        if not isinstance(index, int) or index < 0 or any(key not in row for key in _ROW_KEYS):
            raise ScenarioError(f"{path}: line {number} is not a sweep row; {hint}")
        row = SweepRow.from_dict(row)
        if row.config != config:
            raise ScenarioError(
                f"{path}: task {index} ran with other settings (the sweep file changed); {hint}"
            )
        if index < len(tasks) and not _same_task(row, tasks[index]):
            raise ScenarioError(
                f"{path}: task {index} was drawn differently (another seed, scene or tasks recipe); {hint}"
            )
        rows[index] = row
    return rows


def _write_sorted(path: Path, rows: Sequence[SweepRow]) -> None:
    partial = path.with_suffix(".jsonl.partial")
    partial.write_text("".join(row.to_json() + "\n" for row in rows))
    partial.replace(path)


def navigation_stats(rows: Sequence[SweepRow | Mapping[str, Any]]) -> NavigationFigures:
    """Replanning figures of a sweep's rows: the mean replans per task, the recoveries in
    all and the tasks that needed one (``replans_mean`` None for rows without
    navigation records)."""
    navigations = [row.navigation for row in sweep_rows(rows) if row.navigation is not None]
    if not navigations:
        return NavigationFigures()
    timings = [n.extra["timing"] for n in navigations if isinstance(n.extra.get("timing"), dict)]
    return NavigationFigures(
        replans_mean=sum(n.replans for n in navigations) / len(navigations),
        recoveries=sum(n.recovery_count for n in navigations),
        tasks_with_recoveries=sum(1 for n in navigations if n.recovery_count > 0),
        planner_latency_mean_s=_mean_of(timings, "planner_latency_total_s"),
        controller_latency_mean_s=_mean_of(timings, "controller_latency_mean_s"),
    )


def localization_figures(rows: Sequence[SweepRow]) -> dict[str, object] | None:
    """summary.json's ``localization``: over the rows whose robot saw an estimate, the
    mode(s), the mean RMS and largest errors, the largest error of all and the mean drift
    per metre (None: no such row)."""
    sections = [row.localization for row in rows if isinstance(row.localization, dict)]
    if not sections:
        return None
    drifts = [float(section["drift_per_m"]) for section in sections if section.get("drift_per_m") is not None]
    return {
        "modes": sorted({str(section["mode"]) for section in sections}),
        "tasks": len(sections),
        "rmse_mean_m": _mean_of(sections, "rmse_m"),
        "max_error_mean_m": _mean_of(sections, "max_error_m"),
        "max_error_m": max(float(section["max_error_m"]) for section in sections),
        "drift_per_m_mean": sum(drifts) / len(drifts) if drifts else None,
    }


def _mean_of(sections: Sequence[Mapping[str, Any]], key: str) -> float | None:
    """The mean of ``key`` over the rows' sections that have it (None: none)."""
    values = [float(section[key]) for section in sections if section.get(key) is not None]
    return sum(values) / len(values) if values else None


def summarise(
    sweep: Sweep,
    rows: Sequence[SweepRow],
    backend: Backend,
    wall_time_s: float,
    episodes_run: int,
    worlds: Sequence[SweepWorld] = (),
) -> SweepSummary:
    """The summary of a sweep's rows (``worlds``: the sweep's worlds, for a sweep over
    many)."""
    stats = sweep_stats(rows)
    met = sweep.expect is None or sweep.expect.met(stats.success_rate, stats.collided_tasks)
    social = [SocialMetrics.from_dict(row.people) for row in rows if isinstance(row.people, dict)]
    per_world = by_world(rows, [world.to_dict() for world in worlds]) if sweep.worlds is not None else None
    recipe = sweep.tasks
    return SweepSummary(
        sweep=sweep.name,
        source=str(sweep.source) if sweep.source is not None else None,
        scene=str(sweep.world.scene),
        robot=str(robot_file(sweep.world.robot)),
        stack=stack_description(sweep.world, sweep.episode, robot_file(sweep.world.robot)),
        overrides=tuple(sweep.overrides),
        seed=recipe.seed,
        task_recipe=TaskRecipe(
            recipe.count,
            recipe.min_distance_m,
            recipe.clearance_m,
            recipe.min_path_ratio,
            tuple(recipe.path_length_m) if recipe.path_length_m else None,  # type: ignore[arg-type]
        ),
        tasks=stats.tasks,
        outcomes=dict(stats.outcomes),
        success_rate=stats.success_rate,
        success_ci95=stats.success_ci95,
        collided_tasks=stats.collided_tasks,
        collision_rate=stats.collision_rate,
        spl_mean=stats.spl_mean,
        arrival_time_s=ArrivalTimes(**stats.arrival_time_s),
        path_ratio_median=stats.path_ratio_median,
        min_clearance_m=stats.min_clearance_m,
        barn_score_mean=barn_score_mean(rows),
        by_difficulty=by_difficulty(rows),
        people=summarize_social(social) if social else None,
        localization=localization_figures(rows),
        world_count=len(per_world) if per_world is not None else None,
        worlds=per_world,
        worst_worlds=worst_worlds(per_world) if per_world is not None else None,
        navigation=navigation_stats(rows),
        wall_time_s=wall_time_s,
        episodes_run=episodes_run,
        episodes_per_s=episodes_run / wall_time_s if episodes_run and wall_time_s > 0 else None,
        workers=backend.workers,
        backend=backend.name,
        expect=sweep.expect,
        expect_met=met,
    )


RERUN_HINT = "give --out another folder"
"""How to get past a results file that belongs to another sweep, when rerunning tasks."""


def selected_tasks(only: Sequence[int] | None, task_count: int) -> tuple[int, ...] | None:
    """The task numbers ``only`` names, sorted and without repeats (None: every task).
    Raises ParameterError for an empty selection or a number outside the sweep."""
    if only is None:
        return None
    chosen = tuple(sorted(set(only)))
    if not chosen:
        raise ParameterError("no task chosen: name at least one task number")
    outside = [number for number in chosen if not 0 <= number < task_count]
    if outside:
        raise ParameterError(f"the sweep has tasks 0 to {task_count - 1}; there is no task {outside[0]}")
    return chosen


def run_sweep(
    sweep: Sweep,
    out_dir: str | Path,
    backend: Backend,
    resume: bool = False,
    video: VideoSpec | None = None,
    progress: Progress | None = None,
    world_progress: WorldProgress | None = None,
    *,
    only: Sequence[int] | None = None,
    video_failed: VideoSpec | None = None,
) -> SweepRun:
    """Run the tasks of ``sweep`` on ``backend`` and write the sweep's files into
    ``out_dir`` (``world_progress`` hears of each world made ready, generated worlds
    written into ``out_dir/worlds/``).

    With ``resume``, tasks already in its results file are not run again. With ``only``
    (task numbers), only those tasks run, each drawn as in the whole sweep: their rows
    replace theirs in the results file and the other tasks' rows stay, the summary
    covering every row the file then holds. With ``video_failed``, every task that did
    not reach its goal and has no video yet is run again with a recorder (its row must
    come out the same, and is not written again).

    Raises SceneError for a bad scene, ScenarioError when the tasks cannot be drawn or
    the results file belongs to another sweep, ParameterError for ``only`` naming no
    task or one outside the sweep, and RobotNavError when a task rerun for its video
    runs differently.
    """
    set_up()  # robot_nav's kernel cache and work clock, before the worlds are made
    folder = Path(out_dir)
    folder.mkdir(parents=True, exist_ok=True)
    worlds, world = prepare_worlds(
        sweep, folder, world_progress, lambda index, built: save_world_map(folder, built, index)
    )
    if world is not None:
        save_world_map(folder, world)
    tasks = [task for prepared in worlds for task in prepared.tasks]
    chosen = selected_tasks(only, len(tasks))
    results_path = folder / RESULTS_FILE
    config = sweep.fingerprint()
    keeps_rows = resume or chosen is not None
    hint = RESUME_HINT if resume else RERUN_HINT
    finished = read_finished(results_path, tasks, config, hint) if keeps_rows else {}
    _write_sorted(results_path, [finished[i] for i in sorted(finished)])
    wanted = set(range(len(tasks)) if chosen is None else chosen)
    skipped = {i for i in finished if i in wanted} if resume else set()

    def request(prepared: SweepWorld, task: Task, spec: VideoSpec | None) -> TaskRequest:
        return TaskRequest(
            sweep,
            task,
            spec,
            folder / "videos",
            prepared.settings if sweep.worlds is not None else None,
            prepared.floor_plan,
        )

    requests = [
        request(prepared, task, video if recorded_here(video, chosen, task.index) else None)
        for prepared in worlds
        for task in prepared.tasks
        if task.index in wanted and task.index not in skipped
    ]
    reached = sum(finished[i].reached for i in skipped)
    done = len(skipped)
    if progress is not None:
        progress(done, len(wanted), reached)
    begin = time.perf_counter()
    with results_path.open("a") as handle:
        for row in backend.run(requests, world):
            handle.write(row.to_json() + "\n")
            handle.flush()
            done += 1
            finished[_task_of(row)] = row
            reached += row.reached
            if progress is not None:
                progress(done, len(wanted), reached)
    wall_time_s = time.perf_counter() - begin
    _write_sorted(results_path, [finished[i] for i in sorted(finished)])
    recorded = {item.task.index for item in requests if item.video is not None}
    if video_failed is not None:
        ran = {item.task.index for item in requests}
        videos = folder / "videos"
        failed = [
            request(prepared, task, video_failed)
            for prepared in worlds
            for task in prepared.tasks
            if task.index in wanted
            and not finished[task.index].reached
            and task.index not in recorded
            and (task.index in ran or not (videos / f"{sweep.task_name(task.index)}.mp4").is_file())
        ]
        for row in backend.run(failed, world):
            _check_rerun(finished[_task_of(row)], row)
        recorded |= {item.task.index for item in failed}
    rows = [finished[i] for i in sorted(finished) if i < len(tasks)]
    summary = summarise(sweep, rows, backend, wall_time_s, len(requests), worlds)
    write_reports(sweep.name, rows, summary, folder, len(worlds) if sweep.worlds is not None else 0)
    return SweepRun(sweep, folder, rows, summary, tuple(sorted(recorded)))


def recorded_here(video: VideoSpec | None, chosen: Sequence[int] | None, index: int) -> bool:
    """Whether task ``index`` is recorded by a sweep run with ``video``: every task named
    (``chosen``, from ``--task`` or ``--only``) whatever ``video.every`` says, else every
    ``every``-th task; none without ``video``."""
    if video is None:
        return False
    return chosen is not None or video.records(index)


def _task_of(row: SweepRow) -> int:
    if row.task is None:
        raise RobotNavError("a backend returned a row without its task number; please report this")
    return row.task


def _check_rerun(first: SweepRow, again: SweepRow) -> None:
    """Raises RobotNavError when a task run again came out other than the first time
    (wall-clock fields aside)."""
    if without_wall_clock(first) != without_wall_clock(again):
        raise RobotNavError(
            f"task {first.task} ran differently when it ran again to record its video; "
            "a sweep's runs must be deterministic: please report this with the sweep file"
        )
