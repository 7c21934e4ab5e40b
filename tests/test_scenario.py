"""Scenario validation: every bad input is one ScenarioError naming the file and key."""

from pathlib import Path

import pytest

from robot_nav.errors import ScenarioError
from robot_nav.robot.spec import RobotSpec
from robot_nav.scenario import find_scenarios, load_scenario
from tests.helpers import REPO_ROOT

SCENE = REPO_ROOT / "assets" / "scenes" / "apartment.xml"


def write(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "case.yaml"
    path.write_text(f"scene: {SCENE}\n" + body)
    return path


def test_defaults_and_relative_paths(tmp_path: Path) -> None:
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "s.xml").write_text(SCENE.read_text())
    path = tmp_path / "mine.yaml"
    path.write_text("scene: scenes/s.xml\nstart: [1, 2, 0.5]\ngoal: [3, 4]\n")
    scenario = load_scenario(path)
    world, episode = scenario.world, scenario.episode
    assert scenario.name == "mine" and world.scene == (tmp_path / "scenes" / "s.xml").resolve()
    assert world.robot == RobotSpec() and scenario.expect == "reached" and episode.stop_on_collision
    assert episode.planner.method == "improved_astar" and episode.smooth
    assert world.grid.resolution_m == 0.05 and episode.time_limit_s == 120.0
    assert scenario.start.yaw_rad == 0.5 and scenario.goal_xy_m == (3.0, 4.0)


@pytest.mark.parametrize(
    ("body", "key"),
    [
        ("start: [1, 2, 0]\ngoal: [3, 4]\ncolour: red\n", "colour"),
        ("goal: [3, 4]\n", "start"),
        ("start: [1, 2]\ngoal: [3, 4]\n", "start"),
        ("start: [1, 2, 0]\ngoal: [3, 'x']\n", "goal"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {method: rrt}\n", "planner.method"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {heuristic: taxicab}\n", "planner.heuristic"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {smooth: 1}\n", "planner.smooth"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\ncontroller: {max_speed: -1}\n", "controller.max_speed"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\ncontroller: {speed: 1}\n", "controller.speed"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\ngrid: {resolution: 0}\n", "grid.resolution"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nlimits: {time: forever}\n", "limits.time"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nexpect: success\n", "expect"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nstop_on_collision: yes please\n", "stop_on_collision"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nrobot: nowhere.xml\n", "robot"),
        (
            "start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {method: astar, increment_limit: 0.3}\n",
            "planner.increment_limit",
        ),
        (
            "start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {method: dijkstra, heuristic: octile}\n",
            "planner.heuristic",
        ),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {cost_weight: -1}\n", "planner.cost_weight"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {shortcut_max_cost: 300}\n", "planner.shortcut_max_cost"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\ncontroller: {type: dwa}\n", "controller.type"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {heuristic: [octile]}\n", "planner.heuristic"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nplanner: {method: [astar]}\n", "planner.method"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\ncontroller: {max_speed: 1.0}\n", "controller.max_speed"),
        (
            "start: [1, 2, 0]\ngoal: [3, 4]\ncontroller: {use_collision_detection: 1}\n",
            "controller.use_collision_detection",
        ),
        (
            "start: [1, 2, 0]\ngoal: [3, 4]\ncontroller: {desired_linear_vel: 0}\n",
            "controller.desired_linear_vel",
        ),
        ("start: [1, 2, 0]\ngoal: [3, 4]\ncostmap: {inflation_radius: -1}\n", "costmap.inflation_radius"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\ncostmap: {radius: 1}\n", "costmap.radius"),
        ("start: [1, 2, 0]\ngoal: [3, 4]\nsmoother: {max_turn_radius: 0.1}\n", "smoother.max_turn_radius"),
    ],
)
def test_bad_scenarios_name_file_and_key(tmp_path: Path, body: str, key: str) -> None:
    with pytest.raises(ScenarioError) as info:
        load_scenario(write(tmp_path, body))
    message = str(info.value)
    assert "case.yaml" in message and f"'{key}'" in message and "\n" not in message


