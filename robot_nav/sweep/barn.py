"""BARN in a sweep: each world's one task and scene (:func:`barn_tasks`, called when the
sweep's worlds are made ready) and BARN's report of the rows (:func:`barn_report`):
success, collision and timeout rates, the mean time and the mean BARN score, as BARN's
``report_test.py`` sums them up, beside robot_nav's own report.

BARN's clock starts when the robot has moved 0.1 m; robot_nav's ``arrival_time_s``
counts from the start of the episode, so a time here includes the moment before the
robot moves (a fraction of a second).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robot_nav.benchmarks.barn import BarnRules, BarnWorld
from robot_nav.benchmarks.barn_scene import write_barn_scene
from robot_nav.benchmarks.barn_worlds import BarnWorlds
from robot_nav.errors import ParameterError
from robot_nav.outcomes import Outcome
from robot_nav.report.tables import markdown_table
from robot_nav.settings import WorldSettings
from robot_nav.sweep.settings import Sweep, Task


def barn_world(worlds: BarnWorlds, index: int) -> BarnWorld:
    """The BARN world of sweep world ``index`` (:meth:`BarnWorlds.world`). Raises
    MapFormatError for a bad file and ParameterError for a world the file lacks."""
    return worlds.world(index)


def barn_tasks(sweep: Sweep, worlds: BarnWorlds, index: int, settings: WorldSettings) -> tuple[Task, ...]:
    """Write the scene of sweep world ``index`` to ``settings.scene`` and return its one
    task, BARN's (task number ``index``). Raises ParameterError for ``tasks.count`` other
    than 1."""
    if sweep.tasks.count != 1:
        raise ParameterError(
            f"BARN's worlds have one task each (BARN's start and goal), got {sweep.tasks.count}",
            key="tasks.count",
        )
    write_barn_scene(barn_world(worlds, index), settings.scene, worlds.mapped)
    rules = BarnRules()
    return (Task(index, rules.start, rules.goal_xy_m, world=index),)


@dataclass(frozen=True)
class BarnReport:
    """BARN's figures of a sweep's rows: ``runs``, the fractions of them that succeeded,
    collided, timed out or ended otherwise (no path, an error), the mean time of the
    successful runs (None without one) and the mean BARN score (0 for a failure);
    ``failed`` the BARN worlds of each other outcome."""

    runs: int
    success: float
    collision: float
    timeout: float
    other: float
    mean_time_s: float | None
    mean_score: float
    failed: dict[str, list[int]] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict."""
        return {
            "runs": self.runs,
            "success": self.success,
            "collision": self.collision,
            "timeout": self.timeout,
            "other": self.other,
            "mean_time_s": self.mean_time_s,
            "mean_barn_score": self.mean_score,
            "failed": self.failed,
        }


def barn_report(
    sweep: Sweep, rows: Sequence[Mapping[str, Any]], rules: BarnRules | None = None
) -> BarnReport | None:
    """BARN's report of a sweep over BARN's worlds (None for another sweep or no rows):
    each row's score is ``rules.score`` (None: BARN's rules with the sweep's
    ``barn_score`` parameters, by default BARN's: reference speed 2 m/s, clipped at 2 and
    8 x optimal) of its world's shortest path (BARN's own) and its arrival time."""
    worlds = sweep.worlds
    if not isinstance(worlds, BarnWorlds) or not rows:
        return None
    rules = rules or sweep_rules(sweep)
    scores, times, failed = [], [], {}
    counts = dict.fromkeys(("reached", "collision", "timeout", "other"), 0)
    for row in rows:
        world = barn_world(worlds, int(row["world"]))
        outcome = str(row["outcome"])
        reached = outcome == Outcome.REACHED
        if reached:
            scores.append(rules.score(True, world.optimal_path_m(rules), row.get("arrival_time_s")))
            times.append(float(row["arrival_time_s"]))
        else:
            scores.append(0.0)  # a failure scores nothing (its world may have no path)
            failed.setdefault(outcome, []).append(world.index)
        counts[outcome if outcome in counts else "other"] += 1
    runs = len(rows)
    return BarnReport(
        runs=runs,
        success=counts["reached"] / runs,
        collision=counts["collision"] / runs,
        timeout=counts["timeout"] / runs,
        other=counts["other"] / runs,
        mean_time_s=math.fsum(times) / len(times) if times else None,
        mean_score=math.fsum(scores) / runs,
        failed={outcome: sorted(found) for outcome, found in sorted(failed.items())},
    )


def sweep_rules(sweep: Sweep) -> BarnRules:
    """BARN's rules scored with the sweep's ``barn_score`` parameters (BARN's where it
    names none)."""
    return BarnRules().with_score(sweep.episode.barn_score)


def barn_report_table(name: str, report: BarnReport, rules: BarnRules | None = None) -> str:
    """BARN's report as a Markdown table, with the worlds of each failure below it."""
    rules = rules or BarnRules()
    time = "-" if report.mean_time_s is None else f"{report.mean_time_s:.2f} s"
    lines = [
        f"BARN report of {name} (score: optimal time over {rules.reference_speed_mps:g} m/s, "
        f"clipped at {rules.min_factor:g} and {rules.max_factor:g} x optimal)",
        "",
        markdown_table(
            ["runs", "success", "collision", "timeout", "other", "mean time", "mean BARN score"],
            [
                [
                    str(report.runs),
                    f"{100 * report.success:.1f} %",
                    f"{100 * report.collision:.1f} %",
                    f"{100 * report.timeout:.1f} %",
                    f"{100 * report.other:.1f} %",
                    time,
                    f"{report.mean_score:.4f}",
                ]
            ],
            [True] * 7,
        ),
    ]
    for outcome, indices in report.failed.items():
        lines.append(f"{outcome} in {len(indices)} BARN worlds: {', '.join(str(i) for i in indices)}")
    return "\n".join(lines)


BARN_REPORT_FILE = "barn_report.json"
"""The file of BARN's report in a BARN sweep's output folder."""


def barn_report_text(sweep: Sweep, rows: Sequence[Mapping[str, Any]], folder: Path | None = None) -> str:
    """BARN's report table of a sweep over BARN's worlds, written as JSON into
    ``folder`` (:data:`BARN_REPORT_FILE`) when one is given; "" for another sweep."""
    report = barn_report(sweep, rows)
    if report is None:
        return ""
    if folder is not None:
        (Path(folder) / BARN_REPORT_FILE).write_text(json.dumps(report.to_dict(), indent=1) + "\n")
    return barn_report_table(sweep.name, report, sweep_rules(sweep))
