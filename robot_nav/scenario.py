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
    barn_score: {reference_speed: 2.0, min_factor: 2.0, max_factor: 8.0}  # the result's barn_score
    timing: {planner: {mode: model, fixed: 0.5, per_node: 0.0},  # instant | model | measured
             controller: {mode: model, fixed: 0.05}}  # robot_nav.navigation.timing
    localization: {mode: odometry, encoder_ticks: 4096, gyro: true}  # or ground_truth (default)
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

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from robot_nav.config.documents import apply_overrides, load_document
from robot_nav.config.params import keys_within, yaml_keys
from robot_nav.config.reader import DID_YOU_MEAN_CUTOFF, DocumentReader
from robot_nav.control.registry import ControllerConfig, controller_entry
from robot_nav.costmap.layers import ObstacleLayerParams
from robot_nav.costmap.people_layer import PeopleLayerParams
from robot_nav.errors import PluginError, ScenarioError, UnknownName, field_error, mention
from robot_nav.geometry import Pose2D
from robot_nav.localization.params import LocalizationParams
from robot_nav.metrics.barn_score import BarnScoreParams
from robot_nav.navigation.params import NavigationParams
from robot_nav.navigation.timing import ControllerTimingParams, PlannerTimingParams, TimingSettings
from robot_nav.people.settings import CrowdParams, people_from_dict
from robot_nav.planning.registry import DEFAULT_PLANNER, PlannerConfig, planner_entry
from robot_nav.planning.smoothing import SmootherParams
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

__all__ = [
    "DID_YOU_MEAN_CUTOFF",
    "SHARED_KEYS",
    "DocumentReader",
    "apply_overrides",
    "find_scenarios",
    "load_document",
    "load_scenario",
    "read_name",
    "read_settings",
    "scenario_from_dict",
]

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
    "barn_score",
    "timing",
    "localization",
)
SHARED_KEYS = set(_TOP_KEYS) - {"name", "start", "goal", "crowd_seed", "expect"}
"""The keys a scenario and a sweep file share (every key but the task and its verdict)."""
_SETTINGS = (WorldSettings, EpisodeSettings)
"""The top-level settings whose fields declare dotted keys (``limits.time``)."""


def _keys_within(section: str) -> set[str]:
    """The keys under ``section`` that fields of the top-level settings declare."""
    return keys_within(section, *_SETTINGS)


def _entry_for(reader: DocumentReader, key: str, find: Callable[[str], Any], name: Any) -> Any:
    """The plugin entry ``find(name)``, its errors as the error of ``key``."""
    if not isinstance(name, str) or not name:
        raise reader.fail(key, f"expected a name, got {name!r}")
    try:
        return find(name)
    except (UnknownName, PluginError) as exc:
        raise reader.fail(key, str(exc)) from None


def _planner(reader: DocumentReader, doc: Mapping[str, Any]) -> PlannerConfig:
    """``planner``: a method (a plugin's name) and its params type's keys."""
    section = reader.section(doc, "planner")
    method = section.get("method", DEFAULT_PLANNER)
    entry = _entry_for(reader, "planner.method", planner_entry, method)
    skip = {"method", *_keys_within("planner")}
    return PlannerConfig(method, reader.params(section, "planner", entry.params_type, skip))


def _controller(reader: DocumentReader, doc: Mapping[str, Any]) -> ControllerConfig:
    """``controller``: a type (a plugin's name) and its params type's keys."""
    section = reader.section(doc, "controller")
    kind = section.get("type", ControllerConfig().type)
    entry = _entry_for(reader, "controller.type", controller_entry, kind)
    skip = {"type", *_keys_within("controller")}
    return ControllerConfig(kind, reader.params(section, "controller", entry.params_type, skip))


def _costmap(reader: DocumentReader, raw: Any) -> CostmapSettings:
    """``costmap``: the inflation, obstacle layer and people layer keys, side by side."""
    layers = (CostmapSettings, ObstacleLayerParams, PeopleLayerParams)
    doc = reader.mapping(raw, "costmap", [key for cls in layers for key in yaml_keys(cls)])
    inflation, obstacle, people = (
        reader.params({k: v for k, v in doc.items() if k in yaml_keys(cls)}, "costmap", cls) for cls in layers
    )
    values = {"obstacle_layer": obstacle, "people_layer": people}
    values |= {name: getattr(inflation, name) for name in yaml_keys(CostmapSettings).values()}
    return reader.build(CostmapSettings, "costmap", **values)


def _smoother(reader: DocumentReader, raw: Any) -> SmootherParams | None:
    doc = reader.mapping(raw, "smoother", [*yaml_keys(SmootherParams), "enabled"])
    if "enabled" in doc and not reader.boolean(doc["enabled"], "smoother.enabled"):
        return None
    return reader.params(doc, "smoother", SmootherParams, {"enabled"})


def _lidar(reader: DocumentReader, raw: Any) -> LidarParams:
    sensors = reader.mapping(raw, "sensors", {"lidar"})
    return reader.params(
        reader.mapping(sensors.get("lidar"), "sensors.lidar", yaml_keys(LidarParams)),
        "sensors.lidar",
        LidarParams,
    )


