"""Scenario files: what to run, read from YAML into the settings of :mod:`robot_nav.settings`
with strict validation, one line naming the file and the key for every mistake.

The format (every key but ``scene``, ``start`` and ``goal`` is optional)::

    name: apartment_kitchen_to_bedroom   # default: the file name without suffix
    scene: ../assets/scenes/apartment.xml # MJCF, relative to this file, or builtin:scenes/apartment.xml
    robot: ../assets/robots/diffbot.xml   # default: the built-in diffbot, builtin:robots/diffbot.xml
    start: [1.0, 1.5, 0.0]                # x, y (m), yaw (rad)
    goal: [8.0, 6.5]                      # x, y (m)
    grid: {resolution: 0.05, margin: 0.1, border: 0.5}  # m per cell; m added to the footprint
    costmap: {inflation_radius: 0.6, cost_scaling_factor: 5.0}
    planner: {method: improved_astar, heuristic: line_euclidean, increment_limit: 0.5,
              cost_weight: 3.0, smooth: true, shortcut_max_cost: 100}
    smoother: {min_turn_radius: 0.4, max_turn_radius: 1.5}  # or {enabled: false}
    controller: {type: regulated_pure_pursuit, desired_linear_vel: 0.5, goal_tolerance: 0.15}
    navigation: {mode: replanning, replan_rate: 1.0, max_recoveries: 6}  # or {mode: static}
    sensors: {lidar: {rays: 360, fov: 6.283, range_min: 0.12, range_max: 12.0, rate: 10,
                      noise_std: 0.01, seed: 0, site: lidar}}  # or {lidar: {enabled: false}}
    unmapped: {count: 5, size: [0.3, 0.6], seed: 3}  # boxes left off the map
    people: {crowd: {count: 6, seed: 2, speed: [0.8, 1.4], reacts_to_robot: true},
             patrols: [{waypoints: [[2.0, 1.0], [8.0, 1.0]], speed: 1.0}]}  # robot_nav.people
    limits: {time: 120, control_rate: 20}  # sim seconds, Hz
    stop_on_collision: true
    crowd_seed: [2, 0, 17]                # the crowd's seed (default people.crowd.seed)
    expect: reached                       # reached | collision | timeout | no_path

``crowd_seed`` is a seed, or a seed sequence's entropy and spawn key as a list: a sweep
seeds task ``i`` of world ``w``'s crowd ``[people.crowd.seed, w, i]``, and a task exported
with ``robot-nav sweep --export-task`` carries its seed so.

``robot`` is a file whose parts have the built-in robot's names, or a mapping that
names them: ``{file, base, left_wheel, right_wheel, left_actuator, right_actuator,
motor_kv, footprint, footprint_padding}`` (:class:`~robot_nav.robot.spec.RobotSpec`;
``motor_kv`` only for wheels driven by motor actuators; ``footprint`` and
``footprint_padding`` as in Nav2, :mod:`robot_nav.robot.footprint`).

``planner`` takes ``method`` (a bundled planner, an installed plugin's name or an import
string ``package.module:attr``, see :mod:`robot_nav.plugins`), ``smooth`` and
``shortcut_max_cost`` (the node optimisation, whatever the method), and the keys of that
method's params type (:class:`~robot_nav.planning.PlannerEntry`); ``controller`` takes
``type`` (likewise), ``goal_tolerance`` and the keys of that controller's params type
(Nav2's names for ``regulated_pure_pursuit``, see
:class:`~robot_nav.control.RegulatedPurePursuitParams`); ``smoother`` the keys of
:class:`~robot_nav.planning.smoothing.SmootherParams` plus ``enabled``. A value is read
as its field's type (a number, a whole number, true/false, a string, a list), so a
plugin's keys are checked like the bundled ones.

``--set KEY=VALUE`` overrides (:func:`apply_overrides`) change the parsed document
before it is validated, as editing the file would.
"""

from __future__ import annotations

import difflib
import math
import types
import typing
from collections.abc import Mapping, Sequence
from enum import Enum
from pathlib import Path
from typing import Any

import yaml

