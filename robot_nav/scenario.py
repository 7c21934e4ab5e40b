"""Scenario files: what to run, read from YAML with strict validation.

The format (every key but ``scene``, ``start`` and ``goal`` is optional)::

    name: apartment_kitchen_to_bedroom   # default: the file name without suffix
    scene: ../assets/scenes/apartment.xml # MJCF, relative to this file
    robot: ../assets/robots/diffbot.xml   # default: the built-in diffbot
    start: [1.0, 1.5, 0.0]                # x, y (m), yaw (rad)
    goal: [8.0, 6.5]                      # x, y (m)
    grid: {resolution: 0.05, margin: 0.1}  # m per cell; m added to the footprint radius
    planner: {method: improved_astar, heuristic: line_euclidean, increment_limit: 0.5, smooth: true}
    controller: {lookahead: 0.5, max_speed: 0.5, goal_tolerance: 0.15}
    limits: {time: 120}                   # sim seconds
    stop_on_collision: true
    expect: reached                       # reached | collision | timeout | no_path

Further optional keys: ``planner`` takes ``weight``, ``line_weight``, ``goal_weight``;
``controller`` takes ``lookahead_time``, ``min_lookahead``, ``max_lookahead``,
``max_angular_speed``, ``max_linear_accel``, ``max_angular_accel``, ``min_turn_radius``,
``approach_distance``, ``rotate_threshold``, ``corner_angle``; ``limits`` takes ``control_rate`` (Hz,
default 20).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from robot_nav.control.pure_pursuit import PurePursuitParams
from robot_nav.errors import ParameterError, ScenarioError, UnknownName
from robot_nav.geometry import Pose2D
from robot_nav.planning.heuristics import HEURISTIC_KINDS
from robot_nav.planning.registry import PlannerConfig, make_planner, planner_names

EXPECTABLE = ("reached", "collision", "timeout", "no_path")


@dataclass(frozen=True)
class GridSettings:
    """Rasterisation resolution and the safety margin added to the footprint radius."""

    resolution_m: float = 0.05
    margin_m: float = 0.1
    border_m: float = 0.5


@dataclass(frozen=True)
class WorldSettings:
    """What a world is built from, once, before any episode: the scene, the robot, the
    grid and the control rate (the proximity guard's tick). Paths are absolute."""

    scene: Path
    robot: Path | None = None
    grid: GridSettings = field(default_factory=GridSettings)
    control_rate_hz: float = 20.0


@dataclass(frozen=True)
class EpisodeSettings:
    """How an episode plans, drives and ends, whatever its start and goal."""

    planner: PlannerConfig = field(default_factory=PlannerConfig)
    smooth: bool = True
    controller: PurePursuitParams = field(default_factory=PurePursuitParams)
    goal_tolerance_m: float = 0.15
    time_limit_s: float = 120.0
    stop_on_collision: bool = True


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
    expect: str = "reached"


_TOP_KEYS = {
    "name",
    "scene",
    "robot",
    "start",
    "goal",
    "grid",
    "planner",
    "controller",
    "limits",
    "stop_on_collision",
    "expect",
}
_GRID_KEYS = {"resolution": "resolution_m", "margin": "margin_m", "border": "border_m"}
_PLANNER_KEYS = {"method", "heuristic", "increment_limit", "smooth", "weight", "line_weight", "goal_weight"}
_CONTROLLER_KEYS = {
    "lookahead": "lookahead_m",
    "lookahead_time": "lookahead_time_s",
    "min_lookahead": "min_lookahead_m",
    "max_lookahead": "max_lookahead_m",
    "max_speed": "max_speed_mps",
    "max_angular_speed": "max_angular_speed_radps",
    "max_linear_accel": "max_linear_accel_mps2",
    "max_angular_accel": "max_angular_accel_radps2",
    "min_turn_radius": "min_turn_radius_m",
    "approach_distance": "approach_distance_m",
    "rotate_threshold": "rotate_threshold_rad",
    "corner_angle": "corner_angle_rad",
}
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

    def boolean(self, value: Any, key: str) -> bool:
        if not isinstance(value, bool):
            raise self.fail(key, f"expected true or false, got {value!r}")
        return value

    def file(self, value: Any, key: str) -> Path:
        if not isinstance(value, str) or not value:
            raise self.fail(key, f"expected a file path, got {value!r}")
        path = (self.folder / value).resolve()
        if not path.is_file():
            raise self.fail(key, f"file {path} not found (relative paths are relative to the scenario file)")
        return path


def _planner(reader: DocumentReader, raw: Any) -> tuple[PlannerConfig, bool]:
    doc = reader.mapping(raw, "planner", _PLANNER_KEYS)
    method = doc.get("method", "improved_astar")
    if method not in planner_names():
        raise reader.fail(
            "planner.method", f"unknown method {method!r}; choose one of {', '.join(planner_names())}"
        )
    heuristic = doc.get("heuristic")
    if heuristic is not None and heuristic not in HEURISTIC_KINDS:
        raise reader.fail(
            "planner.heuristic",
            f"unknown heuristic {heuristic!r}; choose one of {', '.join(sorted(HEURISTIC_KINDS))}",
        )
    options: dict[str, Any] = {}
    for key in ("increment_limit", "weight", "line_weight", "goal_weight"):
        if key in doc:
            options[key] = reader.number(doc[key], f"planner.{key}", positive=False)
    smooth = reader.boolean(doc["smooth"], "planner.smooth") if "smooth" in doc else True
    config = PlannerConfig(method=method, heuristic=heuristic, **options)
    try:
        make_planner(config)
    except (UnknownName, ParameterError) as exc:
        raise reader.fail("planner", str(exc)) from None
    return config, smooth


def _controller(reader: DocumentReader, raw: Any) -> tuple[PurePursuitParams, float]:
    doc = reader.mapping(raw, "controller", {*_CONTROLLER_KEYS, "goal_tolerance"})
    values = {
        field_name: reader.number(doc[key], f"controller.{key}")
        for key, field_name in _CONTROLLER_KEYS.items()
        if key in doc
    }
    tolerance = (
        reader.number(doc["goal_tolerance"], "controller.goal_tolerance")
        if "goal_tolerance" in doc
        else EpisodeSettings().goal_tolerance_m
    )
    try:
        return PurePursuitParams(**values), tolerance
    except ParameterError as exc:
        raise reader.fail("controller", str(exc)) from None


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
    planner, smooth = _planner(reader, doc.get("planner"))
    controller, tolerance = _controller(reader, doc.get("controller"))
    limits = reader.mapping(doc.get("limits"), "limits", _LIMIT_KEYS)
    world_defaults, episode_defaults = WorldSettings(Path()), EpisodeSettings()
    world = WorldSettings(
        scene=reader.file(doc["scene"], "scene"),
        robot=reader.file(doc["robot"], "robot") if doc.get("robot") is not None else None,
        grid=GridSettings(**grid_values),
        control_rate_hz=reader.number(limits["control_rate"], "limits.control_rate")
        if "control_rate" in limits
        else world_defaults.control_rate_hz,
    )
    episode = EpisodeSettings(
        planner=planner,
        smooth=smooth,
        controller=controller,
        goal_tolerance_m=tolerance,
        time_limit_s=reader.number(limits["time"], "limits.time")
        if "time" in limits
        else episode_defaults.time_limit_s,
        stop_on_collision=reader.boolean(doc["stop_on_collision"], "stop_on_collision")
        if "stop_on_collision" in doc
        else episode_defaults.stop_on_collision,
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
    expect = doc.get("expect", "reached")
    if expect not in EXPECTABLE:
        raise reader.fail("expect", f"expected one of {', '.join(EXPECTABLE)}, got {expect!r}")
    return Scenario(
        name=name,
        source=source,
        world=world,
        start=Pose2D(*start),
        goal_xy_m=(goal[0], goal[1]),
        episode=episode,
        expect=expect,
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
        raise ScenarioError(f"{path}: not valid YAML: {str(exc).splitlines()[0]}") from None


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
