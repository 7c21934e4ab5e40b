"""Thinking takes time (``timing``): a plan arrives its latency after it was asked for,
the robot follows its previous path (or holds still) meanwhile, a command takes effect
its latency after it was worked out, and the default thinks in no time."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.navigation.navigator import Navigator
from robot_nav.navigation.timing import (
    CommandDelay,
    ControllerTimingParams,
    PlannerTimingParams,
    TimingSettings,
)
from robot_nav.scenario import load_scenario
from robot_nav.settings import EpisodeSettings, Scenario, WorldSettings
from robot_nav.sim import warmup
from robot_nav.sim.episode import Episode, run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.result import RunResult
from robot_nav.sim.world import World, build_world
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep
from tests.sweep.scenes import write_room_sweep

TICK_S = 0.05
"""The warm-up room's control period (20 Hz)."""


@pytest.fixture(scope="module")
def warm_up_room(tmp_path_factory: pytest.TempPathFactory) -> World:
    """The warm-up room: a dividing wall and a crate off the map that the lidar finds
    on the route, so the episode plans again (``blocked``, then ``periodic``)."""
    scene = tmp_path_factory.mktemp("timing") / "warm_up_room.xml"
    scene.write_text(warmup.WARM_UP_ROOM_XML)
    return build_world(WorldSettings(scene=scene))


def _scenario(world: World, timing: TimingSettings) -> Scenario:
    return warmup.warm_up_scenario(world, replace(EpisodeSettings(), timing=timing))


def _run(world: World, timing: TimingSettings) -> RunResult:
    return run_episode(plan_episode(world, _scenario(world, timing)))


def test_latencies_by_mode() -> None:
    model = PlannerTimingParams(mode="model", fixed_s=0.2, per_node_s=0.001)
    assert model.latency_s(nodes_expanded=300, wall_time_s=9.0) == pytest.approx(0.5)
    assert PlannerTimingParams(mode="measured", scale=4.0).latency_s(300, 0.05) == pytest.approx(0.2)
    assert PlannerTimingParams(fixed_s=3.0).latency_s(300, 9.0) == 0.0  # instant ignores the rest
    assert ControllerTimingParams(mode="model", fixed_s=0.1).latency_s(9.0) == 0.1
    assert ControllerTimingParams(mode="measured", scale=2.0).latency_s(0.01) == pytest.approx(0.02)
    assert TimingSettings().instant and TimingSettings().reproducible
    measured = TimingSettings(controller=ControllerTimingParams(mode="measured"))
    assert not measured.instant and not measured.reproducible


@pytest.mark.parametrize(
    ("body", "key"),
    [
        ("timing: {planner: {mode: later}}", "timing.planner.mode"),
        ("timing: {planner: {mode: model, fixed: -0.5}}", "timing.planner.fixed"),
        ("timing: {planner: {per_node: .nan}}", "timing.planner.per_node"),
        ("timing: {controller: {mode: model, scale: 0}}", "timing.controller.scale"),
        ("timing: {controller: {delay: 0.1}}", "timing.controller.delay"),
        ("timing: {localizer: {mode: model}}", "timing.localizer"),
    ],
)
def test_a_bad_timing_value_is_one_line_naming_the_key(tmp_path: Path, body: str, key: str) -> None:
    (tmp_path / "room.xml").write_text(warmup.WARM_UP_ROOM_XML)
    path = tmp_path / "task.yaml"
    path.write_text(f"scene: room.xml\nstart: [0.6, 0.6, 0.0]\ngoal: [3.4, 2.4]\n{body}\n")
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    text = str(caught.value)
    assert "task.yaml" in text and f"'{key}'" in text and "\n" not in text


def test_params_refuse_what_the_reader_refuses() -> None:
    with pytest.raises(ParameterError, match="mode"):
        PlannerTimingParams(mode="sometimes")
    with pytest.raises(ParameterError, match="fixed"):
        ControllerTimingParams(mode="model", fixed_s=-1.0)


def test_a_command_takes_effect_its_latency_later() -> None:
    delay = CommandDelay(ControllerTimingParams(mode="model", fixed_s=0.1))
    commands = [VelocityCommand(0.1 * (k + 1), 0.0) for k in range(5)]
    applied = [delay.apply(k * TICK_S, command, 0.0) for k, command in enumerate(commands)]
    assert applied == [STOP, STOP, commands[0], commands[1], commands[2]]  # two ticks late
    assert delay.mean_latency_s == pytest.approx(0.1)
    instant = CommandDelay(ControllerTimingParams())
    assert instant.apply(0.0, commands[3], 5.0) == commands[3]


def _navigator(episode: Episode) -> Navigator:
    """The navigator of ``episode``'s reference agent (reset, running)."""
    run = episode._run
    assert run is not None and run.agent is not None
    return run.agent.navigator


def _switches(world: World, timing: TimingSettings) -> tuple[list[float], list[float], np.ndarray]:
    """Step the room's episode: (times at which the path followed changed, the times the
    plans were asked for, the robot's (time, linear speed) rows)."""
    episode = Episode(world)
    episode.reset(_scenario(world, timing))
    navigator = _navigator(episode)
    switches, followed = [], navigator.path_m
    while episode.outcome is None:
        episode.step()
        if navigator.path_m is not followed:
            switches.append(float(episode.world.data.time))  # the navigator was asked at this time
            followed = navigator.path_m
    asked = [plan.time_s for plan in navigator.plans]
    return switches, asked, episode.result().trajectory[:, [0, 4]]