from robot_nav.assets import BUILTIN_PREFIX, builtin_path
from robot_nav.control.registry import ControllerConfig, controller_entry
from robot_nav.costmap.layers import ObstacleLayerParams
from robot_nav.costmap.people_layer import PeopleLayerParams
from robot_nav.errors import ParameterError, PluginError, ScenarioError, SceneError, UnknownName
from robot_nav.geometry import Pose2D
from robot_nav.navigation.params import NavigationParams
from robot_nav.outcomes import EXPECTABLE, Outcome
from robot_nav.people.settings import people_from_dict
from robot_nav.planning.registry import DEFAULT_PLANNER, PlannerConfig, planner_entry
from robot_nav.planning.smoothing import SmootherParams
from robot_nav.plugins import params_keys
from robot_nav.robot.footprint import FootprintError
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import LidarParams
from robot_nav.settings import (
    CostmapSettings,
    EpisodeSettings,
    GridSettings,
    Scenario,
    UnmappedSettings,
    WorldSettings,
)

_TOP_KEYS = (
    "name",
    "scene",
    "robot",
    "start",
    "goal",
    "grid",
    "costmap",
    "planner",
    "smoother",
    "controller",
    "limits",
    "stop_on_collision",
    "navigation",
    "sensors",
    "unmapped",
    "people",
    "crowd_seed",
    "expect",
)
_PLANNER_KEYS = {"method", "smooth", "shortcut_max_cost"}
"""The ``planner`` keys of the node optimisation, whatever the method."""
_LIMIT_KEYS = {"time", "control_rate"}
_ROBOT_KEYS = {"file", "motor_kv", "footprint", "footprint_padding", *RobotSpec.NAME_KEYS}
SHARED_KEYS = set(_TOP_KEYS) - {"name", "start", "goal", "crowd_seed", "expect"}
"""The keys a scenario and a sweep file share (every key but the task and its verdict)."""
DID_YOU_MEAN_CUTOFF = 0.6
"""How close (difflib's ratio) an unknown key must be to a known one to be suggested."""


