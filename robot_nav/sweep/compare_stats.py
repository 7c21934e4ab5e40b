"""The statistics of a paired comparison: stack B against stack A on the same tasks.

:func:`compare_outputs` computes a :class:`PairedComparison` from two loaded outputs
(:mod:`robot_nav.sweep.compare_load`): each stack's success with its Wilson interval, the
exact McNemar test on the paired outcomes, the outcome transitions, the paired differences
(B - A) of SPL, arrival time and path length over the tasks both reached with bootstrap
intervals, and the tasks that changed outcome.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robot_nav.errors import ParameterError
from robot_nav.records import SweepRow
from robot_nav.sweep.compare_load import SweepOutput, check_same_tasks, load_sweep_output
from robot_nav.sweep.metrics import wilson_interval
from robot_nav.sweep.paired import (
    BootstrapInterval,
    Transitions,
    bootstrap_mean_interval,
    discordant_pairs,
    mcnemar_exact_p,
    outcome_transitions,
)

ALPHA = 0.05
"""The default significance level of the verdict on success."""


def p_text(p: float) -> str:
    """A p-value as tables and the verdict write it (two significant digits below 0.001)."""
    return f"{p:.2g}" if p < 0.001 else f"{p:.3f}"


@dataclass(frozen=True)
class PairedMetric:
    """A per-task figure compared over the tasks both stacks reached: the row ``key``
    it is read from, its name in tables (``label``) and its ``unit`` ("" for none)."""

    key: str
    row_key: str
    label: str
    unit: str
    digits: int


PAIRED_METRICS: tuple[PairedMetric, ...] = (
    PairedMetric("spl", "spl", "SPL", "", 3),
    PairedMetric("arrival_time_s", "arrival_time_s", "arrival time", "s", 2),
    PairedMetric("path_length_m", "distance_travelled_m", "path length", "m", 2),
)
"""The paired differences of a comparison, in the order tables list them."""


@dataclass(frozen=True)
class PairedDifference:
    """One :class:`PairedMetric` over the tasks both stacks reached: the ``tasks``, the
    values of A and of B task by task, and the bootstrap ``interval`` of the mean
    difference B - A (None when no task was reached by both)."""

    metric: PairedMetric
    tasks: tuple[int, ...]
    values_a: tuple[float, ...]
    values_b: tuple[float, ...]
    interval: BootstrapInterval | None

    @property
    def mean_a(self) -> float | None:
        """A's mean over :attr:`tasks` (None when there are none)."""
        return math.fsum(self.values_a) / len(self.values_a) if self.values_a else None

    @property
    def mean_b(self) -> float | None:
        """B's mean over :attr:`tasks` (None when there are none)."""
        return math.fsum(self.values_b) / len(self.values_b) if self.values_b else None

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict: the unit, the task count, both means and the difference
        (``mean``, ``lower``, ``upper`` and the bootstrap's settings; None without tasks)."""
        return {
            "unit": self.metric.unit,
            "tasks": len(self.tasks),
            "mean_a": self.mean_a,
            "mean_b": self.mean_b,
            "difference": self.interval.to_dict() if self.interval is not None else None,
        }


@dataclass(frozen=True)
class ChangedTask:
    """A task whose outcome differs between A and B, with its start ``[x, y, yaw]`` and
    goal ``[x, y]`` (metres, radians) so it can be rerun."""

    task: int
    outcome_a: str
    outcome_b: str
    start: tuple[float, ...]
    goal: tuple[float, ...]

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict: ``task``, ``a``, ``b`` (the outcomes), ``start``, ``goal``."""
        return {
            "task": self.task,
            "a": self.outcome_a,
            "b": self.outcome_b,
            "start": list(self.start),
            "goal": list(self.goal),
        }


@dataclass(frozen=True)
class PairedComparison:
    """Stack B against stack A on the same ``tasks``.

    ``success_a``/``success_b`` are the shares of tasks reached and ``success_a_ci95`` /
    ``success_b_ci95`` their 95 % Wilson intervals; ``only_a_reached`` and
    ``only_b_reached`` are the discordant pairs and ``mcnemar_p`` the exact McNemar
    p-value from them; ``transitions`` counts outcome A -> outcome B; ``differences``
    holds one :class:`PairedDifference` per :data:`PAIRED_METRICS`; ``changed_tasks`` the
    tasks whose outcome differs, by task; ``stack_a``/``stack_b`` what describes each
    stack (:meth:`SweepOutput.stack`); ``alpha`` the significance level of the verdict.
    """

    folder_a: Path
    folder_b: Path
    sweep: str
    tasks: int
    reached_a: int
    reached_b: int
    success_a: float
    success_b: float
    success_a_ci95: tuple[float, float]
    success_b_ci95: tuple[float, float]
    only_a_reached: int
    only_b_reached: int
    mcnemar_p: float
    transitions: Transitions
    differences: tuple[PairedDifference, ...]
    changed_tasks: tuple[ChangedTask, ...]
    stack_a: Mapping[str, Any]
    stack_b: Mapping[str, Any]
    alpha: float = ALPHA

    @property
    def b_significantly_worse(self) -> bool:
        """B reaches fewer tasks than A and McNemar's p-value is below :attr:`alpha`."""
        return self.mcnemar_p < self.alpha and self.success_b < self.success_a

    @property
    def b_significantly_better(self) -> bool:
        """B reaches more tasks than A and McNemar's p-value is below :attr:`alpha`."""
        return self.mcnemar_p < self.alpha and self.success_b > self.success_a

    @property
    def verdict(self) -> str:
        """One sentence on success: B significantly worse, better, or neither."""
        p = f"McNemar p = {p_text(self.mcnemar_p)}"
        if self.b_significantly_worse:
            return f"B is significantly worse than A on success ({p} < alpha {self.alpha:g})"
        if self.b_significantly_better:
            return f"B is significantly better than A on success ({p} < alpha {self.alpha:g})"
        return f"no significant difference in success ({p}, alpha {self.alpha:g})"

    def difference(self, key: str) -> PairedDifference:
        """The paired difference of the metric ``key`` (``spl``, ``arrival_time_s`` or
        ``path_length_m``). Raises ParameterError for another key."""
        for difference in self.differences:
            if difference.metric.key == key:
                return difference
        known = ", ".join(d.metric.key for d in self.differences)
        raise ParameterError(f"no paired difference {key!r}; the comparison has {known}")

    def to_dict(self) -> dict[str, Any]:
        """The compare.json content (plain dicts, lists, numbers, strings, booleans)."""
        return {
            "sweep": self.sweep,
            "tasks": self.tasks,
            "a": dict(self.stack_a),
            "b": dict(self.stack_b),
            "reached_a": self.reached_a,
            "reached_b": self.reached_b,
            "success_a": self.success_a,
            "success_b": self.success_b,
            "success_a_ci95": list(self.success_a_ci95),
            "success_b_ci95": list(self.success_b_ci95),
            "only_a_reached": self.only_a_reached,
            "only_b_reached": self.only_b_reached,
            "mcnemar_p": self.mcnemar_p,
            "alpha": self.alpha,
            "b_significantly_worse": self.b_significantly_worse,
            "b_significantly_better": self.b_significantly_better,
            "verdict": self.verdict,
            "transitions": self.transitions.to_dict(),
            "differences": {d.metric.key: d.to_dict() for d in self.differences},
            "changed_tasks": [task.to_dict() for task in self.changed_tasks],
        }


def _check_alpha(alpha: float) -> float:
    if isinstance(alpha, bool) or not isinstance(alpha, (int, float)) or not (0.0 < alpha < 1.0):
        raise ParameterError(f"alpha must lie strictly between 0 and 1 (e.g. --alpha 0.05), got {alpha!r}")
    return float(alpha)


def _paired_difference(
    metric: PairedMetric, rows_a: Sequence[SweepRow], rows_b: Sequence[SweepRow]
) -> PairedDifference:
    tasks, values_a, values_b = [], [], []
    for row_a, row_b in zip(rows_a, rows_b, strict=True):
        if not (row_a.reached and row_b.reached):
            continue
        value_a, value_b = getattr(row_a, metric.row_key), getattr(row_b, metric.row_key)
        if value_a is None or value_b is None:
            continue
        tasks.append(int(row_a.task))  # type: ignore[arg-type]
        values_a.append(float(value_a))
        values_b.append(float(value_b))
    interval = None
    if tasks:
        differences = [b - a for a, b in zip(values_a, values_b, strict=True)]
        interval = bootstrap_mean_interval(differences)
    return PairedDifference(metric, tuple(tasks), tuple(values_a), tuple(values_b), interval)


def compare_outputs(a: SweepOutput, b: SweepOutput, alpha: float = ALPHA) -> PairedComparison:
    """The :class:`PairedComparison` of B against A (differences are B - A).

    Raises ScenarioError when they did not run the same tasks (:func:`check_same_tasks`)
    and ParameterError for an ``alpha`` not strictly between 0 and 1.
    """
    alpha = _check_alpha(alpha)
    check_same_tasks(a, b)
    tasks = len(a.rows)
    reached_a = [row.reached for row in a.rows]
    reached_b = [row.reached for row in b.rows]
    only_a, only_b = discordant_pairs(reached_a, reached_b)
    changed = tuple(
        ChangedTask(
            int(row_a.task),  # type: ignore[arg-type]
            str(row_a.outcome),
            str(row_b.outcome),
            tuple(float(v) for v in row_a.start),
            tuple(float(v) for v in row_a.goal),
        )
        for row_a, row_b in zip(a.rows, b.rows, strict=True)
        if row_a.outcome != row_b.outcome
    )
    return PairedComparison(
        folder_a=a.folder,
        folder_b=b.folder,
        sweep=a.name if a.name == b.name else f"{a.name} / {b.name}",
        tasks=tasks,
        reached_a=sum(reached_a),
        reached_b=sum(reached_b),
        success_a=sum(reached_a) / tasks,
        success_b=sum(reached_b) / tasks,
        success_a_ci95=wilson_interval(sum(reached_a), tasks),
        success_b_ci95=wilson_interval(sum(reached_b), tasks),
        only_a_reached=only_a,
        only_b_reached=only_b,
        mcnemar_p=mcnemar_exact_p(only_a, only_b),
        transitions=outcome_transitions([str(r.outcome) for r in a.rows], [str(r.outcome) for r in b.rows]),
        differences=tuple(_paired_difference(metric, a.rows, b.rows) for metric in PAIRED_METRICS),
        changed_tasks=changed,
        stack_a=a.stack(),
        stack_b=b.stack(),
        alpha=alpha,
    )


def compare_folders(folder_a: str | Path, folder_b: str | Path, alpha: float = ALPHA) -> PairedComparison:
    """Load two sweep output folders and compare B against A (:func:`load_sweep_output`,
    :func:`compare_outputs`). Raises ScenarioError and ParameterError as those do."""
    return compare_outputs(load_sweep_output(folder_a, "A"), load_sweep_output(folder_b, "B"), alpha)
