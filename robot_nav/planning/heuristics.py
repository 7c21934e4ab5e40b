"""Heuristics by name, and the parameters of the paper's combined heuristic.

All heuristics measure in cells (a straight move costs 1, a diagonal sqrt(2)).
Admissible on 8-connected grids: ``octile``, ``euclidean``, ``chebyshev``; ``octile``
is also consistent and the tightest. ``manhattan`` overestimates diagonal travel (it is
admissible only on 4-connected grids). ``line_euclidean`` (paper equation 2) is
``d1 * h1 + d2 * h2``: h1 the distance to the straight line through start and goal,
h2 the Euclidean distance to the goal; with d1 > 0 it is not admissible.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robot_nav.errors import ParameterError, UnknownName
from robot_nav.planning import kernels

HEURISTIC_KINDS: dict[str, int] = {
    "zero": kernels.HEURISTIC_ZERO,
    "manhattan": kernels.HEURISTIC_MANHATTAN,
    "euclidean": kernels.HEURISTIC_EUCLIDEAN,
    "octile": kernels.HEURISTIC_OCTILE,
    "chebyshev": kernels.HEURISTIC_CHEBYSHEV,
    "line_euclidean": kernels.HEURISTIC_LINE_EUCLIDEAN,
}
"""Names accepted wherever a heuristic is chosen. ``zero`` is Dijkstra's."""


@dataclass(frozen=True)
class HeuristicParams:
    """A heuristic by name, with its weight and the combined heuristic's coefficients.

    ``line_weight`` (d1) and ``goal_weight`` (d2) apply to ``line_euclidean`` only.
    Defaults d2 = 1 and d1 = 0.25 (the paper gives no values): d2 = 1 keeps h2 the exact
    straight-line lower bound, so the only overestimate is the line term, at most ``d1``
    times the path's offset from the start-goal line. In the sweep of
    ``scripts/reproduce_paper.py`` (three indoor maps, improved A*), d1 = 0.25 gave the
    paths closest to optimal (0.12 % above on average) with 15 % fewer expansions than
    d1 = 0; d1 = 0.5 expands another 14 % fewer at 0.19 % above optimal, and d1 = 1 is
    worse on both counts (see docs/results.md).
    """

    name: str = "octile"
    weight: float = 1.0
    line_weight: float = 0.25
    goal_weight: float = 1.0

    def __post_init__(self) -> None:
        if self.name not in HEURISTIC_KINDS:
            raise UnknownName(
                f"unknown heuristic {self.name!r}; choose one of {', '.join(sorted(HEURISTIC_KINDS))}"
            )
        for label, value in (
            ("weight", self.weight),
            ("line_weight", self.line_weight),
            ("goal_weight", self.goal_weight),
        ):
            if not (value >= 0.0 and math.isfinite(value)):
                raise ParameterError(f"heuristic {label} must be a finite number >= 0, got {value}")

    @property
    def kind(self) -> int:
        """The kernel's code for this heuristic."""
        return HEURISTIC_KINDS[self.name]


def start_goal_line(start_cell: tuple[int, int], goal_cell: tuple[int, int]) -> np.ndarray:
    """``(a, b, c, norm)`` of the line ``a*x + b*y + c = 0`` through start and goal,
    with x = column and y = row; norm 0 when start equals goal."""
    start_x, start_y = start_cell[1], start_cell[0]
    goal_x, goal_y = goal_cell[1], goal_cell[0]
    a = float(goal_y - start_y)
    b = float(start_x - goal_x)
    c = float(goal_x * start_y - start_x * goal_y)
    return np.array([a, b, c, math.hypot(a, b)])
