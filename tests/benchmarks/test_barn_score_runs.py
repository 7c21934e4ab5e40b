"""BARN's rules and score end to end: a sweep over hand-made BARN worlds runs BARN's start,
goal, 1 m tolerance and 100 s limit, a collision fails the run, and every row carries the
BARN score (the optimal time over the ``barn_score`` section's reference speed, 2 m/s by
default); a scenario that names ``barn_score`` gets its score in its run result."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from robot_nav.benchmarks.barn import LATTICE_SHAPE, BarnRules, BarnWorld, lattice_path_m, save_worlds
from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.metrics.barn_score import BarnScoreParams
from robot_nav.scenario import scenario_from_dict
from robot_nav.sim.barn_score import yardstick_plan
from robot_nav.sim.batch import run_batch
from robot_nav.sim.runner import prepare_run
from robot_nav.sweep.backends import make_backend
from robot_nav.sweep.barn import barn_report, sweep_rules
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import sweep_from_dict

ROOM = """<mujoco><worldbody><geom name="floor" type="plane" size="4 4 0.1"/>
<geom name="wall" type="box" size="0.1 4 0.5" pos="3.5 0 0.5"/></worldbody></mujoco>"""


def u_of_walls() -> np.ndarray:
    """BARN's lattice with its U of walls only: columns 0 and 29 and row 0."""
    occupied = np.zeros(LATTICE_SHAPE, dtype=bool)
    occupied[:, 0] = occupied[:, -1] = occupied[0, :] = True
    return occupied


def test_the_barn_score_section_reads_into_its_params(tmp_path: Path) -> None:
    (tmp_path / "room.xml").write_text(ROOM)
    doc = {"scene": "room.xml", "start": [0.0, 0.0, 0.0], "goal": [2.0, 0.0]}
    assert scenario_from_dict(doc, tmp_path / "x.yaml").episode.barn_score is None
    named = scenario_from_dict({**doc, "barn_score": {}}, tmp_path / "x.yaml").episode.barn_score
    assert named == BarnScoreParams() == BarnScoreParams(2.0, 8.0, 2.0)
    section = {"reference_speed": 0.5, "min_factor": 4}
    params = scenario_from_dict({**doc, "barn_score": section}, tmp_path / "x.yaml").episode.barn_score
    assert (params.reference_speed_mps, params.min_factor, params.max_factor) == (0.5, 4.0, 8.0)
    with pytest.raises(ScenarioError, match=r"key 'barn_score.reference_speed': .*> 0"):
        scenario_from_dict({**doc, "barn_score": {"reference_speed": 0}}, tmp_path / "x.yaml")
    with pytest.raises(ScenarioError, match=r"key 'barn_score.top_speed': unknown key"):
        scenario_from_dict({**doc, "barn_score": {"top_speed": 2}}, tmp_path / "x.yaml")
    with pytest.raises(ScenarioError, match=r"key 'barn_score.min_factor': needs 0 < min_factor <= max"):
        scenario_from_dict({**doc, "barn_score": {"min_factor": 9}}, tmp_path / "x.yaml")
    with pytest.raises(ParameterError, match="min_factor <= max_factor"):
        BarnScoreParams(min_factor=9.0)
    # the score of a run: 2 m/s by default, whatever the robot's speed
    assert BarnScoreParams().score(True, 10.0, 12.0) == pytest.approx(5.0 / 12.0)
    assert BarnScoreParams().score(True, 10.0, 5.0) == pytest.approx(0.5)  # clipped at 2 x 5 s
    assert BarnScoreParams(reference_speed_mps=0.5).score(True, 10.0, 60.0) == pytest.approx(20.0 / 60.0)
    assert BarnScoreParams().score(False, 10.0, 12.0) == 0.0


