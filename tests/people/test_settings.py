"""The ``people`` key: defaults, each params class's checks, and the YAML reader naming
the key of every bad value."""

from __future__ import annotations

import math

import pytest
import yaml

from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.people.settings import (
    BodyKind,
    CrowdParams,
    PatrolMode,
    PatrolParams,
    PeopleParams,
    people_from_dict,
)
from robot_nav.people.social_force import SocialForceParams


def fail(key: str, problem: str) -> ScenarioError:
    return ScenarioError(f"scenario.yaml: key '{key}': {problem}")


def read(text: str) -> PeopleParams:
    return people_from_dict(yaml.safe_load(text)["people"], fail)


def test_the_issue_example_reads() -> None:
    people = read(
        """
people:
  crowd: {count: 6, seed: 2, speed: [0.8, 1.4], reacts_to_robot: true}
  patrols:
    - {waypoints: [[2.0, 1.0], [8.0, 1.0]], speed: 1.0}
"""
    )
    assert people.crowd == CrowdParams(count=6, seed=2, speed_mps=(0.8, 1.4), reacts_to_robot=True)
    assert people.patrols == (PatrolParams(((2.0, 1.0), (8.0, 1.0)), speed_mps=1.0),)
    assert people.patrols[0].mode is PatrolMode.BACK_AND_FORTH
    assert (people.crowd_count, people.count, people.empty) == (6, 7, False)


def test_every_key_reads() -> None:
    people = read(
        """
people:
  crowd: {count: 3, seed: 7, speed: [1, 1.2], reacts_to_robot: false, radius: 0.3,
          min_start_distance: 2, min_goal_distance: 4, goal_tolerance: 0.5,
          social_force: {relaxation_time: 0.4, agent_strength: 5, lookahead: 1.0}}
  patrols:
    - {waypoints: [[0, 0], [3, 0], [3, 2]], mode: loop, pause: 2, delay: 1, kind: box, size: [1.0, 0.6, 1.1],
       speed: 0.5}
    - {waypoints: [[1, 1], [1, 4]], kind: person, radius: 0.28}
"""
    )
    crowd = people.crowd
    assert crowd is not None
    assert (crowd.count, crowd.seed, crowd.speed_mps, crowd.reacts_to_robot, crowd.radius_m) == (
        3,
        7,
        (1.0, 1.2),
        False,
        0.3,
    )
    assert (crowd.min_start_distance_m, crowd.min_goal_distance_m, crowd.goal_tolerance_m) == (2.0, 4.0, 0.5)
    assert crowd.social_force == SocialForceParams(
        relaxation_time_s=0.4, agent_strength_mps2=5.0, lookahead_m=1.0
    )
    box, person = people.patrols
    assert (box.mode, box.pause_s, box.delay_s, box.kind, box.box_size_m, box.speed_mps) == (
        PatrolMode.LOOP,
        2.0,
        1.0,
        BodyKind.BOX,
        (1.0, 0.6, 1.1),
        0.5,
    )
    assert box.footprint_radius_m == pytest.approx(0.5 * math.hypot(1.0, 0.6))
    assert (person.kind, person.radius_m, person.footprint_radius_m) == (BodyKind.PERSON, 0.28, 0.28)


