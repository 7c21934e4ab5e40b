"""The settings of a run: what a world is built from, how an episode plans, drives and
ends, and a scenario (one task with its expectation).

Each dataclass checks its own values when it is made, so the Python API cannot build a
setting the scenario reader (:mod:`robot_nav.scenario`) refuses: a value out of range is
a ParameterError whose ``key`` is the scenario key it came from. Every default has one
home: these classes and the ``...Params`` classes they hold (planners', controllers',
lidar, navigation, costmap layers, smoother).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any, ClassVar

from robot_nav.control.registry import ControllerConfig, top_speed
from robot_nav.costmap import InflationParams
from robot_nav.costmap.layers import ObstacleLayerParams
from robot_nav.costmap.people_layer import PeopleLayerParams
from robot_nav.errors import ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.navigation.params import NavigationParams
from robot_nav.outcomes import EXPECTABLE, Outcome
from robot_nav.people.settings import PeopleParams
from robot_nav.planning.registry import PlannerConfig
from robot_nav.planning.smoothing import SmootherParams
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import LidarParams

DEFAULT_SHORTCUT_MAX_COST = 100
"""Default of ``planner.shortcut_max_cost``."""


def _finite(value: object) -> bool:
    return not isinstance(value, bool) and isinstance(value, int | float) and math.isfinite(value)


def _require(condition: bool, key: str, problem: str) -> None:
    if not condition:
        raise ParameterError(problem, key=key)


@dataclass(frozen=True)
class GridSettings:
    """Rasterisation resolution (m per cell), the safety margin added to the footprint
    radius, and the free border around the scene (m)."""

    resolution_m: float = 0.05
    margin_m: float = 0.1
    border_m: float = 0.5

    KEYS: ClassVar[dict[str, str]] = {
        "resolution": "resolution_m",
        "margin": "margin_m",
        "border": "border_m",
    }

    def __post_init__(self) -> None:
        _require(
            _finite(self.resolution_m) and self.resolution_m > 0,
            "grid.resolution",
            f"grid resolution must be a positive number of metres, got {self.resolution_m!r}",
        )
        for key in ("margin", "border"):
            value = getattr(self, self.KEYS[key])
            _require(
                _finite(value) and value >= 0, f"grid.{key}", f"grid {key} must be >= 0 metres, got {value!r}"
            )


@dataclass(frozen=True)
class UnmappedSettings:
    """Boxes scattered in free space and left off the map (geom group 3): ``count`` boxes
    whose sides and height are drawn uniformly from ``size_m`` (metres), placed from a
    generator seeded with ``seed``. A box lower than the lidar's plane (0.175 m on the
    bundled robot) is invisible to it: keep the smallest size above that."""

    count: int
    size_m: tuple[float, float] = (0.3, 0.6)
    seed: int = 0

    def __post_init__(self) -> None:
        for key, value in (("count", self.count), ("seed", self.seed)):
            _require(
                isinstance(value, int) and not isinstance(value, bool) and value >= 0,
                f"unmapped.{key}",
                f"unmapped {key} must be a whole number >= 0, got {value!r}",
            )
        low, high = self.size_m
        _require(
            _finite(low) and _finite(high) and 0 < low <= high,
            "unmapped.size",
            f"expected 0 < smallest <= largest, got [{low}, {high}]",
        )


@dataclass(frozen=True)
class CostmapSettings:
    """The costmap's inflation, in Nav2's names (None takes
    :class:`~robot_nav.costmap.InflationParams`' default; the inscribed radius comes from
    the robot), the live costmap's obstacle layer, and the people layer (in a world with
    people)."""

    inflation_radius_m: float | None = None
    cost_scaling_factor: float | None = None
    obstacle_layer: ObstacleLayerParams = field(default_factory=ObstacleLayerParams)
    people_layer: PeopleLayerParams = field(default_factory=PeopleLayerParams)

    KEYS: ClassVar[dict[str, str]] = {
        "inflation_radius": "inflation_radius_m",
        "cost_scaling_factor": "cost_scaling_factor",
    }

    def __post_init__(self) -> None:
        for key, name in self.KEYS.items():
            value = getattr(self, name)
            _require(
                value is None or (_finite(value) and value >= 0),
                f"costmap.{key}",
                f"costmap {key} must be >= 0, got {value!r}",
            )
        try:
            self.params(inscribed_radius_m=0.0)
        except ParameterError as exc:
            raise ParameterError(str(exc), key="costmap") from None

    def params(
        self, inscribed_radius_m: float, circumscribed_radius_m: float | None = None
    ) -> InflationParams:
        """The inflation parameters for a robot of these inscribed and circumscribed radii
        (None: a round robot's). Raises ParameterError for an inflation radius below them."""
        given = {name: getattr(self, name) for name in self.KEYS.values() if getattr(self, name) is not None}
        return InflationParams(
            inscribed_radius_m=inscribed_radius_m, circumscribed_radius_m=circumscribed_radius_m, **given
        )


@dataclass(frozen=True)
class WorldSettings:
    """What a world is built from, once, before any episode: the scene, the robot, the
    grid, the costmap, the control rate (the proximity guard's tick), the lidar, the
    unmapped boxes and the people. Paths are absolute."""

    scene: Path
    robot: RobotSpec = field(default_factory=RobotSpec)
    grid: GridSettings = field(default_factory=GridSettings)
    costmap: CostmapSettings = field(default_factory=CostmapSettings)
    control_rate_hz: float = 20.0
    lidar: LidarParams = field(default_factory=LidarParams)
    unmapped: UnmappedSettings | None = None
    people: PeopleParams | None = None
    """People and moving boxes (their bodies are part of the world; a crowd is drawn per
    episode from the scenario's crowd seed)."""

    def __post_init__(self) -> None:
        _require(
            _finite(self.control_rate_hz) and self.control_rate_hz > 0,
            "limits.control_rate",
            f"the control rate must be a positive number of Hz, got {self.control_rate_hz!r}",
        )


@dataclass(frozen=True)
class EpisodeSettings:
    """How an episode plans, drives and ends, whatever its start and goal.

    ``planner`` searches the world's costmap; ``smooth`` runs the paper's node
    optimisation, whose shortcuts never cross a cell dearer than ``shortcut_max_cost``
    (None: only lethal and inflated cells stop them); ``smoother`` rounds the remaining
    corners (None: off).
    """

    planner: PlannerConfig = field(default_factory=PlannerConfig)
    smooth: bool = True
    shortcut_max_cost: int | None = DEFAULT_SHORTCUT_MAX_COST
    smoother: SmootherParams | None = field(default_factory=SmootherParams)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    goal_tolerance_m: float = 0.15
    time_limit_s: float = 120.0
    stop_on_collision: bool = True
    navigation: NavigationParams = field(default_factory=NavigationParams)

    def __post_init__(self) -> None:
        _require(
            isinstance(self.smooth, bool), "planner.smooth", f"expected true or false, got {self.smooth!r}"
        )
        cost = self.shortcut_max_cost
        _require(
            cost is None or (isinstance(cost, int) and not isinstance(cost, bool) and 0 <= cost <= 252),
            "planner.shortcut_max_cost",
            f"expected a cost from 0 to 252 (or null for no limit), got {cost!r}",
        )
        _require(
            _finite(self.goal_tolerance_m) and self.goal_tolerance_m > 0,
            "controller.goal_tolerance",
            f"the goal tolerance must be a positive number of metres, got {self.goal_tolerance_m!r}",
        )
        _require(
            _finite(self.time_limit_s) and self.time_limit_s > 0,
            "limits.time",
            f"the time limit must be a positive number of seconds, got {self.time_limit_s!r}",
        )
        _require(
            isinstance(self.stop_on_collision, bool),
            "stop_on_collision",
            f"expected true or false, got {self.stop_on_collision!r}",
        )


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: a world, the episode settings, one start and goal, the
    outcome it expects, the ``--set`` overrides it was read with (KEY=VALUE), and the
    crowd's seed for the task."""

    name: str
    source: Path | None
    world: WorldSettings
    start: Pose2D
    goal_xy_m: tuple[float, float]
    episode: EpisodeSettings = field(default_factory=EpisodeSettings)
    expect: Outcome = Outcome.REACHED
    overrides: tuple[str, ...] = ()
    crowd_seed: int | tuple[int, ...] | None = None
    """The crowd's seed for this task (None: ``people.crowd.seed``); a sweep gives each
    task its own, ``(people.crowd.seed, world, task)``: a seed sequence's entropy and
    spawn key."""

    def __post_init__(self) -> None:
        _require(
            isinstance(self.name, str) and bool(self.name), "name", f"expected a name, got {self.name!r}"
        )
        start = (self.start.x_m, self.start.y_m, self.start.yaw_rad)
        _require(all(map(_finite, start)), "start", f"expected finite x, y, yaw, got {list(start)}")
        _require(
            len(self.goal_xy_m) == 2 and all(map(_finite, self.goal_xy_m)),
            "goal",
            f"expected finite x, y, got {list(self.goal_xy_m)}",
        )
        _require(
            self.expect in EXPECTABLE,
            "expect",
            f"expected one of {', '.join(EXPECTABLE)}, got {self.expect!r}",
        )


def _json_ready(value: Any) -> Any:
    """``value`` with dataclasses as dicts of their fields, enums as their values and paths
    as strings (what a summary file can hold)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {item.name: _json_ready(getattr(value, item.name)) for item in dataclasses.fields(value)}
    if isinstance(value, Enum):
        return value.value
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, tuple | list):
        return [_json_ready(item) for item in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def stack_description(world: WorldSettings, episode: EpisodeSettings, robot_file: Path) -> dict[str, Any]:
    """The stack a run used, as a summary records it: the planner's method and params, the
    node optimisation and smoother, the controller's type, top speed and params, the
    navigation mode and the robot file."""
    speed = top_speed(episode.controller)
    return {
        "planner": {"method": episode.planner.method, **_json_ready(episode.planner.params)},
        "smooth": episode.smooth,
        "shortcut_max_cost": episode.shortcut_max_cost,
        "smoother": _json_ready(episode.smoother),
        "controller": {
            "type": episode.controller.type,
            "top_speed_mps": speed.speed_mps if speed is not None else None,
            **_json_ready(episode.controller.params),
        },
        "navigation": episode.navigation.mode,
        "robot": str(robot_file),
    }
