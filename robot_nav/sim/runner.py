"""One headless run of a scenario: a world built for it and one episode in that world.

Batches, sweeps and videos run the same episodes (:mod:`robot_nav.sim.episode`); a sweep
builds its world once and runs many.
"""

from __future__ import annotations

from collections.abc import Sequence

from robot_nav.settings import Scenario
from robot_nav.sim.barn_score import scored
from robot_nav.sim.episode import StepObserver, run_episode
from robot_nav.sim.first_plan import EpisodePlan, plan_episode
from robot_nav.sim.result import RunResult
from robot_nav.sim.world import build_world_of


def prepare_run(scenario: Scenario) -> EpisodePlan:
    """Build the scenario's world and plan its episode, ready for
    :func:`~robot_nav.sim.episode.run_episode`. Raises as :func:`run_scenario`."""
    return plan_episode(build_world_of(scenario.world, scenario.source or scenario.name), scenario)


def run_scenario(scenario: Scenario, observers: Sequence[StepObserver] = ()) -> RunResult:
    """Build the scenario's world and run its one episode. Raises SceneError or
    ScenarioError for bad inputs; every simulated outcome (including no_path and error)
    is a result. Its ``wall_time_s`` is the episode's (the world build and the first plan
    are not in it); it carries its BARN score where the scenario names ``barn_score``."""
    prepared = prepare_run(scenario)
    return scored(prepared, run_episode(prepared, observers))
