"""The step-wise episode: reset, step and result; the reference command; one end."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from robot_nav.control.base import VelocityCommand
from robot_nav.errors import EpisodeNotRunning, ParameterError
from robot_nav.outcomes import Outcome
from robot_nav.scenario import load_scenario
from robot_nav.sim.episode import Episode, run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.monitors import CollisionEvent
from robot_nav.sim.result import without_wall_clock
from robot_nav.sim.task import NavigationTask
from robot_nav.sim.world import build_world, timestep_decimals
from tests.sweep.scenes import walled_room

ROOM = walled_room("room", 2.0, 1.5, '<geom name="pillar" type="box" size="0.3 0.3 0.3" pos="0 0 0.3"/>')


def _scenario(folder: Path, body: str):
    (folder / "room.xml").write_text(ROOM)
    path = folder / "task.yaml"
    path.write_text(f"scene: room.xml\nlimits: {{time: 20}}\n{body}")
    return load_scenario(path)


@pytest.fixture
def task(tmp_path: Path):
    return _scenario(tmp_path, "start: [-1.4, -0.9, 0.0]\ngoal: [1.4, 0.9]\n")


def test_stepping_with_no_command_is_run_episode(task) -> None:
    world = build_world(task.world)
    expected = without_wall_clock(run_episode(plan_episode(world, task)).to_dict())
    episode = Episode(world)
    first = episode.reset(task)
    assert first.time_s == 0.0 and first.reference is not None
    ticks = 0
    while episode.outcome is None:
        step = episode.step()
        ticks += 1
        if not step.ended:  # the goal is reached within a tick
            assert step.observation.time_s == pytest.approx(ticks * world.tick_s, abs=1e-9)
    assert step.ended and step.outcome == Outcome.REACHED and step.observation.reference is None
    assert without_wall_clock(episode.result().to_dict()) == expected


def test_driving_with_the_reference_command_is_driving_with_none(task) -> None:
    world = build_world(task.world)
    episode = Episode(world)
    observation = episode.reset(task)
    while episode.outcome is None:
        observation = episode.step(observation.reference).observation
    by_hand = without_wall_clock(episode.result().to_dict())
    assert by_hand == without_wall_clock(run_episode(plan_episode(world, task)).to_dict())


def test_the_caller_drives_and_the_reference_stays_available(task) -> None:
    world = build_world(task.world)
    episode = Episode(world)
    episode.reset(task)
    references = []
    for _ in range(20):  # one second standing still
        step = episode.step(VelocityCommand(0.0, 0.0))
        references.append(step.observation.reference)
        assert step.command == VelocityCommand(0.0, 0.0)
    assert all(reference is not None for reference in references)
    assert any(reference.linear_mps != 0.0 or reference.angular_radps != 0.0 for reference in references)
    pose = episode.result().final_pose
    assert math.hypot(pose.x_m + 1.4, pose.y_m + 0.9) < 0.01  # it did not move
    result = episode.result()
    assert result.outcome is None and len(result.trajectory) == 21  # the reset's row and one per tick


def test_the_caller_can_drive_into_a_wall(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, "start: [-1.4, -0.9, 3.1416]\ngoal: [1.4, 0.9]\n")
    episode = Episode(build_world(scenario.world))
    episode.reset(scenario)
    while episode.outcome is None:
        step = episode.step(VelocityCommand(0.4, 0.0))  # straight on, west, into the wall
    assert step.outcome == Outcome.COLLISION and step.collisions
    assert episode.result().collisions[0].other_geom == "west"


def test_step_refuses_before_reset_and_after_the_end(task) -> None:
    episode = Episode(build_world(task.world))
    with pytest.raises(EpisodeNotRunning, match="reset"):
        episode.step()
    episode.reset(task)
    while episode.outcome is None:
        episode.step()
    with pytest.raises(EpisodeNotRunning, match="ended"):
        episode.step()


def test_an_unreachable_goal_ends_at_the_reset(tmp_path: Path) -> None:
    closed = walled_room(
        "closed", 2.0, 1.5, '<geom name="divider" type="box" size="0.05 1.6 0.3" pos="0 0 0.3"/>'
    )
    (tmp_path / "room.xml").write_text(closed)
    path = tmp_path / "task.yaml"
    path.write_text("scene: room.xml\nstart: [-1.4, 0.0, 0.0]\ngoal: [1.4, 0.0]\nexpect: no_path\n")
    scenario = load_scenario(path)
    episode = Episode(build_world(scenario.world))
    observation = episode.reset(scenario)
    assert episode.outcome == Outcome.NO_PATH and observation.reference is None
    result = episode.result()
    assert result.passed and result.navigation.end_reason is not None and len(result.trajectory) == 1


def test_reset_twice_in_one_world_gives_the_same_steps(task) -> None:
    episode = Episode(build_world(task.world))
    runs = []
    for _ in range(2):
        episode.reset(task)
        poses = []
        while episode.outcome is None:
            poses.append(episode.step().observation.pose)
        runs.append((poses, without_wall_clock(episode.result().to_dict())))
    assert runs[0] == runs[1]


def test_sensing_in_static_mode_changes_nothing_but_the_scans(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, "start: [-1.4, -0.9, 0.0]\ngoal: [1.4, 0.9]\nnavigation: {mode: static}\n")
    world = build_world(scenario.world)
    plain = run_episode(plan_episode(world, scenario))
    episode = Episode(world, sense=True)
    observation = episode.reset(scenario)
    assert observation.scan is not None
    while episode.outcome is None:
        episode.step()
    sensed = episode.result()
    assert not plain.scans and len(sensed.scans) > 10
    assert np.array_equal(plain.trajectory, sensed.trajectory)


@pytest.mark.parametrize(
    ("timestep_s", "decimals"), [(0.002, 3), (0.0005, 4), (0.01, 2), (1.0, 0), (0.00125, 5), (1 / 600, 12)]
)
def test_the_decimals_of_a_timestep(timestep_s: float, decimals: int) -> None:
    assert timestep_decimals(timestep_s) == decimals


def test_times_are_stored_rounded_to_the_timestep(tmp_path: Path) -> None:
    """Sim, arrival, collision and trajectory times are whole timesteps written with the
    timestep's decimals: the same number in every file, not a sum of timesteps."""
    reached = _scenario(tmp_path, "start: [-1.4, -0.9, 0.0]\ngoal: [1.4, 0.9]\n")
    result = run_episode(plan_episode(build_world(reached.world), reached))
    times = [result.sim_time_s, result.arrival_time_s, *result.trajectory[:, 0]]
    times += [plan.time_s for plan in result.navigation.plans]
    hit = _scenario(tmp_path, "start: [-1.4, -0.9, 3.1416]\ngoal: [1.4, 0.9]\n")
    episode = Episode(build_world(hit.world))
    episode.reset(hit)
    while episode.outcome is None:
        episode.step(VelocityCommand(0.4, 0.0))
    times += [event.time_s for event in episode.result().collisions]
    assert episode.result().collisions and len(times) > 100
    for time_s in map(float, times):
        assert len(repr(time_s).split(".")[1]) <= 3, time_s  # 14.62, never 14.620000000001552


