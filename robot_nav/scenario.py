"""Scenario files: what to run, read from YAML with strict validation.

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
    limits: {time: 120, control_rate: 20}  # sim seconds, Hz
    stop_on_collision: true
    expect: reached                       # reached | collision | timeout | no_path

``robot`` is a file whose parts have the built-in robot's names, or a mapping that
names them: ``{file, base, left_wheel, right_wheel, left_actuator, right_actuator,
motor_kv}`` (:class:`~robot_nav.robot.spec.RobotSpec`; ``motor_kv`` only for wheels
driven by motor actuators).

Every default has one home: the ``...Params`` and ``...Settings`` dataclasses (and
:data:`DEFAULT_COST_WEIGHT`, :data:`DEFAULT_SHORTCUT_MAX_COST`). ``planner`` takes the
keys in :data:`PLANNER_KEYS` for its method (``weight``, ``line_weight`` and
``goal_weight`` tune the heuristic); ``controller`` takes ``type`` (a registered
controller, :func:`robot_nav.control.controller_names`) and that controller's parameters
by the names in its params class's ``KEYS`` (Nav2's names for
``regulated_pure_pursuit``, see
:class:`~robot_nav.control.RegulatedPurePursuitParams`); ``smoother`` the keys of
:class:`~robot_nav.planning.smoothing.SmootherParams` plus ``enabled``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, ClassVar

import yaml

from robot_nav.assets import BUILTIN_PREFIX, builtin_path
from robot_nav.control.registry import ControllerConfig, controller_entry, controller_names
from robot_nav.costmap import InflationParams
from robot_nav.costmap.layers import ObstacleLayerParams
from robot_nav.errors import ParameterError, ScenarioError, SceneError, UnknownName
from robot_nav.geometry import Pose2D
from robot_nav.navigation.params import MODES, NavigationParams
from robot_nav.outcomes import EXPECTABLE, Outcome
from robot_nav.planning.heuristics import HEURISTIC_KINDS
from robot_nav.planning.registry import PlannerConfig, make_planner, planner_names
from robot_nav.planning.smoothing import SmootherParams
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import LidarParams

DEFAULT_COST_WEIGHT = 3.0
"""Scenario default of ``planner.cost_weight``: a step through a cell of cost 252 costs
four times its length, enough to pull the improved A*'s paths (whose line heuristic is
not admissible) into the middle of doorways."""

DEFAULT_SHORTCUT_MAX_COST = 100
"""Scenario default of ``planner.shortcut_max_cost``."""


@dataclass(frozen=True)
class GridSettings:
    """Rasterisation resolution and the safety margin added to the footprint radius."""

    resolution_m: float = 0.05
    margin_m: float = 0.1
    border_m: float = 0.5


@dataclass(frozen=True)
class UnmappedSettings:
    """Boxes scattered in free space and left off the map (geom group 3): ``count`` boxes
    whose sides and height are drawn uniformly from ``size_m`` (metres), placed from a
    generator seeded with ``seed``. A box lower than the lidar's plane (0.175 m on the
    bundled robot) is invisible to it: keep the smallest size above that."""

    count: int
    size_m: tuple[float, float] = (0.3, 0.6)
    seed: int = 0


@dataclass(frozen=True)
class CostmapSettings:
    """The costmap's inflation, in Nav2's names (None takes
    :class:`~robot_nav.costmap.InflationParams`' default; the inscribed radius comes from
    the robot), and the live costmap's obstacle layer."""

    inflation_radius_m: float | None = None
    cost_scaling_factor: float | None = None
    obstacle_layer: ObstacleLayerParams = field(default_factory=ObstacleLayerParams)

    KEYS: ClassVar[dict[str, str]] = {
        "inflation_radius": "inflation_radius_m",
        "cost_scaling_factor": "cost_scaling_factor",
    }

    def params(self, inscribed_radius_m: float) -> InflationParams:
        """The inflation parameters for a robot of this footprint radius. Raises
        ParameterError for an inflation radius below the footprint radius."""
        given = {name: getattr(self, name) for name in self.KEYS.values() if getattr(self, name) is not None}
        return InflationParams(inscribed_radius_m=inscribed_radius_m, **given)


