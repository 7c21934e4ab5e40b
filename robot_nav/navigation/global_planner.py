"""The global path: plan on a grid and costmap, post-process, round the corners. What the
first plan of an episode and every replan share."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from robot_nav.costmap.inflation import Costmap
from robot_nav.errors import GoalOccupied, NoPathFound, StartOccupied
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.kernel_clock import work_clock
from robot_nav.navigation.footprint_path import first_collision, followable_polyline, footprint_smoothed
from robot_nav.planning.pipeline import PlannedRoute, plan_route
from robot_nav.planning.planners import Planner
from robot_nav.planning.registry import PlannerConfig
from robot_nav.planning.smoothing import SmootherParams, smooth_corners
from robot_nav.robot.footprint import Footprint

Cell = tuple[int, int]


@dataclass(frozen=True, eq=False)
class GlobalPath:
    """A planned route and the path a controller follows along it (the route's polyline,
    corners rounded when a smoother is set); ``planning_wall_time_s`` is the wall time of
    planning, post-processing and smoothing (kernel loading left out)."""

    route: PlannedRoute
    path_m: np.ndarray
    planning_wall_time_s: float


@dataclass(frozen=True)
class GlobalPlanner:
    """The planner configuration of an episode: method and costs, node optimisation and
    its shortcut cost bound, and the corner smoother (None: off). ``planner`` is the
    planner made from ``config`` to search with (None: a new one per plan); keeping one
    reuses its buffers across replans.

    ``footprint``: a robot that is not round (None: a round one, whose grid inflation
    already keeps its outline off obstacles). Its path is checked for the footprint at
    the path's heading before it is used (:mod:`robot_nav.navigation.footprint_path`):
    shortcuts and arcs it cannot follow give way to the plan's own cells and corners, and
    where even those fail, ``repair`` (a footprint-aware planner, ``hybrid_astar``, or
    None) plans again on the same maps; a path the footprint cannot follow is never
    returned (NoPathFound says where it collides)."""

    config: PlannerConfig
    smooth: bool
    shortcut_max_cost: int | None
    smoother: SmootherParams | None
    planner: Planner | None = field(default=None, compare=False, repr=False)
    footprint: Footprint | None = field(default=None, compare=False)
    repair: Planner | None = field(default=None, compare=False, repr=False)

    def plan(self, grid: InflatedGrid, costmap: Costmap, start_cell: Cell, goal_cell: Cell) -> GlobalPath:
        """Plan from ``start_cell`` to ``goal_cell``. Raises the planner's errors
        (StartOccupied, GoalOccupied, NoPathFound, OutOfBounds); NoPathFound too when the
        footprint can follow neither the path nor the repair planner's."""
        begin = work_clock()
        route = self._route(grid, costmap, start_cell, goal_cell, self.config, self.planner)
        if self.footprint is None:
            path_m = route.path.points_m
            if self.smoother is not None:
                path_m = smooth_corners(grid, path_m, self.smoother).points_m
            return GlobalPath(route, path_m, work_clock() - begin)
        footprint = self.footprint
        followable = followable_polyline(costmap, route, footprint)
        if followable is None:
            route, followable = self._repaired(grid, costmap, start_cell, goal_cell, route)
        path_m = followable
        if self.smoother is not None:
            path_m = footprint_smoothed(grid, costmap, followable, self.smoother, footprint)
        return GlobalPath(route, path_m, work_clock() - begin)

    def _route(
        self,
        grid: InflatedGrid,
        costmap: Costmap,
        start_cell: Cell,
        goal_cell: Cell,
        config: PlannerConfig,
        planner: Planner | None,
    ) -> PlannedRoute:
        return plan_route(
            grid,
            start_cell,
            goal_cell,
            config,
            self.smooth,
            costmap=costmap,
            max_cost=self.shortcut_max_cost,
            planner=planner,
        )

    def _repaired(
        self, grid: InflatedGrid, costmap: Costmap, start_cell: Cell, goal_cell: Cell, route: PlannedRoute
    ) -> tuple[PlannedRoute, np.ndarray]:
        """The repair planner's route and the polyline the footprint follows along it.
        Raises NoPathFound naming where the footprint collides on the first route, when
        there is no repair planner (or it is the planner that failed) or its route fails
        too (with its own error when it finds none)."""
        assert self.footprint is not None
        hit = first_collision(costmap, route.path.points_m, self.footprint)
        where = (
            f"at ({hit.pose.x_m:.2f}, {hit.pose.y_m:.2f}) m heading {math.degrees(hit.pose.yaw_rad):.0f} deg"
            if hit is not None
            else "along it"
        )
        problem = f"the robot's footprint cannot follow the {route.plan.method} path: it collides {where}"
        repair = self.repair
        if repair is None or repair.name == route.plan.method:
            raise NoPathFound(problem, nodes_expanded=route.plan.nodes_expanded)
        try:
            repaired = self._route(grid, costmap, start_cell, goal_cell, PlannerConfig(repair.name), repair)
        except (NoPathFound, StartOccupied, GoalOccupied) as exc:
            nodes = getattr(exc, "nodes_expanded", None)
            raise NoPathFound(f"{problem}; {exc}", nodes_expanded=nodes) from None
        followable = followable_polyline(costmap, repaired, self.footprint)
        if followable is None:
            raise NoPathFound(
                f"{problem}, nor {repair.name}'s path", nodes_expanded=repaired.plan.nodes_expanded
            )
        return repaired, followable
