"""From a sweep's task to what happened: rerunning given tasks (``--task``, ``--only``),
videos of the tasks that failed (``--video-failed``) and a task exported as a scenario
file (``--export-task``) reproduce the sweep's rows exactly."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import pytest
import yaml

from robot_nav.cli import main
from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.scenario import load_scenario
from robot_nav.sim.result import without_wall_clock
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.export import export_task
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep
from tests.sweep.scenes import write_room_sweep

CLUTTER = "unmapped: {count: 2, size: [0.3, 0.5], seed: 2}\n"
CROWD = "people: {crowd: {count: 2, seed: 5, speed: [0.5, 0.8]}}\n"


def stripped(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [without_wall_clock(row) for row in rows]


def file_rows(folder: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in (folder / "results.jsonl").read_text().splitlines()]


@pytest.fixture(scope="module")
def crowded_room(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[dict[str, Any]]]:
    """A cluttered room with a small crowd, 4 tasks, and its rows from a whole sweep."""
    folder = tmp_path_factory.mktemp("room")
    path = write_room_sweep(folder, CLUTTER + CROWD)
    rows = [row.to_dict() for row in run_sweep(load_sweep(path), folder / "whole", LocalBackend(1)).rows]
    return path, rows


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_task_and_only_rerun_tasks_as_the_whole_sweep_ran_them(
    crowded_room: tuple[Path, list[dict[str, Any]]], tmp_path: Path
) -> None:
    path, rows = crowded_room
    out = tmp_path / "out"
    assert main(["sweep", str(path), "--task", "2", "--out", str(out), "--workers", "1"]) in (0, 1)
    assert stripped(file_rows(out)) == stripped([rows[2]])
    summary = json.loads((out / "summary.json").read_text())
    assert summary["tasks"] == 1 and summary["episodes_run"] == 1
    # a second selection adds its rows; a rerun task's row replaces its own
    assert main(["sweep", str(path), "--only", "3,0,2", "--out", str(out), "--workers", "1"]) in (0, 1)
    assert stripped(file_rows(out)) == stripped([rows[0], rows[2], rows[3]])
    summary = json.loads((out / "summary.json").read_text())
    assert summary["tasks"] == 3 and summary["episodes_run"] == 3


def test_rerunning_into_another_sweeps_folder_or_past_the_last_task_is_one_line(
    crowded_room: tuple[Path, list[dict[str, Any]]], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path, _ = crowded_room
    sweep = load_sweep(path)
    run_sweep(sweep.with_tasks(count=1), tmp_path, LocalBackend(1))
    with pytest.raises(ScenarioError, match="give --out another folder"):
        run_sweep(sweep.with_tasks(seed=9), tmp_path, LocalBackend(1), only=[0])
    with pytest.raises(ParameterError, match="the sweep has tasks 0 to 3; there is no task 4"):
        run_sweep(sweep, tmp_path / "other", LocalBackend(1), only=[1, 4])
    assert main(["sweep", str(path), "--task", "7", "--out", str(tmp_path / "cli")]) == 2
    assert capsys.readouterr().err.strip().endswith("there is no task 7")
    with pytest.raises(SystemExit) as usage:
        main(["sweep", str(path), "--only", "1,x", "--out", str(tmp_path / "cli")])
    assert usage.value.code == 2
    assert "expected task numbers such as 3,17,42" in capsys.readouterr().err


def run_exported(scenario_file: Path, out: Path) -> dict[str, Any]:
    main(["run", str(scenario_file), "--out", str(out)])
    name = load_scenario(scenario_file).name
    return json.loads((out / f"{name}.json").read_text())


def assert_reproduces(result: dict[str, Any], row: dict[str, Any]) -> None:
    for key in ("outcome", "arrival_time_s", "sim_time_s", "distance_travelled_m", "min_clearance_m"):
        assert result[key] == row[key], key
    assert result["collisions"] == row["collisions"]
    assert result["final_pose"] == row["final_pose"]
    assert result["plan"]["nodes"] == row["plan"]["nodes"]
    assert result["navigation"]["replans"] == row["navigation"]["replans"]
    assert result.get("people") == row.get("people")


def test_an_exported_task_runs_as_the_sweep_ran_it(
    crowded_room: tuple[Path, list[dict[str, Any]]], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path, rows = crowded_room
    elsewhere = tmp_path / "repro" / "task3.yaml"
    assert main(["sweep", str(path), "--export-task", "3", str(elsewhere), "--out", str(tmp_path)]) == 0
    assert f"robot-nav run {elsewhere}" in capsys.readouterr().out
    doc = yaml.safe_load(elsewhere.read_text())
    assert doc["scene"] == os.path.relpath(path.parent / "room.xml", elsewhere.parent)
    assert doc["crowd_seed"] == [5, 0, 3] and "tasks" not in doc and doc["expect"] == "reached"
    assert_reproduces(run_exported(elsewhere, tmp_path / "run"), rows[3])


def test_export_carries_set_overrides_and_refuses_what_it_cannot_run(
    crowded_room: tuple[Path, list[dict[str, Any]]], tmp_path: Path
) -> None:
    path, _ = crowded_room
    faster = load_sweep(path, ["controller.desired_linear_vel=0.7"])
    written = export_task(faster, 1, tmp_path / "fast.yaml", tmp_path)
    assert yaml.safe_load(written.read_text())["controller"] == {"desired_linear_vel": 0.7}
    with pytest.raises(ParameterError, match="has tasks 0 to 3, not 4"):
        export_task(faster, 4, tmp_path / "none.yaml", tmp_path)


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_a_task_of_a_generated_world_exports_with_its_world(tmp_path: Path) -> None:
    sweep_file = tmp_path / "built.yaml"
    sweep_file.write_text(
        "name: built\n"
        "worlds: {generator: {preset: apartment, rooms: 3}, count: 2, seed: 4}\n"
        "tasks: {count: 2, seed: 1, min_distance: 2.0, clearance: 0.3, path_length: [2.0, 4.0]}\n"
        "limits: {time: 40}\n"
    )
    sweep = load_sweep(sweep_file)
    out = tmp_path / "out"
    rows = [row.to_dict() for row in run_sweep(sweep, out, LocalBackend(1), only=[3]).rows]
    assert sorted(path.name for path in (out / "maps").iterdir()) == ["world_0000.npz", "world_0001.npz"]
    assert (out / "trajectories.png").is_file()  # drawn from the saved maps
    written = export_task(sweep, 3, tmp_path / "world1_task.yaml", out)
    doc = yaml.safe_load(written.read_text())
    assert doc["scene"] == "out/worlds/world_0001.xml" and "worlds" not in doc
    assert_reproduces(run_exported(written, tmp_path / "run"), rows[0])


def test_a_crowd_seed_needs_a_crowd(tmp_path: Path) -> None:
    write_room_sweep(tmp_path)  # writes room.xml
    scenario = tmp_path / "seeded.yaml"
    scenario.write_text("scene: room.xml\nstart: [-2, -1, 0]\ngoal: [2, 1]\ncrowd_seed: [1, 0, 2]\n")
    with pytest.raises(ScenarioError, match=r"key 'crowd_seed': the scenario has no crowd"):
        load_scenario(scenario)


@pytest.mark.slow
def test_videos_of_the_failed_tasks_leave_the_rows_as_they_were(tmp_path: Path) -> None:
    from robot_nav.render.video import VideoParams, VideoSpec

    hurried = write_room_sweep(tmp_path, CLUTTER + "limits: {time: 1.5}\n", name="hurried")
    sweep = load_sweep(hurried).with_tasks(count=3)
    plain = run_sweep(sweep, tmp_path / "plain", LocalBackend(1))
    video = VideoSpec(VideoParams(width=96, height=64, fps=4.0), every=2)
    failed = VideoSpec(VideoParams(width=96, height=64, fps=4.0))
    backend = LocalBackend(2)
    try:
        filmed = run_sweep(sweep, tmp_path / "filmed", backend, video=video, video_failed=failed)
    finally:
        backend.close()
    assert stripped(filmed.rows) == stripped(plain.rows)
    assert {row.outcome for row in plain.rows} == {"timeout"}
    names = sorted(p.name for p in (tmp_path / "filmed" / "videos").glob("*.mp4"))
    assert names == ["hurried-0000.mp4", "hurried-0001.mp4", "hurried-0002.mp4"]
    assert filmed.summary["episodes_run"] == 3  # the reruns for videos are not counted as tasks
