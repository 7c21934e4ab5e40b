"""A sweep's results broken down: by the tasks' difficulty, by world, and the BARN score.

Difficulty terciles: a task's difficulty is the mean, over BARN's five metrics along its
shortest path (``difficulty`` of the row, :mod:`robot_nav.metrics.difficulty`), of its
percentile rank among the sweep's tasks, each metric turned so that higher is harder
(less clearance, less visibility, more dispersion, a narrower characteristic dimension,
more tortuosity); the sweep's tasks are split into thirds by it (``easy``, ``medium``,
``hard``), ties kept together by rank order. A sweep-relative measure: it orders the
tasks of one sweep, it does not compare sweeps.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from robot_nav.records import SweepRow, sweep_rows
from robot_nav.sweep.metrics import wilson_interval
from robot_nav.sweep.summary import GroupFigures, WorldFigures

HARDER_WHEN_HIGHER = {
    "closest_obstacle_m": False,
    "visibility_m": False,
    "dispersion": True,
    "characteristic_dimension_m": False,
    "tortuosity": True,
}
"""BARN's metrics and whether a higher value makes a task harder."""
TERCILES = ("easy", "medium", "hard")
WORST_WORLDS = 6
"""How many of the worst worlds a summary lists."""


Rows = Sequence[SweepRow | Mapping[str, Any]]
"""A sweep's rows: records, or results.jsonl lines' objects."""


def group_figures(rows: Sequence[SweepRow]) -> GroupFigures:
    """Tasks, success with its Wilson interval, mean SPL and mean BARN score of rows."""
    reached = sum(row.reached for row in rows)
    scores = [row.barn_score for row in rows if row.barn_score is not None]
    return GroupFigures(
        tasks=len(rows),
        success_rate=reached / len(rows) if rows else 0.0,
        success_ci95=wilson_interval(reached, len(rows)),
        spl_mean=float(np.mean([row.spl for row in rows])) if rows else 0.0,
        barn_score_mean=float(np.mean(scores)) if scores else None,
    )


def difficulty_scores(rows: Rows) -> np.ndarray:
    """Each row's difficulty (see the module docstring), in [0, 1]; NaN for a row without
    difficulty metrics."""
    rows = sweep_rows(rows)
    scores = np.full(len(rows), np.nan)
    known = [i for i, row in enumerate(rows) if isinstance(row.difficulty, dict)]
    if not known:
        return scores
    ranks = []
    for metric, harder_high in HARDER_WHEN_HIGHER.items():
        values = np.array(
            [rows[i].difficulty.get(metric) for i in known],
            dtype=float,  # type: ignore[union-attr]
        )  # None (an infinite distance) becomes NaN: the easiest
        values = np.where(np.isnan(values), -np.inf if harder_high else np.inf, values)
        order = values if harder_high else -values
        ranks.append(np.argsort(np.argsort(order, kind="stable"), kind="stable") / max(1, len(known) - 1))
    scores[known] = np.mean(ranks, axis=0)
    return scores


def by_difficulty(rows: Rows) -> dict[str, GroupFigures] | None:
    """Success, SPL and BARN score per difficulty tercile (None without difficulty)."""
    rows = sweep_rows(rows)
    scores = difficulty_scores(rows)
    known = np.flatnonzero(~np.isnan(scores))
    if len(known) < len(TERCILES):
        return None
    ordered = known[np.argsort(scores[known], kind="stable")]
    thirds = np.array_split(ordered, len(TERCILES))
    return {name: group_figures([rows[i] for i in part]) for name, part in zip(TERCILES, thirds, strict=True)}


def by_world(rows: Rows, worlds: Sequence[Mapping[str, Any]]) -> tuple[WorldFigures, ...]:
    """Each world's description (``worlds``, from the sweep's world list: ``world``, its
    index, and the rest) with the figures of its rows."""
    grouped: dict[int, list[SweepRow]] = {}
    for row in sweep_rows(rows):
        grouped.setdefault(int(row.world or 0), []).append(row)
    return tuple(
        WorldFigures(
            int(world["world"]),
            {key: value for key, value in world.items() if key != "world"},
            group_figures(grouped.get(int(world["world"]), [])),
        )
        for world in worlds
    )


def worst_worlds(per_world: Sequence[WorldFigures], count: int = WORST_WORLDS) -> tuple[int, ...]:
    """The ``count`` worlds of lowest success (ties: lower SPL first, then lower index)
    that failed at least one task."""
    failing = [w for w in per_world if w.figures.tasks and (w.figures.success_rate or 0.0) < 1.0]
    ranked = sorted(failing, key=lambda w: (w.figures.success_rate, w.figures.spl_mean, w.world))
    return tuple(w.world for w in ranked[:count])


def barn_score_mean(rows: Rows) -> float | None:
    """The mean BARN score of the rows that have one (None when none has)."""
    return group_figures(sweep_rows(rows)).barn_score_mean
