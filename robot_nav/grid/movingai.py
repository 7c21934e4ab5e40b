"""MovingAI benchmark maps (``.map``) and scenario files (``.scen``).

A MovingAI map lists its rows top to bottom and its problems use (x, y) = (column, row
from the top). Grids here have row 0 at the bottom, so the loader flips the rows and the
scenario reader turns a file's (x, y) into a grid (row, col).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robot_nav.errors import MapFormatError
from robot_nav.grid.occupancy import CellClass, GridSpec, OccupancyGrid

_PASSABLE = frozenset(".GS")
_BLOCKED = frozenset("@OTW")


@dataclass(frozen=True)
class MapProblem:
    """One line of a ``.scen`` file, with start and goal already converted to grid
    (row, col) cells. ``optimal_length`` is in cells (octile costs, no corner cutting)."""

    index: int
    bucket: int
    start_cell: tuple[int, int]
    goal_cell: tuple[int, int]
    optimal_length: float
    optimal_precision: float = 0.0

    def matches_optimum(self, length: float, rel_tol: float = 1e-6) -> bool:
        """True if ``length`` equals the optimum to ``rel_tol`` (relative) or to the
        precision the file printed it with (half a unit of its last digit)."""
        tolerance = max(rel_tol * max(1.0, self.optimal_length), self.optimal_precision)
        return abs(length - self.optimal_length) <= tolerance


def _header_value(path: Path, lines: list[str], index: int, key: str) -> str:
    if index >= len(lines):
        raise MapFormatError(f"{path}: line {index + 1}: file ends before the '{key}' header")
    words = lines[index].split()
    if not words or words[0] != key:
        raise MapFormatError(f"{path}: line {index + 1}: expected '{key} ...', got {lines[index]!r}")
    return words[1] if len(words) > 1 else ""


def _header_int(path: Path, lines: list[str], index: int, key: str) -> int:
    value = _header_value(path, lines, index, key)
    try:
        number = int(value)
    except ValueError:
        raise MapFormatError(
            f"{path}: line {index + 1}: '{key}' needs a positive integer, got {value!r}"
        ) from None
    if number <= 0:
        raise MapFormatError(f"{path}: line {index + 1}: '{key}' must be positive, got {number}")
    return number


def _read_lines(path: Path) -> list[str]:
    try:
        text = path.read_text(encoding="ascii")
    except FileNotFoundError:
        raise MapFormatError(f"{path}: file not found") from None
    except UnicodeDecodeError:
        raise MapFormatError(f"{path}: not a text file (MovingAI files are ASCII)") from None
    lines = [line.rstrip("\r") for line in text.split("\n")]
    if lines and lines[-1] == "":
        lines.pop()  # the newline that ends the last line
    return lines


def load_movingai_map(path: str | Path, resolution_m: float = 1.0) -> OccupancyGrid:
    """Read a MovingAI ``.map`` file.

    Raises MapFormatError naming the file and line for a bad header, a short or long
    row, or an unknown terrain character.
    """
    path = Path(path)
    lines = _read_lines(path)
    _header_value(path, lines, 0, "type")
    height = _header_int(path, lines, 1, "height")
    width = _header_int(path, lines, 2, "width")
    _header_value(path, lines, 3, "map")
    rows = lines[4 : 4 + height]
    if len(rows) < height:
        raise MapFormatError(
            f"{path}: header says height {height} but the file has only {len(rows)} map rows"
        )
    blocked = np.zeros((height, width), dtype=bool)
    for offset, row_text in enumerate(rows):
        line_number = 5 + offset
        if len(row_text) != width:
            raise MapFormatError(
                f"{path}: line {line_number}: row has {len(row_text)} cells, header says width {width}"
            )
        chars = np.frombuffer(row_text.encode("ascii"), dtype="S1")
        bad = set(row_text) - _PASSABLE - _BLOCKED
        if bad:
            raise MapFormatError(
                f"{path}: line {line_number}: unknown terrain {sorted(bad)}; "
                "expected one of . G S (passable) or @ O T W (blocked)"
            )
        blocked[offset] = np.isin(chars, [c.encode() for c in _BLOCKED])
    spec = GridSpec(rows=height, cols=width, resolution_m=resolution_m)
    cells = np.where(blocked[::-1], CellClass.OCCUPIED, CellClass.FREE).astype(np.uint8)
    return OccupancyGrid(spec, cells)


def _scen_fields(path: Path, line_number: int, line: str) -> list[str]:
    fields = line.split("\t")
    if len(fields) != 9:
        fields = line.split()
    if len(fields) != 9:
        raise MapFormatError(
            f"{path}: line {line_number}: expected 9 tab-separated fields "
            "(bucket map width height start_x start_y goal_x goal_y optimal), "
            f"got {len(fields)}"
        )
    return fields


def _printed_precision(text: str) -> float:
    """Half a unit of the last printed digit ("3.41421" -> 5e-6); 0 for an integer."""
    _, dot, decimals = text.strip().partition(".")
    return 0.5 * 10.0 ** -len(decimals) if dot and decimals else 0.0


def load_movingai_scen(path: str | Path, grid: OccupancyGrid | None = None) -> list[MapProblem]:
    """Read a MovingAI ``.scen`` file (version 1).

    With ``grid`` given, checks that each problem's map size matches it and that its
    cells are inside it. Raises MapFormatError naming the file and line.
    """
    path = Path(path)
    lines = _read_lines(path)
    if not lines or lines[0].split()[:1] != ["version"]:
        raise MapFormatError(f"{path}: line 1: expected 'version 1'")
    problems: list[MapProblem] = []
    for line_number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        fields = _scen_fields(path, line_number, line)
        try:
            bucket, width, height, sx, sy, gx, gy = (int(fields[i]) for i in (0, 2, 3, 4, 5, 6, 7))
            optimal = float(fields[8])
        except ValueError:
            raise MapFormatError(
                f"{path}: line {line_number}: fields 1 and 3-8 must be integers and field 9 a number"
            ) from None
        if grid is not None and (height, width) != grid.spec.shape:
            raise MapFormatError(
                f"{path}: line {line_number}: problem is for a {width} x {height} map, "
                f"the map is {grid.spec.cols} x {grid.spec.rows}"
            )
        if not (0 <= sx < width and 0 <= gx < width and 0 <= sy < height and 0 <= gy < height):
            raise MapFormatError(
                f"{path}: line {line_number}: start or goal outside the {width} x {height} map"
            )
        problems.append(
            MapProblem(
                index=len(problems),
                bucket=bucket,
                start_cell=(height - 1 - sy, sx),
                goal_cell=(height - 1 - gy, gx),
                optimal_length=optimal,
                optimal_precision=_printed_precision(fields[8]),
            )
        )
    return problems
