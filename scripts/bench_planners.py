"""Planner speed on 8room_000: robot_nav's compiled A* beside pyastar2d and
python-pathfinding on the same problems, in the same run.

    pip install -e ".[bench]"
    python scripts/bench_planners.py [--sample N] [--write]

Figures: expanded nodes per second (robot_nav, which counts expansions), and the median
and total wall time per problem for all three. The libraries' rules differ: pyastar2d
and python-pathfinding allow corner cutting, and pyastar2d charges 1 for a diagonal
step, so their paths (and lengths) are not the MovingAI optimum.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time

import numpy as np
from _results import MAPS_DIR, machine_line, replace_section

from robot_nav.grid import inflate, load_movingai_map, load_movingai_scen
from robot_nav.planning import PlannerConfig, make_planner


def _robot_nav(grid, problems, config):
    planner = make_planner(config)
    planner.plan(grid, problems[0].start_cell, problems[0].goal_cell)
    times, nodes, optimal = [], 0, 0
    for problem in problems:
        begin = time.perf_counter()
        result = planner.plan(grid, problem.start_cell, problem.goal_cell)
        times.append(time.perf_counter() - begin)
        nodes += result.nodes_expanded
        optimal += problem.matches_optimum(result.length_cells)
    kernel_s = None
    return times, nodes, optimal, kernel_s


def _pyastar2d(grid, problems):
    import pyastar2d

    weights = np.where(grid.traversable, 1.0, np.inf).astype(np.float32)
    pyastar2d.astar_path(weights, problems[0].start_cell, problems[0].goal_cell, allow_diagonal=True)
    times = []
    for problem in problems:
        begin = time.perf_counter()
        pyastar2d.astar_path(weights, problem.start_cell, problem.goal_cell, allow_diagonal=True)
        times.append(time.perf_counter() - begin)
    return times


def _pathfinding(grid, problems):
    from pathfinding.core.diagonal_movement import DiagonalMovement
    from pathfinding.core.grid import Grid
    from pathfinding.finder.a_star import AStarFinder

    matrix = grid.traversable.astype(int).tolist()
    finder = AStarFinder(diagonal_movement=DiagonalMovement.always)
    times = []
    for problem in problems:
        pf_grid = Grid(matrix=matrix)  # a fresh grid per search, as its docs require
        begin = time.perf_counter()
        start = pf_grid.node(problem.start_cell[1], problem.start_cell[0])
        goal = pf_grid.node(problem.goal_cell[1], problem.goal_cell[0])
        finder.find_path(start, goal, pf_grid)
        times.append(time.perf_counter() - begin)
    return times


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--sample", type=int, default=None, help="problems for robot_nav and pyastar2d (default all)"
    )
    parser.add_argument(
        "--pathfinding-sample", type=int, default=40, help="problems for python-pathfinding (slow)"
    )
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--write", action="store_true", help="update docs/results.md")
    args = parser.parse_args()
    map_path = MAPS_DIR / "movingai" / "room" / "8room_000.map"
    occupancy = load_movingai_map(map_path)
    problems = load_movingai_scen(map_path.with_name("8room_000.map.scen"), occupancy)
    rng = random.Random(args.seed)
    if args.sample:
        problems = sorted(rng.sample(problems, args.sample), key=lambda p: p.index)
    grid = inflate(occupancy, 0.0)
    rows = []
    for config in (PlannerConfig("astar", "octile"), PlannerConfig("improved_astar")):
        times, nodes, optimal, _ = _robot_nav(grid, problems, config)
        rows.append((f"robot_nav {config.label}", len(problems), times, nodes, optimal))
    try:
        rows.append(
            (
                "pyastar2d 1.1 (corner cutting, diagonal cost 1)",
                len(problems),
                _pyastar2d(grid, problems),
                None,
                None,
            )
        )
    except ImportError:
        print("pyastar2d not installed: pip install -e '.[bench]'", file=sys.stderr)
    small = sorted(rng.sample(problems, min(args.pathfinding_sample, len(problems))), key=lambda p: p.index)
    try:
        times, nodes, optimal, _ = _robot_nav(grid, small, PlannerConfig("astar", "octile"))
        rows.append(("robot_nav astar (pathfinding's problems)", len(small), times, nodes, optimal))
        rows.append(
            ("python-pathfinding 1.0 (corner cutting)", len(small), _pathfinding(grid, small), None, None)
        )
    except ImportError:
        print("python-pathfinding not installed: pip install -e '.[bench]'", file=sys.stderr)
    lines = [
        f"8room_000 (512 x 512), {machine_line()}; `python scripts/bench_planners.py`"
        + (f" --sample {args.sample}" if args.sample else ""),
        "",
        "| planner | problems | median ms / problem | total s | expanded nodes / s | optimal |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for label, count, times, nodes, optimal in rows:
        total = sum(times)
        rate = f"{nodes / total / 1e6:.2f} M" if nodes is not None else "n/a (not reported)"
        opt = f"{optimal}/{count}" if optimal is not None else "n/a (other rules)"
        lines.append(
            f"| {label} | {count} | {statistics.median(times) * 1e3:.3f} | {total:.2f} | {rate} | {opt} |"
        )
    table = "\n".join(lines)
    print(table)
    if args.write:
        replace_section("planner-speed", table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
