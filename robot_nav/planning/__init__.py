"""Grid planning: heuristics, search methods, path post-processing and metrics."""

from robot_nav.planning.heuristics import HEURISTIC_KINDS, HeuristicParams
from robot_nav.planning.planners import (
    AStarParams,
    BidirectionalAStarParams,
    DijkstraParams,
    ImprovedAStarParams,
    Planner,
)
from robot_nav.planning.registry import (
    PlannerConfig,
    make_planner,
    parse_method_label,
    planner_names,
    register_planner,
)
from robot_nav.planning.result import PlanResult, cell_path_length

__all__ = [
    "HEURISTIC_KINDS",
    "AStarParams",
    "BidirectionalAStarParams",
    "DijkstraParams",
    "HeuristicParams",
    "ImprovedAStarParams",
    "PlanResult",
    "Planner",
    "PlannerConfig",
    "cell_path_length",
    "make_planner",
    "parse_method_label",
    "planner_names",
    "register_planner",
]
