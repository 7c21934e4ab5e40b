"""The lidar's readings as numpy worked them out before they were compiled: the oracle
:func:`robot_nav.sensors.lidar.finish_ranges` is checked against."""

from __future__ import annotations

import math

import numpy as np


def numpy_ranges(
    distances: np.ndarray,
    geom_ids: np.ndarray,
    rng: np.random.Generator,
    noise_std_m: float,
    range_min_m: float,
    range_max_m: float,
    dropped: np.ndarray,
) -> np.ndarray:
    """Ranges from ray distances and hit geoms: noise from ``rng``, inf for no hit or one
    beyond ``range_max_m``, nan below ``range_min_m`` or on a ``dropped`` geom."""
    ranges = distances.copy()
    hit = geom_ids >= 0
    hidden = np.zeros(len(ranges), dtype=np.bool_)
    hidden[hit] = dropped[geom_ids[hit]]
    if noise_std_m > 0.0:
        ranges = ranges + rng.normal(0.0, noise_std_m, len(ranges))
    ranges[~hit] = math.inf
    ranges[hit & (ranges > range_max_m)] = math.inf
    ranges[hit & (ranges < range_min_m)] = math.nan
    ranges[hidden] = math.nan
    return ranges
