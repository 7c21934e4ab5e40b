"""A scenario that gives ``robot.footprint``: the world's costmap and the reference
agent's controller take the footprint, and the robot gets round a pillar to its goal."""

from __future__ import annotations

from pathlib import Path

from robot_nav.outcomes import Outcome
from robot_nav.robot.footprint import Footprint
from robot_nav.scenario import load_scenario
from robot_nav.sim.agent import ReferenceAgent
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.runner import run_scenario
from robot_nav.sim.world import build_world
from tests.sweep.scenes import walled_room

ROOM = walled_room("room", 2.0, 1.5, '<geom name="pillar" type="box" size="0.3 0.3 0.3" pos="0 0 0.3"/>')
BOX = [[0.22, 0.18], [-0.22, 0.18], [-0.22, -0.18], [0.22, -0.18]]


def test_given_footprint_reaches_the_goal_checking_its_outline(tmp_path: Path) -> None:
    (tmp_path / "room.xml").write_text(ROOM)
    path = tmp_path / "task.yaml"
    path.write_text(
        f"scene: room.xml\nlimits: {{time: 30}}\nrobot: {{footprint: {BOX}}}\n"
        "start: [-1.4, -0.9, 0.0]\ngoal: [1.4, 0.9]\n"
    )
    scenario = load_scenario(path)
    world = build_world(scenario.world)
    footprint = Footprint.polygon(BOX)
    assert world.robot.geometry.footprint == footprint
    cell_m = world.grid.spec.resolution_m
    assert world.costmap.params.circumscribed_radius_m == footprint.circumscribed_radius_m + cell_m
    agent = ReferenceAgent(plan_episode(world, scenario), None, scanning=True)
    assert agent.controller.footprint == footprint  # type: ignore[attr-defined]
    result = run_scenario(scenario)
    assert result.outcome == Outcome.REACHED and not result.collisions
