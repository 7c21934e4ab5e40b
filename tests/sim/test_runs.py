"""Headless runs: every bundled scenario meets its expectation (the CI gate, slow: minutes),
collisions are logged once per contact, and bad inputs are typed errors. That a run repeats
exactly is tests/sim/test_wall_clock.py's (one determinism test per layer)."""

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from robot_nav.errors import ScenarioError, SceneError
from robot_nav.robot.spec import RobotSpec
from robot_nav.scenario import find_scenarios, load_scenario, scenario_from_dict
from robot_nav.sim.episode import run_episode
from robot_nav.sim.result import without_wall_clock
from robot_nav.sim.runner import prepare_run, run_scenario
from robot_nav.sim.scene import compose_scene
from tests.helpers import REPO_ROOT

SCENARIOS = find_scenarios([REPO_ROOT / "scenarios"])


@pytest.mark.slow  # 19 whole episodes in the bundled buildings
@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_bundled_scenario_meets_its_expectation(path: Path, tmp_path: Path, bundled_run) -> None:
    result = bundled_run(path.stem)
    assert result.passed, (
        f"{result.scenario}: expected {result.expected}, got {result.outcome} ({result.error})"
    )
    if result.outcome == "reached":
        assert result.arrival_time_s is not None and not result.collisions
        final = result.final_pose
        goal = result.goal_xy_m
        assert (
            np.hypot(final.x_m - goal[0], final.y_m - goal[1])
            <= load_scenario(path).episode.goal_tolerance_m + 1e-9
        )
        assert result.plan is not None and result.plan.smoothed_length_m <= result.plan.length_m + 1e-9
    if result.outcome == "collision":
        assert result.collisions and result.arrival_time_s is None
    json_path, csv_path = result.write(tmp_path)
    saved = json.loads(json_path.read_text())
    for key in (
        "scenario",
        "outcome",
        "expected",
        "passed",
        "arrival_time_s",
        "sim_time_s",
        "wall_time_s",
        "collisions",
        "plan",
        "distance_travelled_m",
        "min_clearance_m",
        "final_pose",
        "error",
    ):
        assert key in saved
    assert csv_path.read_text().splitlines()[0] == "time_s,x_m,y_m,yaw_rad,v_mps,omega_radps"


@pytest.mark.slow  # two episodes in the apartment
def test_hidden_obstacle_collision_is_logged_once_per_contact(bundled_run) -> None:
    scenario = load_scenario(REPO_ROOT / "scenarios" / "apartment_hidden_box_static.yaml")
    stopped = bundled_run("apartment_hidden_box_static")
    assert [c.other_geom for c in stopped.collisions] == ["hidden_moving_box"]
    event = stopped.collisions[0]
    assert event.time_s == pytest.approx(stopped.sim_time_s)
    assert event.robot_geom.startswith("robot/") and event.penetration_m >= 0.0
    continuing = run_scenario(
        replace(scenario, episode=replace(scenario.episode, stop_on_collision=False, time_limit_s=12.0))
    )
    assert continuing.outcome == "collision"
    assert continuing.sim_time_s > stopped.sim_time_s
    pairs = [(c.robot_geom, c.other_geom) for c in continuing.collisions]
    times = [c.time_s for c in continuing.collisions]
    assert times == sorted(times)
    # a pair pressed against the box for seconds is not re-logged at every step
    assert len(pairs) < 20


def test_start_in_obstacle_is_a_scenario_error(tmp_path: Path) -> None:
    doc = {
        "scene": str(REPO_ROOT / "assets" / "scenes" / "apartment.xml"),
        "start": [2.6, 0.6, 0.0],
        "goal": [3.0, 7.0],
    }
    with pytest.raises(ScenarioError, match="'start'.*obstacle"):
        run_scenario(scenario_from_dict(doc, tmp_path / "x.yaml"))
    doc["start"], doc["goal"] = [1.5, 2.0, 0.0], [40.0, 7.0]
    with pytest.raises(ScenarioError, match="'goal'.*outside"):
        run_scenario(scenario_from_dict(doc, tmp_path / "x.yaml"))


def test_bad_mjcf_is_a_scene_error(tmp_path: Path) -> None:
    scene = tmp_path / "broken.xml"
    scene.write_text("<mujoco><worldbody><geom type='box'/></worldbody>")
    with pytest.raises(SceneError, match="broken.xml"):
        compose_scene(scene, RobotSpec())


def test_a_controller_faster_than_the_wheels_is_one_line_naming_its_key(tmp_path: Path) -> None:
    doc = yaml.safe_load((REPO_ROOT / "scenarios" / "apartment_kitchen_to_bedroom.yaml").read_text())
    doc["scene"] = str(REPO_ROOT / "assets" / "scenes" / "apartment.xml")
    doc["controller"] = {"desired_linear_vel": 1.2}  # the diffbot's wheels top out at 30 rad/s: 1.05 m/s
    with pytest.raises(ScenarioError, match=r"x\.yaml: key 'controller.desired_linear_vel': 1.2 m/s is more"):
        run_scenario(scenario_from_dict(doc, tmp_path / "x.yaml"))


