"""The step-wise episode: a world built once, then ``reset`` to a task and ``step`` one
control tick at a time until the episode ends, as dm_control's and Gymnasium's
environments run.

An episode joins four parts, each in its own module: the world (:mod:`~robot_nav.sim.world`:
reset and physics), the navigation task (:mod:`~robot_nav.sim.task`: the monitors, the time
limit and the one place that decides the outcome), the reference agent
(:mod:`~robot_nav.sim.agent`: navigator and controller, whose command for the next tick is
the observation's ``reference``) and the log (:mod:`~robot_nav.sim.log`: rows, stops, scans
and the result). Everything one episode holds is one object made by :meth:`Episode.reset`.

A tick: the command is applied to the wheels (the caller's, or the reference), the people
move, the physics steps through one control period with the task's monitors after every
physics step, the robot's state is logged, and, unless the episode ended, the scanner
takes a scan when one is due and the reference agent works out the next tick's command.

Sim time decides everything (control ticks, scans, arrival, time limit), so an episode
gives the same result every time, wall-clock fields aside, whatever episodes ran before
it in the same world. :func:`run_episode`, ``robot-nav run``, sweeps, videos, the pytest
plugin and the Gymnasium environment all drive episodes through :meth:`Episode.step`.

MuJoCo's process-wide warning callback points at the episode's stability monitor from
its reset to its end (or to :meth:`Episode.close`, or the next reset, for an episode left
running), so a warning's text goes into the result instead of being printed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.errors import EpisodeNotRunning, ParameterError
from robot_nav.geometry import Pose2D
from robot_nav.kernel_clock import work_clock
from robot_nav.localization.belief import Belief
from robot_nav.localization.params import LocalizationParams
from robot_nav.navigation.navigator import NavigationEnd
from robot_nav.outcomes import Outcome
from robot_nav.robot.parts import Robot
from robot_nav.sensors.lidar import LidarScan
from robot_nav.settings import Scenario
from robot_nav.sim.agent import ReferenceAgent
from robot_nav.sim.first_plan import EpisodePlan, plan_episode
from robot_nav.sim.log import EpisodeEnd, EpisodeLog
from robot_nav.sim.observation import Observation, RunState, StepObserver, StepResult
from robot_nav.sim.people import EpisodePeople
from robot_nav.sim.result import RunResult
from robot_nav.sim.task import NO_PATH_ON_MAP, NavigationTask
from robot_nav.sim.world import World

__all__ = [
    "NO_PATH_ON_MAP",
    "Episode",
    "Observation",
    "RunState",
    "StepObserver",
    "StepResult",
    "run_episode",
]


@dataclass(eq=False)
class EpisodeRun:
    """Everything one episode holds, made by :meth:`Episode.reset`: its world, plan, task, log,
    reference agent (None without one, or without a route), people (None without), the
    observers, the state they see, whether it scans, and what it measured last."""

    world: World
    plan: EpisodePlan
    task: NavigationTask
    log_book: EpisodeLog
    agent: ReferenceAgent | None
    people: EpisodePeople | None
    observers: list[StepObserver]
    state: RunState
    scanning: bool
    wall_start: float
    pose: Pose2D
    measured: VelocityCommand = STOP
    reference: VelocityCommand | None = None
    wall_end: float | None = None
    capturing: bool = False
    belief: Belief | None = None
    """The robot's estimate of its pose (None: it knows the true one)."""

    def notify(self) -> None:
        """Show the observers the current physics step."""
        for observer in self.observers:
            observer.on_step(self.plan, self.state)

    def log(self, pose: Pose2D | None = None) -> None:
        """Log a trajectory row for the current state (``pose``, when given, is the
        base's pose now) and keep the pose and the measured body velocity."""
        data = self.world.data
        reader = self.world.robot.reader(data)
        self.pose = pose = reader.pose() if pose is None else pose
        self.measured = measured = reader.velocity(pose.yaw_rad)
        time_s = float(data.time)
        self.log_book.record(time_s, pose, measured)
        if self.belief is not None:
            self.belief.observe(time_s, pose, data)
        if self.people is not None:
            self.people.record(time_s, data, pose.yaw_rad)

    def observation(self) -> Observation:
        """The observation of the current state."""
        belief = self.belief
        return Observation(
            float(self.world.data.time),
            self.pose,
            self.measured,
            self.state.scan,
            self.reference,
            None if belief is None else belief.pose,
            None if belief is None else belief.velocity,
        )

    def sense_and_consult(self) -> Outcome | None:
        """Take a scan when one is due, then ask the reference agent for the next tick's
        command, noting the controller's stops. Returns what ended the episode when the
        agent gives up."""
        scan = self._sense()
        agent = self.agent
        if agent is None:
            return None
        decision = agent.act(self.observation(), scan)
        self.state.path_m = agent.path_m
        if isinstance(decision, NavigationEnd):
            return self.task.give_up(decision)
        self.log_book.controller_stop(float(self.world.data.time), self.pose, agent.stop_reason)
        self.reference = decision
        return None

    def _sense(self) -> LidarScan | None:
        """The scan taken now, when the episode scans and one is due (None otherwise)."""
        lidar = self.world.lidar
        if not self.scanning or lidar is None or not lidar.due(float(self.world.data.time)):
            return None
        scan = lidar.scan(self.world.data)
        if scan is None:  # lost (the scanner's scan_dropout)
            return None
        self.log_book.scan(scan)
        self.state.scan = scan
        return scan

    def end(self) -> EpisodeEnd:
        """What the task and the agent say of the episode so far, for its result."""
        task, agent, plan = self.task, self.agent, self.plan
        plans = list(agent.plans) if agent is not None else []
        if plan.route is None and plan.unreachable is not None:
            plans.append(plan.unreachable)
        wall_end = self.wall_end if self.wall_end is not None else work_clock()
        return EpisodeEnd(
            outcome=self.state.outcome,
            arrival_time_s=task.arrival_time_s,
            collisions=tuple(self.state.collisions),
            error=task.error,
            end_reason=task.end_reason,
            plans=tuple(plans),
            recoveries=tuple(agent.recoveries) if agent is not None else (),
            wall_time_s=wall_end - self.wall_start,
            timing=agent.timing_summary() if agent is not None else None,
            localization=self.belief.log.summary() if self.belief is not None else None,
        )


