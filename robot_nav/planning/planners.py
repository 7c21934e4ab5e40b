"""The grid planners: Dijkstra, A*, bidirectional A* and the paper's improved A*.

Every planner searches 4- or 8-connected grids with move costs 1 and sqrt(2), enters
only FREE cells of an :class:`InflatedGrid`, and never cuts a corner (a diagonal move
needs both cells beside it free).

Cost-aware search: every planner takes an optional :class:`~robot_nav.costmap.Costmap`.
With ``cost_weight`` w > 0 a step costs its length times ``1 + w * cost / 252``, where
``cost`` is the costmap's value of the cell the step enters (the entered-cell
convention; the start cell is never charged). The costmap only prices cells: which cells
may be entered is still decided by the grid alone (FREE cells only). With w = 0, or
without a costmap, every planner gives exactly the paths and node counts of the search
without costs. Since no step costs less than its length, Dijkstra, A* and bidirectional
A* with an admissible heuristic stay optimal for the weighted cost.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar, Protocol

import numpy as np

from robot_nav.costmap.inflation import MAX_NON_OBSTACLE, Costmap
from robot_nav.errors import GoalOccupied, NoPathFound, OutOfBounds, ParameterError, StartOccupied
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.planning import kernels
from robot_nav.planning.heuristics import HeuristicParams, start_goal_line
from robot_nav.planning.result import PlanResult, cell_path_cost, cell_path_length

Cell = tuple[int, int]


class Planner(Protocol):
    """A planner plans on an inflated grid from a start cell to a goal cell, optionally
    pricing cells by a costmap."""

    name: ClassVar[str]

    def plan(
        self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell, costmap: Costmap | None = None
    ) -> PlanResult:
        """Return a path of FREE cells from start to goal.

        Raises OutOfBounds, StartOccupied, GoalOccupied or NoPathFound; ParameterError
        when the planner's ``cost_weight`` is > 0 and no costmap is given, or the
        costmap's grid spec differs from the grid's.
        """
        ...


def _check_neighbours(neighbours: int) -> None:
    if neighbours not in (4, 8):
        raise ParameterError(f"neighbours must be 4 or 8, got {neighbours}")


def _check_cost_weight(cost_weight: float) -> None:
    if not (cost_weight >= 0.0 and math.isfinite(cost_weight)):
        raise ParameterError(f"cost_weight must be a finite number >= 0, got {cost_weight}")


def step_penalty(costmap: Costmap, cost_weight: float) -> np.ndarray:
    """Per-cell extra step cost, (rows, cols) float64: ``cost_weight * cost / 252``.

    A step into cell c costs its length times ``1 + step_penalty[c]``.
    """
    return cost_weight * (costmap.cost.astype(np.float64) / MAX_NON_OBSTACLE)


def _search_penalty(grid: InflatedGrid, costmap: Costmap | None, cost_weight: float) -> np.ndarray | None:
    """The 2-D penalty the search uses, or None for a search without costs (no costmap,
    or cost_weight 0).

    Raises ParameterError for cost_weight > 0 without a costmap, or a costmap of
    another grid (whatever the weight).
    """
    if costmap is not None and costmap.spec != grid.spec:
        raise ParameterError(f"costmap spec {costmap.spec} does not match the grid's {grid.spec}")
    if cost_weight == 0.0:
        return None
    if costmap is None:
        raise ParameterError(
            f"cost_weight {cost_weight} needs a costmap; pass one to plan() or set cost_weight to 0"
        )
    return step_penalty(costmap, cost_weight)


@dataclass(frozen=True)
class DijkstraParams:
    """Dijkstra: uniform-cost search, no heuristic. ``cost_weight``: see the module
    docstring (0 ignores any costmap)."""

    neighbours: int = 8
    cost_weight: float = 0.0

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)
        _check_cost_weight(self.cost_weight)


@dataclass(frozen=True)
class AStarParams:
    """A* with any heuristic; ``heuristic.weight`` > 1 gives weighted A*.
    ``cost_weight``: see the module docstring (0 ignores any costmap)."""

    heuristic: HeuristicParams = field(default_factory=HeuristicParams)
    neighbours: int = 8
    cost_weight: float = 0.0

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)
        _check_cost_weight(self.cost_weight)


@dataclass(frozen=True)
class BidirectionalAStarParams:
    """Bidirectional A*; optimal whenever the heuristic is consistent (octile,
    euclidean, chebyshev on 8-connected grids), with or without costs.
    ``cost_weight``: see the module docstring (0 ignores any costmap)."""

    heuristic: HeuristicParams = field(default_factory=HeuristicParams)
    neighbours: int = 8
    cost_weight: float = 0.0

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)
        _check_cost_weight(self.cost_weight)


@dataclass(frozen=True)
class ImprovedAStarParams:
    """The paper's improved A*: the combined heuristic and the priority search strategy.

    A neighbour whose f exceeds the f of the node being expanded by more than
    ``increment_limit`` (cells) is deferred; deferred nodes come back, cheapest first,
    only when the open list runs dry. ``inf`` turns the strategy off (plain A*).
    ``cost_weight``: see the module docstring (0 ignores any costmap); with costs, f and
    so the increment include the cell penalties.
    """

    heuristic: HeuristicParams = field(default_factory=lambda: HeuristicParams("line_euclidean"))
    increment_limit: float = 0.5
    neighbours: int = 8
    cost_weight: float = 0.0

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)
        _check_cost_weight(self.cost_weight)
        if not self.increment_limit >= 0.0:
            raise ParameterError(f"increment_limit must be >= 0 (or inf), got {self.increment_limit}")


def _cell_description(grid: InflatedGrid, cell: Cell) -> str:
    x_m, y_m = grid.spec.cell_to_world(*cell)
    return f"cell (row {cell[0]}, col {cell[1]}) at ({x_m:.2f}, {y_m:.2f}) m"


def _check_endpoint(grid: InflatedGrid, cell: Cell, role: str) -> None:
    if not grid.spec.contains_cell(*cell):
        raise OutOfBounds(
            f"{role} cell (row {cell[0]}, col {cell[1]}) is outside the "
            f"{grid.spec.rows} x {grid.spec.cols} grid"
        )
    cell_class = grid.class_at(*cell)
    if cell_class is CellClass.FREE:
        return
    error = StartOccupied if role == "start" else GoalOccupied
    reasons = {
        CellClass.OCCUPIED: "is an obstacle",
        CellClass.INFLATED: f"is within the inflation radius ({grid.radius_m:.2f} m) of an obstacle",
        CellClass.UNKNOWN: "is unknown space",
    }
    raise error(
        f"{role} {_cell_description(grid, cell)} {reasons[cell_class]}; "
        f"move the {role} to free space"
        + (" or reduce the inflation radius" if cell_class is CellClass.INFLATED else "")
    )


def _run_search(
    method: str,
    heuristic: str,
    grid: InflatedGrid,
    start_cell: Cell,
    goal_cell: Cell,
    search: SearchFn,
    penalty: np.ndarray | None,
) -> PlanResult:
    _check_endpoint(grid, start_cell, "start")
    _check_endpoint(grid, goal_cell, "goal")
    cols = grid.spec.cols
    free = np.ascontiguousarray(grid.traversable.ravel())
    flat_penalty = _NO_PENALTY if penalty is None else np.ascontiguousarray(penalty.ravel())
    start = start_cell[0] * cols + start_cell[1]
    goal = goal_cell[0] * cols + goal_cell[1]
    kernels.ensure_compiled()
    begin = time.perf_counter()
    nodes, expanded, expansions = search(free, flat_penalty, start, goal)
    elapsed_s = time.perf_counter() - begin
    if len(nodes) == 0:
        raise NoPathFound(
            f"no path from {_cell_description(grid, start_cell)} to "
            f"{_cell_description(grid, goal_cell)} ({method} expanded {expanded} nodes): "
            "they are in separate free regions; move one of them or reduce the inflation radius"
        )
    cells = np.column_stack([nodes // cols, nodes % cols])
    length_cells = cell_path_length(cells)
    return PlanResult(
        method=method,
        heuristic=heuristic,
        cells=cells,
        length_cells=length_cells,
        length_m=length_cells * grid.spec.resolution_m,
        nodes_expanded=int(expanded),
        expansions=expansions,
        time_s=elapsed_s,
        cost_cells=length_cells if penalty is None else cell_path_cost(cells, penalty),
    )


_NO_PENALTY = np.zeros(0)
"""The kernels' "no costs" penalty (empty)."""

