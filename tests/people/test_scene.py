"""People in a composed scene with the built-in robot, as the episode will use them:
added through ``compose_scene``'s ``edit_scene``, seen by the robot's lidar, and a drive
into a person logged by the collision monitor under the person's body name and
attributed to the robot."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np

from robot_nav.control.base import VelocityCommand
from robot_nav.geometry import Pose2D
from robot_nav.people import (
    CrowdParams,
    PeopleBodies,
    PeopleParams,
    add_people,
    attribute_contact,
    body_shapes,
)
from robot_nav.people.contacts import CONTACT_GAP_S, ContactCause, continues_contact
from robot_nav.robot.spec import RobotSpec
from robot_nav.sensors.lidar import Lidar, LidarParams, find_lidar_site
from robot_nav.sim.monitors import CollisionMonitor
from robot_nav.sim.scene import ROBOT_PREFIX, compose_scene
from tests.sweep.scenes import walled_room


def test_the_robot_sees_a_person_and_driving_into_it_is_a_robot_caused_contact(tmp_path: Path) -> None:
    scene_path = tmp_path / "room.xml"
    scene_path.write_text(walled_room("room", 3.0, 2.0))
    shapes = body_shapes(PeopleParams(CrowdParams(count=2)))
    scene = compose_scene(scene_path, RobotSpec(), lambda spec: add_people(spec, shapes))
    model = scene.model
    bodies = PeopleBodies.bind(model, shapes)
    data = scene.new_data(Pose2D(-1.0, 0.0, 0.0))
    bodies.write(data, np.array([[0.0, 0.0], [2.0, 1.5]]), np.array([math.pi / 2, 0.0]))
    mujoco.mj_forward(model, data)

    robot = scene.robot
    site = find_lidar_site(model, "lidar", ROBOT_PREFIX)
    scan = Lidar(model, site, robot.body_ids, LidarParams(noise_std_m=0.0)).scan(data)
    ahead = scan.ranges_m[np.argmin(np.abs(scan.angles_rad))]
    # the scanner sits 0.03 m ahead of the base at x = -1; the person's left leg (its
    # face towards the robot) is at x = 0 - 0.095 - 0.105
    assert abs(ahead - (1.0 - 0.03 - 0.2)) < 1e-6

    monitor = CollisionMonitor(scene)
    events = []
    for _ in range(3000):
        robot.apply(data, VelocityCommand(0.3, 0.0))
        mujoco.mj_step(model, data)
        events = monitor.check(data)
        if events:
            break
    assert events and events[0].other_body == "person_0"
    index = bodies.index_of_name(events[0].other_body)
    assert index == 0
    velocity = data.qvel[robot.dof_address : robot.dof_address + 2]
    contact = attribute_contact(
        events[0].time_s,
        index,
        events[0].other_body,
        robot.position_xy(data),
        velocity,
        (0.0, 0.0),
        (0.0, 0.0),
    )
    assert contact.cause is ContactCause.ROBOT
    assert contact.robot_speed_towards_mps > 0.2


def _drive_into_a_person(tmp_path: Path, heading_rad: float):
    """The robot at (-1, 0) drives +x at 0.3 m/s into person_0 standing at (0, 0) facing
    ``heading_rad``, until the monitor logs the first contact; returns what it needs."""
    scene_path = tmp_path / "room.xml"
    scene_path.write_text(walled_room("room", 3.0, 2.0))
    shapes = body_shapes(PeopleParams(CrowdParams(count=2)))
    scene = compose_scene(scene_path, RobotSpec(), lambda spec: add_people(spec, shapes))
    bodies = PeopleBodies.bind(scene.model, shapes)
    data = scene.new_data(Pose2D(-1.0, 0.0, 0.0))
    where = np.array([[0.0, 0.0], [2.0, 1.5]])
    headings = np.array([heading_rad, 0.0])
    bodies.write(data, where, headings)
    mujoco.mj_forward(scene.model, data)
    monitor = CollisionMonitor(scene)
    for _ in range(3000):
        scene.robot.apply(data, VelocityCommand(0.3, 0.0))
        mujoco.mj_step(scene.model, data)
        events = monitor.check(data)
        if events:
            return scene, bodies, data, monitor, where, headings, events
    raise AssertionError("the robot never touched the person")


def test_both_legs_touched_at_one_step_are_one_contact(tmp_path: Path) -> None:
    # facing +x, the person's two legs side by side across the robot's path: both touch at once
    *_, events = _drive_into_a_person(tmp_path, 0.0)
    assert [event.other_geom for event in events] == ["person_0/left_leg", "person_0/right_leg"]
    assert events[0].since_other_body_touched_s is None
    assert events[1].since_other_body_touched_s == 0.0
    assert [continues_contact(event.since_other_body_touched_s) for event in events] == [False, True]


def test_touching_again_within_the_gap_continues_the_contact(tmp_path: Path) -> None:
    """The person is lifted away from the standing robot for a number of steps, then put
    back where it touched: back within CONTACT_GAP_S it is the same contact, later a new one."""
    scene, bodies, data, monitor, where, headings, _ = _drive_into_a_person(tmp_path, math.pi / 2)
    timestep_s = float(scene.model.opt.timestep)
    away = where + np.array([[0.0, 1.0], [0.0, 0.0]])
    for steps_away, continues in ((10, True), (round(2 * CONTACT_GAP_S / timestep_s), False)):
        events = []
        for k in range(steps_away + 50):
            scene.robot.apply(data, VelocityCommand(0.0, 0.0))
            bodies.write(data, away if k < steps_away else where, headings)
            mujoco.mj_step(scene.model, data)
            events += monitor.check(data)
        assert events and all(event.other_body == "person_0" for event in events)
        since = events[0].since_other_body_touched_s
        assert since is not None and since > steps_away * timestep_s * 0.5
        assert continues_contact(since) is continues
