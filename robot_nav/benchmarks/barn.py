"""BARN, the Benchmark for Autonomous Robot Navigation (D. Perille, A. Truong, X. Xiao and
P. Stone, "Benchmarking Metric Ground Navigation", IEEE SSRR 2020), as the ICRA BARN
Challenge runs it (https://github.com/Daffan/the-barn-challenge, MIT licence): its 300
worlds, its rules and its score.

A BARN world is a lattice of static cylinders, 0.075 m in radius and 0.15 m apart: 64
rows by 30 columns, the point of row ``r`` and column ``c`` at x = -4.425 + 0.15 c, y =
0.075 + 0.15 r (:data:`LATTICE_ORIGIN_M`). Columns 0 and 29 and row 0 are walls in every
world (a U open at the goal side, +y); rows 34-63 hold the world's own obstacle field.

The rules (:class:`BarnRules`, BARN's ``run.py``): the robot starts at (-2.25, 3) facing
yaw 1.57 rad, the goal is 10 m ahead, (-2.25, 13); a run succeeds when the robot is within
1 m of the goal in 100 s without a collision. The score of a run:
success x optimal time / clip(actual time, 2 x optimal time, 8 x optimal time), the
optimal time being the length of the world's shortest path over 2 m/s. The path is
BARN's own (its ``path_files/path_N.npy``, with the start put before and the goal after
it, as ``run.py`` measures it), or, for a world without one (a hand-made world), the
shortest 8-connected path through the lattice's free points (:func:`lattice_path_m`).
Before February 2024 the lower clip was 4 x optimal time (``BarnRules(min_factor=4.0)``).

The worlds are bundled in a compact form (:func:`load_worlds`, ``assets/barn/``: the
occupied lattice points and BARN's path of each world, with BARN's licence beside them).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from robot_nav.errors import MapFormatError, ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.metrics.barn_score import BarnScoreParams, barn_score
from robot_nav.planning.distance_field import distance_field

LATTICE_M = 0.15
"""Distance between neighbouring lattice points (metres)."""
CYLINDER_RADIUS_M = 0.075
"""Radius of BARN's cylinders (metres): neighbouring cylinders touch."""
CYLINDER_HEIGHT_M = 0.5
"""Height of BARN's cylinders above the floor (1 m long, centred on the ground)."""
LATTICE_ORIGIN_M = (-4.425, 0.075)
"""(x, y) of lattice point (row 0, column 0)."""
LATTICE_SHAPE = (64, 30)
"""Rows and columns of a BARN world's lattice."""
WORLD_COUNT = 300
"""BARN's static worlds, numbered 0-299."""
BARN_PATH_ORIGIN_M = (-4.575, 5.075)
"""Where BARN's path coordinates (x, y) = (0, 0) lie in the world (``run.py``'s
``path_coord_to_gazebo_coord``: x = 0.15 px - 4.575, y = 0.15 py + 5.075)."""


