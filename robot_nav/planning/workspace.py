"""The buffers a planner's searches reuse between queries (:class:`SearchWorkspace`):
sized once per grid size, never cleared, each query stamped with a generation of its
own, and the padded layout of the traversable mask (:func:`pad_mask`).

Workspaces: the kernels keep no state of their own; the caller passes the buffers (see
:class:`SearchWorkspace`) and a generation number, so that
nothing is cleared or allocated per query but the path returned. A node's ``best_g``
and ``parent_step`` are valid only where ``mark[node] >= generation``: ``mark ==
generation`` means reached (open), ``generation + 1`` closed, anything lower not yet
reached in this query. The caller advances the generation by 2 per query. ``heap``
holds two heaps of ``capacity`` entries each, an entry being three float64 (f, -g,
node) side by side, so that a sift step reads one place rather than three arrays; a
search that would overflow a heap stops with
:data:`~robot_nav.planning.kernels.STATUS_HEAP_FULL` and the caller
repeats it with bigger heaps (the repeat searches exactly as an unbounded heap would).
"""

from __future__ import annotations

import numba
import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.grid.inflate import InflatedGrid


@numba.njit(cache=True)
def pad_mask(free: np.ndarray, rows: int, cols: int, passable: np.ndarray) -> None:
    """Write the flat bool ``free`` mask of a rows x cols grid into the bool
    ``passable`` (at least ``(rows + 2) * (cols + 2)`` long) with a blocked one-cell
    border: the kernels' padded layout."""
    width = cols + 2
    passable[: (rows + 2) * width] = False
    for row in range(rows):
        base = (row + 1) * width + 1
        for col in range(cols):
            passable[base + col] = free[row * cols + col]


NO_COSTS = np.zeros(0, dtype=np.uint8)
"""The kernels' "no costs" cost array (empty)."""

NO_COUNTS = np.zeros(0, dtype=np.int32)
"""The kernels' "no per-cell counts" array (empty)."""

_MARK_LIMIT = np.iinfo(np.int32).max
"""Generations (stamps in the int32 ``mark`` buffer) must stay below this."""


class SearchWorkspace:
    """The buffers a planner's searches reuse: sized once per grid size (only ever
    grown), never cleared between queries.

    ``passable`` is the bound grid's traversable mask on the kernels' padded layout
    (see :mod:`robot_nav.planning.kernels`); ``best_g``, ``mark`` and ``parent_step``
    hold two sides of per-cell state (bidirectional search uses both); ``heap`` holds
    two heaps of ``heap_capacity`` entries (key, tie, node). Per-cell state is valid only
    where ``mark`` holds the current generation or the one after it, so starting a query
    is :meth:`next_generation`, not a clear.

    ``heap_capacity``: the heaps' first size in entries; None sizes them to the largest
    bound grid's cell count, which nearly every search stays within (a search that does
    not is repeated with doubled heaps, see :meth:`grow_heaps`).
    Raises ParameterError for a capacity below 1.
    """

    def __init__(self, heap_capacity: int | None = None) -> None:
        if heap_capacity is not None and heap_capacity < 1:
            raise ParameterError(f"heap_capacity must be at least 1, got {heap_capacity}")
        self.grid: InflatedGrid | None = None
        self.passable = np.zeros(0, dtype=np.bool_)
        self.best_g = np.zeros(0)
        self.mark = np.zeros(0, dtype=np.int32)
        self.parent_step = np.zeros(0, dtype=np.int8)
        self.heap = np.zeros(0)
        self.heap_capacity = 0
        self._first_capacity = heap_capacity
        self.generation = 0
        self._costs: np.ndarray | None = None
        self._flat_costs = NO_COSTS

    def bound_to(self, grid: InflatedGrid) -> SearchWorkspace:
        """This workspace, bound to ``grid``: rebound (see :meth:`bind`) unless it is
        the grid object last bound (grids are frozen, so it has the same ``classes``
        array)."""
        if grid is not self.grid:
            self.bind(grid)
        return self

    def bind(self, grid: InflatedGrid) -> None:
        """Cache ``grid``'s traversable mask (O(cells)) and grow the buffers to its size
        if they are smaller; the previous grid's per-cell state is left to be ignored."""
        rows, cols = grid.spec.shape
        cells = (rows + 2) * (cols + 2)
        if self.passable.shape[0] < cells:
            self.passable = np.zeros(cells, dtype=np.bool_)
            self.best_g = np.empty(2 * cells)
            self.mark = np.zeros(2 * cells, dtype=np.int32)
            self.parent_step = np.zeros(2 * cells, dtype=np.int8)
        if self.heap_capacity == 0 and self._first_capacity is not None:
            self._resize_heaps(self._first_capacity)
        elif self.heap_capacity < cells and self._first_capacity is None:
            self._resize_heaps(cells)
        pad_mask(np.ascontiguousarray(grid.traversable).reshape(-1), rows, cols, self.passable)
        self.grid = grid

    def next_generation(self) -> int:
        """Start a query: the generation its per-cell state is stamped with (every
        other state becomes unset). Clears ``mark`` once every billion queries, when
        the int32 stamps would overflow."""
        if self.generation + 3 >= _MARK_LIMIT:
            self.mark.fill(0)
            self.generation = 0
        self.generation += 2
        return self.generation

    def grow_heaps(self) -> None:
        """Double the heaps' capacity (after a search stopped on a full heap)."""
        self._resize_heaps(2 * self.heap_capacity)

    def flat_costs(self, costs: np.ndarray | None) -> np.ndarray:
        """``costs`` (rows, cols) as the kernels' flat array, or the empty one for None.
        A C-contiguous array's flat view is kept while the same array comes back, so it
        follows writes into that array."""
        if costs is None:
            return NO_COSTS
        if costs is self._costs:
            return self._flat_costs
        flat = np.ascontiguousarray(costs).reshape(-1)
        if costs.flags.c_contiguous:
            self._costs, self._flat_costs = costs, flat
        return flat

    def _resize_heaps(self, capacity: int) -> None:
        self.heap_capacity = capacity
        self.heap = np.empty(3 * 2 * capacity)