SearchFn = Callable[[np.ndarray, np.ndarray, int, int], tuple[np.ndarray, int, np.ndarray]]
"""A search over a flat free mask and flat penalty (empty for none):
(free, penalty, start, goal) -> (path, nodes expanded, counts)."""


def _kernel_search(
    kernel: Callable[..., tuple[np.ndarray, int, np.ndarray]],
    grid: InflatedGrid,
    start_cell: Cell,
    goal_cell: Cell,
    neighbours: int,
    heuristic: HeuristicParams,
    *extra: float,
) -> SearchFn:
    """Bind a compiled kernel to a grid, its start-goal line and a heuristic."""
    line = start_goal_line(start_cell, goal_cell)
    rows, cols = grid.spec.shape
    fixed = (heuristic.kind, heuristic.weight, line, heuristic.line_weight, heuristic.goal_weight, *extra)

    def search(
        free: np.ndarray, penalty: np.ndarray, start: int, goal: int
    ) -> tuple[np.ndarray, int, np.ndarray]:
        return kernel(free, penalty, rows, cols, start, goal, neighbours, *fixed)

    return search


class DijkstraPlanner:
    """Dijkstra's algorithm; optimal."""

    name: ClassVar[str] = "dijkstra"

    def __init__(self, params: DijkstraParams | None = None) -> None:
        self.params = params or DijkstraParams()

    def plan(
        self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell, costmap: Costmap | None = None
    ) -> PlanResult:
        """See :class:`Planner`."""
        penalty = _search_penalty(grid, costmap, self.params.cost_weight)
        zero = HeuristicParams("zero")
        search = _kernel_search(
            kernels.best_first_search, grid, start_cell, goal_cell, self.params.neighbours, zero, math.inf
        )
        return _run_search(self.name, "zero", grid, start_cell, goal_cell, search, penalty)


