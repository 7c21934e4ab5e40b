"""Reading grey-level images (PGM exactly, other formats through imageio) and turning
grey levels into cell classes with map_server's thresholds."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robot_nav.errors import MapFormatError
from robot_nav.grid.occupancy import CellClass, GridSpec, OccupancyGrid


@dataclass(frozen=True)
class ThresholdParams:
    """map_server's trinary interpretation of a grey level ``shade`` in [0, 1]:
    ``occ = shade if negate else 1 - shade``; occupied if ``occ > occupied_thresh``,
    free if ``occ < free_thresh``, unknown otherwise."""

    negate: bool = False
    occupied_thresh: float = 0.65
    free_thresh: float = 0.196


def _pgm_tokens(data: bytes, count: int) -> tuple[list[bytes], int]:
    tokens: list[bytes] = []
    pos = 2
    while len(tokens) < count:
        while pos < len(data) and data[pos : pos + 1].isspace():
            pos += 1
        if pos < len(data) and data[pos : pos + 1] == b"#":
            while pos < len(data) and data[pos : pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos : pos + 1].isspace() and data[pos : pos + 1] != b"#":
            pos += 1
        if start == pos:
            break
        tokens.append(data[start:pos])
    return tokens, pos


def read_pgm(path: Path) -> tuple[np.ndarray, int]:
    """Read a binary (P5) or plain (P2) PGM file: (pixel array rows top to bottom, maxval).

    Raises MapFormatError for anything that is not a well-formed PGM.
    """
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise MapFormatError(f"{path}: image file not found") from None
    magic = data[:2]
    if magic not in (b"P5", b"P2"):
        raise MapFormatError(f"{path}: not a PGM image (magic number {magic!r}, expected P5 or P2)")
    tokens, pos = _pgm_tokens(data, 3)
    try:
        width, height, maxval = (int(t) for t in tokens)
    except ValueError:
        raise MapFormatError(f"{path}: bad PGM header (width, height, maxval)") from None
    if width <= 0 or height <= 0 or not 0 < maxval < 65536:
        raise MapFormatError(f"{path}: bad PGM header: {width} x {height}, maxval {maxval}")
    if magic == b"P5":
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype(np.uint8)
        body = data[pos + 1 : pos + 1 + width * height * dtype.itemsize]
        if len(body) < width * height * dtype.itemsize:
            raise MapFormatError(f"{path}: PGM pixel data is truncated ({width} x {height} expected)")
        pixels = np.frombuffer(body, dtype=dtype).reshape(height, width)
    else:
        values = data[pos:].split()
        if len(values) < width * height:
            raise MapFormatError(f"{path}: PGM pixel data is truncated ({width} x {height} expected)")
        pixels = np.array([int(v) for v in values[: width * height]]).reshape(height, width)
    return pixels.astype(np.int64), maxval


def read_grey_image(path: Path) -> np.ndarray:
    """Grey levels in [0, 1] of an image file, rows top to bottom.

    Colour channels are averaged, as map_server does; an alpha channel is ignored.
    Raises MapFormatError if the file is missing or not an image.
    """
    if path.suffix.lower() == ".pgm":
        pixels, maxval = read_pgm(path)
        return pixels / float(maxval)
    import imageio.v3 as iio

    try:
        image = np.asarray(iio.imread(path))
    except FileNotFoundError:
        raise MapFormatError(f"{path}: image file not found") from None
    except Exception as exc:  # imageio raises many unrelated types for a bad file
        raise MapFormatError(f"{path}: cannot read image: {exc}") from None
    scale = float(np.iinfo(image.dtype).max) if image.dtype.kind in "ui" else 1.0
    if image.ndim == 3:
        channels = min(image.shape[2], 3)
        image = image[:, :, :channels].mean(axis=2)
    if image.ndim != 2:
        raise MapFormatError(f"{path}: expected a 2-D grey or colour image, got shape {image.shape}")
    return image / scale


def grid_from_shades(shades_top_down: np.ndarray, spec: GridSpec, params: ThresholdParams) -> OccupancyGrid:
    """Classify grey levels (rows top to bottom) into a grid (rows bottom to top)."""
    occ = shades_top_down if params.negate else 1.0 - shades_top_down
    cells = np.full(occ.shape, CellClass.UNKNOWN, dtype=np.uint8)
    cells[occ > params.occupied_thresh] = CellClass.OCCUPIED
    cells[occ < params.free_thresh] = CellClass.FREE
    return OccupancyGrid(spec, np.ascontiguousarray(cells[::-1]))


def load_image(
    path: str | Path,
    resolution_m: float = 1.0,
    origin_xy_m: tuple[float, float] = (0.0, 0.0),
    params: ThresholdParams | None = None,
) -> OccupancyGrid:
    """Read a PNG/PGM (or any image imageio reads) as a map, dark pixels occupied.

    The lower-left pixel's corner lies at ``origin_xy_m``. Raises MapFormatError.
    """
    path = Path(path)
    shades = read_grey_image(path)
    spec = GridSpec(shades.shape[0], shades.shape[1], resolution_m, *origin_xy_m)
    return grid_from_shades(shades, spec, params or ThresholdParams())
