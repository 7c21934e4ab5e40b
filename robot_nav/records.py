"""What a run leaves behind, typed, and the one serialiser of it.

A :class:`RunRecord` is a finished run as its result file holds it (``robot-nav run``,
``robot-nav batch``'s files, the Gymnasium environment's ``info["result"]``); a
:class:`SweepRow` is one line of a sweep's ``results.jsonl``: the same run's fields (taken
from its record, so each part is serialised once) plus the task's keys (task number,
seed, settings fingerprint, shortest path, SPL, difficulty). Both turn into JSON-ready
dicts with ``to_dict`` and back with ``from_dict``; code reads their attributes. Their
parts read field by field elsewhere, collisions and navigation, are typed too
(:mod:`robot_nav.record_parts`); a sweep's summary.json is
:class:`robot_nav.sweep.summary.SweepSummary`.

Shapes: every pose is a list ``[x_m, y_m, yaw_rad]`` (``start``, ``final_pose``), every
point ``[x_m, y_m]``. Result files written before this module held ``final_pose`` as an
object ``{"x_m", "y_m", "yaw_rad"}``; :meth:`RunRecord.from_dict` reads both.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import MISSING, dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from robot_nav.errors import ParameterError
from robot_nav.record_parts import (
    CollisionRecord,
    Json,
    NavigationRecord,
    collision_records,
    navigation_record,
)

WALL_CLOCK_FIELDS = (
    "wall_time_s",
    "rasterize_wall_time_s",
    "plan.search_wall_time_s",
    "navigation.plans[].planning_wall_time_s",
)
"""The fields of a result file and of a sweep row that measure wall time (``[]``: in every
item of a list), each named ``..._wall_time_s`` or ``wall_time_s``; everything else in a
result or a row is deterministic. Each is measured with
:func:`~robot_nav.kernel_clock.work_clock`, so loading or compiling numba kernels is left
out: ``wall_time_s`` is the episode from its reset (after the world build and the first
plan) to its end; ``rasterize_wall_time_s`` the scene's rasterisation;
``plan.search_wall_time_s`` the first plan's search; ``planning_wall_time_s`` a plan's
search, post-processing and smoothing."""


def _plain(value: Any) -> Any:
    """``value`` with its tuples as lists and its typed parts as their JSON objects (what
    JSON writes and reads back)."""
    if isinstance(value, CollisionRecord | NavigationRecord):
        return value.to_dict()
    if isinstance(value, tuple):
        return [_plain(item) for item in value]
    return value


def _tuple(value: Any) -> Any:
    """``value`` with its lists as tuples (a frozen record's copy of JSON)."""
    if isinstance(value, list):
        return tuple(_tuple(item) for item in value)
    return value


def write_json(path: str | Path, document: Mapping[str, Any]) -> Path:
    """Write ``document`` to ``path`` as every robot_nav JSON file is written (indented by
    two, a newline at the end). Returns the path."""
    out = Path(path)
    out.write_text(json.dumps(document, indent=2) + "\n")
    return out


# ---------------------------------------------------------------------------- a run


@dataclass(frozen=True)
class RunRecord:
    """A finished run as its result file holds it (lengths in metres, times in seconds,
    angles in radians). ``collisions`` and ``navigation`` are typed
    (:mod:`robot_nav.record_parts`; their JSON objects are turned into them), ``plan``,
    ``controller_stops`` and ``people`` the JSON objects of those parts; ``path_m`` is
    the path the controller followed, ``scans`` the number of lidar scans written beside
    the file."""

    scenario: str
    outcome: str | None
    expected: str
    arrival_time_s: float | None
    sim_time_s: float
    wall_time_s: float
    collisions: tuple[CollisionRecord, ...]
    plan: Json | None
    distance_travelled_m: float
    min_clearance_m: float | None
    final_pose: tuple[float, float, float]
    error: str | None
    scene: str
    robot: str
    start: tuple[float, float, float]
    goal: tuple[float, float]
    footprint_radius_m: float
    inflation_radius_m: float
    rasterize_wall_time_s: float
    path_m: tuple[tuple[float, float], ...] = ()
    controller_stops: tuple[Json, ...] = ()
    navigation: NavigationRecord = field(default_factory=NavigationRecord)
    scans: int = 0
    overrides: tuple[str, ...] = ()
    people: Json | None = None
    """With people: the social metrics and every contact (None without people)."""
    barn_score: float | None = None
    """The BARN score, where the scenario names ``barn_score`` (None: not written)."""
    localization: Json | None = None
    """The estimate's errors, where the robot did not know its true pose (None: not written)."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "collisions", collision_records(self.collisions))
        object.__setattr__(self, "navigation", navigation_record(self.navigation) or NavigationRecord())

    @property
    def passed(self) -> bool:
        """True when the outcome is the one the scenario expects."""
        return self.outcome == self.expected

    def to_dict(self) -> Json:
        """The result file's content (``people`` only for a run with people,
        ``barn_score`` only where the scenario names it)."""
        document = {
            "scenario": self.scenario,
            "outcome": self.outcome,
            "expected": self.expected,
            "passed": self.passed,
            "arrival_time_s": self.arrival_time_s,
            "sim_time_s": self.sim_time_s,
            "wall_time_s": self.wall_time_s,
            "collisions": [collision.to_dict() for collision in self.collisions],
            "plan": self.plan,
            "distance_travelled_m": self.distance_travelled_m,
            "min_clearance_m": self.min_clearance_m,
            "final_pose": list(self.final_pose),
            "error": self.error,
            "scene": self.scene,
            "robot": self.robot,
            "start": list(self.start),
            "goal": list(self.goal),
            "footprint_radius_m": self.footprint_radius_m,
            "inflation_radius_m": self.inflation_radius_m,
            "rasterize_wall_time_s": self.rasterize_wall_time_s,
            "path_m": _plain(self.path_m),
            "controller_stops": list(self.controller_stops),
            "navigation": self.navigation.to_dict(),
            "scans": self.scans,
            "overrides": list(self.overrides),
        }
        if self.people is not None:
            document["people"] = self.people
        if self.barn_score is not None:
            document["barn_score"] = self.barn_score
        if self.localization is not None:
            document["localization"] = self.localization
        return document

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> RunRecord:
        """The record of a result file's content (``final_pose`` a list or, as files
        written before it was one, an object). Raises ParameterError naming the first
        field the document lacks."""
        missing = next((f.name for f in fields(cls) if f.name not in document and _required(f)), None)
        if missing is not None:
            raise ParameterError(f"a result file has no '{missing}'")
        pose = document["final_pose"]
        if isinstance(pose, Mapping):
            pose = [pose["x_m"], pose["y_m"], pose["yaw_rad"]]
        values = {f.name: _tuple(document[f.name]) for f in fields(cls) if f.name in document}
        return cls(**{**values, "final_pose": tuple(pose)})


def _required(item: Any) -> bool:
    return item.default is MISSING and item.default_factory is MISSING


def load_record(path: str | Path) -> RunRecord:
    """The record of the result file at ``path``. Raises ParameterError for a file that
    is not one (OSError when it cannot be read)."""
    try:
        document = json.loads(Path(path).read_text())
    except json.JSONDecodeError:
        raise ParameterError(f"{path} is not JSON") from None
    if not isinstance(document, dict):
        raise ParameterError(f"{path} is not a result file (a JSON object)")
    return RunRecord.from_dict(document)


# ---------------------------------------------------------------------------- a sweep task

ROW_KEYS = (
    "task",
    "seed",
    "config",
    "scenario",
    "start",
    "goal",
    "outcome",
    "arrival_time_s",
    "sim_time_s",
    "wall_time_s",
    "collisions",
    "distance_travelled_m",
    "shortest_path_m",
    "spl",
    "path_ratio",
    "min_clearance_m",
    "plan",
    "error",
    "controller_stops",
    "navigation",
    "final_pose",
    "trajectory_xy",
)
"""The keys every sweep row holds, in the order the runner writes them; after them, where
they apply: ``world`` (a sweep over many worlds), ``people``, ``localization`` (a robot
that saw an estimate), then ``difficulty``,
``barn_score`` and, in a generated world, ``rooms_crossed`` and ``doors_crossed``."""

ROW_PLAN_KEYS = ("nodes", "search_wall_time_s", "length_m")
"""What a row keeps of its run's first plan."""


