"""Sweep throughput, measured in one run on the same tasks.

Three comparisons:

* ``sweep --workers 1`` beside ``robot-nav run`` over the same tasks written as scenario
  files (one world built per sweep instead of one per scenario; target >= 1.3x),
* ``--workers 2`` beside ``--workers 1`` (target >= 1.8x on a 2-core machine),
* the wall time of an episode beside a bare ``mj_step`` loop over the same sim time.

Every figure is end to end (a sweep includes sampling, its worker pool's start, the
summary and the figures; a batch includes reading each file and writing its results).

    python scripts/bench_sweep.py [--sweep FILE] [--tasks N] [--repeats R] [--write]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import mujoco
import yaml
from _results import REPO_ROOT, first_sentence, machine_line, replace_section
from compare_stacks import first_slice

from robot_nav.sim.batch import run_batch
from robot_nav.sim.world import build_world
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.settings import Sweep
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worlds import sample_tasks

DEFAULT_SWEEP = REPO_ROOT / "scenarios" / "sweeps" / "office_random.yaml"


FIRST_SLICE_KEYS = {
    "planner": {"cost_weight": 0, "shortcut_max_cost": None},
    "smoother": {"enabled": False},
}


def write_scenarios(sweep: Sweep, folder: Path, first: bool) -> list[Path]:
    """The sweep's tasks as scenario files (same scene and settings, defaults elsewhere;
    with ``first``, the first slice's planning and controller, as :func:`first_slice`)."""
    source = yaml.safe_load(sweep.source.read_text()) if sweep.source else {}
    tasks = sample_tasks(sweep, build_world(sweep.world))
    paths = []
    for task in tasks:
        doc = {k: v for k, v in source.items() if k not in ("tasks", "expect", "name")}
        if first:
            speed = sweep.episode.controller.params.max_speed_mps
            doc |= {**FIRST_SLICE_KEYS, "controller": {"type": "pure_pursuit", "max_speed": speed}}
        doc |= {
            "name": sweep.task_name(task.index),
            "scene": str(sweep.world.scene),
            "start": [task.start.x_m, task.start.y_m, task.start.yaw_rad],
            "goal": list(task.goal_xy_m),
        }
        path = folder / f"{sweep.task_name(task.index)}.yaml"
        path.write_text(yaml.safe_dump(doc))
        paths.append(path)
    return paths


def timed_sweep(sweep: Sweep, workers: int, out: Path) -> tuple[float, list[dict]]:
    """Wall seconds and rows of ``sweep`` with ``workers``, as robot-nav sweep runs it:
    the pool's workers started before the sweep's worlds and tasks are made ready."""
    backend = LocalBackend(workers)
    begin = time.perf_counter()
    try:
        backend.start()
        run = run_sweep(sweep, out, backend)
    finally:
        backend.close()
    return time.perf_counter() - begin, run.rows


def bare_step_s(sweep: Sweep, sim_time_s: float) -> float:
    """Wall time of a bare mj_step loop over ``sim_time_s`` on the sweep's world."""
    world = build_world(sweep.world)
    model, data = world.scene.model, world.data
    steps = round(sim_time_s / model.opt.timestep)
    begin = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return time.perf_counter() - begin


def _section(first_slice: bool, tasks: int) -> str:
    """The docs/results.md section of a run: the 200-task figures, a shorter sweep's
    (``--tasks 40``: where start-up weighs most), or the first slice's."""
    if first_slice:
        return "sweep-speed-first-slice"
    return "sweep-speed" if tasks == 200 else f"sweep-speed-{tasks}-tasks"


def main() -> int:
    parser = argparse.ArgumentParser(description=first_sentence(__doc__))
    parser.add_argument("--sweep", type=Path, default=DEFAULT_SWEEP)
    parser.add_argument("--tasks", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument(
        "--first-slice", action="store_true", help="with the first slice's planning and controller"
    )
    parser.add_argument("--write", action="store_true", help="update docs/results.md")
    args = parser.parse_args()
    sweep = load_sweep(args.sweep).with_tasks(count=args.tasks)
    if args.first_slice:
        sweep = first_slice(sweep)
    batch_s, serial_s, pair_s, bare_ratio = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        files = write_scenarios(sweep, root, args.first_slice)
        for repeat in range(args.repeats):
            begin = time.perf_counter()
            run_batch(files, root / f"batch{repeat}")
            batch_s.append(time.perf_counter() - begin)
            seconds, rows = timed_sweep(sweep, 1, root / f"serial{repeat}")
            serial_s.append(seconds)
            pair_s.append(timed_sweep(sweep, 2, root / f"pair{repeat}")[0])
            episode_s = sum(row.wall_time_s for row in rows)
            bare_ratio.append(episode_s / bare_step_s(sweep, sum(row.sim_time_s for row in rows)))
            print(
                f"repeat {repeat + 1}: run {batch_s[-1]:.1f} s, sweep x1 {serial_s[-1]:.1f} s, "
                f"sweep x2 {pair_s[-1]:.1f} s, episode / bare mj_step {bare_ratio[-1]:.2f}",
                flush=True,
            )
    n = args.tasks
    ratios_run = [b / s for b, s in zip(batch_s, serial_s, strict=True)]
    ratios_pair = [s / p for s, p in zip(serial_s, pair_s, strict=True)]
    rel = args.sweep.resolve().relative_to(REPO_ROOT)
    flag = " --first-slice" if args.first_slice else ""
    lines = [
        f"`python scripts/bench_sweep.py --sweep {rel} --tasks {n} --repeats {args.repeats}{flag}`; "
        f"{machine_line()}; medians of {args.repeats} repeats, each measuring all four in turn.",
        "",
        "| what | wall s | episodes / s | ratio (median of per-repeat ratios) | target |",
        "|---|---:|---:|---:|---:|",
        f"| `robot-nav run` over the {n} tasks as scenario files | {statistics.median(batch_s):.1f} | "
        f"{n / statistics.median(batch_s):.2f} | 1 | |",
        f"| `sweep --workers 1` | {statistics.median(serial_s):.1f} | {n / statistics.median(serial_s):.2f} | "
        f"{statistics.median(ratios_run):.2f}x of run | >= 1.3x |",
        f"| `sweep --workers 2` | {statistics.median(pair_s):.1f} | {n / statistics.median(pair_s):.2f} | "
        f"{statistics.median(ratios_pair):.2f}x of --workers 1 | >= 1.8x |",
        "",
        f"An episode (reset, plan, drive with monitors and controller, collect the result) takes "
        f"{statistics.median(bare_ratio):.2f}x the wall time of a bare `mj_step` loop over the same "
        "sim time on the same model (median of repeats).",
    ]
    print("\n".join(lines))
    if args.write:
        replace_section(_section(args.first_slice, n), "\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