def _unmapped(reader: DocumentReader, raw: Any) -> UnmappedSettings | None:
    if raw is None:
        return None
    doc = reader.mapping(raw, "unmapped", yaml_keys(UnmappedSettings))
    if "count" not in doc:
        raise reader.fail("unmapped.count", "missing; say how many boxes to scatter")
    return reader.params(doc, "unmapped", UnmappedSettings)


def _robot(reader: DocumentReader, raw: Any) -> RobotSpec:
    """``robot``: a file (the built-in robot's part names), or a mapping naming the parts."""
    if raw is None:
        return RobotSpec()
    if isinstance(raw, str):
        return RobotSpec(file=reader.file(raw, "robot"))
    return reader.params(reader.mapping(raw, "robot", yaml_keys(RobotSpec)), "robot", RobotSpec)


def _barn_score(reader: DocumentReader, doc: Mapping[str, Any]) -> BarnScoreParams | None:
    """``barn_score``: the BARN score's parameters (None where the document has none)."""
    if doc.get("barn_score") is None:
        return None
    section = reader.mapping(doc["barn_score"], "barn_score", yaml_keys(BarnScoreParams))
    return reader.params(section, "barn_score", BarnScoreParams)


def _timing(reader: DocumentReader, raw: Any) -> TimingSettings:
    """``timing``: the planner's and the controller's latency."""
    doc = reader.mapping(raw, "timing", {"planner", "controller"})
    parts = {}
    for name, cls in (("planner", PlannerTimingParams), ("controller", ControllerTimingParams)):
        key = f"timing.{name}"
        parts[name] = reader.params(reader.mapping(doc.get(name), key, yaml_keys(cls)), key, cls)
    return TimingSettings(**parts)


def read_settings(
    reader: DocumentReader, doc: dict[str, Any], scene: Path | None = None
) -> tuple[WorldSettings, EpisodeSettings]:
    """Validate the keys scenarios and sweeps share (``scene``, when given, stands for the
    document's own: a sweep over many worlds has none). Raises ScenarioError naming the
    key."""
    if scene is None and "scene" not in doc:
        raise reader.fail("scene", "missing; it is required")
    reader.mapping(doc.get("limits"), "limits", _keys_within("limits"))
    world = {
        "scene": reader.file(doc["scene"], "scene") if scene is None else scene,
        "robot": _robot(reader, doc.get("robot")),
        "grid": reader.params(
            reader.mapping(doc.get("grid"), "grid", yaml_keys(GridSettings)), "grid", GridSettings
        ),
        "costmap": _costmap(reader, doc.get("costmap")),
        "lidar": _lidar(reader, doc.get("sensors")),
        "unmapped": _unmapped(reader, doc.get("unmapped")),
        "people": people_from_dict(doc["people"], reader.fail) if doc.get("people") is not None else None,
        **reader.dotted(doc, WorldSettings),
    }
    episode = {
        "planner": _planner(reader, doc),
        "controller": _controller(reader, doc),
        "smoother": _smoother(reader, doc.get("smoother")),
        "navigation": reader.params(
            reader.mapping(doc.get("navigation"), "navigation", yaml_keys(NavigationParams)),
            "navigation",
            NavigationParams,
        ),
        "barn_score": _barn_score(reader, doc),
        "timing": _timing(reader, doc.get("timing")),
        "localization": reader.params(
            reader.mapping(doc.get("localization"), "localization", yaml_keys(LocalizationParams)),
            "localization",
            LocalizationParams,
        ),
        **reader.dotted(doc, EpisodeSettings),
    }
    return reader.build(WorldSettings, "", **world), reader.build(EpisodeSettings, "", **episode)


def read_name(reader: DocumentReader, doc: dict[str, Any], source: Path | None, fallback: str) -> Any:
    """The document's ``name``, else the file name without suffix, else ``fallback`` (the
    settings it names check it)."""
    return doc.get("name", source.stem if source is not None else fallback)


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
    start = reader.vector(doc["start"], "start", 3, "x, y, yaw in metres and radians")
    task = reader.dotted({k: v for k, v in doc.items() if k != "start"}, Scenario)
    world, episode = read_settings(reader, doc)
    crowd_seed = _crowd_seed(reader, doc.get("crowd_seed"))
    if crowd_seed is not None and (world.people is None or world.people.crowd is None):
        problem = f"the scenario has no crowd ({mention(CrowdParams)}) to seed; remove the key"
        raise reader.located(field_error(Scenario, "crowd_seed", problem, mentions=((CrowdParams, None),)))
    values = {
        "name": read_name(reader, doc, source, "scenario"),
        **task,
        "source": source,
        "world": world,
        "start": Pose2D(*start),
        "episode": episode,
        "overrides": tuple(overrides),
        "crowd_seed": crowd_seed,
    }
    return reader.build(Scenario, "", **values)


def _crowd_seed(reader: DocumentReader, raw: Any) -> int | tuple[int, ...] | None:
    """``crowd_seed``: a whole number, or a list of them (entropy, then spawn key)."""
    if raw is None:
        return None
    if isinstance(raw, list):
        if not raw:
            raise reader.fail("crowd_seed", "expected a seed or [seed, spawn key...], got []")
        return tuple(reader.whole(value, "crowd_seed", 0) for value in raw)
    return reader.whole(raw, "crowd_seed", 0)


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
