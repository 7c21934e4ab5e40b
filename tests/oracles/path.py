"""Path geometry as numpy worked it out before it was compiled: the oracle
:func:`robot_nav.geometry.path.advance_on_path` is checked against."""

from __future__ import annotations

import numpy as np

from robot_nav.geometry.path import project_onto_path


def numpy_advance(
    points: np.ndarray, cumulative_m: np.ndarray, segment: int, x_m: float, y_m: float, search_dist_m: float
) -> tuple[int, float]:
    """advance_on_path as it was before it was compiled: the window by numpy's
    searchsorted, then the projection onto it."""
    limit_m = cumulative_m[segment] + search_dist_m
    window_end = int(np.searchsorted(cumulative_m, limit_m, side="right"))
    window_end = min(len(points) - 1, max(window_end, segment + 1))
    found, fraction = project_onto_path(points, x_m, y_m, segment, window_end)
    return min(found, len(points) - 2), fraction
