"""The navigation task of one episode: reach the goal within the time limit without a
collision. It watches every physics step (the collision, goal and stability monitors),
and :meth:`NavigationTask.decide` is the one place where the episode's outcome is
decided, whatever ended it: a monitor, the time limit, the first plan, or the reference
agent giving up.

A tick's physics is one loop over its physics steps with the monitors after each. When
nothing can happen during the tick (far from every obstacle, person and the goal, no
contact going on, nobody observing each step), the loop takes the tick's steps in one
stride and checks once after it: the same physics, the monitors' verdict unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

from robot_nav.geometry import Pose2D
from robot_nav.navigation.navigator import NavigationEnd
from robot_nav.outcomes import Outcome
from robot_nav.people import ContactCause
from robot_nav.sim.first_plan import EpisodePlan
from robot_nav.sim.monitors import CollisionEvent, CollisionMonitor, GoalMonitor, StabilityMonitor
from robot_nav.sim.people import EpisodePeople

NO_PATH_ON_MAP = "no path from the start to the goal on the map"
"""The end reason of an episode whose first plan found no path."""

ENDINGS_A_COLLISION_OVERRULES = (Outcome.REACHED, Outcome.TIMEOUT)
"""Outcomes that become ``collision`` when the robot collided earlier in the episode
(with ``stop_on_collision`` off, a collision does not end the episode at once)."""


class NavigationTask:
    """The task of one episode in its world (made by the episode's reset, after the
    world's reset and the people's placing). ``collisions`` is the list the robot's
    collisions are added to (the episode's :class:`~robot_nav.sim.episode.RunState`
    shares it); contacts a person caused are judged by ``people`` and left out."""

    def __init__(
        self, plan: EpisodePlan, people: EpisodePeople | None, collisions: list[CollisionEvent]
    ) -> None:
        world, scenario = plan.world, plan.scenario
        settings = scenario.episode
        self.plan = plan
        self.world = world
        self.people = people
        self.collisions = collisions
        self.stability = StabilityMonitor()
        self.arrival_time_s: float | None = None
        self.error: str | None = None
        self.end_reason: str | None = None
        self._collision_monitor = CollisionMonitor(world.scene)
        self._goal = GoalMonitor(world.scene, scenario.goal_xy_m, settings.goal_tolerance_m)
        self._stop_on_collision = settings.stop_on_collision
        self._time_decimals = world.time_decimals
        self._timestep_s = float(world.scene.model.opt.timestep)
        self._max_steps = math.ceil(settings.time_limit_s / self._timestep_s - 1e-9)
        self._steps = 0

    # -- what ends the episode -----------------------------------------------------------

    def no_path(self) -> Outcome:
        """The outcome of an episode whose first plan found no path (it ends at its reset)."""
        self.end_reason = NO_PATH_ON_MAP
        return Outcome.NO_PATH

    def at_start(self) -> Outcome | None:
        """``reached`` when the start is within the goal tolerance, else None."""
        data = self.world.data
        if self._goal.reached(data):
            self.arrival_time_s = float(data.time)
            return Outcome.REACHED
        return None

    def give_up(self, end: NavigationEnd) -> Outcome:
        """The outcome when the driver (the reference agent) ends the episode with ``end``."""
        self.end_reason = end.reason
        return end.outcome

    def decide(self, candidate: Outcome) -> Outcome:
        """How the episode ends, given what ended it: the one place where an outcome is
        decided. With ``stop_on_collision`` off a collision still decides it."""
        if self.collisions and candidate in ENDINGS_A_COLLISION_OVERRULES:
            return Outcome.COLLISION
        return candidate

    # -- a tick ---------------------------------------------------------------------------

    def steps_this_tick(self) -> int:
        """The physics steps of the next tick (fewer for the last, at the time limit)."""
        return min(self.plan.steps_per_tick, self._max_steps - self._steps)

    def run_tick(self, steps: int, pose: Pose2D, on_step: Callable[[], None] | None) -> Outcome | None:
        """Step the world's physics ``steps`` steps from the base's ``pose`` with every
        monitor after each (``on_step``, when given, after each too), then check the
        physics' health and the time limit. Returns what ended the episode during the
        tick, or None (:meth:`decide` makes it the outcome)."""
        outcome = self._physics(steps, pose, on_step)
        self._steps += steps
        data = self.world.data
        data.time = round(data.time, self._time_decimals)
        if outcome is None:
            self.error = self.stability.problem(data)
            if self.error is not None:
                return Outcome.ERROR
            if self._steps >= self._max_steps:
                return Outcome.TIMEOUT
        return outcome

    def _physics(self, steps: int, pose: Pose2D, on_step: Callable[[], None] | None) -> Outcome | None:
        """The tick's physics steps, the monitors after each: the outcome if one ends the
        episode. In one stride, checked once, when nothing can happen this tick."""
        world = self.world
        data, guard = world.data, world.guard
        base_travel_m: float | None = None
        robot_travel_m: float | None = None
        if self.plan.guard is guard:  # one read of the velocity for both
            base_travel_m, robot_travel_m = guard.travels_m(data)
        near_goal = self.arrival_time_s is None and self._goal_possible_this_tick(pose, base_travel_m)
        people = self.people.state if self.people is not None else None
        discs = (people.positions_m, people.radii_m) if people is not None else None
        quiet_tick = (
            on_step is None
            and not near_goal
            and self._collision_monitor.idle
            and guard.clear(data, pose.x_m, pose.y_m, discs, robot_travel_m)
        )
        stride = steps if quiet_tick else 1
        for _ in range(0, steps, stride):
            world.step_physics(stride)
            outcome = self._after_physics_step(near_goal)
            if on_step is not None:
                on_step()
            if outcome is not None:
                return outcome
        return None

    def _after_physics_step(self, near_goal: bool) -> Outcome | None:
        """The monitors after a physics step: ``collision`` (when it ends the episode) or
        ``reached``, else None."""
        data = self.world.data
        monitor = self._collision_monitor
        events = None if monitor.quiet(data) else monitor.check(data)
        if events:
            events = [replace(event, time_s=round(event.time_s, self._time_decimals)) for event in events]
            if self.people is not None:
                events = [event for event in events if not self._person_caused(event)]
            if events:
                self.collisions.extend(events)
                if self._stop_on_collision:
                    return Outcome.COLLISION
        if near_goal and self._goal.reached(data):
            self.arrival_time_s = round(float(data.time), self._time_decimals)
            return Outcome.REACHED
        return None

    def _goal_possible_this_tick(self, pose: Pose2D, travel_m: float | None) -> bool:
        """Whether the base could reach the goal within the next control tick: false while
        it is farther than the tolerance plus the most it can travel in a tick, so the
        per-step goal test can be skipped. ``travel_m``: the plan's guard's
        ``travel_m(data, whole_robot=False)`` now, when the caller has it already."""
        plan = self.plan
        goal = plan.scenario.goal_xy_m
        if travel_m is None:
            travel_m = plan.guard.travel_m(self.world.data, whole_robot=False)
        reach = plan.scenario.episode.goal_tolerance_m + travel_m
        return math.hypot(pose.x_m - goal[0], pose.y_m - goal[1]) <= reach

    def _person_caused(self, event: CollisionEvent) -> bool:
        """Whether ``event`` is a contact a person caused (judged and kept as such) or
        continues a contact with a person judged moments before (one physical contact is
        one event); every other event is a collision of the robot's."""
        assert self.people is not None
        if self.people.continues(event):
            return True
        contact = self.people.judge(event, self.world.data)
        return contact is not None and contact.cause is ContactCause.PERSON
