"""The crowd: never inside walls or furniture over long runs, through the doorway, the
same arrays for the same seed (in this process and another), other arrays for another
seed, reacting and non-reacting people, passing each other, bad ticks."""

from __future__ import annotations

import multiprocessing
from functools import cache

import numpy as np
import pytest

from robot_nav.config import error_key
from robot_nav.errors import ParameterError
from robot_nav.people.crowd import BUMP_DEPTH_M, Crowd, Discs
from robot_nav.people.routes import PeopleSpace, disc_clearance_m, people_space
from robot_nav.people.settings import CrowdParams
from tests.people.buildings import corridor, two_rooms

TICK_S = 0.05
ROBOT_XY = (1.0, 1.0)
ROBOT_RADIUS_M = 0.2


@cache
def rooms_space(radius_m: float = 0.25) -> PeopleSpace:
    return people_space(two_rooms(), radius_m)


def run(
    crowd: Crowd, ticks: int, robot_xy=ROBOT_XY, robot_velocity=(0.0, 0.0)
) -> tuple[np.ndarray, np.ndarray]:
    """(ticks, N, 2) positions and velocities after each tick."""
    positions, velocities = [], []
    for _ in range(ticks):
        p, v = crowd.step(TICK_S, robot_xy, robot_velocity)
        positions.append(p)
        velocities.append(v)
    return np.array(positions), np.array(velocities)


def cells_walkable(space: PeopleSpace, points: np.ndarray) -> np.ndarray:
    spec = space.spec
    cols = np.floor((points[:, 0] - spec.origin_x_m) / spec.resolution_m).astype(int)
    rows = np.floor((points[:, 1] - spec.origin_y_m) / spec.resolution_m).astype(int)
    return space.walkable[rows, cols]


@cache
def five_minutes(seed: int, reacts: bool) -> tuple[np.ndarray, np.ndarray]:
    crowd = Crowd(
        CrowdParams(count=6, seed=seed, reacts_to_robot=reacts), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M
    )
    return run(crowd, 6000)


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@pytest.mark.parametrize("reacts", [True, False])
def test_people_never_enter_walls_or_furniture_in_five_minutes(reacts: bool) -> None:
    """5 min at 20 Hz, 6 people: every centre in a walkable cell after every tick, and
    every disc clear of every blocked cell (exact distances to the cells' squares)."""
    positions, _ = five_minutes(3, reacts)
    points = positions.reshape(-1, 2)
    space = rooms_space()
    assert cells_walkable(space, points).all()
    assert disc_clearance_m(space.occupancy, points).min() >= space.radius_m


def test_a_dense_crowd_never_enters_walls_either() -> None:
    """20 people in the two rooms for 2 minutes: pushed against each other and the walls
    at the doorway, still never a centre off the walkable cells or a disc on a wall."""
    crowd = Crowd(
        CrowdParams(count=20, seed=8, min_start_distance_m=0.5), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M
    )
    positions, _ = run(crowd, 2400)
    points = positions.reshape(-1, 2)
    assert cells_walkable(rooms_space(), points).all()
    assert disc_clearance_m(rooms_space().occupancy, points[::3]).min() >= 0.25


def test_people_walk_through_the_doorway_and_keep_walking() -> None:
    positions, velocities = five_minutes(3, True)
    x = positions[..., 0]
    # everyone visits both rooms, and crossing happens only in the doorway
    assert ((x < 3.7).any(axis=0) & (x > 4.3).any(axis=0)).all()
    crossing = np.diff(np.sign(x - 4.0), axis=0) != 0
    crossing_y = positions[1:, :, 1][crossing]
    assert len(crossing_y) >= 6
    assert ((crossing_y > 1.5) & (crossing_y < 2.4)).all()
    speeds = np.hypot(velocities[..., 0], velocities[..., 1])
    assert speeds.max() <= 1.3 * 1.4 + 1e-9
    assert speeds.mean() > 0.3


def test_start_positions_keep_clear_of_the_robot_furniture_and_each_other() -> None:
    for seed in range(10):
        params = CrowdParams(count=8, seed=seed, min_start_distance_m=2.0)
        crowd = Crowd(params, rooms_space(), ROBOT_XY, ROBOT_RADIUS_M)
        starts = crowd.positions_m
        assert (np.hypot(starts[:, 0] - ROBOT_XY[0], starts[:, 1] - ROBOT_XY[1]) >= 2.0).all()
        assert disc_clearance_m(rooms_space().occupancy, starts).min() >= 0.25
        gaps = np.hypot(*(starts[:, None, :] - starts[None, :, :]).transpose(2, 0, 1))
        assert gaps[~np.eye(8, dtype=bool)].min() >= 0.5 + 0.1
        assert crowd.velocities_mps.tolist() == [[0.0, 0.0]] * 8


def test_same_seed_same_arrays_other_seed_other_arrays() -> None:
    def arrays(seed: int) -> tuple[np.ndarray, ...]:
        crowd = Crowd(CrowdParams(count=6, seed=seed), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M)
        positions, velocities = run(crowd, 400, robot_velocity=(0.1, 0.0))
        return positions, velocities, crowd.goals_m

    first, again, other = arrays(11), arrays(11), arrays(12)
    for a, b in zip(first, again, strict=True):
        assert np.array_equal(a, b)
    assert not np.array_equal(first[0], other[0])


