"""``robot-nav run``: batches, summary and exit codes."""

import json
from pathlib import Path

import pytest

from robot_nav import __version__
from robot_nav.cli import main
from tests.helpers import REPO_ROOT

SCENE = REPO_ROOT / "assets" / "scenes" / "apartment_hidden_box.xml"


def _write(folder: Path, name: str, body: str) -> Path:
    path = folder / name
    path.write_text(f"scene: {SCENE}\nnavigation: {{mode: static}}\n" + body)
    return path


def test_batch_goes_on_past_an_invalid_scenario(tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))  # the --video hint shows once per user
    scenarios = tmp_path / "scenarios"
    scenarios.mkdir()
    _write(scenarios, "a_hits_box.yaml", "start: [5.3, 3.6, -0.6]\ngoal: [8.0, 1.6]\nexpect: collision\n")
    _write(scenarios, "b_broken.yaml", "start: [5.3, 3.6]\ngoal: [8.0, 1.6]\n")
    _write(scenarios, "c_wrong_expectation.yaml", "start: [5.3, 3.6, -0.6]\ngoal: [8.0, 1.6]\n")
    code = main(["run", str(scenarios), "--out", str(tmp_path / "out")])
    captured = capsys.readouterr()
    assert code == 2  # an invalid scenario is a usage error, after the others ran
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    outcomes = {row["scenario"]: row["outcome"] for row in summary["results"]}
    assert outcomes == {"a_hits_box": "collision", "b_broken": "invalid", "c_wrong_expectation": "collision"}
    assert summary["passed"] == 1
    stacks = {row["scenario"]: row.get("stack") for row in summary["results"]}
    assert stacks["b_broken"] is None  # it never ran
    assert stacks["a_hits_box"]["planner"]["method"] == "improved_astar"
    assert stacks["a_hits_box"]["controller"]["type"] == "regulated_pure_pursuit"
    assert stacks["a_hits_box"]["controller"]["top_speed_mps"] == 0.5
    assert stacks["a_hits_box"]["navigation"] == "static"
    assert stacks["a_hits_box"]["robot"].endswith("diffbot.xml")
    assert (tmp_path / "out" / "a_hits_box.trajectory.csv").is_file()
    assert "b_broken.yaml: key 'start'" in captured.err
    assert "1/3 scenarios met their expectation" in captured.out and "--video" in captured.out
    assert "for each of the 2 scenarios that ran" in captured.out  # not the invalid one


def test_exit_code_is_1_when_a_run_misses_its_expectation(tmp_path: Path) -> None:
    path = _write(tmp_path, "miss.yaml", "start: [5.3, 3.6, -0.6]\ngoal: [8.0, 1.6]\nexpect: reached\n")
    assert main(["run", str(path), "--out", str(tmp_path / "out")]) == 1
    assert main(["run", str(tmp_path / "nothing_here"), "--out", str(tmp_path / "out")]) == 2


def test_two_scenarios_with_one_name_are_an_error_not_an_overwrite(tmp_path: Path, capsys) -> None:
    scenarios = tmp_path / "scenarios"
    scenarios.mkdir()
    body = "name: same\nstart: [5.3, 3.6, -0.6]\ngoal: [8.0, 1.6]\nlimits: {time: 1}\nexpect: timeout\n"
    _write(scenarios, "a.yaml", body)
    _write(scenarios, "b.yaml", body)
    assert main(["run", str(scenarios), "--out", str(tmp_path / "out")]) == 2
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert [row["outcome"] for row in summary["results"]] == ["timeout", "invalid"]
    assert "b.yaml: key 'name': 'same' is also the name of" in capsys.readouterr().err


def test_video_options_without_video_are_an_error(tmp_path: Path, capsys) -> None:
    path = _write(tmp_path, "s.yaml", "start: [5.3, 3.6, -0.6]\ngoal: [8.0, 1.6]\n")
    assert main(["run", str(path), "--camera", "follow", "--fps", "5", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["robot-nav run: error: --camera and --fps need --video: they set up the video"]
    assert not (tmp_path / "o").exists()


def test_version(capsys) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0 and capsys.readouterr().out.strip() == f"robot-nav {__version__}"
