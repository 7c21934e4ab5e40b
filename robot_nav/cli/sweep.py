"""The ``robot-nav sweep`` subcommand: many random tasks per scene, measured."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from robot_nav.cli.codes import EXIT_FAILED, EXIT_OK
from robot_nav.cli.console import ProgressLine
from robot_nav.cli.set_option import add_set_option
from robot_nav.cli.video_options import add_video_options, failed_video_spec, video_spec
from robot_nav.sweep import BACKENDS

OUTPUT_FILES = ("results.jsonl", "summary.json", "summary.md", "trajectories.png", "outcomes.png")

VIDEO_EVERY = 10
"""``--video-every``'s default: a sweep records tasks 0, 10, 20, ..."""


def add_sweep_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``sweep`` on the CLI's subparsers."""
    sweep = subparsers.add_parser(
        "sweep",
        help="run random start/goal tasks per scene and measure success",
        description="Run sweep files (a scenario file whose start and goal are replaced by "
        "'tasks: {count, seed, min_distance, clearance}'): every task is an episode; writes "
        "results.jsonl, summary.json, summary.md, trajectories.png and outcomes.png. Exit 0 when "
        "every sweep met its 'expect' (or has none), 1 when one did not, 2 for bad input.",
    )
    sweep.add_argument("sweeps", nargs="+", type=Path, metavar="SWEEP", help="sweep files or folders of them")
    sweep.add_argument(
        "--tasks",
        type=int,
        default=None,
        help="task count, per world over many worlds (overrides tasks.count)",
    )
    sweep.add_argument("--seed", type=int, default=None, help="task seed (overrides tasks.seed)")
    sweep.add_argument(
        "--worlds",
        type=int,
        default=None,
        help="in a sweep over many worlds, run only the first N (default all)",
    )
    sweep.add_argument(
        "--workers",
        type=int,
        default=None,
        help="worker processes (default one per core this process may use)",
    )
    sweep.add_argument(
        "--backend", choices=BACKENDS, default="local", help="where tasks run (default %(default)s)"
    )
    sweep.add_argument("--ray-address", default=None, help="a Ray cluster to join (--backend ray)")
    sweep.add_argument(
        "--out",
        type=Path,
        default=Path("sweep_results"),
        help="output folder, a subfolder per sweep when several are given (default ./%(default)s)",
    )
    sweep.add_argument("--resume", action="store_true", help="skip the tasks already in results.jsonl")
    chosen = sweep.add_mutually_exclusive_group()
    chosen.add_argument(
        "--task",
        type=int,
        default=None,
        metavar="K",
        help="run only task K, drawn as in the whole sweep (its row replaces its row in --out)",
    )
    chosen.add_argument(
        "--only",
        type=_task_numbers,
        default=None,
        metavar="K,L,...",
        help="run only these tasks (as --task does for one)",
    )
    chosen.add_argument(
        "--export-task",
        nargs=2,
        default=None,
        metavar=("K", "OUT.yaml"),
        help="write task K as a scenario file that robot-nav run reproduces exactly, and run nothing",
    )
    add_set_option(sweep)
    add_video_options(sweep, "record videos of every N-th task (see --video-every)", VIDEO_EVERY)
    sweep.add_argument(
        "--video-failed",
        action="store_true",
        help="record a video of every task that did not reach its goal (run again, rows unchanged)",
    )
    sweep.set_defaults(handler=cmd_sweep, stopped_hint=stopped_hint)


def stopped_hint(args: argparse.Namespace) -> str:
    """What the one line after a stopped sweep adds: where the finished rows are and how to
    run the rest."""
    return f"the finished tasks are in results.jsonl under {args.out}/; add --resume to run the rest"


