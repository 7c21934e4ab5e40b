"""The Gymnasium environment: Gymnasium's own checks, the expert, seeds, clipping, errors."""

from __future__ import annotations

import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import robot_nav.gym  # noqa: F401  (registers the environment)
from robot_nav.errors import RobotNavError, ScenarioError
from robot_nav.gym import ENV_ID, FULL_ENV_ID
from robot_nav.gym.reward import ProgressReward, Transition
from robot_nav.outcomes import Outcome
from robot_nav.sim.world import build_world
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worlds import sample_tasks
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import write_room_sweep
from tests.timeouts import RUN_S

NOT_NORMALISED = "For Box action spaces, we recommend using a symmetric and normalized space"
"""Gymnasium's advice for learning code; the actions are in m/s and rad/s on purpose."""


def _make(path: Path, **kwargs):
    return gymnasium.make(ENV_ID, scenario=path, **kwargs)


def _expert_run(env) -> tuple[dict, list[np.ndarray]]:
    """Drive an environment with its expert to the end; the last info and the poses."""
    _, info = env.reset()
    poses = []
    while True:
        observation, _, terminated, truncated, info = env.step(info["expert_command"])
        poses.append(observation["pose"])
        if terminated or truncated:
            return info, poses


@pytest.fixture
def room_scenario(tmp_path: Path, room_sweep: Path) -> Path:
    path = tmp_path / "task.yaml"
    scene = room_sweep.parent / "room.xml"
    path.write_text(f"scene: {scene}\nstart: [-2.2, -1.3, 0.0]\ngoal: [2.2, 1.3]\nlimits: {{time: 30}}\n")
    return path


@pytest.mark.parametrize("which", ["room_scenario", "room_sweep"])
def test_gymnasium_checks_pass(which: str, request: pytest.FixtureRequest) -> None:
    env = _make(request.getfixturevalue(which))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.filterwarnings("ignore", message=f".*{NOT_NORMALISED}")
        check_env(env.unwrapped, skip_render_check=True)
    env.close()


@pytest.mark.parametrize(
    "name",
    ["apartment_hidden_box", "apartment_hidden_box_static", "warehouse_carrier_aisle_to_dock"],
)
def test_the_expert_reproduces_robot_nav_run(name: str, bundled_run) -> None:
    path = REPO_ROOT / "scenarios" / f"{name}.yaml"
    expected = bundled_run(name)
    env = _make(path)
    info, poses = _expert_run(env)
    result = info["result"]
    assert result["outcome"] == expected.outcome
    assert result["arrival_time_s"] == expected.arrival_time_s
    trajectory = env.unwrapped.episode.result().trajectory
    assert np.array_equal(trajectory, expected.trajectory)
    assert np.array_equal(np.array(poses)[:, :2], trajectory[1:, 1:3])


def test_a_sweep_task_is_the_sweeps_task_and_seeds_repeat(room_sweep: Path) -> None:
    env = _make(room_sweep)
    sweep = load_sweep(room_sweep)
    tasks = sample_tasks(sweep, build_world(sweep.world))
    _, info = env.reset(options={"task": 2})
    scenario = env.unwrapped.episode.plan.scenario
    assert (scenario.start, scenario.goal_xy_m) == (tasks[2].start, tasks[2].goal_xy_m) and info["task"] == 2
    first, first_info = env.reset(seed=11)
    again, again_info = env.reset(seed=11)
    other, other_info = env.reset(seed=12)
    assert first_info["task"] == again_info["task"] != other_info["task"]
    assert all(np.array_equal(first[key], again[key]) for key in first)
    assert not np.array_equal(first["pose"], other["pose"])


def test_an_action_outside_the_box_is_clipped(room_scenario: Path) -> None:
    env = _make(room_scenario)
    high = env.action_space.high
    runs = []
    for action in (np.array([10.0, 100.0]), high.copy()):
        env.reset()
        for _ in range(10):
            observation, *_ = env.step(action)
        runs.append(observation["pose"])
    assert np.array_equal(runs[0], runs[1])
    assert high[0] == pytest.approx(1.05)  # the diffbot: 30 rad/s on 0.035 m wheels


def test_the_task_over_at_its_reset_ends_at_the_first_step() -> None:
    path = REPO_ROOT / "scenarios" / "office_locked_closet.yaml"
    env = _make(path)
    _, info = env.reset()
    assert info["outcome"] == "no_path" and np.array_equal(info["expert_command"], np.zeros(2))
    _, _, terminated, truncated, info = env.step(env.action_space.sample())
    assert terminated and not truncated and info["result"]["outcome"] == "no_path"
    with pytest.raises(RobotNavError, match="reset"):
        env.step(env.action_space.sample())


