"""The settings of a run: what a world is built from, how an episode plans, drives and
ends, and a scenario (one task with its expectation).

Each field declares its YAML key, unit, default and bound once
(:func:`robot_nav.config.param`), and each dataclass checks its own values from those
declarations when it is made (:func:`robot_nav.config.check`), so the Python API cannot
build a setting the scenario reader (:mod:`robot_nav.scenario`) refuses: a value out of
range is a ParameterError naming the class and field, which the reader turns into the
line of the file and key. Every default has one home: these classes and the
``...Params`` classes they hold (planners', controllers', lidar, navigation, costmap
layers, smoother).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any, ClassVar

from robot_nav.config.params import check, declaration, param, value_problem
from robot_nav.control.registry import ControllerConfig, top_speed
from robot_nav.costmap.inflation import InflationParams
from robot_nav.costmap.layers import ObstacleLayerParams
from robot_nav.costmap.people_layer import PeopleLayerParams
from robot_nav.errors import ParameterError, field_error
from robot_nav.geometry import Pose2D
from robot_nav.localization.params import LocalizationParams
from robot_nav.metrics.barn_score import BarnScoreParams
from robot_nav.navigation.params import NavigationParams
from robot_nav.navigation.timing import TimingSettings
from robot_nav.outcomes import EXPECTABLE, Outcome
from robot_nav.people.settings import PeopleParams
from robot_nav.planning.registry import PlannerConfig
from robot_nav.planning.smoothing import SmootherParams
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import LidarParams

DEFAULT_SHORTCUT_MAX_COST = 100
"""Default of ``planner.shortcut_max_cost``."""


@dataclass(frozen=True)
class GridSettings:
    """Rasterisation resolution (m per cell), the safety margin added to the footprint
    radius, and the free border around the scene (m)."""

    SECTION: ClassVar[str] = "grid"

    resolution_m: float = param(0.05, yaml="resolution", unit="m", gt=0, doc="grid cell side")
    margin_m: float = param(
        0.1, yaml="margin", unit="m", min=0, doc="added to the robot's footprint radius when inflating"
    )
    border_m: float = param(0.5, yaml="border", unit="m", min=0, doc="free border around the scene")

    def __post_init__(self) -> None:
        check(self)


@dataclass(frozen=True)
class UnmappedSettings:
    """Boxes scattered in free space and left off the map (geom group 3): ``count`` boxes
    whose sides and height are drawn uniformly from ``size_m`` (metres), placed from a
    generator seeded with ``seed``. A box lower than the lidar's plane (0.175 m on the
    bundled robot) is invisible to it: keep the smallest size above that."""

    SECTION: ClassVar[str] = "unmapped"

    count: int = param(min=0, doc="boxes to scatter (required)")
    size_m: tuple[float, float] = param(
        (0.3, 0.6), yaml="size", unit="m", gt=0, meaning="smallest, largest side in metres",
        doc="range of the boxes' sides and height",
    )  # fmt: skip
    seed: int = param(0, min=0, doc="seed of the boxes' placement")

    def __post_init__(self) -> None:
        check(self)
        low, high = self.size_m
        if low > high:
            raise field_error(type(self), "size_m", f"expected 0 < smallest <= largest, got [{low}, {high}]")


@dataclass(frozen=True)
class CostmapSettings:
    """The costmap's inflation, in Nav2's names (None takes
    :class:`~robot_nav.costmap.InflationParams`' default; the inscribed radius comes from
    the robot), the live costmap's obstacle layer, and the people layer (in a world with
    people)."""

    SECTION: ClassVar[str] = "costmap"

    inflation_radius_m: float | None = param(
        None, yaml="inflation_radius", unit="m", min=0,
        doc="how far cost spreads from an obstacle (default 0.6; at least the robot's inscribed radius)",
    )  # fmt: skip
    cost_scaling_factor: float | None = param(
        None, min=0, unit="1/m", doc="how fast the cost decays beyond the inscribed radius (default 5.0)"
    )
    obstacle_layer: ObstacleLayerParams = field(default_factory=ObstacleLayerParams)
    people_layer: PeopleLayerParams = field(default_factory=PeopleLayerParams)

    def __post_init__(self) -> None:
        check(self)

    def params(
        self, inscribed_radius_m: float, circumscribed_radius_m: float | None = None
    ) -> InflationParams:
        """The inflation parameters for a robot of these inscribed and circumscribed radii
        (None: a round robot's). Raises ParameterError (of ``inflation_radius_m``) for an
        inflation radius below them."""
        given = {
            name: getattr(self, name)
            for name in ("inflation_radius_m", "cost_scaling_factor")
            if getattr(self, name) is not None
        }
        try:
            return InflationParams(
                inscribed_radius_m=inscribed_radius_m, circumscribed_radius_m=circumscribed_radius_m, **given
            )
        except ParameterError as exc:
            raise field_error(type(self), "inflation_radius_m", exc.problem) from None


@dataclass(frozen=True)
class WorldSettings:
    """What a world is built from, once, before any episode: the scene, the robot, the
    grid, the costmap, the control rate (the proximity guard's tick), the lidar, the
    unmapped boxes and the people. Paths are absolute."""

    SECTION: ClassVar[str] = ""

    scene: Path
    robot: RobotSpec = field(default_factory=RobotSpec)
    grid: GridSettings = field(default_factory=GridSettings)
    costmap: CostmapSettings = field(default_factory=CostmapSettings)
    control_rate_hz: float = param(
        20.0, yaml="limits.control_rate", unit="Hz", gt=0, doc="control ticks per sim second"
    )
    lidar: LidarParams = field(default_factory=LidarParams)
    unmapped: UnmappedSettings | None = None
    people: PeopleParams | None = None
    """People and moving boxes (their bodies are part of the world; a crowd is drawn per
    episode from the scenario's crowd seed)."""

    def __post_init__(self) -> None:
        check(self)


@dataclass(frozen=True)
class EpisodeSettings:
    """How an episode plans, drives and ends, whatever its start and goal.

    ``planner`` searches the world's costmap; ``smooth`` runs the paper's node
    optimisation, whose shortcuts never cross a cell dearer than ``shortcut_max_cost``
    (None: only lethal and inflated cells stop them); ``smoother`` rounds the remaining
    corners (None: off).
    """

    SECTION: ClassVar[str] = ""

    planner: PlannerConfig = field(default_factory=PlannerConfig)
    smooth: bool = param(True, yaml="planner.smooth", doc="run the node optimisation (shortcuts)")
    shortcut_max_cost: int | None = param(
        DEFAULT_SHORTCUT_MAX_COST, yaml="planner.shortcut_max_cost", min=0, max=252,
        doc="the dearest cell a shortcut may cross (null: only lethal and inflated cells stop it)",
    )  # fmt: skip
    smoother: SmootherParams | None = field(default_factory=SmootherParams)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    goal_tolerance_m: float = param(
        0.15, yaml="controller.goal_tolerance", unit="m", gt=0, doc="distance at which the goal is reached"
    )
    time_limit_s: float = param(120.0, yaml="limits.time", unit="s", gt=0, doc="sim time before a timeout")
    stop_on_collision: bool = param(True, doc="end the episode at the first collision")
    navigation: NavigationParams = field(default_factory=NavigationParams)
    timing: TimingSettings = field(default_factory=TimingSettings)
    """How long a plan and a command take to arrive (``timing``; default: no time)."""
    localization: LocalizationParams = field(default_factory=LocalizationParams)
    """What the robot's stack believes its pose is (``localization``; default: the truth)."""
    barn_score: BarnScoreParams | None = None
    """The BARN score's parameters, where the document names ``barn_score`` (a scenario's
    run result then carries its BARN score; a sweep's rows carry one either way, with
    BARN's parameters where it names none)."""

    def __post_init__(self) -> None:
        check(self)


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: a world, the episode settings, one start and goal, the
    outcome it expects, the ``--set`` overrides it was read with (KEY=VALUE), and the
    crowd's seed for the task."""

    SECTION: ClassVar[str] = ""

    name: str = param(doc="the scenario's name (default: the file name without suffix)")
    source: Path | None
    world: WorldSettings
    start: Pose2D = param(
        unit="m, rad", meaning="x, y, yaw in metres and radians", doc="the robot's start pose"
    )
    goal_xy_m: tuple[float, float] = param(yaml="goal", unit="m", meaning="x, y in metres", doc="the goal")
    episode: EpisodeSettings = field(default_factory=EpisodeSettings)
    expect: Outcome = param(Outcome.REACHED, choices=EXPECTABLE, doc="the outcome the scenario expects")
    overrides: tuple[str, ...] = ()
    crowd_seed: int | tuple[int, ...] | None = None
    """The crowd's seed for this task (None: ``people.crowd.seed``); a sweep gives each
    task its own, ``(people.crowd.seed, world, task)``: a seed sequence's entropy and
    spawn key."""

    def __post_init__(self) -> None:
        check(self)
        start = (self.start.x_m, self.start.y_m, self.start.yaw_rad)
        problem = value_problem(start, tuple[float, float, float], declaration(Scenario, "start"))
        if problem is not None:
            raise field_error(type(self), "start", problem)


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
    planner, controller = episode.planner.resolved(), episode.controller.resolved()
    return {
        "planner": {"method": planner.method, **_json_ready(planner.params)},
        "smooth": episode.smooth,
        "shortcut_max_cost": episode.shortcut_max_cost,
        "smoother": _json_ready(episode.smoother),
        "controller": {
            "type": controller.type,
            "top_speed_mps": speed.speed_mps if speed is not None else None,
            **_json_ready(controller.params),
        },
        "navigation": episode.navigation.mode,
        "robot": str(robot_file),
    }