class DocumentReader:
    """Typed access to a scenario document that names the file and key in every error."""

    def __init__(self, path: Path | None) -> None:
        self.label = str(path) if path is not None else "<scenario>"
        self.folder = path.parent if path is not None else Path.cwd()

    def fail(self, key: str, problem: str) -> ScenarioError:
        """The error for ``key``."""
        return ScenarioError(f"{self.label}: key '{key}': {problem}")

    def mapping(
        self, value: Any, key: str, allowed: Sequence[str] | Mapping[str, str] | set[str]
    ) -> dict[str, Any]:
        """``value`` as a mapping whose keys are all ``allowed`` (None: empty)."""
        if value is None:
            return {}
        if not isinstance(value, dict):
            raise self.fail(key, f"expected a mapping with keys {sorted(allowed)}, got {value!r}")
        for name in value:
            if name not in allowed:
                close = difflib.get_close_matches(str(name), list(allowed), n=1, cutoff=DID_YOU_MEAN_CUTOFF)
                hint = f"did you mean {close[0]!r}? " if close else ""
                raise self.fail(
                    f"{key}.{name}" if key else str(name),
                    f"unknown key; {hint}allowed keys are {', '.join(sorted(allowed))}",
                )
        return value

    def number(self, value: Any, key: str, positive: bool = False) -> float:
        """A finite number (positive, when asked)."""
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(key, f"expected a number, got {value!r}")
        if positive and value <= 0:
            raise self.fail(key, f"must be positive, got {value}")
        return float(value)

    def vector(self, value: Any, key: str, length: int, meaning: str) -> list[float]:
        """A list of ``length`` numbers."""
        if not isinstance(value, list) or len(value) != length:
            raise self.fail(key, f"expected [{meaning}], got {value!r}")
        return [self.number(v, key) for v in value]

    def whole(self, value: Any, key: str, minimum: int | None = None) -> int:
        """A whole number (at least ``minimum``, when given)."""
        if isinstance(value, bool) or not isinstance(value, int) or (minimum is not None and value < minimum):
            at_least = f" >= {minimum}" if minimum is not None else ""
            raise self.fail(key, f"expected a whole number{at_least}, got {value!r}")
        return value

    def boolean(self, value: Any, key: str) -> bool:
        """true or false."""
        if not isinstance(value, bool):
            raise self.fail(key, f"expected true or false, got {value!r}")
        return value

    def string(self, value: Any, key: str) -> str:
        """A non-empty string."""
        if not isinstance(value, str) or not value:
            raise self.fail(key, f"expected a non-empty string, got {value!r}")
        return value

    def file(self, value: Any, key: str) -> Path:
        """An existing file, relative to the document's folder, or a ``builtin:`` asset."""
        if not isinstance(value, str) or not value:
            raise self.fail(key, f"expected a file path, got {value!r}")
        if value.startswith(BUILTIN_PREFIX):  # a file robot_nav ships: builtin:scenes/office.xml
            try:
                return builtin_path(value)
            except SceneError as exc:
                raise self.fail(key, str(exc)) from None
        path = (self.folder / value).resolve()
        if not path.is_file():
            raise self.fail(key, f"file {path} not found (relative paths are relative to the scenario file)")
        return path

    def typed(self, value: Any, hint: Any, key: str) -> Any:
        """``value`` read as a field of type ``hint`` (a number, a whole number, a flag, a
        string, an enum, a path, a list or tuple of those, or any of them or None); a value
        of a type this cannot check is passed on for the field's own check."""
        origin, args = typing.get_origin(hint), typing.get_args(hint)
        if origin in (typing.Union, types.UnionType) and type(None) in args:
            others = [arg for arg in args if arg is not type(None)]
            return None if value is None else self.typed(value, others[0] if len(others) == 1 else Any, key)
        if hint is bool:
            return self.boolean(value, key)
        if hint is int:
            return self.whole(value, key)
        if hint is float:
            return self.number(value, key)
        if hint is str:
            return self.string(value, key)
        if hint is Path:
            return self.file(value, key)
        if isinstance(hint, type) and issubclass(hint, Enum):
            try:
                return hint(value)
            except ValueError:
                choices = ", ".join(str(member.value) for member in hint)
                raise self.fail(key, f"expected one of {choices}, got {value!r}") from None
        if origin in (tuple, list):
            if not isinstance(value, list):
                raise self.fail(key, f"expected a list, got {value!r}")
            item = args[0] if args else Any
            items = [self.typed(v, item, key) for v in value]
            return tuple(items) if origin is tuple else items
        return value

    def build(self, cls: type, prefix: str, **values: Any) -> Any:
        """``cls(**values)``, a ParameterError from its checks turned into the error of
        its key (``prefix`` and the error's key, or ``prefix`` alone)."""
        try:
            return cls(**values)
        except ParameterError as exc:
            key = exc.key if exc.key and "." in exc.key else ".".join(filter(None, (prefix, exc.key)))
            raise self.fail(key or prefix or cls.__name__, str(exc)) from None

    def params(
        self,
        doc: Mapping[str, Any],
        section: str,
        params_type: type,
        skip: set[str] = frozenset(),
        extra_keys: Mapping[str, str] | None = None,
    ) -> Any:
        """A params dataclass from a section's keys (its ``KEYS`` mapping, or its field
        names, plus ``extra_keys``), each value read as its field's type, the
        dataclass's defaults elsewhere; keys in ``skip`` belong to the section but not to
        the params."""
        keys = {**params_keys(params_type), **(extra_keys or {})}
        hints = typing.get_type_hints(params_type)
        self.mapping(dict(doc), section, [*keys, *skip])
        values = {
            keys[key]: self.typed(value, hints[keys[key]], f"{section}.{key}")
            for key, value in doc.items()
            if key not in skip
        }
        return self.build(params_type, section, **values)


def _entry_for(reader: DocumentReader, key: str, find: Any, name: Any) -> Any:
    """The plugin entry ``find(name)``, its errors as the error of ``key``."""
    if not isinstance(name, str) or not name:
        raise reader.fail(key, f"expected a name, got {name!r}")
    try:
        return find(name)
    except (UnknownName, PluginError) as exc:
        raise reader.fail(key, str(exc)) from None


def _planner(reader: DocumentReader, raw: Any) -> dict[str, Any]:
    """The EpisodeSettings fields the ``planner`` section sets."""
    if raw is not None and not isinstance(raw, dict):
        raise reader.fail("planner", f"expected a mapping, got {raw!r}")
    doc = dict(raw or {})
    method = doc.get("method", DEFAULT_PLANNER)
    entry = _entry_for(reader, "planner.method", planner_entry, method)
    values: dict[str, Any] = {
        "planner": PlannerConfig(method, reader.params(doc, "planner", entry.params_type, _PLANNER_KEYS))
    }
    if "smooth" in doc:
        values["smooth"] = reader.boolean(doc["smooth"], "planner.smooth")
    if "shortcut_max_cost" in doc:
        cost = doc["shortcut_max_cost"]
        values["shortcut_max_cost"] = (
            None if cost is None else reader.whole(cost, "planner.shortcut_max_cost")
        )
    return values


