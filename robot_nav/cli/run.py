"""The ``robot-nav run`` subcommand: headless batches of scenarios."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from robot_nav.cli.codes import EXIT_FAILED, EXIT_OK, EXIT_USAGE
from robot_nav.cli.console import ProgressLine, first_time_for_user
from robot_nav.cli.set_option import add_set_option
from robot_nav.cli.video_options import add_video_options, video_spec

if TYPE_CHECKING:
    from robot_nav.render.recording import RecordingProgress
    from robot_nav.sim.result import RunResult

VIDEO_HINT = "run-video"
"""The marker of the ``add --video`` hint, shown after the first run without --video only."""

VIDEO_PLAIN_PROGRESS_EVERY_S = 10.0
"""Seconds of wall time between a video's progress lines when stderr is not a terminal."""

VIDEO_TERMINAL_PROGRESS_EVERY_S = 0.2
"""Seconds of wall time between redraws of a video's progress line on a terminal."""


def add_run_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``run`` on the CLI's subparsers."""
    run = subparsers.add_parser(
        "run",
        help="run scenarios headless",
        description="Run scenario files (or every *.yaml in folders) headless; exit 0 only if every "
        "scenario met its 'expect'.",
    )
    run.add_argument("scenarios", nargs="+", type=Path, metavar="SCENARIO")
    run.add_argument("--out", type=Path, default=Path("results"), help="output folder (default ./results)")
    run.add_argument(
        "--workers",
        type=int,
        default=1,
        help="run the scenarios in N worker processes, results as with one (default %(default)s)",
    )
    add_set_option(run)
    add_video_options(run, "also write an MP4 and a PNG per scenario")
    run.set_defaults(handler=cmd_run)


def outcome_reason(result: RunResult) -> str | None:
    """Why a run ended as it did, for its console line: for ``no_path`` the navigator's end
    reason with the last failed plan's detail (the planner's why, e.g. separate free
    regions) where the reason does not already hold it; for ``error`` the error; None
    for other outcomes."""
    if result.outcome == "error":
        return result.error
    if result.outcome != "no_path":
        return None
    navigation = result.navigation
    details = [plan.detail for plan in navigation.plans if not plan.found and plan.detail]
    parts = [navigation.end_reason] if navigation.end_reason else []
    if details and not any(details[-1] in part for part in parts):
        parts.append(details[-1])
    return ": ".join(parts) or None


def _progress(index: int, total: int, entry) -> None:
    name = entry.result.scenario if entry.result is not None else entry.file.stem
    outcome = entry.result.outcome if entry.result is not None else "invalid"
    reason = outcome_reason(entry.result) if entry.result is not None else None
    mark = "ok  " if entry.passed else "FAIL"
    why = f": {reason}" if reason else ""
    print(f"[{index}/{total}] {mark} {name}: {outcome}{why}", file=sys.stderr, flush=True)
    if entry.invalid is not None:
        print(f"robot-nav run: error: {entry.invalid}", file=sys.stderr, flush=True)


class VideoProgress:
    """Shows on stderr how far each video has got (sim seconds of the time limit, frames so
    far) on a :class:`~robot_nav.cli.console.ProgressLine`: redrawn in place on a terminal,
    otherwise a plain line at most every ``plain_every_s`` seconds of wall time; and a last
    line when the video is written."""

    def __init__(
        self, plain_every_s: float = VIDEO_PLAIN_PROGRESS_EVERY_S, clock: Callable[[], float] = time.monotonic
    ) -> None:
        self.plain_every_s, self.clock = plain_every_s, clock
        self._line: ProgressLine | None = None

    def __call__(self, progress: RecordingProgress) -> None:
        """Show one progress report of the recorder."""
        if self._line is None:  # one line per video
            self._line = ProgressLine(
                plain_every_s=self.plain_every_s,
                terminal_every_s=VIDEO_TERMINAL_PROGRESS_EVERY_S,
                clock=self.clock,
            )
        name, frames, sim_s, limit_s = (
            progress.scenario,
            progress.frames,
            progress.sim_time_s,
            progress.time_limit_s,
        )
        if progress.finished:
            plural = "s" if frames != 1 else ""
            self._line.show(f"{name}: video written, {frames} frame{plural}, {sim_s:.1f} s sim", last=True)
            self._line = None
        else:
            self._line.show(f"{name}: video at {sim_s:.1f} of {limit_s:g} s sim, frame {frames}")


def format_run_table(entries: Sequence) -> str:
    """The summary table printed after a batch."""
    header = (
        f"{'scenario':<34}{'expect':<11}{'outcome':<11}{'pass':<6}"
        f"{'arrival s':>10}{'sim s':>8}{'wall s':>8}{'RTF':>7}{'hits':>5}"
    )
    lines = [header, "-" * len(header)]
    for entry in entries:
        r = entry.result
        if r is None:
            lines.append(f"{entry.file.stem:<34}{'-':<11}{'invalid':<11}{'NO':<6}")
            continue
        arrival = f"{r.arrival_time_s:.2f}" if r.arrival_time_s is not None else "-"
        rtf = f"{r.sim_time_s / r.wall_time_s:.0f}x" if r.wall_time_s > 0 else "-"
        lines.append(
            f"{r.scenario:<34}{r.expected:<11}{r.outcome:<11}{'yes' if r.passed else 'NO':<6}"
            f"{arrival:>10}{r.sim_time_s:>8.2f}{r.wall_time_s:>8.2f}{rtf:>7}{len(r.collisions):>5}"
        )
    passed = sum(e.passed for e in entries)
    lines.append(f"{passed}/{len(entries)} scenarios met their expectation")
    results = [e.result for e in entries if e.result is not None]
    scores = [r.barn_score for r in results if r.barn_score is not None]
    if scores:
        mean = sum(scores) / len(scores)
        lines.append(f"BARN score: mean {mean:.4f} over the {len(scores)} that name barn_score")
    return "\n".join(lines)


def results_line(entries: Sequence, out: Path, video: bool) -> str:
    """The line after the table saying what the batch wrote in ``out``."""
    ran = sum(entry.result is not None for entry in entries)
    if not ran:
        if len(entries) == 1:
            return f"no scenario ran (it is invalid: see the error above); {out}/summary.json has its error"
        return (
            f"no scenario ran (all {len(entries)} are invalid: see the errors above); "
            f"{out}/summary.json lists them with their errors"
        )
    return (
        f"results in {out}/ (summary.json; one .json and .trajectory.csv for each of the {ran} "
        f"scenario{'s' if ran != 1 else ''} that ran"
        + (", .mp4 and .png" if video else "")
        + ", .scans.npz where it took lidar scans)"
    )


def cmd_run(args: argparse.Namespace) -> int:
    """Run the batch and choose the exit code."""
    from robot_nav.sim.batch import run_batch

    observers = None
    video = video_spec(args)
    if video is not None:
        from functools import partial

        observers = partial(video.observers, on_progress=VideoProgress())
    entries = run_batch(
        args.scenarios,
        args.out,
        progress=_progress,
        observers=observers,
        overrides=args.set,
        workers=args.workers,
    )
    print(format_run_table(entries))
    print(results_line(entries, args.out, args.video))
    ran = sum(entry.result is not None for entry in entries)
    if ran and not args.video and first_time_for_user(VIDEO_HINT):
        print("add --video to also write an MP4 and a still PNG per scenario (off-screen, through EGL)")
    if any(e.invalid is not None for e in entries):
        return EXIT_USAGE
    return EXIT_OK if all(e.passed for e in entries) else EXIT_FAILED
