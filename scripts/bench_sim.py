"""Simulation speed per scene: rasterisation time and the runner's real-time factor beside
a bare mj_step loop on the same compiled model, in the same run.

    python scripts/bench_sim.py [--repeats N] [--write]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import mujoco
import numpy as np
from _results import REPO_ROOT, machine_line, replace_section

from robot_nav.grid.rasterize import HeightBand, RasterParams, rasterize_model
from robot_nav.scenario import load_scenario
from robot_nav.sim.episode import run_episode
from robot_nav.sim.runner import prepare_run

SCENARIOS = ["apartment_living_to_study", "office_west_to_meeting", "warehouse_aisle_to_dock"]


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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=9)
    parser.add_argument("--write", action="store_true", help="update docs/results.md")
    args = parser.parse_args()
    lines = [
        f"`python scripts/bench_sim.py --repeats {args.repeats}`; {machine_line()}; medians of {args.repeats} runs.",
        "",
        "| scene (scenario) | grid | rasterise ms | sim s | runner RTF | bare mj_step RTF | runner / bare (median of pairs) | wall s per 60 s episode |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name in SCENARIOS:
        scenario = load_scenario(REPO_ROOT / "scenarios" / f"{name}.yaml")
        raster_ms, runner, bare, sim_s = [], [], [], 0.0
        for _ in range(args.repeats):
            prepared = prepare_run(scenario)
            raster_ms.append(prepared.world.rasterize_time_s * 1e3)
            begin = time.perf_counter()
            result = run_episode(prepared)
            runner.append(result.sim_time_s / (time.perf_counter() - begin))
            steps = round(result.sim_time_s / prepared.scene.model.opt.timestep)
            bare.append(_bare_rtf(prepared.scene.model, steps))
            sim_s = result.sim_time_s
        spec = prepared.grid.spec
        rtf, bare_rtf = statistics.median(runner), statistics.median(bare)
        ratio = statistics.median(r / b for r, b in zip(runner, bare, strict=True))
        lines.append(
            f"| {scenario.world.scene.stem} ({name}) | {spec.cols} x {spec.rows} @ {spec.resolution_m} m | "
            f"{statistics.median(raster_ms):.1f} | {sim_s:.1f} | {rtf:.0f}x | {bare_rtf:.0f}x | "
            f"{ratio:.2f} | {60.0 / rtf:.2f} |"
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
    if args.write:
        replace_section("sim-speed", "\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
