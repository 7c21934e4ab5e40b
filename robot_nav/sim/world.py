"""A world: a scene composed with its robot, compiled, rasterised and inflated once, then
reset to a new start pose for every episode and stepped (as dm_control resets and steps
a physics).

The robot is composed at the world origin; :meth:`World.reset` moves its free joint to
the episode's start pose. Nothing an episode does survives a reset: ``mj_resetData``
restores every state variable, so an episode gives the same result whatever ran before
it in the same world.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco

from robot_nav.config.reader import located, reported
from robot_nav.control.base import VelocityCommand
from robot_nav.costmap import Costmap, inflation_costmap
from robot_nav.costmap.inflation import InflationParams
from robot_nav.costmap.layers import LiveCostmap
from robot_nav.costmap.people_layer import PeopleLayer
from robot_nav.errors import ParameterError, SceneError, field_error, mention
from robot_nav.geometry import Pose2D
from robot_nav.grid.inflate import InflatedGrid, inflate
from robot_nav.grid.rasterize import RasterParams, rasterize_model
from robot_nav.kernel_clock import work_clock
from robot_nav.people import PeopleBodies, body_shapes
from robot_nav.planning.hybrid_astar import DEFAULT_FOOTPRINT, HybridAStarParams
from robot_nav.planning.planners import Planner
from robot_nav.planning.registry import PlannerConfig, make_planner
from robot_nav.robot.model import Robot
from robot_nav.runtime import set_up
from robot_nav.sensors.lidar import Lidar, LidarParams, find_lidar_site, robot_site_names
from robot_nav.settings import CostmapSettings, WorldSettings
from robot_nav.sim.clutter import UnmappedBox, scatter_clutter
from robot_nav.sim.guard import ProximityGuard
from robot_nav.sim.people import WorldPeople, people_edit, world_people
from robot_nav.sim.scene import ROBOT_PREFIX, ComposedScene, compose_scene

Cell = tuple[int, int]


@dataclass(frozen=True, eq=False)
class World:
    """Everything before an episode's first step that does not depend on its task.

    ``data`` is the one MjData every episode of this world steps; ``grid`` is the scene
    rasterised without the robot and inflated by the footprint's inscribed radius plus
    the margin (a round robot's one radius; :func:`planning_radii`); ``costmap`` its
    Nav2-style inflation costs (INSCRIBED within the inscribed radius plus one cell, and
    for a robot that is not round the "possibly in collision" cost within the
    circumscribed radius plus one cell). ``live_costmap`` layers the obstacles a sensor sees over them (reset
    with the world) and ``lidar`` is the robot's scanner (None when switched off).
    ``boxes`` are the unmapped clutter boxes in the scene (group 3, off ``grid``) and
    ``known_grid`` the map with every unmapped geom on it, boxes included, inflated like
    ``grid`` (``grid`` itself when the scene has no unmapped geom); sweeps sample on it.
    """

    settings: WorldSettings
    scene: ComposedScene
    data: mujoco.MjData
    grid: InflatedGrid
    known_grid: InflatedGrid
    boxes: tuple[UnmappedBox, ...]
    costmap: Costmap
    guard: ProximityGuard
    steps_per_tick: int
    rasterize_wall_time_s: float
    build_wall_time_s: float
    live_costmap: LiveCostmap
    lidar: Lidar | None
    people: WorldPeople | None = None
    """The world's people and moving boxes (None without)."""
    people_layer: PeopleLayer | None = None
    """The people layer over ``live_costmap``, the controller's costmap in replanning mode
    (None without people, or with ``costmap.people_layer`` off)."""
    _planners: dict[PlannerConfig, Planner] = field(default_factory=dict, repr=False)

    @property
    def robot(self) -> Robot:
        """The scene's robot."""
        return self.scene.robot

    @property
    def tick_s(self) -> float:
        """Seconds of sim time between two control ticks."""
        return self.steps_per_tick * float(self.scene.model.opt.timestep)

    @property
    def time_decimals(self) -> int:
        """The decimals of the scene's timestep: sim times are multiples of it, and an
        episode keeps them rounded to this many decimals (so 14.62 s, not the
        14.620000000001552 s that adding the timestep up gives)."""
        return timestep_decimals(float(self.scene.model.opt.timestep))

    def reset(self, start: Pose2D) -> None:
        """Restore the initial state with the robot's base at ``start`` (its pose in the
        robot file, turned by the start yaw and moved to the start position)."""
        model, data = self.scene.model, self.data
        mujoco.mj_resetData(model, data)
        self.robot.place(model, data, start)
        mujoco.mj_forward(model, data)
        self.live_costmap.reset()
        if self.people_layer is not None:
            self.people_layer.reset()
        if self.lidar is not None:
            self.lidar.reset()

    def apply(self, command: VelocityCommand) -> None:
        """Set the robot's wheel controls in ``data`` that drive it at ``command``."""
        self.robot.apply(self.data, command)

    def step_physics(self, steps: int) -> None:
        """Advance the physics ``steps`` steps in one call (the controls set hold
        throughout; the same as that many single steps)."""
        mujoco.mj_step(self.scene.model, self.data, steps)

    def planner(self, config: PlannerConfig) -> Planner:
        """The planner of ``config`` for this world's episodes, made once: its search
        buffers, sized to the world's grid, serve every plan and replan. Raises
        UnknownName or ParameterError for a bad config."""
        if config not in self._planners:
            self._planners[config] = make_planner(self._robots_own(config))
        return self._planners[config]

    def _robots_own(self, config: PlannerConfig) -> PlannerConfig:
        """``config`` with the robot's footprint where it is ``hybrid_astar``'s and the
        scenario left its ``footprint`` at the default square."""
        params = config.params
        if not isinstance(params, HybridAStarParams) or params.footprint != DEFAULT_FOOTPRINT:
            return config
        outline = self.robot.geometry.footprint.vertices_m()
        return config.with_params(footprint=tuple((float(x), float(y)) for x, y in outline))

    def cell_of(self, x_m: float, y_m: float) -> Cell:
        """The grid cell under a world point. Raises OutOfBounds off the grid."""
        return self.grid.spec.world_to_cell(x_m, y_m)


MAX_TIME_DECIMALS = 12
"""The most decimals sim times keep (a timestep with more, such as 1/600 s, is rounded to
this many: far below a step)."""


def timestep_decimals(timestep_s: float) -> int:
    """The fewest decimals (at most :data:`MAX_TIME_DECIMALS`) that write ``timestep_s``
    exactly as its shortest decimal form does: 3 for 0.002, 4 for 0.0005."""
    for decimals in range(MAX_TIME_DECIMALS + 1):
        if round(timestep_s, decimals) == timestep_s:
            return decimals
    return MAX_TIME_DECIMALS


def build_world(settings: WorldSettings) -> World:
    """Compose, compile, rasterise and inflate a scene with its robot.

    Raises ParameterError for a costmap inflation radius below the robot's inscribed
    radius, SceneError for a bad scene or robot (see
    :func:`robot_nav.robot.model.bind_robot`) or when the lidar is on and the robot has
    no site of the lidar's name; ParameterError naming ``unmapped.count`` when the
    unmapped boxes do not fit.
    """
    set_up()  # robot_nav's kernel cache and work clock, before the first kernel runs
    begin = work_clock()
    add_people = people_edit(settings.people)
    scene = compose_scene(settings.scene, settings.robot, add_people)
    model = scene.model
    data = scene.new_data()
    geometry = scene.robot.geometry
    moving = _people_bodies(model, settings)
    raster_begin = work_clock()
    try:
        occupancy = rasterize_model(
            model,
            data,
            geometry.height_band,
            scene.robot.body_ids | moving,
            RasterParams(settings.grid.resolution_m, settings.grid.border_m),
        )
    except SceneError as exc:
        raise SceneError(f"{settings.scene}: {exc}") from None
    rasterize_wall_time_s = work_clock() - raster_begin
    radii = planning_radii(scene.robot, settings.robot.footprint_padding_m)
    grid = inflate(occupancy, radii.inscribed_m + settings.grid.margin_m)
    clutter = scatter_clutter(settings, scene, data, geometry.height_band, occupancy, grid, add_people)
    scene, data, model = clutter.scene, clutter.data, clutter.scene.model
    people = None
    if settings.people is not None and not settings.people.empty:
        people = world_people(settings.people, model, data, scene.robot.body_ids, settings.grid.resolution_m)
    inflation = _inflation(settings, radii)
    costmap = inflation_costmap(grid, inflation)
    timestep = float(model.opt.timestep)
    steps_per_tick = max(1, round(1.0 / (settings.control_rate_hz * timestep)))
    guard = ProximityGuard(
        scene, data, grid.spec, steps_per_tick * timestep, people.body_ids if people else frozenset()
    )
    live = LiveCostmap(grid, costmap, settings.costmap.obstacle_layer)
    people_layer = None
    if people is not None and settings.costmap.people_layer.enabled:
        people_layer = PeopleLayer(live, settings.costmap.people_layer)
    with reported(scene.robot.path, SceneError):  # the site's key, said of the robot's file
        lidar = _lidar(scene, settings)
    return World(
        settings=settings,
        scene=scene,
        data=data,
        grid=grid,
        known_grid=clutter.known_grid,
        boxes=clutter.boxes,
        costmap=costmap,
        guard=guard,
        steps_per_tick=steps_per_tick,
        rasterize_wall_time_s=rasterize_wall_time_s,
        build_wall_time_s=work_clock() - begin,
        live_costmap=live,
        lidar=lidar,
        people=people,
        people_layer=people_layer,
    )


@dataclass(frozen=True)
class PlanningRadii:
    """The robot's two radii the maps are built from (metres, the footprint's outline, no
    cell added): ``inscribed_m`` inflates the planning grid (plus ``grid.margin``) and
    bounds the costmap's INSCRIBED cells; ``circumscribed_m`` (None for a round robot)
    bounds its "possibly in collision" cells."""

    inscribed_m: float
    circumscribed_m: float | None

    @property
    def round(self) -> bool:
        """Whether the robot is round (one radius)."""
        return self.circumscribed_m is None


def planning_radii(robot: Robot, padding_m: float = 0.0) -> PlanningRadii:
    """The radii of ``robot``'s footprint (``geometry.footprint``: the given one or its
    base's outline, padded by ``padding_m``). A round footprint gives one radius, the
    farthest collision point's distance (``footprint_radius_m``) plus the padding, as a
    disc robot always had; a polygon gives Nav2's inscribed and circumscribed radii."""
    geometry = robot.geometry
    footprint = geometry.footprint
    if footprint.is_circle:
        return PlanningRadii(geometry.footprint_radius_m + padding_m, None)
    return PlanningRadii(footprint.inscribed_radius_m, footprint.circumscribed_radius_m)


def _inflation(settings: WorldSettings, radii: PlanningRadii) -> InflationParams:
    """The costmap's inflation parameters for a robot of ``radii``. A cell is occupied
    when its centre is inside an obstacle, so a centre distance can exceed the distance to
    the obstacle's surface by up to a cell: each radius (centre distances at which the
    footprint may touch) is the footprint's plus one cell. Raises ParameterError naming
    ``costmap.inflation_radius`` when it is below the largest of them."""
    cell_m = settings.grid.resolution_m
    inscribed_m = radii.inscribed_m + cell_m
    circumscribed_m = None if radii.circumscribed_m is None else radii.circumscribed_m + cell_m
    try:
        return settings.costmap.params(inscribed_m, circumscribed_m)
    except ParameterError:
        radius, reach_m, outline_m = "inscribed", inscribed_m, radii.inscribed_m
        if radii.circumscribed_m is not None and circumscribed_m is not None:
            radius, reach_m, outline_m = "circumscribed", circumscribed_m, radii.circumscribed_m
        raise field_error(
            CostmapSettings,
            "inflation_radius_m",
            f"must be at least the robot's {radius} radius {reach_m:.3f} m "
            f"(footprint {outline_m:.3f} m plus one cell)",
        ) from None


def _people_bodies(model: mujoco.MjModel, settings: WorldSettings) -> frozenset[int]:
    """The ids of the people's bodies in a composed model (none without people)."""
    if settings.people is None or settings.people.empty:
        return frozenset()
    return frozenset(PeopleBodies.bind(model, body_shapes(settings.people)).body_ids)


def build_world_of(settings: WorldSettings, source: object) -> World:
    """:func:`build_world` for the file ``source`` (a path or a name) that asked for it:
    a bad parameter is a ScenarioError naming that file. Raises as :func:`build_world`
    otherwise."""
    try:
        return build_world(settings)
    except ParameterError as exc:
        raise located(source, exc) from None


def _site_listing(scene: ComposedScene) -> str:
    """The robot's site names, comma-separated, or a word that it has none."""
    names = robot_site_names(scene.model, ROBOT_PREFIX)
    return ", ".join(names) if names else "none (no site on the robot has a name)"


def _lidar(scene: ComposedScene, settings: WorldSettings) -> Lidar | None:
    """The robot's lidar (None when it is off). Raises ParameterError naming
    ``LidarParams.site`` when the robot has no site of that name, listing its sites."""
    params = settings.lidar
    if not params.enabled:
        return None
    site = find_lidar_site(scene.model, params.site, ROBOT_PREFIX)
    if site < 0:
        raise field_error(
            LidarParams,
            "site",
            f"the robot has no site named {params.site!r} (its sites: {_site_listing(scene)}); set it to "
            f"one of them, add one where the scanner sits, or set {mention(LidarParams, 'enabled')}: false",
            mentions=((LidarParams, "enabled"),),
        )
    return Lidar(scene.model, site, scene.robot.body_ids, params)
