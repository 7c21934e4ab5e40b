"""The colours of every figure (outcomes, collisions, cell classes), the map picture and
how figures are saved.

Figures go through matplotlib's object API (``Figure`` and ``savefig``), never pyplot,
so they need no display and leave matplotlib's global backend alone.
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from robot_nav.errors import ParameterError
from robot_nav.grid.occupancy import CellClass, GridSpec
from robot_nav.outcomes import Outcome
from robot_nav.report.palette import UNMAPPED_COLOUR, UNMAPPED_HEX, unmapped_rgba

__all__ = [
    "CELL_COLOURS",
    "COLLISION_COLOUR",
    "DPI",
    "OTHER_OUTCOME_COLOUR",
    "OUTCOME_COLOURS",
    "UNMAPPED_COLOUR",
    "UNMAPPED_HEX",
    "CellMap",
    "map_extent",
    "map_image",
    "save_figure",
    "settle_layout",
    "unmapped_cells",
    "unmapped_rgba",
]

OUTCOME_COLOURS: dict[str, str] = {
    Outcome.REACHED: "#2ca02c",
    Outcome.COLLISION: "#d62728",
    Outcome.TIMEOUT: "#ff7f0e",
    Outcome.NO_PATH: "#9467bd",
    Outcome.ERROR: "#000000",
}
"""The colour of each outcome in every figure."""

OTHER_OUTCOME_COLOUR = "#7f7f7f"
"""The colour of an outcome :data:`OUTCOME_COLOURS` does not know."""

COLLISION_COLOUR = "#d62728"
"""The colour of the collision markers."""

CELL_COLOURS: dict[CellClass, tuple[float, float, float]] = {
    CellClass.FREE: (1.0, 1.0, 1.0),
    CellClass.INFLATED: (0.85, 0.85, 0.85),
    CellClass.OCCUPIED: (0.15, 0.15, 0.15),
    CellClass.UNKNOWN: (0.55, 0.55, 0.55),
}
"""The RGB colour (0-1) of each cell class on the trajectory map."""

DPI = 120
"""The resolution every figure is saved at."""


class CellMap(Protocol):
    """What a figure draws of a map: where it lies and the class of each cell (an
    :class:`~robot_nav.grid.inflate.InflatedGrid`, or a map read from a sweep's map file)."""

    @property
    def spec(self) -> GridSpec: ...

    @property
    def classes(self) -> np.ndarray: ...


def map_image(grid: CellMap, known_grid: CellMap | None = None) -> np.ndarray:
    """(rows, cols, 3) float RGB picture of the cell classes, row 0 first (so it is
    drawn at the bottom with ``origin="lower"``); with ``known_grid`` (the map with the
    obstacles it lacks), the cells those obstacles occupy in :data:`UNMAPPED_COLOUR`.

    Raises ParameterError when ``known_grid`` is not the same size as ``grid``."""
    palette = np.ones((len(CellClass), 3))
    for cell_class, colour in CELL_COLOURS.items():
        palette[cell_class] = colour
    image = palette[np.asarray(grid.classes, dtype=np.intp)]
    if known_grid is not None:
        mask = unmapped_cells(grid, known_grid)
        image[mask] = UNMAPPED_COLOUR
    return image


def unmapped_cells(grid: CellMap, known_grid: CellMap) -> np.ndarray:
    """Boolean mask of the cells occupied on ``known_grid`` but not on ``grid``: what the
    obstacles missing from the map cover. Raises ParameterError for grids of other shapes."""
    known, mapped = np.asarray(known_grid.classes), np.asarray(grid.classes)
    if known.shape != mapped.shape:
        raise ParameterError(f"the known grid is {known.shape} cells, the map {mapped.shape}")
    return (known == CellClass.OCCUPIED) & (mapped != CellClass.OCCUPIED)


def map_extent(grid: CellMap) -> tuple[float, float, float, float]:
    """``(x0, x1, y0, y1)`` in metres: the map's extent as ``imshow`` takes it."""
    spec = grid.spec
    return (spec.origin_x_m, spec.origin_x_m + spec.width_m, spec.origin_y_m, spec.origin_y_m + spec.height_m)


def settle_layout(fig: Figure) -> None:
    """Lay ``fig`` out at :data:`DPI` on an Agg canvas, as it will be saved: drawn twice,
    since a first draw of a constrained layout (ticks not yet known) leaves the axis
    labels and an outside legend partly off the figure. Afterwards every artist's
    ``get_window_extent`` is where it will be saved."""
    if not isinstance(fig.canvas, FigureCanvasAgg):
        FigureCanvasAgg(fig)
    fig.set_dpi(DPI)
    fig.canvas.draw()
    fig.canvas.draw()


def save_figure(fig: Figure, path: str | Path) -> Path:
    """Save ``fig`` as a PNG at ``path`` (parent folders created) at :data:`DPI`, its
    layout settled first (:func:`settle_layout`), so nothing is cut off."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    settle_layout(fig)
    fig.savefig(out, dpi=DPI, format="png")
    return out
