"""Grid planning: heuristics, search methods, path post-processing and metrics; planners
by name, bundled or plugged in (:class:`PlannerEntry`)."""

from robot_nav.planning.heuristics import HEURISTIC_KINDS, HeuristicParams
from robot_nav.planning.hybrid_astar import HybridAStarParams
from robot_nav.planning.planners import (
    DEFAULT_COST_WEIGHT,
    AStarParams,
    BidirectionalAStarParams,
    DijkstraParams,
    ImprovedAStarParams,
    Planner,
)
from robot_nav.planning.registry import (
    PLANNER_GROUP,
    PlannerConfig,
    PlannerEntry,
    bundled_planner_names,
    make_planner,
    parse_method_label,
    planner_entry,
    planner_names,
    register_planner,
)
from robot_nav.planning.result import PlanResult, cell_path_length

__all__ = [
    "DEFAULT_COST_WEIGHT",
    "HEURISTIC_KINDS",
    "PLANNER_GROUP",
    "AStarParams",
    "BidirectionalAStarParams",
    "DijkstraParams",
    "HeuristicParams",
    "HybridAStarParams",
    "ImprovedAStarParams",
    "PlanResult",
    "Planner",
    "PlannerConfig",
    "PlannerEntry",
    "bundled_planner_names",
    "cell_path_length",
    "make_planner",
    "parse_method_label",
    "planner_entry",
    "planner_names",
    "register_planner",
]
