"""The ``people`` key: settings of a crowd and of scripted patrols, and their YAML reader.

The format (every key but ``crowd.count`` and a patrol's ``waypoints`` is optional)::

    people:
      crowd: {count: 6, seed: 2, speed: [0.8, 1.4], reacts_to_robot: true, radius: 0.25,
              min_start_distance: 1.5, min_goal_distance: 3.0, goal_tolerance: 0.3,
              social_force: {relaxation_time: 0.5, agent_strength: 3.0, ...}}
      patrols:
        - {waypoints: [[2.0, 1.0], [8.0, 1.0]], speed: 1.0}             # a person, back and forth
        - {waypoints: [[1, 1], [4, 1], [4, 3]], mode: loop, pause: 2.0,  # a cart going round
           kind: box, size: [0.8, 0.5, 0.9], delay: 1.0}

Lengths in metres, speeds in metres per second, times in seconds (the dataclass fields
carry the units in their names). Every default has one home: the dataclasses below
(:class:`~robot_nav.people.social_force.SocialForceParams` for the crowd model's
constants). Each field declares its YAML key, unit and bound
(:func:`robot_nav.config.param`); each dataclass checks itself from them and raises
:class:`~robot_nav.errors.ParameterError` naming its field, which the reader below turns
into the line naming the key.
"""

from __future__ import annotations

import enum
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from robot_nav.config.params import check, param, yaml_keys
from robot_nav.config.reader import DocumentReader
from robot_nav.errors import field_error
from robot_nav.people.social_force import SocialForceParams

Fail = Callable[[str, str], Exception]
"""``fail(key, problem)``: the exception to raise for a bad value at ``key`` (a dotted
path such as ``people.crowd.speed``); a scenario reader's, so that the message names the
file."""


class PatrolMode(enum.StrEnum):
    """How a patrol runs through its waypoints: ``back_and_forth`` (first to last and back
    the same way) or ``loop`` (first to last, then straight back to the first)."""

    BACK_AND_FORTH = "back_and_forth"
    LOOP = "loop"


class BodyKind(enum.StrEnum):
    """What walks a patrol: a ``person`` (a column with legs) or a ``box`` (a cart)."""

    PERSON = "person"
    BOX = "box"


@dataclass(frozen=True)
class CrowdParams:
    """A crowd: ``count`` people walking goal to goal in the building's free space.

    ``seed`` seeds the generator every start, goal and preferred speed is drawn from (a
    sweep draws a crowd per task from the task's seed instead, see
    :class:`~robot_nav.people.crowd.Crowd`). Each person's preferred speed is uniform in
    ``speed_mps`` = (lowest, highest); ``reacts_to_robot``: reacting people treat the
    robot as another person, the others walk as if it were not there. ``radius_m`` is a
    person's radius (the disc the model keeps clear of walls and others; the body drawn
    in MuJoCo lies inside it). People start at least ``min_start_distance_m`` (centre to
    centre) from the robot's start, walk to goals at least ``min_goal_distance_m`` from
    where they stand and have arrived within ``goal_tolerance_m`` of one.
    """

    SECTION: ClassVar[str] = "people.crowd"

    count: int = param(6, min=0, doc="people in the crowd (required)")
    seed: int = param(0, min=0, doc="seed of their starts, goals and speeds (a sweep seeds each task's own)")
    speed_mps: tuple[float, float] = param(
        (0.8, 1.4), yaml="speed", unit="m/s", gt=0, meaning="lowest, highest speed in m/s",
        doc="range of the preferred speeds",
    )  # fmt: skip
    reacts_to_robot: bool = param(True, doc="people treat the robot as another person")
    radius_m: float = param(0.25, yaml="radius", unit="m", gt=0, doc="a person's disc")
    min_start_distance_m: float = param(
        1.5, yaml="min_start_distance", unit="m", min=0, doc="from the robot's start, centre to centre"
    )
    min_goal_distance_m: float = param(
        3.0, yaml="min_goal_distance", unit="m", min=0, doc="a goal's distance from where a person stands"
    )
    goal_tolerance_m: float = param(
        0.3, yaml="goal_tolerance", unit="m", gt=0, doc="a person this near a goal has arrived"
    )
    social_force: SocialForceParams = param(
        default_factory=SocialForceParams, doc="the crowd model's constants (people.crowd.social_force)"
    )

    def __post_init__(self) -> None:
        check(self)
        low, high = self.speed_mps
        if low > high:
            raise field_error(type(self), "speed_mps", f"expected lowest <= highest, got {self.speed_mps!r}")


