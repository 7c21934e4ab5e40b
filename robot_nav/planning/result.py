"""What every planner returns."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robot_nav.grid.occupancy import GridSpec


@dataclass(frozen=True, eq=False)
class PlanResult:
    """A grid path and how it was found.

    ``cells`` is an (N, 2) array of (row, col), start first and goal last, each a
    neighbour of the one before. ``nodes_expanded`` counts nodes taken off an open list
    and expanded (re-expansions included); ``expansions[row, col]`` counts them per cell
    when the planner was asked to (``count_expansions``), else it is None.
    ``search_wall_time_s`` is the wall time of the search itself (kernel loading left
    out: :mod:`robot_nav.kernel_clock`). ``cost_cells`` is the path's cost
    as the search priced it: ``length_cells`` for a search without costs, else the sum
    of step length x (1 + penalty of the cell entered), see :func:`cell_path_cost`
    (``nan`` when not given). ``poses``, from planners in (x, y, yaw) (``hybrid_astar``),
    is an (M, 3) array of the path's poses (x_m, y_m, yaw_rad), start first; None from
    planners that give cells only.
    """

    method: str
    heuristic: str
    cells: np.ndarray
    length_cells: float
    length_m: float
    nodes_expanded: int
    expansions: np.ndarray | None
    search_wall_time_s: float
    cost_cells: float = math.nan
    poses: np.ndarray | None = None

    def world_points(self, spec: GridSpec) -> np.ndarray:
        """The path's cell centres as an (N, 2) array of world (x, y) in metres."""
        return spec.cells_to_world(self.cells)


def steps_length(steps: int, diagonal: int) -> float:
    """Length in cells of ``steps`` steps between neighbouring cells of which
    ``diagonal`` are diagonal: 1 per straight step and sqrt(2) per diagonal one."""
    return (steps - diagonal) + diagonal * math.sqrt(2.0)


def cell_path_length(cells: np.ndarray) -> float:
    """Length in cells of a path of neighbouring cells: 1 per straight step and
    sqrt(2) per diagonal one."""
    if len(cells) < 2:
        return 0.0
    steps = np.abs(np.diff(np.asarray(cells, dtype=np.int64), axis=0))
    diagonal = int(np.count_nonzero((steps[:, 0] == 1) & (steps[:, 1] == 1)))
    return steps_length(len(steps), diagonal)


def entered_path_cost(cells: np.ndarray, entered: np.ndarray) -> float:
    """Cost in cells of a path of neighbouring cells when its k-th step costs its
    length (1 or sqrt(2)) times ``1 + entered[k]``, ``entered`` being the penalty of
    the cell that step enters (``cells[k + 1]``)."""
    if len(cells) < 2:
        return 0.0
    steps = np.abs(np.diff(np.asarray(cells, dtype=np.int64), axis=0))
    lengths = np.where((steps[:, 0] == 1) & (steps[:, 1] == 1), math.sqrt(2.0), 1.0)
    return float(np.sum(lengths * (1.0 + entered)))


def cell_path_cost(cells: np.ndarray, penalty: np.ndarray) -> float:
    """Cost in cells of a path of neighbouring cells when a step into cell c costs its
    length (1 or sqrt(2)) times ``1 + penalty[c]``; ``penalty`` is (rows, cols). The
    start cell is not charged."""
    if len(cells) < 2:
        return 0.0
    cells = np.asarray(cells, dtype=np.int64)
    return entered_path_cost(cells, penalty[cells[1:, 0], cells[1:, 1]])
