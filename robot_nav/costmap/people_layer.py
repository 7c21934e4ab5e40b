"""The people layer: people the robot's sensors see, where they are and where they will be
in the next moments, as costs the controller reads, beside the live costmap the planner
reads.

People move, so marking them in the obstacle layer would leave trails and block doorways
for the planner; the obstacle layer leaves their returns unmarked (it still clears along
the rays that hit them). Instead, every scan the people layer marks each person seen
along the capsule from where they are to where they will be ``prediction_time_s`` later
at their present velocity (their disc, ``radius_m + margin_m`` wide, swept), and inflates
those marks as the map's obstacles are (lethal at a mark, inscribed within the robot's
inscribed radius, decaying to the inflation radius). The controller's costmap is the
live costmap with these costs on top (the larger of the two per cell): its collision
check stops the robot short of a person's path, so it yields rather than pushes through,
and its cost regulation slows it near people. Nothing of the layer survives the next
scan.

This is the layer of a social-navigation stack that inflates tracked people along their
estimated velocity (as Nav2's social costmap plugins do); the tracking here is ideal
(:mod:`robot_nav.sensors.people_tracker`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numba
import numpy as np

from robot_nav.config.params import check, param
from robot_nav.costmap.inflation import FREE, INSCRIBED, LETHAL, MAX_NON_OBSTACLE, Costmap
from robot_nav.costmap.layers import LiveCostmap
from robot_nav.grid.inflate import InflatedGrid


@dataclass(frozen=True)
class PeopleLayerParams:
    """``prediction_time_s``: how far ahead a person's path is marked, at their present
    velocity; ``margin_m``: how much wider than a person's disc the marks are;
    ``enabled``: whether the layer runs at all (off: people are marked as any obstacle)."""

    SECTION: ClassVar[str] = "costmap"

    enabled: bool = param(
        True, yaml="people_layer", doc="mark people ahead of where they walk (false: as any obstacle)"
    )
    prediction_time_s: float = param(
        1.0, yaml="people_prediction_time", unit="s", min=0, doc="how far ahead a person's path is marked"
    )
    margin_m: float = param(
        0.05, yaml="people_margin", unit="m", min=0, doc="how much wider than a person's disc the marks are"
    )

    def __post_init__(self) -> None:
        check(self)


@dataclass(frozen=True, eq=False)
class SeenPeople:
    """People a sensor sees: centres (K, 2) m, velocities (K, 2) m/s, radii (K,) m."""

    positions_m: np.ndarray
    velocities_mps: np.ndarray
    radii_m: np.ndarray

    @property
    def count(self) -> int:
        """How many are seen."""
        return len(self.radii_m)


class PeopleLayer:
    """The people layer over a live costmap (see the module docstring): :attr:`costmap`
    is the controller's costmap, refreshed by :meth:`update` after every scan."""

    def __init__(self, live: LiveCostmap, params: PeopleLayerParams) -> None:
        self.live = live
        self.params = params
        base = live.costmap
        self._cost = base.cost.copy()
        self._marks = live.marked.copy()
        self.costmap = Costmap(
            base.spec, self._cost, base.params, base.obstacle_distance_m, marks=self._marks, base=base
        )
        self._people_cost = np.zeros(base.spec.shape, dtype=np.uint8)
        self._people_marks = np.zeros(base.spec.shape, dtype=np.bool_)
        self._windows: list[tuple[slice, slice]] = []
        self.last_seen = SeenPeople(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0))
        """The people the last update marked."""

    @property
    def grid(self) -> InflatedGrid:
        """The live costmap's grid (the layer has the same cells)."""
        return self.live.grid

    def reset(self) -> None:
        """Forget every person (a new episode; the live costmap is reset too)."""
        self._clear_windows()
        self.last_seen = SeenPeople(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0))
        self.refresh()

    def update(self, people: SeenPeople) -> None:
        """Mark ``people`` (replacing the last scan's) and refresh the controller's
        costmap from the live costmap."""
        self._clear_windows()
        for index in range(people.count):
            self._mark(people.positions_m[index], people.velocities_mps[index], float(people.radii_m[index]))
        self.last_seen = people
        self.refresh()

    def refresh(self) -> None:
        """The controller's costmap again from the live costmap and the people marks (call
        after the live costmap changed)."""
        np.maximum(self.live.costmap.cost, self._people_cost, out=self._cost)
        np.logical_or(self.live.marked, self._people_marks, out=self._marks)

    def price_people(self, cost: np.ndarray) -> None:
        """Add the people to ``cost`` (a copy of the live costmap's, for the planner) as
        prices, never as obstacles: at most :data:`MAX_NON_OBSTACLE`, so a person makes a
        passage dear but never closes it (they move on; the controller keeps clear)."""
        np.maximum(cost, np.minimum(self._people_cost, MAX_NON_OBSTACLE), out=cost)

    def _clear_windows(self) -> None:
        for rows, cols in self._windows:
            self._people_cost[rows, cols] = 0
            self._people_marks[rows, cols] = False
        self._windows.clear()

    def _mark(self, position_m: np.ndarray, velocity_mps: np.ndarray, radius_m: float) -> None:
        """Mark one person's swept disc and inflate it into its window."""
        spec = self.costmap.spec
        inflation = self.costmap.params
        resolution_m = spec.resolution_m
        start = np.asarray(position_m, dtype=np.float64)
        end = start + np.asarray(velocity_mps, dtype=np.float64) * self.params.prediction_time_s
        core_m = radius_m + self.params.margin_m
        reach_m = core_m + inflation.inflation_radius_m + resolution_m
        low = np.minimum(start, end) - reach_m
        high = np.maximum(start, end) + reach_m
        col_lo = max(0, math.floor((low[0] - spec.origin_x_m) / resolution_m))
        col_hi = min(spec.cols, math.ceil((high[0] - spec.origin_x_m) / resolution_m) + 1)
        row_lo = max(0, math.floor((low[1] - spec.origin_y_m) / resolution_m))
        row_hi = min(spec.rows, math.ceil((high[1] - spec.origin_y_m) / resolution_m) + 1)
        if col_lo >= col_hi or row_lo >= row_hi:
            return
        mark_capsule(
            self._people_cost,
            self._people_marks,
            row_lo,
            row_hi,
            col_lo,
            col_hi,
            spec.origin_x_m,
            spec.origin_y_m,
            resolution_m,
            start[0],
            start[1],
            end[0],
            end[1],
            core_m,
            inflation.inscribed_radius_m,
            inflation.inflation_radius_m,
            inflation.cost_scaling_factor,
        )
        rows, cols = slice(row_lo, row_hi), slice(col_lo, col_hi)
        self._windows.append((rows, cols))