@dataclass(frozen=True)
class BarnRules:
    """BARN's task and score: ``start``, the goal ``goal_offset_m`` from the start, success
    within ``goal_tolerance_m`` of it in ``time_limit_s`` without a collision; the score's
    optimal time over ``reference_speed_mps`` and the actual time clipped to
    [``min_factor``, ``max_factor``] x the optimal time. Raises ParameterError for a speed,
    tolerance or limit that is not positive, or factors out of order."""

    start: Pose2D = field(default_factory=lambda: Pose2D(-2.25, 3.0, 1.57))
    goal_offset_m: tuple[float, float] = (0.0, 10.0)
    goal_tolerance_m: float = 1.0
    time_limit_s: float = 100.0
    reference_speed_mps: float = 2.0
    min_factor: float = 2.0
    max_factor: float = 8.0

    def __post_init__(self) -> None:
        for name in ("goal_tolerance_m", "time_limit_s", "reference_speed_mps"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ParameterError(f"BARN rules: {name} must be positive, got {value!r}")
        BarnScoreParams(self.min_factor, self.max_factor, self.reference_speed_mps)

    @property
    def goal_xy_m(self) -> tuple[float, float]:
        """The goal in world coordinates."""
        return (self.start.x_m + self.goal_offset_m[0], self.start.y_m + self.goal_offset_m[1])

    def optimal_time_s(self, path_m: float) -> float:
        """The optimal time of a world whose shortest path is ``path_m`` metres long."""
        return path_m / self.reference_speed_mps

    @property
    def score_params(self) -> BarnScoreParams:
        """The score's parameters (:class:`~robot_nav.metrics.barn_score.BarnScoreParams`)."""
        return BarnScoreParams(self.min_factor, self.max_factor, self.reference_speed_mps)

    def with_score(self, params: BarnScoreParams | None) -> BarnRules:
        """These rules scored with ``params`` (None: as they are)."""
        if params is None:
            return self
        return dataclasses.replace(
            self,
            reference_speed_mps=params.reference_speed_mps,
            min_factor=params.min_factor,
            max_factor=params.max_factor,
        )

    def score(self, success: bool, path_m: float, actual_time_s: float | None) -> float:
        """BARN's score of one run: success x optimal / clip(actual, min x optimal, max x
        optimal). A failed run scores 0. Raises ParameterError for a success without a
        time or a path of no length."""
        return barn_score(success, path_m, self.reference_speed_mps, actual_time_s, self.score_params)


@dataclass(frozen=True, eq=False)
class BarnWorld:
    """One world: its BARN number, ``occupied`` (bool, rows x columns of the lattice, row
    0 at the bottom) and BARN's shortest path in its path coordinates ((M, 2) of (px, py),
    None for a world without one)."""

    index: int
    occupied: np.ndarray
    path_cells: np.ndarray | None = None

    def cylinder_centres_m(self) -> np.ndarray:
        """(N, 2) world (x, y) of the cylinders, row by row."""
        rows, cols = np.nonzero(self.occupied)
        return lattice_points_m(rows, cols)

    def path_points_m(self, rules: BarnRules | None = None) -> np.ndarray | None:
        """BARN's path as ``run.py`` measures it: the start, the path's points in world
        coordinates, the goal (None without a path)."""
        if self.path_cells is None:
            return None
        rules = rules or BarnRules()
        cells = np.asarray(self.path_cells, dtype=np.float64)
        points = cells * LATTICE_M + np.array(BARN_PATH_ORIGIN_M)
        start = [[rules.start.x_m, rules.start.y_m]]
        return np.concatenate([start, points, [rules.goal_xy_m]])

    def optimal_path_m(self, rules: BarnRules | None = None) -> float:
        """The shortest path's length the score uses: BARN's path, or the lattice's
        (:func:`lattice_path_m`) for a world without one. Raises ParameterError when no
        path through the lattice joins start and goal."""
        points = self.path_points_m(rules)
        if points is None:
            return lattice_path_m(self, rules)
        return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def lattice_points_m(rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """(N, 2) world (x, y) of lattice points (rows and columns may lie off the lattice)."""
    x = LATTICE_ORIGIN_M[0] + LATTICE_M * np.asarray(cols, dtype=np.float64)
    y = LATTICE_ORIGIN_M[1] + LATTICE_M * np.asarray(rows, dtype=np.float64)
    return np.column_stack([x, y])


def lattice_path_m(world: BarnWorld, rules: BarnRules | None = None) -> float:
    """The length of the shortest path from start to goal through the lattice's free
    points: the straight line from the start to its nearest lattice point, the shortest
    8-connected path between free points (the lattice grown to hold start and goal, with
    one free point all round), and the straight line from the nearest point of the goal.
    Raises ParameterError when start or goal lies on a cylinder or no path joins them."""
    rules = rules or BarnRules()
    ends = np.array([[rules.start.x_m, rules.start.y_m], rules.goal_xy_m])
    cells = np.rint((ends - np.array(LATTICE_ORIGIN_M)) / LATTICE_M).astype(np.int64)[:, ::-1]
    low = np.minimum(cells.min(axis=0), 0) - 1
    high = np.maximum(cells.max(axis=0), np.array(world.occupied.shape) - 1) + 1
    passable = np.ones(tuple(high - low + 1), dtype=bool)
    rows, cols = np.nonzero(world.occupied)
    passable[rows - low[0], cols - low[1]] = False
    start, goal = (tuple(int(v) for v in cell - low) for cell in cells)
    if not (passable[start] and passable[goal]):
        raise ParameterError(f"BARN world {world.index}: the start or the goal lies on a cylinder")
    through_m = float(distance_field(passable, goal, LATTICE_M)[start])
    if not math.isfinite(through_m):
        raise ParameterError(f"BARN world {world.index}: no path through the lattice joins start and goal")
    snapped = lattice_points_m(cells[:, 0], cells[:, 1])
    return through_m + float(np.linalg.norm(ends - snapped, axis=1).sum())


WIDEST_DISC_STEPS = 24
"""Bisection steps of :func:`widest_disc_m` (far below a cell)."""


def widest_disc_m(world: BarnWorld, rules: BarnRules | None = None, resolution_m: float = 0.025) -> float:
    """The radius of the widest disc that gets from the start to the goal between the
    cylinders (their exact surfaces, the disc's centre on a grid of ``resolution_m`` over
    the lattice, start and goal plus 1 m all round; at most 1 m): a planner that grows
    obstacles by more than this finds no path. Raises ParameterError for a resolution
    that is not positive."""
    if not resolution_m > 0.0:
        raise ParameterError(f"resolution must be positive, got {resolution_m}")
    rules = rules or BarnRules()
    centres = world.cylinder_centres_m()
    if len(centres) == 0:
        return 1.0
    ends = np.array([[rules.start.x_m, rules.start.y_m], rules.goal_xy_m])
    low = np.minimum(centres.min(axis=0), ends.min(axis=0)) - 1.0
    high = np.maximum(centres.max(axis=0), ends.max(axis=0)) + 1.0
    xs = np.arange(low[0], high[0], resolution_m)
    ys = np.arange(low[1], high[1], resolution_m)
    grid_x, grid_y = np.meshgrid(xs, ys)
    distance_m, _ = cKDTree(centres).query(np.column_stack([grid_x.ravel(), grid_y.ravel()]))
    clearance_m = (distance_m - CYLINDER_RADIUS_M).reshape(grid_x.shape)
    start, goal = (tuple(np.rint((end - low) / resolution_m).astype(int)[::-1]) for end in ends)
    lowest, highest = 0.0, 1.0
    for _ in range(WIDEST_DISC_STEPS):
        radius_m = (lowest + highest) / 2.0
        labels, _ = ndimage.label(clearance_m >= radius_m)
        if labels[start] and labels[start] == labels[goal]:
            lowest = radius_m
        else:
            highest = radius_m
    return lowest


def save_worlds(path: str | Path, worlds: list[BarnWorld]) -> Path:
    """Write ``worlds`` in the compact form :func:`load_worlds` reads (a compressed .npz:
    the BARN numbers, each lattice's occupied points as bits, the paths end to end with
    their offsets). Raises ParameterError for an empty list or lattices of other shapes."""
    if not worlds:
        raise ParameterError("no BARN worlds to save")
    shape = worlds[0].occupied.shape
    if any(w.occupied.shape != shape for w in worlds):
        raise ParameterError("BARN worlds to save in one file need lattices of one shape")
    paths = [np.zeros((0, 2)) if w.path_cells is None else np.asarray(w.path_cells) for w in worlds]
    offsets = np.cumsum([0, *(len(p) for p in paths)])
    path = Path(path)
    np.savez_compressed(
        path,
        indices=np.array([w.index for w in worlds], dtype=np.int32),
        shape=np.array(shape, dtype=np.int32),
        occupied_bits=np.stack([np.packbits(w.occupied.ravel()) for w in worlds]),
        has_path=np.array([w.path_cells is not None for w in worlds]),
        path_cells=np.concatenate(paths).astype(np.int16),
        path_offsets=offsets.astype(np.int32),
    )
    return path


def bundled_worlds_path() -> Path:
    """The bundled file of BARN's 300 worlds (``assets/barn/barn_worlds.npz``)."""
    from robot_nav.assets import assets_root

    return assets_root() / "barn" / "barn_worlds.npz"


def load_worlds(path: str | Path | None = None) -> tuple[BarnWorld, ...]:
    """The worlds of a file :func:`save_worlds` wrote (None: the bundled 300). Raises
    MapFormatError for a missing or malformed file."""
    path = Path(path) if path is not None else bundled_worlds_path()
    try:
        with np.load(path) as data:
            indices, shape = data["indices"], tuple(int(v) for v in data["shape"])
            bits, has_path = data["occupied_bits"], data["has_path"]
            cells, offsets = data["path_cells"], data["path_offsets"]
    except (OSError, KeyError, ValueError) as exc:
        raise MapFormatError(f"{path}: not a file of BARN worlds ({exc})") from None
    size = shape[0] * shape[1]
    worlds = []
    for k, index in enumerate(indices.tolist()):
        occupied = np.unpackbits(bits[k], count=size).astype(bool).reshape(shape)
        path_cells = cells[offsets[k] : offsets[k + 1]].astype(np.int64) if has_path[k] else None
        worlds.append(BarnWorld(int(index), occupied, path_cells))
    return tuple(worlds)
