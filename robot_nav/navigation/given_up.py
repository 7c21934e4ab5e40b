"""Where the navigator gave paths up as blocked: so that a periodic replan does not lead
the robot back there while the path it follows is clear (a far lidar mark that comes and
goes must not swing the robot between two routes)."""

from __future__ import annotations

import numpy as np

from robot_nav.planning.metrics import sample_polyline

MAX_GIVEN_UP_POINTS = 512
"""The most points of given-up paths remembered (the latest)."""


class GivenUpSpots:
    """The points (world metres) where paths given up as blocked crossed inscribed or
    lethal cells, since the last :meth:`forget`."""

    def __init__(self) -> None:
        self.points_m = np.zeros((0, 2))

    def remember(self, points_m: np.ndarray) -> None:
        """Add (K, 2) points, keeping the latest :data:`MAX_GIVEN_UP_POINTS`."""
        self.points_m = np.vstack([self.points_m, points_m])[-MAX_GIVEN_UP_POINTS:]

    def forget(self) -> None:
        """Start afresh (a recovery cleared the costmap or waited)."""
        self.points_m = np.zeros((0, 2))

    def near(self, path_m: np.ndarray, radius_m: float, step_m: float) -> bool:
        """Whether the (N, 2) polyline ``path_m``, sampled every ``step_m``, passes within
        ``radius_m`` of a remembered point."""
        if not len(self.points_m):
            return False
        samples_m = sample_polyline(path_m, step_m)
        gaps_m = samples_m[:, None, :] - self.points_m[None, :, :]
        return bool((np.einsum("ijk,ijk->ij", gaps_m, gaps_m) <= radius_m * radius_m).any())
