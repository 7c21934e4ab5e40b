"""Who caused a robot-person contact, on hand-made contacts."""

from __future__ import annotations

import math

import pytest

from robot_nav.errors import ParameterError
from robot_nav.people.contacts import (
    CONTACT_GAP_S,
    ROBOT_CAUSED_SPEED_MPS,
    ContactCause,
    attribute_contact,
    continues_contact,
    count_contacts,
)


def cause(robot_xy, robot_velocity, person_xy, person_velocity) -> ContactCause:
    return attribute_contact(2.0, 0, "person_0", robot_xy, robot_velocity, person_xy, person_velocity).cause


def test_a_robot_driving_into_a_standing_person_caused_it() -> None:
    event = attribute_contact(3.5, 2, "person_2", (0.0, 0.0), (0.5, 0.0), (0.45, 0.0), (0.0, 0.0))
    assert event.cause is ContactCause.ROBOT
    assert event.robot_speed_towards_mps == pytest.approx(0.5)
    assert event.person_speed_towards_mps == pytest.approx(0.0)
    assert (event.time_s, event.person_index, event.person_name) == (3.5, 2, "person_2")
    assert event.to_dict()["cause"] == "robot"


def test_a_person_walking_into_a_stopped_robot_caused_it() -> None:
    event = attribute_contact(1.0, 0, "person_0", (1.0, 1.0), (0.0, 0.0), (1.0, 1.45), (0.0, -1.2))
    assert event.cause is ContactCause.PERSON
    assert event.person_speed_towards_mps == pytest.approx(1.2)
    assert event.robot_speed_towards_mps == pytest.approx(0.0)


def test_only_the_robot_speed_along_the_line_between_centres_counts() -> None:
    # the person is at 45 degrees ahead-left: 0.1 m/s forward is 0.0707 m/s towards it
    assert cause((0.0, 0.0), (0.1, 0.0), (0.3, 0.3), (0.0, 0.0)) is ContactCause.ROBOT
    # 0.06 m/s forward is 0.042 m/s towards it: below the threshold
    assert cause((0.0, 0.0), (0.06, 0.0), (0.3, 0.3), (0.0, 0.0)) is ContactCause.PERSON
    # driving past sideways, or backing off, while a person walks in
    assert cause((0.0, 0.0), (0.0, 0.5), (0.45, 0.0), (-1.0, 0.0)) is ContactCause.PERSON
    assert cause((0.0, 0.0), (-0.3, 0.0), (0.45, 0.0), (-1.0, 0.0)) is ContactCause.PERSON
    # both moving towards each other: the robot is to blame
    assert cause((0.0, 0.0), (0.3, 0.0), (0.45, 0.0), (-1.0, 0.0)) is ContactCause.ROBOT


def test_the_threshold_itself_is_not_robot_caused() -> None:
    assert ROBOT_CAUSED_SPEED_MPS == 0.05
    assert cause((0.0, 0.0), (0.05, 0.0), (0.45, 0.0), (0.0, 0.0)) is ContactCause.PERSON
    assert cause((0.0, 0.0), (0.0501, 0.0), (0.45, 0.0), (0.0, 0.0)) is ContactCause.ROBOT
    event = attribute_contact(0.0, 0, "p", (0.0, 0.0), (0.1, 0.0), (0.45, 0.0), (0.0, 0.0), threshold_mps=0.2)
    assert event.cause is ContactCause.PERSON


def test_coincident_centres_count_the_whole_speeds() -> None:
    event = attribute_contact(0.0, 0, "p", (1.0, 1.0), (0.3, 0.4), (1.0, 1.0), (0.0, 0.0))
    assert event.cause is ContactCause.ROBOT
    assert event.robot_speed_towards_mps == pytest.approx(0.5)


def test_counts_and_bad_threshold() -> None:
    events = [
        attribute_contact(0.0, 0, "a", (0.0, 0.0), (0.5, 0.0), (0.4, 0.0), (0.0, 0.0)),
        attribute_contact(1.0, 1, "b", (0.0, 0.0), (0.0, 0.0), (0.4, 0.0), (-1.0, 0.0)),
        attribute_contact(2.0, 1, "b", (0.0, 0.0), (0.0, 0.0), (0.4, 0.0), (-1.0, 0.0)),
    ]
    assert count_contacts(events) == (1, 2)
    with pytest.raises(ParameterError, match="threshold"):
        attribute_contact(0.0, 0, "p", (0.0, 0.0), (0.0, 0.0), (1.0, 0.0), (0.0, 0.0), threshold_mps=-1.0)


def test_a_contact_within_the_gap_of_the_last_touch_continues_it() -> None:
    assert CONTACT_GAP_S == 0.25
    assert continues_contact(0.05)  # one bump logged twice 50 ms apart: one contact
    assert continues_contact(0.0)  # the second leg touched at the same step
    assert not continues_contact(None)  # never touched before
    assert not continues_contact(CONTACT_GAP_S)  # "less than" the gap
    assert not continues_contact(1.0)
    assert continues_contact(1.0, gap_s=2.0)
    with pytest.raises(ParameterError):
        continues_contact(0.1, gap_s=math.nan)