@dataclass(frozen=True)
class WorldSettings:
    """What a world is built from, once, before any episode: the scene, the robot, the
    grid, the costmap and the control rate (the proximity guard's tick). Paths are
    absolute."""

    scene: Path
    robot: RobotSpec = field(default_factory=RobotSpec)
    grid: GridSettings = field(default_factory=GridSettings)
    costmap: CostmapSettings = field(default_factory=CostmapSettings)
    control_rate_hz: float = 20.0
    lidar: LidarParams = field(default_factory=LidarParams)
    unmapped: UnmappedSettings | None = None


@dataclass(frozen=True)
class EpisodeSettings:
    """How an episode plans, drives and ends, whatever its start and goal.

    ``planner`` searches the world's costmap with its ``cost_weight``; ``smooth`` runs
    the paper's node optimisation, whose shortcuts never cross a cell dearer than
    ``shortcut_max_cost`` (None: only lethal and inflated cells stop them); ``smoother``
    rounds the remaining corners (None: off).
    """

    planner: PlannerConfig = field(default_factory=lambda: PlannerConfig(cost_weight=DEFAULT_COST_WEIGHT))
    smooth: bool = True
    shortcut_max_cost: int | None = DEFAULT_SHORTCUT_MAX_COST
    smoother: SmootherParams | None = field(default_factory=SmootherParams)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    goal_tolerance_m: float = 0.15
    time_limit_s: float = 120.0
    stop_on_collision: bool = True
    navigation: NavigationParams = field(default_factory=NavigationParams)


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: a world, the episode settings, one start and goal, and the
    outcome it expects."""

    name: str
    source: Path | None
    world: WorldSettings
    start: Pose2D
    goal_xy_m: tuple[float, float]
    episode: EpisodeSettings = field(default_factory=EpisodeSettings)
    expect: Outcome = Outcome.REACHED


_TOP_KEYS = {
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
    "expect",
}
_GRID_KEYS = {"resolution": "resolution_m", "margin": "margin_m", "border": "border_m"}
_PLANNER_COMMON_KEYS = {"method", "smooth", "cost_weight", "shortcut_max_cost"}
_HEURISTIC_KEYS = {"heuristic", "weight", "line_weight", "goal_weight"}
PLANNER_KEYS: dict[str, set[str]] = {
    "dijkstra": _PLANNER_COMMON_KEYS,
    "astar": _PLANNER_COMMON_KEYS | _HEURISTIC_KEYS,
    "bidirectional_astar": _PLANNER_COMMON_KEYS | _HEURISTIC_KEYS,
    "improved_astar": _PLANNER_COMMON_KEYS | _HEURISTIC_KEYS | {"increment_limit"},
}
"""The planner keys each method takes; a key another method needs is an error."""
_LIMIT_KEYS = {"time", "control_rate"}


class DocumentReader:
    """Typed access to a scenario document that names the file and key in every error."""

    def __init__(self, path: Path | None) -> None:
        self.label = str(path) if path is not None else "<scenario>"
        self.folder = path.parent if path is not None else Path.cwd()

    def fail(self, key: str, problem: str) -> ScenarioError:
        return ScenarioError(f"{self.label}: key '{key}': {problem}")

    def mapping(self, value: Any, key: str, allowed: set[str] | dict[str, str]) -> dict[str, Any]:
        if value is None:
            return {}
        if not isinstance(value, dict):
            raise self.fail(key, f"expected a mapping with keys {sorted(allowed)}, got {value!r}")
        unknown = sorted(set(value) - set(allowed))
        if unknown:
            raise self.fail(
                f"{key}.{unknown[0]}" if key else unknown[0],
                f"unknown key; allowed keys are {', '.join(sorted(allowed))}",
            )
        return value

    def number(self, value: Any, key: str, positive: bool = True) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise self.fail(key, f"expected a number, got {value!r}")
        if positive and value <= 0:
            raise self.fail(key, f"must be positive, got {value}")
        return float(value)

    def vector(self, value: Any, key: str, length: int, meaning: str) -> list[float]:
        if not isinstance(value, list) or len(value) != length:
            raise self.fail(key, f"expected [{meaning}], got {value!r}")
        return [self.number(v, key, positive=False) for v in value]

    def whole(self, value: Any, key: str, minimum: int) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise self.fail(key, f"expected a whole number >= {minimum}, got {value!r}")
        return value

    def boolean(self, value: Any, key: str) -> bool:
        if not isinstance(value, bool):
            raise self.fail(key, f"expected true or false, got {value!r}")
        return value

    def file(self, value: Any, key: str) -> Path:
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


def _planner(reader: DocumentReader, raw: Any) -> tuple[PlannerConfig, bool, int | None]:
    defaults = EpisodeSettings()
    doc = reader.mapping(raw, "planner", set().union(*PLANNER_KEYS.values()))
    method = doc.get("method", defaults.planner.method)
    if not isinstance(method, str) or method not in planner_names():
        raise reader.fail(
            "planner.method", f"unknown method {method!r}; choose one of {', '.join(planner_names())}"
        )
    allowed = PLANNER_KEYS.get(method, _PLANNER_COMMON_KEYS | _HEURISTIC_KEYS)  # a planner registered later
    for key in doc:
        if key not in allowed:
            raise reader.fail(
                f"planner.{key}", f"does not apply to method {method}; it takes {', '.join(sorted(allowed))}"
            )
    heuristic = doc.get("heuristic")
    if heuristic is not None and (not isinstance(heuristic, str) or heuristic not in HEURISTIC_KINDS):
        raise reader.fail(
            "planner.heuristic",
            f"unknown heuristic {heuristic!r}; choose one of {', '.join(sorted(HEURISTIC_KINDS))}",
        )
    options: dict[str, Any] = {}
    for key in ("increment_limit", "weight", "line_weight", "goal_weight", "cost_weight"):
        if key in doc:
            options[key] = reader.number(doc[key], f"planner.{key}", positive=False)
    smooth = reader.boolean(doc["smooth"], "planner.smooth") if "smooth" in doc else defaults.smooth
    max_cost = defaults.shortcut_max_cost
    if "shortcut_max_cost" in doc:
        max_cost = _cost_value(reader, doc["shortcut_max_cost"], "planner.shortcut_max_cost")
    config = replace(defaults.planner, method=method, heuristic=heuristic, **options)
    try:
        make_planner(config)
    except (UnknownName, ParameterError) as exc:
        raise reader.fail("planner", str(exc)) from None
    return config, smooth, max_cost


def _cost_value(reader: DocumentReader, value: Any, key: str) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= 252:
        raise reader.fail(key, f"expected a cost from 0 to 252 (or null for no limit), got {value!r}")
    return value


def _params(
    reader: DocumentReader, doc: dict[str, Any], section: str, params_type: type, skip: set[str]
) -> Any:
    """A parameters dataclass from a section's keys (``params_type.KEYS``): numbers for
    number fields, true/false for flags, the dataclass's defaults elsewhere."""
    defaults = params_type()
    values: dict[str, Any] = {}
    for key, value in doc.items():
        if key in skip:
            continue
        name = params_type.KEYS[key]
        if isinstance(getattr(defaults, name), bool):
            values[name] = reader.boolean(value, f"{section}.{key}")
        else:
            values[name] = reader.number(value, f"{section}.{key}", positive=False)
    try:
        return params_type(**values)
    except ParameterError as exc:
        raise reader.fail(section, str(exc)) from None