@pytest.mark.slow
def test_a_run_carries_its_barn_score_where_its_scenario_names_it(tmp_path: Path) -> None:
    (tmp_path / "room.xml").write_text(ROOM)
    doc = {"scene": "room.xml", "start": [-2.0, 0.0, 0.0], "goal": [1.0, 0.5], "limits": {"time": 40}}
    (tmp_path / "plain.yaml").write_text(json.dumps({**doc, "name": "plain"}))
    named = {**doc, "name": "named", "barn_score": {"reference_speed": 0.25}}
    (tmp_path / "named.yaml").write_text(json.dumps(named))
    entries = run_batch([tmp_path / "named.yaml", tmp_path / "plain.yaml"], tmp_path / "out")
    named_result, plain_result = (entry.result for entry in entries)
    assert named_result.outcome == plain_result.outcome == "reached"
    assert plain_result.barn_score is None and "barn_score" not in plain_result.to_dict()
    prepared = prepare_run(scenario_from_dict(named, tmp_path / "x.yaml"))
    path_m = yardstick_plan(prepared.world, prepared.scenario.start, prepared.scenario.goal_xy_m).length_m
    expected = BarnScoreParams(reference_speed_mps=0.25).score(True, path_m, named_result.arrival_time_s)
    assert named_result.barn_score == pytest.approx(expected)
    assert expected != pytest.approx(BarnScoreParams().score(True, path_m, named_result.arrival_time_s))
    written = json.loads((tmp_path / "out" / "named.json").read_text())
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert written["barn_score"] == pytest.approx(expected)
    assert summary["barn_score_mean"] == pytest.approx(expected)  # over the one that names it
    assert [row.get("barn_score") for row in summary["results"]] == [pytest.approx(expected), None]


@pytest.mark.slow
def test_barns_rules_and_score_on_hand_made_worlds(tmp_path: Path) -> None:
    open_world = BarnWorld(900, u_of_walls())
    walled = u_of_walls()
    walled[40, 1:-2] = True  # a wall across the field but at its side, unseen (no lidar, off the map)
    file = save_worlds(tmp_path / "hand_made.npz", [open_world, BarnWorld(901, walled)])
    doc = {
        "name": "barn_hand_made",
        "worlds": {"barn": {"file": str(file), "mapped": False}},
        "tasks": {"count": 1},
        "robot": "builtin:robots/jackal.xml",
        "sensors": {"lidar": {"enabled": False}},
        "controller": {"desired_linear_vel": 2.0, "goal_tolerance": 1.0},
        "limits": {"time": 100},
        "stop_on_collision": True,
        "barn_score": {"reference_speed": 8.0},  # above the robot's 2 m/s: the clip hides nothing
    }
    sweep = sweep_from_dict(doc, tmp_path / "barn.yaml")
    with make_backend("local", 1) as backend:
        run = run_sweep(sweep, tmp_path / "out", backend)
    reached, collided = run.rows
    rules = BarnRules()
    assert tuple(reached["start"]) == (rules.start.x_m, rules.start.y_m, rules.start.yaw_rad)
    assert tuple(reached["goal"]) == rules.goal_xy_m == (-2.25, 13.0)
    assert reached["outcome"] == "reached" and reached["arrival_time_s"] < rules.time_limit_s
    x_m, y_m = reached["final_pose"][:2]
    assert 0.8 < math.hypot(x_m - rules.goal_xy_m[0], y_m - rules.goal_xy_m[1]) <= rules.goal_tolerance_m
    assert collided["outcome"] == "collision" and collided["barn_score"] == 0.0  # a collision fails
    # the row's score: the optimal time over the section's 8 m/s (a world without BARN's
    # path: the lattice's shortest path); at BARN's 2 m/s the run scores the most, 0.5
    path_m = lattice_path_m(open_world, rules)
    eight_mps = BarnRules(reference_speed_mps=8.0)
    arrival_s = reached["arrival_time_s"]
    assert reached["barn_score"] == pytest.approx(path_m / 8.0 / arrival_s)
    assert reached["barn_score"] == pytest.approx(eight_mps.score(True, path_m, arrival_s))
    assert reached["barn_score"] < 0.5
    assert rules.score(True, path_m, arrival_s) == pytest.approx(0.5)
    report = barn_report(sweep, run.rows)
    assert sweep_rules(sweep) == eight_mps
    assert (report.success, report.collision, report.timeout) == (0.5, 0.5, 0.0)
    assert report.mean_score == pytest.approx(reached["barn_score"] / 2.0)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["barn_score_mean"] == pytest.approx(report.mean_score)
