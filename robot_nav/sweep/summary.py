"""A sweep's summary, typed: :class:`SweepSummary` is what ``summary.json`` holds, built
once by :func:`summarise` from the sweep's rows and written by
:func:`robot_nav.sweep.output.write_reports`; the summary table, summary.md and the
comparison's loading read its attributes.

The file's keys are public (docs and scripts read them) and stay as they were when the
summary was a dict: :data:`SUMMARY_KEYS`, in that order, ``people`` only for a sweep among
people and ``world_count``, ``worlds`` and ``worst_worlds`` only for a sweep over many
worlds. :meth:`SweepSummary.from_dict` reads any summary.json, an older one too: every key
may be absent (its attribute is then None), keys this version does not know are kept in
``extra``, and :meth:`SweepSummary.to_dict` writes back the keys it read, in their order.

To add a figure: a field here (with its key in :data:`SUMMARY_KEYS`, where the file should
hold it), its value in :func:`summarise`, and, when it is not a plain JSON value, its
reading in :data:`_READERS`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from typing import Any

from robot_nav.people import SocialSummary
from robot_nav.records import Json
from robot_nav.sweep.settings import SweepExpect


def _finite(value: Any) -> Any:
    """``value`` with non-finite floats as None and tuples as lists (JSON has neither
    infinity nor tuples)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: _finite(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(item) for item in value]
    return value


def _pair(value: Any) -> tuple[float, float] | None:
    return None if value is None else (value[0], value[1])


@dataclass(frozen=True)
class TaskRecipe:
    """How the sweep's tasks were drawn (``tasks:`` of the sweep file)."""

    count: int | None = None
    min_distance_m: float | None = None
    clearance_m: float | None = None
    min_path_ratio: float | None = None
    path_length_m: tuple[float, float] | None = None

    def to_dict(self) -> Json:
        """summary.json's ``task_recipe``."""
        return {f.name: _finite(getattr(self, f.name)) for f in fields(self)}

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> TaskRecipe:
        """The recipe of summary.json's ``task_recipe`` (absent keys None)."""
        values = {f.name: document.get(f.name) for f in fields(cls)}
        return cls(**{**values, "path_length_m": _pair(values["path_length_m"])})


@dataclass(frozen=True)
class ArrivalTimes:
    """Mean, median and 95th percentile of the reached tasks' arrival times, in seconds
    (None when no task reached)."""

    mean: float | None = None
    median: float | None = None
    p95: float | None = None

    def to_dict(self) -> Json:
        """summary.json's ``arrival_time_s``."""
        return {"mean": self.mean, "median": self.median, "p95": self.p95}

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> ArrivalTimes:
        """The times of summary.json's ``arrival_time_s`` (absent keys None)."""
        return cls(document.get("mean"), document.get("median"), document.get("p95"))


@dataclass(frozen=True)
class GroupFigures:
    """The figures of a group of a sweep's tasks (a difficulty tercile, a world): tasks,
    success with its 95 % Wilson interval, mean SPL and mean BARN score (None when no
    task has one)."""

    tasks: int | None = None
    success_rate: float | None = None
    success_ci95: tuple[float, float] | None = None
    spl_mean: float | None = None
    barn_score_mean: float | None = None
    # BARN score aggregates of a group: add fields here (and to_dict writes them)

    def to_dict(self) -> Json:
        """The group's object in summary.json."""
        return {f.name: _finite(getattr(self, f.name)) for f in fields(self)}

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> GroupFigures:
        """The figures of a group's object in summary.json (absent keys None)."""
        values = {f.name: document.get(f.name) for f in fields(cls)}
        return cls(**{**values, "success_ci95": _pair(values["success_ci95"])})


_GROUP_KEYS = frozenset(f.name for f in fields(GroupFigures))


@dataclass(frozen=True)
class WorldFigures:
    """One world of a sweep over many: what the sweep says of the world (``world``, its
    index; ``described``, the rest of its description: scene, seed, floor-plan metrics)
    and the figures of its tasks."""

    world: int
    described: Json
    figures: GroupFigures

    def to_dict(self) -> Json:
        """The world's object in summary.json's ``worlds``: its description, then its
        figures."""
        return {"world": self.world, **_finite(self.described), **self.figures.to_dict()}

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> WorldFigures:
        """The world of an object in summary.json's ``worlds``."""
        described = {k: v for k, v in document.items() if k != "world" and k not in _GROUP_KEYS}
        return cls(int(document["world"]), described, GroupFigures.from_dict(document))


