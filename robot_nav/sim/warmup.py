"""Compiling robot_nav's numba kernels ahead of time: one short episode per set of
episode settings in a tiny built-in room, so that every kernel an episode uses (search,
node optimisation, smoothing, the controller, the costmap's inflation and live layers,
the lidar's marking) is compiled, or loaded from numba's on-disk cache, in this process.

A sweep runs this in its parent process before its workers start: the parent can tell
the user that it is compiling (see :func:`robot_nav.planning.kernels.compile_listener`),
and the workers then load every kernel from the cache instead of each compiling it at
once, silently.
"""

from __future__ import annotations

import contextlib
import math
import tempfile
from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path

import numpy as np

from robot_nav.control.registry import ControllerConfig, top_speed
from robot_nav.errors import NoPathFound
from robot_nav.geometry import Pose2D
from robot_nav.grid.rectangles import cover_with_rectangles
from robot_nav.metrics.difficulty import ObstacleField, path_difficulty
from robot_nav.planning.distance_field import distance_field
from robot_nav.planning.registry import PlannerConfig, make_planner
from robot_nav.runtime import set_up
from robot_nav.settings import EpisodeSettings, Scenario, WorldSettings
from robot_nav.sim.episode import run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.world import World, build_world

WARM_UP_ROOM_XML = """
<mujoco model="warm_up_room">
  <option timestep="0.002" integrator="implicitfast"/>
  <worldbody>
    <geom name="floor" type="plane" size="2.5 2.2 0.1"/>
    <geom name="north" type="box" size="1.6 0.05 0.3" pos="0 1.25 0.3"/>
    <geom name="south" type="box" size="1.6 0.05 0.3" pos="0 -1.25 0.3"/>
    <geom name="east" type="box" size="0.05 1.3 0.3" pos="1.55 0 0.3"/>
    <geom name="west" type="box" size="0.05 1.3 0.3" pos="-1.55 0 0.3"/>
    <geom name="divider" type="box" size="0.05 0.7 0.3" pos="0 -0.5 0.3"/>
    <geom name="unmapped_crate" type="box" size="0.15 0.15 0.3" pos="0.6 -0.15 0.3" group="3"/>
  </worldbody>
</mujoco>
"""
"""The warm-up room: 3 m x 2.4 m inside its walls, split by a mapped wall from the south
wall to y = 0.2 m, so that the route from :data:`WARM_UP_START` (west of it) to
:data:`WARM_UP_GOAL_XY_M` (east of it) turns round the wall's end (the smoother and the
controller have corners to take); an unmapped crate (geom group 3) stands on that route
east of the wall, hidden from the start, so the lidar marks it on the way, the live
costmap updates and the navigator replans round it."""

WARM_UP_START = Pose2D(-0.9, -0.6, math.pi / 2)
"""Where the warm-up robot starts: west of the dividing wall, facing north."""

WARM_UP_GOAL_XY_M = (0.9, -0.6)
"""The warm-up goal (metres): east of the dividing wall."""

WARM_UP_TIME_LIMIT_S = 20.0
"""The most sim time a warm-up episode runs (a shorter limit of the settings is kept)."""


def warm_up_kernels(episodes: Iterable[EpisodeSettings], planners: Iterable[PlannerConfig] = ()) -> None:
    """Compile (or load from numba's cache) in this process every numba kernel that an
    episode with each of ``episodes`` uses, and the search kernels of ``planners``.

    Runs one episode per distinct settings (their time limits cut to
    :data:`WARM_UP_TIME_LIMIT_S` first) in the built-in warm-up room (:data:`WARM_UP_ROOM_XML`,
    written to a temporary folder that is removed afterwards) with the built-in robot and
    the default world settings, then plans once with each of ``planners`` from the start
    to the goal on the room's map with the crate on it (as a sweep's yardstick does),
    measuring the path's difficulty (as a sweep row does) and a distance field (as
    path-filtered task sampling does).
    How the episodes end does not matter and is not returned; a planner that finds no
    path is no error either. Sets the process up first (:func:`robot_nav.runtime.set_up`),
    so the kernels land in robot_nav's cache folder, where the workers load them from.

    Raises SceneError when the built-in robot cannot be loaded (a broken install),
    ParameterError or UnknownName for a bad planner or controller config, OSError when
    no temporary folder can be written.
    """
    set_up()
    with tempfile.TemporaryDirectory(prefix="robot_nav_warm_up_") as folder:
        scene = Path(folder) / "warm_up_room.xml"
        scene.write_text(WARM_UP_ROOM_XML)
        world = build_world(WorldSettings(scene=scene))
        for scenario in warm_up_scenarios(world, episodes):
            run_episode(plan_episode(world, scenario))
        start = world.cell_of(WARM_UP_START.x_m, WARM_UP_START.y_m)
        goal = world.cell_of(*WARM_UP_GOAL_XY_M)
        for config in dict.fromkeys(planners):
            with contextlib.suppress(NoPathFound):
                plan = make_planner(config).plan(world.known_grid, start, goal)
                # a sweep row's difficulty, and the distance fields of path-filtered tasks
                path_difficulty(ObstacleField.of(world.known_grid), plan.world_points(world.grid.spec))
        distance_field(world.known_grid.traversable, start, world.grid.spec.resolution_m)


def warm_up_tool_kernels() -> None:
    """Compile (or load from numba's cache) in this process the kernels of the commands
    that run no episode: ``import-map``'s cover of the walls with boxes
    (:func:`~robot_nav.grid.rectangles.cover_with_rectangles`), on a 2 x 2 mask. A first
    run that compiles the episode's kernels calls this too, so that those commands find
    theirs in the cache afterwards. Raises nothing of its own."""
    cover_with_rectangles(np.ones((2, 2), dtype=bool))


def _within_speed(world: World, controller: ControllerConfig) -> ControllerConfig:
    """``controller`` with its top speed cut to what the warm-up robot's wheels can give
    (a sweep's own robot may be faster; the kernels compiled are the same)."""
    wanted, limit_mps = top_speed(controller), world.robot.max_speed_mps
    if wanted is None or limit_mps is None:
        return controller
    speed_mps = min(wanted.speed_mps, limit_mps)
    return replace(controller, params=replace(controller.resolved().params, **{wanted.field_name: speed_mps}))


def warm_up_scenarios(world: World, episodes: Iterable[EpisodeSettings]) -> list[Scenario]:
    """The warm-up episodes' scenarios in ``world`` (the warm-up room's), one per distinct
    :func:`warm_up_scenario` of ``episodes``, in the order first seen (settings that
    differ only in a time limit above :data:`WARM_UP_TIME_LIMIT_S` give one)."""
    return list(dict.fromkeys(warm_up_scenario(world, settings) for settings in episodes))


def warm_up_scenario(world: World, settings: EpisodeSettings) -> Scenario:
    """The warm-up episode's scenario in ``world`` (the warm-up room's): ``settings`` with
    the time limit at most :data:`WARM_UP_TIME_LIMIT_S`, from :data:`WARM_UP_START` to
    :data:`WARM_UP_GOAL_XY_M`, its controller no faster than the room's robot can drive."""
    time_limit_s = min(settings.time_limit_s, WARM_UP_TIME_LIMIT_S)
    return Scenario(
        name="warm_up",
        source=None,
        world=world.settings,
        start=WARM_UP_START,
        goal_xy_m=WARM_UP_GOAL_XY_M,
        episode=replace(
            settings, time_limit_s=time_limit_s, controller=_within_speed(world, settings.controller)
        ),
    )
