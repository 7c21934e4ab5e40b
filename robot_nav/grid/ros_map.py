"""ROS map_server maps: a YAML file naming an image, with map_server's semantics.

:func:`read_ros_map` reads any map, its origin's yaw included (:class:`RosMap`: the grid
in the map's own frame plus the yaw); :func:`load_ros_map` gives the plain
:class:`OccupancyGrid` a planner uses, so it accepts only maps whose yaw is 0 (a grid's
rows and columns run along the world's axes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robot_nav.config.reader import DocumentReader
from robot_nav.errors import MapFormatError
from robot_nav.grid.images import ThresholdParams, grid_from_shades, read_grey_image
from robot_nav.grid.occupancy import GridSpec, OccupancyGrid

_KNOWN_KEYS = frozenset({"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"})


def _reader(path: Path) -> DocumentReader:
    """The reader of a map_server YAML file: its errors are MapFormatErrors naming the
    file and the key."""
    return DocumentReader(path, kind=MapFormatError)


def _number(reader: DocumentReader, doc: dict[str, Any], key: str, default: float | None = None) -> float:
    if key not in doc:
        if default is None:
            raise reader.fail(key, "missing; it is required")
        return default
    return reader.number(doc[key], key)


def _origin(reader: DocumentReader, doc: dict[str, Any]) -> tuple[float, float, float]:
    if "origin" not in doc:
        raise reader.fail("origin", "missing; give [x, y, yaw], the lower-left pixel's pose")
    x_m, y_m, yaw_rad = reader.vector(doc["origin"], "origin", 3, "x, y, yaw in metres and radians")
    return (x_m, y_m, yaw_rad)


def _threshold_params(reader: DocumentReader, doc: dict[str, Any]) -> ThresholdParams:
    negate = doc.get("negate", 0)
    if negate not in (0, 1, True, False):
        raise reader.fail("negate", f"expected 0 or 1, got {negate!r}")
    occupied = _number(reader, doc, "occupied_thresh", 0.65)
    free = _number(reader, doc, "free_thresh", 0.196)
    if not 0.0 <= free <= occupied <= 1.0:
        raise reader.fail(
            "free_thresh",
            f"{free} with occupied_thresh {occupied}: they must satisfy "
            "0 <= free_thresh <= occupied_thresh <= 1",
        )
    mode = doc.get("mode", "trinary")
    if mode != "trinary":
        raise reader.fail(
            "mode", f"{mode!r} is not supported; robot_nav reads 'trinary' maps (free / occupied / unknown)"
        )
    return ThresholdParams(negate=bool(negate), occupied_thresh=occupied, free_thresh=free)


@dataclass(frozen=True, eq=False)
class RosMap:
    """A map_server map as read: ``grid`` holds the cells in the map's own frame (its
    spec's origin is the origin's x and y, the world position of the lower-left
    pixel's corner, and its rows and columns run along the map's axes), which is turned
    by ``yaw_rad`` about that corner from the world's axes. ``thresholds`` are the
    YAML's negate and thresholds, ``path`` the YAML file and ``image_path`` the image."""

    path: Path
    image_path: Path
    grid: OccupancyGrid
    yaw_rad: float
    thresholds: ThresholdParams

    @property
    def origin_xy_m(self) -> tuple[float, float]:
        """The world position of the lower-left pixel's corner."""
        return (self.grid.spec.origin_x_m, self.grid.spec.origin_y_m)

    def map_to_world(self, points_xy_m: np.ndarray) -> np.ndarray:
        """World (x, y) of points given in the map's unturned coordinates (those of
        ``grid.spec``: the origin corner plus offsets along the map's axes)."""
        points = np.asarray(points_xy_m, dtype=np.float64).reshape(-1, 2)
        origin = np.array(self.origin_xy_m)
        cos_yaw, sin_yaw = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        rotation = np.array([[cos_yaw, -sin_yaw], [sin_yaw, cos_yaw]])
        return origin + (points - origin) @ rotation.T

    def world_to_map(self, points_xy_m: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`map_to_world`."""
        points = np.asarray(points_xy_m, dtype=np.float64).reshape(-1, 2)
        origin = np.array(self.origin_xy_m)
        cos_yaw, sin_yaw = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        rotation = np.array([[cos_yaw, -sin_yaw], [sin_yaw, cos_yaw]])
        return origin + (points - origin) @ rotation


def read_ros_map(yaml_path: str | Path) -> RosMap:
    """Read a map_server YAML file and the image it names, any origin yaw allowed.

    ``origin`` is the world pose of the lower-left pixel; image row 0 is the top of the
    map; ``negate``, ``occupied_thresh`` and ``free_thresh`` as map_server and Nav2 read
    them (see :class:`ThresholdParams`). Raises MapFormatError naming the file and key
    for anything invalid.
    """
    path = Path(yaml_path)
    reader = _reader(path)
    try:
        doc = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise reader.problem("file not found") from None
    except yaml.YAMLError as exc:
        raise reader.problem(f"not valid YAML: {exc}".splitlines()[0]) from None
    if not isinstance(doc, dict):
        raise reader.problem("expected a YAML mapping with keys image, resolution, origin")
    reader.mapping(doc, "", _KNOWN_KEYS)
    if "image" not in doc:
        raise reader.fail("image", "missing; name the map image file")
    image = reader.string(doc["image"], "image")
    resolution_m = _number(reader, doc, "resolution")
    if resolution_m <= 0.0:
        raise reader.fail("resolution", f"must be positive metres per pixel, got {resolution_m:g}")
    x_m, y_m, yaw_rad = _origin(reader, doc)
    params = _threshold_params(reader, doc)
    image_path = (path.parent / image).resolve()
    if not image_path.is_file():
        raise reader.fail("image", f"file {image_path} not found (relative to the map's YAML file)")
    shades = read_grey_image(image_path)
    spec = GridSpec(shades.shape[0], shades.shape[1], resolution_m, x_m, y_m)
    return RosMap(path, image_path, grid_from_shades(shades, spec, params), yaw_rad, params)


def load_ros_map(yaml_path: str | Path) -> OccupancyGrid:
    """Read a map_server YAML file and the image it names as a grid.

    ``origin`` is the world pose of the lower-left pixel; image row 0 is the top of the
    map. Raises MapFormatError naming the file and key for anything invalid, and for a
    non-zero origin yaw (a grid runs along the world's axes; :func:`read_ros_map`
    reads such a map, and robot_nav.worlds.import_map turns it into a world).
    """
    ros_map = read_ros_map(yaml_path)
    if abs(ros_map.yaw_rad) > 1e-12:
        raise _reader(ros_map.path).fail(
            "origin",
            f"yaw {ros_map.yaw_rad} is not supported for a grid map; rotate the image and set yaw "
            "to 0, or import the map as a world (robot_nav.worlds.import_map)",
        )
    return ros_map.grid