@dataclass(frozen=True)
class NavigationFigures:
    """Replanning over a sweep: the mean replans per task (None for rows without
    navigation records), the recoveries in all and the tasks that needed one."""

    replans_mean: float | None = None
    recoveries: int = 0
    tasks_with_recoveries: int = 0
    planner_latency_mean_s: float | None = None
    """With ``timing``: the mean over tasks of the planner's latencies added up (None, and
    left out of summary.json, without)."""
    controller_latency_mean_s: float | None = None
    """With ``timing``: the mean over tasks of the controller's mean latency."""

    def to_dict(self) -> Json:
        """summary.json's ``navigation`` (the latencies only where the rows have them)."""
        latencies = ("planner_latency_mean_s", "controller_latency_mean_s")
        return {
            f.name: _finite(getattr(self, f.name))
            for f in fields(self)
            if f.name not in latencies or getattr(self, f.name) is not None
        }

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> NavigationFigures:
        """The figures of summary.json's ``navigation``."""
        return cls(**{f.name: document[f.name] for f in fields(cls) if f.name in document})


SUMMARY_KEYS = (
    "sweep",
    "source",
    "scene",
    "robot",
    "stack",
    "overrides",
    "seed",
    "task_recipe",
    "tasks",
    "outcomes",
    "success_rate",
    "success_ci95",
    "collided_tasks",
    "collision_rate",
    "spl_mean",
    "arrival_time_s",
    "path_ratio_median",
    "min_clearance_m",
    "barn_score_mean",
    "by_difficulty",
    "people",
    "localization",
    "world_count",
    "worlds",
    "worst_worlds",
    "navigation",
    "wall_time_s",
    "episodes_run",
    "episodes_per_s",
    "workers",
    "backend",
    "expect",
    "expect_met",
)
"""The keys of summary.json, in the order it holds them."""

OPTIONAL_KEYS = ("people", "localization", "world_count", "worlds", "worst_worlds")
"""The keys summary.json holds only when they apply (their attribute not None)."""


@dataclass(frozen=True)
class SweepSummary:
    """One sweep's summary.json, typed (lengths in metres, times in seconds).

    What ran: ``sweep`` (its name), ``source`` (its file), ``scene``, ``robot``,
    ``stack`` (:func:`robot_nav.settings.stack_description`), ``overrides`` (the ``--set``
    strings), ``seed`` and ``task_recipe``. The figures over every task
    (:class:`robot_nav.sweep.metrics.SweepStats`): ``tasks``, ``outcomes`` (count per
    outcome), ``success_rate`` with ``success_ci95``, ``collided_tasks``,
    ``collision_rate``, ``spl_mean``, ``arrival_time_s``, ``path_ratio_median``,
    ``min_clearance_m``; ``barn_score_mean``; ``by_difficulty`` (figures per difficulty
    tercile, None without difficulty metrics); ``people`` (the social figures of a sweep
    among people); ``localization`` (a sweep whose robot sees an estimate); over many
    worlds ``world_count``, ``worlds`` and ``worst_worlds``;
    ``navigation``; how it ran (``wall_time_s``, ``episodes_run``, ``episodes_per_s``,
    ``workers``, ``backend``) and its verdict (``expect``, ``expect_met``).

    ``key_order``: the keys summary.json holds, in order (None: the ones this version
    writes, :data:`SUMMARY_KEYS` less the :data:`OPTIONAL_KEYS` that are None);
    ``extra``: keys of a file this version does not know, kept as read.
    ``summary["tasks"]``, ``summary.get(key)`` and ``key in summary`` read it as the
    summary.json object.
    """

    sweep: str | None = None
    source: str | None = None
    scene: str | None = None
    robot: str | None = None
    stack: Json | None = None
    overrides: Any = None
    """The ``--set`` strings, a tuple (an older file may hold other JSON, kept as read)."""
    seed: int | None = None
    task_recipe: TaskRecipe | None = None
    tasks: int | None = None
    outcomes: dict[str, int] | None = None
    success_rate: float | None = None
    success_ci95: tuple[float, float] | None = None
    collided_tasks: int | None = None
    collision_rate: float | None = None
    spl_mean: float | None = None
    arrival_time_s: ArrivalTimes | None = None
    path_ratio_median: float | None = None
    min_clearance_m: float | None = None
    barn_score_mean: float | None = None
    # BARN score aggregates over the sweep: add fields here, with their keys in SUMMARY_KEYS
    by_difficulty: dict[str, GroupFigures] | None = None
    people: SocialSummary | None = None
    localization: Json | None = None
    """Over tasks whose robot did not know its true pose: the mean of their RMS and
    largest position errors, the largest of those, and the mean drift per metre."""
    world_count: int | None = None
    worlds: tuple[WorldFigures, ...] | None = None
    worst_worlds: tuple[int, ...] | None = None
    navigation: NavigationFigures | None = None
    wall_time_s: float | None = None
    episodes_run: int | None = None
    episodes_per_s: float | None = None
    workers: int | None = None
    backend: str | None = None
    expect: SweepExpect | None = None
    expect_met: bool | None = None
    key_order: tuple[str, ...] | None = None
    extra: Json = field(default_factory=dict)

    def keys(self) -> tuple[str, ...]:
        """The keys of summary.json, in order."""
        if self.key_order is not None:
            return self.key_order
        return tuple(k for k in SUMMARY_KEYS if k not in OPTIONAL_KEYS or getattr(self, k) is not None)

    def __contains__(self, key: object) -> bool:
        return key in self.keys()

    def __getitem__(self, key: str) -> Any:
        """The value of ``key`` as summary.json holds it. Raises KeyError for a key the
        summary lacks."""
        if key not in self.keys():
            raise KeyError(key)
        return _json_value(getattr(self, key)) if key in _SUMMARY_FIELDS else self.extra[key]

    def get(self, key: str, default: Any = None) -> Any:
        """``summary[key]``, or ``default`` for a key the summary lacks."""
        return self[key] if key in self.keys() else default

    def to_dict(self) -> Json:
        """summary.json's object (non-finite numbers as None)."""
        return {key: self[key] for key in self.keys()}

    def to_json(self) -> str:
        """summary.json's text, as :func:`robot_nav.records.write_json` writes it."""
        return json.dumps(self.to_dict(), indent=2) + "\n"

    @classmethod
    def from_dict(cls, document: Mapping[str, Any]) -> SweepSummary:
        """The summary of summary.json's object (every key optional, unknown ones kept).
        Raises KeyError, TypeError or ValueError for a part of the wrong shape."""
        values = {
            key: _READERS.get(key, _plain)(value) if value is not None else None
            for key, value in document.items()
            if key in _SUMMARY_FIELDS
        }
        extra = {key: value for key, value in document.items() if key not in _SUMMARY_FIELDS}
        return cls(**values, key_order=tuple(document), extra=extra)

    @classmethod
    def from_json(cls, text: str) -> SweepSummary:
        """The summary of summary.json's text. Raises ValueError for text that is not a
        JSON object."""
        document = json.loads(text)
        if not isinstance(document, dict):
            raise ValueError("a sweep summary is a JSON object")
        return cls.from_dict(document)