def test_no_people() -> None:
    assert people_from_dict(None, fail) == PeopleParams()
    assert PeopleParams().empty
    assert read("people: {patrols: []}") == PeopleParams()


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ("people: [1]", "people"),
        ("people: {crowds: {count: 1}}", "people.crowds"),
        ("people: {crowd: {seed: 1}}", "people.crowd.count"),
        ("people: {crowd: {count: -1}}", "people.crowd.count"),
        ("people: {crowd: {count: 2.5}}", "people.crowd.count"),
        ("people: {crowd: {count: 2, speed: 1.0}}", "people.crowd.speed"),
        ("people: {crowd: {count: 2, speed: [1.4, 0.8]}}", "people.crowd.speed"),
        ("people: {crowd: {count: 2, reacts_to_robot: 1}}", "people.crowd.reacts_to_robot"),
        ("people: {crowd: {count: 2, radius: 0}}", "people.crowd.radius"),
        ("people: {crowd: {count: 2, walk: 1}}", "people.crowd.walk"),
        ("people: {crowd: {count: 2, social_force: {push: 1}}}", "people.crowd.social_force.push"),
        ("people: {crowd: {count: 2, social_force: {relaxation_time: 0}}}",
         "people.crowd.social_force.relaxation_time"),
        ("people: {patrols: {waypoints: [[0, 0], [1, 0]]}}", "people.patrols"),
        ("people: {patrols: [{speed: 1}]}", "people.patrols[0].waypoints"),
        ("people: {patrols: [{waypoints: [[0, 0]]}]}", "people.patrols[0].waypoints"),
        ("people: {patrols: [{waypoints: [[0, 0], [1]]}]}", "people.patrols[0].waypoints"),
        ("people: {patrols: [{waypoints: [[0, 0], [0, 0]]}]}", "people.patrols[0].waypoints"),
        ("people: {patrols: [{waypoints: [[0, 0], [1, 0]], mode: circle}]}", "people.patrols[0].mode"),
        ("people: {patrols: [{waypoints: [[0, 0], [1, 0]], kind: cart}]}", "people.patrols[0].kind"),
        ("people: {patrols: [{waypoints: [[0, 0], [1, 0]], size: [1, 1, 1]}]}", "people.patrols[0].size"),
        ("people: {patrols: [{waypoints: [[0, 0], [1, 0]], kind: box, radius: 1}]}",
         "people.patrols[0].radius"),
        ("people: {patrols: [{waypoints: [[0, 0], [1, 0]], speed: 0}]}", "people.patrols[0].speed"),
        ("people: {patrols: [{waypoints: [[0, 0], [1, 0]], pause: -1}]}", "people.patrols[0].pause"),
        ("people: {patrols: [{waypoints: [[0, 0], [1, 0]]}, {waypoints: [[0, 0], [1, 0]], delay: x}]}",
         "people.patrols[1].delay"),
    ],
)  # fmt: skip
def test_bad_values_name_their_key(text: str, key: str) -> None:
    with pytest.raises(ScenarioError) as caught:
        read(text)
    assert f"key '{key}':" in str(caught.value)
    assert "\n" not in str(caught.value)


def test_a_loop_may_not_repeat_its_first_waypoint() -> None:
    PatrolParams(((0.0, 0.0), (1.0, 0.0), (0.0, 0.0)))  # back and forth: fine
    with pytest.raises(ParameterError, match="drop the repeat"):
        PatrolParams(((0.0, 0.0), (1.0, 0.0), (0.0, 0.0)), mode=PatrolMode.LOOP)


def test_params_check_themselves() -> None:
    with pytest.raises(ParameterError, match="speed"):
        CrowdParams(speed_mps=(0.0, 1.0))
    with pytest.raises(ParameterError, match="seed"):
        CrowdParams(seed=True)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="size"):
        PatrolParams(((0.0, 0.0), (1.0, 0.0)), box_size_m=(1.0, 0.0, 1.0))
    with pytest.raises(ParameterError, match="field_of_view"):
        SocialForceParams(field_of_view_rad=7.0)
    with pytest.raises(ParameterError, match="behind_weight"):
        SocialForceParams(behind_weight=1.5)
    with pytest.raises(ParameterError, match="max_speed_factor"):
        SocialForceParams(max_speed_factor=0.9)
    with pytest.raises(ParameterError, match="patrols"):
        PeopleParams(patrols=[PatrolParams(((0.0, 0.0), (1.0, 0.0)))])  # type: ignore[arg-type]


def test_social_force_keys_name_every_field() -> None:
    from dataclasses import fields

    from robot_nav.config import yaml_keys

    assert set(yaml_keys(SocialForceParams).values()) == {f.name for f in fields(SocialForceParams)}
    assert set(yaml_keys(CrowdParams).values()) == {f.name for f in fields(CrowdParams)}
    assert yaml_keys(CrowdParams)["speed"] == "speed_mps"
