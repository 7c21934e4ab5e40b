"""The reference stack beside the first slice's, on the same tasks in the same run: every
bundled sweep (scenarios/sweeps/) once with the first slice's settings (no costmap in
planning, node optimisation up to the inflated cells, no corner smoothing, the first
pure-pursuit controller at the same speed) and once as it is, then the paired comparison
of the two (``robot-nav compare``: A the first slice, B the reference stack).

Prints, or with --write records in docs/results.md, one row per sweep: each stack's
success with its 95 % Wilson interval, the exact McNemar p-value, the outcome transitions
from the first slice to the reference stack, and the paired differences (reference -
first slice) of SPL, arrival time and path length over the tasks both reached with their
95 % bootstrap intervals; then lists every task the reference stack does not reach. With
--out, each sweep's compare.md, compare.json and compare.png go to DIR/<sweep>/.

    python scripts/compare_stacks.py [--tasks N] [--workers K] [--out DIR] [--write]
"""

from __future__ import annotations

import argparse
import tempfile
from dataclasses import replace
from pathlib import Path

from _results import REPO_ROOT, first_sentence, machine_line, replace_section

from robot_nav.control import ControllerConfig, PurePursuitParams
from robot_nav.sweep.backends import LocalBackend, default_workers
from robot_nav.sweep.compare import (
    PairedComparison,
    compare_outputs,
    difference_text,
    load_sweep_output,
    sweep_map,
    write_comparison,
)
from robot_nav.sweep.runner import SweepRun, run_sweep
from robot_nav.sweep.settings import Sweep
from robot_nav.sweep.spec import find_sweeps, load_sweep


def first_slice(sweep: Sweep) -> Sweep:
    """The sweep with the first slice's planning and control at the same speed."""
    episode = sweep.episode
    speed = getattr(episode.controller.params, "desired_linear_vel_mps", PurePursuitParams().max_speed_mps)
    return replace(
        sweep,
        episode=replace(
            episode,
            planner=episode.planner.with_params(cost_weight=0.0),
            shortcut_max_cost=None,
            smoother=None,
            controller=ControllerConfig("pure_pursuit", PurePursuitParams(max_speed_mps=speed)),
        ),
    )


def _rate(rate: float, interval: tuple[float, float]) -> str:
    return f"{100 * rate:.1f} [{100 * interval[0]:.1f}, {100 * interval[1]:.1f}]"


def _changes(comparison: PairedComparison) -> str:
    changes = comparison.transitions.changes()
    return ", ".join(f"{count} {a} → {b}" for a, b, count in changes) if changes else "none"


def _row(comparison: PairedComparison, first: SweepRun, reference: SweepRun) -> str:
    c = comparison
    arrival = c.difference("arrival_time_s")
    return (
        f"| {reference.sweep.name} | {c.tasks} | {_rate(c.success_a, c.success_a_ci95)} | "
        f"{_rate(c.success_b, c.success_b_ci95)} | {first.summary['collided_tasks']} / "
        f"{reference.summary['collided_tasks']} | {c.mcnemar_p:.3g} | {_changes(c)} | "
        f"{difference_text(c.difference('spl'))} | {len(arrival.tasks)} | {difference_text(arrival)} | "
        f"{difference_text(c.difference('path_length_m'))} |"
    )


def _arrival_note(name: str, comparison: PairedComparison) -> str:
    arrival = comparison.difference("arrival_time_s")
    if arrival.mean_a is None or arrival.mean_b is None:
        return f"- {name}: no task reached by both stacks."
    return (
        f"- {name}: over the {len(arrival.tasks)} tasks both reached the reference stack's mean arrival is "
        f"{arrival.mean_b / arrival.mean_a:.3f}x the first slice's ({arrival.mean_a:.2f} s -> "
        f"{arrival.mean_b:.2f} s); {comparison.verdict}."
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=first_sentence(__doc__))
    parser.add_argument("--tasks", type=int, default=None, help="override every sweep's task count")
    parser.add_argument("--workers", type=int, default=default_workers())
    parser.add_argument("--out", type=Path, default=None, help="keep each sweep's compare.md/json/png here")
    parser.add_argument("--write", action="store_true", help="update docs/results.md")
    args = parser.parse_args()
    tasks = f" --tasks {args.tasks}" if args.tasks else ""
    lines = [
        f"`python scripts/compare_stacks.py{tasks} --workers {args.workers}`; {machine_line()}. "
        "A: the first slice, B: the reference stack; differences are B - A over the tasks both "
        "reached, [95 % paired bootstrap interval].",
        "",
        "| sweep | tasks | first slice success % [95 % CI] | reference success % [95 % CI] "
        "| collided tasks (A / B) | McNemar p | outcome changes A → B | SPL B - A "
        "| tasks both reached | arrival s B - A | path length m B - A |",
        "|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|",
    ]
    notes: list[str] = []
    with tempfile.TemporaryDirectory() as tmp, LocalBackend(args.workers) as backend:
        for path in find_sweeps([REPO_ROOT / "scenarios" / "sweeps"]):
            sweep = load_sweep(path).with_tasks(count=args.tasks)
            first = run_sweep(first_slice(sweep), Path(tmp) / sweep.name / "first_slice", backend)
            reference = run_sweep(sweep, Path(tmp) / sweep.name / "reference", backend)
            output_a = load_sweep_output(first.folder, "A")
            comparison = compare_outputs(output_a, load_sweep_output(reference.folder, "B"))
            if args.out is not None:
                write_comparison(comparison, args.out / sweep.name, sweep_map(output_a))
            lines.append(_row(comparison, first, reference))
            notes.append(_arrival_note(sweep.name, comparison))
            for row in reference.rows:
                if not row.reached:
                    notes.append(
                        f"  - not reached: task {row.task} ({row.outcome}), start {list(row.start)}, "
                        f"goal {list(row.goal)}, stops {list(row.controller_stops)}"
                    )
            print(lines[-1], flush=True)
    body = "\n".join([*lines, "", *notes])
    print("\n".join(notes))
    if args.write:
        replace_section("stack-comparison", body)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
