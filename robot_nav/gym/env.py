"""``robot_nav/Navigate-v0``: a Gymnasium environment over the step-wise episode.

One world (scene and robot compiled, rasterised, inflated) is built per environment, and
every ``reset`` starts a new episode in it, as :class:`robot_nav.sim.episode.Episode`
runs them: a step is one control tick of the scenario's control rate. The spaces are in
:mod:`robot_nav.gym.spaces`, the default reward in :mod:`robot_nav.gym.reward`.

* ``scenario``: a scenario file (the same task on every reset) or a sweep file (a reset
  draws a task from its task distribution with the environment's generator, so
  ``reset(seed=s)`` gives the same task for the same ``s``; ``options={"task": i}`` picks
  the sweep's task ``i``, row ``i`` of ``robot-nav sweep``).
* ``terminated`` when the episode ends ``reached``, ``collision``, ``no_path`` or
  ``error``; ``truncated`` when it reaches its time limit (``timeout``). An episode whose
  task is over at its reset (no path on the map, or a start within the goal tolerance)
  reports it at the first step, which moves nothing.
* ``info`` (from ``reset`` and every ``step``): ``outcome`` (None while running),
  ``time_s``, ``collisions`` (so far), ``distance_to_goal_m`` (along the map), ``task``
  (the sweep index, or None), and ``expert_command``: the action (linear m/s, angular
  rad/s, float64) the scenario's own navigator and controller would command now, zeros
  once the episode ended. Driving the environment with it reproduces ``robot-nav run``
  of the task exactly. At the end, ``result``: the episode's
  :class:`~robot_nav.sim.result.RunResult` as its result file holds it.
* ``expert`` (default True): run the reference agent (:mod:`robot_nav.sim.agent`) beside
  the policy for ``expert_command``; it plans, updates its costmap and controls at every
  tick, and ends the episode when it gives up, as ``robot-nav run`` would. With
  ``expert=False`` no agent runs (``info`` has no ``expert_command``), so a policy pays
  for no planning or control past the first plan, which decides ``no_path``.
* ``render_mode="rgb_array"``: ``render()`` returns the current state from the overview
  camera with the plan, the trail, the goal and the lidar drawn (off-screen MuJoCo
  rendering; no GL is touched without it).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

from robot_nav.errors import EpisodeNotRunning, ParameterError
from robot_nav.gym.reward import GoalDistance, ProgressReward, RewardFunction, Transition
from robot_nav.gym.spaces import space_layout
from robot_nav.gym.tasks import ChosenTask, TaskSource
from robot_nav.outcomes import Outcome
from robot_nav.runtime import set_up
from robot_nav.sim.episode import Episode
from robot_nav.sim.observation import Observation, StepResult
from robot_nav.sim.world import build_world_of

TRUNCATING = (Outcome.TIMEOUT,)
"""Outcomes that truncate an episode; every other outcome terminates it."""


class NavigationEnv(gymnasium.Env[dict[str, np.ndarray], np.ndarray]):
    """Navigate to the goal of a scenario's or a sweep's task (see the module docstring).

    Raises ScenarioError or SceneError for a bad file (one line naming file and key),
    ParameterError for an unknown render mode or a bad reset option, RenderError when
    rendering is asked for and cannot start.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}  # noqa: RUF012 - Gymnasium's class attribute

    def __init__(
        self,
        scenario: str | Path,
        render_mode: str | None = None,
        reward: RewardFunction | None = None,
        render_width: int = 640,
        render_height: int = 480,
        expert: bool = True,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ParameterError(
                f"render_mode {render_mode!r} is not offered; choose one of {self.metadata['render_modes']}"
            )
        set_up()  # robot_nav's kernel cache and work clock, before any kernel runs
        self.render_mode = render_mode
        self._tasks = TaskSource(scenario)
        self._world = build_world_of(self._tasks.world_settings, self._tasks.path)
        self._tasks.attach(self._world)
        first = self._tasks.choose(np.random.default_rng(0), 0 if self._tasks.is_sweep else None)
        self._layout = space_layout(self._world, first.scenario)
        self.action_space = self._layout.action_space
        self.observation_space = self._layout.observation_space
        self.metadata = {**self.metadata, "render_fps": self._world.settings.control_rate_hz}
        self._reward = reward if reward is not None else ProgressReward()
        self._expert = expert
        self._episode = Episode(self._world, sense=True, reference=expert)
        self._render_size = (render_width, render_height)
        self._view: Any = None
        self._task: ChosenTask | None = None
        self._goal: GoalDistance | None = None
        self._distance_m = 0.0
        self._reported_end = False
        self._scan_of: object = None
        self._scan = self._layout.scan(None)

    @property
    def episode(self) -> Episode:
        """The step-wise episode underneath (read it; stepping it directly bypasses the
        environment)."""
        return self._episode

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start an episode: the sweep task ``options["task"]``, or one drawn from the
        environment's generator (seeded by ``seed``); a scenario file's one task."""
        super().reset(seed=seed)
        options = options or {}
        unknown = sorted(set(options) - {"task"})
        if unknown:
            raise ParameterError(f"unknown reset option {unknown[0]!r}; the environment takes 'task'")
        self._task = self._tasks.choose(self.np_random, options.get("task"))
        scenario = self._task.scenario
        observation = self._episode.reset(scenario)
        self._goal = GoalDistance(self._world.grid, scenario.goal_xy_m)
        self._distance_m = self._goal.at(observation.pose.x_m, observation.pose.y_m)
        self._reported_end = False
        if self._view is not None:
            self._view.aim(self._episode.plan)
        return self._observe(observation), self._info()

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """One control tick driving with ``action`` (clipped to the action box). Raises
        EpisodeNotRunning before a reset and after the end was reported."""
        if self._task is None:
            raise EpisodeNotRunning("no episode has started; call reset() first")
        episode = self._episode
        step: StepResult | None = None
        if episode.outcome is None:
            step = episode.step(self._layout.command(action))
            observation, new_collisions = step.observation, len(step.collisions)
        elif not self._reported_end:  # the task was over at its reset
            observation, new_collisions = episode.observation(), 0
        else:
            raise EpisodeNotRunning("the episode has ended; call reset() to start another")
        assert self._goal is not None
        distance_m = self._goal.at(observation.pose.x_m, observation.pose.y_m)
        finite = np.isfinite(distance_m) and np.isfinite(self._distance_m)
        progress_m = self._distance_m - distance_m if finite else 0.0
        self._distance_m = distance_m
        outcome = episode.outcome
        reward = self._reward(
            Transition(progress_m, distance_m, outcome, new_collisions, self._world.tick_s, step)
        )
        self._reported_end = outcome is not None
        return (
            self._observe(observation),
            float(reward),
            outcome is not None and outcome not in TRUNCATING,
            outcome in TRUNCATING,
            self._info(),
        )

    def _observe(self, observation: Observation) -> dict[str, np.ndarray]:
        """The observation dict; the scan entry is converted once per scan (a copy each
        time, so that a caller may change what it is given)."""
        assert self._task is not None
        if observation.scan is not self._scan_of:
            self._scan_of, self._scan = observation.scan, self._layout.scan(observation.scan)
        return self._layout.observe(observation, self._task.scenario.goal_xy_m, self._scan.copy())

    def _info(self) -> dict[str, Any]:
        episode = self._episode
        info: dict[str, Any] = {
            "outcome": None if episode.outcome is None else str(episode.outcome),
            "time_s": float(self._world.data.time),
            "collisions": len(episode.state.collisions),
            "distance_to_goal_m": self._distance_m,
            "task": self._task.index if self._task is not None else None,
        }
        if self._expert:
            reference = episode.reference
            command = (0.0, 0.0) if reference is None else (reference.linear_mps, reference.angular_radps)
            info["expert_command"] = np.array(command)
        if episode.outcome is not None:
            info["result"] = episode.result().to_dict()
        return info

    def render(self) -> np.ndarray | None:
        """The current state as an RGB array (with ``render_mode="rgb_array"``), else None."""
        if self.render_mode != "rgb_array" or self._task is None:
            return None
        if self._view is None:
            from robot_nav.render.recording import EpisodeView
            from robot_nav.render.video import VideoParams

            width, height = self._render_size
            self._view = EpisodeView(self._episode.plan, VideoParams(width=width, height=height))
        return self._view.frame(self._episode.state, self._episode.trail_m(), self._episode.outcome)

    def close(self) -> None:
        """End a running episode's hold on MuJoCo's warnings and free the renderer, if
        one was made."""
        self._episode.close()
        if self._view is not None:
            self._view.close()
            self._view = None
