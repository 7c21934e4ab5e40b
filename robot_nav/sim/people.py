"""The people of a world and of an episode: their bodies composed into the scene once per
world, the space they walk in, and per episode their motion (once per control tick,
before the tick's physics), who caused each robot-person contact, and the record their
social metrics are measured on (:mod:`robot_nav.people`).

A contact between the robot and a person is judged at the physics step it begins
(:func:`robot_nav.people.contacts.attribute_contact`: robot-caused when the robot moves
towards the person faster than :data:`~robot_nav.people.contacts.ROBOT_CAUSED_SPEED_MPS`,
person-caused otherwise); only robot-caused contacts count as the episode's collisions.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from robot_nav.grid.occupancy import OccupancyGrid
from robot_nav.grid.rasterize import HeightBand, RasterParams, rasterize_model
from robot_nav.people import (
    BodyShape,
    People,
    PeopleBodies,
    PeopleParams,
    PeopleSpace,
    PeopleState,
    PersonContact,
    SocialMetrics,
    TrajectoryRecorder,
    add_people,
    attribute_contact,
    body_shapes,
    check_patrol,
    continues_contact,
    people_space,
    social_metrics,
)
from robot_nav.robot.model import Robot
from robot_nav.sim.monitors import CollisionEvent

PERSON_HEIGHT_BAND = HeightBand(0.02, 1.8)
"""The heights at which an obstacle blocks a person (people do not walk under tables)."""


def people_edit(params: PeopleParams | None) -> Callable[[mujoco.MjSpec], None] | None:
    """The scene edit that adds the people's bodies (None without people)."""
    if params is None or params.empty:
        return None
    shapes = body_shapes(params)
    return lambda spec: add_people(spec, shapes)


@dataclass(frozen=True, eq=False)
class WorldPeople:
    """A world's people: their params, body shapes and bodies in the compiled model, and
    the space the crowd walks in (None without a crowd)."""

    params: PeopleParams
    shapes: tuple[BodyShape, ...]
    bodies: PeopleBodies
    space: PeopleSpace | None

    @property
    def body_ids(self) -> frozenset[int]:
        """The people's bodies."""
        return frozenset(self.bodies.body_ids)


def world_people(
    params: PeopleParams,
    model: mujoco.MjModel,
    data: mujoco.MjData,
    excluded_bodies: frozenset[int],
    resolution_m: float,
) -> WorldPeople:
    """Bind the people's bodies of a composed model and rasterise, over a person's height,
    the space they walk in (everything but the robot and the people on the map, unmapped
    geoms included). Raises SceneError for bodies missing from the model, ParameterError
    for a patrol that runs into a wall."""
    shapes = body_shapes(params)
    bodies = PeopleBodies.bind(model, shapes)
    occupancy: OccupancyGrid = rasterize_model(
        model,
        data,
        PERSON_HEIGHT_BAND,
        excluded_bodies | frozenset(bodies.body_ids),
        RasterParams(resolution_m),
    )
    for index, patrol in enumerate(params.patrols):
        check_patrol(occupancy, patrol, index)
    crowd = params.crowd
    space = people_space(occupancy, crowd.radius_m) if crowd is not None and crowd.count > 0 else None
    return WorldPeople(params, shapes, bodies, space)


class EpisodePeople:
    """The people of one episode: where they are, moved once per tick; the contacts they
    had with the robot; the samples of the social record."""

    def __init__(
        self,
        world: WorldPeople,
        model: mujoco.MjModel,
        robot: Robot,
        start_xy_m: tuple[float, float],
        seed: int | np.random.SeedSequence | None,
    ) -> None:
        self.world = world
        self.model = model
        self.robot = robot
        self.people = People(world.params, world.space, start_xy_m, robot.geometry.footprint_radius_m, seed)
        self.contacts: list[PersonContact] = []
        self.recorder = TrajectoryRecorder(robot.geometry.footprint_radius_m, self.people.radii_m)
        self._names = set(world.bodies.names)

    @property
    def state(self) -> PeopleState:
        """Every moving body now."""
        return self.people.state

    def place(self, data: mujoco.MjData) -> None:
        """Put the bodies where the people are now (after a reset) and update the
        kinematics, so that the first scan sees them."""
        state = self.people.state
        self.world.bodies.write(data, state.positions_m, state.headings_rad)
        mujoco.mj_kinematics(self.model, data)

    def step(self, data: mujoco.MjData, dt_s: float) -> PeopleState:
        """Move everyone ``dt_s`` on (reacting people around the robot as it is now) and
        pose their bodies for the tick's physics."""
        x_m, y_m = self.robot.position_xy(data)
        velocity = data.qvel[self.robot.dof_address : self.robot.dof_address + 2]
        state = self.people.step(dt_s, (x_m, y_m), velocity)
        self.world.bodies.write(data, state.positions_m, state.headings_rad)
        return state

    def continues(self, event: CollisionEvent) -> bool:
        """Whether ``event`` is a contact with a person that continues the contact the
        robot had with them moments before (:func:`~robot_nav.people.contacts.continues_contact`):
        not a new contact, neither judged nor kept."""
        return event.other_body in self._names and continues_contact(event.since_other_body_touched_s)

    def judge(self, event: CollisionEvent, data: mujoco.MjData) -> PersonContact | None:
        """The attributed contact of a collision event with a person (None for an event
        with anything else); kept in :attr:`contacts`."""
        if event.other_body not in self._names:
            return None
        index = self.world.bodies.index_of_name(event.other_body)
        assert index is not None
        state = self.people.state
        velocity = data.qvel[self.robot.dof_address : self.robot.dof_address + 2]
        contact = attribute_contact(
            event.time_s,
            index,
            event.other_body,
            (event.x_m, event.y_m),
            velocity,
            state.positions_m[index],
            state.velocities_mps[index],
        )
        self.contacts.append(contact)
        return contact

    def record(self, time_s: float, data: mujoco.MjData, yaw_rad: float) -> None:
        """Add the current state to the social record."""
        state = self.people.state
        velocity = data.qvel[self.robot.dof_address : self.robot.dof_address + 2]
        self.recorder.record(
            time_s, self.robot.position_xy(data), yaw_rad, velocity, state.positions_m, state.velocities_mps
        )

    def metrics(self, goal_xy_m: tuple[float, float]) -> SocialMetrics:
        """The social metrics of the episode so far."""
        return social_metrics(self.recorder.trajectory(), self.contacts, goal_xy_m)
