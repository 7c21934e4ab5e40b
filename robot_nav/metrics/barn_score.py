"""The BARN score of a run, as the ICRA BARN Challenge defines it (``run.py`` of
https://github.com/Daffan/the-barn-challenge):

    score = success x optimal time / clip(actual time, 2 x optimal time, 8 x optimal time)

the optimal time being the length of the task's shortest path over a reference speed of
2 m/s (BARN's, whatever the robot's own top speed). A run that takes at most twice the
optimal time scores the most, 0.5; one that takes 8 times or more 0.125; a failure 0.
The reference speed and both clip factors are parameters (:class:`BarnScoreParams`, the
``barn_score`` section of a scenario or sweep); before February 2024 BARN clipped at 4 x
the optimal time (``min_factor: 4``).

Which shortest path: BARN measures its own path of each world (its ``path_files``, the
start put before and the goal after them); robot_nav does so in its BARN worlds
(:mod:`robot_nav.benchmarks.barn`) and, in every other world, takes the length of the
shortest 8-connected path on the inflated grid (the sweep's yardstick, a row's
``shortest_path_m``), since no precomputed path exists there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

from robot_nav.config.params import check, param
from robot_nav.errors import ParameterError, field_error

REFERENCE_SPEED_MPS = 2.0
"""BARN's reference speed, the Jackal's top speed (m/s)."""


@dataclass(frozen=True)
class BarnScoreParams:
    """The score's optimal time is the shortest path over ``reference_speed_mps``; the
    actual time is clipped to at least ``min_factor`` and at most ``max_factor`` times
    it. Raises ParameterError for a value out of its bound or ``min_factor`` above
    ``max_factor``."""

    SECTION: ClassVar[str] = "barn_score"

    min_factor: float = param(
        2.0, gt=0, doc="the lower clip of the actual time, in optimal times (BARN's; 4 before 2024)"
    )
    max_factor: float = param(8.0, gt=0, doc="the upper clip of the actual time, in optimal times")
    reference_speed_mps: float = param(
        REFERENCE_SPEED_MPS,
        yaml="reference_speed",
        unit="m/s",
        gt=0,
        doc="the speed of the optimal time: the shortest path over it (BARN's 2 m/s)",
    )

    def __post_init__(self) -> None:
        check(self)
        if self.min_factor > self.max_factor:
            problem = f"needs 0 < min_factor <= max_factor, got {self.min_factor} and {self.max_factor}"
            raise field_error(type(self), "min_factor", problem)

    def score(self, success: bool, shortest_path_m: float, actual_time_s: float | None) -> float:
        """:func:`barn_score` of a run with these parameters."""
        return barn_score(success, shortest_path_m, self.reference_speed_mps, actual_time_s, self)


def optimal_time_s(shortest_path_m: float, reference_speed_mps: float) -> float:
    """The optimal time of a task: its shortest path's length over the reference speed.
    Raises ParameterError for a speed that is not positive or a negative length."""
    if not reference_speed_mps > 0.0:
        raise ParameterError(f"the reference (top) speed must be positive, got {reference_speed_mps}")
    if not shortest_path_m >= 0.0:
        raise ParameterError(f"shortest path length must be >= 0, got {shortest_path_m}")
    return shortest_path_m / reference_speed_mps


def barn_score(
    success: bool,
    shortest_path_m: float,
    reference_speed_mps: float,
    actual_time_s: float | None,
    params: BarnScoreParams | None = None,
) -> float:
    """The BARN score of a run: ``success`` x optimal time / clip(``actual_time_s``,
    min x optimal, max x optimal), the optimal time from :func:`optimal_time_s` (the
    clip factors of ``params``; its reference speed is not read here). A failed run
    scores 0 whatever its time (``actual_time_s`` may then be None). Raises
    ParameterError for a success without a time, a bad speed or length, or a zero
    optimal time."""
    params = params or BarnScoreParams()
    if not success:
        return 0.0
    if actual_time_s is None or not math.isfinite(actual_time_s) or actual_time_s < 0.0:
        raise ParameterError(f"a successful run needs its time, got {actual_time_s!r}")
    optimal_s = optimal_time_s(shortest_path_m, reference_speed_mps)
    if optimal_s <= 0.0:
        raise ParameterError(
            "the BARN score needs a task with a positive optimal time (start and goal apart)"
        )
    clipped_s = min(max(actual_time_s, params.min_factor * optimal_s), params.max_factor * optimal_s)
    return optimal_s / clipped_s