_SUMMARY_FIELDS = frozenset(f.name for f in fields(SweepSummary) if f.name not in ("key_order", "extra"))


def _json_value(value: Any) -> Any:
    """A summary's attribute as summary.json holds it."""
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if isinstance(value, dict):
        return {key: _json_value(item) for key, item in value.items()}
    if isinstance(value, tuple):
        return [_json_value(item) for item in value]
    return _finite(value)


def _plain(value: Any) -> Any:
    """A JSON value with its lists as tuples."""
    if isinstance(value, list):
        return tuple(_plain(item) for item in value)
    return value


def _social(document: Mapping[str, Any]) -> SocialSummary:
    """summary.json's ``people`` (None, for a figure no task had, and absent keys: nan)."""
    names = [f.name for f in fields(SocialSummary)]
    return SocialSummary(**{n: math.nan if document.get(n) is None else document[n] for n in names})


_READERS: dict[str, Callable[[Any], Any]] = {
    "task_recipe": TaskRecipe.from_dict,
    "outcomes": dict,
    "success_ci95": _pair,
    "arrival_time_s": ArrivalTimes.from_dict,
    "by_difficulty": lambda groups: {name: GroupFigures.from_dict(g) for name, g in groups.items()},
    "people": _social,
    "localization": dict,
    "worlds": lambda worlds: tuple(WorldFigures.from_dict(world) for world in worlds),
    "worst_worlds": lambda worst: tuple(int(index) for index in worst),
    "navigation": NavigationFigures.from_dict,
    "expect": lambda expect: SweepExpect(
        min_success=expect.get("min_success"), max_collisions=expect.get("max_collisions")
    ),
    "stack": dict,
}
"""How summary.json's parts that are not plain JSON values are read."""


def as_summary(summary: SweepSummary | Mapping[str, Any]) -> SweepSummary:
    """``summary``, or the summary of a summary.json object."""
    return summary if isinstance(summary, SweepSummary) else SweepSummary.from_dict(summary)


def summaries(items: Sequence[SweepSummary | Mapping[str, Any]]) -> list[SweepSummary]:
    """``items`` as summaries (each a summary or a summary.json object)."""
    return [as_summary(item) for item in items]
