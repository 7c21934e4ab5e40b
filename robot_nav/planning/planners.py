"""The grid planners: Dijkstra, A*, bidirectional A* and the paper's improved A*.

Every planner searches 4- or 8-connected grids with move costs 1 and sqrt(2), enters
only FREE cells of an :class:`InflatedGrid`, and never cuts a corner (a diagonal move
needs both cells beside it free).

Cost-aware search: every planner takes an optional :class:`~robot_nav.costmap.Costmap`.
With ``cost_weight`` w > 0 (default :data:`DEFAULT_COST_WEIGHT`) a step costs its length
times ``1 + w * cost / 252``, where ``cost`` is the costmap's value of the cell the step
enters (the entered-cell convention; the start cell is never charged). The costmap only
prices cells: which cells may be entered is still decided by the grid alone (FREE cells
only). With w = 0, or without a costmap, every planner gives exactly the paths and node counts of the search
without costs. Since no step costs less than its length, Dijkstra, A* and bidirectional
A* with an admissible heuristic stay optimal for the weighted cost.

Per-cell expansion counts (``PlanResult.expansions``, the paper's "expanded several
times") are filled only when the planner's ``count_expansions`` is True; otherwise
``expansions`` is None and ``nodes_expanded`` still gives the total.

Workspaces: a planner keeps its search buffers between queries (see
:class:`SearchWorkspace`), so a replanning loop allocates nothing but each result. The
traversable mask is cached for the grid last planned on, recognised by identity: the
same :class:`InflatedGrid` object (frozen, so with the same ``classes`` array). Grids are values
(``inflate`` builds a new one for new cells); after writing into ``grid.classes`` in
place, call :meth:`bind` before planning again. A planner is not safe to share between
threads.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar, Protocol

import numpy as np

from robot_nav.config.params import check, param
from robot_nav.costmap.inflation import MAX_NON_OBSTACLE, Costmap
from robot_nav.errors import (
    GoalOccupied,
    NoPathFound,
    OutOfBounds,
    ParameterError,
    StartOccupied,
    field_error,
)
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.kernel_clock import work_clock
from robot_nav.planning import kernels
from robot_nav.planning.heuristics import HEURISTIC_KINDS, HeuristicParams, start_goal_line
from robot_nav.planning.result import PlanResult, entered_path_cost, steps_length
from robot_nav.planning.search import search_kernel
from robot_nav.planning.search_inputs import SearchBuffers, SearchCosts, SearchQuery
from robot_nav.planning.workspace import NO_COUNTS, SearchWorkspace

__all__ = [
    "DEFAULT_COST_WEIGHT",
    "AStarParams",
    "AStarPlanner",
    "BidirectionalAStarParams",
    "BidirectionalAStarPlanner",
    "DijkstraParams",
    "DijkstraPlanner",
    "ImprovedAStarParams",
    "ImprovedAStarPlanner",
    "Planner",
    "SearchWorkspace",
    "step_penalty",
]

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


DEFAULT_COST_WEIGHT = 3.0
"""Default ``cost_weight`` of every planner: a step through a cell of cost 252 costs four
times its length, enough to pull the improved A*'s paths (whose line heuristic is not
admissible) into the middle of doorways. Without a costmap it prices nothing."""


def _check_search_params(params: object) -> None:
    """The checks every planner's params share: the declared fields, and
    ``count_expansions`` (no scenario key) a flag."""
    check(params)
    if not isinstance(params.count_expansions, bool):  # type: ignore[attr-defined]
        raise field_error(type(params), "count_expansions", "must be True or False")


def _penalty_of_costs(costs: np.ndarray, cost_weight: float) -> np.ndarray:
    """``cost_weight * cost / 252`` of an array of costmap values, as float64."""
    return cost_weight * (costs.astype(np.float64) / MAX_NON_OBSTACLE)


def step_penalty(costmap: Costmap, cost_weight: float) -> np.ndarray:
    """Per-cell extra step cost, (rows, cols) float64: ``cost_weight * cost / 252``.

    A step into cell c costs its length times ``1 + step_penalty[c]``.
    """
    return _penalty_of_costs(costmap.cost, cost_weight)


def _search_costs(grid: InflatedGrid, costmap: Costmap | None, cost_weight: float) -> np.ndarray | None:
    """The (rows, cols) uint8 costs the search prices cells by, or None for a search
    without costs (no costmap, or cost_weight 0). Raises ParameterError for a costmap of
    another grid."""
    if costmap is not None and costmap.spec != grid.spec:
        raise ParameterError(f"costmap spec {costmap.spec} does not match the grid's {grid.spec}")
    if cost_weight == 0.0 or costmap is None:
        return None
    return costmap.cost


@dataclass(frozen=True)
class DijkstraParams:
    """Dijkstra: uniform-cost search, no heuristic. ``cost_weight``: see the module
    docstring; ``count_expansions``: see the module docstring (not a scenario key).
    Each declared field is a scenario key under ``planner``."""

    neighbours: int = param(8, doc="4- or 8-connected grid (4 or 8)")
    cost_weight: float = param(
        DEFAULT_COST_WEIGHT, min=0, doc="w: a step costs its length times 1 + w * cost / 252"
    )
    count_expansions: bool = field(default=False, repr=False)

    def __post_init__(self) -> None:
        _check_search_params(self)
        if self.neighbours not in (4, 8):
            raise field_error(type(self), "neighbours", f"must be 4 or 8, got {self.neighbours!r}")


@dataclass(frozen=True)
class AStarParams:
    """A* with any heuristic (:data:`~robot_nav.planning.heuristics.HEURISTIC_KINDS`) of
    weight ``weight`` (> 1: weighted A*); ``line_weight`` and ``goal_weight`` are the
    combined heuristic's d1 and d2 (see
    :class:`~robot_nav.planning.heuristics.HeuristicParams`). ``cost_weight`` and
    ``count_expansions``: see the module docstring. Each declared field is a scenario
    key under ``planner``."""

    heuristic: str = param("octile", choices=tuple(sorted(HEURISTIC_KINDS)), doc="the search's heuristic")
    weight: float = param(1.0, min=0, doc="the heuristic's weight (> 1: weighted A*)")
    line_weight: float = param(
        0.25, min=0, doc="the combined heuristic's d1 (distance to the start-goal line)"
    )
    goal_weight: float = param(1.0, min=0, doc="the combined heuristic's d2 (distance to the goal)")
    neighbours: int = param(8, doc="4- or 8-connected grid (4 or 8)")
    cost_weight: float = param(
        DEFAULT_COST_WEIGHT, min=0, doc="w: a step costs its length times 1 + w * cost / 252"
    )
    count_expansions: bool = field(default=False, repr=False)

    def __post_init__(self) -> None:
        _check_search_params(self)
        if self.neighbours not in (4, 8):
            raise field_error(type(self), "neighbours", f"must be 4 or 8, got {self.neighbours!r}")

    @property
    def heuristic_params(self) -> HeuristicParams:
        """The heuristic these params name, with its weights."""
        return HeuristicParams(self.heuristic, self.weight, self.line_weight, self.goal_weight)


@dataclass(frozen=True)
class BidirectionalAStarParams(AStarParams):
    """Bidirectional A*; optimal whenever the heuristic is consistent (octile,
    euclidean, chebyshev on 8-connected grids), with or without costs. Fields as
    :class:`AStarParams`."""


@dataclass(frozen=True)
class ImprovedAStarParams(AStarParams):
    """The paper's improved A*: the combined heuristic (``line_euclidean`` by default)
    and the priority search strategy.

    A neighbour whose f exceeds the f of the node being expanded by more than
    ``increment_limit`` (cells) is deferred; deferred nodes come back, cheapest first,
    only when the open list runs dry. ``inf`` turns the strategy off (plain A*). With
    costs, f and so the increment include the cell penalties. Other fields as
    :class:`AStarParams`.
    """

    heuristic: str = param(
        "line_euclidean", choices=tuple(sorted(HEURISTIC_KINDS)), doc="the search's heuristic"
    )
    increment_limit: float = param(
        0.5,
        unit="cells",
        min=0,
        finite=False,
        doc="f increment beyond which a neighbour is deferred (inf: off)",
    )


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


@dataclass(frozen=True)
class _Setup:
    """What a planner derives from its params once: the kernel and its fixed arguments."""

    kernel: kernels.SearchKernel
    heuristic: HeuristicParams
    increment_limit: float
    cost_penalty: np.ndarray
    """``cost_penalty[v]``: the penalty of a cell of cost v (0..255)."""


class _CompiledPlanner:
    """What every planner here shares: validation, the workspace, the kernel call and
    the result. A subclass names itself and says, in :meth:`_configure`, which kernel,
    heuristic and increment limit its params mean.

    ``workspace`` holds the buffers this planner reuses between queries; planners used
    one after another (never at once) may share one.
    """

    name: ClassVar[str]
    params: DijkstraParams | AStarParams | BidirectionalAStarParams | ImprovedAStarParams

    def __init__(self) -> None:
        self.workspace = SearchWorkspace()
        self._setup: _Setup | None = None
        self._setup_params: object = None

    def bind(self, grid: InflatedGrid) -> None:
        """Cache ``grid``'s traversable mask now. Planning binds a new grid by itself;
        call this after writing into ``grid.classes`` in place, which planning does not
        notice."""
        self.workspace.bind(grid)

    def plan(
        self, grid: InflatedGrid, start_cell: Cell, goal_cell: Cell, costmap: Costmap | None = None
    ) -> PlanResult:
        """See :class:`Planner`."""
        params = self.params
        costs = _search_costs(grid, costmap, params.cost_weight)
        _check_endpoint(grid, start_cell, "start")
        _check_endpoint(grid, goal_cell, "goal")
        setup = self._configured()
        heuristic = setup.heuristic
        workspace = self.workspace.bound_to(grid)
        rows, cols = grid.spec.shape
        flat_costs = workspace.flat_costs(costs)
        line = start_goal_line(start_cell, goal_cell)
        start = start_cell[0] * cols + start_cell[1]
        goal = goal_cell[0] * cols + goal_cell[1]
        query = tuple(
            SearchQuery(
                rows,
                cols,
                start,
                goal,
                params.neighbours,
                heuristic.weight,
                line,
                heuristic.line_weight,
                heuristic.goal_weight,
                setup.increment_limit,
            )
        )
        begin = work_clock()
        while True:
            counts = np.zeros(rows * cols, dtype=np.int32) if params.count_expansions else NO_COUNTS
            buffers = SearchBuffers(
                workspace.passable,
                workspace.best_g,
                workspace.mark,
                workspace.parent_step,
                workspace.heap,
                workspace.heap_capacity,
                workspace.next_generation(),
            )
            costs_in = SearchCosts(flat_costs, setup.cost_penalty, counts)
            status, expanded, cells, diagonal = setup.kernel(tuple(buffers), tuple(costs_in), query)
            if status != kernels.STATUS_HEAP_FULL:
                break
            workspace.grow_heaps()
        elapsed_s = work_clock() - begin
        if status != kernels.STATUS_FOUND:
            raise NoPathFound(
                f"no path from {_cell_description(grid, start_cell)} to "
                f"{_cell_description(grid, goal_cell)} ({self.name} expanded {expanded} nodes): "
                "they are in separate free regions; move one of them or reduce the inflation radius",
                nodes_expanded=int(expanded),
            )
        length_cells = steps_length(len(cells) - 1, diagonal)
        return PlanResult(
            method=self.name,
            heuristic=heuristic.name,
            cells=cells,
            length_cells=length_cells,
            length_m=length_cells * grid.spec.resolution_m,
            nodes_expanded=int(expanded),
            expansions=counts.reshape(rows, cols) if params.count_expansions else None,
            search_wall_time_s=elapsed_s,
            cost_cells=length_cells
            if costs is None
            else entered_path_cost(cells, setup.cost_penalty[costs[cells[1:, 0], cells[1:, 1]]]),
        )

    def _configured(self) -> _Setup:
        """The setup for the current params (derived again if they were replaced)."""
        if self._setup is None or self._setup_params is not self.params:
            kernel, heuristic, increment_limit = self._configure()
            table = _penalty_of_costs(np.arange(256), self.params.cost_weight)
            self._setup = _Setup(kernel, heuristic, increment_limit, table)
            self._setup_params = self.params
        return self._setup

    def _configure(self) -> tuple[kernels.SearchKernel, HeuristicParams, float]:
        """(compiled kernel, heuristic, increment limit) for the params."""
        raise NotImplementedError


class DijkstraPlanner(_CompiledPlanner):
    """Dijkstra's algorithm; optimal."""

    name: ClassVar[str] = "dijkstra"

    def __init__(self, params: DijkstraParams | None = None) -> None:
        super().__init__()
        self.params = params or DijkstraParams()

    def _configure(self) -> tuple[kernels.SearchKernel, HeuristicParams, float]:
        zero = HeuristicParams("zero")
        return search_kernel(zero.kind, False), zero, math.inf


