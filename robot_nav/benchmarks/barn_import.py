"""Reading BARN's worlds from a checkout of the-barn-challenge
(https://github.com/Daffan/the-barn-challenge, MIT licence): each Gazebo world file
``jackal_helper/worlds/BARN/world_N.world`` (its static cylinder models, whose poses are
lattice points) and its path ``jackal_helper/worlds/BARN/path_files/path_N.npy``.
"""

from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np

from robot_nav.benchmarks.barn import (
    CYLINDER_RADIUS_M,
    LATTICE_M,
    LATTICE_ORIGIN_M,
    LATTICE_SHAPE,
    WORLD_COUNT,
    BarnWorld,
)
from robot_nav.errors import MapFormatError

WORLDS_FOLDER = Path("jackal_helper/worlds/BARN")
"""Where a checkout keeps the world files (``world_N.world``)."""
PATHS_FOLDER = WORLDS_FOLDER / "path_files"
"""Where a checkout keeps the paths (``path_N.npy``)."""
ON_LATTICE_M = 1e-6
"""How far a cylinder's centre may lie from its lattice point."""


def world_file(checkout: Path, index: int) -> Path:
    """The world file of BARN world ``index`` in ``checkout``."""
    return Path(checkout) / WORLDS_FOLDER / f"world_{index}.world"


def cylinder_centres(path: Path) -> np.ndarray:
    """(N, 2) world (x, y) of the cylinder models of a Gazebo world file (the models
    directly under ``<world>``; the file's ``<state>`` section repeats their poses and is
    not read). Raises MapFormatError for a file that cannot be read, a model without a
    pose or a cylinder of another radius."""
    try:
        world = ElementTree.parse(path).getroot().find("world")
    except (OSError, ElementTree.ParseError) as exc:
        raise MapFormatError(f"{path}: cannot read the world file ({exc})") from None
    if world is None:
        raise MapFormatError(f"{path}: no <world> element")
    centres = []
    for model in world.findall("model"):
        cylinder = model.find("link/collision/geometry/cylinder")
        if cylinder is None:
            continue
        name = model.get("name")
        pose, radius = model.findtext("pose"), cylinder.findtext("radius")
        if pose is None or radius is None:
            raise MapFormatError(f"{path}: model {name!r} has no pose or no radius")
        if abs(float(radius) - CYLINDER_RADIUS_M) > ON_LATTICE_M:
            raise MapFormatError(f"{path}: model {name!r} is a cylinder of radius {radius}, not 0.075")
        values = [float(v) for v in pose.split()]
        centres.append(values[:2])
    return np.array(centres, dtype=np.float64).reshape(-1, 2)


def lattice_of(path: Path, centres: np.ndarray) -> np.ndarray:
    """The occupied lattice (:data:`LATTICE_SHAPE`) of cylinders at ``centres``. Raises
    MapFormatError for a centre off the lattice."""
    offsets = (centres - np.array(LATTICE_ORIGIN_M)) / LATTICE_M
    points = np.rint(offsets).astype(np.int64)
    cols, rows = points[:, 0], points[:, 1]
    off = np.abs(offsets - points).max(axis=1) * LATTICE_M > ON_LATTICE_M
    off |= (rows < 0) | (rows >= LATTICE_SHAPE[0]) | (cols < 0) | (cols >= LATTICE_SHAPE[1])
    if off.any():
        x, y = centres[int(np.argmax(off))]
        raise MapFormatError(f"{path}: a cylinder at ({x:.4f}, {y:.4f}) is off BARN's lattice")
    occupied = np.zeros(LATTICE_SHAPE, dtype=bool)
    occupied[rows, cols] = True
    return occupied


def read_world(checkout: str | Path, index: int) -> BarnWorld:
    """BARN world ``index`` of a checkout, with its path when the checkout has it.
    Raises MapFormatError for a missing or malformed file."""
    checkout = Path(checkout)
    path = world_file(checkout, index)
    if not path.is_file():
        raise MapFormatError(
            f"{path} not found: expected a checkout of https://github.com/Daffan/the-barn-challenge"
        )
    occupied = lattice_of(path, cylinder_centres(path))
    path_file = checkout / PATHS_FOLDER / f"path_{index}.npy"
    cells = None
    if path_file.is_file():
        try:
            cells = np.asarray(np.load(path_file), dtype=np.int64)
        except (OSError, ValueError) as exc:
            raise MapFormatError(f"{path_file}: cannot read the path ({exc})") from None
        if cells.ndim != 2 or cells.shape[1] != 2:
            raise MapFormatError(f"{path_file}: expected (M, 2) path points, got shape {cells.shape}")
    return BarnWorld(index, occupied, cells)


def read_checkout(checkout: str | Path, indices: range | list[int] | None = None) -> list[BarnWorld]:
    """The worlds ``indices`` (None: all 300) of a checkout. Raises MapFormatError as
    :func:`read_world` does."""
    return [read_world(checkout, index) for index in (range(WORLD_COUNT) if indices is None else indices)]
