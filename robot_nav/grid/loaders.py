"""One entry point for every map format, and how a user's start/goal numbers map to
cells for each format."""

from __future__ import annotations

import enum
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robot_nav.errors import MapFormatError, OutOfBounds
from robot_nav.grid.images import load_image
from robot_nav.grid.movingai import MapProblem, load_movingai_map, load_movingai_scen
from robot_nav.grid.occupancy import CellClass, GridSpec, OccupancyGrid
from robot_nav.grid.ros_map import load_ros_map

__all__ = [
    "LoadedMap",
    "MapProblem",
    "PointUnits",
    "load_array",
    "load_image",
    "load_map",
    "load_movingai_map",
    "load_movingai_scen",
    "load_ros_map",
]


class PointUnits(enum.Enum):
    """How a user gives points on a map: metres in the world frame, or (column, row)
    cells as the file counts them."""

    METRES = "metres"
    CELLS = "cells"


@dataclass(frozen=True, eq=False)
class LoadedMap:
    """A grid plus how points on it are given. ``rows_down`` says the file counts rows
    from the top (MovingAI, images), so a user's row is flipped."""

    grid: OccupancyGrid
    units: PointUnits
    rows_down: bool
    source: Path

    def point_to_cell(self, x: float, y: float) -> tuple[int, int]:
        """Grid (row, col) of a user point. Raises OutOfBounds if it is off the map."""
        spec = self.grid.spec
        if self.units is PointUnits.METRES:
            return spec.world_to_cell(x, y)
        col, row = round(x), round(y)
        if abs(col - x) > 1e-9 or abs(row - y) > 1e-9:
            raise OutOfBounds(f"cell ({x}, {y}) of {self.source.name} must be whole (column, row) numbers")
        if not (0 <= col < spec.cols and 0 <= row < spec.rows):
            raise OutOfBounds(
                f"cell (column {col}, row {row}) is outside {self.source.name}, which has "
                f"columns 0-{spec.cols - 1} and rows 0-{spec.rows - 1}"
            )
        return (spec.rows - 1 - row, col) if self.rows_down else (row, col)


def load_array(
    source: str | Path | np.ndarray,
    resolution_m: float = 1.0,
    origin_xy_m: tuple[float, float] = (0.0, 0.0),
) -> OccupancyGrid:
    """A grid from a 2-D array (or a ``.npy`` file), ``array[row, col]`` with row 0 at
    the bottom. Booleans: True is occupied. Numbers: 0 free, > 0 occupied, < 0 unknown.

    Raises MapFormatError for a missing file, a non-2-D array or NaN values.
    """
    name = "array"
    if not isinstance(source, np.ndarray):
        name = str(source)
        try:
            source = np.load(source, allow_pickle=False)
        except FileNotFoundError:
            raise MapFormatError(f"{name}: file not found") from None
        except ValueError as exc:
            raise MapFormatError(f"{name}: not a numpy .npy array: {exc}") from None
    array = np.asarray(source)
    if array.ndim != 2:
        raise MapFormatError(f"{name}: expected a 2-D array, got shape {array.shape}")
    if array.dtype.kind not in "biuf":
        raise MapFormatError(f"{name}: expected a boolean or numeric array, got dtype {array.dtype}")
    if array.dtype.kind == "f" and np.isnan(array).any():
        raise MapFormatError(f"{name}: array contains NaN; use -1 for unknown cells")
    spec = GridSpec(array.shape[0], array.shape[1], resolution_m, *origin_xy_m)
    if array.dtype == bool:
        return OccupancyGrid.from_masks(spec, array)
    cells = np.full(array.shape, CellClass.FREE, dtype=np.uint8)
    cells[array > 0] = CellClass.OCCUPIED
    cells[array < 0] = CellClass.UNKNOWN
    return OccupancyGrid(spec, cells)


def load_map(path: str | Path, resolution_m: float | None = None) -> LoadedMap:
    """Load any supported map file, chosen by its suffix: ``.map`` (MovingAI),
    ``.yaml``/``.yml`` (ROS map_server), ``.npy`` (array), ``.png``/``.pgm``/others
    (image). ``resolution_m`` applies to the formats that carry none (default 1 m).

    Raises MapFormatError for an unknown suffix or a bad file.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    res = 1.0 if resolution_m is None else resolution_m
    if suffix == ".map":
        return LoadedMap(load_movingai_map(path, res), PointUnits.CELLS, True, path)
    if suffix in (".yaml", ".yml"):
        if resolution_m is not None:
            raise MapFormatError(f"{path}: a ROS map sets its own resolution; drop --resolution")
        return LoadedMap(load_ros_map(path), PointUnits.METRES, True, path)
    if suffix == ".npy":
        return LoadedMap(load_array(path, res), PointUnits.CELLS, False, path)
    if suffix in (".png", ".pgm", ".bmp", ".gif", ".tif", ".tiff"):
        return LoadedMap(load_image(path, res), PointUnits.CELLS, True, path)
    raise MapFormatError(
        f"{path}: unknown map format {suffix!r}; use .map (MovingAI), .yaml (ROS), .npy or .png/.pgm"
    )
