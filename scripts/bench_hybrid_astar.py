"""Time the footprint-aware planner ``hybrid_astar`` on bundled scenes' grids.

    python scripts/bench_hybrid_astar.py [--repeats 5] [--scenario scenarios/office_west_to_meeting.yaml ...]

For each scenario (by default a few bundled ones) the world is built as an episode builds
it (the scene rasterised at its grid resolution), the map's occupied and unknown cells are
taken from its grid and inflated again by the footprint's inscribed radius (the grid
``hybrid_astar`` expects), and the scenario's start and goal are planned with
``hybrid_astar`` for two footprints: the default robot's disc as a 0.38 m square and a
Jackal-sized 0.508 x 0.430 m box, with the inflation costmap of that grid. Beside it,
``astar`` (octile, the bundled default costs) plans on the world's own grid (the
circumscribed inflation) for scale. Every plan is timed ``--repeats`` times after one
untimed warm-up; the table gives the median search time (kernel loading left out, as in
every ``PlanResult``), the median wall time of the whole ``plan()`` call, the states
expanded and the path length, or the error when there is none.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from _results import REPO_ROOT, first_sentence, machine_line

from robot_nav.costmap import InflationParams, inflation_costmap
from robot_nav.errors import PlanningError
from robot_nav.grid import CellClass, InflatedGrid, OccupancyGrid, inflate
from robot_nav.planning import Planner, PlannerConfig, make_planner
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


def time_plans(planner: Planner, grid: InflatedGrid, start, goal, costmap, repeats: int) -> str:
    """The table cells of one planner on one problem: median search ms, median plan() ms,
    expansions and length, or the planning error."""
    try:
        planner.plan(grid, start, goal, costmap)
    except PlanningError as error:
        return f"{type(error).__name__} | | | |"
    search, call = [], []
    for _ in range(repeats):
        begin = time.perf_counter()
        result = planner.plan(grid, start, goal, costmap)
        call.append(time.perf_counter() - begin)
        search.append(result.search_wall_time_s)
    return (
        f"{1e3 * statistics.median(search):.1f} | {1e3 * statistics.median(call):.1f} | "
        f"{result.nodes_expanded} | {result.length_m:.2f}"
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
    astar = make_planner(PlannerConfig.of("astar", heuristic="octile"))
    rows = [f"| {path.stem} | {cells} | astar, circumscribed grid | {time_plans(astar, world.grid, start, goal, world.costmap, repeats)} |"]  # fmt: skip
    for label, footprint in FOOTPRINTS.items():
        radius_m = inscribed_radius_m(footprint)
        grid = inflate(occupancy, radius_m)
        costmap = inflation_costmap(grid, InflationParams(inscribed_radius_m=radius_m))
        planner = make_planner(PlannerConfig.of("hybrid_astar", footprint=footprint))
        rows.append(f"| {path.stem} | {cells} | hybrid_astar, {label} | {time_plans(planner, grid, start, goal, costmap, repeats)} |")  # fmt: skip
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=first_sentence(__doc__))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--scenario", action="append", help="a scenario file (repeatable)")
    args = parser.parse_args()
    paths = (
        [Path(item) for item in args.scenario] if args.scenario else [REPO_ROOT / item for item in SCENARIOS]
    )
    print(f"`python scripts/bench_hybrid_astar.py --repeats {args.repeats}`; {machine_line()}; medians.")
    print()
    print("| scenario | grid | planner | search ms | plan() ms | expanded | length m |")
    print("|---|---|---|---:|---:|---:|---:|")
    for path in paths:
        for row in bench_scenario(path, args.repeats):
            print(row, flush=True)


if __name__ == "__main__":
    main()
