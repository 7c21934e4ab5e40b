"""Random start/goal tasks drawn from the free space of a world's own inflated grid.

Task ``i`` of a sweep is drawn from its own seed sequence, ``SeedSequence(seed,
spawn_key=(i,))``, so it is the same task whatever the task count: a sweep of 50 is the
first 50 tasks of a sweep of 200.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robot_nav.config.reader import located
from robot_nav.errors import field_error, mention, section_error
from robot_nav.geometry import Pose2D
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.regions import free_region_labels
from robot_nav.planning.distance_field import distance_field
from robot_nav.robot.footprint import Footprint
from robot_nav.sweep.settings import Task, TaskParams

_TASK_KEYS = tuple(
    (TaskParams, name) for name in ("min_path_ratio", "path_length_m", "min_distance_m", "clearance_m")
)
"""The task recipe's fields a failed draw names (the boundary writes their keys)."""

MAX_DRAWS_PER_TASK = 200
"""Starts drawn for one task before giving up: a start with no goal far enough away in
its region is drawn again."""

COORDINATE_DECIMALS = 4
"""Starts, goals and yaws are rounded to 0.1 mm / 0.1 mrad, so a task reads the same in
a result row and in a scenario file; a cell centre moves far less than half a cell."""


@dataclass(frozen=True, eq=False)
class FreeRegions:
    """The cells a task may start or end in, by connected region.

    ``cells`` is (N, 2) of (row, col): FREE cells (for the planner), at least the
    clearance from every mapped obstacle, and in a region that does not reach the edge
    of the grid (the free border around the outer walls is outside the building).
    ``labels[k]`` is the region of ``cells[k]``; two cells of one region are joined by a
    path the planners can take (regions are 4-connected, as a move that cuts no corner
    is).
    """

    cells: np.ndarray
    labels: np.ndarray
    points_m: np.ndarray


def start_clearance_m(footprint: Footprint | None, resolution_m: float) -> float:
    """The least task clearance for a robot of ``footprint`` on a grid of cells
    ``resolution_m`` wide: 0 for a round robot (a FREE cell of its inflated grid fits it),
    else the circumscribed radius plus one cell (the clearance is measured between cell
    centres), so that its outline at a start of any yaw overlaps no obstacle."""
    if footprint is None or footprint.is_circle:
        return 0.0
    return footprint.circumscribed_radius_m + resolution_m


def free_regions(grid: InflatedGrid, clearance_m: float) -> FreeRegions:
    """The candidate cells of ``grid`` for tasks at least ``clearance_m`` from obstacles."""
    labels, inside = free_region_labels(grid)
    candidate = inside & (grid.clearance_m >= clearance_m)
    rows, cols = np.nonzero(candidate)
    cells = np.column_stack([rows, cols]).astype(np.int64)
    return FreeRegions(cells, labels[rows, cols], grid.spec.cells_to_world(cells))