def _controller(reader: DocumentReader, raw: Any) -> dict[str, Any]:
    """The EpisodeSettings fields the ``controller`` section sets."""
    if raw is not None and not isinstance(raw, dict):
        raise reader.fail("controller", f"expected a mapping, got {raw!r}")
    doc = dict(raw or {})
    kind = doc.get("type", ControllerConfig().type)
    entry = _entry_for(reader, "controller.type", controller_entry, kind)
    params = reader.params(doc, "controller", entry.params_type, {"type", "goal_tolerance"})
    values: dict[str, Any] = {"controller": ControllerConfig(kind, params)}
    if "goal_tolerance" in doc:
        values["goal_tolerance_m"] = reader.number(doc["goal_tolerance"], "controller.goal_tolerance")
    return values


def _costmap(reader: DocumentReader, raw: Any) -> CostmapSettings:
    keys = [*CostmapSettings.KEYS, *ObstacleLayerParams.KEYS, *PeopleLayerParams.KEYS]
    doc = reader.mapping(raw, "costmap", keys)
    layer = {key: value for key, value in doc.items() if key in ObstacleLayerParams.KEYS}
    people = {key: value for key, value in doc.items() if key in PeopleLayerParams.KEYS}
    values: dict[str, Any] = {
        CostmapSettings.KEYS[key]: reader.number(value, f"costmap.{key}")
        for key, value in doc.items()
        if key in CostmapSettings.KEYS
    }
    values["obstacle_layer"] = reader.params(layer, "costmap", ObstacleLayerParams)
    values["people_layer"] = reader.params(people, "costmap", PeopleLayerParams)
    return reader.build(CostmapSettings, "", **values)


def _smoother(reader: DocumentReader, raw: Any) -> SmootherParams | None:
    doc = reader.mapping(raw, "smoother", [*SmootherParams.KEYS, "enabled"])
    if "enabled" in doc and not reader.boolean(doc["enabled"], "smoother.enabled"):
        return None
    return reader.params(doc, "smoother", SmootherParams, {"enabled"})


def _lidar(reader: DocumentReader, raw: Any) -> LidarParams:
    sensors = reader.mapping(raw, "sensors", {"lidar"})
    doc = reader.mapping(sensors.get("lidar"), "sensors.lidar", LidarParams.KEYS)
    return reader.params(doc, "sensors.lidar", LidarParams)


def _navigation(reader: DocumentReader, raw: Any) -> NavigationParams:
    doc = reader.mapping(raw, "navigation", [*NavigationParams.KEYS, "mode"])
    return reader.params(doc, "navigation", NavigationParams, extra_keys={"mode": "mode"})


def _unmapped(reader: DocumentReader, raw: Any) -> UnmappedSettings | None:
    if raw is None:
        return None
    doc = reader.mapping(raw, "unmapped", {"count", "size", "seed"})
    if "count" not in doc:
        raise reader.fail("unmapped.count", "missing; say how many boxes to scatter")
    values: dict[str, Any] = {"count": reader.whole(doc["count"], "unmapped.count")}
    if "size" in doc:
        values["size_m"] = tuple(
            reader.vector(doc["size"], "unmapped.size", 2, "smallest, largest side in metres")
        )
    if "seed" in doc:
        values["seed"] = reader.whole(doc["seed"], "unmapped.seed")
    return reader.build(UnmappedSettings, "", **values)


def _robot(reader: DocumentReader, raw: Any) -> RobotSpec:
    """``robot``: a file (the built-in robot's part names), or a mapping naming the parts."""
    if raw is None:
        return RobotSpec()
    if isinstance(raw, str):
        return RobotSpec(file=reader.file(raw, "robot"))
    doc = reader.mapping(raw, "robot", _ROBOT_KEYS)
    names = {}
    for key in RobotSpec.NAME_KEYS:
        if key in doc:
            if not isinstance(doc[key], str) or not doc[key]:
                raise reader.fail(f"robot.{key}", f"expected a name in the robot file, got {doc[key]!r}")
            names[key] = doc[key]
    try:
        return _robot_spec(reader, doc, names)
    except FootprintError as exc:
        raise reader.fail(exc.key or "robot.footprint", exc.problem) from None


