"""The environment's reward: what one tick earned, by default progress along the shortest
path on the map, a step cost, and a bonus or penalty at the end; any callable of a
:class:`Transition` replaces it."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from scipy import ndimage

from robot_nav.grid.inflate import InflatedGrid
from robot_nav.outcomes import Outcome
from robot_nav.planning.distance_field import distance_field
from robot_nav.sim.observation import StepResult


@dataclass(frozen=True)
class Transition:
    """One tick as the reward sees it: how much nearer the goal it brought the robot along
    the map (``progress_m``, metres of the shortest path; negative when it went away),
    the distance left, the outcome when the episode ended, the collisions that began, the
    tick's length and the episode's own :class:`~robot_nav.sim.episode.StepResult`."""

    progress_m: float
    distance_to_goal_m: float
    outcome: Outcome | None
    new_collisions: int
    tick_s: float
    step: StepResult | None


RewardFunction = Callable[[Transition], float]
"""A reward: the value of one transition."""


@dataclass(frozen=True)
class ProgressReward:
    """The default reward of a tick: ``progress_weight`` per metre of progress along the
    shortest path on the map, minus ``step_cost``, plus ``reached_bonus`` when the robot
    reaches the goal, minus ``collision_penalty`` when it collides."""

    progress_weight: float = 1.0
    step_cost: float = 0.01
    reached_bonus: float = 10.0
    collision_penalty: float = 10.0

    def __call__(self, transition: Transition) -> float:
        """The reward of ``transition``."""
        value = self.progress_weight * transition.progress_m - self.step_cost
        if transition.outcome == Outcome.REACHED:
            value += self.reached_bonus
        elif transition.outcome == Outcome.COLLISION:
            value -= self.collision_penalty
        return value


class GoalDistance:
    """Metres of the shortest path from anywhere on a map to one goal: the geodesic
    distance over the map's FREE cells, and for any other cell the distance of the
    nearest FREE cell plus the straight line to it (so a robot whose centre is in an
    inflated cell still has a distance). ``inf`` where no path reaches the goal."""

    def __init__(self, grid: InflatedGrid, goal_xy_m: tuple[float, float]) -> None:
        spec = grid.spec
        free = grid.traversable
        field = distance_field(free, spec.world_to_cell(*goal_xy_m), spec.resolution_m)
        gaps, (rows, cols) = ndimage.distance_transform_edt(~free, return_indices=True)
        self._distance_m = (field[rows, cols] + gaps * spec.resolution_m).tolist()
        self._spec = spec

    def at(self, x_m: float, y_m: float) -> float:
        """The distance from the cell under (x_m, y_m), clamped onto the grid."""
        spec = self._spec
        col = min(max(int((x_m - spec.origin_x_m) // spec.resolution_m), 0), spec.cols - 1)
        row = min(max(int((y_m - spec.origin_y_m) // spec.resolution_m), 0), spec.rows - 1)
        return self._distance_m[row][col]