class AStarPlanner:
    """A*; optimal with an admissible heuristic and weight 1."""

    name: ClassVar[str] = "astar"

    def __init__(self, params: AStarParams | None = None) -> None:
        self.params = params or AStarParams()

    def plan(
        self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell, costmap: Costmap | None = None
    ) -> PlanResult:
        """See :class:`Planner`."""
        penalty = _search_penalty(grid, costmap, self.params.cost_weight)
        heuristic = self.params.heuristic
        search = _kernel_search(
            kernels.best_first_search,
            grid,
            start_cell,
            goal_cell,
            self.params.neighbours,
            heuristic,
            math.inf,
        )
        return _run_search(self.name, heuristic.name, grid, start_cell, goal_cell, search, penalty)


class ImprovedAStarPlanner:
    """The paper's improved A* (combined heuristic + priority search strategy)."""

    name: ClassVar[str] = "improved_astar"

    def __init__(self, params: ImprovedAStarParams | None = None) -> None:
        self.params = params or ImprovedAStarParams()

    def plan(
        self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell, costmap: Costmap | None = None
    ) -> PlanResult:
        """See :class:`Planner`."""
        penalty = _search_penalty(grid, costmap, self.params.cost_weight)
        params = self.params
        search = _kernel_search(
            kernels.best_first_search,
            grid,
            start_cell,
            goal_cell,
            params.neighbours,
            params.heuristic,
            params.increment_limit,
        )
        return _run_search(self.name, params.heuristic.name, grid, start_cell, goal_cell, search, penalty)


class BidirectionalAStarPlanner:
    """Bidirectional A*; see :func:`kernels.bidirectional_search` for the stopping rule."""

    name: ClassVar[str] = "bidirectional_astar"

    def __init__(self, params: BidirectionalAStarParams | None = None) -> None:
        self.params = params or BidirectionalAStarParams()

    def plan(
        self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell, costmap: Costmap | None = None
    ) -> PlanResult:
        """See :class:`Planner`."""
        penalty = _search_penalty(grid, costmap, self.params.cost_weight)
        heuristic = self.params.heuristic
        search = _kernel_search(
            kernels.bidirectional_search, grid, start_cell, goal_cell, self.params.neighbours, heuristic
        )
        return _run_search(self.name, heuristic.name, grid, start_cell, goal_cell, search, penalty)
