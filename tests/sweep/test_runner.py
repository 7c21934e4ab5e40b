"""Sweeps end to end on a tiny room: rows deterministic across workers and backends, a
sweep episode equal to the same task run as a scenario, resume, and the verdict."""

from __future__ import annotations

import importlib.util
import json
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from robot_nav.cli import main
from robot_nav.errors import ScenarioError
from robot_nav.report.maps import MAP_FILE, read_map
from robot_nav.sim.result import without_wall_clock
from robot_nav.sim.world import build_world
from robot_nav.sweep.backends import LocalBackend, RayBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep
from tests.sweep.scenes import write_room_sweep


def stripped(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [without_wall_clock(row) for row in rows]


@pytest.fixture(scope="module")
def serial_rows(room_sweep: Path, tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, Any]]:
    backend = LocalBackend(1)
    run = run_sweep(load_sweep(room_sweep), tmp_path_factory.mktemp("serial"), backend)
    return [row.to_dict() for row in run.rows]


def test_rows_have_the_promised_fields(serial_rows: list[dict[str, Any]]) -> None:
    assert [row["task"] for row in serial_rows] == [0, 1, 2, 3]
    for row in serial_rows:
        for key in (
            "task",
            "seed",
            "start",
            "goal",
            "outcome",
            "arrival_time_s",
            "sim_time_s",
            "collisions",
            "distance_travelled_m",
            "shortest_path_m",
            "spl",
            "path_ratio",
            "min_clearance_m",
            "plan",
        ):
            assert key in row
        assert row["seed"] == 3 and row["shortest_path_m"] > 1.5 - 1e-9
        if row["outcome"] == "reached":
            expected = row["shortest_path_m"] / max(row["shortest_path_m"], row["distance_travelled_m"])
            assert row["spl"] == pytest.approx(expected)
        else:
            assert row["spl"] == 0.0
    assert any(row["outcome"] == "reached" for row in serial_rows)


def test_a_pool_of_two_gives_the_same_rows(
    room_sweep: Path, serial_rows: list[dict[str, Any]], tmp_path: Path
) -> None:
    backend = LocalBackend(2)
    try:
        run = run_sweep(load_sweep(room_sweep), tmp_path, backend)
    finally:
        backend.close()
    assert stripped(run.rows) == stripped(serial_rows)
    assert run.summary["workers"] == 2 and run.summary["backend"] == "local"
    on_disk = [json.loads(line) for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    assert stripped(on_disk) == stripped(serial_rows)  # sorted by task whatever the finishing order
    saved = read_map(tmp_path / MAP_FILE)  # the map its figures (and compare) draw on, saved once
    world = build_world(load_sweep(room_sweep).world)
    assert saved.grid.spec == world.grid.spec and np.array_equal(
        saved.known_grid.classes, world.known_grid.classes
    )


@pytest.mark.ray
@pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="ray is not installed")
def test_ray_gives_the_same_rows(room_sweep: Path, serial_rows: list[dict[str, Any]], tmp_path: Path) -> None:
    backend = RayBackend(2)
    try:
        run = run_sweep(load_sweep(room_sweep), tmp_path, backend)
    finally:
        backend.close()
    assert stripped(run.rows) == stripped(serial_rows)
    assert run.summary["backend"] == "ray"


def test_a_sweep_episode_equals_the_same_task_as_a_scenario(
    room_sweep: Path, serial_rows: list[dict[str, Any]], tmp_path: Path
) -> None:
    row = serial_rows[1]
    scenario = {
        "name": "task1",
        "scene": str(room_sweep.parent / "room.xml"),
        "start": row["start"],
        "goal": row["goal"],
        "limits": {"time": 30},
    }
    path = tmp_path / "task1.yaml"
    path.write_text(yaml.safe_dump(scenario))
    main(["run", str(path), "--out", str(tmp_path / "out")])
    result = json.loads((tmp_path / "out" / "task1.json").read_text())
    for key in ("outcome", "arrival_time_s", "sim_time_s", "distance_travelled_m", "min_clearance_m"):
        assert result[key] == row[key], key
    assert result["collisions"] == row["collisions"]
    assert result["final_pose"] == row["final_pose"]
    assert result["plan"]["nodes"] == row["plan"]["nodes"]
    assert result["plan"]["length_m"] == row["plan"]["length_m"]


