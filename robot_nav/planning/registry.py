"""Planners by name, as scenario files and the CLI choose them."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from robot_nav.errors import UnknownName
from robot_nav.planning.heuristics import HeuristicParams
from robot_nav.planning.planners import (
    AStarParams,
    AStarPlanner,
    BidirectionalAStarParams,
    BidirectionalAStarPlanner,
    DijkstraParams,
    DijkstraPlanner,
    ImprovedAStarParams,
    ImprovedAStarPlanner,
    Planner,
)


@dataclass(frozen=True)
class PlannerConfig:
    """A planner chosen by name with its options, as a scenario or the CLI gives them.

    ``heuristic`` None means the method's default (``octile`` for A* and bidirectional
    A*, ``line_euclidean`` for improved A*); ``increment_limit`` applies to
    ``improved_astar`` only. ``cost_weight`` (>= 0) prices the cells of a costmap
    passed to the planner: a step costs its length x (1 + cost_weight x cost / 252) for
    the cell entered; 0 plans exactly as without a costmap. ``count_expansions`` asks
    for per-cell expansion counts in the result (``PlanResult.expansions``; off, it is
    None); it changes no search, so it is left out of the repr (and so of a sweep's
    settings fingerprint).
    """

    method: str = "improved_astar"
    heuristic: str | None = None
    weight: float = 1.0
    increment_limit: float = 0.5
    line_weight: float = 0.25
    goal_weight: float = 1.0
    neighbours: int = 8
    cost_weight: float = 0.0
    count_expansions: bool = field(default=False, repr=False)

    def heuristic_params(self, default: str) -> HeuristicParams:
        """The heuristic this config names, or ``default``."""
        return HeuristicParams(self.heuristic or default, self.weight, self.line_weight, self.goal_weight)

    @property
    def label(self) -> str:
        """``method`` or ``method:heuristic`` when a heuristic is named."""
        return self.method if self.heuristic is None else f"{self.method}:{self.heuristic}"


def _dijkstra(config: PlannerConfig) -> Planner:
    if config.heuristic not in (None, "zero"):
        raise UnknownName(f"dijkstra uses no heuristic; drop heuristic {config.heuristic!r} or use astar")
    return DijkstraPlanner(DijkstraParams(config.neighbours, config.cost_weight, config.count_expansions))


def _astar(config: PlannerConfig) -> Planner:
    return AStarPlanner(
        AStarParams(
            config.heuristic_params("octile"), config.neighbours, config.cost_weight, config.count_expansions
        )
    )


def _bidirectional(config: PlannerConfig) -> Planner:
    return BidirectionalAStarPlanner(
        BidirectionalAStarParams(
            config.heuristic_params("octile"), config.neighbours, config.cost_weight, config.count_expansions
        )
    )


def _improved(config: PlannerConfig) -> Planner:
    return ImprovedAStarPlanner(
        ImprovedAStarParams(
            config.heuristic_params("line_euclidean"),
            config.increment_limit,
            config.neighbours,
            config.cost_weight,
            config.count_expansions,
        )
    )


_FACTORIES: dict[str, Callable[[PlannerConfig], Planner]] = {
    "dijkstra": _dijkstra,
    "astar": _astar,
    "bidirectional_astar": _bidirectional,
    "improved_astar": _improved,
}


def register_planner(name: str, factory: Callable[[PlannerConfig], Planner]) -> None:
    """Make a planner available by ``name``. Raises ValueError if the name is taken."""
    if name in _FACTORIES:
        raise ValueError(f"a planner named {name!r} is already registered")
    _FACTORIES[name] = factory


def planner_names() -> list[str]:
    """Names of every registered planner, in registration order."""
    return list(_FACTORIES)


def make_planner(config: PlannerConfig | str) -> Planner:
    """Build the planner a config (or a bare method name) asks for.

    Raises UnknownName for an unregistered method or heuristic.
    """
    if isinstance(config, str):
        config = PlannerConfig(method=config)
    factory = _FACTORIES.get(config.method)
    if factory is None:
        raise UnknownName(f"unknown planning method {config.method!r}; choose one of {', '.join(_FACTORIES)}")
    return factory(config)


def parse_method_label(label: str) -> PlannerConfig:
    """``"astar:manhattan"`` -> PlannerConfig(method="astar", heuristic="manhattan")."""
    method, _, heuristic = label.strip().partition(":")
    return PlannerConfig(method=method, heuristic=heuristic or None)
