"""BARN as a sweep: ``worlds: {barn: ...}`` reads into BARN's worlds, each world made ready
with its scene and BARN's one task, BARN's report of the rows (success, collision,
timeout, mean time, mean BARN score), and one world run end to end."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robot_nav.benchmarks.barn import BarnRules, load_worlds, save_worlds
from robot_nav.benchmarks.barn_worlds import BarnWorlds
from robot_nav.cli import main
from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.metrics.barn_score import BarnScoreParams
from robot_nav.sweep.backends import make_backend
from robot_nav.sweep.barn import barn_report, barn_report_text
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep, sweep_from_dict
from robot_nav.sweep.worlds import prepare_world

REPO_ROOT = Path(__file__).resolve().parents[2]
SWEEP = {
    "name": "barn_test",
    "tasks": {"count": 1},
    "robot": "builtin:robots/jackal.xml",
    "controller": {"goal_tolerance": 1.0},
    "limits": {"time": 100},
}


def barn_sweep(barn: dict | None, **changes: object):
    return sweep_from_dict({**SWEEP, "worlds": {"barn": barn}, **changes}, REPO_ROOT / "scenarios" / "x.yaml")


def test_worlds_barn_picks_barns_worlds() -> None:
    assert barn_sweep(None).worlds == BarnWorlds(0, 300, 1, True, None)
    every_third = barn_sweep({"first": 1, "step": 3, "mapped": False}).worlds
    assert (every_third.count, every_third.barn_index(99), every_third.mapped) == (100, 298, False)
    assert barn_sweep({"count": 10}).with_worlds(4).world_count == 4
    with pytest.raises(ScenarioError, match=r"key 'worlds.barn': BARN has worlds 0-299; .* world 300"):
        barn_sweep({"first": 200, "count": 101})
    with pytest.raises(ScenarioError, match=r"key 'worlds.barn.mapping': unknown key; did you mean 'mapped'"):
        barn_sweep({"mapping": True})
    with pytest.raises(ScenarioError, match="key 'worlds.barn.step': expected a whole number >= 1"):
        barn_sweep({"step": 0})
    with pytest.raises(ScenarioError, match="BARN's worlds take their options under worlds.barn"):
        sweep_from_dict({**SWEEP, "worlds": {"barn": None, "count": 3}})
    with pytest.raises(ParameterError, match="expected a whole number >= 0, got -1") as raised:
        BarnWorlds(first=-1)
    assert raised.value.key == "worlds.barn.first"


def test_a_world_made_ready_is_its_scene_and_barns_task(tmp_path: Path) -> None:
    sweep = barn_sweep({"first": 5, "count": 3, "mapped": False})
    prepared = prepare_world(sweep, 2, tmp_path)
    assert prepared.settings.scene == (tmp_path / "worlds" / "barn_007.xml").resolve()
    assert "BARN world 7 " in prepared.settings.scene.read_text()
    (task,) = prepared.tasks
    rules = BarnRules()
    assert (task.index, task.world, task.start, task.goal_xy_m) == (2, 2, rules.start, rules.goal_xy_m)
    with pytest.raises(ParameterError, match="BARN's worlds have one task each"):
        prepare_world(barn_sweep({"count": 1}, tasks={"count": 2}), 0, tmp_path)


def test_a_file_of_worlds_from_import_barn(tmp_path: Path) -> None:
    worlds = load_worlds()
    file = save_worlds(tmp_path / "barn_worlds.npz", [worlds[9], worlds[4]])
    sweep = barn_sweep({"file": str(file)})
    assert sweep.world_count == 2
    assert "BARN world 4 " in prepare_world(sweep, 1, tmp_path).settings.scene.read_text()
    with pytest.raises(ScenarioError, match=r"barn_worlds.npz holds worlds 0-1"):
        barn_sweep({"file": str(file), "count": 3})


def test_barns_report_of_rows() -> None:
    sweep = barn_sweep({"count": 4})
    rules = BarnRules()
    paths = [world.optimal_path_m() for world in load_worlds()[:4]]
    rows = [
        {"task": 0, "world": 0, "outcome": "reached", "arrival_time_s": paths[0] / 2.0 * 4.0},  # 0.25
        {"task": 1, "world": 1, "outcome": "reached", "arrival_time_s": 1.0},  # clipped: 0.5
        {"task": 2, "world": 2, "outcome": "collision", "arrival_time_s": None},
        {"task": 3, "world": 3, "outcome": "no_path", "arrival_time_s": None},
    ]
    report = barn_report(sweep, rows, rules)
    assert (report.runs, report.success, report.collision, report.timeout, report.other) == (
        4, 0.5, 0.25, 0.0, 0.25
    )  # fmt: skip
    assert report.mean_time_s == pytest.approx((paths[0] * 2.0 + 1.0) / 2.0)
    assert report.mean_score == pytest.approx((0.25 + 0.5) / 4.0)
    assert report.failed == {"collision": [2], "no_path": [3]}
    assert barn_report(barn_sweep(None), []) is None
    other = sweep_from_dict({**SWEEP, "worlds": [str(REPO_ROOT / "assets/scenes/office.xml")]})
    assert barn_report(other, rows) is None and barn_report_text(other, rows) == ""
    text = barn_report_text(sweep, rows)
    cells = [line.split("|")[1:-1] for line in text.splitlines() if line.startswith("|")][2]
    assert [cell.strip() for cell in cells][:5] == ["4", "50.0 %", "25.0 %", "0.0 %", "25.0 %"]
    assert "mean BARN score" in text and "0.1875" in text and "no_path in 1 BARN worlds: 3" in text


@pytest.mark.slow
def test_one_barn_world_run_on_the_map_reaches_the_goal(tmp_path: Path) -> None:
    sweep = sweep_from_dict(
        {
            **SWEEP,
            "worlds": {"barn": {"count": 1}},
            "sensors": {"lidar": {"rays": 720, "fov": 4.712, "rate": 20}},
        }
    )
    with make_backend("local", 1) as backend:
        run = run_sweep(sweep, tmp_path, backend)
    (row,) = run.rows
    assert row["outcome"] == "reached" and row["world"] == 0
    report = barn_report(sweep, run.rows)
    optimal_s = load_worlds()[0].optimal_path_m() / 2.0
    assert report.mean_score == pytest.approx(optimal_s / max(row["arrival_time_s"], 2.0 * optimal_s))
    assert "BARN report of barn_test" in barn_report_text(sweep, run.rows, tmp_path)
    assert (tmp_path / "barn_report.json").is_file()


@pytest.mark.parametrize(("name", "mapped"), [("barn_map.yaml", True), ("barn_lidar.yaml", False)])
def test_the_bundled_barn_sweeps_keep_barns_rules(name: str, mapped: bool) -> None:
    sweep = load_sweep(REPO_ROOT / "scenarios" / "barn" / name)
    rules = BarnRules()
    assert sweep.worlds == BarnWorlds(0, 300, 1, mapped, None)
    assert sweep.episode.goal_tolerance_m == rules.goal_tolerance_m
    assert sweep.episode.time_limit_s == rules.time_limit_s
    assert sweep.episode.stop_on_collision
    assert sweep.world.robot.file.name == "jackal.xml"
    assert sweep.episode.barn_score == BarnScoreParams()  # BARN's: 2 m/s, clipped at 2 and 8
    assert sweep.episode.barn_score.reference_speed_mps == 2.0


@pytest.mark.slow
def test_robot_nav_sweep_prints_barns_report_beside_its_own(tmp_path: Path, capsys) -> None:
    sweep_file = REPO_ROOT / "scenarios" / "barn" / "barn_lidar.yaml"
    args = ["sweep", str(sweep_file), "--worlds", "1", "--workers", "1", "--out", str(tmp_path)]
    assert main(args) == 0
    printed = capsys.readouterr().out
    ours, _, barns = printed.partition("BARN report of barn_lidar")
    assert "mean BARN score" in ours and "success (95 % CI)" in ours  # robot_nav's table first
    header = next(line for line in barns.splitlines() if line.startswith("| runs"))
    assert [cell.strip() for cell in header.split("|")[1:-1]] == [
        "runs", "success", "collision", "timeout", "other", "mean time", "mean BARN score"
    ]  # fmt: skip
    report = json.loads((tmp_path / "barn_report.json").read_text())
    assert report["runs"] == 1 and report["success"] == 1.0 and 0.125 <= report["mean_barn_score"] <= 0.5
