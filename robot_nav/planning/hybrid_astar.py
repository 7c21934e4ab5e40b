"""``hybrid_astar``: a footprint-aware planner in (x, y, yaw) for a differential drive, in
the manner of Nav2's Smac State Lattice / Hybrid-A* planners.

It searches the state lattice of :mod:`robot_nav.planning.lattice`: cell centres times
``angle_quantization_bins`` headings, moved between by straight moves along the heading,
turning moves to the next heading of about ``minimum_turning_radius`` (none when it is 0)
and, a differential drive, turns in place by one heading; backwards too with
``allow_reverse_expansion``.
Every motion's footprint sweep is tested against the lethal cells (never a false "free",
see :mod:`~robot_nav.planning.lattice`); the heuristic is the obstacle-aware distance
field from the goal (:func:`~robot_nav.planning.lattice_kernels.distance_heuristic`),
admissible and consistent, so the path is the cheapest on the lattice (with
``change_penalty`` 0: that penalty makes a move's cost depend on the move before, and a
state keeps the first way it was reached at its cheapest, as in Nav2).

The grid it expects: the occupancy grid inflated by the footprint's *inscribed* radius
(or less). Its FREE cells are where the centre may be (UNKNOWN ones too with
``allow_unknown``); its OCCUPIED cells are lethal, and so are UNKNOWN ones without
``allow_unknown``, and, when a costmap is given, the costmap's LETHAL cells (and its
NO_INFORMATION ones without ``allow_unknown``). A grid inflated by the circumscribed
radius plans as a round robot would: the footprint test then only adds to it.

The costmap, when given (same grid spec), also prices cells: a move ending in a cell of
cost v costs its length times ``1 + cost_penalty * min(v, 252) / 252``. Costs are in cells.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from robot_nav.config.params import param
from robot_nav.costmap.inflation import LETHAL, MAX_NON_OBSTACLE, NO_INFORMATION, Costmap
from robot_nav.errors import GoalOccupied, NoPathFound, OutOfBounds, ParameterError, StartOccupied
from robot_nav.grid.distance_transform import distance_to_mask
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.kernel_clock import work_clock
from robot_nav.planning import lattice_kernels as kernels
from robot_nav.planning.lattice import HEADING_BINS, Lattice, build_lattice, crossed_cells
from robot_nav.planning.result import PlanResult

Cell = tuple[int, int]
Footprint = tuple[tuple[float, float], ...]
_MapKey = tuple[InflatedGrid, Costmap | None, bool, bool]
"""What a map view is made of: the grid, the costmap, allow_unknown and whether costs price."""

DEFAULT_FOOTPRINT: Footprint = ((0.15, 0.15), (-0.15, 0.15), (-0.15, -0.15), (0.15, -0.15))
"""A 0.3 m square about the base's origin; the run set-up passes the robot's own."""


_LEAST = {
    "minimum_turning_radius": 0.0,
    "reverse_penalty": 1.0,
    "non_straight_penalty": 1.0,
    "change_penalty": 0.0,
    "rotation_penalty": 0.0,
    "cost_penalty": 0.0,
}
"""The least value of each number parameter."""


@dataclass(frozen=True)
class HybridAStarParams:
    """Parameters of :class:`HybridAStarPlanner`, under Nav2's Smac planner names.

    ``footprint``: the robot's outline in its base frame, metres, counter-clockwise or
    not, at least 3 points with the origin inside (Nav2's ``footprint``; any (N, 2)
    sequence is taken and kept as a tuple of pairs). ``angle_quantization_bins``: the
    number of headings, 4, 8 or 16 (the grid's move directions, see
    :mod:`~robot_nav.planning.lattice`). ``allow_reverse_expansion``: also drive
    backwards, each backward move costing ``reverse_penalty`` (>= 1) times a forward one.
    ``minimum_turning_radius`` (metres, >= 0): the radius of the turning moves (0: none,
    the robot turns in place only); ``non_straight_penalty`` (>= 1) multiplies a turning
    move's cost and ``change_penalty`` (>= 0) is added to that factor unless the move
    before turned the same way. ``rotation_penalty`` (>= 0): the cost (cells) of one turn
    in place to the next heading, times the cell's cost pricing. ``cost_penalty`` (>= 0):
    how strongly the costmap prices cells (see the module docstring). ``max_iterations``: expansions
    before giving up (-1: none). ``allow_unknown``: unknown cells are passable.
    ``count_expansions`` (not a scenario key): fill ``PlanResult.expansions`` with the
    expansions per cell (all headings together).

    Raises ParameterError naming the key of a value out of range.
    """

    footprint: Footprint = param(
        DEFAULT_FOOTPRINT,
        unit="m",
        doc="the robot's outline in its base frame (>= 3 [x, y] points round the origin)",
    )
    angle_quantization_bins: int = param(16, doc="the number of headings: 4, 8 or 16")
    minimum_turning_radius: float = param(0.4, unit="m", min=0, doc="radius of the turning moves (0: none)")
    allow_reverse_expansion: bool = param(False, doc="also drive backwards")
    reverse_penalty: float = param(2.1, min=1, doc="a backward move's cost, times a forward one's")
    non_straight_penalty: float = param(1.2, min=1, doc="multiplies a turning move's cost")
    change_penalty: float = param(
        0.0, min=0, doc="added to that factor unless the move before turned the same way"
    )
    rotation_penalty: float = param(
        5.0, unit="cells", min=0, doc="cost of one turn in place to the next heading"
    )
    cost_penalty: float = param(2.0, min=0, doc="how strongly the costmap prices cells")
    max_iterations: int = param(1_000_000, min=-1, doc="expansions before giving up (-1: none)")
    allow_unknown: bool = param(False, doc="unknown cells are passable")
    count_expansions: bool = dataclasses.field(default=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "footprint", checked_footprint(self.footprint))
        if self.angle_quantization_bins not in HEADING_BINS or isinstance(self.angle_quantization_bins, bool):
            raise ParameterError(
                f"angle_quantization_bins must be one of {', '.join(map(str, HEADING_BINS))}, "
                f"got {self.angle_quantization_bins!r}",
                key="angle_quantization_bins",
            )
        for key in ("allow_reverse_expansion", "allow_unknown", "count_expansions"):
            if not isinstance(getattr(self, key), bool):
                raise ParameterError(f"{key} must be true or false, got {getattr(self, key)!r}", key=key)
        for key, least in _LEAST.items():
            value = getattr(self, key)
            if (
                isinstance(value, bool)
                or not (isinstance(value, int | float) and math.isfinite(value))
                or value < least
            ):
                raise ParameterError(f"{key} must be a finite number >= {least:g}, got {value!r}", key=key)
        limit = self.max_iterations
        if isinstance(limit, bool) or not isinstance(limit, int) or limit < -1:
            raise ParameterError(
                f"max_iterations must be an integer >= -1, got {limit!r}", key="max_iterations"
            )


def checked_footprint(points: object) -> Footprint:
    """``points`` as a tuple of (x, y) float pairs. Raises ParameterError (key
    ``footprint``) unless they are at least 3 finite pairs enclosing a non-zero area
    with the origin strictly inside."""
    try:
        array = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(
            f"footprint must be a list of [x, y] points, got {points!r}", key="footprint"
        ) from None
    if array.ndim != 2 or array.shape[1] != 2 or len(array) < 3 or not np.isfinite(array).all():
        raise ParameterError(
            f"footprint must be at least 3 finite [x, y] points in metres, got {points!r}", key="footprint"
        )
    xs, ys = array[:, 0], array[:, 1]
    area = 0.5 * float(np.sum(xs * np.roll(ys, -1) - np.roll(xs, -1) * ys))
    if abs(area) < 1e-12 or not _origin_inside(array):
        raise ParameterError(
            "footprint must enclose an area with the robot's origin (0, 0) inside it", key="footprint"
        )
    return tuple((float(x), float(y)) for x, y in array)


def _origin_inside(polygon: np.ndarray) -> bool:
    """Whether (0, 0) lies strictly inside the polygon (even-odd rule; on an edge: no)."""
    inside = False
    for (x1, y1), (x2, y2) in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        if (
            abs(x1 * y2 - x2 * y1) < 1e-15
            and min(x1, x2) <= 0 <= max(x1, x2)
            and min(y1, y2) <= 0 <= max(y1, y2)
        ):
            return False
        if (y1 > 0) != (y2 > 0) and x1 - y1 * (x2 - x1) / (y2 - y1) > 0:
            inside = not inside
    return inside


def lattice_field(
    grid: InflatedGrid, costmap: Costmap | None, allow_unknown: bool, priced: bool
) -> kernels.LatticeField:
    """What the search reads of ``grid`` and ``costmap`` (see the module docstring);
    ``priced``: fill the costs (else zeros). Raises ParameterError for a costmap of
    another grid spec."""
    if costmap is not None and costmap.spec != grid.spec:
        raise ParameterError(f"costmap spec {costmap.spec} does not match the grid's {grid.spec}")
    unknown = grid.classes == CellClass.UNKNOWN
    lethal = grid.classes == CellClass.OCCUPIED
    if costmap is not None:
        lethal |= costmap.cost == LETHAL
        unknown |= costmap.cost == NO_INFORMATION
    if not allow_unknown:
        lethal |= unknown
    centre_ok = (grid.traversable | (unknown if allow_unknown else False)) & ~lethal
    bordered = np.pad(lethal, 1, constant_values=True)
    cost = np.zeros(grid.spec.shape)
    if priced and costmap is not None:
        cost = np.minimum(costmap.cost, MAX_NON_OBSTACLE).astype(np.float64) / MAX_NON_OBSTACLE
    return kernels.LatticeField(
        centre_ok=np.ascontiguousarray(centre_ok),
        lethal=np.ascontiguousarray(lethal),
        lethal_distance=np.ascontiguousarray(distance_to_mask(bordered)[1:-1, 1:-1]),
        cost=np.ascontiguousarray(cost),
    )


class HybridAStarPlanner:
    """The ``hybrid_astar`` planner (see the module docstring). Keeps the map view of
    the grid and costmap last planned on, recognised by identity (both are values: a
    live costmap's :meth:`~robot_nav.costmap.layers.LiveCostmap.snapshot` is a new one),
    and the heuristic of the goal last planned to; after writing into their arrays in
    place, call :meth:`bind`. Not safe to share between threads."""

    name: ClassVar[str] = "hybrid_astar"

    def __init__(self, params: HybridAStarParams | None = None) -> None:
        self.params = params or HybridAStarParams()
        self._field_of: _MapKey | None = None
        self._field: kernels.LatticeField | None = None
        self._heuristic_of: tuple[object, ...] = ()
        self._heuristic = np.zeros((0, 0))

    def bind(self, grid: InflatedGrid) -> None:
        """Forget the map view and the heuristic kept (the next plan derives them from
        its grid and costmap again), as after writing into a grid's or costmap's arrays
        in place. ``grid`` is not read: the 2-D planners' ``bind`` takes it."""
        del grid
        self._field, self._field_of, self._heuristic_of = None, None, ()

    def lattice(self, resolution_m: float) -> Lattice:
        """The lattice of the params' footprint on a grid of ``resolution_m`` cells."""
        params = self.params
        cells = tuple((x / resolution_m, y / resolution_m) for x, y in params.footprint)
        radius_cells = params.minimum_turning_radius / resolution_m
        return build_lattice(
            cells, params.angle_quantization_bins, params.allow_reverse_expansion, radius_cells
        )

    def plan(
        self,
        grid: InflatedGrid,
        start_cell: Cell,
        goal_cell: Cell,
        costmap: Costmap | None = None,
        *,
        start_yaw_rad: float | None = None,
        goal_yaw_rad: float | None = None,
    ) -> PlanResult:
        """A path whose footprint sweep touches no lethal cell, from the centre of
        ``start_cell`` (at ``start_yaw_rad``, or any heading where the footprint is free
        when None) to the centre of ``goal_cell`` (at ``goal_yaw_rad``'s nearest heading,
        or any). The result's ``poses`` are the lattice poses (x_m, y_m, yaw_rad), turns
        in place included; ``cells`` the cells the centre passes, each a neighbour of the
        one before; ``length_m`` the length the centre drives; ``cost_cells`` the search's
        cost. Raises OutOfBounds, StartOccupied, GoalOccupied (a cell the centre may not
        be in, or a footprint that collides there at every allowed heading), NoPathFound
        (also after ``max_iterations`` expansions), ParameterError for a costmap of
        another grid spec."""
        params = self.params
        lattice = self.lattice(grid.spec.resolution_m)
        field = self._field_for(grid, costmap)
        starts = self._endpoint_states(grid, lattice, field, start_cell, start_yaw_rad, "start")
        goals = self._endpoint_states(grid, lattice, field, goal_cell, goal_yaw_rad, "goal")
        query = kernels.LatticeQuery(
            start_states=starts,
            goal_row=int(goal_cell[0]),
            goal_col=int(goal_cell[1]),
            goal_heading=-1 if goal_yaw_rad is None else int(goals[0] % lattice.bins),
            heuristic=self._heuristic_for(lattice, field, goal_cell),
            max_iterations=params.max_iterations,
            rotation_penalty=float(params.rotation_penalty),
            reverse_penalty=float(params.reverse_penalty),
            non_straight_penalty=float(params.non_straight_penalty),
            change_penalty=float(params.change_penalty),
            cost_penalty=float(params.cost_penalty),
            counts=np.zeros(
                grid.spec.rows * grid.spec.cols if params.count_expansions else 0, dtype=np.int32
            ),
        )
        begin = work_clock()
        status, expanded, states, cost = kernels.lattice_search(lattice, field, query)
        elapsed_s = work_clock() - begin
        if status != kernels.STATUS_FOUND:
            why = (
                f"stopped after max_iterations ({params.max_iterations}) expansions"
                if status == kernels.STATUS_ITERATION_LIMIT
                else "no motion of the footprint joins them"
            )
            raise NoPathFound(
                f"no path from {_describe(grid, start_cell)} to {_describe(grid, goal_cell)} "
                f"({self.name} expanded {expanded} states): {why}",
                nodes_expanded=int(expanded),
            )
        counts = query.counts.reshape(grid.spec.shape) if params.count_expansions else None
        return _result(grid, lattice, states, (int(expanded), counts), float(cost), elapsed_s)

    def _field_for(self, grid: InflatedGrid, costmap: Costmap | None) -> kernels.LatticeField:
        """The map view of ``grid`` and ``costmap``: the one kept when they are the objects
        it was made of, or equal to them (a replan on a new snapshot of an unchanged
        live costmap keeps the view and the goal's heuristic too)."""
        params = self.params
        key: _MapKey = (grid, costmap, params.allow_unknown, params.cost_penalty > 0.0)
        if self._field is not None and _same(key, self._field_of):
            return self._field
        if self._field is None or not _equal_maps(key, self._field_of):
            self._field = lattice_field(grid, costmap, params.allow_unknown, params.cost_penalty > 0.0)
            self._heuristic_of = ()
        self._field_of = key
        return self._field

    def _heuristic_for(self, lattice: Lattice, field: kernels.LatticeField, goal_cell: Cell) -> np.ndarray:
        """The distance heuristic to ``goal_cell``, kept while the lattice, the field, the
        cost penalty and the goal stay the same."""
        penalty = float(self.params.cost_penalty)
        row, col = int(goal_cell[0]), int(goal_cell[1])
        kept = self._heuristic_of
        if not (kept and kept[0] is lattice and kept[1] is field and kept[2:] == (penalty, row, col)):
            self._heuristic = kernels.distance_heuristic(lattice, field, penalty, row, col)
            self._heuristic_of = (lattice, field, penalty, row, col)
        return self._heuristic

    def _endpoint_states(
        self,
        grid: InflatedGrid,
        lattice: Lattice,
        field: kernels.LatticeField,
        cell: Cell,
        yaw_rad: float | None,
        role: str,
    ) -> np.ndarray:
        """The states at ``cell`` whose footprint is free (the heading nearest ``yaw_rad``
        only, when given). Raises OutOfBounds, or StartOccupied / GoalOccupied by role."""
        row, col = int(cell[0]), int(cell[1])
        if not grid.spec.contains_cell(row, col):
            raise OutOfBounds(
                f"{role} cell (row {row}, col {col}) is outside the {grid.spec.rows} x {grid.spec.cols} grid"
            )
        error = StartOccupied if role == "start" else GoalOccupied
        if not field.centre_ok[row, col]:
            raise error(
                f"{role} {_describe(grid, cell)} is {grid.class_at(row, col).name.lower()} "
                f"(the robot's centre may only be in free cells of the inscribed inflation); move the {role}"
            )
        headings = range(lattice.bins) if yaw_rad is None else [_nearest_heading(lattice, yaw_rad)]
        pose_stamps = lattice.bins * lattice.per_heading
        free = [h for h in headings if kernels.stamp_free(lattice, field, pose_stamps + h, row, col)]
        if not free:
            at = "at every heading" if yaw_rad is None else f"at yaw {yaw_rad:.2f} rad"
            raise error(
                f"the footprint at {role} {_describe(grid, cell)} overlaps an obstacle {at}; move the {role}"
            )
        base = (row * grid.spec.cols + col) * lattice.bins
        return np.array([base + h for h in free], dtype=np.int64)


def _nearest_heading(lattice: Lattice, yaw_rad: float) -> int:
    """The lattice heading nearest ``yaw_rad`` (the first of two equally near)."""
    gaps = np.abs(np.remainder(lattice.heading_yaw - yaw_rad + math.pi, 2 * math.pi) - math.pi)
    return int(np.argmin(gaps))


def _describe(grid: InflatedGrid, cell: Cell) -> str:
    x_m, y_m = grid.spec.cell_to_world(*cell)
    return f"cell (row {cell[0]}, col {cell[1]}) at ({x_m:.2f}, {y_m:.2f}) m"


def _result(
    grid: InflatedGrid,
    lattice: Lattice,
    states: np.ndarray,
    expanded: tuple[int, np.ndarray | None],
    cost: float,
    elapsed_s: float,
) -> PlanResult:
    """The PlanResult of a lattice path (states start first), ``expanded`` the states
    expanded and the per-cell counts (or None)."""
    bins, cols = lattice.bins, grid.spec.cols
    cells_of = states // bins
    rc = np.column_stack([cells_of // cols, cells_of % cols])
    chain = [tuple(int(v) for v in rc[0])]
    length_cells = 0.0
    for (r0, c0), (r1, c1) in itertools.pairwise(rc):
        step = (int(r1 - r0), int(c1 - c0))
        if step == (0, 0):
            continue
        chain.extend((int(r0) + dr, int(c0) + dc) for dr, dc in crossed_cells(step))
        chain.append((int(r1), int(c1)))
        length_cells += math.hypot(*step)
    xy = grid.spec.cells_to_world(rc)
    poses = np.column_stack([xy, lattice.heading_yaw[states % bins]])
    return PlanResult(
        method=HybridAStarPlanner.name,
        heuristic="distance_field",
        cells=np.array(chain, dtype=np.int64),
        length_cells=length_cells,
        length_m=length_cells * grid.spec.resolution_m,
        nodes_expanded=expanded[0],
        expansions=expanded[1],
        search_wall_time_s=elapsed_s,
        cost_cells=cost,
        poses=poses,
    )


def _equal_maps(key: _MapKey, other: _MapKey | None) -> bool:
    """Whether two map keys hold equal maps: the same flags, grid spec, grid classes and
    costmap costs (costmaps both absent or both present)."""
    if other is None or key[2:] != other[2:]:
        return False
    (grid, costmap), (old_grid, old_costmap) = key[:2], other[:2]
    if grid.spec != old_grid.spec or not np.array_equal(grid.classes, old_grid.classes):
        return False
    if costmap is None or old_costmap is None:
        return costmap is None and old_costmap is None
    return np.array_equal(costmap.cost, old_costmap.cost)


def _same(key: _MapKey, other: _MapKey | None) -> bool:
    """Whether two map keys hold the same objects (identity, not equality)."""
    return other is not None and key[0] is other[0] and key[1] is other[1] and key[2:] == other[2:]
