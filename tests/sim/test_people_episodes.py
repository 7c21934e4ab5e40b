"""People in episodes: the ``people`` key, crowds the same on every worker, who caused a
contact, the people layer and the obstacle layer's trails, the guard's shortcut."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.errors import ScenarioError
from robot_nav.outcomes import Outcome
from robot_nav.scenario import load_scenario
from robot_nav.sim.episode import Episode, run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.result import without_wall_clock
from robot_nav.sim.world import build_world
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep
from tests.sweep.scenes import walled_room

HALL = walled_room("hall", 4.0, 1.5)
"""An 8 m x 3 m hall: room for a patrol and a robot to meet."""


def _scenario(folder: Path, body: str, start: str = "[-3.0, 0.0, 0.0]", goal: str = "[3.0, 0.0]"):
    (folder / "hall.xml").write_text(HALL)
    path = folder / "task.yaml"
    path.write_text(f"scene: hall.xml\nstart: {start}\ngoal: {goal}\nlimits: {{time: 40}}\n{body}")
    return load_scenario(path)


WALKER = "people: {patrols: [{waypoints: [[3.0, 0.0], [-3.0, 0.0]], speed: 0.8, mode: loop}]}\n"
"""A person walking the hall's length towards the robot's start, on its line."""


def test_a_bad_people_key_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError) as caught:
        _scenario(tmp_path, "people: {crowd: {count: 3, speed: [1.4, 0.8]}}\n")
    text = str(caught.value)
    assert "task.yaml" in text and "people.crowd.speed" in text and "\n" not in text


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_crowd_rows_are_the_same_on_one_and_two_workers(tmp_path: Path) -> None:
    (tmp_path / "hall.xml").write_text(walled_room("hall", 4.0, 2.5))
    path = tmp_path / "crowd.yaml"
    path.write_text(
        "scene: hall.xml\ntasks: {count: 3, seed: 5, min_distance: 3.0, clearance: 0.3}\nlimits: {time: 40}\n"
        "people: {crowd: {count: 3, seed: 7, reacts_to_robot: false}}\n"
    )
    sweep = load_sweep(path)  # 3 tasks: one worker of the two runs two of them, on one world
    with LocalBackend(workers=1) as one, LocalBackend(workers=2) as two:
        runs = [run_sweep(sweep, tmp_path / name, backend).rows for name, backend in (("a", one), ("b", two))]
    assert [without_wall_clock(row) for row in runs[0]] == [without_wall_clock(row) for row in runs[1]]
    assert all("people" in row and row["people"]["people"] == 3 for row in runs[0])
    crowds = {json.dumps(row["people"]["min_distance_m"]) for row in runs[0]}
    assert len(crowds) > 1  # each task its own crowd


def test_a_robot_driving_into_a_person_is_a_collision_and_a_person_walking_into_it_is_not(
    tmp_path: Path,
) -> None:
    scenario = _scenario(tmp_path, WALKER)
    world = build_world(scenario.world)
    episode = Episode(world)
    episode.reset(scenario)
    while episode.outcome is None and episode.world.data.time < 8.0:
        episode.step(STOP)  # the person walks up to the standing robot and stops against it
    result = episode.result()
    assert result.outcome is None and not result.collisions
    assert result.people["robot_caused_contacts"] == 0
    driven = Episode(world)
    driven.reset(scenario)
    while driven.outcome is None:
        driven.step(VelocityCommand(0.4, 0.0))  # straight at the person
    assert driven.outcome == Outcome.COLLISION
    assert driven.result().collisions[0].other_body.startswith("patrol_")
    assert driven.result().people["robot_caused_contacts"] >= 1


def test_the_reference_stack_gets_past_a_person_without_touching(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, WALKER)
    result = run_episode(plan_episode(build_world(scenario.world), scenario))
    assert result.outcome == Outcome.REACHED
    people = result.people
    assert people["robot_caused_contacts"] == 0 and people["min_distance_m"] > 0.0
    assert people["personal_time_s"] > 0.0  # they did meet


def _marks_along(scenario, steps: int) -> list[tuple[int, np.ndarray, np.ndarray]]:
    """After every tick: the live costmap's marked cells, the people layer's marked
    cells' centres (m) and the person's position."""
    world = build_world(scenario.world)
    episode = Episode(world)
    episode.reset(scenario)
    seen = []
    for _ in range(steps):
        episode.step(STOP)
        layer = world.people_layer
        marks = np.argwhere(layer.costmap.marks & ~world.live_costmap.marked) if layer else np.zeros((0, 2))
        centres = world.grid.spec.cells_to_world(marks) if len(marks) else np.zeros((0, 2))
        seen.append((int(world.live_costmap.marked.sum()), centres, episode.people.state.positions_m[0]))
    return seen


PASSER = "people: {patrols: [{waypoints: [[3.0, 1.0], [-3.0, 1.0]], speed: 1.0, mode: back_and_forth}]}\n"
"""A person walking the hall to and fro beside the standing robot, always in view."""


def test_people_leave_no_trail_in_the_costmap(tmp_path: Path) -> None:
    ticks = _marks_along(_scenario(tmp_path, PASSER), 160)
    assert max(live for live, _, _ in ticks) == 0  # the obstacle layer never marks a person
    # the people layer marks them where they are and a second ahead, nowhere behind
    reach_m = 0.25 + 0.05 + 1.0 * 1.0 + 0.15  # radius, margin, a second at 1 m/s, a scan's lag and a cell
    for _, centres, person in ticks:
        assert len(centres) > 0
        assert np.hypot(*(centres - person).T).max() <= reach_m


def test_without_the_people_layer_the_obstacle_layer_clears_a_persons_trail(tmp_path: Path) -> None:
    ticks = _marks_along(_scenario(tmp_path, PASSER + "costmap: {people_layer: false}\n"), 160)
    live = [count for count, _, _ in ticks]
    peak = max(live)
    assert peak > 0  # the person is marked as any obstacle where the rays hit them
    # and cleared behind them as they walk on: the marks shrink back to the side of the person
    # the scanner sees (a trail along the 6 m they walked would hold well over a hundred cells)
    assert live[-1] < 0.5 * peak and peak < 80


def test_the_guard_changes_nothing_with_people(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, WALKER)
    fast, slow = build_world(scenario.world), build_world(scenario.world)
    slow.guard.enabled = False
    assert fast.guard.enabled
    results = [run_episode(plan_episode(world, scenario)).to_dict() for world in (fast, slow)]
    assert without_wall_clock(results[0]) == without_wall_clock(results[1])
