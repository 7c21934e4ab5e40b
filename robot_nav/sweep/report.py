"""Reports of sweeps: Markdown tables of their summaries (the figures are in
:mod:`robot_nav.sweep.figures`, the shared table and colour helpers in
:mod:`robot_nav.report`; both stay importable from here)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from robot_nav.people import SocialSummary
from robot_nav.report.colours import (
    CELL_COLOURS,
    COLLISION_COLOUR,
    DPI,
    OUTCOME_COLOURS,
    UNMAPPED_COLOUR,
    map_image,
    unmapped_cells,
)
from robot_nav.report.tables import NONE as _NONE
from robot_nav.report.tables import interval as _interval
from robot_nav.report.tables import markdown_table
from robot_nav.report.tables import number as _num
from robot_nav.report.tables import percent as _percent
from robot_nav.sweep.figures import outcomes_figure, trajectories_figure, worlds_figure
from robot_nav.sweep.metrics import OUTCOMES
from robot_nav.sweep.settings import SweepExpect
from robot_nav.sweep.summary import ArrivalTimes, GroupFigures, NavigationFigures, SweepSummary, as_summary

__all__ = [
    "CELL_COLOURS",
    "COLLISION_COLOUR",
    "DPI",
    "OUTCOME_COLOURS",
    "UNMAPPED_COLOUR",
    "map_image",
    "markdown_table",
    "outcomes_figure",
    "summary_table",
    "sweeps_table",
    "trajectories_figure",
    "unmapped_cells",
    "worlds_figure",
]


def _expectation(expect: SweepExpect) -> str:
    parts = []
    if expect.min_success is not None:
        parts.append(f"success ≥ {100.0 * float(expect.min_success):.1f} %")
    if expect.max_collisions is not None:
        parts.append(f"collided tasks ≤ {int(expect.max_collisions)}")
    return ", ".join(parts) if parts else "none"


def _met(summary: SweepSummary) -> str:
    if summary.expect is None:
        return _NONE
    return "yes" if summary.expect_met else "NO"


def _navigation_rows(navigation: NavigationFigures | None) -> list[tuple[str, str]]:
    if navigation is None or navigation.replans_mean is None:
        return []
    return [
        ("replans per task (mean)", _num(navigation.replans_mean, 1)),
        ("recoveries (tasks with one)", f"{navigation.recoveries} ({navigation.tasks_with_recoveries})"),
    ]


def _people_rows(people: SocialSummary | None) -> list[tuple[str, str]]:
    """The social figures of a sweep among people; none for a sweep without people."""
    if people is None:
        return []

    def pair(first: float, second: float, digits: int, unit: str) -> str:
        return f"{_num(first, digits)} / {_num(second, digits)}{unit}"

    def share(fraction: float) -> str:
        return _percent(fraction if math.isfinite(fraction) else None)

    contacts = (
        f"{people.robot_caused_contacts} / {people.person_caused_contacts}"
        f" (in {share(people.robot_contact_task_fraction)} %"
        f" / {share(people.person_contact_task_fraction)} % of tasks)"
    )
    p = people
    return [
        ("people contacts robot / person-caused", contacts),
        ("people min distance mean / min", pair(p.mean_min_distance_m, p.min_min_distance_m, 2, " m")),
        ("people intimate time mean / max", pair(p.mean_intimate_time_s, p.max_intimate_time_s, 1, " s")),
        ("people personal time mean / max", pair(p.mean_personal_time_s, p.max_personal_time_s, 1, " s")),
        (
            "people time to collision mean / min",
            pair(p.mean_min_time_to_collision_s, p.min_min_time_to_collision_s, 2, " s"),
        ),
        (
            "path irregularity mean / max",
            pair(p.mean_path_irregularity_rad_per_m, p.max_path_irregularity_rad_per_m, 2, " rad/m"),
        ),
        ("jerk RMS mean / max", pair(p.mean_jerk_rms_mps3, p.max_jerk_rms_mps3, 1, " m/s³")),
    ]


def _outcome_names(outcomes: Mapping[str, Any]) -> list[str]:
    return [*OUTCOMES, *(name for name in outcomes if name not in OUTCOMES)]


def _difficulty_rows(terciles: Mapping[str, GroupFigures] | None) -> list[tuple[str, str]]:
    """Success and SPL per difficulty tercile (see :mod:`robot_nav.sweep.breakdown`)."""
    if not terciles:
        return []
    return [
        (
            f"{name} third by difficulty",
            f"{_percent(group.success_rate)} % of {group.tasks}, SPL {_num(group.spl_mean, 3)}",
        )
        for name, group in terciles.items()
    ]


def _world_rows(summary: SweepSummary) -> list[tuple[str, str]]:
    """The worlds of a sweep over many, and the worst of them."""
    if summary.world_count is None:
        return []
    per_world = {world.world: world for world in summary.worlds or ()}
    worst = [
        f"{index} ({_percent(per_world[index].figures.success_rate)} %)"
        for index in summary.worst_worlds or ()
        if index in per_world
    ]
    return [
        ("worlds", str(summary.world_count)),
        ("worst worlds", ", ".join(worst) or "none failed a task"),
    ]


def _stack_rows(stack: Mapping[str, Any] | None, overrides: Sequence[str] | None) -> list[tuple[str, str]]:
    """The rows naming the stack a sweep ran and the ``--set`` overrides it was read with."""
    if not stack:
        return []
    planner, controller = stack["planner"], stack["controller"]
    heuristic = f" ({planner['heuristic']})" if planner.get("heuristic") else ""
    speed = controller.get("top_speed_mps")
    rows = [
        ("planner", f"{planner['method']}{heuristic}, cost_weight {_num(planner.get('cost_weight'), 2)}"),
        ("controller", f"{controller['type']}" + (f" at {speed:g} m/s" if speed is not None else "")),
        ("navigation", str(stack.get("navigation", _NONE))),
        ("robot", Path(str(stack.get("robot", _NONE))).name),
    ]
    if overrides:
        rows.append(("--set", ", ".join(overrides)))
    return rows


def _text(value: object) -> str:
    return _NONE if value is None else str(value)


def _counted(summary: SweepSummary) -> tuple[int, Mapping[str, int]]:
    """The summary's task count and outcome counts. Raises KeyError when it lacks one."""
    if summary.tasks is None or summary.outcomes is None:
        raise KeyError("tasks" if summary.tasks is None else "outcomes")
    return int(summary.tasks), summary.outcomes