class AStarPlanner(_CompiledPlanner):
    """A*; optimal with an admissible heuristic and weight 1."""

    name: ClassVar[str] = "astar"

    def __init__(self, params: AStarParams | None = None) -> None:
        super().__init__()
        self.params = params or AStarParams()

    def _configure(self) -> tuple[kernels.SearchKernel, HeuristicParams, float]:
        heuristic = self.params.heuristic_params
        return search_kernel(heuristic.kind, False), heuristic, math.inf


class ImprovedAStarPlanner(_CompiledPlanner):
    """The paper's improved A* (combined heuristic + priority search strategy)."""

    name: ClassVar[str] = "improved_astar"

    def __init__(self, params: ImprovedAStarParams | None = None) -> None:
        super().__init__()
        self.params = params or ImprovedAStarParams()

    def _configure(self) -> tuple[kernels.SearchKernel, HeuristicParams, float]:
        heuristic = self.params.heuristic_params
        return search_kernel(heuristic.kind, False), heuristic, self.params.increment_limit


class BidirectionalAStarPlanner(_CompiledPlanner):
    """Bidirectional A*; see the bidirectional kernel in :mod:`kernels` for the
    stopping rule."""

    name: ClassVar[str] = "bidirectional_astar"

    def __init__(self, params: BidirectionalAStarParams | None = None) -> None:
        super().__init__()
        self.params = params or BidirectionalAStarParams()

    def _configure(self) -> tuple[kernels.SearchKernel, HeuristicParams, float]:
        heuristic = self.params.heuristic_params
        return search_kernel(heuristic.kind, True), heuristic, math.inf