@dataclass(frozen=True)
class SweepRow:
    """One task of a sweep: its run's fields and the task's keys. ``key_order`` are the
    keys the row holds, in file order (a row read from an older file may lack some: their
    attributes are then None or empty); ``extra`` holds keys this version does not know,
    kept as read. Code reads the attributes; ``row["outcome"]``, ``"people" in row`` and
    ``row.get(key)`` still read a row as the dict rows were before they were records."""

    task: int | None = None
    seed: int | None = None
    config: str | None = None
    scenario: str | None = None
    start: tuple[float, ...] = ()
    goal: tuple[float, ...] = ()
    outcome: str | None = None
    arrival_time_s: float | None = None
    sim_time_s: float | None = None
    wall_time_s: float | None = None
    collisions: tuple[CollisionRecord, ...] = ()
    distance_travelled_m: float | None = None
    shortest_path_m: float | None = None
    spl: float | None = None
    path_ratio: float | None = None
    min_clearance_m: float | None = None
    plan: Json | None = None
    error: str | None = None
    controller_stops: tuple[Json, ...] = ()
    navigation: NavigationRecord | None = None
    final_pose: tuple[float, ...] = ()
    trajectory_xy: tuple[tuple[float, ...], ...] = ()
    world: int | None = None
    people: Json | None = None
    localization: Json | None = None
    difficulty: Json | None = None
    barn_score: float | None = None
    rooms_crossed: tuple[str, ...] | None = None
    doors_crossed: tuple[Any, ...] | None = None
    key_order: tuple[str, ...] = ROW_KEYS
    extra: Json = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "collisions", collision_records(self.collisions))
        object.__setattr__(self, "navigation", navigation_record(self.navigation))

    @property
    def reached(self) -> bool:
        """The task reached its goal."""
        return self.outcome == "reached"

    def has(self, key: str) -> bool:
        """Whether the row holds ``key``."""
        return key in self.key_order

    def __contains__(self, key: object) -> bool:
        return key in self.key_order

    def __getitem__(self, key: str) -> Any:
        """The value of ``key`` as the row's JSON object holds it. Raises KeyError for a
        key the row lacks."""
        if key not in self.key_order:
            raise KeyError(key)
        return _plain(getattr(self, key)) if key in _ROW_FIELDS else self.extra[key]

    def get(self, key: str, default: Any = None) -> Any:
        """``row[key]``, or ``default`` for a key the row lacks."""
        return self[key] if key in self.key_order else default

    def require(self, index: int, keys: Iterable[str]) -> None:
        """Raises ParameterError (``sweep row 3 has no 'spl'``) for the first of ``keys``
        the row lacks; ``index`` numbers the row in the message."""
        missing = next((key for key in keys if key not in self.key_order), None)
        if missing is not None:
            raise ParameterError(f"sweep row {index} has no '{missing}'")

    def to_dict(self) -> Json:
        """The results.jsonl line's object: the keys of :attr:`key_order`, in that order."""
        return {key: self[key] for key in self.key_order}

    def to_json(self) -> str:
        """The results.jsonl line (without its newline)."""
        return json.dumps(self.to_dict())

    def with_keys(self, **values: Any) -> SweepRow:
        """This row with ``values`` set, each key added after the row's keys if new."""
        order = self.key_order + tuple(key for key in values if key not in self.key_order)
        return replace(self, key_order=order, **{key: _tuple(value) for key, value in values.items()})

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SweepRow:
        """The row of a results.jsonl line's object (every key kept; none required)."""
        known = set(_ROW_FIELDS)
        values = {key: _tuple(value) for key, value in data.items() if key in known}
        extra = {key: value for key, value in data.items() if key not in known}
        return cls(**values, key_order=tuple(data), extra=extra)


