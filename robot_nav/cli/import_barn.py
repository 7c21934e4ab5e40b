"""The ``robot-nav import-barn`` subcommand: BARN's worlds read from a checkout of
the-barn-challenge, written as MJCF scenes and in the compact form a sweep reads
(``worlds: {barn: {file: DIR/barn_worlds.npz}}``)."""

from __future__ import annotations

import argparse
from pathlib import Path

from robot_nav.cli.codes import EXIT_OK

WORLDS_FILE = "barn_worlds.npz"
"""The compact file import-barn writes into its output folder."""


def _world_numbers(text: str) -> list[int]:
    """``--worlds``' value: numbers and ranges separated by commas (``0-99,150``)."""
    numbers: list[int] = []
    try:
        for part in filter(None, (p.strip() for p in text.split(","))):
            low, _, high = part.partition("-")
            numbers.extend(range(int(low), int(high or low) + 1))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected world numbers such as 0-99,150, got {text!r}") from None
    return numbers


def add_import_barn_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``import-barn`` on the CLI's subparsers."""
    command = subparsers.add_parser(
        "import-barn",
        help="turn BARN's worlds (a checkout of the-barn-challenge) into MJCF scenes",
        description="Read BARN's worlds (jackal_helper/worlds/BARN/world_N.world and path_files/path_N.npy "
        "of a checkout of https://github.com/Daffan/the-barn-challenge) and write each as an MJCF scene "
        "(world_NNN.xml: cylinders of 0.075 m radius on BARN's 0.15 m lattice) and all of them in the "
        f"compact form a sweep reads ({WORLDS_FILE}: worlds: {{barn: {{file: ...}}}}).",
    )
    command.add_argument("checkout", type=Path, metavar="DIR", help="a checkout of the-barn-challenge")
    command.add_argument("--out", type=Path, required=True, help="the folder to write into")
    command.add_argument(
        "--worlds",
        type=_world_numbers,
        default=None,
        metavar="0-299",
        help="which worlds (numbers and ranges, default all 300)",
    )
    command.add_argument(
        "--lidar", action="store_true", help="put the cylinders off the map (seen by the lidar only)"
    )
    command.set_defaults(handler=cmd_import_barn)


def cmd_import_barn(args: argparse.Namespace) -> int:
    """Read, write and describe the worlds."""
    from robot_nav.benchmarks.barn import save_worlds
    from robot_nav.benchmarks.barn_import import read_checkout
    from robot_nav.benchmarks.barn_scene import write_barn_scene

    worlds = read_checkout(args.checkout, args.worlds)
    args.out.mkdir(parents=True, exist_ok=True)
    for world in worlds:
        write_barn_scene(world, args.out / f"world_{world.index:03d}.xml", mapped=not args.lidar)
    saved = save_worlds(args.out / WORLDS_FILE, worlds)
    cylinders = sum(int(world.occupied.sum()) for world in worlds)
    where = ", off the map" if args.lidar else ""
    print(
        f"{args.out}: {len(worlds)} BARN worlds ({cylinders} cylinders{where}) "
        f"as world_NNN.xml, and {saved.name} for a sweep's worlds: {{barn: {{file: {saved}}}}}"
    )
    return EXIT_OK
