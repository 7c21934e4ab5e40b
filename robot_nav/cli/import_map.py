"""The ``robot-nav import-map`` subcommand: a ROS map_server map (YAML + image) written as
an MJCF world with its occupied cells as wall boxes."""

from __future__ import annotations

import argparse
from pathlib import Path

from robot_nav.cli.codes import EXIT_OK

OPTIONS = (
    ("unknown", str, "what unknown cells become: wall (default) or free"),
    ("min_speck_cells", int, "wall groups smaller than this many cells are dropped (default 2)"),
    ("close_gaps", float, "close gaps in walls narrower than this, metres (default 0: none)"),
    (
        "spray_width",
        float,
        "close free spray (laser rays through doorways) narrower than this, metres (default 0.3)",
    ),
    ("min_free_region", float, "fill free regions smaller than this, m2 (default 2)"),
    ("reachable_width", float, "keep only the free space a disk this wide reaches, metres (default 0: all)"),
    ("crop_margin", float, "crop to the free space plus this margin, metres (default 1)"),
    ("wall_height", float, "wall boxes' height, metres (default 1.2)"),
)
"""The import options the command offers (``MapImportParams``' declared names, with units)."""


def add_import_map_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``import-map`` on the CLI's subparsers."""
    command = subparsers.add_parser(
        "import-map",
        help="turn a ROS map_server map into an MJCF world",
        description="Read a ROS map_server map (YAML + PGM/PNG, Nav2's thresholds, negate and origin yaw), "
        "clean its scan noise and write an MJCF world whose walls are boxes covering the occupied cells "
        "(world coordinates are the map's).",
    )
    command.add_argument("map", type=Path, metavar="MAP.yaml", help="the map's YAML file")
    command.add_argument("--out", type=Path, required=True, help="the MJCF file to write")
    for name, kind, text in OPTIONS:
        command.add_argument(f"--{name.replace('_', '-')}", type=kind, default=None, help=text)
    command.add_argument(
        "--unmapped",
        action="store_true",
        help="put the walls in geom group 3: the lidar sees them and the robot hits them, "
        "but they are never on the map (as a sweep's unmapped boxes)",
    )
    command.set_defaults(handler=cmd_import_map)


def cmd_import_map(args: argparse.Namespace) -> int:
    """Import, write and describe the world."""
    from robot_nav.config import problem_of, yaml_key, yaml_keys
    from robot_nav.errors import ParameterError
    from robot_nav.worlds import MapImportParams, import_ros_map

    changes = {
        yaml_keys(MapImportParams)[name]: getattr(args, name)
        for name, _, _ in OPTIONS
        if getattr(args, name) is not None
    }
    if args.unmapped:
        changes["unmapped"] = True
    try:
        params = MapImportParams(**changes)
    except ParameterError as exc:  # the option's flag, for the map it was to import
        option = "--" + yaml_key(MapImportParams, exc.field or "").replace("_", "-")
        raise ParameterError(f"{args.map}: option {option}: {problem_of(exc)}") from None
    imported = import_ros_map(args.map, params, header=(f"From {args.map.name} by robot-nav import-map.",))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(imported.xml)
    spec = imported.cleaned.spec
    print(
        f"{args.out}: {imported.box_count} wall boxes over {spec.width_m:.1f} x {spec.height_m:.1f} m "
        f"({spec.cols} x {spec.rows} cells of {spec.resolution_m:g} m)"
        + (", unmapped: seen by the lidar, never on the map" if args.unmapped else "")
    )
    return EXIT_OK
