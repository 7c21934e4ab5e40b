"""When a robot among people yields: it has stood still for ``yield_wait`` with someone
within ``yield_distance`` of its footprint (Nav2-style parameters of
:class:`~robot_nav.navigation.params.NavigationParams`); the navigator then backs off to
let them by."""

from __future__ import annotations

import numpy as np

from robot_nav.costmap.people_layer import PeopleLayer
from robot_nav.geometry import Pose2D
from robot_nav.navigation.params import NavigationParams

STANDING_MPS = 0.02
"""A commanded forward speed below this counts as standing still."""


class YieldWatch:
    """Watches how long the robot has stood close to someone the last scan saw."""

    def __init__(self, params: NavigationParams, people_layer: PeopleLayer) -> None:
        self.params = params
        self.people_layer = people_layer
        self._crowded_since_s: float | None = None

    def due(self, time_s: float, pose: Pose2D, last_linear_mps: float) -> bool:
        """Whether the robot at ``pose``, last commanded ``last_linear_mps``, should yield
        now (the watch starts again after it says so)."""
        if not self._close(pose, last_linear_mps):
            self._crowded_since_s = None
            return False
        if self._crowded_since_s is None:
            self._crowded_since_s = time_s
        if time_s - self._crowded_since_s + 1e-9 < self.params.yield_wait_s:
            return False
        self._crowded_since_s = None
        return True

    def _close(self, pose: Pose2D, last_linear_mps: float) -> bool:
        """Whether the robot stands with someone within ``yield_distance`` of its footprint."""
        seen = self.people_layer.last_seen
        if not seen.count or abs(last_linear_mps) >= STANDING_MPS:
            return False
        footprint_m = self.people_layer.costmap.params.inscribed_radius_m
        gaps_m = np.hypot(seen.positions_m[:, 0] - pose.x_m, seen.positions_m[:, 1] - pose.y_m)
        return bool((gaps_m - seen.radii_m - footprint_m <= self.params.yield_distance_m).any())
