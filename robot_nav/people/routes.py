"""Where people walk: the building's grid for a person's radius, seeded starts and goals
in its free space, and routes planned on it with robot_nav's own A*.

A :class:`PeopleSpace` is built once per world and person radius from the world's
occupancy grid (blocked cells: OCCUPIED and UNKNOWN). Give it the grid people really
meet: the map with the unmapped clutter on it (what
:func:`robot_nav.sim.clutter.known_occupancy` returns), rasterised over a person's
height, not only the robot's, if the scene has furniture a robot passes under.

* The person's grid is the occupancy inflated by the radius plus one cell diagonal
  (:data:`GRID_SLACK_CELLS` cells): a FREE cell's centre is then more than ``radius +
  sqrt(2) * cell`` from every blocked cell centre, so a person whose centre lies anywhere
  in such a cell keeps its whole disc off every blocked cell (a point of the cell is at
  most half a diagonal from its centre, a blocked cell's square at most half a diagonal
  from its own).
* People use one region: the largest 4-connected region of FREE cells inside the
  building (one that does not reach the grid's edge, as
  :func:`robot_nav.grid.regions.free_region_labels` says; the largest region of all when
  none is inside). Its cells are the *walkable* cells: every start and goal is one of
  their centres, and a person's centre never leaves them (the crowd's wall rule). Any
  two walkable cells are joined by a path that cuts no corner, so a route always exists.
* Routes are A* (octile, 8-connected, no corner cutting) paths on a coarse copy of the
  walkable cells, :data:`ROUTE_CELLS` by :data:`ROUTE_CELLS` cells to a route cell, which
  is walkable when all its cells are: a route visits route cell centres, each a point
  of a walkable cell, and costs a sixteenth of the search on the fine grid (the search
  is what a new goal costs: about 1 ms on the fine grid of the bundled office). Where
  the coarse copy has no path (a passage narrower than two route cells) or the ends
  have no walkable route cell beside them, the route is planned on the fine grid.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage, spatial

from robot_nav.errors import ParameterError, PlanningError, field_error
from robot_nav.grid.inflate import InflatedGrid, clearance_map, inflate
from robot_nav.grid.occupancy import CellClass, GridSpec, OccupancyGrid
from robot_nav.grid.regions import free_region_labels
from robot_nav.people.settings import BodyKind, CrowdParams, PatrolMode, PatrolParams
from robot_nav.planning.registry import PlannerConfig, make_planner

GRID_SLACK_CELLS = math.sqrt(2.0)
"""The person's grid is inflated by the radius plus this many cells (one diagonal): see
the module docstring."""

ROUTE_CELLS = 2
"""A route cell is this many grid cells on a side (see the module docstring)."""

GOAL_REJECTION_DRAWS = 16
"""Uniform cells :func:`draw_goal` tries before it measures the distance to every cell."""


@dataclass(frozen=True)
class RouteParams:
    """How far apart people start: ``start_spacing_m`` between bodies (surface to
    surface). Raises ParameterError for a negative or non-finite value."""

    start_spacing_m: float = 0.1

    def __post_init__(self) -> None:
        value = self.start_spacing_m
        if isinstance(value, bool) or not (
            isinstance(value, int | float) and math.isfinite(value) and value >= 0
        ):
            raise ParameterError(f"people start_spacing_m must be a finite number >= 0, got {value!r}")


@dataclass(frozen=True, eq=False)
class PeopleSpace:
    """The building as people of radius ``radius_m`` see it (see the module docstring).

    ``grid`` is the blocked cells inflated by ``inflated_radius_m`` (the radius plus a
    cell diagonal); ``walkable`` (rows, cols) marks the cells people use, ``cells`` (K, 2)
    lists them as (row, col) and ``points_m`` (K, 2) their centres. ``nearest_blocked_m``
    (rows, cols, 2) is the centre of the blocked cell nearest to each cell's centre (nan
    on a grid without one), for the wall force. ``route_grid`` is the coarse grid routes
    are planned on (FREE route cells are walkable; see the module docstring).
    """

    occupancy: OccupancyGrid
    radius_m: float
    inflated_radius_m: float
    grid: InflatedGrid
    walkable: np.ndarray
    cells: np.ndarray
    points_m: np.ndarray
    nearest_blocked_m: np.ndarray
    route_grid: InflatedGrid

    @property
    def spec(self) -> GridSpec:
        """The grid's shape and placement."""
        return self.grid.spec

    def walkable_at(self, x_m: float, y_m: float) -> bool:
        """Whether world point (x, y) lies in a walkable cell (False off the grid)."""
        spec = self.spec
        col = math.floor((x_m - spec.origin_x_m) / spec.resolution_m)
        row = math.floor((y_m - spec.origin_y_m) / spec.resolution_m)
        return spec.contains_cell(row, col) and bool(self.walkable[row, col])

    def cell_of(self, x_m: float, y_m: float) -> tuple[int, int]:
        """The (row, col) under a world point. Raises OutOfBounds off the grid."""
        return self.spec.world_to_cell(x_m, y_m)


