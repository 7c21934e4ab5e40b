"""A picture of a plan in the colours of the paper's Figure 3."""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path as FilePath

import numpy as np

from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass

RGB = tuple[int, int, int]


@dataclass(frozen=True)
class PlanImageStyle:
    """Colours (RGB) of the cell classes and overlays, and the upscaling factor
    (None picks one that makes the picture at least 600 pixels across)."""

    free: RGB = (126, 200, 120)
    inflated: RGB = (150, 90, 190)
    occupied: RGB = (0, 0, 0)
    unknown: RGB = (255, 255, 255)
    expanded_once: RGB = (150, 215, 245)
    expanded_more: RGB = (30, 70, 200)
    grid_path: RGB = (230, 30, 30)
    key_points: RGB = (255, 230, 0)
    smoothed_path: RGB = (255, 140, 0)
    scale: int | None = None


def _scale(style: PlanImageStyle, rows: int, cols: int) -> int:
    if style.scale is not None:
        return max(1, style.scale)
    return max(1, int(np.ceil(600 / max(rows, cols))))


def base_image(grid: InflatedGrid, expansions: np.ndarray | None, style: PlanImageStyle) -> np.ndarray:
    """(rows, cols, 3) uint8 picture of the cell classes and expansion counts, with
    grid row 0 at the bottom of the picture."""
    palette = np.zeros((4, 3), dtype=np.uint8)
    palette[CellClass.FREE] = style.free
    palette[CellClass.INFLATED] = style.inflated
    palette[CellClass.OCCUPIED] = style.occupied
    palette[CellClass.UNKNOWN] = style.unknown
    image = palette[grid.classes]
    if expansions is not None:
        image[expansions == 1] = style.expanded_once
        image[expansions > 1] = style.expanded_more
    return image


def _draw_polyline(image: np.ndarray, points_px: np.ndarray, colour: RGB, width_px: int) -> None:
    height, width = image.shape[:2]
    for begin, end in itertools.pairwise(points_px):
        count = int(np.ceil(np.abs(end - begin).max())) + 1
        samples = begin + np.linspace(0.0, 1.0, count)[:, None] * (end - begin)
        _stamp(image, samples, colour, width_px, height, width)


def _stamp(
    image: np.ndarray, points_px: np.ndarray, colour: RGB, size_px: int, height: int, width: int
) -> None:
    half = size_px // 2
    offsets = np.arange(-half, size_px - half)
    cols = (np.round(points_px[:, 0])[:, None, None] + offsets[None, None, :]).astype(np.int64)
    rows = (np.round(points_px[:, 1])[:, None, None] + offsets[None, :, None]).astype(np.int64)
    cols, rows = np.broadcast_arrays(cols, rows)
    keep = (rows >= 0) & (rows < height) & (cols >= 0) & (cols < width)
    image[rows[keep], cols[keep]] = colour


def plan_image(
    grid: InflatedGrid,
    expansions: np.ndarray | None = None,
    grid_cells: np.ndarray | None = None,
    key_cells: np.ndarray | None = None,
    smoothed_points_m: np.ndarray | None = None,
    style: PlanImageStyle | None = None,
    crop_unknown: bool = False,
) -> np.ndarray:
    """An RGB picture of a plan: cells coloured by class and expansion count, the grid
    path, its key points and the optimised path drawn over them. ``crop_unknown`` cuts
    away the margins that are unknown space only (ROS maps are mostly unknown)."""
    style = style or PlanImageStyle()
    rows, cols = grid.spec.shape
    scale = _scale(style, rows, cols)
    image = np.repeat(np.repeat(base_image(grid, expansions, style)[::-1], scale, 0), scale, 1)
    line_px = max(1, scale // 2)

    def cells_to_px(cells: np.ndarray) -> np.ndarray:
        cells = np.asarray(cells, dtype=np.float64).reshape(-1, 2)
        return np.column_stack([(cells[:, 1] + 0.5) * scale, (rows - cells[:, 0] - 0.5) * scale])

    if grid_cells is not None and len(grid_cells):
        _draw_polyline(image, cells_to_px(grid_cells), style.grid_path, line_px)
    if smoothed_points_m is not None and len(smoothed_points_m):
        spec = grid.spec
        points = np.asarray(smoothed_points_m, dtype=np.float64)
        cells = np.column_stack(
            [
                (points[:, 1] - spec.origin_y_m) / spec.resolution_m - 0.5,
                (points[:, 0] - spec.origin_x_m) / spec.resolution_m - 0.5,
            ]
        )
        _draw_polyline(image, cells_to_px(cells), style.smoothed_path, line_px)
    if key_cells is not None and len(key_cells):
        _stamp(image, cells_to_px(key_cells), style.key_points, max(3, scale + 1), *image.shape[:2])
    if crop_unknown:
        image = _crop(image, style.unknown, margin_px=2 * scale)
    return image


def _crop(image: np.ndarray, background: RGB, margin_px: int) -> np.ndarray:
    content = np.any(image != np.asarray(background, dtype=np.uint8), axis=2)
    if not content.any():
        return image
    rows = np.flatnonzero(content.any(axis=1))
    cols = np.flatnonzero(content.any(axis=0))
    top, bottom = max(0, rows[0] - margin_px), min(image.shape[0], rows[-1] + 1 + margin_px)
    left, right = max(0, cols[0] - margin_px), min(image.shape[1], cols[-1] + 1 + margin_px)
    return image[top:bottom, left:right]


def write_png(path: str | FilePath, image: np.ndarray) -> None:
    """Write an RGB image as PNG (parent folders are created)."""
    import imageio.v3 as iio

    target = FilePath(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(target, image)