def _task_numbers(text: str) -> list[int]:
    """``--only``'s value: task numbers separated by commas."""
    try:
        return [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected task numbers such as 3,17,42, got {text!r}") from None


class _ProgressDisplay:
    """A tqdm bar on a terminal; one plain line every few seconds otherwise (the rule of
    :class:`~robot_nav.cli.console.ProgressLine`)."""

    def __init__(self, label: str) -> None:
        self.label = label
        self._bar: Any = None
        self._line = ProgressLine()
        self._interactive = self._line.interactive
        self._begin_s = time.monotonic()
        self._first_done: int | None = None

    def __call__(self, done: int, total: int, reached: int) -> None:
        rate = f"{100.0 * reached / done:.1f} %" if done else "-"
        if self._interactive:
            if self._bar is None:
                from tqdm import tqdm

                self._bar = tqdm(total=total, initial=done, desc=self.label, unit="task", file=sys.stderr)
            else:
                self._bar.update(done - self._bar.n)
            self._bar.set_postfix_str(f"success {rate}", refresh=False)
            return
        if self._first_done is None:
            self._first_done = done
        elapsed = time.monotonic() - self._begin_s
        ran = done - self._first_done
        eta = f", about {elapsed / ran * (total - done):.0f} s left" if ran > 0 and done < total else ""
        text = f"{self.label}: {done}/{total} tasks, success {rate}, {elapsed:.0f} s{eta}"
        self._line.show(text, last=done == total)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


def cmd_sweep(args: argparse.Namespace) -> int:
    """Run every sweep and choose the exit code."""
    from robot_nav.sweep.backends import make_backend
    from robot_nav.sweep.report import summary_table, sweeps_table
    from robot_nav.sweep.runner import run_sweep
    from robot_nav.sweep.worker import YARDSTICK_PLANNER

    if args.export_task is not None:
        return _export(args)
    video = video_spec(args)
    video_failed = failed_video_spec(args)
    sweeps = _load_sweeps(args)
    only = [args.task] if args.task is not None else args.only
    names = [sweep.name for sweep in sweeps]
    duplicates = sorted({name for name in names if names.count(name) > 1})
    if duplicates:
        from robot_nav.errors import ScenarioError

        raise ScenarioError(f"two sweeps are named {duplicates[0]!r}; give each a distinct 'name'")
    from robot_nav.benchmarks.barn_sweep import barn_report_text
    from robot_nav.sim.warmup import warm_up_kernels

    backend = make_backend(args.backend, args.workers, args.ray_address)  # a bad option fails here
    runs = []
    episodes = [sweep.episode for sweep in sweeps]
    try:
        # every kernel the episodes use compiled (or loaded) here, announced when they have
        # to be compiled (the compile notice is this process's), while the pool's workers
        # start; they load the kernels from the cache
        backend.start()
        warm_up_kernels(episodes, [YARDSTICK_PLANNER])
        for sweep in sweeps:
            folder = args.out / sweep.name if len(sweeps) > 1 else args.out
            display = _ProgressDisplay(sweep.name)
            try:
                worlds_line = ProgressLine()

                def world_ready(
                    ready: int, total: int, line: ProgressLine = worlds_line, name: str = sweep.name
                ) -> None:
                    line.show(f"{name}: {ready}/{total} worlds ready, tasks drawn", last=ready == total)

                runs.append(
                    run_sweep(
                        sweep,
                        folder,
                        backend,
                        args.resume,
                        video,
                        display,
                        world_ready,
                        only=only,
                        video_failed=video_failed,
                    )
                )
            finally:
                display.close()
            print(summary_table(sweep.name, runs[-1].summary))
            barn = barn_report_text(sweep, runs[-1].rows, folder)  # BARN's sweeps only
            if barn:
                print(barn)
            print(f"results in {folder}/ ({', '.join(OUTPUT_FILES)})")
    finally:
        backend.close()
    if len(runs) > 1:
        print(sweeps_table([(run.sweep.name, run.summary) for run in runs]))
    return EXIT_OK if all(run.expect_met for run in runs) else EXIT_FAILED


def _load_sweeps(args: argparse.Namespace) -> list[Any]:
    """The sweeps named on the command line, with ``--set``, ``--tasks``, ``--seed`` and
    ``--worlds`` applied."""
    from robot_nav.sweep.spec import find_sweeps, load_sweep

    return [
        load_sweep(path, args.set).with_tasks(args.tasks, args.seed).with_worlds(args.worlds)
        for path in find_sweeps(list(args.sweeps))
    ]


def _export(args: argparse.Namespace) -> int:
    """``--export-task K OUT.yaml``: write task K of the one sweep given, run nothing."""
    from robot_nav.errors import ParameterError
    from robot_nav.sweep.export import export_task

    if args.video or args.video_failed or args.resume:
        raise ParameterError(
            "--export-task writes a scenario file and runs nothing: drop --video, --video-failed and --resume"
        )
    number_text, path = args.export_task
    try:
        number = int(number_text)
    except ValueError:
        raise ParameterError(f"--export-task K OUT.yaml: K is a task number, got {number_text!r}") from None
    sweeps = _load_sweeps(args)
    if len(sweeps) != 1:
        raise ParameterError(f"--export-task takes one sweep file, got {len(sweeps)}")
    written = export_task(sweeps[0], number, path, args.out)
    print(f"wrote {written}: task {number} of {sweeps[0].name}; run it with: robot-nav run {written}")
    return EXIT_OK
