"""The grid planners: Dijkstra, A*, bidirectional A* and the paper's improved A*.

Every planner searches 4- or 8-connected grids with move costs 1 and sqrt(2), enters
only FREE cells of an :class:`InflatedGrid`, and never cuts a corner (a diagonal move
needs both cells beside it free).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar, Protocol

import numpy as np

from robot_nav.errors import GoalOccupied, NoPathFound, OutOfBounds, ParameterError, StartOccupied
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.planning import kernels
from robot_nav.planning.heuristics import HeuristicParams, start_goal_line
from robot_nav.planning.result import PlanResult, cell_path_length

Cell = tuple[int, int]


class Planner(Protocol):
    """A planner plans on an inflated grid from a start cell to a goal cell."""

    name: ClassVar[str]

    def plan(self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell) -> PlanResult:
        """Return a path of FREE cells from start to goal.

        Raises OutOfBounds, StartOccupied, GoalOccupied or NoPathFound.
        """
        ...


def _check_neighbours(neighbours: int) -> None:
    if neighbours not in (4, 8):
        raise ParameterError(f"neighbours must be 4 or 8, got {neighbours}")


@dataclass(frozen=True)
class DijkstraParams:
    """Dijkstra: uniform-cost search, no heuristic."""

    neighbours: int = 8

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)


@dataclass(frozen=True)
class AStarParams:
    """A* with any heuristic; ``heuristic.weight`` > 1 gives weighted A*."""

    heuristic: HeuristicParams = field(default_factory=HeuristicParams)
    neighbours: int = 8

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)


@dataclass(frozen=True)
class BidirectionalAStarParams:
    """Bidirectional A*; optimal whenever the heuristic is consistent (octile,
    euclidean, chebyshev on 8-connected grids)."""

    heuristic: HeuristicParams = field(default_factory=HeuristicParams)
    neighbours: int = 8

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)


@dataclass(frozen=True)
class ImprovedAStarParams:
    """The paper's improved A*: the combined heuristic and the priority search strategy.

    A neighbour whose f exceeds the f of the node being expanded by more than
    ``increment_limit`` (cells) is deferred; deferred nodes come back, cheapest first,
    only when the open list runs dry. ``inf`` turns the strategy off (plain A*).
    """

    heuristic: HeuristicParams = field(default_factory=lambda: HeuristicParams("line_euclidean"))
    increment_limit: float = 0.5
    neighbours: int = 8

    def __post_init__(self) -> None:
        _check_neighbours(self.neighbours)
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
) -> PlanResult:
    _check_endpoint(grid, start_cell, "start")
    _check_endpoint(grid, goal_cell, "goal")
    cols = grid.spec.cols
    free = np.ascontiguousarray(grid.traversable.ravel())
    start = start_cell[0] * cols + start_cell[1]
    goal = goal_cell[0] * cols + goal_cell[1]
    kernels.ensure_compiled()
    begin = time.perf_counter()
    nodes, expanded, expansions = search(free, start, goal)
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
    )


SearchFn = Callable[[np.ndarray, int, int], tuple[np.ndarray, int, np.ndarray]]
"""A search over a flat free mask: (free, start, goal) -> (path, nodes expanded, counts)."""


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

    def search(free: np.ndarray, start: int, goal: int) -> tuple[np.ndarray, int, np.ndarray]:
        return kernel(free, rows, cols, start, goal, neighbours, *fixed)

    return search


class DijkstraPlanner:
    """Dijkstra's algorithm; optimal."""

    name: ClassVar[str] = "dijkstra"

    def __init__(self, params: DijkstraParams | None = None) -> None:
        self.params = params or DijkstraParams()

    def plan(self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell) -> PlanResult:
        """See :class:`Planner`."""
        zero = HeuristicParams("zero")
        search = _kernel_search(
            kernels.best_first_search, grid, start_cell, goal_cell, self.params.neighbours, zero, math.inf
        )
        return _run_search(self.name, "zero", grid, start_cell, goal_cell, search)


class AStarPlanner:
    """A*; optimal with an admissible heuristic and weight 1."""

    name: ClassVar[str] = "astar"

    def __init__(self, params: AStarParams | None = None) -> None:
        self.params = params or AStarParams()

    def plan(self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell) -> PlanResult:
        """See :class:`Planner`."""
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
        return _run_search(self.name, heuristic.name, grid, start_cell, goal_cell, search)


class ImprovedAStarPlanner:
    """The paper's improved A* (combined heuristic + priority search strategy)."""

    name: ClassVar[str] = "improved_astar"

    def __init__(self, params: ImprovedAStarParams | None = None) -> None:
        self.params = params or ImprovedAStarParams()

    def plan(self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell) -> PlanResult:
        """See :class:`Planner`."""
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
        return _run_search(self.name, params.heuristic.name, grid, start_cell, goal_cell, search)


class BidirectionalAStarPlanner:
    """Bidirectional A*; see :func:`kernels.bidirectional_search` for the stopping rule."""

    name: ClassVar[str] = "bidirectional_astar"

    def __init__(self, params: BidirectionalAStarParams | None = None) -> None:
        self.params = params or BidirectionalAStarParams()

    def plan(self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell) -> PlanResult:
        """See :class:`Planner`."""
        heuristic = self.params.heuristic
        search = _kernel_search(
            kernels.bidirectional_search, grid, start_cell, goal_cell, self.params.neighbours, heuristic
        )
        return _run_search(self.name, heuristic.name, grid, start_cell, goal_cell, search)
