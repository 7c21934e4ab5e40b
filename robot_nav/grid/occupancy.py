"""The occupancy grid: a cell array plus where it lies in the world.

Conventions, used by every module:

* ``cells[row, col]``; the column runs along +x and the row along +y, so row 0 is the
  bottom of the map (the row that touches the origin) and rows run upwards, as in ROS
  and MuJoCo. Loaders of formats whose rows run downwards (images, MovingAI) flip them.
* The origin is the world position (metres) of the lower-left corner of cell (0, 0);
  cell (row, col) covers ``[x0 + col*res, x0 + (col+1)*res) x [y0 + row*res, ...)``.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from robot_nav.errors import MapFormatError, OutOfBounds


class CellClass(enum.IntEnum):
    """The class of a cell. An :class:`OccupancyGrid` holds FREE, OCCUPIED and UNKNOWN;
    inflation adds INFLATED."""

    FREE = 0
    INFLATED = 1
    OCCUPIED = 2
    UNKNOWN = 3


@dataclass(frozen=True)
class GridSpec:
    """Shape and placement of a grid: ``rows`` x ``cols`` cells of ``resolution_m``
    metres, the lower-left corner of cell (0, 0) at (``origin_x_m``, ``origin_y_m``)."""

    rows: int
    cols: int
    resolution_m: float
    origin_x_m: float = 0.0
    origin_y_m: float = 0.0

    def __post_init__(self) -> None:
        if self.rows <= 0 or self.cols <= 0:
            raise MapFormatError(f"grid must have at least one cell, got {self.rows} x {self.cols}")
        if not (self.resolution_m > 0.0 and math.isfinite(self.resolution_m)):
            raise MapFormatError(
                f"grid resolution must be a positive number of metres, got {self.resolution_m}"
            )

    @property
    def shape(self) -> tuple[int, int]:
        """``(rows, cols)``."""
        return (self.rows, self.cols)

    @property
    def width_m(self) -> float:
        """Extent along x in metres."""
        return self.cols * self.resolution_m

    @property
    def height_m(self) -> float:
        """Extent along y in metres."""
        return self.rows * self.resolution_m

    def contains_cell(self, row: int, col: int) -> bool:
        """True if (row, col) indexes a cell of the grid."""
        return 0 <= row < self.rows and 0 <= col < self.cols

    def world_to_cell(self, x_m: float, y_m: float) -> tuple[int, int]:
        """The (row, col) of the cell that contains world point (x_m, y_m).

        Raises OutOfBounds if the point is outside the grid.
        """
        col = math.floor((x_m - self.origin_x_m) / self.resolution_m)
        row = math.floor((y_m - self.origin_y_m) / self.resolution_m)
        if not self.contains_cell(row, col):
            raise OutOfBounds(
                f"point ({x_m:.3f}, {y_m:.3f}) m is outside the map, which spans "
                f"x [{self.origin_x_m:.3f}, {self.origin_x_m + self.width_m:.3f}] and "
                f"y [{self.origin_y_m:.3f}, {self.origin_y_m + self.height_m:.3f}] m"
            )
        return (row, col)

    def cell_to_world(self, row: float, col: float) -> tuple[float, float]:
        """World (x, y) in metres of the centre of cell (row, col); fractional indices
        give points inside cells."""
        x_m = self.origin_x_m + (col + 0.5) * self.resolution_m
        y_m = self.origin_y_m + (row + 0.5) * self.resolution_m
        return (x_m, y_m)

    def cells_to_world(self, cells_rc: np.ndarray) -> np.ndarray:
        """Vectorised :meth:`cell_to_world`: (N, 2) rows of (row, col) to (N, 2) of (x, y)."""
        cells = np.asarray(cells_rc, dtype=np.float64).reshape(-1, 2)
        x_m = self.origin_x_m + (cells[:, 1] + 0.5) * self.resolution_m
        y_m = self.origin_y_m + (cells[:, 0] + 0.5) * self.resolution_m
        return np.column_stack([x_m, y_m])

    def cell_centres(self) -> tuple[np.ndarray, np.ndarray]:
        """Two (rows, cols) arrays: the x and the y in metres of every cell centre."""
        xs = self.origin_x_m + (np.arange(self.cols) + 0.5) * self.resolution_m
        ys = self.origin_y_m + (np.arange(self.rows) + 0.5) * self.resolution_m
        return np.meshgrid(xs, ys)


@dataclass(frozen=True, eq=False)
class OccupancyGrid:
    """A grid of FREE / OCCUPIED / UNKNOWN cells (``uint8`` codes of :class:`CellClass`)."""

    spec: GridSpec
    cells: np.ndarray

    def __post_init__(self) -> None:
        if self.cells.shape != self.spec.shape:
            raise MapFormatError(
                f"cell array has shape {self.cells.shape} but the grid spec says {self.spec.shape}"
            )
        allowed = (CellClass.FREE, CellClass.OCCUPIED, CellClass.UNKNOWN)
        if not np.isin(self.cells, allowed).all():
            raise MapFormatError("occupancy cells must be FREE (0), OCCUPIED (2) or UNKNOWN (3)")

    @classmethod
    def from_masks(
        cls, spec: GridSpec, occupied: np.ndarray, unknown: np.ndarray | None = None
    ) -> OccupancyGrid:
        """Build a grid from boolean masks (row 0 at the bottom)."""
        cells = np.full(spec.shape, CellClass.FREE, dtype=np.uint8)
        if unknown is not None:
            cells[np.asarray(unknown, dtype=bool)] = CellClass.UNKNOWN
        cells[np.asarray(occupied, dtype=bool)] = CellClass.OCCUPIED
        return cls(spec, cells)

    @property
    def occupied(self) -> np.ndarray:
        """Boolean mask of occupied cells."""
        return self.cells == CellClass.OCCUPIED

    @property
    def free(self) -> np.ndarray:
        """Boolean mask of free cells."""
        return self.cells == CellClass.FREE

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, OccupancyGrid):
            return NotImplemented
        return self.spec == other.spec and np.array_equal(self.cells, other.cells)

    __hash__ = None  # type: ignore[assignment]
