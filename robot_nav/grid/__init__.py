"""Occupancy grids: cell classes, inflation and map loaders."""

from robot_nav.grid.inflate import InflatedGrid, clearance_map, inflate
from robot_nav.grid.loaders import (
    MapProblem,
    load_array,
    load_image,
    load_map,
    load_movingai_map,
    load_movingai_scen,
    load_ros_map,
)
from robot_nav.grid.occupancy import CellClass, GridSpec, OccupancyGrid

__all__ = [
    "CellClass",
    "GridSpec",
    "InflatedGrid",
    "MapProblem",
    "OccupancyGrid",
    "clearance_map",
    "inflate",
    "load_array",
    "load_image",
    "load_map",
    "load_movingai_map",
    "load_movingai_scen",
    "load_ros_map",
]
