"""The ``robot-nav sweep`` subcommand: many random tasks per scene, measured."""

from __future__ import annotations

import argparse
import threading
import time
from pathlib import Path
from typing import Any, TextIO

from robot_nav.cli.codes import EXIT_FAILED, EXIT_OK
from robot_nav.cli.console import PLAIN_PROGRESS_EVERY_S, ProgressLine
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


class ProgressDisplay:
    """A tqdm bar on a terminal; one plain line every few seconds otherwise (the rule of
    :class:`~robot_nav.cli.console.ProgressLine`).

    The sweep reports only when a task finishes, and one recorded task can take minutes;
    so, after the first report and until :meth:`close` (or the last task), a daemon
    thread shows the last state again every ``every_s`` seconds (its elapsed time
    brought up to date), and the lines keep coming while a task is running."""

    def __init__(
        self, label: str, every_s: float = PLAIN_PROGRESS_EVERY_S, stream: TextIO | None = None
    ) -> None:
        self.label = label
        self.every_s = every_s
        self._bar: Any = None
        self._line = ProgressLine(stream, plain_every_s=every_s)
        self._interactive = self._line.interactive
        self._begin_s = time.monotonic()
        self._first_done: int | None = None
        self._state: tuple[int, int, int] | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._ticker: threading.Thread | None = None

    def __call__(self, done: int, total: int, reached: int) -> None:
        with self._lock:
            self._state = (done, total, reached)
            self._show(done, total, reached)
        if done >= total:
            self._stop.set()
        elif self._ticker is None:
            self._ticker = threading.Thread(target=self._tick, name="sweep-progress", daemon=True)
            self._ticker.start()

    def _tick(self) -> None:
        """Show the last state again every ``every_s`` seconds until stopped."""
        while not self._stop.wait(self.every_s):
            with self._lock:
                if self._state is None or self._stop.is_set():
                    return
                if self._bar is not None:
                    self._bar.refresh()
                else:
                    self._show(*self._state)

    def _show(self, done: int, total: int, reached: int) -> None:
        rate = f"{100.0 * reached / done:.1f} %" if done else "-"
        if self._interactive:
            if self._bar is None:
                from tqdm import tqdm

                stream = self._line.stream
                self._bar = tqdm(total=total, initial=done, desc=self.label, unit="task", file=stream)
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
        """Stop the repeating line and close the bar."""
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join()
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
    from robot_nav.sim.warmup import warm_up_kernels
    from robot_nav.sweep.barn import barn_report_text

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
            display = ProgressDisplay(sweep.name)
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
            for line in closing_lines(args, runs[-1].videos, folder):
                print(line)
    finally:
        backend.close()
    if len(runs) > 1:
        print(sweeps_table([(run.sweep.name, run.summary) for run in runs]))
    return EXIT_OK if all(run.expect_met for run in runs) else EXIT_FAILED


def closing_lines(args: argparse.Namespace, videos: tuple[int, ...], folder: Path) -> list[str]:
    """The lines after a sweep's table: why no video was recorded where one was asked for
    and none was (``videos``: the tasks recorded), then where the results are, ``videos/``
    among them when videos were written."""
    lines = []
    if (args.video or args.video_failed) and not videos:
        lines.append(f"no video recorded: {_why_no_video(args)}")
    files = [*OUTPUT_FILES, "videos/"] if videos else list(OUTPUT_FILES)
    lines.append(f"results in {folder}/ ({', '.join(files)})")
    return lines


def _why_no_video(args: argparse.Namespace) -> str:
    """Why a sweep asked for videos recorded none (one clause)."""
    if args.video and args.resume:
        every = args.video_every if args.video_every is not None else VIDEO_EVERY
        return (
            f"the tasks --video-every {every} records were already in results.jsonl and --resume "
            "ran none of them again; name the tasks to record with --task K or --only K,L,..."
        )
    if args.video_failed and not args.video:
        return (
            "no task failed that has no video yet "
            "(--video-failed records the tasks that did not reach their goal)"
        )
    return "no task ran"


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