def _robot_spec(reader: DocumentReader, doc: dict[str, Any], names: dict[str, str]) -> RobotSpec:
    """The robot's spec from its checked mapping ``doc`` and part ``names``."""
    return RobotSpec(
        file=reader.file(doc["file"], "robot.file") if "file" in doc else None,
        motor_kv=reader.number(doc["motor_kv"], "robot.motor_kv", positive=True)
        if "motor_kv" in doc
        else None,
        footprint=_footprint(doc["footprint"]) if "footprint" in doc else None,
        footprint_padding_m=reader.number(doc["footprint_padding"], "robot.footprint_padding")
        if "footprint_padding" in doc
        else 0.0,
        **names,
    )


def _footprint(raw: Any) -> tuple[tuple[float, float], ...]:
    """``robot.footprint``: [[x, y], ...] (checked by :class:`RobotSpec`); anything else
    is handed on as it is, for the footprint's own one-line error."""
    if isinstance(raw, list):
        return tuple(tuple(point) if isinstance(point, list) else point for point in raw)
    return raw


def read_settings(
    reader: DocumentReader, doc: dict[str, Any], scene: Path | None = None
) -> tuple[WorldSettings, EpisodeSettings]:
    """Validate the keys scenarios and sweeps share (``scene``, when given, stands for the
    document's own: a sweep over many worlds has none). Raises ScenarioError naming the
    key."""
    if scene is None and "scene" not in doc:
        raise reader.fail("scene", "missing; it is required")
    grid_doc = reader.mapping(doc.get("grid"), "grid", GridSettings.KEYS)
    limits = reader.mapping(doc.get("limits"), "limits", _LIMIT_KEYS)
    world_values: dict[str, Any] = {
        "scene": reader.file(doc["scene"], "scene") if scene is None else scene,
        "robot": _robot(reader, doc.get("robot")),
        "grid": reader.params(grid_doc, "grid", GridSettings),
        "costmap": _costmap(reader, doc.get("costmap")),
        "lidar": _lidar(reader, doc.get("sensors")),
        "unmapped": _unmapped(reader, doc.get("unmapped")),
        "people": people_from_dict(doc["people"], reader.fail) if doc.get("people") is not None else None,
    }
    if "control_rate" in limits:
        world_values["control_rate_hz"] = reader.number(limits["control_rate"], "limits.control_rate")
    episode_values: dict[str, Any] = {
        **_planner(reader, doc.get("planner")),
        **_controller(reader, doc.get("controller")),
        "smoother": _smoother(reader, doc.get("smoother")),
        "navigation": _navigation(reader, doc.get("navigation")),
    }
    if "time" in limits:
        episode_values["time_limit_s"] = reader.number(limits["time"], "limits.time")
    if "stop_on_collision" in doc:
        episode_values["stop_on_collision"] = reader.boolean(doc["stop_on_collision"], "stop_on_collision")
    return reader.build(WorldSettings, "", **world_values), reader.build(
        EpisodeSettings, "", **episode_values
    )


def read_name(reader: DocumentReader, doc: dict[str, Any], source: Path | None, fallback: str) -> str:
    """The document's ``name``, else the file name without suffix, else ``fallback``."""
    name = doc.get("name", source.stem if source is not None else fallback)
    if not isinstance(name, str) or not name:
        raise reader.fail("name", f"expected a non-empty string, got {name!r}")
    return name


