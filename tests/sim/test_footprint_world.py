"""The run set-up gives every robot its footprint: a round one plans as a disc of its
radius, one that is not round on the inscribed inflation, with the costmap's INSCRIBED
and "possibly in collision" bands from its two radii; and the first plans of the bundled
sweeps of robots that are not round are paths the controller's footprint test accepts."""

from __future__ import annotations

import dataclasses
import itertools
import math
from pathlib import Path

import numpy as np
import pytest

from robot_nav.control.footprint_check import footprint_collides
from robot_nav.costmap.inflation import INSCRIBED, LETHAL, Costmap
from robot_nav.errors import ScenarioError
from robot_nav.geometry import Pose2D
from robot_nav.grid import CellClass
from robot_nav.robot.footprint import Footprint
from robot_nav.scenario import load_scenario
from robot_nav.settings import GridSettings
from robot_nav.sim.agent import ReferenceAgent
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.world import build_world
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worlds import prepare_worlds
from tests.helpers import REPO_ROOT
from tests.robot.test_footprint import two_wheeler
from tests.sweep.scenes import walled_room

ROOM = walled_room("room", 1.5, 1.0, '<geom name="crate" type="box" size="0.2 0.2 0.3" pos="0 0 0.3"/>')
BOX_BASE = "<geom type='box' size='0.25 0.15 0.05' pos='0 0 0.08' mass='2'/>"
DISC_BASE = "<geom type='cylinder' size='0.2 0.05' pos='0 0 0.08' mass='2'/>"
ROBOT_KEYS = (
    "{file: robot.xml, base: body, left_wheel: j_l, right_wheel: j_r, "
    "left_actuator: m_l, right_actuator: m_r}"
)


def _scenario(folder: Path, base_geom: str, start: str = "[-1.0, -0.6, 0.0]"):  # type: ignore[no-untyped-def]
    (folder / "room.xml").write_text(ROOM)
    (folder / "robot.xml").write_text(two_wheeler(base_geom))
    path = folder / "task.yaml"
    path.write_text(
        f"scene: room.xml\nrobot: {ROBOT_KEYS}\nlimits: {{time: 20}}\n"
        f"sensors: {{lidar: {{enabled: false}}}}\nstart: {start}\ngoal: [1.0, 0.6]\n"
    )
    return load_scenario(path)


def test_a_box_robot_plans_on_its_inscribed_inflation(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, BOX_BASE)
    world = build_world(scenario.world)
    footprint = world.robot.geometry.footprint
    assert not footprint.is_circle and footprint.inscribed_radius_m == pytest.approx(0.15)
    margin_m, cell_m = scenario.world.grid.margin_m, world.grid.spec.resolution_m
    assert world.grid.radius_m == pytest.approx(0.15 + margin_m)  # not the 0.29 m circumscribed radius
    params = world.costmap.params
    assert params.inscribed_radius_m == pytest.approx(0.15 + cell_m)
    assert params.circumscribed_radius_m == pytest.approx(math.hypot(0.25, 0.15) + cell_m)
    distance, cost = world.grid.clearance_m, world.costmap.cost
    inside = (distance > 0) & (distance <= params.inscribed_radius_m - 1e-9)
    band = (distance > params.inscribed_radius_m + 1e-9) & (distance <= params.circumscribed_radius_m - 1e-9)
    assert inside.any() and band.any()
    assert (cost[inside] == INSCRIBED).all()
    assert (cost[band] >= params.possibly_circumscribed_cost).all() and (cost[band] < INSCRIBED).all()
    agent = ReferenceAgent(plan_episode(world, scenario), None, scanning=True)
    assert agent.controller.footprint == footprint  # type: ignore[attr-defined]
    assert agent.navigator.planner.footprint == footprint


def test_a_round_robot_plans_as_a_disc_of_its_radius(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, DISC_BASE)
    world = build_world(scenario.world)
    geometry = world.robot.geometry
    assert geometry.footprint.is_circle
    assert world.grid.radius_m == geometry.footprint_radius_m + scenario.world.grid.margin_m
    assert world.costmap.params.circumscribed_radius_m is None
    agent = ReferenceAgent(plan_episode(world, scenario), None, scanning=True)
    assert agent.controller.footprint is None  # type: ignore[attr-defined]
    assert agent.navigator.planner.footprint is None


def test_a_start_where_the_box_overlaps_a_wall_is_refused(tmp_path: Path) -> None:
    # 0.16 m from the west wall's face (x -1.5): free for the 0.15 m inscribed radius plus
    # no margin, but the 0.25 m half-length facing the wall reaches into it
    facing_wall = _scenario(tmp_path, BOX_BASE, "[-1.3, 0.0, 3.14159]")
    scenario = dataclasses.replace(
        facing_wall, world=dataclasses.replace(facing_wall.world, grid=GridSettings(margin_m=0.0))
    )
    world = build_world(scenario.world)
    with pytest.raises(ScenarioError, match="footprint facing 3.14159 rad there overlaps an obstacle"):
        plan_episode(world, scenario)
    along = dataclasses.replace(scenario, start=Pose2D(-1.3, 0.0, math.pi / 2))
    assert plan_episode(world, along).route is not None


def controller_accepts(costmap: Costmap, points_m: np.ndarray, footprint: Footprint) -> bool:
    """Whether the controller's footprint test passes at every pose of the path at its
    heading, every 2 cm and, at each vertex, every 2 degrees of the turn to the next."""
    heading = None
    for a, b in itertools.pairwise(np.asarray(points_m)):
        length = float(np.hypot(*(b - a)))
        if length < 1e-9:
            continue
        target = math.atan2(b[1] - a[1], b[0] - a[0])
        poses = []
        if heading is not None:
            turn = math.remainder(target - heading, 2 * math.pi)
            steps = max(2, int(abs(math.degrees(turn)) / 2) + 1)
            poses += [(a[0], a[1], heading + t * turn) for t in np.linspace(0.0, 1.0, steps)]
        poses += [(*(a + t * (b - a)), target) for t in np.linspace(0.0, 1.0, max(2, int(length / 0.02) + 1))]
        if any(footprint_collides(costmap, Pose2D(*pose), footprint) for pose in poses):
            return False
        heading = target
    return True


NOT_ROUND = [
    "warehouse_carrier_random",
    "warehouse_jackal_random",
    "office_jackal_random",
    "apartment_jackal_random",
]


@pytest.mark.slow  # a building's world built and three tasks planned, per sweep
@pytest.mark.parametrize("name", NOT_ROUND)
def test_the_first_plans_of_the_bundled_sweeps_are_paths_the_controller_accepts(
    name: str, tmp_path: Path
) -> None:
    sweep = load_sweep(REPO_ROOT / "scenarios" / "sweeps" / f"{name}.yaml").with_tasks(count=3)
    (prepared,), world = prepare_worlds(sweep, tmp_path)
    assert world is not None
    footprint = world.robot.geometry.footprint
    assert not footprint.is_circle
    for task in prepared.tasks:
        plan = plan_episode(world, sweep.scenario(task, prepared.settings))
        assert plan.route is not None, f"{name} task {task.index}: {plan.unreachable}"
        assert controller_accepts(world.costmap, plan.path_m, footprint), f"{name} task {task.index}"
        assert (world.costmap.cost[world.grid.classes == CellClass.OCCUPIED] == LETHAL).all()
