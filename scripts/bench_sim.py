"""Simulation speed per scene: rasterisation time and the runner's real-time factor beside
a bare mj_step loop on the same compiled model, in the same run; then the cost of sensing
and replanning: the wall time of the same episodes in replanning and in static mode, and
the lidar's cost per scan beside one bare mj_multiRay call; and the cost of people: the
same tasks of each bundled crowd sweep with its crowd of six and with nobody, in turn; and
BARN at speed: the bundled Jackal (footprint check, braking, lidar only) in every
``--barn-step``-th BARN world at 2 m/s, each episode's real-time factor beside a bare
mj_step loop on the same world's model.

    python scripts/bench_sim.py [--repeats N] [--tasks N] [--part {all,scenes,people,barn}]
        [--barn-step K] [--write]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
from _results import REPO_ROOT, first_sentence, machine_line, replace_section

from robot_nav.grid.rasterize import HeightBand, RasterParams, rasterize_model
from robot_nav.scenario import load_scenario
from robot_nav.sim.episode import run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.runner import prepare_run
from robot_nav.sim.world import build_world
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import RESULTS_FILE, run_sweep
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worlds import sample_tasks

PEOPLE_SWEEPS = ["apartment_crowd_reacting", "office_crowd_reacting", "warehouse_crowd_reacting"]
SCENARIOS = ["apartment_living_to_study", "office_west_to_meeting", "warehouse_aisle_to_dock"]
BARN_SWEEP = REPO_ROOT / "scenarios" / "barn" / "barn_lidar.yaml"
BARN_SPEED_MPS = 2.0


def _bare_rtf(model: mujoco.MjModel, steps: int) -> float:
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    begin = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return steps * model.opt.timestep / (time.perf_counter() - begin)


def _synthetic_scene(size_m: float = 20.0, objects: int = 400, seed: int = 0) -> str:
    rng = np.random.default_rng(seed)
    parts = [f'<geom type="plane" size="{size_m / 2} {size_m / 2} 0.1" pos="{size_m / 2} {size_m / 2} 0"/>']
    for index in range(objects):
        x, y = rng.uniform(0.5, size_m - 0.5, 2)
        yaw = rng.uniform(0, np.pi)
        kind = ["box", "cylinder", "capsule", "ellipsoid"][index % 4]
        size = {
            "box": "0.3 0.15 0.4",
            "cylinder": "0.2 0.4",
            "capsule": "0.1 0.3",
            "ellipsoid": "0.3 0.2 0.4",
        }[kind]
        parts.append(f'<geom type="{kind}" size="{size}" pos="{x:.3f} {y:.3f} 0.4" euler="0 0.3 {yaw:.3f}"/>')
    return "<mujoco><compiler angle='radian'/><worldbody>" + "".join(parts) + "</worldbody></mujoco>"


def _with_mode(scenario, mode: str):
    navigation = replace(scenario.episode.navigation, mode=mode)
    return replace(scenario, episode=replace(scenario.episode, navigation=navigation))


def _mode_times(sweep_name: str, tasks: int, repeats: int) -> dict[str, list[float]]:
    """Per task: the median over ``repeats`` of the replanning / static wall-time ratio
    (the two modes run in turn), and each mode's wall and sim seconds."""
    sweep = load_sweep(REPO_ROOT / "scenarios" / "sweeps" / f"{sweep_name}.yaml").with_tasks(count=tasks)
    world = build_world(sweep.world)
    figures: dict[str, list[float]] = {
        "ratio": [],
        "static_wall": [],
        "replanning_wall": [],
        "static_sim": [],
        "replanning_sim": [],
        "plans": [],
        "scans": [],
    }
    for task in sample_tasks(sweep, world):
        scenario = sweep.scenario(task)
        ratios, walls = [], {"static": [], "replanning": []}
        for repeat in range(repeats):
            for mode in ("static", "replanning"):
                begin = time.perf_counter()
                result = run_episode(plan_episode(world, _with_mode(scenario, mode)))
                walls[mode].append(time.perf_counter() - begin)
                if repeat == 0:  # every repeat drives the same episode
                    figures[f"{mode}_sim"].append(result.sim_time_s)
                    if mode == "replanning":
                        figures["plans"].append(len(result.navigation.plans))
                        figures["scans"].append(len(result.scans))
            ratios.append(walls["replanning"][-1] / walls["static"][-1])
        figures["ratio"].append(statistics.median(ratios))
        figures["static_wall"].append(statistics.median(walls["static"]))
        figures["replanning_wall"].append(statistics.median(walls["replanning"]))
    return figures


