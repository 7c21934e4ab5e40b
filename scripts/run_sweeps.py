"""Run every bundled sweep (scenarios/sweeps/) and print, or with --write record in
docs/results.md, one row per sweep: success with its 95 % interval, outcomes, SPL and
arrival times.

    python scripts/run_sweeps.py [--tasks N] [--workers K] [--out DIR] [--write]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from _results import REPO_ROOT, machine_line, replace_section

from robot_nav.sweep.backends import LocalBackend, default_workers
from robot_nav.sweep.report import sweeps_table
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import find_sweeps, load_sweep


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", type=int, default=None, help="override every sweep's task count")
    parser.add_argument("--workers", type=int, default=default_workers())
    parser.add_argument("--out", type=Path, default=REPO_ROOT / "sweep_results")
    parser.add_argument("--write", action="store_true", help="update docs/results.md")
    args = parser.parse_args()
    runs = []
    with LocalBackend(args.workers) as backend:
        for path in find_sweeps([REPO_ROOT / "scenarios" / "sweeps"]):
            sweep = load_sweep(path).with_overrides(count=args.tasks)
            runs.append(run_sweep(sweep, args.out / sweep.name, backend))
            print(f"{sweep.name}: {runs[-1].summary['success_rate']:.3f}", file=sys.stderr, flush=True)
    table = sweeps_table([(run.sweep.name, run.summary) for run in runs])
    tasks = f" --tasks {args.tasks}" if args.tasks else ""
    body = "\n".join(
        [
            f"`python scripts/run_sweeps.py{tasks} --workers {args.workers}` "
            f"(the same as `robot-nav sweep scenarios/sweeps{tasks}`); {machine_line()}.",
            "",
            table,
        ]
    )
    print(body)
    if args.write:
        replace_section("sweeps", body)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