@numba.njit(cache=True)
def mark_capsule(  # type: ignore[no-untyped-def]
    cost,
    marks,
    row_lo,
    row_hi,
    col_lo,
    col_hi,
    origin_x_m,
    origin_y_m,
    resolution_m,
    start_x_m,
    start_y_m,
    end_x_m,
    end_y_m,
    core_m,
    inscribed_radius_m,
    inflation_radius_m,
    cost_scaling_factor,
):
    """Raise ``cost`` (uint8) in rows ``row_lo:row_hi`` and columns ``col_lo:col_hi`` to
    the inflation cost (:func:`~robot_nav.costmap.inflation.inflation_cost`) of each
    cell centre's distance from the capsule of radius ``core_m`` round the segment
    start-end, and set ``marks`` where that cost is LETHAL (inside the capsule)."""
    segment_x, segment_y = end_x_m - start_x_m, end_y_m - start_y_m
    length_sq = segment_x * segment_x + segment_y * segment_y
    tolerance_m = 1e-9 * resolution_m
    for row in range(row_lo, row_hi):
        dy = origin_y_m + (row + 0.5) * resolution_m - start_y_m
        for col in range(col_lo, col_hi):
            dx = origin_x_m + (col + 0.5) * resolution_m - start_x_m
            if length_sq <= 1e-12:
                centre_m = math.hypot(dx, dy)
            else:
                along = min(max((dx * segment_x + dy * segment_y) / length_sq, 0.0), 1.0)
                centre_m = math.hypot(dx - along * segment_x, dy - along * segment_y)
            distance_m = max(centre_m - core_m, 0.0)
            if distance_m <= 0.0:
                value = LETHAL
                marks[row, col] = True
            elif distance_m <= inscribed_radius_m + tolerance_m:
                value = INSCRIBED
            elif distance_m <= inflation_radius_m + tolerance_m:
                excess_m = max(distance_m - inscribed_radius_m, 0.0)
                value = min(
                    max(math.floor(MAX_NON_OBSTACLE * math.exp(-cost_scaling_factor * excess_m)), FREE),
                    LETHAL,
                )
            else:
                value = FREE
            if value > cost[row, col]:
                cost[row, col] = value
