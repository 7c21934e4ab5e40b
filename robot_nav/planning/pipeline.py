"""Plan, post-process and measure in one call: what the CLI, the benchmark and the
simulated runs share."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from robot_nav.costmap.inflation import Costmap
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.planning.metrics import PathMetrics, path_metrics
from robot_nav.planning.planners import Planner
from robot_nav.planning.postprocess import Path, optimise_nodes, turning_points
from robot_nav.planning.registry import PlannerConfig, make_planner
from robot_nav.planning.result import PlanResult

Cell = tuple[int, int]


@dataclass(frozen=True, eq=False)
class PlannedRoute:
    """A plan with its key points, its optimised polyline and the metrics of both
    (computed when first asked for: a replanning loop seldom needs them).

    ``key_indices`` index the grid path's key points (turning points, start and goal);
    ``path`` is the optimised polyline when smoothing was asked for, else the polyline
    through the grid path's cell centres; ``grid`` is the grid it was planned on.
    """

    plan: PlanResult
    key_indices: np.ndarray
    path: Path
    grid: InflatedGrid

    @cached_property
    def grid_metrics(self) -> PathMetrics:
        """Metrics of the polyline through the grid path's cell centres."""
        return path_metrics(self.grid, Path.from_cells(self.grid.spec, self.plan.cells).points_m)

    @cached_property
    def path_metrics(self) -> PathMetrics:
        """Metrics of ``path``."""
        return path_metrics(self.grid, self.path.points_m)


def plan_route(
    grid: InflatedGrid,
    start_cell: Cell,
    goal_cell: Cell,
    config: PlannerConfig | str = "improved_astar",
    smooth: bool = True,
    costmap: Costmap | None = None,
    max_cost: int | None = None,
    planner: Planner | None = None,
) -> PlannedRoute:
    """Plan with the configured method, then run turning-point evaluation and (if
    ``smooth``) node optimisation.

    ``costmap`` goes to the planner (used when the config's ``cost_weight`` > 0) and,
    with ``max_cost``, bounds the cost of the cells node optimisation may shortcut
    through (see :func:`optimise_nodes`). ``planner``, when given, is the planner made
    from ``config`` (one kept across queries reuses its workspace); else one is made.

    Raises the planner's errors (OutOfBounds, StartOccupied, GoalOccupied, NoPathFound),
    UnknownName for a bad method or heuristic, and ParameterError for cost_weight > 0
    or max_cost without a costmap.
    """
    planner = make_planner(config) if planner is None else planner
    plan = planner.plan(grid, start_cell, goal_cell, costmap=costmap)
    keys = turning_points(plan.cells)
    if smooth:
        kept = optimise_nodes(grid, plan.cells, keys, costmap, max_cost)
        path = Path.from_cells(grid.spec, plan.cells[kept])
    else:
        path = Path.from_cells(grid.spec, plan.cells)
    return PlannedRoute(plan=plan, key_indices=keys, path=path, grid=grid)