class TaskSampler:
    """Draws the tasks of one sweep on one grid: of one world ``world`` of a sweep over
    many (task ``i`` of world ``w`` from ``SeedSequence(seed, spawn_key=(w, i))``), or
    of a sweep of one scene (``world`` None: ``spawn_key=(i,)``)."""

    def __init__(
        self,
        grid: InflatedGrid,
        params: TaskParams,
        source: str = "<sweep>",
        world: int | None = None,
        footprint: Footprint | None = None,
    ) -> None:
        """Find the candidate cells. Raises ScenarioError (naming ``source`` and the key)
        when no cell inside the building is far enough from obstacles, or when the robot's
        ``footprint`` is not round and the clearance is below :func:`start_clearance_m`
        (a start yaw is drawn at random: the footprint must fit whichever way it faces)."""
        self.params = params
        self.source = source
        self.world = world
        self._grid = grid
        least_m = start_clearance_m(footprint, grid.spec.resolution_m)
        if params.clearance_m < least_m:
            problem = (
                f"{params.clearance_m} m is below what the robot's footprint needs, {least_m:.3f} m (its "
                "circumscribed radius plus one cell): a start, drawn facing any way, could overlap an "
                f"obstacle; raise it to at least {math.ceil(least_m * 100) / 100:.2f}"
            )
            raise located(source, field_error(TaskParams, "clearance_m", problem))
        self.regions = free_regions(grid, params.clearance_m)
        if len(self.regions.cells) == 0:
            problem = f"no free cell inside the building is {params.clearance_m} m from every mapped obstacle"
            raise located(source, field_error(TaskParams, "clearance_m", f"{problem}; lower the clearance"))
        order = np.argsort(self.regions.labels, kind="stable")
        boundaries = np.flatnonzero(np.diff(self.regions.labels[order])) + 1
        self._members = {int(self.regions.labels[group[0]]): group for group in np.split(order, boundaries)}

    def task(self, index: int, number: int | None = None) -> Task:
        """Task ``index`` of the world (its ``index``-th draw; the task's number in the
        sweep is ``number``, by default ``index``): start and goal at two cell centres of
        one region, at least ``min_distance_m`` apart and, where the recipe asks, with a
        shortest path of the ratio and length it asks for; the start yaw uniform in
        [-pi, pi). Raises ScenarioError when no such pair is found in
        ``MAX_DRAWS_PER_TASK`` draws."""
        key = (index,) if self.world is None else (self.world, index)
        rng = np.random.default_rng(np.random.SeedSequence(self.params.seed, spawn_key=key))
        points, labels = self.regions.points_m, self.regions.labels
        min_distance_sq = self.params.min_distance_m**2
        for _ in range(MAX_DRAWS_PER_TASK):
            start = int(rng.integers(len(points)))
            members = self._members[int(labels[start])]
            offsets = points[members] - points[start]
            distance_sq = np.einsum("ij,ij->i", offsets, offsets)
            chosen = (distance_sq >= min_distance_sq) & (distance_sq > 0.0)
            if self.params.filters_paths and chosen.any():
                chosen &= self._path_filter(start, members, np.sqrt(distance_sq))
            far = members[chosen]
            if len(far) == 0:
                continue
            goal = int(far[rng.integers(len(far))])
            yaw_rad = float(rng.uniform(-math.pi, math.pi))
            return Task(
                index=index if number is None else number,
                start=Pose2D(*_rounded(points[start]), round(yaw_rad, COORDINATE_DECIMALS)),
                goal_xy_m=_rounded(points[goal]),
                world=0 if self.world is None else self.world,
            )
        where = f"task {index}{'' if self.world is None else f' of world {self.world}'}"
        ratio, length, distance, clearance = (
            mention(TaskParams, name)
            for name in ("min_path_ratio", "path_length_m", "min_distance_m", "clearance_m")
        )
        if self.params.filters_paths:
            raise located(
                self.source,
                section_error(
                    TaskParams,
                    f"no start/goal pair {self.params.min_distance_m} m apart with the shortest path {ratio} "
                    f"and {length} ask for found in {MAX_DRAWS_PER_TASK} draws for {where}; relax them, "
                    f"{distance} or {clearance}",
                    _TASK_KEYS,
                ),
            )
        problem = (
            f"no start/goal pair {self.params.min_distance_m} m apart found in {MAX_DRAWS_PER_TASK} draws "
            f"for {where}; the free space inside the building is too small: lower {distance} or {clearance}"
        )
        raise located(self.source, field_error(TaskParams, "min_distance_m", problem, mentions=_TASK_KEYS))

    def _path_filter(self, start: int, members: np.ndarray, straight_m: np.ndarray) -> np.ndarray:
        """Which of the region's cells ``members`` (at ``straight_m`` from the start)
        have the shortest path from ``start`` that the recipe asks for: the 8-connected
        path on the grid's FREE cells, as the sweep's yardstick planner finds it."""
        grid, params = self._grid, self.params
        row, col = (int(v) for v in self.regions.cells[start])
        field = distance_field(grid.traversable, (row, col), grid.spec.resolution_m)
        cells = self.regions.cells[members]
        path_m = field[cells[:, 0], cells[:, 1]]
        keep = np.isfinite(path_m) & (path_m >= params.min_path_ratio * straight_m - 1e-9)
        if params.path_length_m is not None:
            low, high = params.path_length_m
            keep &= (path_m >= low) & (path_m <= high)
        return keep

    def tasks(self, first_number: int = 0) -> list[Task]:
        """Tasks 0 .. count - 1 of the world, numbered from ``first_number`` on."""
        return [self.task(index, first_number + index) for index in range(self.params.count)]


def _rounded(point: np.ndarray) -> tuple[float, float]:
    return (round(float(point[0]), COORDINATE_DECIMALS), round(float(point[1]), COORDINATE_DECIMALS))