def blocked_mask(occupancy: OccupancyGrid) -> np.ndarray:
    """The cells no body may overlap: OCCUPIED and UNKNOWN."""
    return (occupancy.cells == CellClass.OCCUPIED) | (occupancy.cells == CellClass.UNKNOWN)


def people_space(occupancy: OccupancyGrid, radius_m: float) -> PeopleSpace:
    """The space people of ``radius_m`` walk in on ``occupancy`` (see the module docstring).

    Raises ParameterError (of ``CrowdParams.radius_m``) for a radius that is not a
    finite number > 0, or when no cell of the building is wide enough for such a person.
    """
    if isinstance(radius_m, bool) or not (
        isinstance(radius_m, int | float) and math.isfinite(radius_m) and radius_m > 0
    ):
        raise field_error(CrowdParams, "radius_m", f"must be a finite number > 0 metres, got {radius_m!r}")
    spec = occupancy.spec
    blocked = blocked_mask(occupancy)
    inflated_radius_m = float(radius_m) + GRID_SLACK_CELLS * spec.resolution_m
    grid = inflate(OccupancyGrid.from_masks(spec, blocked), inflated_radius_m)
    labels, inside = free_region_labels(grid)
    pool = labels[inside] if inside.any() else labels[labels > 0]
    if pool.size == 0:
        raise field_error(
            CrowdParams,
            "radius_m",
            f"no free cell of the map is more than {inflated_radius_m:.3f} m "
            f"(radius {radius_m} m plus a cell diagonal) from every obstacle; lower the radius",
        )
    region_ids, sizes = np.unique(pool, return_counts=True)
    region = int(region_ids[np.argmax(sizes)])  # the largest; ties go to the lowest label
    walkable = labels == region
    rows, cols = np.nonzero(walkable)
    cells = np.column_stack([rows, cols]).astype(np.int64)
    return PeopleSpace(
        occupancy=occupancy,
        radius_m=float(radius_m),
        inflated_radius_m=inflated_radius_m,
        grid=grid,
        walkable=walkable,
        cells=cells,
        points_m=spec.cells_to_world(cells),
        nearest_blocked_m=_nearest_blocked_m(spec, blocked),
        route_grid=_route_grid(spec, walkable, inflated_radius_m),
    )


