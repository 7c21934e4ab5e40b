"""``robot_nav/Navigate-v0``: a Gymnasium environment over the step-wise episode.

Every task runs in its own world (scene and robot compiled, rasterised, inflated), built
when a task first needs it and kept while tasks use it (:mod:`robot_nav.gym.tasks`), and
every ``reset`` starts a new episode there, as :class:`robot_nav.sim.episode.Episode`
runs them: a step is one control tick of the scenario's control rate. The spaces are in
:mod:`robot_nav.gym.spaces`, the default reward in :mod:`robot_nav.gym.reward`.

* ``scenario``: a scenario file (the same task on every reset) or any sweep file, of one
  scene or over many worlds (a ``worlds:`` list, a folder, the generator): a reset draws
  a task from its task distribution with the environment's generator, so
  ``reset(seed=s)`` gives the same task for the same ``s``; ``options={"task": k}``
  starts the sweep's task ``k`` (row ``k`` of ``robot-nav sweep``) in its world.
* ``terminated`` when the episode ends ``reached``, ``collision``, ``no_path`` or
  ``error``; ``truncated`` when it reaches its time limit (``timeout``). An episode whose
  task is over at its reset (no path on the map, or a start within the goal tolerance)
  reports it at the first step, which moves nothing.
* ``info`` (from ``reset`` and every ``step``): ``outcome`` (None while running),
  ``time_s``, ``collisions`` (so far), ``path_distance_to_goal_m`` (the shortest path
  along the map, what the default reward's progress is measured on),
  ``straight_distance_to_goal_m`` (the straight line, as ``obs["goal"][0]``),
  ``distance_to_goal_m`` (the same as ``path_distance_to_goal_m``, its older name),
  ``task`` (the sweep's task number, or None), ``world`` (the index of its world), and
  ``expert_command``: the action the scenario's own navigator and controller would
  command now (in the action space's units: m/s and rad/s, or normalised; float64), zeros
  once the episode ended. Driving the environment with it reproduces ``robot-nav run``
  of the task exactly. At the end, ``result``: the episode's
  :class:`~robot_nav.sim.result.RunResult` as its result file holds it.
* ``expert`` (default True): run the reference agent (:mod:`robot_nav.sim.agent`) beside
  the policy for ``expert_command``; it plans, updates its costmap and controls at every
  tick, and ends the episode when it gives up, as ``robot-nav run`` would. With
  ``expert=False`` no agent runs (``info`` has no ``expert_command``), so a policy pays
  for no planning or control past the first plan, which decides ``no_path``.
* ``action_space``, ``dtype``, ``pose``, ``path_waypoints``, ``path_spacing_m``: the
  spaces' options (:class:`~robot_nav.gym.spaces.SpaceOptions`); ``kept_worlds``: how
  many built worlds stay built.
* ``render_mode="rgb_array"``: ``render()`` returns the current state from the overview
  camera with the plan, the trail, the goal and the lidar drawn (off-screen MuJoCo
  rendering; no GL is touched without it).
* Copies: ``copy.deepcopy(env)`` and ``pickle`` make a fresh environment from the same
  arguments (its worlds built anew, its generator's state carried over): the copy does
  not continue an episode; it must be reset (stepping it first raises
  EpisodeNotRunning), and resets as the original would.
* With ``action_space="normalized"`` the expert's command is scaled into [-1, 1], and
  driving with it reproduces ``robot-nav run`` to rounding (the same outcome and arrival
  time; poses within about 1e-14 m), not bit for bit.
* Vector environments: ``gymnasium.make_vec(..., vectorization_mode="async")`` steps one
  environment per worker process, but a step costs about a millisecond of CPU or less
  (0.5 ms on a free core) and the traffic between processes (the action out; the
  observation through shared memory, reward, flags and the ``info`` dict pickled back,
  then merged per key) costs as much again: measured, the workers spend about 1.6 ms of
  CPU per step against 0.9 ms in one process, and the main process 0.3 ms. With two
  workers on two cores the async vector runs at about the rate of one environment, not
  twice it; it pays where cores outnumber the workers and steps are dearer (large maps,
  crowds, rendering). ``vectorization_mode="sync"`` costs the ``info`` merging only.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

from robot_nav.errors import EpisodeNotRunning, ParameterError
from robot_nav.gym.reward import GoalDistance, ProgressReward, RewardFunction, Transition
from robot_nav.gym.spaces import SpaceOptions, space_layout
from robot_nav.gym.tasks import KEPT_WORLDS, ChosenTask, TaskSource
from robot_nav.outcomes import Outcome
from robot_nav.runtime import set_up
from robot_nav.sim.episode import Episode
from robot_nav.sim.observation import Observation, StepResult

TRUNCATING = (Outcome.TIMEOUT,)
"""Outcomes that truncate an episode; every other outcome terminates it."""
BUNDLED_SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
"""The checkout's scenarios folder, whose sweeps a missing ``scenario`` names."""


def missing_scenario() -> ParameterError:
    """The error of an environment made without ``scenario``, naming the bundled sweeps."""
    sweeps = sorted(
        str(path.relative_to(BUNDLED_SCENARIOS.parent))
        for folder in ("sweeps", "generated", "crowds", "real_maps")
        for path in (BUNDLED_SCENARIOS / folder).glob("*.yaml")
    )
    bundled = f"; the bundled sweeps: {', '.join(sweeps)}" if sweeps else ""
    return ParameterError(
        "robot_nav/Navigate-v0 needs scenario=: a scenario or sweep file, e.g. "
        f"gymnasium.make('robot_nav/Navigate-v0', scenario='scenarios/sweeps/office_random.yaml'){bundled}"
    )