def _controller(reader: DocumentReader, raw: Any) -> tuple[ControllerConfig, float]:
    defaults = EpisodeSettings()
    kind = (raw or {}).get("type", defaults.controller.type) if isinstance(raw, dict) else None
    if kind is not None and (not isinstance(kind, str) or kind not in controller_names()):
        raise reader.fail(
            "controller.type", f"unknown controller {kind!r}; choose one of {', '.join(controller_names())}"
        )
    params_type = controller_entry(kind or defaults.controller.type).params_type
    doc = reader.mapping(raw, "controller", {*params_type.KEYS, "type", "goal_tolerance"})
    tolerance = (
        reader.number(doc["goal_tolerance"], "controller.goal_tolerance")
        if "goal_tolerance" in doc
        else defaults.goal_tolerance_m
    )
    params = _params(reader, doc, "controller", params_type, {"type", "goal_tolerance"})
    return ControllerConfig(kind or defaults.controller.type, params), tolerance


def _costmap(reader: DocumentReader, raw: Any) -> CostmapSettings:
    doc = reader.mapping(raw, "costmap", {**CostmapSettings.KEYS, **ObstacleLayerParams.KEYS})
    values: dict[str, Any] = {}
    for key, value in doc.items():
        if key not in CostmapSettings.KEYS:
            continue
        values[CostmapSettings.KEYS[key]] = reader.number(value, f"costmap.{key}", positive=False)
        if values[CostmapSettings.KEYS[key]] < 0:
            raise reader.fail(f"costmap.{key}", f"must be >= 0, got {value}")
    layer = {key: value for key, value in doc.items() if key in ObstacleLayerParams.KEYS}
    values["obstacle_layer"] = _params(reader, layer, "costmap", ObstacleLayerParams, set())
    settings = CostmapSettings(**values)
    try:
        settings.params(inscribed_radius_m=0.0)
    except ParameterError as exc:
        raise reader.fail("costmap", str(exc)) from None
    return settings


