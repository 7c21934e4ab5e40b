"""BARN worlds as MJCF scenes, written with robot_nav's world writer
(:func:`robot_nav.worlds.mjcf.world_xml`): one cylinder geom per occupied lattice point,
0.075 m in radius and 0.5 m high (BARN's 1 m cylinders stand half in the ground), on a
concrete floor that reaches past the goal.

``mapped=False`` puts every cylinder in the unmapped geom group
(:data:`robot_nav.grid.rasterize.UNMAPPED_GROUP`): the planner's map is then empty, the
lidar alone sees the obstacles (BARN's move_base stacks run so, with no prior map).
"""

from __future__ import annotations

from pathlib import Path

from robot_nav.benchmarks.barn import (
    CYLINDER_HEIGHT_M,
    CYLINDER_RADIUS_M,
    LATTICE_M,
    LATTICE_ORIGIN_M,
    LATTICE_SHAPE,
    BarnRules,
    BarnWorld,
)
from robot_nav.grid.rasterize import UNMAPPED_GROUP
from robot_nav.worlds.mjcf import Floor, number, numbers, world_xml

FLOOR_MARGIN_M = 2.25
"""Floor beyond the lattice's sides and below its bottom row (metres)."""
FLOOR_BEYOND_GOAL_M = 2.0
"""Floor beyond the goal (metres)."""
CYLINDER_RGBA = "0.15 0.38 0.72 1"
"""BARN's cylinder colour."""


def barn_floor(rules: BarnRules | None = None) -> Floor:
    """The floor: the lattice plus :data:`FLOOR_MARGIN_M` on three sides, up to
    :data:`FLOOR_BEYOND_GOAL_M` past the goal."""
    rules = rules or BarnRules()
    half = LATTICE_M / 2.0
    x0 = LATTICE_ORIGIN_M[0] - half - FLOOR_MARGIN_M
    x1 = LATTICE_ORIGIN_M[0] + (LATTICE_SHAPE[1] - 1) * LATTICE_M + half + FLOOR_MARGIN_M
    y0 = LATTICE_ORIGIN_M[1] - half - FLOOR_MARGIN_M
    y1 = max(rules.goal_xy_m[1], LATTICE_ORIGIN_M[1] + LATTICE_SHAPE[0] * LATTICE_M) + FLOOR_BEYOND_GOAL_M
    return Floor(((x0 + x1) / 2.0, (y0 + y1) / 2.0), ((x1 - x0) / 2.0, (y1 - y0) / 2.0), "concrete_floor")


def barn_scene_xml(world: BarnWorld, mapped: bool = True, rules: BarnRules | None = None) -> str:
    """The MJCF scene of ``world`` (standalone; no robot): its cylinders, on the map
    (``mapped``) or seen by the lidar only."""
    rules = rules or BarnRules()
    group = "" if mapped else f' group="{UNMAPPED_GROUP}"'
    half_z = number(CYLINDER_HEIGHT_M / 2.0)
    size = numbers(CYLINDER_RADIUS_M, CYLINDER_HEIGHT_M / 2.0)
    geoms = [
        f'<geom type="cylinder" size="{size}" pos="{numbers(x, y)} {half_z}" rgba="{CYLINDER_RGBA}"{group}/>'
        for x, y in world.cylinder_centres_m().tolist()
    ]
    start, goal = rules.start, rules.goal_xy_m
    header = [
        f"BARN world {world.index} (https://github.com/Daffan/the-barn-challenge, MIT licence,",
        "Copyright (c) 2022 Zifan Xu), written by robot_nav.benchmarks.barn_scene:",
        f"{len(geoms)} cylinders of radius {number(CYLINDER_RADIUS_M)} m on a {number(LATTICE_M)} m lattice,",
        "the map's obstacles" if mapped else f"in group {UNMAPPED_GROUP}, off the map (lidar only)",
        f"BARN's task: start {numbers(start.x_m, start.y_m, start.yaw_rad)}, goal {numbers(*goal)}.",
    ]
    body = ['<body name="barn">', *(f"  {g}" for g in geoms), "</body>"]
    return world_xml(f"barn_world_{world.index}", header, barn_floor(rules), body)


def write_barn_scene(
    world: BarnWorld, path: str | Path, mapped: bool = True, rules: BarnRules | None = None
) -> Path:
    """Write :func:`barn_scene_xml` to ``path`` (its folder made) and return the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(barn_scene_xml(world, mapped, rules))
    return path
