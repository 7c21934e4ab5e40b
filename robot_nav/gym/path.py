"""The next waypoints of a path from where the robot is: the ``path`` observation before it
is turned into the robot's frame."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PathWaypoints:
    """``count`` points ``spacing_m`` apart along a path, from its point nearest the robot."""

    count: int
    spacing_m: float

    def ahead(
        self, path_m: np.ndarray | None, robot_xy_m: tuple[float, float], goal_xy_m: tuple[float, float]
    ) -> np.ndarray:
        """World points (count, 2): along ``path_m`` (n, 2) at ``spacing_m``, ``2 spacing_m``,
        ... past the path's point nearest ``robot_xy_m`` (its nearest point on any
        segment), the path's last point past its end; the goal for an empty path."""
        if path_m is None or len(path_m) == 0:
            return np.tile(np.asarray(goal_xy_m, dtype=np.float64), (self.count, 1))
        path = np.asarray(path_m, dtype=np.float64)
        if len(path) == 1:
            return np.tile(path[0], (self.count, 1))
        segments = np.diff(path, axis=0)
        lengths_m = np.hypot(segments[:, 0], segments[:, 1])
        along_m = np.concatenate(([0.0], np.cumsum(lengths_m)))
        nearest_m = _nearest_arc_length(path, segments, lengths_m, along_m, np.asarray(robot_xy_m))
        wanted_m = np.minimum(nearest_m + self.spacing_m * np.arange(1, self.count + 1), along_m[-1])
        return np.column_stack(
            (np.interp(wanted_m, along_m, path[:, 0]), np.interp(wanted_m, along_m, path[:, 1]))
        )


def _nearest_arc_length(
    path: np.ndarray, segments: np.ndarray, lengths_m: np.ndarray, along_m: np.ndarray, point: np.ndarray
) -> float:
    """The arc length of the point of the path nearest ``point``."""
    squared = np.maximum(lengths_m**2, 1e-18)
    fractions = np.clip(np.einsum("ij,ij->i", point - path[:-1], segments) / squared, 0.0, 1.0)
    closest = path[:-1] + fractions[:, None] * segments
    gaps = np.einsum("ij,ij->i", closest - point, closest - point)
    best = int(np.argmin(gaps))
    return float(along_m[best] + fractions[best] * lengths_m[best])