def _smoother(reader: DocumentReader, raw: Any) -> SmootherParams | None:
    doc = reader.mapping(raw, "smoother", {*SmootherParams.KEYS, "enabled"})
    if "enabled" in doc and not reader.boolean(doc["enabled"], "smoother.enabled"):
        return None
    default = EpisodeSettings().smoother
    if not doc and default is None:
        return None
    return _params(reader, doc, "smoother", SmootherParams, {"enabled"})


def _lidar(reader: DocumentReader, raw: Any) -> LidarParams:
    sensors = reader.mapping(raw, "sensors", {"lidar"})
    doc = reader.mapping(sensors.get("lidar"), "sensors.lidar", LidarParams.KEYS)
    values: dict[str, Any] = {}
    for key, value in doc.items():
        name, label = LidarParams.KEYS[key], f"sensors.lidar.{key}"
        if key == "enabled":
            values[name] = reader.boolean(value, label)
        elif key == "site":
            if not isinstance(value, str) or not value:
                raise reader.fail(label, f"expected the name of a site on the robot, got {value!r}")
            values[name] = value
        elif key in ("rays", "seed"):
            values[name] = reader.whole(value, label, 1 if key == "rays" else 0)
        else:
            values[name] = reader.number(value, label, positive=key not in ("range_min", "noise_std"))
    try:
        return LidarParams(**values)
    except ParameterError as exc:
        raise reader.fail("sensors.lidar", str(exc)) from None


def _navigation(reader: DocumentReader, raw: Any) -> NavigationParams:
    doc = reader.mapping(raw, "navigation", {*NavigationParams.KEYS, "mode"})
    mode = doc.get("mode", NavigationParams().mode)
    if mode not in MODES:
        raise reader.fail("navigation.mode", f"expected one of {', '.join(MODES)}, got {mode!r}")
    values: dict[str, Any] = {"mode": mode}
    for key, value in doc.items():
        if key == "max_recoveries":
            values[NavigationParams.KEYS[key]] = reader.whole(value, "navigation.max_recoveries", 0)
        elif key != "mode":
            values[NavigationParams.KEYS[key]] = reader.number(value, f"navigation.{key}", positive=False)
    try:
        return NavigationParams(**values)
    except ParameterError as exc:
        raise reader.fail("navigation", str(exc)) from None


def _unmapped(reader: DocumentReader, raw: Any) -> UnmappedSettings | None:
    if raw is None:
        return None
    doc = reader.mapping(raw, "unmapped", {"count", "size", "seed"})
    if "count" not in doc:
        raise reader.fail("unmapped.count", "missing; say how many boxes to scatter")
    count = reader.whole(doc["count"], "unmapped.count", 0)
    size = UnmappedSettings(count).size_m
    if "size" in doc:
        low, high = reader.vector(doc["size"], "unmapped.size", 2, "smallest, largest side in metres")
        if not 0 < low <= high:
            raise reader.fail("unmapped.size", f"expected 0 < smallest <= largest, got [{low}, {high}]")
        size = (low, high)
    seed = reader.whole(doc["seed"], "unmapped.seed", 0) if "seed" in doc else UnmappedSettings(count).seed
    return UnmappedSettings(count, size, seed)