def scenario_from_dict(doc: Any, source: Path | None = None, overrides: Sequence[str] = ()) -> Scenario:
    """Validate a parsed scenario document (read with the ``--set`` ``overrides``, which
    the scenario records). Raises ScenarioError naming the key."""
    reader = DocumentReader(source)
    if isinstance(doc, dict) and "tasks" in doc:
        raise ScenarioError(
            f"{reader.label}: this is a sweep file (it has 'tasks'): run it with robot-nav sweep"
        )
    doc = reader.mapping(doc, "", _TOP_KEYS)
    for required in ("scene", "start", "goal"):
        if required not in doc:
            raise reader.fail(required, "missing; it is required")
    name = read_name(reader, doc, source, "scenario")
    start = reader.vector(doc["start"], "start", 3, "x, y, yaw in metres and radians")
    goal = reader.vector(doc["goal"], "goal", 2, "x, y in metres")
    world, episode = read_settings(reader, doc)
    crowd_seed = _crowd_seed(reader, doc.get("crowd_seed"))
    if crowd_seed is not None and (world.people is None or world.people.crowd is None):
        raise reader.fail("crowd_seed", "the scenario has no crowd (people.crowd) to seed; remove the key")
    expect = doc.get("expect", Outcome.REACHED.value)
    if expect not in EXPECTABLE:
        raise reader.fail("expect", f"expected one of {', '.join(EXPECTABLE)}, got {expect!r}")
    return Scenario(
        name=name,
        source=source,
        world=world,
        start=Pose2D(*start),
        goal_xy_m=(goal[0], goal[1]),
        episode=episode,
        expect=Outcome(expect),
        overrides=tuple(overrides),
        crowd_seed=crowd_seed,
    )


def _crowd_seed(reader: DocumentReader, raw: Any) -> int | tuple[int, ...] | None:
    """``crowd_seed``: a whole number, or a list of them (entropy, then spawn key)."""
    if raw is None:
        return None
    if isinstance(raw, list):
        if not raw:
            raise reader.fail("crowd_seed", "expected a seed or [seed, spawn key...], got []")
        return tuple(reader.whole(value, "crowd_seed", 0) for value in raw)
    return reader.whole(raw, "crowd_seed", 0)


def apply_overrides(doc: Any, overrides: Sequence[str], label: str) -> Any:
    """The parsed document with each ``KEY=VALUE`` of ``overrides`` set (a dotted KEY
    reaches into mappings, creating those missing; VALUE is read as YAML), as editing the
    file ``label`` would. Raises ScenarioError for an override that is not KEY=VALUE or
    that reaches through a key whose value is no mapping."""
    if not overrides:
        return doc
    document = dict(doc) if isinstance(doc, dict) else {}
    for override in overrides:
        dotted, equals, text = override.partition("=")
        keys = dotted.strip().split(".")
        if not equals or not all(keys):
            raise ScenarioError(
                f"--set {override!r}: expected KEY=VALUE with a dotted KEY, "
                "e.g. controller.desired_linear_vel=0.8"
            )
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise ScenarioError(f"--set {override!r}: the value is not valid YAML ({exc})") from None
        holder = document
        for depth, key in enumerate(keys[:-1]):
            inner = holder.get(key)
            if inner is None:
                inner = {}
            elif not isinstance(inner, dict):
                reached = ".".join(keys[: depth + 1])
                raise ScenarioError(
                    f"{label}: --set {override!r}: key '{reached}' holds {inner!r}, not a mapping"
                )
            holder[key] = inner = dict(inner)
            holder = inner
        holder[keys[-1]] = value
    return document


def load_document(path: str | Path) -> tuple[Path, Any]:
    """Read a YAML file: its absolute path and parsed content. Raises ScenarioError."""
    path = Path(path).resolve()
    try:
        return path, yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ScenarioError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise ScenarioError(f"{path}: is a folder, not a YAML file") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}, column {mark.column + 1}:" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ScenarioError(f"{path}:{where} not valid YAML: {problem}") from None


def load_scenario(path: str | Path, overrides: Sequence[str] = ()) -> Scenario:
    """Read and validate a scenario file, with the ``--set`` ``overrides`` applied.
    Raises ScenarioError."""
    path, doc = load_document(path)
    return scenario_from_dict(apply_overrides(doc, overrides, str(path)), path, overrides)


def find_scenarios(paths: list[str | Path]) -> list[Path]:
    """Scenario files named directly or found (``*.yaml``, ``*.yml``, sorted) in folders.
    Raises ScenarioError for a path that does not exist or a folder with none."""
    found: list[Path] = []
    for item in map(Path, paths):
        if item.is_dir():
            files = sorted([*item.glob("*.yaml"), *item.glob("*.yml")])
            if not files:
                raise ScenarioError(f"{item}: folder holds no *.yaml scenario files")
            found.extend(files)
        elif item.is_file():
            found.append(item)
        else:
            raise ScenarioError(f"{item}: no such scenario file or folder")
    return found