def _lidar_cost(repeats: int) -> tuple[float, float, float]:
    """Median microseconds of one scan, one bare mj_multiRay call with the same rays, and
    one live-costmap update with that scan, in the apartment with its hidden box in view."""
    scenario = load_scenario(REPO_ROOT / "scenarios" / "apartment_hidden_box.yaml")
    world = build_world(scenario.world)
    world.reset(scenario.start)
    lidar, model, data = world.lidar, world.scene.model, world.data
    assert lidar is not None
    rays = lidar.params.rays
    directions = np.zeros((rays, 3))
    geom_ids, distances = np.zeros(rays, np.int32), np.zeros(rays)
    scan_us, bare_us, update_us = [], [], []
    calls = 200
    for _ in range(repeats):
        begin = time.perf_counter()
        for _ in range(calls):
            scan = lidar.scan(data)
        scan_us.append((time.perf_counter() - begin) / calls * 1e6)
        directions[:, 0], directions[:, 1] = np.cos(scan.angles_rad), np.sin(scan.angles_rad)
        flat = directions.ravel()
        site = data.site_xpos[lidar.site_id]
        begin = time.perf_counter()
        for _ in range(calls):
            mujoco.mj_multiRay(
                model,
                data,
                site,
                flat,
                None,
                1,
                world.robot.base_body_id,
                geom_ids,
                distances,
                None,
                rays,
                lidar.params.range_max_m,
            )
        bare_us.append((time.perf_counter() - begin) / calls * 1e6)
        scans = [lidar.scan(data) for _ in range(calls)]
        begin = time.perf_counter()
        for one in scans:
            world.live_costmap.update((one.x_m, one.y_m), one.angles_rad, one.ranges_m)
        update_us.append((time.perf_counter() - begin) / calls * 1e6)
    return statistics.median(scan_us), statistics.median(bare_us), statistics.median(update_us)


def _sensing_lines(tasks: int, repeats: int) -> list[str]:
    lines = [
        "",
        f"Sensing and replanning (`--tasks {tasks}`): the first {tasks} tasks of each bundled sweep, every "
        f"episode run in replanning mode (10 Hz lidar, live costmap, 1 Hz replanning, recoveries) and in "
        f"static mode in turn, {repeats} times; ratio = median over tasks of the per-task median of "
        "replanning / static wall time. On the mapped sweeps both modes drive the same episode (nothing "
        "unmapped is marked); on the clutter sweeps the static robot hits a box early, so the per-sim-second "
        "cost is the figure to compare there.",
        "",
        "| sweep | tasks | replanning / static wall (median) | static ms per sim s | replanning ms per sim s "
        "| plans per episode (mean) | scans per episode (mean) |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name in (
        "apartment_random",
        "office_random",
        "warehouse_random",
        "apartment_clutter",
        "office_clutter",
        "warehouse_clutter",
    ):
        figures = _mode_times(name, tasks, repeats)
        static_rate = sum(figures["static_wall"]) / sum(figures["static_sim"]) * 1e3
        replanning_rate = sum(figures["replanning_wall"]) / sum(figures["replanning_sim"]) * 1e3
        lines.append(
            f"| {name} | {len(figures['ratio'])} | {statistics.median(figures['ratio']):.2f}x | "
            f"{static_rate:.1f} | {replanning_rate:.1f} | {statistics.mean(figures['plans']):.1f} | "
            f"{statistics.mean(figures['scans']):.0f} |"
        )
        print(lines[-1], flush=True)
    scan_us, bare_us, update_us = _lidar_cost(repeats)
    lines += [
        "",
        f"Lidar (360 rays, 12 m, apartment): one scan {scan_us:.0f} us beside {bare_us:.0f} us for one bare "
        f"`mj_multiRay` call with the same rays ({scan_us / bare_us:.2f}x); one live-costmap update with a scan "
        f"(clearing, marking and re-inflation) {update_us:.0f} us (medians of {repeats} x 200 calls).",
    ]
    print(lines[-1])
    return lines


