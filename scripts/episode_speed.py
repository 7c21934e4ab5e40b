"""The real-time factor of each episode of a sweep already run: sim_time_s / wall_time_s of
every row of its results.jsonl, as median, tenth percentile and slowest.

    robot-nav sweep scenarios/barn/barn_lidar.yaml --set controller.desired_linear_vel=2.0 \\
        --workers 2 --out barn_2mps
    python scripts/episode_speed.py barn_2mps

A row's wall time is its episode's alone (not the world's set-up), on whichever worker ran
it: with one worker per core and nothing else running, each figure is one core's.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from _results import first_sentence

from robot_nav.sweep.runner import RESULTS_FILE


def real_time_factors(results: Path) -> np.ndarray:
    """sim_time_s / wall_time_s of every row of ``results`` with a positive wall time."""
    rows = [json.loads(line) for line in results.read_text().splitlines() if line.strip()]
    return np.array([row["sim_time_s"] / row["wall_time_s"] for row in rows if row.get("wall_time_s")])


def main() -> int:
    parser = argparse.ArgumentParser(description=first_sentence(__doc__))
    parser.add_argument("sweep_folder", type=Path, help="a sweep's output folder (with results.jsonl)")
    args = parser.parse_args()
    results = args.sweep_folder / RESULTS_FILE
    if not results.is_file():
        print(f"{args.sweep_folder}: no {RESULTS_FILE}; give the --out folder of one sweep", file=sys.stderr)
        return 2
    factors = real_time_factors(results)
    if not len(factors):
        print(f"{results}: no row with a wall time", file=sys.stderr)
        return 2
    print(
        f"{len(factors)} episodes: real-time factor median {np.median(factors):.1f}, "
        f"tenth percentile {np.percentile(factors, 10):.1f}, slowest {factors.min():.1f}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