def test_a_scene_with_nothing_to_map_names_its_file(tmp_path: Path) -> None:
    from robot_nav.settings import WorldSettings
    from robot_nav.sim.world import build_world

    scene = tmp_path / "bare.xml"  # an infinite floor and nothing else
    scene.write_text("<mujoco><worldbody><geom type='plane' size='0 0 0.1'/></worldbody></mujoco>")
    with pytest.raises(SceneError, match=r"bare\.xml: the scene has no geoms to map"):
        build_world(WorldSettings(scene))


@pytest.mark.slow  # four episodes in the apartment and the office
@pytest.mark.parametrize("name", ["apartment_hidden_box", "office_north_to_open_plan"])
def test_fast_stepping_away_from_obstacles_changes_nothing(name: str, bundled_run) -> None:
    slow = prepare_run(load_scenario(REPO_ROOT / "scenarios" / f"{name}.yaml"))
    assert slow.guard.enabled  # run_scenario's run (bundled_run) stepped fast where it could
    slow.guard.enabled = False
    fast = bundled_run(name).to_dict()
    assert without_wall_clock(fast) == without_wall_clock(run_episode(slow).to_dict())


def test_proximity_guard_sees_thin_and_hidden_geoms(tmp_path: Path) -> None:
    scene = tmp_path / "thin.xml"
    scene.write_text(
        "<mujoco><worldbody><geom type='plane' size='5 5 0.1'/>"
        "<geom name='foil' type='box' size='0.0005 1 0.5' pos='2 0 0.5' group='3'/>"
        "<geom name='post' type='box' size='0.1 0.1 0.5' pos='-3 -3 0.5'/></worldbody></mujoco>"
    )
    composed = compose_scene(scene, RobotSpec())
    data = composed.new_data()
    geometry = composed.robot.geometry
    from robot_nav.grid.rasterize import RasterParams, rasterize_model
    from robot_nav.sim.guard import ProximityGuard

    grid = rasterize_model(
        composed.model, data, geometry.height_band, composed.robot.body_ids, RasterParams()
    )
    guard = ProximityGuard(composed, data, grid.spec, 0.05)
    assert guard.clear(data, 0.0, 0.0)
    # 0.2 m from a 1 mm foil the footprint (0.19 m) is within a tick of touching it
    assert not guard.clear(data, 2.0 - 0.2, 0.0)
    assert not guard.clear(data, 40.0, 0.0)  # off the map is never clear


UNSTABLE = """
<mujoco>
  <option timestep="0.002" integrator="Euler"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom name="wall" type="box" size="0.1 2 0.5" pos="3 0 0.5"/>
    <body name="spring" pos="-3 -3 0.5">
      <joint type="slide" axis="1 0 0" stiffness="1e12" springref="0.5"/>
      <geom type="sphere" size="0.05" mass="0.001"/>
    </body>
  </worldbody>
</mujoco>
"""


def test_numerical_instability_ends_in_error_with_mujocos_message(tmp_path: Path, capfd) -> None:
    (tmp_path / "unstable.xml").write_text(UNSTABLE)
    doc = {"scene": "unstable.xml", "start": [0.0, 0.0, 0.0], "goal": [1.5, 1.0]}
    result = run_scenario(scenario_from_dict(doc, tmp_path / "x.yaml"))
    assert result.outcome == "error" and not result.passed
    assert "BADQACC" in result.error and "unstable" in result.error
    assert "WARNING" not in capfd.readouterr().out  # MuJoCo's own printing is captured


def test_plane_floor_and_start_lie_on_the_grid(tmp_path: Path) -> None:
    (tmp_path / "room.xml").write_text(
        UNSTABLE.replace('<body name="spring"', '<body name="x"').replace(
            'stiffness="1e12" springref="0.5"', 'stiffness="0"'
        )
    )
    doc = {"scene": "room.xml", "start": [-4.0, 4.0, 0.0], "goal": [1.5, 1.0], "limits": {"time": 40}}
    result = run_scenario(scenario_from_dict(doc, tmp_path / "x.yaml"))
    assert result.outcome == "reached"


def test_a_start_too_near_an_obstacle_names_grid_margin(tmp_path: Path) -> None:
    path = tmp_path / "near.yaml"
    scene = REPO_ROOT / "assets" / "scenes" / "apartment.xml"
    path.write_text(f"scene: {scene}\nstart: [8.6, 3.6, 0.0]\ngoal: [10.6, 6.2]\n")
    with pytest.raises(
        ScenarioError,
        match=r"key 'start': start \(8\.60, 3\.60\) falls in cell \(row \d+, col \d+\), "
        r"occupied after inflation.*plus grid\.margin 0\.1 m",
    ):
        run_scenario(load_scenario(path))