class NavigationEnv(gymnasium.Env[dict[str, np.ndarray], np.ndarray]):
    """Navigate to the goal of a scenario's or a sweep's task (see the module docstring).

    Raises ParameterError without a scenario, for an unknown render mode, a space option
    not offered, a bad reset option or a NaN or infinite action; ScenarioError or
    SceneError for a bad file (one line naming file and key); RenderError when rendering
    is asked for and cannot start.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}  # noqa: RUF012 - Gymnasium's class attribute

    def __init__(
        self,
        scenario: str | Path | None = None,
        render_mode: str | None = None,
        reward: RewardFunction | None = None,
        render_width: int = 640,
        render_height: int = 480,
        expert: bool = True,
        action_space: str = "velocity",
        dtype: str | None = None,
        pose: str = "map",
        path_waypoints: int = 0,
        path_spacing_m: float = 0.5,
        kept_worlds: int = KEPT_WORLDS,
    ) -> None:
        self._arguments = {key: value for key, value in locals().items() if key not in ("self", "__class__")}
        if scenario is None:
            raise missing_scenario()
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ParameterError(
                f"render_mode {render_mode!r} is not offered; choose one of {self.metadata['render_modes']}"
            )
        options = SpaceOptions(action_space, dtype, pose, path_waypoints, path_spacing_m)
        set_up()  # robot_nav's kernel cache and work clock, before any kernel runs
        self.render_mode = render_mode
        self._tasks = TaskSource(scenario, kept_worlds)
        self._arguments["scenario"] = self._tasks.path  # absolute: a copy may load it anywhere
        first = self._tasks.choose(np.random.default_rng(0), 0 if self._tasks.is_sweep else None)
        self._layout = space_layout(first.world, first.scenario, options, bounded=not self._tasks.many_worlds)
        self.action_space = self._layout.action_space
        self.observation_space = self._layout.observation_space
        self.metadata = {**self.metadata, "render_fps": first.world.settings.control_rate_hz}
        self._reward = reward if reward is not None else ProgressReward()
        self._expert = expert
        self._episode = Episode(first.world, sense=True, reference=expert)
        self._render_size = (render_width, render_height)
        self._view: Any = None
        self._task: ChosenTask | None = None
        self._goal: GoalDistance | None = None
        self._distance_m = 0.0
        self._reported_end = False
        self._scan_of: object = None
        self._scan = self._layout.scan(None)

    def __reduce__(self) -> tuple[Any, ...]:
        """Copies and pickles are fresh environments of the same arguments, with this
        one's generator state (see the module docstring)."""
        return (_remade, (type(self), self._arguments, self.np_random.bit_generator.state))

    @property
    def episode(self) -> Episode:
        """The step-wise episode underneath, in the current task's world (read it;
        stepping it directly bypasses the environment)."""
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
        self._task = task = self._tasks.choose(self.np_random, options.get("task"))
        if task.world is not self._episode.world:
            self._episode.close()
            self._episode = Episode(task.world, sense=True, reference=self._expert)
            self._close_view()
        observation = self._episode.reset(task.scenario)
        self._goal = GoalDistance(task.world.grid, task.scenario.goal_xy_m)
        self._distance_m = self._goal.at(observation.pose.x_m, observation.pose.y_m)
        self._reported_end = False
        if self._view is not None:
            self._view.aim(self._episode.plan)
        return self._observe(observation), self._info()

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """One control tick driving with ``action`` (clipped to the action box). Raises
        EpisodeNotRunning before a reset and after the end was reported, ParameterError
        for a NaN or infinite action."""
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
            Transition(progress_m, distance_m, outcome, new_collisions, episode.world.tick_s, step)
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
        scenario = self._task.scenario
        return self._layout.observe(
            observation, scenario.goal_xy_m, self._scan.copy(), scenario.start, self._episode.state.path_m
        )

    def _info(self) -> dict[str, Any]:
        episode, task = self._episode, self._task
        pose = episode.observation().pose if task is not None else None
        straight_m = math.nan
        if task is not None and pose is not None:
            goal = task.scenario.goal_xy_m
            straight_m = math.hypot(goal[0] - pose.x_m, goal[1] - pose.y_m)
        info: dict[str, Any] = {
            "outcome": None if episode.outcome is None else str(episode.outcome),
            "time_s": float(episode.world.data.time),
            "collisions": len(episode.state.collisions),
            "distance_to_goal_m": self._distance_m,
            "path_distance_to_goal_m": self._distance_m,
            "straight_distance_to_goal_m": straight_m,
            "task": task.index if task is not None else None,
            "world": task.world_index if task is not None else None,
        }
        if self._expert:
            info["expert_command"] = self._expert_action(episode.reference)
        if episode.outcome is not None:
            info["result"] = episode.result().to_dict()
        return info

    def _expert_action(self, reference: Any) -> np.ndarray:
        """The reference command as an action (zeros without one)."""
        if reference is None:
            return np.zeros(2)
        command = np.array([reference.linear_mps, reference.angular_radps])
        layout = self._layout
        if layout.options.action_space == "normalized":
            command = command / np.array([layout.top_linear_mps, layout.top_angular_radps])
        return command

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

    def _close_view(self) -> None:
        if self._view is not None:
            self._view.close()
            self._view = None

    def close(self) -> None:
        """End a running episode's hold on MuJoCo's warnings and free the renderer, if
        one was made."""
        self._episode.close()
        self._close_view()


def _remade(kind: type[NavigationEnv], arguments: dict[str, Any], rng_state: dict[str, Any]) -> NavigationEnv:
    """A fresh environment of ``arguments`` whose generator is in ``rng_state``."""
    env = kind(**arguments)
    env.np_random.bit_generator.state = rng_state
    return env
