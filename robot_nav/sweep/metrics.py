"""Statistics of a sweep: SPL, the Wilson score interval and the per-sweep summary.

Every function here is pure: it reads its arguments, returns a value and raises
:class:`~robot_nav.errors.ParameterError` for inputs outside its domain.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.outcomes import Outcome
from robot_nav.records import SweepRow, sweep_rows

OUTCOMES: tuple[str, ...] = tuple(outcome.value for outcome in Outcome)
"""Every outcome a sweep task can end with, in the order tables and figures list them."""

Z_95 = 1.959963984540054
"""The two-sided 95 % quantile of the standard normal distribution."""


def _check_length(name: str, value_m: float) -> float:
    value = float(value_m)
    if not (math.isfinite(value) and value >= 0.0):
        raise ParameterError(f"{name} must be a finite length >= 0 metres, got {value_m}")
    return value


def spl(reached: bool, shortest_m: float, travelled_m: float) -> float:
    """Success weighted by (normalised inverse) path length of one episode (Anderson et
    al. 2018, *On Evaluation of Embodied Navigation Agents*).

    Returns ``shortest_m / max(shortest_m, travelled_m)`` when ``reached`` and 0.0
    otherwise, so the value lies in [0, 1]. A reached goal with both lengths 0 (start on
    the goal) gives 1.0.

    Raises ParameterError if either length is negative, NaN or infinite (checked whether
    or not the goal was reached).
    """
    shortest = _check_length("shortest path length", shortest_m)
    travelled = _check_length("travelled distance", travelled_m)
    if not reached:
        return 0.0
    longest = max(shortest, travelled)
    if longest == 0.0:
        return 1.0
    return shortest / longest


def wilson_interval(successes: int, trials: int, z: float = Z_95) -> tuple[float, float]:
    """The Wilson score interval ``(lower, upper)`` of a success probability observed as
    ``successes`` out of ``trials`` Bernoulli trials; ``z`` is the normal quantile (the
    default gives a 95 % interval).

    Promises ``0 <= lower <= successes / trials <= upper <= 1``, with ``lower == 0.0``
    exactly when ``successes == 0`` and ``upper == 1.0`` exactly when
    ``successes == trials``. With no trials nothing is known and the result is
    ``(0.0, 1.0)``.

    Raises ParameterError if ``trials`` or ``successes`` is negative, ``successes``
    exceeds ``trials``, or ``z`` is not a finite positive number.
    """
    if trials < 0 or successes < 0:
        raise ParameterError(f"successes and trials must be >= 0, got {successes} of {trials}")
    if successes > trials:
        raise ParameterError(f"successes ({successes}) cannot exceed trials ({trials})")
    if not (math.isfinite(z) and z > 0.0):
        raise ParameterError(f"z must be a finite number > 0, got {z}")
    if trials == 0:
        return (0.0, 1.0)
    n = float(trials)
    p = successes / n
    z2 = z * z
    denominator = 1.0 + z2 / n
    centre = (p + z2 / (2.0 * n)) / denominator
    half_width = z / denominator * math.sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n))
    lower = 0.0 if successes == 0 else min(p, max(0.0, centre - half_width))
    upper = 1.0 if successes == trials else max(p, min(1.0, centre + half_width))
    return (lower, upper)


@dataclass(frozen=True)
class SweepStats:
    """The statistics of one sweep.

    ``outcomes`` maps every name of :data:`OUTCOMES`, in that order, to its count.
    ``success_rate`` is the share of tasks that reached the goal and ``success_ci95`` its
    95 % Wilson interval. ``collided_tasks`` counts tasks with at least one collision
    event (whatever their outcome) and ``collision_rate`` is that over ``tasks``.
    ``spl_mean`` averages every task's SPL (0 for the ones that failed).
    ``arrival_time_s`` holds the ``mean``, ``median`` and ``p95`` arrival time of the
    reached tasks (all None when none reached); ``path_ratio_median`` is over the reached
    tasks that have a path ratio; ``min_clearance_m`` is the smallest clearance of any
    task. Rates are 0.0 for an empty sweep.
    """

    tasks: int
    outcomes: dict[str, int]
    success_rate: float
    success_ci95: tuple[float, float]
    collided_tasks: int
    collision_rate: float
    spl_mean: float
    arrival_time_s: dict[str, float | None]
    path_ratio_median: float | None
    min_clearance_m: float | None

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready copy (plain dicts, lists, ints, floats and None)."""
        return {
            "tasks": self.tasks,
            "outcomes": dict(self.outcomes),
            "success_rate": self.success_rate,
            "success_ci95": list(self.success_ci95),
            "collided_tasks": self.collided_tasks,
            "collision_rate": self.collision_rate,
            "spl_mean": self.spl_mean,
            "arrival_time_s": dict(self.arrival_time_s),
            "path_ratio_median": self.path_ratio_median,
            "min_clearance_m": self.min_clearance_m,
        }


