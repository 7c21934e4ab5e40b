"""The ``robot-nav`` command: the only place that prints or chooses exit codes, one module
per subcommand (``plan``, ``bench``, ``run``, ``sweep``, ``show``, ``compare``,
``generate``, ``import-map``, ``import-barn``) and what
they share (``console``, ``video_options``, ``codes``).

Exit codes: 0 success, 1 a run or benchmark that did not meet its expectation, 2 a bad
argument or a bad input file (one line on stderr, no traceback), 130 stopped by SIGINT
(Ctrl-C) and 143 by SIGTERM (one line on stderr, after the command's clean-up).
"""

from __future__ import annotations

import argparse
import gc
import os
import sys
from collections.abc import Sequence

from robot_nav import __version__
from robot_nav.cli.codes import EXIT_USAGE
from robot_nav.cli.parser import CommandParser
from robot_nav.cli.stopping import Stopped, stop_on_signals
from robot_nav.errors import RobotNavError


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand. Building it imports nothing heavy (no
    NumPy, numba, MuJoCo, matplotlib): each command imports what it needs when it runs."""
    parser = CommandParser(prog="robot-nav", description="Indoor robot navigation testbed.")
    parser.add_argument("--version", action="version", version=f"robot-nav {__version__}")
    subparsers = parser.add_subparsers(dest="command", required=True, parser_class=CommandParser)
    from robot_nav.cli.bench import add_bench_command
    from robot_nav.cli.compare import add_compare_command
    from robot_nav.cli.generate import add_generate_command
    from robot_nav.cli.import_barn import add_import_barn_command
    from robot_nav.cli.import_map import add_import_map_command
    from robot_nav.cli.plan import add_plan_command
    from robot_nav.cli.run import add_run_command
    from robot_nav.cli.show import add_show_command
    from robot_nav.cli.sweep import add_sweep_command

    add_plan_command(subparsers)
    add_bench_command(subparsers)
    add_run_command(subparsers)
    add_sweep_command(subparsers)
    add_show_command(subparsers)
    add_compare_command(subparsers)
    add_generate_command(subparsers)
    add_import_map_command(subparsers)
    add_import_barn_command(subparsers)
    return parser


def console_main() -> int:
    """The ``robot-nav`` console script and ``python -m robot_nav``: :func:`main` on the
    command line's arguments. The process ends right after, so its objects are left for
    the system to reclaim (``gc.freeze``): the interpreter's teardown would otherwise
    spend about a third of a second freeing numba's and MuJoCo's."""
    code = main()
    gc.freeze()
    return code


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``robot-nav``; returns the exit code."""
    parser = build_parser()
    args, unknown = parser.parse_known_args(argv)
    if unknown:  # told by the subcommand's parser, so the error names its own --help
        subcommand = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        subcommand.choices[args.command].error(f"unrecognized arguments: {' '.join(unknown)}")
    from robot_nav.cli.console import compile_notice
    from robot_nav.runtime import set_up

    try:
        set_up()  # before any kernel runs: robot_nav's kernel cache and the work clock
        with stop_on_signals(), compile_notice():
            return int(args.handler(args))
    except Stopped as exc:
        hint = getattr(args, "stopped_hint", None)
        detail = f"; {hint(args)}" if hint is not None else ""
        print(f"robot-nav {args.command}: stopped by {exc}{detail}", file=sys.stderr)
        return exc.exit_code
    except RobotNavError as exc:
        print(f"robot-nav {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except RuntimeError as exc:
        if "MUJOCO_GL" not in str(exc):  # MuJoCo refuses a MUJOCO_GL value when it is imported
            raise
        print(
            f"robot-nav {args.command}: error: MuJoCo refuses MUJOCO_GL={os.environ.get('MUJOCO_GL')!r} "
            f"({exc}); unset it, or set MUJOCO_GL=egl or osmesa",
            file=sys.stderr,
        )
        return EXIT_USAGE
    except KeyboardInterrupt:  # Ctrl-C outside the main thread's handler
        print(f"robot-nav {args.command}: stopped by SIGINT", file=sys.stderr)
        return 130
