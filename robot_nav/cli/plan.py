"""The ``robot-nav plan`` subcommand: one path on a map, printed, and as JSON and PNG."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from robot_nav.cli.codes import EXIT_OK

if TYPE_CHECKING:
    from robot_nav.cli.parser import CommandParser
    from robot_nav.grid.inflate import InflatedGrid
    from robot_nav.grid.loaders import LoadedMap


def add_plan_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``plan`` on the CLI's subparsers (its arguments are added when it is
    parsed: their help names the planners and heuristics, which imports numba)."""
    plan: CommandParser = subparsers.add_parser(
        "plan",
        help="plan one path on a map",
        description="Plan on a map. Start and goal are metres for ROS maps (.yaml) and "
        "cells (column, row as the file counts them) for MovingAI maps, arrays and images.",
    )
    plan.defer_arguments(_add_plan_arguments)
    plan.set_defaults(handler=cmd_plan)


def _add_plan_arguments(plan: argparse.ArgumentParser) -> None:
    """Every argument of ``plan``."""
    from robot_nav.planning.heuristics import HEURISTIC_KINDS
    from robot_nav.planning.registry import bundled_planner_names

    plan.add_argument("map", type=Path, help="a .map, .yaml, .npy, .png or .pgm file")
    plan.add_argument("--start", nargs=2, type=float, required=True, metavar=("X", "Y"))
    plan.add_argument("--goal", nargs=2, type=float, required=True, metavar=("X", "Y"))
    plan.add_argument(
        "--method",
        default="improved_astar",
        help=f"the planner: {', '.join(bundled_planner_names())}, an installed plugin's name or "
        "package.module:attr (default improved_astar)",
    )
    plan.add_argument(
        "--heuristic",
        default=None,
        choices=sorted(HEURISTIC_KINDS),
        help="default: octile for A*, line_euclidean for improved A*, none for Dijkstra",
    )
    plan.add_argument("--weight", type=float, default=None, help="heuristic weight (default 1)")
    plan.add_argument(
        "--increment-limit", type=float, default=None, help="improved_astar's f-increment limit (default 0.5)"
    )
    plan.add_argument("--neighbours", type=int, default=8, choices=(4, 8))
    plan.add_argument(
        "--inflate",
        type=float,
        default=0.0,
        metavar="R",
        help="inflate obstacles by R metres (the robot's radius; a map without a resolution "
        "counts 1 m a cell)",
    )
    plan.add_argument(
        "--resolution", type=float, default=None, help="metres per cell for maps that carry none"
    )
    plan.add_argument("--no-smooth", action="store_true", help="skip node optimisation")
    plan.add_argument("--json", type=Path, default=None, metavar="OUT")
    plan.add_argument("--png", type=Path, default=None, metavar="OUT")


def write_json(path: Path, payload: object) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(payload, indent=2) + "\n")


def _check_endpoints(
    loaded: LoadedMap,
    grid: InflatedGrid,
    endpoints: dict[str, tuple[Sequence[float], tuple[int, int]]],
    inflate_m: float,
) -> None:
    """Say in the user's own terms (the file's column and row, or metres) when a start or
    goal is not a free cell. Raises StartOccupied or GoalOccupied."""
    from robot_nav.errors import GoalOccupied, StartOccupied
    from robot_nav.grid.loaders import PointUnits
    from robot_nav.grid.occupancy import CellClass

    for role, (given, cell) in endpoints.items():
        found = grid.class_at(*cell)
        if found == CellClass.FREE:
            continue
        if loaded.units is PointUnits.METRES:
            where = f"({given[0]:g}, {given[1]:g}) m"
        else:
            counted = "from the top" if loaded.rows_down else "from the bottom"
            where = f"(column {given[0]:g}, row {given[1]:g} {counted}, as {loaded.source.name} counts them)"
        problem = {
            CellClass.OCCUPIED: "an obstacle",
            CellClass.UNKNOWN: "unknown",
            CellClass.INFLATED: f"within the inflation radius ({inflate_m:g} m) of an obstacle",
        }[found]
        error = StartOccupied if role == "start" else GoalOccupied
        raise error(
            f"--{role} {where} is {problem}; choose a free cell"
            + (" or lower --inflate" if found == CellClass.INFLATED else "")
        )


def cmd_plan(args: argparse.Namespace) -> int:
    """Plan, print, and write what was asked for."""
    from robot_nav.grid import inflate
    from robot_nav.grid.loaders import load_map
    from robot_nav.planning import PlannerConfig
    from robot_nav.planning.pipeline import plan_route
    from robot_nav.render.plan_image import plan_image, write_png

    loaded = load_map(args.map, args.resolution)
    grid = inflate(loaded.grid, args.inflate)
    start = loaded.point_to_cell(*args.start)
    goal = loaded.point_to_cell(*args.goal)
    _check_endpoints(loaded, grid, {"start": (args.start, start), "goal": (args.goal, goal)}, args.inflate)
    options = {"heuristic": args.heuristic, "weight": args.weight, "increment_limit": args.increment_limit}
    if hasattr(PlannerConfig.of(args.method).params, "neighbours"):  # not hybrid_astar, in (x, y, yaw)
        options["neighbours"] = args.neighbours
    config = PlannerConfig.of(
        args.method,
        count_expansions=args.png is not None,  # the picture colours expanded cells
        **{key: value for key, value in options.items() if value is not None},
    )
    route = plan_route(grid, start, goal, config, smooth=not args.no_smooth)
    plan = route.plan
    print(f"{config.label}: {plan.nodes_expanded} nodes expanded in {plan.search_wall_time_s * 1e3:.2f} ms")
    print(
        f"grid path: {len(plan.cells)} cells, {plan.length_cells:.3f} cells = {plan.length_m:.3f} m, "
        f"{route.grid_metrics.turns} turns"
    )
    print(
        f"optimised path: {len(route.path.points_m)} waypoints, {route.path.length_m:.3f} m, "
        f"{route.path_metrics.turns} turns, min clearance {route.path_metrics.min_clearance_m:.3f} m"
    )
    if args.json is not None:
        write_json(
            args.json,
            {
                "map": str(args.map),
                "method": plan.method,
                "heuristic": plan.heuristic,
                "start_cell": list(start),
                "goal_cell": list(goal),
                "nodes": plan.nodes_expanded,
                "search_wall_time_s": plan.search_wall_time_s,
                "length_cells": plan.length_cells,
                "length_m": plan.length_m,
                "turns": route.grid_metrics.turns,
                "cells": plan.cells.tolist(),
                "waypoints_m": route.path.points_m.tolist(),
                "smoothed_length_m": route.path.length_m,
                "smoothed_turns": route.path_metrics.turns,
                "heading_change_rad": route.path_metrics.heading_change_rad,
                "min_clearance_m": route.path_metrics.min_clearance_m,
            },
        )
    if args.png is not None:
        image = plan_image(
            grid,
            plan.expansions,
            plan.cells,
            plan.cells[route.key_indices],
            route.path.points_m,
            crop_unknown=True,
        )
        write_png(args.png, image)
    return EXIT_OK
