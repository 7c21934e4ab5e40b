"""Path post-processing of the paper's section 3: turning-point evaluation and node
optimisation, turning a grid path into a shorter waypoint polyline."""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from robot_nav.costmap.inflation import Costmap
from robot_nav.errors import ParameterError
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import GridSpec
from robot_nav.planning.result import PlanResult


@dataclass(frozen=True, eq=False)
class Path:
    """A waypoint polyline in world coordinates: ``points_m`` is (N, 2) of (x, y)."""

    points_m: np.ndarray

    @property
    def length_m(self) -> float:
        """Total length in metres."""
        if len(self.points_m) < 2:
            return 0.0
        return float(np.linalg.norm(np.diff(self.points_m, axis=0), axis=1).sum())

    @classmethod
    def from_cells(cls, spec: GridSpec, cells_rc: np.ndarray) -> Path:
        """The polyline through the centres of the given (row, col) cells."""
        return cls(spec.cells_to_world(cells_rc))


def turning_points(cells: np.ndarray) -> np.ndarray:
    """Indices of the key points of a cell path: the start, every cell where the step
    direction changes, and the goal (equation 3 of the paper)."""
    cells = np.asarray(cells, dtype=np.int64)
    if len(cells) <= 2:
        return np.arange(len(cells))
    steps = np.diff(cells, axis=0)
    changes = np.flatnonzero(np.any(steps[1:] != steps[:-1], axis=1)) + 1
    return np.concatenate([[0], changes, [len(cells) - 1]])


@numba.njit(cache=True)
def segment_is_free(free: np.ndarray, row0: int, col0: int, row1: int, col1: int) -> bool:
    """True if the straight segment between the centres of two cells touches only free
    cells. Exact grid traversal; where the segment passes through a cell corner, both
    cells beside the corner must be free too (the no-corner-cutting rule)."""
    dcol = abs(col1 - col0)
    drow = abs(row1 - row0)
    step_col = 1 if col1 > col0 else -1
    step_row = 1 if row1 > row0 else -1
    row, col = row0, col0
    if not free[row, col]:
        return False
    crossed_cols = 0
    crossed_rows = 0
    while crossed_cols < dcol or crossed_rows < drow:
        # compare when the segment next crosses a vertical and a horizontal cell edge
        decision = (1 + 2 * crossed_cols) * drow - (1 + 2 * crossed_rows) * dcol
        if decision == 0:
            if not free[row, col + step_col] or not free[row + step_row, col]:
                return False
            col += step_col
            row += step_row
            crossed_cols += 1
            crossed_rows += 1
        elif decision < 0:
            col += step_col
            crossed_cols += 1
        else:
            row += step_row
            crossed_rows += 1
        if not free[row, col]:
            return False
    return True


@numba.njit(cache=True)
def _visible_run(free: np.ndarray, key_cells: np.ndarray) -> np.ndarray:
    kept = np.empty(key_cells.shape[0], dtype=np.int64)
    kept[0] = 0
    count = 1
    current = 0
    last = key_cells.shape[0] - 1
    while current < last:
        reach = current + 1
        while reach < last and segment_is_free(
            free,
            key_cells[current, 0],
            key_cells[current, 1],
            key_cells[reach + 1, 0],
            key_cells[reach + 1, 1],
        ):
            reach += 1
        kept[count] = reach
        count += 1
        current = reach
    return kept[:count]


def shortcut_mask(
    grid: InflatedGrid, costmap: Costmap | None = None, max_cost: int | None = None
) -> np.ndarray:
    """The cells a node-optimisation shortcut may cross: the grid's traversable (FREE)
    cells, and with a cost threshold only those whose cost is <= ``max_cost``.

    ``costmap`` without ``max_cost`` sets no threshold. Raises ParameterError for
    ``max_cost`` without a costmap, a ``max_cost`` outside 0..255, or a costmap of
    another grid.
    """
    if costmap is not None and costmap.spec != grid.spec:
        raise ParameterError(f"costmap spec {costmap.spec} does not match the grid's {grid.spec}")
    free = grid.traversable
    if max_cost is None:
        return free
    if costmap is None:
        raise ParameterError(f"max_cost {max_cost} needs a costmap; pass one or drop max_cost")
    if isinstance(max_cost, bool) or not isinstance(max_cost, int | np.integer) or not 0 <= max_cost <= 255:
        raise ParameterError(f"max_cost must be an integer cost from 0 to 255, got {max_cost!r}")
    return free & (costmap.cost <= max_cost)


def optimise_nodes(
    grid: InflatedGrid,
    cells: np.ndarray,
    key_indices: np.ndarray,
    costmap: Costmap | None = None,
    max_cost: int | None = None,
) -> np.ndarray:
    """Node optimisation: from each kept key point, skip ahead over the following key
    points for as long as the straight segment to the next one stays free, and keep the
    last one reached. Returns the kept indices into ``cells`` (start and goal always
    kept). Each key point is tried once from each kept point, so long paths with
    thousands of key points stay fast.

    Consecutive key points are joined by a straight run of the grid path, so a jump of
    one is always free; a straight segment is never longer than the grid path between
    its ends, so the result is never longer than the path.

    With a ``costmap`` and ``max_cost``, a shortcut (a jump over at least one key point)
    is taken only when every cell it touches is traversable and costs at most
    ``max_cost``, so smoothing never pulls the path into higher-cost space than that; the
    grid path's own runs between consecutive key points are kept as they are. Without
    ``max_cost`` the result is exactly that without a costmap. Raises ParameterError as
    :func:`shortcut_mask` does.
    """
    allowed = shortcut_mask(grid, costmap, max_cost)
    cells = np.asarray(cells, dtype=np.int64)
    key_indices = np.asarray(key_indices, dtype=np.int64)
    if len(key_indices) <= 2:
        return key_indices
    kept = _visible_run(allowed, np.ascontiguousarray(cells[key_indices]))
    return key_indices[kept]


def smooth_path(
    grid: InflatedGrid, plan: PlanResult, costmap: Costmap | None = None, max_cost: int | None = None
) -> Path:
    """The optimised waypoint polyline of a plan, in world coordinates (cost threshold
    as in :func:`optimise_nodes`)."""
    keys = turning_points(plan.cells)
    kept = optimise_nodes(grid, plan.cells, keys, costmap, max_cost)
    return Path.from_cells(grid.spec, plan.cells[kept])