def test_controllers_planner_costmap_and_smoother_keys(tmp_path: Path) -> None:
    from robot_nav.control import PurePursuitParams, RegulatedPurePursuitParams

    reference = load_scenario(write(tmp_path, "start: [1, 2, 0]\ngoal: [3, 4]\n"))
    assert reference.episode.controller.type == "regulated_pure_pursuit"
    assert reference.episode.controller.params == RegulatedPurePursuitParams()
    assert reference.episode.planner.params.cost_weight > 0 and reference.episode.smoother is not None
    body = (
        "start: [1, 2, 0]\ngoal: [3, 4]\n"
        "planner: {method: astar, cost_weight: 0, shortcut_max_cost: null}\n"
        "controller: {type: pure_pursuit, max_speed: 0.7, lookahead: 0.4}\n"
        "costmap: {inflation_radius: 0.8, cost_scaling_factor: 3.0}\nsmoother: {enabled: false}\n"
    )
    first_slice = load_scenario(write(tmp_path, body))
    assert first_slice.episode.controller.params == PurePursuitParams(max_speed_mps=0.7, lookahead_m=0.4)
    assert (
        first_slice.episode.planner.params.cost_weight == 0.0
        and first_slice.episode.shortcut_max_cost is None
    )
    assert first_slice.episode.smoother is None
    assert first_slice.world.costmap.params(0.17).inflation_radius_m == 0.8
    flags = load_scenario(
        write(
            tmp_path,
            "start: [1, 2, 0]\ngoal: [3, 4]\ncontroller: {use_velocity_scaled_lookahead_dist: true}\n",
        )
    )
    assert flags.episode.controller.params.use_velocity_scaled_lookahead_dist is True


def test_missing_scene_file_and_bad_yaml(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text("scene: missing.xml\nstart: [0, 0, 0]\ngoal: [1, 1]\n")
    with pytest.raises(ScenarioError, match="'scene'.*not found"):
        load_scenario(path)
    path.write_text("scene: apartment.xml\nstart: [0, 0, 0\ngoal: [1, 1]\n")
    with pytest.raises(ScenarioError, match=r"s.yaml: line 3, column 5: not valid YAML: expected ','"):
        load_scenario(path)
    with pytest.raises(ScenarioError, match="no such"):
        find_scenarios([tmp_path / "nope"])


def test_bundled_scenarios_are_valid_and_cover_three_scenes() -> None:
    files = find_scenarios([REPO_ROOT / "scenarios"])
    scenarios = [load_scenario(f) for f in files]
    assert len(scenarios) >= 6
    assert {s.world.scene.stem.split("_")[0] for s in scenarios} >= {"apartment", "office", "warehouse"}
    assert any(s.expect == "collision" for s in scenarios)


def test_unmapped_clutter_key(tmp_path: Path) -> None:
    task = "start: [1, 2, 0]\ngoal: [3, 4]\n"
    world = load_scenario(write(tmp_path, task + "unmapped: {count: 5, size: [0.3, 0.6], seed: 3}\n")).world
    assert world.unmapped is not None
    assert (world.unmapped.count, world.unmapped.size_m, world.unmapped.seed) == (5, (0.3, 0.6), 3)
    defaults = load_scenario(write(tmp_path, task + "unmapped: {count: 2}\n")).world.unmapped
    assert defaults is not None and defaults.size_m == (0.3, 0.6) and defaults.seed == 0
    assert load_scenario(write(tmp_path, task)).world.unmapped is None


@pytest.mark.parametrize(
    ("unmapped", "key"),
    [
        ("{size: [0.3, 0.6], seed: 3}", "unmapped.count"),
        ("{count: -1}", "unmapped.count"),
        ("{count: 2.5}", "unmapped.count"),
        ("{count: 2, size: [0.6, 0.3]}", "unmapped.size"),
        ("{count: 2, size: [0, 0.3]}", "unmapped.size"),
        ("{count: 2, size: [0.3]}", "unmapped.size"),
        ("{count: 2, size: big}", "unmapped.size"),
        ("{count: 2, seed: -1}", "unmapped.seed"),
        ("{count: 2, seed: 1.5}", "unmapped.seed"),
        ("{count: 2, colour: red}", "unmapped.colour"),
        ("5", "unmapped"),
    ],
)
def test_bad_unmapped_clutter_names_file_and_key(tmp_path: Path, unmapped: str, key: str) -> None:
    with pytest.raises(ScenarioError) as info:
        load_scenario(write(tmp_path, f"start: [1, 2, 0]\ngoal: [3, 4]\nunmapped: {unmapped}\n"))
    message = str(info.value)
    assert "case.yaml" in message and f"'{key}'" in message and "\n" not in message
