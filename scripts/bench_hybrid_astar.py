"""Time the footprint-aware planner ``hybrid_astar`` on bundled scenes' grids.

    python scripts/bench_hybrid_astar.py [--repeats 5] [--scenario scenarios/office_west_to_meeting.yaml ...]
        [--barn-like 20] [--fill 0.05]

For each scenario (by default a few bundled ones) the world is built as an episode builds
it (the scene rasterised at its grid resolution), the map's occupied and unknown cells are
taken from its grid and inflated again by the footprint's inscribed radius (the grid
``hybrid_astar`` expects), and the scenario's start and goal are planned with
``hybrid_astar`` for two footprints: the default robot's disc as a 0.38 m square and a
Jackal-sized 0.508 x 0.430 m box, with the inflation costmap of that grid. Beside it,
``astar`` (octile, the bundled default costs) plans on the world's own grid (the
circumscribed inflation) for scale. Every plan is timed ``--repeats`` times after one
untimed warm-up; the table gives the median search time (kernel loading left out, as in
every ``PlanResult``), the median wall time of a new planner's first ``plan()`` (for
``hybrid_astar`` that includes reading the map and the goal's distance heuristic, as
after a changed map) and of a kept planner's ``plan()`` again (map view and heuristic
kept), the states expanded and the path length, or the error when there is none.

Then ``--barn-like`` seeded worlds in BARN's manner (cylinders of 0.075 m radius on a
0.15 m lattice, each lattice point filled with probability ``--fill`` on its own (BARN's
generator smooths the fill into passages; this one does not, so fills above 0.05 seldom
leave one), a cell occupied when its centre lies within 0.1 m of a cylinder's axis, over
a 4.5 x 4.5 m field between two side walls, start 1.5 m before the field and goal 1.5 m
past it, on a 0.05 m grid): how many of them ``astar`` solves on the circumscribed inflation of the
Jackal-sized box (0.333 m) and ``hybrid_astar`` with the box on its inscribed inflation
(0.215 m), with the median search time of the solved ones.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import statistics
import time
from pathlib import Path

import numpy as np
from _results import REPO_ROOT, first_sentence, machine_line

from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.errors import PlanningError
from robot_nav.grid import CellClass, GridSpec, InflatedGrid, OccupancyGrid, inflate
from robot_nav.planning import PlannerConfig, make_planner
from robot_nav.scenario import load_scenario
from robot_nav.sim.world import build_world

SCENARIOS = [
    "scenarios/apartment_kitchen_to_bedroom.yaml",
    "scenarios/office_west_to_meeting.yaml",
    "scenarios/depot_across_the_racks.yaml",
]
FOOTPRINTS = {
    "square 0.38 m": ((0.19, 0.19), (-0.19, 0.19), (-0.19, -0.19), (0.19, -0.19)),
    "box 0.508 x 0.430 m": ((0.254, 0.215), (-0.254, 0.215), (-0.254, -0.215), (0.254, -0.215)),
}


def inscribed_radius_m(footprint: tuple[tuple[float, float], ...]) -> float:
    """The distance from the origin to the nearest edge of a convex footprint."""
    radius = float("inf")
    for (x1, y1), (x2, y2) in zip(footprint, footprint[1:] + footprint[:1], strict=True):
        length = ((x2 - x1) ** 2 + (y2 - y1) ** 2) ** 0.5
        radius = min(radius, abs(x1 * y2 - x2 * y1) / length)
    return radius


def time_plans(config: PlannerConfig, grid: InflatedGrid, start, goal, costmap, repeats: int) -> str:
    """The table cells of one planner on one problem: median search ms, median ms of a
    new planner's first plan() (hybrid_astar's map view and heuristic made, as after a
    new map), median ms of a kept planner's plan() again, expansions and length, or the
    planning error."""
    kept = make_planner(config)
    try:
        kept.plan(grid, start, goal, costmap)
    except PlanningError as error:
        return f"{type(error).__name__} | | | | |"
    search, first, again = [], [], []
    for _ in range(repeats):
        fresh = make_planner(config)
        begin = time.perf_counter()
        fresh.plan(grid, start, goal, costmap)
        first.append(time.perf_counter() - begin)
        begin = time.perf_counter()
        result = kept.plan(grid, start, goal, costmap)
        again.append(time.perf_counter() - begin)
        search.append(result.search_wall_time_s)
    return " | ".join(
        [f"{1e3 * statistics.median(times):.1f}" for times in (search, first, again)]
        + [str(result.nodes_expanded), f"{result.length_m:.2f}"]
    )


def bench_scenario(path: Path, repeats: int) -> list[str]:
    """The table rows of one scenario."""
    scenario = load_scenario(path)
    world = build_world(scenario.world)
    start = world.cell_of(scenario.start.x_m, scenario.start.y_m)
    goal = world.cell_of(*scenario.goal_xy_m)
    classes = world.grid.classes
    occupancy = OccupancyGrid.from_masks(
        world.grid.spec, classes == CellClass.OCCUPIED, classes == CellClass.UNKNOWN
    )
    cells = f"{world.grid.spec.rows} x {world.grid.spec.cols}"
    astar = PlannerConfig.of("astar", heuristic="octile")
    rows = [f"| {path.stem} | {cells} | astar, circumscribed grid | {time_plans(astar, world.grid, start, goal, world.costmap, repeats)} |"]  # fmt: skip
    for label, footprint in FOOTPRINTS.items():
        radius_m = inscribed_radius_m(footprint)
        grid = inflate(occupancy, radius_m)
        costmap = inflation_costmap(grid, InflationParams(inscribed_radius_m=radius_m))
        planner = PlannerConfig.of("hybrid_astar", footprint=footprint)
        rows.append(f"| {path.stem} | {cells} | hybrid_astar, {label} | {time_plans(planner, grid, start, goal, costmap, repeats)} |")  # fmt: skip
    return rows


def barn_like(seed: int, fill: float) -> OccupancyGrid:
    """A seeded BARN-like world (see the module docstring): 5.1 x 7.5 m at 0.05 m, the
    field's lower-left corner at (0.3, 1.5) m, side walls along x = 0 and x = 5.1 m."""
    spec = GridSpec(150, 102, 0.05)
    xs, ys = spec.cell_centres()
    occupied = (xs < 0.1) | (xs > spec.width_m - 0.1)
    rng = np.random.default_rng(seed)
    for i, j in np.argwhere(rng.random((30, 30)) < fill):
        cx, cy = 0.3 + 0.075 + 0.15 * j, 1.5 + 0.075 + 0.15 * i
        occupied |= np.hypot(xs - cx, ys - cy) <= 0.075 + spec.resolution_m / 2
    return OccupancyGrid.from_masks(spec, occupied)


