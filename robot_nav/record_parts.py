"""The parts of a run's record that code elsewhere reads field by field, typed: a
collision (:class:`CollisionRecord`) and how the run navigated
(:class:`NavigationRecord`). Each writes the JSON object the result file and the sweep
row hold (``to_dict``) and reads it back (``from_dict``, an absent key taking its
default); :class:`~robot_nav.records.RunRecord` and :class:`~robot_nav.records.SweepRow`
hold them (and turn the JSON objects they are given into them).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any

Json = dict[str, Any]
"""A JSON object as :func:`json.loads` gives it."""


def _kept(whole: Json, keys: tuple[str, ...] | None, extra: Json) -> Json:
    """A part's JSON object: ``whole`` (every field's key), or, for a part read from a
    file (``keys``: the object's keys, in order), the keys it held, ``extra`` (those this
    version does not know) included."""
    if keys is None:
        return whole
    return {key: whole[key] if key in whole else extra[key] for key in keys}


def _split(cls: type, document: Mapping[str, Any]) -> dict[str, Any]:
    """What a part keeps of its object beside its fields: its keys and the unknown ones."""
    known = {f.name for f in fields(cls)}
    return {"keys": tuple(document), "extra": {k: v for k, v in document.items() if k not in known}}


def _listed(value: Any) -> Any:
    """``value`` with its tuples as lists (what JSON writes and reads back)."""
    if isinstance(value, tuple):
        return [_listed(item) for item in value]
    return value


@dataclass(frozen=True)
class CollisionRecord:
    """A collision the run had: when it began (``time_s``), where (``position``, the
    contact's ``[x_m, y_m]``), the robot's geom and the other geom and body it touched,
    and how deep (``penetration_m``). ``keys`` and ``extra``: what a collision read from
    a file held (so it is written back as it was; not compared)."""

    time_s: float
    position: tuple[float, float]
    robot_geom: str | None = None
    other_geom: str | None = None
    other_body: str | None = None
    penetration_m: float | None = None
    keys: tuple[str, ...] | None = field(default=None, compare=False, repr=False)
    extra: Json = field(default_factory=dict, compare=False, repr=False)

    def to_dict(self) -> Json:
        """The collision's object in a result file or a row."""
        whole = {
            "time_s": self.time_s,
            "position": list(self.position),
            "robot_geom": self.robot_geom,
            "other_geom": self.other_geom,
            "other_body": self.other_body,
            "penetration_m": self.penetration_m,
        }
        return _kept(whole, self.keys, self.extra)

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> CollisionRecord:
        """The collision of its object. Raises KeyError for one without ``time_s`` or
        ``position``."""
        x_m, y_m = document["position"]
        return cls(
            document["time_s"],
            (x_m, y_m),
            document.get("robot_geom"),
            document.get("other_geom"),
            document.get("other_body"),
            document.get("penetration_m"),
            **_split(cls, document),
        )


@dataclass(frozen=True)
class NavigationRecord:
    """How the run navigated: its mode, the plans after the first (``replans``), the
    recoveries (yields to people left out of ``recovery_count``), why the navigator
    ended the run (None when it did not), and every plan and recovery as its JSON
    object. ``keys`` and ``extra``: what a record read from a file held (so it is written
    back as it was; not compared)."""

    mode: str = "static"
    replans: int = 0
    recovery_count: int = 0
    end_reason: str | None = None
    plans: tuple[Json, ...] = ()
    recoveries: tuple[Json, ...] = ()
    keys: tuple[str, ...] | None = field(default=None, compare=False, repr=False)
    extra: Json = field(default_factory=dict, compare=False, repr=False)

    def to_dict(self) -> Json:
        """The run's ``navigation`` object."""
        whole = {
            "mode": self.mode,
            "replans": self.replans,
            "recovery_count": self.recovery_count,
            "end_reason": self.end_reason,
            "plans": _listed(self.plans),
            "recoveries": _listed(self.recoveries),
        }
        return _kept(whole, self.keys, self.extra)

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> NavigationRecord:
        """The record of a ``navigation`` object (absent keys take their defaults)."""
        return cls(
            mode=document.get("mode", "static"),
            replans=document.get("replans", 0),
            recovery_count=document.get("recovery_count", 0),
            end_reason=document.get("end_reason"),
            plans=tuple(document.get("plans", ())),
            recoveries=tuple(document.get("recoveries", ())),
            **_split(cls, document),
        )


def collision_records(items: Any) -> tuple[CollisionRecord, ...]:
    """``items`` (collisions, or their JSON objects) as collisions."""
    return tuple(
        item if isinstance(item, CollisionRecord) else CollisionRecord.from_dict(item) for item in items
    )


def navigation_record(value: Any) -> NavigationRecord | None:
    """``value`` (a navigation record, its JSON object, or None) as a record or None."""
    if value is None or isinstance(value, NavigationRecord):
        return value
    return NavigationRecord.from_dict(value)
