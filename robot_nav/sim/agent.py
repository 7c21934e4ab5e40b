"""The reference agent: the scenario's own navigation stack (navigator with its global
planner, live costmap and recoveries, and controller), which turns an observation into
the command for the next tick, or ends the episode when it gives up.

It is made per episode, after the episode's reset, and sees what a robot's own stack
would: the observation (time, pose, measured velocity), the lidar scan taken at that
tick, and the people that scan shows (:func:`~robot_nav.sensors.people_tracker.sight_people`).
An episode made without it (the Gymnasium environment with ``expert=False``) plans,
senses for the costmap and controls nothing.
"""

from __future__ import annotations

import numpy as np

from robot_nav.control.base import Controller, VelocityCommand
from robot_nav.control.registry import make_controller
from robot_nav.control.regulated_pure_pursuit import RegulatedPurePursuitController
from robot_nav.geometry import Pose2D
from robot_nav.kernel_clock import work_clock
from robot_nav.localization.frames import into_belief
from robot_nav.navigation.global_planner import GlobalPath
from robot_nav.navigation.navigator import NavigationEnd, Navigator, PlanRecord, RecoveryRecord
from robot_nav.navigation.timing import CommandDelay
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sensors.people_tracker import sight_people
from robot_nav.sim.first_plan import EpisodePlan, global_planner
from robot_nav.sim.observation import Observation
from robot_nav.sim.people import EpisodePeople


class ReferenceAgent:
    """The scenario's navigator and controller for one planned episode. ``people``: the
    episode's people (None without); ``scanning``: whether the episode takes lidar scans
    (the navigator's recoveries wait for them)."""

    def __init__(self, plan: EpisodePlan, people: EpisodePeople | None, scanning: bool) -> None:
        world, scenario = plan.world, plan.scenario
        settings = scenario.episode
        replanning = settings.navigation.replanning
        people_layer = world.people_layer if replanning else None
        costmap = world.costmap
        if replanning:
            costmap = people_layer.costmap if people_layer is not None else world.live_costmap.costmap
        self.plan = plan
        self.controller: Controller = make_controller(settings.controller, costmap)
        footprint = world.robot.geometry.footprint
        if not footprint.is_circle and isinstance(self.controller, RegulatedPurePursuitController):
            # a robot that is not round: the controller (and so the recoveries) check its outline
            self.controller.use_footprint(footprint)
        self.navigator = Navigator(
            settings.navigation,
            global_planner(world, settings),
            self.controller,
            world.cell_of(*scenario.goal_xy_m),
            world.live_costmap if replanning else None,
            scanning=scanning,
            people_layer=people_layer,
            timing=settings.timing.planner,
        )
        self.timing = settings.timing
        self._delay = CommandDelay(settings.timing.controller)
        self._people = people
        self._person_of_geom = world.people.bodies.person_of_geom if world.people is not None else None
        self._tick_s = world.tick_s

    def start(self, time_s: float, pose: Pose2D) -> None:
        """Begin the episode at ``time_s`` from ``pose`` along the plan's first path."""
        plan = self.plan
        assert plan.route is not None, "an episode without a route has no agent"
        self.controller.reset()
        first = GlobalPath(plan.route, plan.path_m, plan.planning_wall_time_s)
        self.navigator.start(time_s, pose, first)

    def act(self, observation: Observation, scan: LidarScan | None) -> VelocityCommand | NavigationEnd:
        """The command for the next tick, or the end of the episode, given the
        observation and ``scan``, the lidar scan taken at this tick (None when none was)."""
        sighting = None
        if scan is not None and self._people is not None and self._person_of_geom is not None:
            sighting = sight_people(scan, self._person_of_geom, self._people.state)
        pose, velocity = observation.pose, observation.velocity
        if observation.estimated_pose is not None:  # the stack sees its estimate, and senses from there
            scan, sighting = into_belief(scan, sighting, pose, observation.estimated_pose)
            pose, velocity = observation.estimated_pose, observation.estimated_velocity or velocity
        begin = work_clock()
        step = self.navigator.command(observation.time_s, pose, velocity, self._tick_s, scan, sighting)
        if isinstance(step, NavigationEnd):
            return step
        return self._delay.apply(observation.time_s, step, work_clock() - begin)

    def timing_summary(self) -> dict[str, object] | None:
        """The result's ``navigation.timing``: the modes, whether the run is reproducible,
        the planner's latencies added up and the controller's mean latency per command (s;
        None in instant mode)."""
        if self.timing.instant:
            return None
        return {
            **self.timing.to_dict(),
            "planner_latency_total_s": sum(plan.latency_s or 0.0 for plan in self.navigator.plans),
            "controller_latency_mean_s": self._delay.mean_latency_s,
        }

    @property
    def stop_reason(self) -> str | None:
        """Why the controller's last command stops for a known obstacle (None: it did not)."""
        return self.controller.stop_reason

    @property
    def path_m(self) -> np.ndarray:
        """The path being followed now."""
        return self.navigator.path_m

    @property
    def plans(self) -> list[PlanRecord]:
        """Every plan the navigator made this episode, the first included."""
        return self.navigator.plans

    @property
    def recoveries(self) -> list[RecoveryRecord]:
        """Every recovery the navigator started this episode."""
        return self.navigator.recoveries