def test_resume_runs_only_the_missing_tasks(
    room_sweep: Path, serial_rows: list[dict[str, Any]], tmp_path: Path
) -> None:
    sweep = load_sweep(room_sweep)
    backend = LocalBackend(1)
    first = run_sweep(sweep.with_tasks(count=2), tmp_path, backend)
    assert first.summary["episodes_run"] == 2
    results = tmp_path / "results.jsonl"
    results.write_text(results.read_text() + '{"task": 2, "seed": 3, "sta')  # a crash mid-line
    resumed = run_sweep(sweep, tmp_path, backend, resume=True)
    assert resumed.summary["episodes_run"] == 2
    assert stripped(resumed.rows) == stripped(serial_rows)
    with pytest.raises(ScenarioError, match="drop --resume"):
        run_sweep(sweep.with_tasks(seed=4), tmp_path, backend, resume=True)


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_cli_verdict_and_outputs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    met = write_room_sweep(tmp_path, "expect: {min_success: 0.5, max_collisions: 4}\n", name="easy")
    assert main(["sweep", str(met), "--out", str(tmp_path / "easy"), "--workers", "1"]) == 0
    for name in ("results.jsonl", "summary.json", "summary.md", "trajectories.png", "outcomes.png"):
        assert (tmp_path / "easy" / name).is_file(), name
    summary = json.loads((tmp_path / "easy" / "summary.json").read_text())
    assert summary["tasks"] == 4 and summary["expect_met"] is True and summary["seed"] == 3
    assert summary["success_ci95"][0] <= summary["success_rate"] <= summary["success_ci95"][1]
    # one second is too short for any task: every task times out and the verdict fails
    hard = write_room_sweep(
        tmp_path,
        "tasks: {count: 2, seed: 3, min_distance: 1.5}\nexpect: {min_success: 0.5}\n",
        name="hard",
    )
    hard.write_text(hard.read_text().replace("limits: {time: 30}", "limits: {time: 1}"))
    out = str(tmp_path / "both")
    both = main(["sweep", str(met), str(hard), "--out", out, "--workers", "1", "--tasks", "2"])
    assert both == 1
    hard_summary = json.loads((tmp_path / "both" / "hard" / "summary.json").read_text())
    assert hard_summary["outcomes"]["timeout"] == 2 and hard_summary["expect_met"] is False
    assert (tmp_path / "both" / "easy" / "summary.json").is_file()
    printed = capsys.readouterr().out
    assert "hard" in printed and "easy" in printed