STATS_KEYS = ("outcome", "collisions", "spl", "min_clearance_m", "arrival_time_s", "path_ratio")
"""The row keys :func:`sweep_stats` reads (the last two of reached tasks only)."""


def checked_outcome(row: SweepRow, index: int) -> str:
    """The outcome of ``row`` (row ``index`` of a sweep). Raises ParameterError for one
    that is not one of :data:`OUTCOMES`."""
    if row.outcome not in OUTCOMES:
        raise ParameterError(
            f"sweep row {index} has outcome {row.outcome!r}; expected one of {', '.join(OUTCOMES)}"
        )
    return row.outcome


def sweep_stats(rows: Sequence[SweepRow | Mapping[str, Any]]) -> SweepStats:
    """The :class:`SweepStats` of a sweep's task rows (one per finished task, a
    :class:`~robot_nav.records.SweepRow` or a results.jsonl line's object; only
    ``outcome``, ``collisions``, ``spl``, ``arrival_time_s``, ``path_ratio`` and
    ``min_clearance_m`` are read).

    An empty sequence is allowed: 0 tasks, rates 0.0, interval (0.0, 1.0), None for the
    times, the ratio and the clearance. Percentiles use numpy's default (linear) method.

    Raises ParameterError for a row that lacks one of those keys or whose outcome is not
    one of :data:`OUTCOMES`.
    """
    outcomes = dict.fromkeys(OUTCOMES, 0)
    collided = 0
    spl_values: list[float] = []
    arrivals_s: list[float] = []
    path_ratios: list[float] = []
    clearances_m: list[float] = []
    for index, row in enumerate(sweep_rows(rows)):
        row.require(index, STATS_KEYS[:1])
        outcome = checked_outcome(row, index)
        row.require(index, STATS_KEYS[1:4] if outcome != "reached" else STATS_KEYS[1:])
        outcomes[outcome] += 1
        if len(row.collisions or ()) > 0:
            collided += 1
        spl_values.append(float(row.spl))  # type: ignore[arg-type]
        if row.min_clearance_m is not None:
            clearances_m.append(float(row.min_clearance_m))
        if outcome == "reached":
            if row.arrival_time_s is not None:
                arrivals_s.append(float(row.arrival_time_s))
            if row.path_ratio is not None:
                path_ratios.append(float(row.path_ratio))

    tasks = len(spl_values)
    reached = outcomes["reached"]
    if arrivals_s:
        arrival = np.asarray(arrivals_s)
        arrival_time_s: dict[str, float | None] = {
            "mean": float(arrival.mean()),
            "median": float(np.median(arrival)),
            "p95": float(np.percentile(arrival, 95.0)),
        }
    else:
        arrival_time_s = {"mean": None, "median": None, "p95": None}
    return SweepStats(
        tasks=tasks,
        outcomes=outcomes,
        success_rate=reached / tasks if tasks else 0.0,
        success_ci95=wilson_interval(reached, tasks),
        collided_tasks=collided,
        collision_rate=collided / tasks if tasks else 0.0,
        spl_mean=float(np.mean(spl_values)) if spl_values else 0.0,
        arrival_time_s=arrival_time_s,
        path_ratio_median=float(np.median(path_ratios)) if path_ratios else None,
        min_clearance_m=min(clearances_m) if clearances_m else None,
    )
