"""BARN as BARN defines it: the bundled 300 worlds (a U of walls open at the goal side),
BARN's start, goal and rules, the shortest path of a hand-made world through the lattice,
and the score at the edges of its clip."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot_nav.benchmarks.barn import (
    LATTICE_M,
    LATTICE_SHAPE,
    WORLD_COUNT,
    BarnRules,
    BarnWorld,
    lattice_path_m,
    lattice_points_m,
    load_worlds,
    save_worlds,
    widest_disc_m,
)
from robot_nav.errors import MapFormatError, ParameterError
from robot_nav.geometry import Pose2D


def u_of_walls() -> np.ndarray:
    """BARN's lattice with its U of walls only: columns 0 and 29 and row 0."""
    occupied = np.zeros(LATTICE_SHAPE, dtype=bool)
    occupied[:, 0] = occupied[:, -1] = occupied[0, :] = True
    return occupied


def wall_with_a_gap() -> BarnWorld:
    """A hand-made world: the U and a wall across row 40 but for column 20."""
    occupied = u_of_walls()
    occupied[40, :] = True
    occupied[40, 20] = False
    return BarnWorld(1000, occupied)


def test_barns_rules() -> None:
    rules = BarnRules()
    assert rules.start == Pose2D(-2.25, 3.0, 1.57)
    assert rules.goal_xy_m == (-2.25, 13.0)
    assert (rules.goal_tolerance_m, rules.time_limit_s) == (1.0, 100.0)
    assert (rules.reference_speed_mps, rules.min_factor, rules.max_factor) == (2.0, 2.0, 8.0)
    with pytest.raises(ParameterError, match="reference_speed_mps must be positive"):
        BarnRules(reference_speed_mps=0.0)
    with pytest.raises(ParameterError, match="min_factor <= max_factor"):
        BarnRules(min_factor=9.0)


def test_the_bundled_worlds_are_barns_300_each_a_u_open_at_the_goal_side() -> None:
    worlds = load_worlds()
    assert [w.index for w in worlds] == list(range(WORLD_COUNT))
    rules = BarnRules()
    for world in worlds:
        occupied = world.occupied
        assert occupied.shape == LATTICE_SHAPE
        assert occupied[:, 0].all() and occupied[:, -1].all() and occupied[0, :].all()  # the U
        assert not occupied[1:34, 1:-1].any()  # the start area is clear
        assert occupied[34:, 1:-1].any()  # the obstacle field
        centres = world.cylinder_centres_m()
        assert len(centres) == occupied.sum()
        assert centres[:, 1].max() < rules.goal_xy_m[1] - rules.goal_tolerance_m  # goal beyond the U
        assert world.path_cells is not None and len(world.path_cells) > 10
    # world 0 as BARN's world_0.world has it: 209 cylinders, the corners of the U
    centres = worlds[0].cylinder_centres_m()
    assert len(centres) == 209
    assert {(-4.425, 0.075), (-0.075, 0.075), (-4.425, 9.525), (-0.075, 9.525)} <= {
        (round(x, 3), round(y, 3)) for x, y in centres.tolist()
    }


def test_the_optimal_path_is_barns_from_start_through_its_path_to_the_goal() -> None:
    world = load_worlds()[0]
    points = world.path_points_m()
    assert points[0].tolist() == [-2.25, 3.0] and points[-1].tolist() == [-2.25, 13.0]
    # BARN's path point (px, py) lies at (0.15 px - 4.575, 0.15 py + 5.075)
    px, py = world.path_cells[0]
    assert points[1] == pytest.approx([0.15 * px - 4.575, 0.15 * py + 5.075])
    length_m = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
    assert world.optimal_path_m() == pytest.approx(length_m)
    assert world.optimal_path_m() == pytest.approx(13.592, abs=1e-3)
    # no path through the free lattice points is longer than BARN's (it keeps clear of them)
    assert 10.0 < lattice_path_m(world) <= world.optimal_path_m()