def _people_costs(sweep_name: str, tasks: int, repeats: int) -> dict[str, list[float]]:
    """Per task, the median over ``repeats`` of the wall time per sim second among the
    sweep's crowd over that without anyone (the two run in turn, each in its own world
    built once), and each one's wall and sim seconds of its first repeat."""
    sweep = load_sweep(REPO_ROOT / "scenarios" / "crowds" / f"{sweep_name}.yaml").with_tasks(count=tasks)
    crowded = build_world(sweep.world)
    empty = build_world(replace(sweep.world, people=None))
    figures: dict[str, list[float]] = {
        "ratio": [],
        "crowd_wall": [],
        "crowd_sim": [],
        "empty_wall": [],
        "empty_sim": [],
    }
    for task in sample_tasks(sweep, crowded):
        with_crowd = sweep.scenario(task)
        without = replace(with_crowd, world=empty.settings, crowd_seed=None)
        ratios = []
        for repeat in range(repeats):
            rates = {}
            for label, world, scenario in (("crowd", crowded, with_crowd), ("empty", empty, without)):
                begin = time.perf_counter()
                result = run_episode(plan_episode(world, scenario))
                wall_s = time.perf_counter() - begin
                rates[label] = wall_s / result.sim_time_s
                if repeat == 0:
                    figures[f"{label}_wall"].append(wall_s)
                    figures[f"{label}_sim"].append(result.sim_time_s)
            ratios.append(rates["crowd"] / rates["empty"])
        figures["ratio"].append(statistics.median(ratios))
    return figures


