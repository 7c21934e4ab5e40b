"""The ``robot-nav generate`` subcommand: a seeded building written as an MJCF world,
checked on its own inflated grid (every room reachable by the robot)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from robot_nav.cli.codes import EXIT_OK

OPTIONS = (
    ("width", float, "overall width x in metres"),
    ("depth", float, "overall depth y in metres"),
    ("rooms", int, "room count (a corridor is not one)"),
    ("corridor_width", float, "metres; > 0 adds a corridor spine with rooms both sides"),
    ("door_width_min", float, "narrowest door in metres"),
    ("door_width_max", float, "widest door in metres"),
    ("loop_probability", float, "chance of an extra door between neighbouring spaces (0: a tree, no loops)"),
    ("furniture_density", float, "share of each room's floor furnished (0-0.5)"),
)
"""The generator options the command offers (``BuildingParams``' declared names, with units)."""


def add_generate_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``generate`` on the CLI's subparsers."""
    generate = subparsers.add_parser(
        "generate",
        help="write a seeded building as an MJCF world",
        description="Generate a building (rooms, corridors, doors with loops, furniture) from a seed and "
        "write it as an MJCF world that every robot-nav command runs; the same seed and options always "
        "give the same file. The building is checked on its own inflated grid (the built-in robot, or "
        "--robot, reaches every room) and redrawn, boundedly, when it is not.",
    )
    generate.add_argument("--seed", type=int, required=True, help="the building's seed (>= 0)")
    generate.add_argument("--out", type=Path, required=True, help="the MJCF file to write")
    generate.add_argument(
        "--preset",
        choices=("apartment", "office"),
        default="apartment",
        help="defaults to start from (%(default)s)",
    )
    for name, kind, text in OPTIONS:
        generate.add_argument(f"--{name.replace('_', '-')}", type=kind, default=None, help=text)
    generate.add_argument("--robot", type=Path, default=None, help="a robot MJCF to check the building with")
    generate.add_argument(
        "--json", type=Path, default=None, metavar="OUT", help="also write the building's record"
    )
    generate.set_defaults(handler=cmd_generate)


def cmd_generate(args: argparse.Namespace) -> int:
    """Generate, write, check and describe the building."""
    from robot_nav.config import yaml_keys
    from robot_nav.errors import ParameterError
    from robot_nav.robot.spec import RobotSpec
    from robot_nav.settings import WorldSettings
    from robot_nav.worlds import BuildingParams, building_preset, generate_world

    changes = {
        yaml_keys(BuildingParams)[name]: getattr(args, name)
        for name, _, _ in OPTIONS
        if getattr(args, name) is not None
    }
    if args.seed < 0:
        raise ParameterError(f"--seed must be >= 0, got {args.seed}")
    params = building_preset(args.preset, **changes)
    out = args.out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    robot = RobotSpec(file=args.robot.resolve()) if args.robot is not None else RobotSpec()
    generated = generate_world(params, args.seed, out, WorldSettings(scene=out, robot=robot))
    metrics = generated.metrics
    print(
        f"{out}: {metrics.room_count} rooms, {metrics.corridor_count} corridors, {metrics.door_count} doors "
        f"({metrics.cycle_count} loops in the room graph), {metrics.free_area_m2:.1f} m2 free for the robot; "
        f"draw {generated.building.draw} of seed {args.seed}"
    )
    if args.json is not None:
        record = {"seed": args.seed, "metrics": metrics.to_dict(), **generated.building.record()}
        args.json.write_text(json.dumps(record, indent=1) + "\n")
    return EXIT_OK
