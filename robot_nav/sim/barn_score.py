"""The BARN score of a run (:mod:`robot_nav.metrics.barn_score`) in its world: the
shortest path is the yardstick's, the shortest 8-connected path on the world's inflated
grid with every unmapped obstacle on it (what a robot that knew the whole world could
drive); a sweep's row keeps its length as ``shortest_path_m``."""

from __future__ import annotations

import dataclasses

from robot_nav.errors import NoPathFound, ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.metrics.barn_score import BarnScoreParams
from robot_nav.outcomes import Outcome
from robot_nav.planning.registry import PlannerConfig
from robot_nav.planning.result import PlanResult
from robot_nav.sim.first_plan import EpisodePlan
from robot_nav.sim.result import RunResult
from robot_nav.sim.world import World

YARDSTICK_PLANNER = PlannerConfig.of("astar", heuristic="octile")
"""The planner whose path length is a task's shortest path: A* with the octile heuristic
is optimal on the 8-connected inflated grid."""


def yardstick_plan(world: World, start: Pose2D, goal_xy_m: tuple[float, float]) -> PlanResult | None:
    """The shortest 8-connected path from the start's cell to the goal's cell on the
    world's ``known_grid`` (None when there is none)."""
    start_cell = world.cell_of(start.x_m, start.y_m)
    goal_cell = world.cell_of(*goal_xy_m)
    try:
        return world.planner(YARDSTICK_PLANNER).plan(world.known_grid, start_cell, goal_cell)
    except NoPathFound:
        return None


def score_of(params: BarnScoreParams, result: RunResult, shortest_path_m: float | None) -> float | None:
    """The BARN score of ``result`` against a shortest path of ``shortest_path_m`` metres
    (reached is success); None without a shortest path or where it has no length (start
    and goal in one cell)."""
    if shortest_path_m is None:
        return None
    try:
        return params.score(result.outcome == Outcome.REACHED, shortest_path_m, result.arrival_time_s)
    except ParameterError:
        return None


def scored(plan: EpisodePlan, result: RunResult) -> RunResult:
    """``result`` with its BARN score where the scenario names ``barn_score`` (else as it
    is), against the yardstick's shortest path in the plan's world."""
    params = plan.scenario.episode.barn_score
    if params is None:
        return result
    shortest = yardstick_plan(plan.world, plan.scenario.start, plan.scenario.goal_xy_m)
    length_m = shortest.length_m if shortest is not None else None
    return dataclasses.replace(result, barn_score=score_of(params, result, length_m))
