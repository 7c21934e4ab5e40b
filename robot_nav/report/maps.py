"""The map file a sweep writes for its figures, so reports and comparisons draw the map
from the sweep's output without building its world again.

``map.npz`` (a sweep of one world) or ``maps/world_NNNN.npz`` (each world of a sweep over
many) holds the map the robot planned on and the map with the obstacles it lacks (the
world's ``known_grid``): each one's cell classes (``classes``, ``known_classes``,
row 0 at the bottom) and where the grid lies (``rows``, ``cols``, ``resolution_m``,
``origin_x_m``, ``origin_y_m``).
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.grid.occupancy import GridSpec
from robot_nav.report.colours import CellMap

MAP_FILE = "map.npz"
"""The map file of a sweep of one world, in its output folder."""

MAPS_FOLDER = "maps"
"""The folder of a sweep over many worlds' map files, in its output folder."""

_KEYS = ("classes", "known_classes", "rows", "cols", "resolution_m", "origin_x_m", "origin_y_m")


@dataclass(frozen=True, eq=False)
class MapLayer:
    """One grid of a map file: where it lies and the class of each cell."""

    spec: GridSpec
    classes: np.ndarray


@dataclass(frozen=True, eq=False)
class SavedMap:
    """A map file read: the map the robot planned on and the map with the obstacles it
    lacks."""

    grid: MapLayer
    known_grid: MapLayer


def world_map_path(folder: str | Path, world: int) -> Path:
    """The map file of world ``world`` of a sweep over many, in output folder ``folder``."""
    return Path(folder) / MAPS_FOLDER / f"world_{world:04d}.npz"


def write_map(path: str | Path, grid: CellMap, known_grid: CellMap) -> Path:
    """Write the map file of ``grid`` and ``known_grid`` (same spec) to ``path`` (parent
    folders created). Raises ParameterError for grids of two specs."""
    if grid.spec != known_grid.spec:
        raise ParameterError(f"the known grid lies at {known_grid.spec}, the map at {grid.spec}")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    spec = grid.spec
    with out.open("wb") as handle:
        np.savez_compressed(
            handle,
            classes=np.asarray(grid.classes, dtype=np.uint8),
            known_classes=np.asarray(known_grid.classes, dtype=np.uint8),
            rows=spec.rows,
            cols=spec.cols,
            resolution_m=spec.resolution_m,
            origin_x_m=spec.origin_x_m,
            origin_y_m=spec.origin_y_m,
        )
    return out


def read_map(path: str | Path) -> SavedMap:
    """The map file at ``path``. Raises ParameterError for a file that is not one."""
    try:
        with np.load(Path(path)) as data:
            missing = next((key for key in _KEYS if key not in data), None)
            if missing is not None:
                raise ParameterError(f"{path} is not a sweep's map file (it has no '{missing}')")
            spec = GridSpec(
                int(data["rows"]),
                int(data["cols"]),
                float(data["resolution_m"]),
                float(data["origin_x_m"]),
                float(data["origin_y_m"]),
            )
            classes, known = np.array(data["classes"]), np.array(data["known_classes"])
    except (OSError, ValueError, zipfile.BadZipFile) as exc:
        raise ParameterError(f"{path} cannot be read as a sweep's map file ({type(exc).__name__})") from None
    if classes.shape != spec.shape or known.shape != spec.shape:
        raise ParameterError(f"{path}: the cells are not {spec.rows} x {spec.cols} as the file says")
    return SavedMap(MapLayer(spec, classes), MapLayer(spec, known))
