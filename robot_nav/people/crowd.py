"""A crowd: people walking goal to goal through a building, one social force step per
control tick (the model: :mod:`robot_nav.people.social_force`; where they walk:
:mod:`robot_nav.people.routes`).

Reproducibility: everything random (starts, preferred speeds, every goal) is drawn from
one generator, ``numpy.random.default_rng(seed)``, in a fixed order: the starts person
by person, then the speeds, then the first goals person by person, then each new goal
when its person needs one, in person order within a tick. So a crowd is a function of
its seed, its space, the robot's start and the ticks it is stepped with (for reacting
people, the robot's motion too): the same inputs give the same arrays, bit for bit, in
any process. Sweeps pass a seed of the task (for instance
``numpy.random.SeedSequence(crowd.seed, spawn_key=(task_index,))``), so a task's crowd
is the same whatever worker runs it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from robot_nav.errors import ParameterError, PlanningError
from robot_nav.people.crowd_inputs import People, Routes, WalkGrid
from robot_nav.people.discs import BUMP_DEPTH_M, Discs, TickDiscs
from robot_nav.people.routes import PeopleSpace, RouteParams, RoutePlanner, draw_goal, draw_starts
from robot_nav.people.settings import CrowdParams
from robot_nav.people.social_force_step import OFF_ROUTE, crowd_step

NOTICE_GAP_M = 0.05
NOTICE_SPEED_MPS = 0.2
FORGET_DISTANCE_M = 2.0
"""A person who ignores the robot notices it when stopped against it (within
``NOTICE_GAP_M`` of its disc, slower than ``NOTICE_SPEED_MPS``), as a person who walked
into something would, and forgets it again ``FORGET_DISTANCE_M`` away."""

GOAL_TRIES = 3
"""Goals drawn in a row for a person whose route cannot be planned (never expected
between walkable cells) before it stands still for a tick and tries again."""


Seed = int | np.random.SeedSequence


class Crowd:
    """``params.count`` people in ``space``, starting at rest.

    ``robot_start_xy_m`` keeps people ``params.min_start_distance_m`` away at the start;
    ``robot_radius_m`` is the robot's footprint radius, the disc reacting people keep off.
    ``seed`` (None: ``params.seed``) seeds the crowd's generator (see the module
    docstring). ``keep_clear`` are discs (x, y, radius) no one may start on (the patrols
    at time 0).

    Raises ParameterError when the space is for another radius, the robot radius is not
    a number > 0, or the people do not fit (naming ``people.crowd.count``).
    """

    def __init__(
        self,
        params: CrowdParams,
        space: PeopleSpace,
        robot_start_xy_m: tuple[float, float],
        robot_radius_m: float,
        seed: Seed | None = None,
        keep_clear: Sequence[tuple[float, float, float]] = (),
        route_params: RouteParams | None = None,
    ) -> None:
        if abs(space.radius_m - params.radius_m) > 1e-12:
            raise ParameterError(
                f"the people space is for a radius of {space.radius_m} m, the crowd's is {params.radius_m} m"
            )
        if not (np.isfinite(robot_radius_m) and robot_radius_m > 0.0):
            raise ParameterError(f"robot radius must be a number > 0 metres, got {robot_radius_m!r}")
        route_params = route_params or RouteParams()
        self.params = params
        self.space = space
        self.robot_radius_m = float(robot_radius_m)
        self._rng = np.random.default_rng(params.seed if seed is None else seed)
        self._planner = RoutePlanner(space)
        self.routes_planned = 0
        """Routes planned so far (the first ones included), for cost accounting."""
        self._constants = tuple(params.social_force.constants(params.radius_m, params.goal_tolerance_m))
        """The kernel's inputs as plain tuples (see ``crowd_step``): the constants,
        the grid, the discs (remade with the discs' buffers) and the people and their routes
        (remade with the routes)."""
        self._top_speed_mps = params.social_force.max_speed_factor * params.speed_mps[1]
        spec = space.spec
        self._grid = tuple(
            WalkGrid(
                space.walkable, space.nearest_blocked_m, spec.origin_x_m, spec.origin_y_m, spec.resolution_m
            )
        )
        count = params.count
        self.positions_m = draw_starts(
            space,
            self._rng,
            count,
            robot_start_xy_m,
            params.min_start_distance_m,
            route_params.start_spacing_m,
            keep_clear,
        )
        low, high = params.speed_mps
        self.preferred_speed_mps = self._rng.uniform(low, high, count)
        self.velocities_mps = np.zeros((count, 2))
        self._facing = np.zeros((count, 2))
        self.goals_m = np.zeros((count, 2))
        self._routes: list[np.ndarray] = []
        self._arcs: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        for index in range(count):
            self.goals_m[index], route = self._new_goal(index)
            self._routes.append(route)
        self.headings_rad = np.array([self._route_heading(route) for route in self._routes])
        self._stall_s = np.zeros(count)
        self._events = np.zeros(count, dtype=np.int8)
        self._scratch = np.zeros((count, 2))
        robot_disc_m = self.robot_radius_m if params.reacts_to_robot else self.robot_radius_m - BUMP_DEPTH_M
        self._discs = TickDiscs(robot_disc_m)
        self._aware = np.full(params.count, params.reacts_to_robot, dtype=np.bool_)
        """Who steers around the robot: everyone who reacts to it, else who noticed it."""
        self._pack_routes()
        self.time_s = 0.0

    @property
    def count(self) -> int:
        """People in the crowd."""
        return self.params.count

    @property
    def routes(self) -> tuple[np.ndarray, ...]:
        """Each person's current route, (L, 2) world points (a copy)."""
        return tuple(route.copy() for route in self._routes)

    def step(
        self,
        dt_s: float,
        robot_xy_m: Sequence[float] | np.ndarray,
        robot_velocity_mps: Sequence[float] | np.ndarray,
        others: Discs | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Move every person by one tick of ``dt_s`` seconds and return copies of the new
        positions (N, 2) and velocities (N, 2). Reacting people steer around the robot
        (at ``robot_xy_m`` with ``robot_velocity_mps``) and are pushed off it; the others
        walk as if it were not there, until they bump into it (and notice it, see
        :meth:`_notice`). Everyone steers around
        ``others``. People who arrived get a new goal, people pushed off their route a new
        route.

        Raises ParameterError for a tick that is not a number > 0, or one so long that a
        person at top speed would move farther than its grid's inflation radius in it (a
        step that could jump a wall).
        """
        if not (math.isfinite(dt_s) and dt_s > 0.0):
            raise ParameterError(f"crowd tick must be a number > 0 seconds, got {dt_s!r}")
        if dt_s * self._top_speed_mps > self.space.inflated_radius_m:
            raise ParameterError(
                f"crowd tick {dt_s} s is too long: at {self._top_speed_mps:.2f} m/s a person would move more "
                f"than {self.space.inflated_radius_m:.3f} m; step the crowd more often"
            )
        discs = self._discs.write(robot_xy_m, robot_velocity_mps, others)
        happened = crowd_step(
            float(dt_s), self._constants, self._people, self._routes_tuple, discs, self._grid
        )
        self.time_s += float(dt_s)
        if not self.params.reacts_to_robot:
            self._notice(robot_xy_m)
        if happened:
            changed = np.flatnonzero(self._events).tolist()
            for index in changed:
                if self._events[index] == OFF_ROUTE:
                    route = self._route_to(index, self.goals_m[index])
                    if route is None:
                        self.goals_m[index], route = self._new_goal(index)
                else:  # ARRIVED or STALLED: walk on to a new goal
                    self.goals_m[index], route = self._new_goal(index)
                self._routes[index] = route
                self._stall_s[index] = 0.0
            self._pack_routes(changed)
        return self.positions_m.copy(), self.velocities_mps.copy()

    def _notice(self, robot_xy_m: Sequence[float] | np.ndarray) -> None:
        """People who ignore the robot notice it once they stand bumped against it
        (within :data:`NOTICE_GAP_M` of its disc, slower than :data:`NOTICE_SPEED_MPS`),
        and steer around it from then on, until they are :data:`FORGET_DISTANCE_M` away."""
        offsets = self.positions_m - np.asarray(robot_xy_m, dtype=np.float64)
        distance_m = np.hypot(offsets[:, 0], offsets[:, 1])
        touching = distance_m <= self.params.radius_m + self.robot_radius_m + NOTICE_GAP_M
        blocked = np.hypot(self.velocities_mps[:, 0], self.velocities_mps[:, 1]) < NOTICE_SPEED_MPS
        self._aware |= touching & blocked
        self._aware &= distance_m < FORGET_DISTANCE_M

    def place(self, index: int, position_m: Sequence[float], goal_m: Sequence[float]) -> None:
        """Put person ``index`` at rest at ``position_m`` with the goal ``goal_m`` and a
        fresh route to it (for scripted encounters and tests; draws nothing from the
        generator). Raises ParameterError when either point is not walkable or no route
        joins them."""
        here = np.array(position_m, dtype=np.float64)
        goal = np.array(goal_m, dtype=np.float64)
        for role, point in (("position", here), ("goal", goal)):
            if not self.space.walkable_at(float(point[0]), float(point[1])):
                raise ParameterError(f"person {index}'s {role} ({point[0]}, {point[1]}) is not walkable")
        self.positions_m[index] = here
        self.velocities_mps[index] = 0.0
        self._facing[index] = 0.0
        route = self._route_to(index, goal)
        if route is None:
            raise ParameterError(
                f"no route for person {index} from ({here[0]}, {here[1]}) to ({goal[0]}, {goal[1]})"
            )
        self.goals_m[index] = goal
        self._routes[index] = route
        self.headings_rad[index] = self._route_heading(route)
        self._stall_s[index] = 0.0
        self._pack_routes([index])

    def _new_goal(self, index: int) -> tuple[np.ndarray, np.ndarray]:
        """A new goal for person ``index`` and the route to it; after :data:`GOAL_TRIES`
        unplannable goals, the person's own position (it stands, arrives at once and
        draws again next tick)."""
        here = self.positions_m[index]
        for _ in range(GOAL_TRIES):
            goal = draw_goal(self.space, self._rng, here, self.params.min_goal_distance_m)
            route = self._route_to(index, goal)
            if route is not None:
                return goal, route
        return here.copy(), np.vstack([here, here])

    def _route_to(self, index: int, goal_m: np.ndarray) -> np.ndarray | None:
        self.routes_planned += 1
        try:
            return self._planner.route(self.positions_m[index], goal_m)
        except PlanningError:
            return None

    def _pack_routes(self, changed: Sequence[int] | None = None) -> None:
        """Lay the routes out as the kernel reads them: one (P, 2) array and each person's
        slice. A person keeps its progress along its route, unless it is in ``changed``
        (None: everyone), whose progress starts at the new route's first point."""
        lengths = np.array([len(route) for route in self._routes], dtype=np.int64)
        ends = np.cumsum(lengths)
        begins = ends - lengths
        if changed is None:
            progress = np.zeros(len(lengths), dtype=np.int64)
        else:
            progress = self._route_index - self._route_layout.begin
            progress[list(changed)] = 0
        if self._routes:
            points = np.ascontiguousarray(np.concatenate(self._routes))
            arc = np.concatenate([self._arc(index) for index in range(len(self._routes))])
        else:
            points, arc = np.zeros((1, 2)), np.zeros(1)
        self._route_layout = Routes(points, arc, begins, ends)
        self._route_index = begins + progress
        self._routes_tuple = tuple(self._route_layout)
        self._people = tuple(
            People(
                self.positions_m,
                self.velocities_mps,
                self._facing,
                self.headings_rad,
                self.preferred_speed_mps,
                self._route_index,
                self._stall_s,
                self._aware,
                self._events,
                self._scratch,
            )
        )

    def _arc(self, index: int) -> np.ndarray:
        """Person ``index``'s route's arc lengths (made once per route)."""
        route = self._routes[index]
        cached = self._arcs.get(index)
        if cached is None or cached[0] is not route:
            cached = (route, _arc_lengths(route))
            self._arcs[index] = cached
        return cached[1]

    @staticmethod
    def _route_heading(route: np.ndarray) -> float:
        offset = route[-1] - route[0] if len(route) < 3 else route[2] - route[0]
        return float(np.arctan2(offset[1], offset[0]))


def _arc_lengths(route: np.ndarray) -> np.ndarray:
    """(L,) each point's distance along the route from its first."""
    steps = np.hypot(*np.diff(route, axis=0).T)
    return np.concatenate([[0.0], np.cumsum(steps)])