def _route_grid(spec: GridSpec, walkable: np.ndarray, radius_m: float) -> InflatedGrid:
    """The coarse grid routes are planned on: route cell (r, c) covers cells
    ``ROUTE_CELLS * r ...`` and is FREE when all of them are walkable (cells past the
    grid's edge count as not), OCCUPIED otherwise."""
    size = ROUTE_CELLS
    rows, cols = -(-spec.rows // size), -(-spec.cols // size)
    padded = np.zeros((rows * size, cols * size), dtype=bool)
    padded[: spec.rows, : spec.cols] = walkable
    free = padded.reshape(rows, size, cols, size).all(axis=(1, 3))
    coarse = GridSpec(rows, cols, spec.resolution_m * size, spec.origin_x_m, spec.origin_y_m)
    classes = np.where(free, CellClass.FREE, CellClass.OCCUPIED).astype(np.uint8)
    return InflatedGrid(coarse, classes, np.zeros(coarse.shape), radius_m)


def _nearest_blocked_m(spec: GridSpec, blocked: np.ndarray) -> np.ndarray:
    """(rows, cols, 2): the world centre of the blocked cell nearest to every cell centre
    (the distance transform's feature transform), nan everywhere without one."""
    nearest = np.full((*spec.shape, 2), np.nan)
    if not blocked.any():
        return nearest
    _, indices = ndimage.distance_transform_edt(~blocked, return_indices=True)
    nearest[..., 0] = spec.origin_x_m + (indices[1] + 0.5) * spec.resolution_m
    nearest[..., 1] = spec.origin_y_m + (indices[0] + 0.5) * spec.resolution_m
    return nearest


def disc_clearance_m(occupancy: OccupancyGrid, points_m: np.ndarray) -> np.ndarray:
    """For (N, 2) points: the exact distance from each to the nearest blocked cell's
    square (``inf`` without one). A disc of radius r at a point overlaps no blocked cell
    exactly when this is >= r. For checks and tests: a k-d tree over the blocked cells'
    centres gives each point's nearest centres, and the nearest square is among those
    within the nearest centre's distance plus a cell diagonal (more are fetched for a
    point until its farthest fetched centre lies beyond that)."""
    points = np.asarray(points_m, dtype=np.float64).reshape(-1, 2)
    rows, cols = np.nonzero(blocked_mask(occupancy))
    if len(rows) == 0:
        return np.full(len(points), np.inf)
    centres = occupancy.spec.cells_to_world(np.column_stack([rows, cols]))
    cell_m = occupancy.spec.resolution_m
    tree = spatial.cKDTree(centres)
    result = np.full(len(points), np.inf)
    pending = np.arange(len(points))
    fetched = 16
    while len(pending):
        fetched = min(fetched, len(centres))
        distances, indices = tree.query(points[pending], k=fetched)
        distances = distances.reshape(len(pending), fetched)
        indices = indices.reshape(len(pending), fetched)
        out = np.maximum(np.abs(centres[indices] - points[pending][:, None, :]) - 0.5 * cell_m, 0.0)
        result[pending] = np.sqrt(np.min(np.einsum("ijk,ijk->ij", out, out), axis=1))
        enough = (distances[:, -1] > distances[:, 0] + math.sqrt(2.0) * cell_m) | (fetched == len(centres))
        pending = pending[~enough]
        fetched *= 4
    return result


def draw_starts(
    space: PeopleSpace,
    rng: np.random.Generator,
    count: int,
    robot_xy_m: tuple[float, float],
    min_robot_distance_m: float,
    spacing_m: float,
    keep_clear: Sequence[tuple[float, float, float]] = (),
) -> np.ndarray:
    """``count`` start positions, (count, 2), drawn one after another uniformly among the
    walkable cell centres at least ``min_robot_distance_m`` (centre to centre) from the
    robot's start, whose disc keeps ``spacing_m`` from every person drawn before and from
    every disc (x, y, radius) of ``keep_clear`` (the patrols at time 0).

    Raises ParameterError naming ``people.crowd.count`` when the people do not fit.
    """
    points = space.points_m
    radius = space.radius_m
    ok = np.hypot(points[:, 0] - robot_xy_m[0], points[:, 1] - robot_xy_m[1]) >= min_robot_distance_m
    for x_m, y_m, other_radius_m in keep_clear:
        ok &= np.hypot(points[:, 0] - x_m, points[:, 1] - y_m) >= radius + other_radius_m + spacing_m
    starts = np.empty((count, 2))
    for index in range(count):
        choices = np.flatnonzero(ok)
        if len(choices) == 0:
            raise field_error(
                CrowdParams,
                "count",
                f"could not place {count} people of radius {radius} m in the building, "
                f"{min_robot_distance_m} m from the robot's start and {spacing_m} m apart (placed "
                f"{index}); lower count or min_start_distance_m",
            )
        chosen = points[choices[rng.integers(len(choices))]]
        starts[index] = chosen
        ok &= np.hypot(points[:, 0] - chosen[0], points[:, 1] - chosen[1]) >= 2.0 * radius + spacing_m
    return starts


def draw_goal(
    space: PeopleSpace, rng: np.random.Generator, from_xy_m: np.ndarray, min_distance_m: float
) -> np.ndarray:
    """A goal (x, y): a walkable cell centre at least ``min_distance_m`` from
    ``from_xy_m``, uniform among those. Drawn by rejection (up to
    :data:`GOAL_REJECTION_DRAWS` uniform cells, the first far enough), then, in a small
    building where none was, uniformly among all far enough; the farthest cell when no
    cell is (which draws nothing more from ``rng``)."""
    points = space.points_m
    for _ in range(GOAL_REJECTION_DRAWS):
        candidate = points[rng.integers(len(points))]
        if np.hypot(candidate[0] - from_xy_m[0], candidate[1] - from_xy_m[1]) >= min_distance_m:
            return candidate.copy()
    distance = np.hypot(points[:, 0] - from_xy_m[0], points[:, 1] - from_xy_m[1])
    choices = np.flatnonzero(distance >= min_distance_m)
    if len(choices) == 0:
        return points[int(np.argmax(distance))].copy()
    return points[choices[rng.integers(len(choices))]].copy()


class RoutePlanner:
    """Plans people's routes on a :class:`PeopleSpace` with robot_nav's A* (octile,
    8-connected, no corner cutting), on the coarse route grid where it can (see the
    module docstring). One planner keeps its search buffers between routes; it is not
    safe to share between threads."""

    def __init__(self, space: PeopleSpace) -> None:
        self.space = space
        self._coarse = make_planner(PlannerConfig.of("astar", heuristic="octile"))
        self._fine = make_planner(PlannerConfig.of("astar", heuristic="octile"))

    def route(self, from_xy_m: np.ndarray, goal_xy_m: np.ndarray) -> np.ndarray:
        """The route from a walkable position to a walkable goal, (L, 2) world points with
        L >= 2, every one walkable: the position itself, the centres of the path's route
        cells (or, planned on the fine grid, of its cells after the one the position is
        in), the goal last.

        Raises OutOfBounds, StartOccupied or GoalOccupied for an end off the grid or off
        the walkable cells, NoPathFound when no path joins them (never for two walkable
        cells).
        """
        here = np.asarray(from_xy_m, dtype=np.float64).reshape(2)
        goal = np.asarray(goal_xy_m, dtype=np.float64).reshape(2)
        coarse = self._coarse_route(here, goal)
        if coarse is not None:
            return coarse
        space = self.space
        start_cell = space.cell_of(float(here[0]), float(here[1]))
        goal_cell = space.cell_of(float(goal[0]), float(goal[1]))
        if start_cell == goal_cell:
            return np.vstack([here, goal])
        plan = self._fine.plan(space.grid, start_cell, goal_cell)
        middle = plan.world_points(space.spec)[1:-1]
        return np.vstack([here, middle, goal])

    def _coarse_route(self, here: np.ndarray, goal: np.ndarray) -> np.ndarray | None:
        """The route over route cells, or None where the coarse grid cannot give one."""
        grid = self.space.route_grid
        start_cell = _route_cell_near(grid, here)
        goal_cell = _route_cell_near(grid, goal)
        if start_cell is None or goal_cell is None:
            return None
        if start_cell == goal_cell:
            centres = grid.spec.cells_to_world(np.array([start_cell]))
        else:
            try:
                plan = self._coarse.plan(grid, start_cell, goal_cell)
            except PlanningError:
                return None
            centres = plan.world_points(grid.spec)
        return np.vstack([here, centres, goal])


def _route_cell_near(grid: InflatedGrid, point: np.ndarray) -> tuple[int, int] | None:
    """The FREE route cell under ``point``, else the FREE one of its eight neighbours
    whose centre is nearest to it (the first in row-major order on a tie), else None."""
    spec = grid.spec
    free = int(CellClass.FREE)
    col = math.floor((float(point[0]) - spec.origin_x_m) / spec.resolution_m)
    row = math.floor((float(point[1]) - spec.origin_y_m) / spec.resolution_m)
    if spec.contains_cell(row, col) and grid.classes[row, col] == free:
        return (row, col)
    best: tuple[int, int] | None = None
    best_sq = math.inf
    for near_row in (row - 1, row, row + 1):
        for near_col in (col - 1, col, col + 1):
            if (
                not spec.contains_cell(near_row, near_col)
                or grid.classes[near_row, near_col] != CellClass.FREE
            ):
                continue
            x_m, y_m = spec.cell_to_world(near_row, near_col)
            distance_sq = (x_m - float(point[0])) ** 2 + (y_m - float(point[1])) ** 2
            if distance_sq < best_sq:
                best, best_sq = (near_row, near_col), distance_sq
    return best


def check_patrol(occupancy: OccupancyGrid, patrol: PatrolParams, index: int) -> None:
    """Check that patrol ``index`` never runs into a wall: every point of every leg (at
    half-cell steps) lies on the grid, at least the patrol's half width (a person's
    radius, half a box's width) from every blocked cell centre.

    Raises ParameterError naming ``people.patrols[index].waypoints`` and the first point
    that fails.
    """
    spec = occupancy.spec
    half_width_m = patrol.radius_m if patrol.kind is BodyKind.PERSON else 0.5 * patrol.box_size_m[1]
    clearance_m = clearance_map(OccupancyGrid.from_masks(spec, blocked_mask(occupancy)))
    points = list(patrol.waypoints)
    if patrol.mode is PatrolMode.LOOP:
        points.append(points[0])
    for first, second in itertools.pairwise(points):
        length_m = math.hypot(second[0] - first[0], second[1] - first[1])
        steps = max(1, math.ceil(length_m / (0.5 * spec.resolution_m)))
        for fraction in np.linspace(0.0, 1.0, steps + 1):
            x_m = first[0] + fraction * (second[0] - first[0])
            y_m = first[1] + fraction * (second[1] - first[1])
            col = math.floor((x_m - spec.origin_x_m) / spec.resolution_m)
            row = math.floor((y_m - spec.origin_y_m) / spec.resolution_m)
            if not spec.contains_cell(row, col) or clearance_m[row, col] < half_width_m:
                raise field_error(
                    PatrolParams,
                    "waypoints",
                    f"the leg from ({first[0]}, {first[1]}) to ({second[0]}, {second[1]}) runs into a "
                    f"wall or off the map at ({x_m:.2f}, {y_m:.2f}); keep it {half_width_m} m from every "
                    "obstacle",
                    index=index,
                )