def test_a_seed_sequence_seeds_the_crowd_whatever_params_seed() -> None:
    task_seed = np.random.SeedSequence(5, spawn_key=(3,))
    one = Crowd(CrowdParams(count=4, seed=0), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M, seed=task_seed)
    two = Crowd(CrowdParams(count=4, seed=9), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M, seed=task_seed)
    assert np.array_equal(one.positions_m, two.positions_m)
    assert np.array_equal(run(one, 50)[0], run(two, 50)[0])


def _crowd_in_a_worker(seed: int) -> np.ndarray:
    crowd = Crowd(CrowdParams(count=6, seed=seed), people_space(two_rooms(), 0.25), ROBOT_XY, ROBOT_RADIUS_M)
    return run(crowd, 300)[0]


def test_a_crowd_is_the_same_in_another_process() -> None:
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        there = pool.apply(_crowd_in_a_worker, (21,))
    assert np.array_equal(there, _crowd_in_a_worker(21))


def test_reacting_people_keep_off_the_robot_and_others_walk_into_it() -> None:
    """A robot standing in the doorway, the only way between the rooms: reacting people
    never overlap its disc; non-reacting ones walk into it, bump (their legs a few
    centimetres into its disc: a contact) and go no further."""
    door = (4.0, 1.95)

    def closest_gap(reacts: bool) -> float:
        crowd = Crowd(
            CrowdParams(count=6, seed=4, reacts_to_robot=reacts), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M
        )
        positions, _ = run(crowd, 2400, robot_xy=door)
        centre_m = np.hypot(positions[..., 0] - door[0], positions[..., 1] - door[1])
        return float(centre_m.min() - 0.25 - ROBOT_RADIUS_M)

    assert closest_gap(True) >= -1e-9
    assert -BUMP_DEPTH_M - 1e-9 <= closest_gap(False) < -0.5 * BUMP_DEPTH_M


def test_two_people_head_on_in_a_corridor_pass_each_other() -> None:
    space = people_space(corridor(10.0, 2.0), 0.25)
    params = CrowdParams(count=2, seed=1, speed_mps=(1.2, 1.2), min_start_distance_m=0.0)
    crowd = Crowd(params, space, (5.0, -5.0), ROBOT_RADIUS_M)
    crowd.place(0, (1.0, 1.0), (9.0, 1.0))
    crowd.place(1, (9.0, 1.0), (1.0, 1.0))
    positions, _ = run(crowd, 120, robot_xy=(50.0, 50.0))
    gap_m = np.hypot(*(positions[:, 0] - positions[:, 1]).T) - 0.5
    assert gap_m.min() > 0.05  # they step aside in time (to their right)
    assert positions[-1, 0, 0] > positions[-1, 1, 0] + 2.0  # and have passed


def test_people_steer_around_moving_discs_and_never_overlap_them() -> None:
    space = people_space(corridor(10.0, 2.0), 0.25)
    params = CrowdParams(
        count=1, seed=1, speed_mps=(1.0, 1.0), min_start_distance_m=0.0, reacts_to_robot=False
    )
    crowd = Crowd(params, space, (5.0, -5.0), ROBOT_RADIUS_M)
    crowd.place(0, (1.0, 1.0), (9.0, 1.0))
    gaps = []
    for tick in range(240):  # a cart standing in the middle of the corridor, then rolling away
        cart_x = 5.0 if tick < 120 else 5.0 + 0.5 * (tick - 120) * TICK_S
        cart = Discs(np.array([[cart_x, 1.0]]), np.array([[0.0, 0.0]]), np.array([0.45]))
        position, _ = crowd.step(TICK_S, (50.0, 50.0), (0.0, 0.0), cart)
        gaps.append(np.hypot(position[0, 0] - cart_x, position[0, 1] - 1.0) - 0.7)
    assert min(gaps) >= -1e-9
    assert crowd.positions_m[0, 0] > 5.5


def test_bad_ticks_and_mismatched_spaces_are_refused() -> None:
    crowd = Crowd(CrowdParams(count=2, seed=1), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M)
    for tick in (0.0, -0.05, float("nan")):
        with pytest.raises(ParameterError, match="crowd tick"):
            crowd.step(tick, ROBOT_XY, (0.0, 0.0))
    with pytest.raises(ParameterError, match="too long"):
        crowd.step(0.5, ROBOT_XY, (0.0, 0.0))
    with pytest.raises(ParameterError, match="radius"):
        Crowd(CrowdParams(count=2, radius_m=0.3), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M)
    with pytest.raises(ParameterError, match=r"^CrowdParams\.count: could not place 200") as info:
        Crowd(CrowdParams(count=200), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M)
    assert error_key(info.value) == "people.crowd.count"
    with pytest.raises(ParameterError, match="not walkable"):
        crowd.place(0, (4.0, 0.5), (1.0, 1.0))


def test_an_empty_crowd_steps() -> None:
    crowd = Crowd(CrowdParams(count=0), rooms_space(), ROBOT_XY, ROBOT_RADIUS_M)
    positions, velocities = crowd.step(TICK_S, ROBOT_XY, (0.0, 0.0))
    assert positions.shape == (0, 2) and velocities.shape == (0, 2)
