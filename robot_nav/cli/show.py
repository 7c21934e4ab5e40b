"""The ``robot-nav show`` subcommand: a scene's map, or a scenario's start, goal and plan
on it, as a PNG, before running anything (no OpenGL needed)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from robot_nav.errors import ScenarioError

if TYPE_CHECKING:  # numpy, matplotlib, numba and MuJoCo are imported when the command runs
    import numpy as np

    from robot_nav.people.settings import PeopleParams
    from robot_nav.render.map_view import MapView
    from robot_nav.settings import Scenario
    from robot_nav.sim.world import World


def add_show_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``show`` on the CLI's subparsers."""
    show = subparsers.add_parser(
        "show",
        help="draw a scene's grid (and a scenario's start, goal and plan) as a PNG",
        description="Rasterise and inflate a scene as a run would and draw the grid with metre "
        "axes and a legend; for a scenario also its start, goal and first plan. No GL needed.",
    )
    show.add_argument(
        "file", type=Path, metavar="FILE", help="a scenario or sweep .yaml, or an MJCF scene .xml"
    )
    show.add_argument("--out", type=Path, default=None, help="the PNG to write (default: ./<name>.png)")
    show.set_defaults(handler=cmd_show)


def file_view(path: Path) -> MapView:
    """The view of a scenario, sweep or scene file. Raises ScenarioError for another kind
    of file, and the errors of loading and building its world."""
    from robot_nav.render.map_view import MapView
    from robot_nav.scenario import load_document, scenario_from_dict
    from robot_nav.settings import WorldSettings
    from robot_nav.sim.first_plan import plan_episode
    from robot_nav.sim.world import build_world
    from robot_nav.sweep.spec import is_sweep_document, sweep_from_dict

    if path.suffix == ".xml":
        if not path.is_file():
            raise ScenarioError(f"{path}: file not found")
        world = build_world(WorldSettings(scene=path.resolve()))
        return MapView(
            path.stem, world.grid, world.known_grid, note="scene with the built-in robot's footprint"
        )
    if path.suffix not in (".yaml", ".yml"):
        raise ScenarioError(f"{path}: expected a scenario or sweep .yaml, or an MJCF scene .xml")
    source, document = load_document(path)
    if is_sweep_document(document):
        sweep = sweep_from_dict(document, source)
        world = build_world(sweep.world)
        note = f"sweep of {sweep.tasks.count} tasks (drawn when it runs)"
        people = sweep.world.people
        if people is not None and people.crowd_count:
            note += f"; a crowd of {people.crowd_count} drawn for each task"
        return MapView(
            sweep.name, world.grid, world.known_grid, note=note, patrol_routes_m=patrol_routes(people)
        )
    scenario = scenario_from_dict(document, source)
    world = build_world(scenario.world)
    episode = plan_episode(world, scenario)
    route = episode.route
    return MapView(
        scenario.name,
        world.grid,
        world.known_grid,
        **crowd_start(world, scenario),
        patrol_routes_m=patrol_routes(scenario.world.people),
        start=scenario.start,
        goal_xy_m=scenario.goal_xy_m,
        goal_tolerance_m=scenario.episode.goal_tolerance_m,
        grid_path_m=route.plan.world_points(world.grid.spec) if route is not None else None,
        path_m=episode.path_m if route is not None else None,
        note=None if route is not None else "no path from the start to the goal on the map",
    )


def patrol_routes(people: PeopleParams | None) -> tuple[np.ndarray, ...]:
    """Each patrol's waypoints as a ``(k, 2)`` array (none without people)."""
    import numpy as np

    if people is None:
        return ()
    return tuple(np.asarray(patrol.waypoints, dtype=np.float64).reshape(-1, 2) for patrol in people.patrols)


def crowd_start(world: World, scenario: Scenario) -> dict[str, object]:
    """Where a scenario's crowd starts (its seed's draw, as its run places them), as the
    :class:`MapView` keys ``people_xy_m`` and ``people_radius_m``; empty without a crowd."""
    import numpy as np

    from robot_nav.people.population import People

    people = world.people
    crowd = people.params.crowd if people is not None else None
    if people is None or crowd is None or crowd.count == 0:
        return {}
    seed = scenario.crowd_seed
    if isinstance(seed, tuple):
        seed = np.random.SeedSequence(seed[0], spawn_key=seed[1:])
    start = (scenario.start.x_m, scenario.start.y_m)
    drawn = People(people.params, people.space, start, world.robot.geometry.footprint_radius_m, seed)
    return {"people_xy_m": drawn.state.positions_m[: crowd.count].copy(), "people_radius_m": crowd.radius_m}


def cmd_show(args: argparse.Namespace) -> int:
    """Write the PNG and say where."""
    from robot_nav.render.map_view import write_map_png

    view = file_view(args.file)
    out = args.out if args.out is not None else Path(f"{view.title}.png")
    print(f"wrote {write_map_png(view, out)}")
    return 0