def test_bad_files_are_one_line(tmp_path: Path) -> None:
    write_room_sweep(tmp_path)  # room.xml, which the files below name
    with pytest.raises(ScenarioError, match="file not found"):
        _make(tmp_path / "missing.yaml")
    empty = tmp_path / "empty_tasks.yaml"
    empty.write_text("scene: room.xml\ntasks:\n")
    with pytest.raises(ScenarioError, match=r"key 'tasks': missing") as caught:
        _make(empty)
    assert "\n" not in str(caught.value)
    blind = tmp_path / "blind.yaml"
    blind.write_text("scene: room.xml\ntasks: {count: 4, seed: 3}\nsensors: {lidar: {enabled: false}}\n")
    with pytest.raises(ScenarioError, match="sensors.lidar.enabled"):
        _make(blind)


def test_the_default_reward_on_hand_numbers() -> None:
    reward = ProgressReward(progress_weight=2.0, step_cost=0.1, reached_bonus=5.0, collision_penalty=7.0)
    assert reward(Transition(0.5, 3.0, None, 0, 0.05, None)) == pytest.approx(0.9)
    assert reward(Transition(0.0, 0.1, Outcome.REACHED, 0, 0.05, None)) == pytest.approx(4.9)
    assert reward(Transition(-0.1, 2.0, Outcome.COLLISION, 1, 0.05, None)) == pytest.approx(-7.3)


def test_progress_is_rewarded_along_the_map(room_scenario: Path) -> None:
    env = _make(room_scenario, reward=lambda transition: transition.progress_m)
    _, info = env.reset()
    total, start_m = 0.0, info["distance_to_goal_m"]
    while True:
        _, reward, terminated, truncated, info = env.step(info["expert_command"])
        total += reward
        if terminated or truncated:
            break
    assert info["outcome"] == "reached"
    assert total == pytest.approx(start_m - info["distance_to_goal_m"])
    assert start_m > np.hypot(4.4, 2.6)  # round the crate, not through it


@pytest.mark.gl
def test_rgb_array_rendering(room_scenario: Path) -> None:
    env = _make(room_scenario, render_mode="rgb_array", render_width=64, render_height=48)
    env.reset()
    frame = env.render()
    assert frame.shape == (48, 64, 3) and frame.dtype == np.uint8 and frame.std() > 0
    env.close()


def test_async_vector_environments(room_sweep: Path) -> None:
    envs = gymnasium.make_vec(ENV_ID, num_envs=2, vectorization_mode="async", scenario=str(room_sweep))
    observations, infos = envs.reset(seed=5)
    assert observations["scan"].shape == (2, 360) and infos["expert_command"].shape == (2, 2)
    for _ in range(5):
        observations, _, _, _, infos = envs.step(infos["expert_command"])
    assert np.isfinite(observations["pose"]).all()
    envs.close()


def test_the_module_prefixed_id_needs_no_import(room_scenario: Path) -> None:
    code = (
        "import gymnasium, sys; "
        f"env = gymnasium.make({FULL_ENV_ID!r}, scenario=sys.argv[1]); "
        "print(env.reset(seed=0)[0]['scan'].shape)"
    )
    completed = subprocess.run(
        [sys.executable, "-c", code, str(room_scenario)], capture_output=True, text=True, timeout=RUN_S
    )
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.strip() == "(360,)"


def test_without_the_expert_the_same_actions_drive_the_same_and_nothing_is_planned(
    room_scenario: Path,
) -> None:
    expert = _make(room_scenario)
    _, info = expert.reset()
    actions = []
    for _ in range(40):
        actions.append(info["expert_command"])
        _, _, terminated, truncated, info = expert.step(actions[-1])
        assert not (terminated or truncated)
    policy = _make(room_scenario, expert=False)
    _, info = policy.reset()
    assert "expert_command" not in info
    for action in actions:
        *_, info = policy.step(action)
    assert "expert_command" not in info and policy.unwrapped.episode.reference is None
    with_expert, without = expert.unwrapped.episode.result(), policy.unwrapped.episode.result()
    assert np.array_equal(with_expert.trajectory, without.trajectory) and len(without.trajectory) == 41
    assert len(with_expert.navigation.plans) >= 1 and not without.navigation.plans
    expert.close()
    policy.close()