@pytest.mark.parametrize(
    ("body", "key"),
    [
        ("tasks: {count: 0}\n", "tasks.count"),
        ("tasks: {count: 3, colour: red}\n", "tasks.colour"),
        ("tasks: {count: 3, clearance: -1}\n", "tasks.clearance"),
        ("expect: {min_success: 1.5}\n", "expect.min_success"),
        ("expect: reached\n", "expect"),
        ("start: [0, 0, 0]\n", "start"),
    ],
)
def test_bad_sweep_files_name_file_and_key(
    tmp_path: Path, body: str, key: str, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_room_sweep(tmp_path, body, name="bad")
    with pytest.raises(ScenarioError) as info:
        load_sweep(path)
    assert "bad.yaml" in str(info.value) and f"'{key}'" in str(info.value)
    assert main(["sweep", str(path), "--out", str(tmp_path / "out")]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


@pytest.mark.gl
def test_videos_of_every_nth_task_from_worker_processes(
    room_sweep: Path, serial_rows: list[dict[str, Any]], tmp_path: Path
) -> None:
    from robot_nav.render.video import VideoParams, VideoSpec

    video = VideoSpec(VideoParams(width=96, height=64, fps=4.0), every=2)
    backend = LocalBackend(2)
    try:
        run = run_sweep(load_sweep(room_sweep).with_tasks(count=3), tmp_path, backend, video=video)
    finally:
        backend.close()
    names = sorted(p.name for p in (tmp_path / "videos").iterdir())
    assert names == ["room-0000.mp4", "room-0000.png", "room-0002.mp4", "room-0002.png"]
    assert stripped(run.rows) == stripped(serial_rows[:3])  # recording changes no result


def test_progress_lines_when_stderr_is_not_a_terminal(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_room_sweep(tmp_path, "tasks: {count: 2, seed: 3, min_distance: 1.5}\n", name="plain")
    assert main(["sweep", str(path), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    lines = capsys.readouterr().err.strip().splitlines()
    assert lines and lines[-1].startswith("plain: 2/2 tasks, success ")
    assert all("\r" not in line for line in lines)


def test_ray_missing_or_bad_workers_is_one_line(
    room_sweep: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray now raises ImportError
    assert main(["sweep", str(room_sweep), "--backend", "ray", "--out", str(tmp_path)]) == 2
    assert "pip install -e '.[ray]'" in capsys.readouterr().err
    assert main(["sweep", str(room_sweep), "--workers", "0", "--out", str(tmp_path)]) == 2
    assert "--workers must be at least 1" in capsys.readouterr().err


def test_resume_keeps_rows_beyond_the_count_and_refuses_other_settings(
    room_sweep: Path, tmp_path: Path
) -> None:
    sweep = load_sweep(room_sweep)
    backend = LocalBackend(1)
    full = run_sweep(sweep, tmp_path, backend)
    fewer = run_sweep(sweep.with_tasks(count=2), tmp_path, backend, resume=True)
    assert fewer.summary["episodes_run"] == 0 and [r.task for r in fewer.rows] == [0, 1]
    kept = [json.loads(line)["task"] for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    assert kept == [row.task for row in full.rows]  # tasks 2 and 3 are still in the file
    slower = replace(sweep, episode=replace(sweep.episode, time_limit_s=5.0))
    with pytest.raises(ScenarioError, match="other settings"):
        run_sweep(slower, tmp_path, backend, resume=True)


def test_too_small_inflation_radius_names_the_file_and_key(tmp_path: Path) -> None:
    path = write_room_sweep(tmp_path, "costmap: {inflation_radius: 0.1}\n", name="tight")
    with pytest.raises(ScenarioError, match=r"tight\.yaml: key 'costmap\.inflation_radius'"):
        run_sweep(load_sweep(path), tmp_path / "out", LocalBackend(1))


def test_a_cluttered_sweep_task_equals_the_same_task_as_a_scenario(tmp_path: Path) -> None:
    clutter = {"count": 3, "size": [0.3, 0.5], "seed": 2}
    sweep_path = write_room_sweep(
        tmp_path,
        "tasks: {count: 2, seed: 3, min_distance: 1.5, clearance: 0.3}\nunmapped: " + json.dumps(clutter),
    )
    rows = [
        row.to_dict() for row in run_sweep(load_sweep(sweep_path), tmp_path / "sweep", LocalBackend(1)).rows
    ]
    row = rows[1]
    scenario = {
        "name": "cluttered1",
        "scene": str(tmp_path / "room.xml"),
        "start": row["start"],
        "goal": row["goal"],
        "limits": {"time": 30},
        "unmapped": clutter,
    }
    path = tmp_path / "cluttered1.yaml"
    path.write_text(yaml.safe_dump(scenario))
    main(["run", str(path), "--out", str(tmp_path / "out")])
    result = json.loads((tmp_path / "out" / "cluttered1.json").read_text())
    for key in ("outcome", "arrival_time_s", "sim_time_s", "distance_travelled_m", "min_clearance_m"):
        assert result[key] == row[key], key
    assert result["collisions"] == row["collisions"]
    assert result["final_pose"] == row["final_pose"]