_ROW_FIELDS = frozenset(f.name for f in fields(SweepRow) if f.name not in ("key_order", "extra"))


def task_row(
    record: RunRecord,
    task: int,
    seed: int,
    config: str,
    trajectory_xy: Sequence[Sequence[float]],
    shortest_path_m: float | None,
    spl: float,
) -> SweepRow:
    """The row of a sweep task whose run left ``record``: the task's keys, the run's
    fields from the record, the first plan's :data:`ROW_PLAN_KEYS`, and the path ratio
    (travelled over shortest, for a reached task with a shortest path)."""
    reached = record.outcome == "reached"
    travelled_m = record.distance_travelled_m
    plan = record.plan
    return SweepRow(
        task=task,
        seed=seed,
        config=config,
        scenario=record.scenario,
        start=record.start,
        goal=record.goal,
        outcome=record.outcome,
        arrival_time_s=record.arrival_time_s,
        sim_time_s=record.sim_time_s,
        wall_time_s=record.wall_time_s,
        collisions=record.collisions,
        distance_travelled_m=travelled_m,
        shortest_path_m=shortest_path_m,
        spl=spl,
        path_ratio=travelled_m / shortest_path_m if reached and shortest_path_m else None,
        min_clearance_m=record.min_clearance_m,
        plan=None if plan is None else {key: plan[key] for key in ROW_PLAN_KEYS},
        error=record.error,
        controller_stops=record.controller_stops,
        navigation=record.navigation,
        final_pose=record.final_pose,
        trajectory_xy=_tuple([list(point) for point in trajectory_xy]),
    )


def sweep_rows(rows: Iterable[SweepRow | Mapping[str, Any]]) -> list[SweepRow]:
    """``rows`` as :class:`SweepRow` (a mapping read as a results.jsonl line's object)."""
    return [row if isinstance(row, SweepRow) else SweepRow.from_dict(row) for row in rows]


# ---------------------------------------------------------------------------- comparing runs


def without_wall_clock(result: Mapping[str, object] | RunRecord | SweepRow) -> dict[str, object]:
    """A result's or a row's JSON object with the wall-clock fields
    (:data:`WALL_CLOCK_FIELDS`) removed, for comparing runs."""
    document = result.to_dict() if isinstance(result, RunRecord | SweepRow) else result
    copy = json.loads(json.dumps(document))
    for dotted in WALL_CLOCK_FIELDS:
        _drop(copy, dotted.split("."))
    return copy


def _drop(holder: object, keys: list[str]) -> None:
    """Remove the field at ``keys`` (a ``[]`` suffix descends into every list item)."""
    if not isinstance(holder, dict) or not keys:
        return
    key, rest = keys[0], keys[1:]
    if not rest:
        holder.pop(key, None)
        return
    if key.endswith("[]"):
        for item in holder.get(key[:-2]) or []:
            _drop(item, rest)
    else:
        _drop(holder.get(key), rest)
