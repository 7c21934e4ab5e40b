"""Paths a footprint can follow: a planned route's polyline checked for the robot's
footprint at the path's heading (:func:`~robot_nav.control.footprint_check.path_collision`,
the test the controller applies), and where it fails, the finer polyline underneath.

Two post-processing steps can move a path where the footprint does not fit though the
centre's cells are free: node optimisation (a shortcut between two cells of the plan) and
corner smoothing (an arc in place of a corner). :func:`followable_polyline` puts back the
plan's own cells wherever a shortcut is one the footprint cannot drive;
:func:`footprint_smoothed` keeps a corner where its arc is one the footprint cannot drive
(the path splits there and each part is smoothed on its own). Neither ever returns a
path that fails the check: with nothing left to put back they return None.
"""

from __future__ import annotations

import itertools

import numpy as np

from robot_nav.control.footprint_check import PathCollision, path_collision
from robot_nav.costmap.inflation import Costmap
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.planning.pipeline import PlannedRoute
from robot_nav.planning.postprocess import Path
from robot_nav.planning.smoothing import SmootherParams, smooth_corners
from robot_nav.robot.footprint import Footprint

_SAME_M = 1e-9
"""Points nearer than this are the same point."""


def _deduplicated(points_m: np.ndarray) -> np.ndarray:
    """The polyline without consecutive repeated points."""
    points = np.asarray(points_m, dtype=np.float64).reshape(-1, 2)
    if len(points) < 2:
        return points
    keep = np.concatenate([[True], np.linalg.norm(np.diff(points, axis=0), axis=1) > _SAME_M])
    return points[keep]


def _fine_indices(coarse_m: np.ndarray, fine_m: np.ndarray) -> np.ndarray | None:
    """For each coarse point, the index of the same point in ``fine_m``, in order (the
    coarse polyline a subsequence of the fine one); None when it is not one."""
    indices = np.empty(len(coarse_m), dtype=np.int64)
    at = 0
    for i, point in enumerate(coarse_m):
        while at < len(fine_m) and np.linalg.norm(fine_m[at] - point) > _SAME_M:
            at += 1
        if at == len(fine_m):
            return None
        indices[i] = at
    return indices


def _spliced(
    costmap: Costmap, coarse_m: np.ndarray, fine_m: np.ndarray, footprint: Footprint
) -> np.ndarray | None:
    """``coarse_m`` with every segment the footprint cannot drive (or turn onto) replaced
    by the points of ``fine_m`` between its ends; None when a colliding segment is one of
    ``fine_m``'s own (nothing finer to put back)."""
    indices = _fine_indices(coarse_m, fine_m)
    if indices is None:
        return None
    points, where = coarse_m, indices
    while (hit := path_collision(costmap, points, footprint)) is not None:
        candidates = (hit.segment, hit.segment - 1)  # the segment, or the one turned from
        segment = next((s for s in candidates if s >= 0 and where[s + 1] > where[s] + 1), None)
        if segment is None:
            return None
        first, last = int(where[segment]), int(where[segment + 1])
        points = np.vstack([points[: segment + 1], fine_m[first + 1 : last], points[segment + 1 :]])
        where = np.concatenate([where[: segment + 1], np.arange(first + 1, last), where[segment + 1 :]])
    return points


def followable_polyline(costmap: Costmap, route: PlannedRoute, footprint: Footprint) -> np.ndarray | None:
    """The route's polyline, with the plan's cells put back where a shortcut of node
    optimisation is one ``footprint`` cannot follow; for a plan with poses
    (``hybrid_astar``'s) the poses' polyline where even the cells fail. None when no such
    polyline passes :func:`~robot_nav.control.footprint_check.path_collision`."""
    spec = route.grid.spec
    coarse_m = _deduplicated(route.path.points_m)
    fine_m = _deduplicated(Path.from_cells(spec, route.plan.cells).points_m)
    points = _spliced(costmap, coarse_m, fine_m, footprint)
    if points is not None:
        return points
    poses = route.plan.poses
    if poses is not None:
        lattice_m = _deduplicated(poses[:, :2])
        if path_collision(costmap, lattice_m, footprint) is None:
            return lattice_m
    return None


def first_collision(costmap: Costmap, points_m: np.ndarray, footprint: Footprint) -> PathCollision | None:
    """Where ``footprint`` following ``points_m`` first collides (None: nowhere)."""
    return path_collision(costmap, _deduplicated(points_m), footprint)


def _smoothed_parts(
    grid: InflatedGrid, points_m: np.ndarray, kept: list[int], params: SmootherParams
) -> np.ndarray:
    """``points_m`` smoothed part by part between the kept vertices (indices, the ends
    among them), each part's ends kept exactly."""
    parts = [smooth_corners(grid, points_m[a : b + 1], params).points_m for a, b in itertools.pairwise(kept)]
    return np.vstack([parts[0]] + [part[1:] for part in parts[1:]])


def footprint_smoothed(
    grid: InflatedGrid, costmap: Costmap, points_m: np.ndarray, params: SmootherParams, footprint: Footprint
) -> np.ndarray:
    """``points_m`` (a polyline ``footprint`` can follow) with its corners rounded by
    :func:`~robot_nav.planning.smoothing.smooth_corners`, except those whose arc the
    footprint cannot follow: the corner nearest each collision not kept yet is kept (the
    polyline split there) and the parts smoothed again, until the footprint follows the
    whole path; ``points_m`` itself, every corner kept, at worst."""
    points = _deduplicated(points_m)
    kept = [0, len(points) - 1]
    while True:
        smoothed = _smoothed_parts(grid, points, kept, params) if len(points) > 2 else points
        hit = path_collision(costmap, smoothed, footprint)
        if hit is None:
            return smoothed
        distances = np.hypot(points[:, 0] - hit.pose.x_m, points[:, 1] - hit.pose.y_m)
        distances[kept] = np.inf
        vertex = int(np.argmin(distances))
        if not np.isfinite(distances[vertex]):
            return points
        kept = sorted([*kept, vertex])