def _people_lines(tasks: int, repeats: int, command: str) -> list[str]:
    lines = [
        f"`{command}`; {machine_line()}. The first {tasks} tasks of each bundled crowd sweep (reacting "
        f"people), every episode run among its crowd of six and with nobody, in turn, {repeats} times, each "
        "in its own world built once; ratio = median over tasks of the per-task median of the two wall "
        "times per sim second (target: at most 1.30).",
        "",
        "| crowd sweep | tasks | crowd / nobody, wall per sim s (median) | nobody ms per sim s "
        "| crowd ms per sim s | sim s per episode, nobody / crowd (mean) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name in PEOPLE_SWEEPS:
        figures = _people_costs(name, tasks, repeats)
        empty_rate = sum(figures["empty_wall"]) / sum(figures["empty_sim"]) * 1e3
        crowd_rate = sum(figures["crowd_wall"]) / sum(figures["crowd_sim"]) * 1e3
        lines.append(
            f"| {name} | {len(figures['ratio'])} | {statistics.median(figures['ratio']):.2f}x | "
            f"{empty_rate:.1f} | {crowd_rate:.1f} | {statistics.mean(figures['empty_sim']):.1f} / "
            f"{statistics.mean(figures['crowd_sim']):.1f} |"
        )
        print(lines[-1], flush=True)
    return lines


def _barn_factors(step: int) -> list[tuple[str, float, float]]:
    """(world scene name, episode real-time factor, bare mj_step real-time factor) of every ``step``-th
    BARN world at :data:`BARN_SPEED_MPS`, one episode at a time in this process."""
    overrides = [
        f"controller.desired_linear_vel={BARN_SPEED_MPS}",
        f"worlds.barn={{step: {step}, mapped: false}}",
    ]
    sweep = load_sweep(BARN_SWEEP, overrides)
    factors = []
    with tempfile.TemporaryDirectory() as folder, LocalBackend(workers=1) as backend:
        run_sweep(sweep, folder, backend)
        rows = [json.loads(line) for line in (Path(folder) / RESULTS_FILE).read_text().splitlines() if line]
        for row in rows:
            settings = sweep.world_settings(row["world"], Path(folder))
            model = build_world(settings).scene.model
            steps = round(row["sim_time_s"] / model.opt.timestep)
            rtf = row["sim_time_s"] / row["wall_time_s"]
            factors.append((settings.scene.stem, rtf, _bare_rtf(model, steps)))
    return factors


def _barn_lines(step: int) -> list[str]:
    """The BARN part's lines for docs/results.md."""
    factors = _barn_factors(step)
    episode = [rtf for _, rtf, _ in factors]
    ratio = [rtf / bare for _, rtf, bare in factors]
    slowest = min(factors, key=lambda item: item[1])
    return [
        f"`python scripts/bench_sim.py --part barn --barn-step {step}`; {machine_line()}; "
        f"{len(factors)} BARN worlds (every {step}th), the bundled Jackal at {BARN_SPEED_MPS:g} m/s, "
        "lidar only, one episode at a time in one process.",
        "",
        "| episodes | episode RTF median | tenth percentile | slowest (world) | bare mj_step RTF median "
        "| episode / bare (median) |",
        "|---:|---:|---:|---:|---:|---:|",
        f"| {len(factors)} | {statistics.median(episode):.1f}x | {np.percentile(episode, 10):.1f}x "
        f"| {slowest[1]:.1f}x ({slowest[0]}) | {statistics.median(b for *_, b in factors):.0f}x "
        f"| {statistics.median(ratio):.3f} |",
    ]


def main() -> int:
    parser = argparse.ArgumentParser(description=first_sentence(__doc__))
    parser.add_argument("--repeats", type=int, default=9)
    parser.add_argument("--tasks", type=int, default=20, help="tasks per sweep for the sensing figures")
    parser.add_argument(
        "--part",
        choices=["all", "scenes", "people", "barn"],
        default="all",
        help="what to measure (default all)",
    )
    parser.add_argument(
        "--barn-step", type=int, default=10, help="every K-th BARN world (default 10: 30 worlds)"
    )
    parser.add_argument("--write", action="store_true", help="update docs/results.md")
    args = parser.parse_args()
    if args.part in ("all", "people"):
        command = f"python scripts/bench_sim.py --part people --repeats {args.repeats} --tasks {args.tasks}"
        people = _people_lines(args.tasks, max(1, args.repeats // 3), command)
        if args.write:
            replace_section("people-cost", "\n".join(people))
    if args.part in ("all", "barn"):
        barn = _barn_lines(args.barn_step)
        print("\n".join(barn), flush=True)
        if args.write:
            replace_section("barn-speed", "\n".join(barn))
    if args.part in ("people", "barn"):
        return 0
    lines = [
        f"`python scripts/bench_sim.py --repeats {args.repeats} --tasks {args.tasks}`; {machine_line()}; "
        f"medians of {args.repeats} runs.",
        "",
        "| scene (scenario) | grid | rasterise ms | sim s | runner RTF | bare mj_step RTF "
        "| runner / bare (median of pairs) | static mode / bare | wall s per 60 s episode |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name in SCENARIOS:
        scenario = load_scenario(REPO_ROOT / "scenarios" / f"{name}.yaml")
        raster_ms, runner, static, bare, sim_s = [], [], [], [], 0.0
        for _ in range(args.repeats):
            prepared = prepare_run(scenario)
            raster_ms.append(prepared.world.rasterize_wall_time_s * 1e3)
            begin = time.perf_counter()
            result = run_episode(prepared)
            runner.append(result.sim_time_s / (time.perf_counter() - begin))
            begin = time.perf_counter()
            run_episode(plan_episode(prepared.world, _with_mode(scenario, "static")))
            static.append(result.sim_time_s / (time.perf_counter() - begin))
            steps = round(result.sim_time_s / prepared.scene.model.opt.timestep)
            bare.append(_bare_rtf(prepared.scene.model, steps))
            sim_s = result.sim_time_s
        spec = prepared.grid.spec
        rtf, bare_rtf = statistics.median(runner), statistics.median(bare)
        ratio = statistics.median(r / b for r, b in zip(runner, bare, strict=True))
        static_ratio = statistics.median(r / b for r, b in zip(static, bare, strict=True))
        lines.append(
            f"| {scenario.world.scene.stem} ({name}) | {spec.cols} x {spec.rows} @ {spec.resolution_m} m | "
            f"{statistics.median(raster_ms):.1f} | {sim_s:.1f} | {rtf:.0f}x | {bare_rtf:.0f}x | "
            f"{ratio:.2f} | {static_ratio:.2f} | {60.0 / rtf:.2f} |"
        )
        print(lines[-1], flush=True)
    model = mujoco.MjModel.from_xml_string(_synthetic_scene())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    times = []
    for _ in range(args.repeats):
        begin = time.perf_counter()
        grid = rasterize_model(model, data, HeightBand(0.01, 0.19), params=RasterParams(0.05))
        times.append(time.perf_counter() - begin)
    lines += [
        "",
        f"Synthetic 20 x 20 m scene with 400 rotated boxes, cylinders, capsules and ellipsoids: "
        f"{grid.spec.cols} x {grid.spec.rows} cells at 0.05 m (3 x 3 supersampling) rasterise in "
        f"{statistics.median(times) * 1e3:.0f} ms (median).",
    ]
    print(lines[-1])
    lines += _sensing_lines(args.tasks, max(1, args.repeats // 3))
    if args.write:
        replace_section("sim-speed", "\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
