"""An inflation costmap with the semantics of Nav2's inflation layer.

Every cell gets a ``uint8`` cost from its distance ``d`` (metres, cell centre to the
centre of the nearest occupied cell, the grid's Euclidean distance transform
``InflatedGrid.clearance_m``):

* occupied cell (``d = 0``): :data:`LETHAL` (254);
* unknown cell: :data:`NO_INFORMATION` (255), whatever its distance;
* ``0 < d <= inscribed_radius_m``: :data:`INSCRIBED` (253), the robot's centre there
  puts its footprint into an obstacle;
* ``inscribed_radius_m < d <= inflation_radius_m``:
  ``floor(252 * exp(-cost_scaling_factor * (d - inscribed_radius_m)))``, rounded down
  as Nav2's ``(unsigned char)`` cast does, so at most :data:`MAX_NON_OBSTACLE` (252);
* ``d > inflation_radius_m`` (and every cell of a map with no obstacle): :data:`FREE` (0).

A robot that is not round has a circumscribed radius beyond its inscribed one
(``circumscribed_radius_m``, :class:`robot_nav.robot.footprint.Footprint`): a cell with
``inscribed_radius_m < d <= circumscribed_radius_m`` is "possibly in collision" (the
footprint may or may not touch the obstacle, depending on the heading). Its cost is the
decaying band's, at least :attr:`InflationParams.possibly_circumscribed_cost` (the cost
at the circumscribed radius, Nav2's ``possibly_circumscribed_cost``), which is therefore
the threshold a planner or controller tests to know whether the footprint needs a
check. For a round robot the two radii are one and the threshold is :data:`INSCRIBED`.

Only occupied cells inflate; unknown cells keep 255 but spread no cost (Nav2's layer
also inflates from lethal cells only). Distances are compared with a tolerance of
``1e-9`` cell so a radius of exactly k cells includes the cells k cells away.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from robot_nav.config.params import check, param
from robot_nav.errors import MapFormatError, field_error
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass, GridSpec

FREE = 0
"""Cost of a cell farther than the inflation radius from every obstacle."""
MAX_NON_OBSTACLE = 252
"""The highest cost a cell outside the inscribed radius can have."""
INSCRIBED = 253
"""Cost of a free cell within the inscribed (footprint) radius of an obstacle."""
LETHAL = 254
"""Cost of an occupied cell."""
NO_INFORMATION = 255
"""Cost of an unknown cell."""


@dataclass(frozen=True)
class InflationParams:
    """Parameters of the inflation costmap, named after Nav2's inflation layer.

    ``inscribed_radius_m``: the robot's footprint radius (Nav2 derives it from the
    footprint); it has no default since it belongs to the robot, not the map.
    ``inflation_radius_m`` (Nav2 ``inflation_radius``): how far cost spreads from an
    obstacle. ``cost_scaling_factor``: how fast the cost decays beyond the inscribed
    radius, per metre.

    Defaults, chosen for the bundled robot and its scenes (0.8-0.9 m doorways): the
    world uses an inscribed radius of the footprint radius (0.19 m) plus one cell, 0.24 m,
    and the planner may only enter cells more than 0.29 m (footprint + 0.1 m margin) from
    an obstacle. ``inflation_radius_m = 0.6`` and ``cost_scaling_factor = 5.0``, instead of
    Nav2's 0.55 m and 10.0: with factor 10 the cost is already down to 152 at 0.29 m and
    to 38 at 0.43 m, so it barely separates a path hugging the inflated wall from one in
    the middle of a doorway (0.40-0.45 m from each jamb); factor 5 keeps a gradient over
    the whole band a planner can use (196 at 0.29 m, 114 at 0.40 m, 69 at 0.50 m, 42 at
    0.60 m), and a 0.6 m radius covers the centre line of every doorway while leaving wide
    rooms and corridors at cost 0, so paths there stay as short as without the costmap.

    Raises ParameterError when a value is negative or not finite, or when the inflation
    radius is smaller than the inscribed radius.
    """

    inscribed_radius_m: float = param(unit="m", min=0, doc="the robot's inscribed radius")
    inflation_radius_m: float = param(0.6, unit="m", min=0, doc="how far cost spreads from an obstacle")
    cost_scaling_factor: float = param(5.0, unit="1/m", min=0, doc="how fast the cost decays")
    circumscribed_radius_m: float | None = None
    """The robot's circumscribed radius (None: that of a round robot, the inscribed one);
    the robot's, not the scenario's, so no key."""

    def __post_init__(self) -> None:
        check(self)
        if self.inflation_radius_m < self.inscribed_radius_m:
            raise field_error(
                type(self),
                "inflation_radius_m",
                f"{self.inflation_radius_m} m must be at least the inscribed radius "
                f"({self.inscribed_radius_m} m)",
            )
        circumscribed_m = self.circumscribed_radius_m
        if circumscribed_m is not None and not (
            math.isfinite(circumscribed_m)
            and self.inscribed_radius_m <= circumscribed_m <= self.inflation_radius_m
        ):
            raise field_error(
                type(self),
                "circumscribed_radius_m",
                f"{circumscribed_m} m must lie between the inscribed radius ({self.inscribed_radius_m} m) "
                f"and inflation_radius_m ({self.inflation_radius_m} m)",
            )

    @property
    def circumscribed_m(self) -> float:
        """The circumscribed radius: ``circumscribed_radius_m``, or for a round robot the
        inscribed radius."""
        circumscribed = self.circumscribed_radius_m
        return self.inscribed_radius_m if circumscribed is None else circumscribed

    @property
    def possibly_circumscribed_cost(self) -> int:
        """The cost at the circumscribed radius (Nav2's ``possibly_circumscribed_cost``):
        a cell costing less is farther than that from every obstacle, so no heading of the
        footprint there touches one; :data:`INSCRIBED` for a round robot."""
        return int(inflation_cost(np.array([self.circumscribed_m]), self, 1.0)[0])


@dataclass(frozen=True, eq=False)
class Costmap:
    """Per-cell costs (``uint8``, ``cost[row, col]``, same layout as the grid) and the
    parameters they were built with.

    Raises MapFormatError if ``cost`` is not a ``uint8`` array of the spec's shape.
    """

    spec: GridSpec
    cost: np.ndarray
    params: InflationParams
    obstacle_distance_m: np.ndarray | None = None
    """The distance transform of the map's obstacles (cell centre to the nearest occupied
    cell centre, metres), where known: lets a caller skip cost look-ups far from
    obstacles."""
    marks: np.ndarray | None = None
    """Cells a sensor marked as obstacles (a live costmap's obstacle layer, boolean), which
    ``obstacle_distance_m`` does not see; None when nothing but the map is in the costs."""
    base: Costmap | None = None
    """The costmap this one lies over, when its costs are another layer's on top of that
    one's (the people layer over the live costmap): the base's own cost under the robot
    says whether the robot is inside one of the base's inscribed bands, which a layer on
    top (a person standing close) must not make it seem; None for a costmap of its own."""

    def __post_init__(self) -> None:
        if self.cost.shape != self.spec.shape or self.cost.dtype != np.uint8:
            raise MapFormatError(
                f"costmap must be a uint8 array of shape {self.spec.shape}, "
                f"got {self.cost.dtype} of shape {self.cost.shape}"
            )
        if self.marks is not None and (self.marks.shape != self.spec.shape or self.marks.dtype != np.bool_):
            raise MapFormatError(f"costmap marks must be a boolean array of shape {self.spec.shape}")
        if self.base is not None and self.base.spec != self.spec:
            raise MapFormatError("costmap base must have the same grid as the costmap over it")

    def cost_at(self, row: int, col: int) -> int:
        """The cost of cell (row, col). Raises IndexError off the grid."""
        if not self.spec.contains_cell(row, col):
            raise IndexError(f"cell (row {row}, col {col}) is outside the {self.spec.shape} costmap")
        return int(self.cost[row, col])

    def cell_value(self, values: np.ndarray, x_m: float, y_m: float, outside: float) -> float:
        """``values[row, col]`` of the cell containing (x_m, y_m) (an array of the grid's
        shape, e.g. ``cost`` or ``obstacle_distance_m``), or ``outside`` off the grid."""
        spec = self.spec
        col = math.floor((x_m - spec.origin_x_m) / spec.resolution_m)
        row = math.floor((y_m - spec.origin_y_m) / spec.resolution_m)
        if 0 <= row < spec.rows and 0 <= col < spec.cols:
            return float(values[row, col])
        return outside

    def clear_within(self, x_m: float, y_m: float, radius_m: float) -> bool:
        """True when no cell within ``radius_m`` of (x_m, y_m) can be lethal or inscribed,
        as far as the distance transform and the marks prove it (False when they cannot:
        no distance transform, unknown cells, or near the grid's edge). The proof allows
        a cell and a half for the cells that points fall in."""
        distances = self.obstacle_distance_m
        if distances is None:
            return False
        spec = self.spec
        slack_m = 1.5 * spec.resolution_m
        reach_m = radius_m + slack_m
        inside = (
            spec.origin_x_m + reach_m <= x_m <= spec.origin_x_m + spec.width_m - reach_m
            and spec.origin_y_m + reach_m <= y_m <= spec.origin_y_m + spec.height_m - reach_m
        )
        if (
            not inside
            or self.cell_value(distances, x_m, y_m, 0.0) - radius_m
            <= self.params.inscribed_radius_m + slack_m
        ):
            return False
        if self.marks is None:
            return True
        col = math.floor((x_m - spec.origin_x_m) / spec.resolution_m)
        row = math.floor((y_m - spec.origin_y_m) / spec.resolution_m)
        cells = math.ceil((reach_m + self.params.inscribed_radius_m) / spec.resolution_m) + 1
        return not any_marked_within(self.marks, row, col, cells)

    def cost_at_world(self, x_m: float, y_m: float) -> int:
        """The cost of the cell containing world point (x_m, y_m).

        Raises OutOfBounds if the point is outside the grid.
        """
        return int(self.cost[self.spec.world_to_cell(x_m, y_m)])

    def costs_at_world(self, points_m: np.ndarray) -> np.ndarray:
        """Vectorised :meth:`cost_at_world` for (N, 2) points of (x, y); points off the
        grid get :data:`NO_INFORMATION`."""
        spec = self.spec
        points = np.asarray(points_m, dtype=np.float64).reshape(-1, 2)
        cols = np.floor((points[:, 0] - spec.origin_x_m) / spec.resolution_m).astype(np.int64)
        rows = np.floor((points[:, 1] - spec.origin_y_m) / spec.resolution_m).astype(np.int64)
        inside = (rows >= 0) & (rows < spec.rows) & (cols >= 0) & (cols < spec.cols)
        costs = np.full(len(points), NO_INFORMATION, dtype=np.uint8)
        costs[inside] = self.cost[rows[inside], cols[inside]]
        return costs


@numba.njit(cache=True)
def any_marked_within(marks, row, col, radius_cells):  # type: ignore[no-untyped-def]
    """Whether a cell within ``radius_cells`` rows and columns of (row, col) is marked
    (cells off the grid are not)."""
    rows, cols = marks.shape
    for near_row in range(max(0, row - radius_cells), min(rows - 1, row + radius_cells) + 1):
        for near_col in range(max(0, col - radius_cells), min(cols - 1, col + radius_cells) + 1):
            if marks[near_row, near_col]:
                return True
    return False


def inflation_cost(distance_m: np.ndarray, params: InflationParams, resolution_m: float) -> np.ndarray:
    """Cost (``uint8``) of free cells at the given distances from the nearest obstacle:
    :data:`LETHAL` at 0, then :data:`INSCRIBED`, the decaying band and :data:`FREE`, as
    the module docstring defines them. ``inf`` gives FREE."""
    distance = np.asarray(distance_m, dtype=np.float64)
    tolerance_m = 1e-9 * resolution_m
    excess_m = np.maximum(distance - params.inscribed_radius_m, 0.0)
    with np.errstate(over="ignore", invalid="ignore"):
        band = np.floor(MAX_NON_OBSTACLE * np.exp(-params.cost_scaling_factor * excess_m))
    cost = np.where(distance <= params.inflation_radius_m + tolerance_m, band, FREE)
    cost = np.where(distance <= params.inscribed_radius_m + tolerance_m, INSCRIBED, cost)
    cost = np.where(distance <= 0.0, LETHAL, cost)
    return np.clip(cost, FREE, LETHAL).astype(np.uint8)


def inflation_costmap(grid: InflatedGrid, params: InflationParams) -> Costmap:
    """The inflation costmap of ``grid``, from its distance transform ``clearance_m``:
    occupied cells LETHAL, unknown cells NO_INFORMATION, every other cell (free or
    inflated) costed by its distance, see the module docstring."""
    cost = inflation_cost(grid.clearance_m, params, grid.spec.resolution_m)
    cost[grid.classes == CellClass.OCCUPIED] = LETHAL
    cost[grid.classes == CellClass.UNKNOWN] = NO_INFORMATION
    return Costmap(grid.spec, cost, params, grid.clearance_m)