def barn_like_rows(seeds: int, fill: float) -> list[str]:
    """The table rows of the BARN-like worlds: solved count and median search ms."""
    box = FOOTPRINTS["box 0.508 x 0.430 m"]
    inscribed_m, circumscribed_m = inscribed_radius_m(box), math.hypot(*box[0])
    astar = make_planner(PlannerConfig.of("astar", heuristic="octile", cost_weight=0.0))
    hybrid = make_planner(PlannerConfig.of("hybrid_astar", footprint=box, cost_penalty=0.0))
    runs: dict[str, list[float]] = {"astar, circumscribed grid": [], "hybrid_astar, box": []}
    for seed in range(seeds):
        occupancy = barn_like(seed, fill)
        start, goal = occupancy.spec.world_to_cell(2.55, 0.75), occupancy.spec.world_to_cell(2.55, 6.75)
        for label, planner, radius_m in (
            ("astar, circumscribed grid", astar, circumscribed_m),
            ("hybrid_astar, box", hybrid, inscribed_m),
        ):
            with contextlib.suppress(PlanningError):
                runs[label].append(planner.plan(inflate(occupancy, radius_m), start, goal).search_wall_time_s)
    return [
        f"| {label} | {len(times)}/{seeds} | {1e3 * statistics.median(times) if times else math.nan:.1f} |"
        for label, times in runs.items()
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=first_sentence(__doc__))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--scenario", action="append", help="a scenario file (repeatable)")
    parser.add_argument("--barn-like", type=int, default=20, help="BARN-like worlds to plan in (0: none)")
    parser.add_argument("--fill", type=float, default=0.05, help="their lattice fill probability")
    args = parser.parse_args()
    paths = (
        [Path(item) for item in args.scenario] if args.scenario else [REPO_ROOT / item for item in SCENARIOS]
    )
    print(f"`python scripts/bench_hybrid_astar.py --repeats {args.repeats}`; {machine_line()}; medians.")
    print()
    print(
        "| scenario | grid | planner | search ms | first plan() ms | plan() again ms | expanded | length m |"
    )
    print("|---|---|---|---:|---:|---:|---:|---:|")
    for path in paths:
        for row in bench_scenario(path, args.repeats):
            print(row, flush=True)
    if args.barn_like > 0:
        print()
        print(f"BARN-like worlds, fill {args.fill}, Jackal-sized box:")
        print()
        print("| planner | solved | median search ms |")
        print("|---|---:|---:|")
        for row in barn_like_rows(args.barn_like, args.fill):
            print(row, flush=True)


if __name__ == "__main__":
    main()