class Episode:
    """Episodes in one built world, driven one control tick at a time.

    :meth:`reset` starts an episode (planning its task on the map unless given a plan)
    and returns the first observation; :meth:`step` advances one control tick, with the
    caller's command or, given none, the reference command; :meth:`result` is the
    :class:`RunResult` so far. With ``reference`` (the default) the scenario's reference
    agent plans, senses and works out its command at every tick whoever drives, so its
    plans and the reference stay available (and it ends the episode when it gives up);
    without, nothing is planned after the first plan and the caller drives. ``sense``:
    take lidar scans at the lidar's rate even where the navigation does not use them
    (static mode, or no reference agent), for a caller that observes them; scans never
    change the physics.

    Raises EpisodeNotRunning from :meth:`step` before a reset or after the end.
    """

    def __init__(self, world: World, sense: bool = False, reference: bool = True) -> None:
        self.world = world
        self.sense = sense
        self.uses_reference = reference
        self._run: EpisodeRun | None = None
        self._idle_state = RunState()

    # -- the episode's life ------------------------------------------------------------

    def reset(
        self,
        task: Scenario | EpisodePlan,
        observers: Sequence[StepObserver] = (),
        wall_start: float | None = None,
    ) -> Observation:
        """Start an episode of ``task`` (a scenario, planned here with
        :func:`~robot_nav.sim.first_plan.plan_episode`, or a plan made already) in this
        world and return the first observation. ``observers`` watch this episode only;
        ``wall_start`` (a :func:`~robot_nav.kernel_clock.work_clock` reading) is when its
        wall time began, by default once it is planned (the first plan has a time of its
        own: ``planning_wall_time_s``).

        An episode can end at its reset (no path on the map, or the start within the
        goal tolerance): :attr:`outcome` is then set and :meth:`step` refuses. Raises as
        :func:`~robot_nav.sim.first_plan.plan_episode` for a scenario.
        """
        self.close()
        plan = task if isinstance(task, EpisodePlan) else plan_episode(self.world, task)
        run = self._run = self._begin(plan, observers, work_clock() if wall_start is None else wall_start)
        if plan.route is None:
            run.log()
            self._finish(run, run.task.no_path())
            return self.observation()
        run.task.stability.capture()
        run.capturing = True
        try:
            pose = self.world.robot.pose(self.world.data)
            run.state.path_m = plan.path_m
            if run.agent is not None:
                run.agent.start(float(self.world.data.time), pose)
                run.state.path_m = run.agent.path_m
            run.log(pose)
            run.notify()
            outcome = run.task.at_start()
            if outcome is None:
                outcome = run.sense_and_consult()
            if outcome is not None:
                self._finish(run, outcome)
        except BaseException:
            self.close()
            raise
        return self.observation()

    def _begin(self, plan: EpisodePlan, observers: Sequence[StepObserver], wall_start: float) -> EpisodeRun:
        """Reset the world to the plan's start, place the people and make the episode's
        task, log and reference agent."""
        world, scenario = self.world, plan.scenario
        world.reset(scenario.start)
        state = RunState()
        people = None
        if world.people is not None:
            seed = scenario.crowd_seed
            if isinstance(seed, tuple):
                seed = np.random.SeedSequence(seed[0], spawn_key=seed[1:])
            start = (scenario.start.x_m, scenario.start.y_m)
            people = EpisodePeople(world.people, world.scene.model, world.robot, start, seed)
            people.place(world.data)
            state.people = people.state
        replanning = scenario.episode.navigation.replanning
        scanning = world.lidar is not None and (self.sense or (self.uses_reference and replanning))
        agent = None
        if self.uses_reference and plan.route is not None:
            agent = ReferenceAgent(plan, people, scanning)
        task = NavigationTask(plan, people, state.collisions)
        return EpisodeRun(
            world=world,
            plan=plan,
            task=task,
            log_book=EpisodeLog(),
            agent=agent,
            people=people,
            observers=list(observers),
            state=state,
            scanning=scanning,
            wall_start=wall_start,
            pose=scenario.start,
            belief=_belief(scenario.episode.localization, world.robot),
        )

    def step(self, command: VelocityCommand | None = None) -> StepResult:
        """Advance one control tick driving with ``command`` (None: the reference
        command). Raises EpisodeNotRunning before a reset or once the episode ended, and
        ParameterError for no command in an episode without the reference agent."""
        run = self._running()
        applied = run.reference if command is None else command
        if applied is None:
            raise ParameterError("this episode has no reference agent: step() needs a command")
        state, world, task = run.state, self.world, run.task
        seen = len(state.collisions)
        try:
            world.apply(applied)
            state.command = applied
            steps = task.steps_this_tick()
            if run.people is not None:  # people move once a tick, before its physics
                state.people = run.people.step(world.data, steps * float(world.scene.model.opt.timestep))
            on_step = run.notify if run.observers else None
            outcome = task.run_tick(steps, run.pose, on_step)
            run.log()
            if outcome is None:
                outcome = run.sense_and_consult()
            if outcome is not None:
                self._finish(run, outcome)
        except BaseException:
            self.close()
            raise
        return StepResult(self.observation(), state.outcome, tuple(state.collisions[seen:]), applied)

    def close(self) -> None:
        """Give MuJoCo's warnings back to whoever had them before a running episode took
        them (an ended episode has already). The episode can still be read."""
        run = self._run
        if run is not None and run.capturing:
            run.capturing = False
            run.task.stability.release()

    def _running(self) -> EpisodeRun:
        run = self._run
        if run is None or run.state.outcome is not None:
            raise EpisodeNotRunning(
                "the episode has ended; call reset() to start another"
                if run is not None
                else "no episode has started; call reset() first"
            )
        return run

    def _finish(self, run: EpisodeRun, outcome: Outcome) -> None:
        """End the episode with what ended it: the task decides the outcome."""
        run.state.outcome = run.task.decide(outcome)
        run.reference = None
        run.wall_end = work_clock()
        try:
            for observer in run.observers:
                observer.on_end(run.plan, run.state)
        finally:
            self.close()

    # -- what the episode exposes ------------------------------------------------------

    @property
    def plan(self) -> EpisodePlan:
        """The plan of the current episode. Raises EpisodeNotRunning before a reset."""
        if self._run is None:
            raise EpisodeNotRunning("no episode has started; call reset() first")
        return self._run.plan

    @property
    def state(self) -> RunState:
        """What observers see (a blank state before the first reset)."""
        return self._run.state if self._run is not None else self._idle_state

    @property
    def people(self) -> EpisodePeople | None:
        """The current episode's people (None without, or before a reset)."""
        return self._run.people if self._run is not None else None

    @property
    def robot(self) -> Robot:
        """The world's robot."""
        return self.world.robot

    @property
    def outcome(self) -> Outcome | None:
        """How the episode ended (None while it runs)."""
        return self.state.outcome

    @property
    def reference(self) -> VelocityCommand | None:
        """The reference command for the next tick (None once the episode ended, and
        without the reference agent)."""
        return self._run.reference if self._run is not None else None

    @property
    def tick_s(self) -> float:
        """Seconds of sim time in a control tick."""
        return self.world.tick_s

    def observation(self) -> Observation:
        """The observation of the current state (what the last reset or step returned).
        Raises EpisodeNotRunning before a reset."""
        if self._run is None:
            raise EpisodeNotRunning("no episode has started; call reset() first")
        return self._run.observation()

    def trail_m(self) -> np.ndarray:
        """(N, 2) positions of the base logged so far, one per tick."""
        return self._run.log_book.trail_m() if self._run is not None else np.zeros((0, 2))

    def result(self) -> RunResult:
        """The :class:`RunResult` of the episode so far (its ``outcome`` None while it
        runs). Raises EpisodeNotRunning before a reset."""
        plan = self.plan
        run = self._run
        assert run is not None
        return run.log_book.result(plan, run.end(), self.world.robot.pose(self.world.data), run.people)


def run_episode(
    plan: EpisodePlan, observers: Sequence[StepObserver] = (), wall_start: float | None = None
) -> RunResult:
    """Drive a planned episode in its world to its end with the reference agent and
    collect the result. ``wall_start`` (a :func:`~robot_nav.kernel_clock.work_clock`
    reading) is when its wall time began, by default now."""
    episode = Episode(plan.world)
    observation = episode.reset(plan, observers, wall_start)
    while episode.outcome is None:
        observation = episode.step(observation.reference).observation
    return episode.result()


def _belief(params: LocalizationParams, robot: Robot) -> Belief | None:
    """The episode's belief of its pose (None: ``ground_truth``, the robot knows it)."""
    return Belief(params, robot) if params.estimated else None
