"""How far the robot has come along the path it follows, and the points of the path still
ahead of it (which the navigator checks against the live costmap)."""

from __future__ import annotations

import numpy as np

from robot_nav.geometry import Pose2D
from robot_nav.geometry.path import advance_on_path, arc_lengths, as_polyline, distance_along
from robot_nav.planning.metrics import sample_polyline


class PathProgress:
    """The robot's progress along one path at a time: its segment and the distance along
    the path (``along_m``), which only move forward (:meth:`advance`), and the path
    sampled finely for the checks ahead of the robot (:meth:`ahead`)."""

    def __init__(self) -> None:
        self.along_m = 0.0
        """How far along the path the robot is (metres from its first point)."""
        self._segment = 0
        self._points = np.zeros((2, 2))
        self._arc_m = np.zeros(2)
        self._samples = np.zeros((0, 2))
        self._sample_arc_m = np.zeros(0)

    def follow(self, path_m: np.ndarray, sample_step_m: float | None) -> None:
        """Start along ``path_m`` (N, 2) from its first point (an empty path reads as two
        points at the origin); samples it every ``sample_step_m`` metres for
        :meth:`ahead`, or not at all with None (the previous path's samples stay)."""
        self._segment = 0
        points = as_polyline(path_m)
        if not len(points):
            points = np.zeros((2, 2))
        self._points = points
        self.along_m = 0.0
        self._arc_m = arc_lengths(points)
        if sample_step_m is None:
            return
        self._samples = sample_polyline(points, sample_step_m)
        self._sample_arc_m = arc_lengths(self._samples)

    def advance(self, pose: Pose2D, search_m: float) -> None:
        """Move the progress to where the robot at ``pose`` is now, looking at most
        ``search_m`` metres ahead along the path for it."""
        self._segment, fraction = advance_on_path(
            self._points, self._arc_m, self._segment, pose.x_m, pose.y_m, search_m
        )
        self.along_m = distance_along(self._arc_m, self._segment, fraction)

    def ahead(self, skip_m: float) -> np.ndarray:
        """The path's samples (K, 2) more than ``skip_m`` metres beyond the robot."""
        return self._samples[self._sample_arc_m >= self.along_m + skip_m]