def test_a_plan_arrives_exactly_its_modelled_latency_after_it_was_asked_for(warm_up_room: World) -> None:
    latency_s = 0.25  # five ticks
    timing = TimingSettings(planner=PlannerTimingParams(mode="model", fixed_s=latency_s))
    switches, asked, speeds = _switches(warm_up_room, timing)
    assert len(asked) >= 3 and len(switches) >= 2  # the first plan, the crate's, periodic ones
    assert switches[0] == pytest.approx(latency_s)  # the first path, after the latency
    for switch in switches[1:]:  # every later path: asked for one latency before it came
        assert any(abs(switch - (time_s + latency_s)) < 1e-6 for time_s in asked), (switch, asked)
    assert np.all(np.abs(speeds[speeds[:, 0] < latency_s - 1e-9, 1]) < 1e-3)  # held still meanwhile
    assert speeds[:, 1].max() > 0.1


def test_while_a_plan_is_pending_the_robot_follows_its_previous_path(warm_up_room: World) -> None:
    timing = TimingSettings(planner=PlannerTimingParams(mode="model", fixed_s=0.5))
    episode = Episode(warm_up_room)
    episode.reset(_scenario(warm_up_room, timing))
    navigator = _navigator(episode)
    pending_ticks = moving_while_pending = 0
    while episode.outcome is None:
        step = episode.step()
        if navigator.inbox.pending is not None and len(navigator.path_m):
            pending_ticks += 1
            moving_while_pending += abs(step.observation.velocity.linear_mps) > 0.05
    assert pending_ticks and moving_while_pending >= pending_ticks // 2  # it drove on, not waited
    assert episode.outcome == "reached"


def test_the_results_say_how_long_thinking_took(warm_up_room: World) -> None:
    slow = TimingSettings(
        planner=PlannerTimingParams(mode="model", fixed_s=0.3),
        controller=ControllerTimingParams(mode="model", fixed_s=0.1),
    )
    result = _run(warm_up_room, slow)
    section = result.navigation.to_dict()
    plans = section["plans"]
    assert all(plan["latency_s"] == pytest.approx(0.3) for plan in plans)
    assert section["timing"] == {
        "planner": "model",
        "controller": "model",
        "reproducible": True,
        "planner_latency_total_s": pytest.approx(0.3 * len(plans)),
        "controller_latency_mean_s": pytest.approx(0.1),
    }
    instant = _run(warm_up_room, TimingSettings()).navigation.to_dict()
    assert "timing" not in instant and all("latency_s" not in plan for plan in instant["plans"])
    assert result.arrival_time_s is not None and instant["plans"]


def test_modelled_timing_is_reproducible(warm_up_room: World) -> None:
    timing = TimingSettings(
        planner=PlannerTimingParams(mode="model", fixed_s=0.2, per_node_s=1e-4),
        controller=ControllerTimingParams(mode="model", fixed_s=0.05),
    )
    first, second = (_run(warm_up_room, timing) for _ in range(2))
    assert np.array_equal(first.trajectory, second.trajectory)

    def plans(result) -> list[dict]:  # the wall time of a search is the machine's
        return [{**plan, "planning_wall_time_s": None} for plan in result.navigation.to_dict()["plans"]]

    assert plans(first) == plans(second)


def test_a_sweep_summary_gives_the_mean_latencies_where_rows_have_them(tmp_path: Path) -> None:
    timed = "timing: {planner: {mode: model, fixed: 0.4}, controller: {mode: model, fixed: 0.05}}\n"
    summaries = {}
    for name, body in (("timed", timed), ("instant", "")):
        folder = tmp_path / name
        folder.mkdir()
        path = write_room_sweep(
            folder, "tasks: {count: 2, seed: 3, min_distance: 1.5, clearance: 0.3}\n" + body
        )
        with LocalBackend(workers=1) as backend:
            run = run_sweep(load_sweep(path), folder / "out", backend)
        summaries[name] = (run.summary.to_dict()["navigation"], run.rows)
    navigation, rows = summaries["timed"]
    totals = [row.navigation.extra["timing"]["planner_latency_total_s"] for row in rows]
    assert navigation["planner_latency_mean_s"] == pytest.approx(sum(totals) / len(totals))
    assert min(totals) >= 0.4 and navigation["controller_latency_mean_s"] == pytest.approx(0.05)
    assert "planner_latency_mean_s" not in summaries["instant"][0]


def test_while_the_first_plan_is_on_its_way_the_robot_stands_and_senses(warm_up_room: World) -> None:
    timing = TimingSettings(planner=PlannerTimingParams(mode="model", fixed_s=0.5))
    episode = Episode(warm_up_room)
    episode.reset(_scenario(warm_up_room, timing))
    navigator = _navigator(episode)
    while float(episode.world.data.time) < 0.45:
        step = episode.step()
        assert step.command == VelocityCommand(0.0, 0.0) and navigator.inbox.pending is not None
    assert navigator.scans_taken >= 4  # a 10 Hz lidar's scans went into the costmap meanwhile
    assert not len(navigator.path_m)