def test_mujocos_warnings_are_the_episodes_from_its_reset_to_its_end(task) -> None:
    """The warning callback is taken once per episode (not swapped every tick) and given
    back at the end, at close() or at the next reset; episodes side by side in one
    process each give back only their own."""
    before = mujoco.get_mju_user_warning()
    world = build_world(task.world)
    first, second = Episode(world), Episode(build_world(task.world))
    first.reset(task)
    taken = mujoco.get_mju_user_warning()
    assert taken is not before
    first.step()
    assert mujoco.get_mju_user_warning() is taken  # the same callback through the ticks
    second.reset(task)
    first.close()  # the first gives back its hold; the second still runs and keeps its own
    assert mujoco.get_mju_user_warning() not in (before, taken)
    while second.outcome is None:
        second.step()
    assert mujoco.get_mju_user_warning() is before
    first.reset(task)
    first.reset(task)  # a reset ends the hold of the episode it leaves
    first.close()
    assert mujoco.get_mju_user_warning() is before


def test_without_the_reference_agent_the_caller_drives_and_nothing_is_planned(task) -> None:
    world = build_world(task.world)
    driven = Episode(world)
    driven.reset(task)
    commands = []
    for _ in range(30):
        commands.append(driven.reference)
        driven.step(commands[-1])
    plain = Episode(world, reference=False)
    observation = plain.reset(task)
    assert observation.reference is None and plain.reference is None
    with pytest.raises(ParameterError, match="needs a command"):
        plain.step()
    for command in commands:
        assert plain.step(command).observation.reference is None
    with_agent, without = driven.result(), plain.result()
    assert np.array_equal(with_agent.trajectory, without.trajectory)
    assert with_agent.navigation.plans and not without.navigation.plans


def test_a_collision_earlier_in_the_episode_decides_a_reached_or_timeout_end(task) -> None:
    plan = plan_episode(build_world(task.world), task)
    collisions: list[CollisionEvent] = []
    judge = NavigationTask(plan, None, collisions)
    assert [judge.decide(outcome) for outcome in Outcome] == list(Outcome)
    collisions.append(CollisionEvent(1.0, 0.0, 0.0, "base", "pillar", "world", 0.01))
    decided = {outcome: judge.decide(outcome) for outcome in Outcome}
    assert decided[Outcome.REACHED] == decided[Outcome.TIMEOUT] == Outcome.COLLISION
    assert all(
        decided[outcome] == outcome
        for outcome in Outcome
        if outcome not in (Outcome.REACHED, Outcome.TIMEOUT)
    )
