"""A robot that is not round: the 2D planners' paths checked for the footprint at the
path's heading (``control.footprint_check.path_collision``), shortcuts and arcs the
footprint cannot follow given back, a path it cannot follow repaired with
``hybrid_astar`` or refused, and what the planner returns the controller's footprint test
accepts. Hand-built grids, 5 cm cells."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from robot_nav.control.footprint_check import footprint_collides, path_collision
from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.costmap.inflation import Costmap
from robot_nav.errors import NoPathFound
from robot_nav.geometry import Pose2D
from robot_nav.grid import GridSpec, InflatedGrid, OccupancyGrid, inflate
from robot_nav.navigation.footprint_path import footprint_smoothed
from robot_nav.navigation.global_planner import GlobalPlanner
from robot_nav.planning.hybrid_astar import HybridAStarParams, HybridAStarPlanner
from robot_nav.planning.registry import PlannerConfig
from robot_nav.planning.smoothing import SmootherParams, smooth_corners
from robot_nav.robot.footprint import Footprint

CELL_M = 0.05
BOX = ((0.25, 0.15), (-0.25, 0.15), (-0.25, -0.15), (0.25, -0.15))
"""0.5 x 0.3 m: inscribed radius 0.15 m, circumscribed 0.29 m."""
FOOTPRINT = Footprint.polygon(BOX)


def _maps(occupied: np.ndarray) -> tuple[InflatedGrid, Costmap]:
    """The planning grid (inflated by the inscribed radius, no margin) and the costmap of
    a robot of :data:`FOOTPRINT`, as the run set-up makes them."""
    occupancy = OccupancyGrid.from_masks(GridSpec(*occupied.shape, CELL_M), occupied)
    grid = inflate(occupancy, FOOTPRINT.inscribed_radius_m)
    params = InflationParams(
        inscribed_radius_m=FOOTPRINT.inscribed_radius_m + CELL_M,
        inflation_radius_m=0.6,
        circumscribed_radius_m=FOOTPRINT.circumscribed_radius_m + CELL_M,
    )
    return grid, inflation_costmap(grid, params)


def _walled(gap_cols: range, rows: int = 60, cols: int = 60) -> np.ndarray:
    """A wall across rows 30-31 (y 1.50-1.60 m), open over ``gap_cols``."""
    occupied = np.zeros((rows, cols), dtype=bool)
    occupied[30:32, :] = True
    occupied[30:32, gap_cols.start : gap_cols.stop] = False
    return occupied


def _planner(config: PlannerConfig | None = None) -> GlobalPlanner:
    """The default 2D planner (or ``config``'s) for :data:`FOOTPRINT`, corners smoothed,
    repaired with ``hybrid_astar``."""
    repair = HybridAStarPlanner(HybridAStarParams(footprint=BOX))
    config = PlannerConfig() if config is None else config
    return GlobalPlanner(config, True, None, SmootherParams(), footprint=FOOTPRINT, repair=repair)


def _controller_accepts(costmap: Costmap, points_m: np.ndarray) -> bool:
    """Whether the controller's footprint test (``footprint_collides``) passes at every
    pose of the path at its heading, sampled every centimetre and, at each vertex, every
    degree of the turn in place to the next heading (finer than the planner's check)."""
    points = np.asarray(points_m)
    heading = None
    for a, b in itertools.pairwise(points):
        length = float(np.hypot(*(b - a)))
        if length < 1e-9:
            continue
        target = math.atan2(b[1] - a[1], b[0] - a[0])
        if heading is not None:
            turn = math.remainder(target - heading, 2 * math.pi)
            for t in np.linspace(0.0, 1.0, max(2, int(abs(math.degrees(turn))) + 1)):
                if footprint_collides(costmap, Pose2D(a[0], a[1], heading + t * turn), FOOTPRINT):
                    return False
        for t in np.linspace(0.0, 1.0, max(2, int(length / 0.01) + 1)):
            x, y = a + t * (b - a)
            if footprint_collides(costmap, Pose2D(x, y, target), FOOTPRINT):
                return False
        heading = target
    return True


def _corridor() -> np.ndarray:
    """A 0.40 m corridor along x (y 0.70-1.10 m), 2 m long."""
    occupied = np.zeros((40, 40), dtype=bool)
    occupied[[0, -1], :] = True
    occupied[:, [0, -1]] = True
    occupied[:14, :] = True
    occupied[22:, :] = True
    return occupied


def test_the_path_is_checked_at_its_heading() -> None:
    _, costmap = _maps(_corridor())
    along = np.array([[0.9, 0.9], [1.1, 0.9]])  # the 0.3 m width across the corridor: fits
    assert path_collision(costmap, along, FOOTPRINT) is None
    across = np.array([[1.0, 0.85], [1.0, 0.95]])  # the same place, the 0.5 m length across
    hit = path_collision(costmap, across, FOOTPRINT)
    assert hit is not None and hit.segment == 0
    assert hit.pose.yaw_rad == pytest.approx(math.pi / 2) and hit.pose.x_m == pytest.approx(1.0)


def test_a_turn_in_place_at_a_vertex_is_checked() -> None:
    _, costmap = _maps(_corridor())
    straight = np.array([[0.5, 0.9], [1.5, 0.9]])
    assert path_collision(costmap, straight, FOOTPRINT) is None
    # the 0.5 m long box cannot turn to +y in it
    kinked = np.array([[0.5, 0.9], [1.0, 0.9], [1.0, 0.95], [1.5, 0.95]])
    hit = path_collision(costmap, kinked, FOOTPRINT)
    assert hit is not None and hit.segment == 1
    assert 0.0 < hit.pose.yaw_rad <= math.pi / 2 + 1e-9  # turning in place at (1.0, 0.9)


def test_a_rectangle_is_planned_through_a_gap_narrower_than_its_circumscribed_circle() -> None:
    occupied = _walled(range(26, 34))  # 0.40 m: wider than 0.30 m, narrower than 0.58 m
    grid, costmap = _maps(occupied)
    path = _planner().plan(grid, costmap, (10, 30), (50, 30))
    assert path.route.plan.method == "improved_astar"
    assert path_collision(costmap, path.path_m, FOOTPRINT) is None
    assert _controller_accepts(costmap, path.path_m)


def test_a_gap_narrower_than_its_width_is_refused() -> None:
    grid, costmap = _maps(_walled(range(28, 33)))  # 0.25 m < 0.30 m
    with pytest.raises(NoPathFound):
        _planner().plan(grid, costmap, (10, 30), (50, 30))


def _bent_shaft() -> np.ndarray:
    """A 0.35 m tunnel through a 1 m thick wall, bending up by 90 degrees into a 0.35 m
    shaft: a 0.15 m disc turns in it, the 0.5 m box cannot. (30, 10) to (50, 32)."""
    occupied = np.zeros((60, 60), dtype=bool)
    occupied[[0, -1], :] = True
    occupied[:, [0, -1]] = True
    occupied[:, 20:40] = True  # a 1 m thick wall ...
    occupied[27:34, 20:40] = False  # ... with a 0.35 m tunnel through it
    occupied[27:34, 29:40] = True
    occupied[27:60, 29:36] = False  # bending up by 90 degrees into a 0.35 m shaft
    occupied[:, 36:40] = True
    occupied[59, :] = True
    return occupied


def test_a_path_the_footprint_cannot_follow_is_refused_with_where_it_collides() -> None:
    grid, costmap = _maps(_bent_shaft())
    start, goal = (30, 10), (50, 32)
    with pytest.raises(NoPathFound, match="footprint cannot follow"):
        _planner().plan(grid, costmap, start, goal)


def test_a_path_the_footprint_cannot_follow_is_repaired_by_hybrid_astar() -> None:
    occupied = np.zeros((60, 80), dtype=bool)
    occupied[[0, -1], :] = True
    occupied[:, [0, -1]] = True
    occupied[:, 30:50] = True  # a 1 m thick wall ...
    occupied[10:17, 30:50] = False  # ... with a 0.35 m tunnel bent twice (a disc's short cut)
    occupied[10:17, 39:50] = True
    occupied[10:30, 39:46] = False
    occupied[23:30, 39:50] = False
    occupied[45:55, 30:50] = False  # and a wide way round far above
    grid, costmap = _maps(occupied)
    start, goal = (26, 10), (26, 70)
    uncosted = PlannerConfig.of("improved_astar", cost_weight=0.0)  # the short way, however narrow
    short_cut = GlobalPlanner(uncosted, True, None, None).plan(grid, costmap, start, goal)
    assert path_collision(costmap, short_cut.path_m, FOOTPRINT) is not None
    path = _planner(uncosted).plan(grid, costmap, start, goal)
    assert path.route.plan.method == "hybrid_astar"
    assert path_collision(costmap, path.path_m, FOOTPRINT) is None
    assert _controller_accepts(costmap, path.path_m)


@pytest.mark.parametrize("seed", range(6))
def test_what_the_planner_returns_the_controller_accepts(seed: int) -> None:
    rng = np.random.default_rng(seed)
    occupied = np.zeros((60, 60), dtype=bool)
    occupied[[0, -1], :] = True
    occupied[:, [0, -1]] = True
    for _ in range(8):  # pillars of 0.15-0.35 m
        row, col = rng.integers(12, 48, size=2)
        half = int(rng.integers(1, 4))
        occupied[row - half : row + half + 1, col - half : col + half + 1] = True
    occupied[2:10, 2:10] = False
    occupied[50:58, 50:58] = False
    grid, costmap = _maps(occupied)
    path = _planner().plan(grid, costmap, (8, 8), (51, 51))  # every seed's pillars leave a way
    assert _controller_accepts(costmap, path.path_m)


def test_without_a_footprint_nothing_is_checked() -> None:
    grid, costmap = _maps(_bent_shaft())
    path = GlobalPlanner(PlannerConfig(), True, None, None).plan(grid, costmap, (30, 10), (50, 32))
    assert path_collision(costmap, path.path_m, FOOTPRINT) is not None  # a round robot's path


def test_smoothing_keeps_the_corner_whose_arc_the_footprint_cannot_follow() -> None:
    occupied = np.zeros((70, 70), dtype=bool)
    occupied[[0, -1], :] = True
    occupied[:, [0, -1]] = True
    occupied[29, 21] = True  # a 5 cm post inside the first corner's arc
    grid, costmap = _maps(occupied)
    corners = np.array([[0.5, 1.25], [1.25, 1.25], [1.25, 2.8], [2.8, 2.8]])
    params = SmootherParams(max_turn_radius_m=0.6)
    assert path_collision(costmap, corners, FOOTPRINT) is None
    assert path_collision(costmap, smooth_corners(grid, corners, params).points_m, FOOTPRINT) is not None
    smoothed = footprint_smoothed(grid, costmap, corners, params, FOOTPRINT)
    assert path_collision(costmap, smoothed, FOOTPRINT) is None
    assert np.array_equal(smoothed[:2], corners[:2])  # the first corner kept as planned
    assert len(smoothed) > len(corners)  # the second rounded
    assert not (np.abs(smoothed - corners[2]).sum(axis=1) < 1e-9).any()
    assert _controller_accepts(costmap, smoothed)


@pytest.mark.parametrize("seed", range(4))
def test_hybrid_astar_paths_stay_followable_after_post_processing(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    occupied = np.zeros((60, 60), dtype=bool)
    occupied[[0, -1], :] = True
    occupied[:, [0, -1]] = True
    for _ in range(10):
        row, col = rng.integers(12, 48, size=2)
        occupied[row - 1 : row + 2, col - 1 : col + 2] = True
    occupied[2:10, 2:10] = False
    occupied[50:58, 50:58] = False
    grid, costmap = _maps(occupied)
    hybrid = PlannerConfig.of("hybrid_astar", footprint=BOX)
    path = _planner(hybrid).plan(grid, costmap, (8, 8), (51, 51))  # every seed's posts leave a way
    assert path.route.plan.method == "hybrid_astar"
    assert _controller_accepts(costmap, path.path_m)