_ROBOT_KEYS = {"file", "motor_kv", *RobotSpec.NAME_KEYS}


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
    return RobotSpec(
        file=reader.file(doc["file"], "robot.file") if "file" in doc else None,
        motor_kv=reader.number(doc["motor_kv"], "robot.motor_kv") if "motor_kv" in doc else None,
        **names,
    )


SHARED_KEYS = _TOP_KEYS - {"name", "start", "goal", "expect"}
"""The keys a scenario and a sweep file share (every key but the task and its verdict)."""


def read_settings(reader: DocumentReader, doc: dict[str, Any]) -> tuple[WorldSettings, EpisodeSettings]:
    """Validate the keys scenarios and sweeps share. Raises ScenarioError naming the key."""
    if "scene" not in doc:
        raise reader.fail("scene", "missing; it is required")
    grid_doc = reader.mapping(doc.get("grid"), "grid", _GRID_KEYS)
    grid_values = {}
    for key, field_name in _GRID_KEYS.items():
        if key in grid_doc:
            grid_values[field_name] = reader.number(
                grid_doc[key], f"grid.{key}", positive=key == "resolution"
            )
            if grid_values[field_name] < 0:
                raise reader.fail(f"grid.{key}", f"must be >= 0, got {grid_values[field_name]}")
    planner, smooth, shortcut_max_cost = _planner(reader, doc.get("planner"))
    controller, tolerance = _controller(reader, doc.get("controller"))
    limits = reader.mapping(doc.get("limits"), "limits", _LIMIT_KEYS)
    world_defaults, episode_defaults = WorldSettings(Path()), EpisodeSettings()
    world = WorldSettings(
        scene=reader.file(doc["scene"], "scene"),
        robot=_robot(reader, doc.get("robot")),
        grid=GridSettings(**grid_values),
        costmap=_costmap(reader, doc.get("costmap")),
        control_rate_hz=reader.number(limits["control_rate"], "limits.control_rate")
        if "control_rate" in limits
        else world_defaults.control_rate_hz,
        lidar=_lidar(reader, doc.get("sensors")),
        unmapped=_unmapped(reader, doc.get("unmapped")),
    )
    episode = EpisodeSettings(
        planner=planner,
        smooth=smooth,
        shortcut_max_cost=shortcut_max_cost,
        smoother=_smoother(reader, doc.get("smoother")),
        controller=controller,
        goal_tolerance_m=tolerance,
        time_limit_s=reader.number(limits["time"], "limits.time")
        if "time" in limits
        else episode_defaults.time_limit_s,
        stop_on_collision=reader.boolean(doc["stop_on_collision"], "stop_on_collision")
        if "stop_on_collision" in doc
        else episode_defaults.stop_on_collision,
        navigation=_navigation(reader, doc.get("navigation")),
    )
    return world, episode


def read_name(reader: DocumentReader, doc: dict[str, Any], source: Path | None, fallback: str) -> str:
    """The document's ``name``, else the file name without suffix, else ``fallback``."""
    name = doc.get("name", source.stem if source is not None else fallback)
    if not isinstance(name, str) or not name:
        raise reader.fail("name", f"expected a non-empty string, got {name!r}")
    return name


def scenario_from_dict(doc: Any, source: Path | None = None) -> Scenario:
    """Validate a parsed scenario document. Raises ScenarioError naming the key."""
    reader = DocumentReader(source)
    doc = reader.mapping(doc, "", _TOP_KEYS)
    for required in ("scene", "start", "goal"):
        if required not in doc:
            raise reader.fail(required, "missing; it is required")
    name = read_name(reader, doc, source, "scenario")
    start = reader.vector(doc["start"], "start", 3, "x, y, yaw in metres and radians")
    goal = reader.vector(doc["goal"], "goal", 2, "x, y in metres")
    world, episode = read_settings(reader, doc)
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
    )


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


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file. Raises ScenarioError."""
    path, doc = load_document(path)
    return scenario_from_dict(doc, path)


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
