"""The environment's optional spaces (normalised actions, one dtype, the path, the pose from
the start), what it refuses (NaN actions, no scenario), its goal distances, and copies."""

from __future__ import annotations

import copy
import itertools
import math
import pickle
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import robot_nav.gym  # noqa: F401  (registers the environment)
from robot_nav.errors import EpisodeNotRunning, ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.gym import ENV_ID
from robot_nav.gym.path import PathWaypoints
from robot_nav.gym.spaces import to_frame


def _drive(env, steps: int, action=None) -> tuple[dict, dict]:
    observation, info = None, {}
    for _ in range(steps):
        chosen = info.get("expert_command", np.zeros(2)) if action is None else action
        observation, _, _, _, info = env.step(chosen)
    return observation, info


def test_the_normalized_action_space_passes_every_check_and_maps_onto_the_wheels(room_sweep: Path) -> None:
    normalized = gymnasium.make(ENV_ID, scenario=room_sweep, action_space="normalized")
    assert np.array_equal(normalized.action_space.low, [-1, -1])
    assert np.array_equal(normalized.action_space.high, [1, 1])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(normalized.unwrapped, skip_render_check=True)
    metric = gymnasium.make(ENV_ID, scenario=room_sweep)
    poses = []
    for env, action in (
        (normalized, np.array([0.5, -0.25])),
        (metric, 0.5 * metric.action_space.high * [1, -0.5]),
    ):
        env.reset(options={"task": 1})
        observation, _ = _drive(env, 10, action)
        poses.append(observation["pose"])
    assert np.allclose(poses[0], poses[1], atol=1e-9, rtol=0)
    _, info = normalized.reset(options={"task": 1})
    expert = info["expert_command"]
    assert np.all(np.abs(expert) <= 1.0) and np.abs(expert).max() > 0


def test_one_float_dtype_for_the_whole_observation(room_sweep: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=room_sweep, dtype="float32")
    observation, _ = env.reset(seed=1)
    observation, _ = _drive(env, 3)
    assert {space.dtype for space in env.observation_space.values()} == {np.dtype(np.float32)}
    assert {value.dtype for value in observation.values()} == {np.dtype(np.float32)}
    assert env.observation_space.contains(observation)
    with pytest.raises(ParameterError, match="dtype 'float16' is not offered"):
        gymnasium.make(ENV_ID, scenario=room_sweep, dtype="float16")


def test_the_path_observation_is_the_next_waypoints_in_the_robots_frame(room_sweep: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=room_sweep, path_waypoints=4, path_spacing_m=0.3)
    env.reset(options={"task": 0})
    observation, _ = _drive(env, 5)
    assert observation["path"].shape == (4, 2) and env.observation_space.contains(observation)
    state = env.unwrapped.episode.observation().pose
    yaw = state.yaw_rad
    back = observation["path"] @ np.array([[math.cos(yaw), math.sin(yaw)], [-math.sin(yaw), math.cos(yaw)]])
    back += (state.x_m, state.y_m)  # the waypoints on the map again
    path = env.unwrapped.episode.state.path_m
    dense = np.concatenate([np.linspace(a, b, 200) for a, b in itertools.pairwise(path)])
    gaps = np.min(np.hypot(*(back[:, None, :] - dense[None, :, :]).transpose(2, 0, 1)), axis=1)
    assert gaps.max() < 0.02  # on the path
    steps = np.hypot(*np.diff(back, axis=0).T)
    assert np.all(steps <= 0.3 + 1e-9) and steps.max() > 0.25


def test_waypoints_on_hand_numbers() -> None:
    waypoints = PathWaypoints(4, 1.0)
    path = np.array([[0.0, 0.0], [3.0, 0.0]])
    ahead = waypoints.ahead(path, (0.5, 0.2), (3.0, 0.0))
    assert np.allclose(ahead, [[1.5, 0.0], [2.5, 0.0], [3.0, 0.0], [3.0, 0.0]])
    assert np.allclose(waypoints.ahead(np.zeros((0, 2)), (0.0, 0.0), (2.0, 1.0)), [[2.0, 1.0]] * 4)
    facing_up = Pose2D(1.0, 1.0, math.pi / 2)
    assert np.allclose(to_frame(np.array([[1.0, 3.0], [0.0, 1.0]]), facing_up), [[2.0, 0.0], [0.0, 1.0]])


def test_the_pose_from_the_start(room_sweep: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=room_sweep, pose="start")
    observation, _ = env.reset(options={"task": 2})
    assert np.allclose(observation["pose"], 0.0, atol=1e-6)
    observation, _ = _drive(env, 20, np.array([0.5, 0.0]))
    assert observation["pose"][0] > 0.2 and abs(observation["pose"][1]) < 0.05


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_nan_or_infinite_action_raises(room_sweep: Path, bad: float) -> None:
    env = gymnasium.make(ENV_ID, scenario=room_sweep)
    env.reset(seed=0)
    with pytest.raises(ParameterError, match="an action must be finite"):
        env.step(np.array([bad, 0.0]))


def test_make_without_a_scenario_names_it_and_the_bundled_sweeps() -> None:
    with pytest.raises(ParameterError, match="needs scenario=") as caught:
        gymnasium.make(ENV_ID)
    assert "scenarios/sweeps/office_random.yaml" in str(caught.value)
    assert "scenarios/generated/apartment_suite.yaml" in str(caught.value)


def test_the_goal_distances_are_named_for_what_they_measure(room_sweep: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=room_sweep)
    observation, info = env.reset(options={"task": 0})
    observation, info = _drive(env, 3)
    assert info["straight_distance_to_goal_m"] == pytest.approx(observation["goal"][0])
    assert info["path_distance_to_goal_m"] == info["distance_to_goal_m"]
    assert info["path_distance_to_goal_m"] >= info["straight_distance_to_goal_m"] - 0.1


@pytest.mark.parametrize("copier", [copy.deepcopy, lambda env: pickle.loads(pickle.dumps(env))])
def test_a_copy_must_be_reset_and_then_runs_as_the_original(room_sweep: Path, copier) -> None:
    env = gymnasium.make(ENV_ID, scenario=room_sweep)
    env.reset(seed=4)
    _drive(env, 3)
    twin = copier(env)
    with pytest.raises(EpisodeNotRunning, match="reset"):
        twin.step(np.zeros(2))
    runs = []
    for each in (env, twin):
        start, info = each.reset()  # the generator's state was copied: the same next task
        observation, info = _drive(each, 20)
        runs.append((info["task"], start["pose"], observation["pose"], info["time_s"]))
    assert runs[0][0] == runs[1][0]
    assert all(np.array_equal(a, b) for a, b in zip(runs[0][1:3], runs[1][1:3], strict=True))
    assert not np.array_equal(runs[1][1], runs[1][2])  # the copy moves


def test_gymnasium_checks_pass_with_every_option(room_sweep: Path) -> None:
    env = gymnasium.make(
        ENV_ID,
        scenario=room_sweep,
        action_space="normalized",
        dtype="float32",
        pose="start",
        path_waypoints=3,
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=True)
    observation, _ = env.reset(seed=2)
    assert set(observation) == {"scan", "goal", "velocity", "pose", "path"}
    for _ in range(5):
        observation, *_ = env.step(env.action_space.sample())
        assert env.observation_space.contains(observation)
    env.close()