def test_a_hand_made_worlds_shortest_path_runs_through_its_gap() -> None:
    rules = BarnRules()
    # start and goal snap to lattice points (column 14, rows 20 and 86): legs to them
    legs_m = math.hypot(0.075, 0.075) + math.hypot(0.075, 0.025)
    straight = BarnWorld(1001, u_of_walls())
    assert lattice_path_m(straight, rules) == pytest.approx(66 * LATTICE_M + legs_m)
    assert straight.optimal_path_m(rules) == pytest.approx(66 * LATTICE_M + legs_m)  # no path of BARN's
    # through the gap at (row 40, column 20): 20 rows and 6 columns up, 46 and 6 on
    octile_m = (14 + 6 * math.sqrt(2) + 40 + 6 * math.sqrt(2)) * LATTICE_M
    assert lattice_path_m(wall_with_a_gap(), rules) == pytest.approx(octile_m + legs_m)
    closed = wall_with_a_gap().occupied.copy()
    closed[40, 20] = True
    with pytest.raises(ParameterError, match="no path through the lattice"):
        lattice_path_m(BarnWorld(1002, closed), rules)
    with pytest.raises(ParameterError, match="lies on a cylinder"):
        on_wall = lattice_points_m(np.array([0]), np.array([14]))[0]
        lattice_path_m(straight, BarnRules(start=Pose2D(float(on_wall[0]), float(on_wall[1]), 1.57)))


def test_the_score_at_the_edges_of_its_clip() -> None:
    rules = BarnRules()
    path_m = wall_with_a_gap().optimal_path_m(rules)
    optimal_s = path_m / 2.0  # over BARN's 2 m/s, whatever the robot's speed
    assert rules.optimal_time_s(path_m) == pytest.approx(optimal_s)
    assert rules.score(True, path_m, 2.0 * optimal_s) == pytest.approx(0.5)
    assert rules.score(True, path_m, 1.2 * optimal_s) == pytest.approx(0.5)  # faster: clipped up
    assert rules.score(True, path_m, 4.0 * optimal_s) == pytest.approx(0.25)
    assert rules.score(True, path_m, 8.0 * optimal_s) == pytest.approx(0.125)
    assert rules.score(True, path_m, 30.0 * optimal_s) == pytest.approx(0.125)  # slower: clipped down
    assert rules.score(False, path_m, 2.0 * optimal_s) == 0.0
    assert rules.score(False, path_m, None) == 0.0
    before_2024 = BarnRules(min_factor=4.0)  # BARN's lower clip before February 2024
    assert before_2024.score(True, path_m, 2.0 * optimal_s) == pytest.approx(0.25)
    assert BarnRules(reference_speed_mps=1.0).score(True, path_m, 4.0 * optimal_s) == pytest.approx(0.5)


def test_worlds_saved_and_loaded_are_the_same(tmp_path) -> None:
    worlds = [wall_with_a_gap(), load_worlds()[7]]
    back = load_worlds(save_worlds(tmp_path / "two.npz", worlds))
    assert [w.index for w in back] == [1000, 7]
    assert back[0].path_cells is None and (back[1].path_cells == worlds[1].path_cells).all()
    assert all((a.occupied == b.occupied).all() for a, b in zip(worlds, back, strict=True))
    with pytest.raises(MapFormatError, match="not a file of BARN worlds"):
        load_worlds(tmp_path / "missing.npz")


def test_the_widest_disc_through_a_gap_is_half_the_gap() -> None:
    # the gap at column 20: cylinders 0.3 m apart, 0.15 m of free space between them
    assert widest_disc_m(wall_with_a_gap()) == pytest.approx(0.075, abs=0.02)
    wider = wall_with_a_gap().occupied.copy()
    wider[40, 21] = False  # 0.3 m between the surfaces
    assert widest_disc_m(BarnWorld(1003, wider)) == pytest.approx(0.15, abs=0.02)
    closed = wall_with_a_gap().occupied.copy()
    closed[40, 20] = True
    assert widest_disc_m(BarnWorld(1002, closed)) == pytest.approx(0.0, abs=1e-6)
    with pytest.raises(ParameterError, match="resolution must be positive"):
        widest_disc_m(wall_with_a_gap(), resolution_m=0.0)
