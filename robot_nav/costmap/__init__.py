"""Costmaps: per-cell traversal costs with Nav2's inflation-layer semantics."""

from robot_nav.costmap.inflation import (
    FREE,
    INSCRIBED,
    LETHAL,
    MAX_NON_OBSTACLE,
    NO_INFORMATION,
    Costmap,
    InflationParams,
    inflation_cost,
    inflation_costmap,
)

__all__ = [
    "FREE",
    "INSCRIBED",
    "LETHAL",
    "MAX_NON_OBSTACLE",
    "NO_INFORMATION",
    "Costmap",
    "InflationParams",
    "inflation_cost",
    "inflation_costmap",
]
