"""A live costmap: Nav2's static, obstacle and inflation layers over one grid.

* The **static layer** is the rasterised map: the world's :class:`InflatedGrid` and its
  inflation :class:`Costmap`, never changed.
* The **obstacle layer** holds the cells a range sensor marked. Each scan first clears
  every marked cell its rays pass through (raytracing from the sensor, between
  ``raytrace_min_range`` and ``raytrace_max_range``; a ray without a return clears to
  ``raytrace_max_range``), then marks the cell of every return between
  ``obstacle_min_range`` and ``obstacle_max_range``, as Nav2's obstacle layer does. The
  cell marked is the one ``mark_depth_cells`` beyond the return along its ray, and a
  return within ``static_match_cells`` (centre to centre) of a mapped obstacle cell is
  that obstacle, seen where the rasterisation put it up to a cell away, and is not marked.
* The **inflation layer** inflates both: the combined cost of a cell is the larger of the
  static cost and the cost of its distance to the nearest marked cell (cost falls with
  distance, so this is the cost of the distance to the nearest obstacle of either layer),
  and the combined grid class is INFLATED within the grid's inflation radius of a mark.

Updates are incremental: only cells within the inflation radius of a cell whose mark
changed are recomputed, by compiled kernels, so the result equals inflating the union
of the map's obstacles and the marks from scratch (tested).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numba
import numpy as np

from robot_nav.config.params import check, param
from robot_nav.costmap.inflation import LETHAL, Costmap, any_marked_within, inflation_cost
from robot_nav.errors import field_error
from robot_nav.grid.inflate import InflatedGrid

_FAR = np.iinfo(np.int32).max
"""Squared distance (cells) stored for a cell with no mark within the update radius."""


@dataclass(frozen=True)
class ObstacleLayerParams:
    """The obstacle layer's ranges (metres, Nav2's names), where a return is marked
    (``mark_depth_cells`` beyond it along the ray) and how near a mapped obstacle a
    return is taken for that obstacle (``static_match_cells``, cell centre to centre).

    Defaults, measured on the bundled sweeps (``docs/results.md`` section 10 gives the
    commands and figures):

    * ``obstacle_max_range`` 2.5 m as in Nav2, but ``raytrace_max_range`` 2.5 m, not
      Nav2's 3.0 m: with clearing reaching farther than marking, the rays that return
      from a box 2.5-3 m away clear the cells they pass and mark nothing, so the box's
      edges wear away as the robot backs off and the gap beside it opens again; the
      robot then swung between the route through that gap and the way round (timeouts in
      the warehouse clutter sweep; the figures are in ``docs/results.md`` section 10).
    * ``mark_depth_cells`` 0.5: the map calls a cell occupied when its centre lies inside
      an obstacle, while a return lies on the surface, in a cell whose centre is outside
      about half the time; marking the cell half a cell behind the return follows the
      map's rule (with 0, marks stood a cell proud of the boxes and closed goals 0.3 m
      from one).
    * ``static_match_cells`` 2.0: a wall's surface lies up to a cell and a half from the
      cells the rasterisation marked occupied for it, and a return near a wall's corner,
      taken half a cell on along its ray, up to two (with 1.5, single cells at wall ends
      were marked on the mapped sweeps).

    Raises ParameterError for a negative or non-finite value or a minimum above its maximum.
    """

    SECTION: ClassVar[str] = "costmap"

    obstacle_min_range_m: float = param(
        0.0, yaml="obstacle_min_range", unit="m", min=0, doc="returns nearer than this mark nothing"
    )
    obstacle_max_range_m: float = param(
        2.5, yaml="obstacle_max_range", unit="m", min=0, doc="returns farther than this mark nothing"
    )
    raytrace_min_range_m: float = param(
        0.0, yaml="raytrace_min_range", unit="m", min=0, doc="a ray clears cells from this range"
    )
    raytrace_max_range_m: float = param(
        2.5, yaml="raytrace_max_range", unit="m", min=0, doc="a ray clears cells up to this range"
    )
    mark_depth_cells: float = param(
        0.5, unit="cells", min=0, doc="a return is marked this far beyond it along the ray"
    )
    static_match_cells: float = param(
        2.0, unit="cells", min=0, doc="a return this near a mapped obstacle is taken for it"
    )

    def __post_init__(self) -> None:
        check(self)
        for low, high in (
            ("obstacle_min_range_m", "obstacle_max_range_m"),
            ("raytrace_min_range_m", "raytrace_max_range_m"),
        ):
            if getattr(self, low) > getattr(self, high):
                raise field_error(type(self), low, f"must not exceed {high}")


@numba.njit(cache=True)
def _clear_ray(marked, x0, y0, dx, dy, begin, end, changed, count):  # type: ignore[no-untyped-def]
    """Unmark the cells the segment from ``begin`` to ``end`` cells along the unit
    direction (dx, dy) from (x0, y0) passes through (grid traversal after Amanatides and
    Woo), leaving out the cell the segment ends in; record each unmarked cell."""
    rows, cols = marked.shape
    x, y = x0 + dx * begin, y0 + dy * begin
    col, row = math.floor(x), math.floor(y)
    end_col, end_row = math.floor(x0 + dx * end), math.floor(y0 + dy * end)
    step_col = 1 if dx > 0 else -1
    step_row = 1 if dy > 0 else -1
    delta_col = abs(1.0 / dx) if dx != 0.0 else math.inf
    delta_row = abs(1.0 / dy) if dy != 0.0 else math.inf
    next_col = ((col + 1 - x) if dx > 0 else (x - col)) * delta_col if dx != 0.0 else math.inf
    next_row = ((row + 1 - y) if dy > 0 else (y - row)) * delta_row if dy != 0.0 else math.inf
    travelled = 0.0
    length = end - begin
    while travelled <= length:
        if row == end_row and col == end_col:
            break
        if not (0 <= row < rows and 0 <= col < cols):
            break
        if marked[row, col]:
            marked[row, col] = False
            changed[count] = row * cols + col
            count += 1
        if next_col < next_row:
            travelled = next_col
            next_col += delta_col
            col += step_col
        else:
            travelled = next_row
            next_row += delta_row
            row += step_row
    return count


_EVERY_RAY = np.zeros(0, dtype=np.bool_)
"""The ``markable`` of a scan whose every ray may mark."""


@numba.njit(cache=True)
def _apply_scan(  # type: ignore[no-untyped-def]
    marked,
    static_distance_cells,
    x0,
    y0,
    angles,
    ranges,
    obstacle_min,
    obstacle_max,
    raytrace_min,
    raytrace_max,
    mark_depth,
    match_cells,
    clear,
    markable,
    changed,
):
    """Clear along every ray (when ``clear``), then mark every return of a ray
    ``markable`` allows (an empty array: every ray) (all lengths in cells); the flat
    indices of the cells whose mark changed are written to ``changed``; returns how
    many."""
    rows, cols = marked.shape
    count = 0
    for i in range(len(angles) if clear else 0):
        distance = ranges[i]
        if math.isnan(distance):
            continue
        end = min(distance, raytrace_max)
        if end > raytrace_min:
            count = _clear_ray(
                marked,
                x0,
                y0,
                math.cos(angles[i]),
                math.sin(angles[i]),
                raytrace_min,
                end,
                changed,
                count,
            )
    every_ray = len(markable) == 0
    for i in range(len(angles)):
        distance = ranges[i]
        if not (obstacle_min <= distance <= obstacle_max) or not (every_ray or markable[i]):
            continue
        col = math.floor(x0 + math.cos(angles[i]) * (distance + mark_depth))
        row = math.floor(y0 + math.sin(angles[i]) * (distance + mark_depth))
        if not (0 <= row < rows and 0 <= col < cols) or static_distance_cells[row, col] <= match_cells:
            continue
        if marked[row, col]:
            continue
        marked[row, col] = True
        changed[count] = row * cols + col
        count += 1
    return count


@numba.njit(cache=True)
def _reinflate(  # type: ignore[no-untyped-def]
    marked,
    mark_d2,
    static_cost,
    static_classes,
    static_distance_m,
    cost,
    classes,
    distance_m,
    cost_table,
    inflated_d2,
    radius_cells,
    radius2,
    resolution_m,
    row_lo,
    row_hi,
    col_lo,
    col_hi,
):
    """Recompute the combined layers for every cell within ``radius_cells`` of the box of
    rows [row_lo, row_hi] and columns [col_lo, col_hi]."""
    rows, cols = marked.shape
    r0, r1 = max(0, row_lo - radius_cells), min(rows - 1, row_hi + radius_cells)
    c0, c1 = max(0, col_lo - radius_cells), min(cols - 1, col_hi + radius_cells)
    for row in range(r0, r1 + 1):
        for col in range(c0, c1 + 1):
            mark_d2[row, col] = _FAR
    for row in range(max(0, r0 - radius_cells), min(rows - 1, r1 + radius_cells) + 1):
        for col in range(max(0, c0 - radius_cells), min(cols - 1, c1 + radius_cells) + 1):
            if not marked[row, col]:
                continue
            for near_row in range(max(r0, row - radius_cells), min(r1, row + radius_cells) + 1):
                drow = near_row - row
                for near_col in range(max(c0, col - radius_cells), min(c1, col + radius_cells) + 1):
                    dcol = near_col - col
                    d2 = drow * drow + dcol * dcol
                    if d2 <= radius2 and d2 < mark_d2[near_row, near_col]:
                        mark_d2[near_row, near_col] = d2
    for row in range(r0, r1 + 1):
        for col in range(c0, c1 + 1):
            d2 = mark_d2[row, col]
            static_class = static_classes[row, col]
            if marked[row, col]:
                cost[row, col] = 254
                classes[row, col] = 2  # OCCUPIED
                distance_m[row, col] = 0.0
                continue
            cost[row, col] = static_cost[row, col]
            classes[row, col] = static_class
            distance_m[row, col] = static_distance_m[row, col]
            if d2 == _FAR:
                continue
            if cost_table[d2] > cost[row, col]:
                cost[row, col] = cost_table[d2]
            if static_class == 0 and d2 <= inflated_d2:
                classes[row, col] = 1  # INFLATED
            mark_m = math.sqrt(d2) * resolution_m
            if mark_m < distance_m[row, col]:
                distance_m[row, col] = mark_m


class LiveCostmap:
    """The layered costmap of one world, updated from range scans during an episode.

    ``grid`` and ``costmap`` are views whose arrays change in place with every update
    (what a controller reads at each tick); :meth:`snapshot` gives frozen copies (what a
    planner gets). ``costmap.obstacle_distance_m`` stays the static layer's distance
    transform and ``costmap.marks`` is the obstacle layer, so a controller can prove a
    region clear with :meth:`Costmap.clear_within`.
    """

    def __init__(
        self, static_grid: InflatedGrid, static_costmap: Costmap, params: ObstacleLayerParams
    ) -> None:
        self.params = params
        self.static_grid = static_grid
        self.static_costmap = static_costmap
        spec = static_grid.spec
        resolution_m = spec.resolution_m
        radius_m = max(static_costmap.params.inflation_radius_m, static_grid.radius_m)
        # cells whose centres lie within the radius of a mark: squared distances (cells)
        # up to radius2, inside a window of radius_cells rows and columns
        self._radius2 = math.floor((radius_m / resolution_m) ** 2 + 1e-9)
        self._radius_cells = math.ceil(math.sqrt(self._radius2))
        squares = np.arange(self._radius2 + 1, dtype=np.float64)
        self._cost_table = inflation_cost(
            np.sqrt(squares) * resolution_m, static_costmap.params, resolution_m
        )
        self._cost_table[0] = LETHAL
        tolerance = 1e-9
        self._inflated_d2 = math.floor((static_grid.radius_m / resolution_m) ** 2 + tolerance)
        self._static_distance_cells = static_grid.clearance_m / resolution_m
        self.marked = np.zeros(spec.shape, dtype=np.bool_)
        self._mark_d2 = np.full(spec.shape, _FAR, dtype=np.int32)
        self._classes = static_grid.classes.copy()
        self._cost = static_costmap.cost.copy()
        self._distance_m = static_grid.clearance_m.copy()
        self._changed = np.zeros(0, dtype=np.int64)
        self.grid = InflatedGrid(spec, self._classes, self._distance_m, static_grid.radius_m)
        self.costmap = Costmap(
            spec, self._cost, static_costmap.params, static_costmap.obstacle_distance_m, marks=self.marked
        )
        self._marked_cells = 0
        self.version = 0
        """Counts the updates that changed a cell's mark."""

    def reset(self) -> None:
        """Forget every mark: back to the static layer (a new episode)."""
        if self.marked.any():
            self.marked[:] = False
            self._classes[:] = self.static_grid.classes
            self._cost[:] = self.static_costmap.cost
            self._distance_m[:] = self.static_grid.clearance_m
        self._marked_cells = 0
        self.version = 0

    def update(
        self,
        origin_xy_m: tuple[float, float],
        angles_rad: np.ndarray,
        ranges_m: np.ndarray,
        markable: np.ndarray | None = None,
    ) -> int:
        """Clear and mark with one scan taken at ``origin_xy_m``: ray i points along world
        angle ``angles_rad[i]`` and returned at ``ranges_m[i]`` metres (``inf``: no return,
        ``nan``: no valid reading); a ray whose ``markable[i]`` is False clears but marks
        nothing (a return on a person, whom the people layer marks instead). Returns how
        many cells changed their mark (one cleared and marked again by the same scan has
        not); ``version`` counts the updates that changed one."""
        spec, params = self.grid.spec, self.params
        resolution_m = spec.resolution_m
        angles = np.asarray(angles_rad, dtype=np.float64)
        ranges = np.asarray(ranges_m, dtype=np.float64) / resolution_m
        # room for every cell a ray can clear (no ray clears beyond the raytrace range) and
        # every mark: a bound that does not depend on the scan
        needed = len(angles) * (int(params.raytrace_max_range_m / resolution_m * 2) + 4)
        if len(self._changed) < needed:
            self._changed = np.zeros(needed, dtype=np.int64)
        count = _apply_scan(
            self.marked,
            self._static_distance_cells,
            (origin_xy_m[0] - spec.origin_x_m) / resolution_m,
            (origin_xy_m[1] - spec.origin_y_m) / resolution_m,
            angles,
            ranges,
            params.obstacle_min_range_m / resolution_m,
            params.obstacle_max_range_m / resolution_m,
            params.raytrace_min_range_m / resolution_m,
            params.raytrace_max_range_m / resolution_m,
            params.mark_depth_cells,
            params.static_match_cells,
            self._marks_within(origin_xy_m, params.raytrace_max_range_m),
            _EVERY_RAY if markable is None else np.ascontiguousarray(markable, dtype=np.bool_),
            self._changed,
        )
        if count == 0:
            return 0
        # a cell is listed once per flip: cleared and marked again in one scan, it is
        # as it was
        cells, flips = np.unique(self._changed[:count], return_counts=True)
        changed = cells[flips % 2 == 1]
        if len(changed):
            self._refresh(changed)
        return len(changed)

    def _marks_within(self, origin_xy_m: tuple[float, float], reach_m: float) -> bool:
        """Whether any cell within ``reach_m`` (rows and columns) of the origin is marked:
        else no ray can clear anything."""
        if self._marked_cells == 0:
            return False
        spec = self.grid.spec
        col = math.floor((origin_xy_m[0] - spec.origin_x_m) / spec.resolution_m)
        row = math.floor((origin_xy_m[1] - spec.origin_y_m) / spec.resolution_m)
        return bool(any_marked_within(self.marked, row, col, math.ceil(reach_m / spec.resolution_m) + 1))

    @property
    def marked_cells(self) -> int:
        """How many cells the obstacle layer marks now."""
        return self._marked_cells

    def clear_around(self, x_m: float, y_m: float, reset_distance_m: float) -> int:
        """Unmark every cell whose centre lies in the square of side ``reset_distance_m``
        centred on (x_m, y_m) (Nav2's clear-around-robot); returns how many were marked."""
        spec = self.grid.spec
        half = reset_distance_m / 2.0
        col_lo = max(0, math.ceil((x_m - half - spec.origin_x_m) / spec.resolution_m - 0.5))
        col_hi = min(spec.cols - 1, math.floor((x_m + half - spec.origin_x_m) / spec.resolution_m - 0.5))
        row_lo = max(0, math.ceil((y_m - half - spec.origin_y_m) / spec.resolution_m - 0.5))
        row_hi = min(spec.rows - 1, math.floor((y_m + half - spec.origin_y_m) / spec.resolution_m - 0.5))
        if row_lo > row_hi or col_lo > col_hi:
            return 0
        window = self.marked[row_lo : row_hi + 1, col_lo : col_hi + 1]
        rows, cols = np.nonzero(window)
        if len(rows) == 0:
            return 0
        window[:] = False
        self._refresh((rows + row_lo) * spec.cols + cols + col_lo)
        return len(rows)

    def _refresh(self, changed_flat: np.ndarray) -> None:
        # every cell listed flipped once: a mark gained or lost
        self._marked_cells += 2 * int(np.count_nonzero(self.marked.flat[changed_flat])) - len(changed_flat)
        cols = self.grid.spec.cols
        rows_changed, cols_changed = np.divmod(changed_flat, cols)
        _reinflate(
            self.marked,
            self._mark_d2,
            self.static_costmap.cost,
            self.static_grid.classes,
            self.static_grid.clearance_m,
            self._cost,
            self._classes,
            self._distance_m,
            self._cost_table,
            self._inflated_d2,
            self._radius_cells,
            self._radius2,
            self.grid.spec.resolution_m,
            int(rows_changed.min()),
            int(rows_changed.max()),
            int(cols_changed.min()),
            int(cols_changed.max()),
        )
        self.version += 1

    def snapshot(self) -> tuple[InflatedGrid, Costmap]:
        """Frozen copies of the combined grid and costmap (the grid's ``clearance_m`` is
        exact within the inflation radius of every mark and the map's beyond)."""
        grid = InflatedGrid(self.grid.spec, self._classes.copy(), self._distance_m.copy(), self.grid.radius_m)
        costmap = Costmap(
            self.grid.spec,
            self._cost.copy(),
            self.costmap.params,
            self.costmap.obstacle_distance_m,
            marks=self.marked.copy(),
        )
        return grid, costmap
