"""Who caused a robot-person contact: the rule, as a pure function of the two bodies'
planar states at the contact's first step.

The rule: a contact is *robot-caused* when the robot was moving towards the person,
that is when the robot's velocity component along the unit vector from the robot's
centre to the person's centre exceeds :data:`ROBOT_CAUSED_SPEED_MPS` (0.05 m/s); it is
*person-caused* otherwise (the robot stood still, backed off or moved past, and the
person walked into it: a non-reacting person walking into a stopped robot). Only the
robot's motion decides: when both move towards each other, the robot is to blame, as a
scenario's ``collision`` outcome should say.

One physical contact is one event: a contact with a person that begins less than
:data:`CONTACT_GAP_S` after the robot last touched that person (through any of the
person's geoms: a bump often touches one leg, then the other) continues that contact; it
is neither judged again nor counted again (:func:`continues_contact`).
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass

from robot_nav.errors import ParameterError

ROBOT_CAUSED_SPEED_MPS = 0.05
"""A contact is robot-caused when the robot moved towards the person faster than this
(m/s, the robot's velocity along the robot-to-person direction)."""


CONTACT_GAP_S = 0.25
"""Contact intervals with the same person separated by less than this (s, from the last
step they touched to the first step they touch again) are one physical contact."""


def continues_contact(since_last_touch_s: float | None, gap_s: float = CONTACT_GAP_S) -> bool:
    """Whether a contact that begins ``since_last_touch_s`` after the robot last touched
    the same person (None: never before) continues that contact rather than being a new
    one: true when the gap is less than ``gap_s``. Raises ParameterError for a gap that
    is not a finite number >= 0."""
    if not (math.isfinite(gap_s) and gap_s >= 0.0):
        raise ParameterError(f"contact gap must be a finite number >= 0 s, got {gap_s!r}")
    return since_last_touch_s is not None and since_last_touch_s < gap_s


class ContactCause(enum.StrEnum):
    """Who caused a robot-person contact (a ``str``: written as its value)."""

    ROBOT = "robot"
    PERSON = "person"


@dataclass(frozen=True)
class PersonContact:
    """A robot-person contact at ``time_s`` with person ``person_index`` (its index in the
    people arrays) named ``person_name``, its ``cause``, the robot's speed towards the
    person and the person's speed towards the robot (m/s, along the line between their
    centres; negative: moving away), and where the robot was."""

    time_s: float
    person_index: int
    person_name: str
    cause: ContactCause
    robot_speed_towards_mps: float
    person_speed_towards_mps: float
    robot_x_m: float
    robot_y_m: float

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return {
            "time_s": self.time_s,
            "person": self.person_name,
            "person_index": self.person_index,
            "cause": self.cause.value,
            "robot_speed_towards_mps": self.robot_speed_towards_mps,
            "person_speed_towards_mps": self.person_speed_towards_mps,
            "position": [self.robot_x_m, self.robot_y_m],
        }


def attribute_contact(
    time_s: float,
    person_index: int,
    person_name: str,
    robot_xy_m: Sequence[float],
    robot_velocity_mps: Sequence[float],
    person_xy_m: Sequence[float],
    person_velocity_mps: Sequence[float],
    threshold_mps: float = ROBOT_CAUSED_SPEED_MPS,
) -> PersonContact:
    """The contact event of a robot at ``robot_xy_m`` moving with ``robot_velocity_mps``
    touching a person at ``person_xy_m`` moving with ``person_velocity_mps`` (planar, m
    and m/s), attributed by the module's rule with ``threshold_mps``. When the two
    centres coincide there is no direction between them: the robot's whole speed counts
    as towards the person, and the person's as towards the robot.

    Raises ParameterError for a threshold that is not a finite number >= 0.
    """
    if not (math.isfinite(threshold_mps) and threshold_mps >= 0.0):
        raise ParameterError(
            f"contact speed threshold must be a finite number >= 0 m/s, got {threshold_mps!r}"
        )
    offset_x = float(person_xy_m[0]) - float(robot_xy_m[0])
    offset_y = float(person_xy_m[1]) - float(robot_xy_m[1])
    distance = math.hypot(offset_x, offset_y)
    robot_vx, robot_vy = float(robot_velocity_mps[0]), float(robot_velocity_mps[1])
    person_vx, person_vy = float(person_velocity_mps[0]), float(person_velocity_mps[1])
    if distance <= 1e-12:
        robot_towards = math.hypot(robot_vx, robot_vy)
        person_towards = math.hypot(person_vx, person_vy)
    else:
        unit_x, unit_y = offset_x / distance, offset_y / distance
        robot_towards = robot_vx * unit_x + robot_vy * unit_y
        person_towards = -(person_vx * unit_x + person_vy * unit_y)
    cause = ContactCause.ROBOT if robot_towards > threshold_mps else ContactCause.PERSON
    return PersonContact(
        time_s=float(time_s),
        person_index=int(person_index),
        person_name=person_name,
        cause=cause,
        robot_speed_towards_mps=robot_towards,
        person_speed_towards_mps=person_towards,
        robot_x_m=float(robot_xy_m[0]),
        robot_y_m=float(robot_xy_m[1]),
    )


def count_contacts(contacts: Sequence[PersonContact]) -> tuple[int, int]:
    """(robot-caused, person-caused) counts of a run's contacts."""
    robot = sum(1 for contact in contacts if contact.cause is ContactCause.ROBOT)
    return robot, len(contacts) - robot
