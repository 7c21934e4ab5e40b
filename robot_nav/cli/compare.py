"""The ``robot-nav compare`` subcommand: stack B against stack A on the same sweep tasks."""

from __future__ import annotations

import argparse
from pathlib import Path

from robot_nav.cli.codes import EXIT_FAILED, EXIT_OK


def add_compare_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``compare`` on the CLI's subparsers."""
    compare = subparsers.add_parser(
        "compare",
        help="compare two sweep outputs of the same tasks, paired task by task",
        description="Compare stack B against stack A on the same tasks: two 'robot-nav sweep' output "
        "folders run from the same sweep file with the same --tasks and --seed. Prints the paired "
        "table (success with Wilson intervals, the exact McNemar test, paired differences B - A of "
        "SPL, arrival time and path length with bootstrap intervals) and writes compare.md, "
        "compare.json and compare.png. Exit 0, or 1 when B is significantly worse than A on "
        "success (McNemar p < --alpha), 2 for bad input.",
    )
    compare.add_argument("a", type=Path, metavar="A", help="the baseline's sweep output folder")
    compare.add_argument("b", type=Path, metavar="B", help="the changed stack's sweep output folder")
    compare.add_argument(
        "--out", type=Path, default=Path("compare"), help="output folder (default ./%(default)s)"
    )
    compare.add_argument(
        "--alpha",
        type=float,
        default=0.05,
        help="significance level of the verdict on success (default %(default)s)",
    )
    compare.set_defaults(handler=cmd_compare)


def cmd_compare(args: argparse.Namespace) -> int:
    """Compare, print the paired table, write the files and choose the exit code."""
    from robot_nav.report.maps import MAP_FILE
    from robot_nav.sweep.compare import (
        compare_outputs,
        comparison_table,
        load_sweep_output,
        sweep_map,
        write_comparison,
    )

    output_a, output_b = load_sweep_output(args.a, "A"), load_sweep_output(args.b, "B")
    comparison = compare_outputs(output_a, output_b, args.alpha)
    saved_map = sweep_map(output_a)
    written = write_comparison(comparison, args.out, saved_map, (output_a, output_b))
    print(f"{comparison.sweep}: B ({args.b}) against A ({args.a}), {comparison.tasks} tasks")
    if saved_map is None:
        print(
            f"A ({args.a}) has no {MAP_FILE} (many worlds, or a sweep run before sweeps saved their map): "
            "compare.png draws the changed tasks on plain axes"
        )
    print(comparison_table(comparison))
    changed = comparison.changed_tasks
    if changed:
        shown = ", ".join(f"{t.task} ({t.outcome_a} -> {t.outcome_b})" for t in changed[:10])
        print(f"{len(changed)} tasks changed outcome: {shown}" + (", ..." if len(changed) > 10 else ""))
    else:
        print("no task changed outcome")
    print(comparison.verdict)
    print(f"results in {args.out}/ ({', '.join(path.name for path in written)})")
    return EXIT_FAILED if comparison.b_significantly_worse else EXIT_OK
