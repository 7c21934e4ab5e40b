"""Reports of sweeps: Markdown tables of their summaries (the figures are in
:mod:`robot_nav.sweep.figures`, the shared table and colour helpers in
:mod:`robot_nav.report`; both stay importable from here)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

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


def _expectation(expect: Mapping[str, Any]) -> str:
    parts = []
    if expect.get("min_success") is not None:
        parts.append(f"success ≥ {100.0 * float(expect['min_success']):.1f} %")
    if expect.get("max_collisions") is not None:
        parts.append(f"collided tasks ≤ {int(expect['max_collisions'])}")
    return ", ".join(parts) if parts else "none"


def _met(summary: Mapping[str, Any]) -> str:
    if summary.get("expect") is None:
        return _NONE
    return "yes" if summary.get("expect_met") else "NO"


def _navigation_rows(navigation: Any) -> list[tuple[str, str]]:
    if not isinstance(navigation, dict) or navigation.get("replans_mean") is None:
        return []
    return [
        ("replans per task (mean)", _num(navigation["replans_mean"], 1)),
        (
            "recoveries (tasks with one)",
            f"{navigation['recoveries']} ({navigation['tasks_with_recoveries']})",
        ),
    ]


def _people_rows(people: Any) -> list[tuple[str, str]]:
    """The social figures of a sweep among people (:class:`robot_nav.people.SocialSummary`
    as summary.json holds it); none for a sweep without people."""
    if not isinstance(people, dict):
        return []

    def pair(first: str, second: str, digits: int, unit: str) -> str:
        return f"{_num(people.get(first), digits)} / {_num(people.get(second), digits)}{unit}"

    contacts = (
        f"{people.get('robot_caused_contacts', _NONE)} / {people.get('person_caused_contacts', _NONE)}"
        f" (in {_percent(people.get('robot_contact_task_fraction'))} %"
        f" / {_percent(people.get('person_contact_task_fraction'))} % of tasks)"
    )
    return [
        ("people contacts robot / person-caused", contacts),
        ("people min distance mean / min", pair("mean_min_distance_m", "min_min_distance_m", 2, " m")),
        ("people intimate time mean / max", pair("mean_intimate_time_s", "max_intimate_time_s", 1, " s")),
        ("people personal time mean / max", pair("mean_personal_time_s", "max_personal_time_s", 1, " s")),
        (
            "people time to collision mean / min",
            pair("mean_min_time_to_collision_s", "min_min_time_to_collision_s", 2, " s"),
        ),
        (
            "path irregularity mean / max",
            pair("mean_path_irregularity_rad_per_m", "max_path_irregularity_rad_per_m", 2, " rad/m"),
        ),
        ("jerk RMS mean / max", pair("mean_jerk_rms_mps3", "max_jerk_rms_mps3", 1, " m/s³")),
    ]


def _outcome_names(outcomes: Mapping[str, Any]) -> list[str]:
    return [*OUTCOMES, *(name for name in outcomes if name not in OUTCOMES)]


def _difficulty_rows(terciles: Mapping[str, Any] | None) -> list[tuple[str, str]]:
    """Success and SPL per difficulty tercile (see :mod:`robot_nav.sweep.breakdown`)."""
    if not terciles:
        return []
    return [
        (
            f"{name} third by difficulty",
            f"{_percent(group['success_rate'])} % of {group['tasks']}, SPL {_num(group['spl_mean'], 3)}",
        )
        for name, group in terciles.items()
    ]


def _world_rows(summary: Mapping[str, Any]) -> list[tuple[str, str]]:
    """The worlds of a sweep over many, and the worst of them."""
    if summary.get("world_count") is None:
        return []
    per_world = {int(world["world"]): world for world in summary.get("worlds") or ()}
    worst = [
        f"{index} ({_percent(per_world[index]['success_rate'])} %)"
        for index in summary.get("worst_worlds") or ()
        if index in per_world
    ]
    return [
        ("worlds", str(summary["world_count"])),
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


def summary_table(name: str, summary: Mapping[str, Any]) -> str:
    """A two-column Markdown table (``metric | value``) of one sweep's summary.json.

    Lists the sweep's name, the number of tasks, the success rate with its 95 % Wilson
    interval as percentages (``97.5 % [94.3, 98.9]``), every outcome's count, the
    collision rate and the number of tasks with a collision, the mean SPL, the mean,
    median and 95th-percentile arrival time, episodes per second, wall time, workers,
    backend and seed; for a sweep among people (``summary["people"]``), the robot- and
    person-caused contacts and the means and extremes of the social metrics; when
    ``summary["expect"]`` is not None, the expectation and whether it was met. Missing or
    None values show as ``–``.

    Raises KeyError if ``summary`` lacks ``tasks`` or ``outcomes``.
    """
    outcomes: Mapping[str, Any] = summary["outcomes"]
    arrival: Mapping[str, Any] = summary.get("arrival_time_s") or {}
    success = f"{_percent(summary.get('success_rate'))} % {_interval(summary.get('success_ci95'))}"
    collided = summary.get("collided_tasks")
    collisions = f"{_percent(summary.get('collision_rate'))} %"
    if collided is not None:
        collisions += f" ({int(collided)} {'task' if int(collided) == 1 else 'tasks'})"
    arrival_text = " / ".join(_num(arrival.get(k), 2) for k in ("mean", "median", "p95"))
    rows: list[tuple[str, str]] = [
        ("sweep", name),
        ("tasks", str(int(summary["tasks"]))),
        ("success (95 % CI)", success),
        *((f"outcome {o}", str(int(outcomes.get(o, 0)))) for o in _outcome_names(outcomes)),
        ("collision rate", collisions),
        ("mean SPL", _num(summary.get("spl_mean"), 3)),
        ("mean BARN score", _num(summary.get("barn_score_mean"), 3)),
        *_difficulty_rows(summary.get("by_difficulty")),
        *_world_rows(summary),
        ("arrival mean / median / p95", f"{arrival_text} s"),
        *_navigation_rows(summary.get("navigation")),
        *_people_rows(summary.get("people")),
        ("episodes/s", _num(summary.get("episodes_per_s"), 2)),
        ("wall time", f"{_num(summary.get('wall_time_s'), 1)} s"),
        ("workers", str(summary.get("workers", _NONE))),
        ("backend", str(summary.get("backend", _NONE))),
        ("seed", str(summary.get("seed", _NONE))),
        *_stack_rows(summary.get("stack"), summary.get("overrides")),
    ]
    expect = summary.get("expect")
    if expect is not None:
        rows.append(("expectation", _expectation(expect)))
        rows.append(("expectation met", _met(summary)))
    return markdown_table(("metric", "value"), rows, (False, False))


def sweeps_table(summaries: Sequence[tuple[str, Mapping[str, Any]]]) -> str:
    """A Markdown table with one row per ``(name, summary)``: sweep, tasks, success %,
    CI95 (percent), collisions (tasks with a collision), timeouts, no_path, SPL, arrival
    median in seconds, mean replans per task and recoveries in all (``–`` for rows run
    before navigation was logged), episodes per second and whether the expectation was
    met (``–`` when the sweep had none).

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
    for name, summary in summaries:
        outcomes = summary["outcomes"]
        collided = summary.get("collided_tasks", outcomes.get("collision", 0))
        arrival = summary.get("arrival_time_s") or {}
        navigation = summary.get("navigation") or {}
        rows.append(
            (
                name,
                str(int(summary["tasks"])),
                _percent(summary.get("success_rate")),
                _interval(summary.get("success_ci95")),
                str(int(collided)),
                str(int(outcomes.get("timeout", 0))),
                str(int(outcomes.get("no_path", 0))),
                _num(summary.get("spl_mean"), 3),
                _num(arrival.get("median"), 2),
                _num(navigation.get("replans_mean"), 1),
                str(navigation.get("recoveries", _NONE)),
                _num(summary.get("episodes_per_s"), 2),
                _met(summary),
            )
        )
    right = (False, *([True] * (len(header) - 2)), False)
    return markdown_table(header, rows, right)
