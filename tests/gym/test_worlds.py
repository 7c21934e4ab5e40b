"""The environment over sweeps of many worlds: each task in its own world, as the sweep draws
it; worlds built once and kept while used; one space for every world."""

from __future__ import annotations

import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import robot_nav.gym  # noqa: F401  (registers the environment)
from robot_nav.errors import ParameterError
from robot_nav.gym import ENV_ID
from robot_nav.gym.tasks import task_number, task_place
from robot_nav.sim.runner import run_scenario
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worlds import sweep_task
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import ROOM_XML, walled_room

HALL_XML = walled_room("hall", 5.0, 1.5, '<geom name="pillar" type="box" size="0.3 0.3 0.3" pos="1 0 0.3"/>')


@pytest.fixture
def two_worlds(tmp_path: Path) -> Path:
    (tmp_path / "room.xml").write_text(ROOM_XML)
    (tmp_path / "hall.xml").write_text(HALL_XML)
    path = tmp_path / "two.yaml"
    path.write_text(
        "name: two\nworlds: [room.xml, hall.xml]\n"
        "tasks: {count: 3, seed: 3, min_distance: 1.5, clearance: 0.3}\nlimits: {time: 30}\n"
    )
    return path


def test_each_task_starts_where_the_sweeps_task_starts_in_its_world(two_worlds: Path, tmp_path: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=two_worlds)
    sweep = load_sweep(two_worlds)
    space = env.observation_space
    for number in range(sweep.task_count):
        observation, info = env.reset(options={"task": number})
        task, settings = sweep_task(sweep, number, tmp_path / "out")
        scenario = env.unwrapped.episode.plan.scenario
        assert (scenario.start, scenario.goal_xy_m) == (task.start, task.goal_xy_m)
        assert scenario.world.scene == settings.scene and info["world"] == number // 3
        assert (info["task"], scenario.name) == (number, sweep.task_name(number))
        assert space.contains(observation)
    assert np.isinf(space["pose"].high[:2]).all()  # one space for worlds of any size
    env.close()


def test_a_task_in_the_second_world_reproduces_its_sweep_run(two_worlds: Path, tmp_path: Path) -> None:
    sweep = load_sweep(two_worlds)
    task, settings = sweep_task(sweep, 4, tmp_path / "out")
    expected = run_scenario(sweep.scenario(task, settings))
    env = gymnasium.make(ENV_ID, scenario=two_worlds)
    _, info = env.reset(options={"task": 4})
    while True:
        _, _, terminated, truncated, info = env.step(info["expert_command"])
        if terminated or truncated:
            break
    assert info["result"]["outcome"] == expected.outcome
    assert np.array_equal(env.unwrapped.episode.result().trajectory, expected.trajectory)


def test_worlds_are_built_once_and_kept_while_used(two_worlds: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=two_worlds, kept_worlds=1).unwrapped
    env.reset(options={"task": 0})
    room = env.episode.world
    env.reset(options={"task": 2})
    assert env.episode.world is room
    env.reset(options={"task": 3})
    hall = env.episode.world
    assert hall is not room and hall.settings.scene.name == "hall.xml"
    env.reset(options={"task": 1})  # one world kept: the room is built again
    assert env.episode.world is not room and env.episode.world.settings.scene.name == "room.xml"


def test_seeded_draws_cover_the_worlds_and_repeat(two_worlds: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=two_worlds)
    worlds = {env.reset(seed=seed)[1]["world"] for seed in range(8)}
    assert worlds == {0, 1}
    first, info = env.reset(seed=5)
    drawn = env.unwrapped.episode.plan.scenario
    again, again_info = env.reset(seed=5)
    assert info["task"] == again_info["task"] and np.array_equal(first["pose"], again["pose"])
    _, numbered = env.reset(options={"task": info["task"]})  # a drawn number names its task
    named = env.unwrapped.episode.plan.scenario
    assert numbered["world"] == info["world"]
    assert (named.start, named.goal_xy_m, named.world.scene) == (
        drawn.start,
        drawn.goal_xy_m,
        drawn.world.scene,
    )


@pytest.mark.parametrize("per_world, worlds", [(3, 2), (1, 1), (4, 5)])
def test_task_numbers_name_one_draw_of_one_world(per_world: int, worlds: int) -> None:
    places = [task_place(number, per_world, worlds) for number in range(60)]
    assert len(set(places)) == 60
    assert all(task_number(world, draw, per_world, worlds) == n for n, (world, draw) in enumerate(places))
    assert places[: per_world * worlds] == [divmod(n, per_world) for n in range(per_world * worlds)]


def test_a_sweep_of_generated_worlds_is_an_environment(tmp_path: Path) -> None:
    path = REPO_ROOT / "scenarios" / "generated" / "apartment_suite.yaml"
    sweep = load_sweep(path)
    env = gymnasium.make(ENV_ID, scenario=path)
    number = sweep.tasks.count + 1  # world 1's second task
    observation, info = env.reset(options={"task": number})
    task, settings = sweep_task(sweep, number, tmp_path / "out")
    scenario = env.unwrapped.episode.plan.scenario
    assert (scenario.start, scenario.goal_xy_m, info["world"]) == (task.start, task.goal_xy_m, 1)
    assert scenario.world.scene.read_text() == settings.scene.read_text()
    assert env.observation_space.contains(observation)
    env.close()


def test_gymnasium_checks_pass_over_many_worlds(two_worlds: Path) -> None:
    env = gymnasium.make(ENV_ID, scenario=two_worlds, action_space="normalized")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        # the one warning: the map entries are unbounded, as Gymnasium's own MuJoCo envs' are
        warnings.filterwarnings("ignore", message=".*maximum value is infinity")
        warnings.filterwarnings("ignore", message=".*minimum value is -infinity")
        check_env(env.unwrapped, skip_render_check=True)
    env.close()


def test_kept_worlds_is_at_least_one(two_worlds: Path) -> None:
    with pytest.raises(ParameterError, match="kept_worlds must be a whole number >= 1, got 0"):
        gymnasium.make(ENV_ID, scenario=two_worlds, kept_worlds=0)