def summary_table(name: str, summary: SweepSummary | Mapping[str, Any]) -> str:
    """A two-column Markdown table (``metric | value``) of one sweep's summary (a
    :class:`~robot_nav.sweep.summary.SweepSummary` or a summary.json object).

    Lists the sweep's name, the number of tasks, the success rate with its 95 % Wilson
    interval as percentages (``97.5 % [94.3, 98.9]``), every outcome's count, the
    collision rate and the number of tasks with a collision, the mean SPL, the mean,
    median and 95th-percentile arrival time, episodes per second, wall time, workers,
    backend and seed; for a sweep among people (``summary.people``), the robot- and
    person-caused contacts and the means and extremes of the social metrics; when
    ``summary.expect`` is not None, the expectation and whether it was met. Missing or
    None values show as ``–``.

    Raises KeyError if ``summary`` lacks ``tasks`` or ``outcomes``.
    """
    summary = as_summary(summary)
    tasks, outcomes = _counted(summary)
    arrival = summary.arrival_time_s or ArrivalTimes()
    success = f"{_percent(summary.success_rate)} % {_interval(summary.success_ci95)}"
    collided = summary.collided_tasks
    collisions = f"{_percent(summary.collision_rate)} %"
    if collided is not None:
        collisions += f" ({int(collided)} {'task' if int(collided) == 1 else 'tasks'})"
    arrival_text = " / ".join(_num(value, 2) for value in (arrival.mean, arrival.median, arrival.p95))
    rows: list[tuple[str, str]] = [
        ("sweep", name),
        ("tasks", str(tasks)),
        ("success (95 % CI)", success),
        *((f"outcome {o}", str(int(outcomes.get(o, 0)))) for o in _outcome_names(outcomes)),
        ("collision rate", collisions),
        ("mean SPL", _num(summary.spl_mean, 3)),
        ("mean BARN score", _num(summary.barn_score_mean, 3)),
        *_difficulty_rows(summary.by_difficulty),
        *_world_rows(summary),
        ("arrival mean / median / p95", f"{arrival_text} s"),
        *_navigation_rows(summary.navigation),
        *_people_rows(summary.people),
        ("episodes/s", _num(summary.episodes_per_s, 2)),
        ("wall time", f"{_num(summary.wall_time_s, 1)} s"),
        ("workers", _text(summary.workers)),
        ("backend", _text(summary.backend)),
        ("seed", _text(summary.seed)),
        *_stack_rows(summary.stack, summary.overrides),
    ]
    if summary.expect is not None:
        rows.append(("expectation", _expectation(summary.expect)))
        rows.append(("expectation met", _met(summary)))
    return markdown_table(("metric", "value"), rows, (False, False))


def sweeps_table(summaries: Sequence[tuple[str, SweepSummary | Mapping[str, Any]]]) -> str:
    """A Markdown table with one row per ``(name, summary)`` (a summary or a summary.json
    object): sweep, tasks, success %, CI95 (percent), collisions (tasks with a
    collision), timeouts, no_path, SPL, arrival median in seconds, mean replans per task
    and recoveries in all (``–`` for rows run before navigation was logged), episodes
    per second and whether the expectation was met (``–`` when the sweep had none).

    Raises KeyError if a summary lacks ``tasks`` or ``outcomes``.
    """
    header = (
        "sweep",
        "tasks",
        "success %",
        "CI95",
        "collisions",
        "timeouts",
        "no_path",
        "SPL",
        "arrival median s",
        "replans/task",
        "recoveries",
        "eps/s",
        "expect met",
    )
    rows = []
    for name, given in summaries:
        summary = as_summary(given)
        tasks, outcomes = _counted(summary)
        collided = summary.collided_tasks
        navigation = summary.navigation
        rows.append(
            (
                name,
                str(tasks),
                _percent(summary.success_rate),
                _interval(summary.success_ci95),
                str(int(collided if collided is not None else outcomes.get("collision", 0))),
                str(int(outcomes.get("timeout", 0))),
                str(int(outcomes.get("no_path", 0))),
                _num(summary.spl_mean, 3),
                _num((summary.arrival_time_s or ArrivalTimes()).median, 2),
                _num(navigation.replans_mean if navigation else None, 1),
                str(navigation.recoveries) if navigation else _NONE,
                _num(summary.episodes_per_s, 2),
                _met(summary),
            )
        )
    right = (False, *([True] * (len(header) - 2)), False)
    return markdown_table(header, rows, right)