@dataclass(frozen=True)
class PatrolParams:
    """A scripted patrol: a person or a box moving along ``waypoints`` (world x, y) at
    ``speed_mps``, ``mode`` back and forth or in a loop, standing ``pause_s`` at every
    waypoint it reaches and ``delay_s`` at the first before it sets off. A person has
    ``radius_m``; a box has ``box_size_m`` = (length along its travel, width, height).
    Its position at a sim time is a pure function of these
    (:class:`~robot_nav.people.patrols.Patrol`).
    """

    SECTION: ClassVar[str] = "people.patrols"

    waypoints: tuple[tuple[float, float], ...] = param(
        unit="m", meaning="x, y in metres", doc="at least two [x, y] points (required)"
    )
    speed_mps: float = param(1.0, yaml="speed", unit="m/s", gt=0, doc="walking speed")
    mode: PatrolMode = param(PatrolMode.BACK_AND_FORTH, doc="back_and_forth or loop")
    pause_s: float = param(0.0, yaml="pause", unit="s", min=0, doc="standing time at every waypoint reached")
    delay_s: float = param(
        0.0, yaml="delay", unit="s", min=0, doc="standing time at the first before setting off"
    )
    kind: BodyKind = param(BodyKind.PERSON, doc="person or box")
    radius_m: float = param(0.25, yaml="radius", unit="m", gt=0, doc="a person's radius (kind: person)")
    box_size_m: tuple[float, float, float] = param(
        (0.8, 0.5, 0.9), yaml="size", unit="m", gt=0, meaning="length, width, height in metres",
        doc="a box's length along its travel, width and height (kind: box)",
    )  # fmt: skip

    def __post_init__(self) -> None:
        check(self)
        points = self.waypoints
        if len(points) < 2:
            raise field_error(
                type(self), "waypoints", f"expected at least two [x, y] points in metres, got {points!r}"
            )
        closing = [(points[-1], points[0])] if self.mode is PatrolMode.LOOP else []
        for first, second in [*itertools.pairwise(points), *closing]:
            if math.hypot(second[0] - first[0], second[1] - first[1]) < 1e-6:
                raise field_error(
                    type(self),
                    "waypoints",
                    f"two successive waypoints are both at ({first[0]}, {first[1]}); "
                    "drop the repeat (a loop closes itself)",
                )

    @property
    def footprint_radius_m(self) -> float:
        """The radius of the disc the body stands in: ``radius_m`` for a person, half the
        box's footprint diagonal for a box."""
        if self.kind is BodyKind.BOX:
            return 0.5 * math.hypot(self.box_size_m[0], self.box_size_m[1])
        return self.radius_m


@dataclass(frozen=True)
class PeopleParams:
    """Everything that moves besides the robot: an optional crowd and any number of
    patrols. ``PeopleParams()`` is a world without people."""

    SECTION: ClassVar[str] = "people"

    crowd: CrowdParams | None = param(None, doc="people walking goal to goal (people.crowd)")
    patrols: tuple[PatrolParams, ...] = param((), doc="scripted patrols (people.patrols: a list)")

    def __post_init__(self) -> None:
        check(self)

    @property
    def crowd_count(self) -> int:
        """People in the crowd (0 without one)."""
        return self.crowd.count if self.crowd is not None else 0

    @property
    def count(self) -> int:
        """Moving bodies in all: the crowd's people, then the patrols."""
        return self.crowd_count + len(self.patrols)

    @property
    def empty(self) -> bool:
        """True when nothing moves (no crowd people and no patrol)."""
        return self.count == 0


def _crowd(reader: DocumentReader, raw: Any) -> CrowdParams | None:
    if raw is None:
        return None
    section = CrowdParams.SECTION
    doc = reader.mapping(raw, section, yaml_keys(CrowdParams))
    if "count" not in doc:
        raise reader.fail(f"{section}.count", "missing; say how many people walk")
    model = SocialForceParams.SECTION
    constants = reader.mapping(doc.get("social_force"), model, yaml_keys(SocialForceParams))
    social_force = reader.params(constants, model, SocialForceParams)
    return reader.params(doc, section, CrowdParams, {"social_force"}, given={"social_force": social_force})


def _patrol(reader: DocumentReader, raw: Any, index: int) -> PatrolParams:
    key = f"{PatrolParams.SECTION}[{index}]"
    doc = reader.mapping(raw, key, yaml_keys(PatrolParams))
    if not isinstance(raw, dict) or "waypoints" not in doc:
        raise reader.fail(f"{key}.waypoints", "missing; give at least two [x, y] points")
    points = doc["waypoints"]
    if not isinstance(points, list) or len(points) < 2:
        raise reader.fail(
            f"{key}.waypoints", f"expected at least two [x, y] points in metres, got {points!r}"
        )
    kind = reader.typed(doc.get("kind", BodyKind.PERSON.value), BodyKind, f"{key}.kind")
    if "size" in doc and kind is not BodyKind.BOX:
        raise reader.fail(f"{key}.size", "applies to kind: box only")
    if "radius" in doc and kind is not BodyKind.PERSON:
        raise reader.fail(f"{key}.radius", "applies to kind: person only; a box has a size")
    waypoints = tuple(
        tuple(reader.vector(point, f"{key}.waypoints", 2, "x, y in metres")) for point in points
    )
    return reader.params(doc, key, PatrolParams, {"waypoints"}, given={"waypoints": waypoints})


def people_from_dict(doc: Any, fail: Fail) -> PeopleParams:
    """Validate the raw ``people:`` mapping of a scenario or sweep file (None: no people).

    Raises what ``fail(key, problem)`` returns, ``key`` being the dotted path of the bad
    value (``people.crowd.speed``, ``people.patrols[1].waypoints``), for an unknown key, a
    value of the wrong type or one a params class refuses.
    """
    reader = DocumentReader(None, fail)
    section = reader.mapping(doc, PeopleParams.SECTION, yaml_keys(PeopleParams))
    crowd = _crowd(reader, section.get("crowd"))
    raw_patrols = section.get("patrols")
    if raw_patrols is None:
        raw_patrols = []
    if not isinstance(raw_patrols, list):
        raise fail("people.patrols", f"expected a list of patrols, got {raw_patrols!r}")
    patrols = tuple(_patrol(reader, raw, index) for index, raw in enumerate(raw_patrols))
    return PeopleParams(crowd=crowd, patrols=patrols)
