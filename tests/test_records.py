"""robot_nav.records: a run's record and a sweep row, written once and read back as written."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robot_nav.errors import ParameterError
from robot_nav.records import (
    ROW_KEYS,
    RunRecord,
    SweepRow,
    load_record,
    task_row,
    without_wall_clock,
    write_json,
)
from tests.sweep.outputs import sweep_row


def a_record(**changes: object) -> RunRecord:
    values: dict[str, object] = {
        "scenario": "room",
        "outcome": "reached",
        "expected": "reached",
        "arrival_time_s": 9.5,
        "sim_time_s": 9.5,
        "wall_time_s": 0.8,
        "collisions": (
            {
                "time_s": 3.0,
                "position": [1.0, 2.0],
                "robot_geom": "base",
                "other_geom": "wall",
                "other_body": "world",
                "penetration_m": 0.002,
            },
        ),
        "plan": {"method": "astar", "nodes": 120, "search_wall_time_s": 0.01, "length_m": 4.5, "turns": 2},
        "distance_travelled_m": 4.9,
        "min_clearance_m": 0.31,
        "final_pose": (3.0, 1.5, 0.25),
        "error": None,
        "scene": "/somewhere/room.xml",
        "robot": "/somewhere/diffbot.xml",
        "start": (0.5, 0.5, 0.0),
        "goal": (3.0, 1.5),
        "footprint_radius_m": 0.2,
        "inflation_radius_m": 0.25,
        "rasterize_wall_time_s": 0.05,
        "path_m": ((0.5, 0.5), (3.0, 1.5)),
        "navigation": {
            "mode": "static",
            "replans": 0,
            "recovery_count": 0,
            "end_reason": None,
            "plans": [{"planning_wall_time_s": 0.01}],
            "recoveries": [],
        },
        "scans": 3,
        "overrides": ("limits.time=20",),
    }
    values.update(changes)
    return RunRecord(**values)  # type: ignore[arg-type]


def test_a_result_file_reads_back_as_the_record_it_was_written_from(tmp_path: Path) -> None:
    record = a_record()
    document = record.to_dict()
    assert document["final_pose"] == [3.0, 1.5, 0.25] and document["start"] == [0.5, 0.5, 0.0]
    assert document["passed"] is True and "people" not in document
    path = write_json(tmp_path / "room.json", document)
    assert path.read_text().endswith("}\n")
    assert load_record(path) == record
    with_people = a_record(people={"contacts": []})
    assert RunRecord.from_dict(json.loads(json.dumps(with_people.to_dict()))) == with_people


def test_an_old_result_file_with_final_pose_as_an_object_still_loads() -> None:
    document = a_record().to_dict()
    document["final_pose"] = {"x_m": 3.0, "y_m": 1.5, "yaw_rad": 0.25}
    assert RunRecord.from_dict(document).final_pose == (3.0, 1.5, 0.25)
    del document["scene"]
    with pytest.raises(ParameterError, match="'scene'"):
        RunRecord.from_dict(document)


def test_a_task_row_takes_the_runs_fields_from_its_record() -> None:
    row = task_row(
        a_record(),
        task=4,
        seed=7,
        config="abc",
        trajectory_xy=[[0.5, 0.5], [3.0, 1.5]],
        shortest_path_m=4.0,
        spl=0.8,
    )
    data = row.to_dict()
    assert tuple(data) == ROW_KEYS
    assert data["final_pose"] == [3.0, 1.5, 0.25] and data["collisions"] == a_record().to_dict()["collisions"]
    assert data["plan"] == {"nodes": 120, "search_wall_time_s": 0.01, "length_m": 4.5}
    assert data["path_ratio"] == pytest.approx(4.9 / 4.0)
    judged = row.with_keys(world=2, difficulty={"tortuosity": 1.2}, barn_score=None)
    assert tuple(judged.to_dict())[-3:] == ("world", "difficulty", "barn_score")
    assert judged.world == 2 and judged.difficulty == {"tortuosity": 1.2}


def test_a_row_read_from_a_file_is_written_back_byte_for_byte() -> None:
    line = json.dumps({**sweep_row(3), "rooms_crossed": ["hall"], "a_key_from_later": {"x": [1, 2]}})
    row = SweepRow.from_dict(json.loads(line))
    assert row.to_json() == line
    assert row.task == 3 and row.start == (4.0, 0.5, 0.75) and row.reached
    assert row.rooms_crossed == ("hall",) and row.extra == {"a_key_from_later": {"x": [1, 2]}}
    assert row["start"] == [4.0, 0.5, 0.75] and row["a_key_from_later"] == {"x": [1, 2]}  # read as a dict
    assert "rooms_crossed" in row and "world" not in row and row.get("world", -1) == -1
    with pytest.raises(KeyError):
        row["world"]
    old = SweepRow.from_dict({"task": 0, "outcome": "timeout"})  # a row of an older file lacks keys
    assert old.to_json() == '{"task": 0, "outcome": "timeout"}' and old.navigation is None
    with pytest.raises(ParameterError, match="sweep row 5 has no 'spl'"):
        old.require(5, ("outcome", "spl"))


def test_without_wall_clock_drops_the_same_fields_of_a_record_a_row_and_a_dict() -> None:
    record = a_record()
    stripped = without_wall_clock(record)
    assert "wall_time_s" not in stripped and "rasterize_wall_time_s" not in stripped
    assert "search_wall_time_s" not in stripped["plan"]  # type: ignore[operator]
    assert stripped["navigation"]["plans"] == [{}]  # type: ignore[index]
    assert stripped == without_wall_clock(record.to_dict())
    row = SweepRow.from_dict(sweep_row(1))
    assert without_wall_clock(row) == without_wall_clock(sweep_row(1))


def test_collisions_and_navigation_read_typed_and_write_back_as_read() -> None:
    record = RunRecord.from_dict(json.loads(json.dumps(a_record().to_dict())))
    assert record.collisions[0].position == (1.0, 2.0) and record.collisions[0].other_body == "world"
    assert record.navigation.mode == "static" and record.navigation.recovery_count == 0
    short = {"time_s": 3.0, "position": [2.0, 1.0], "from_later": 1}
    row = SweepRow.from_dict({"task": 0, "collisions": [short], "navigation": {"replans": 2}})
    assert row.collisions[0].time_s == 3.0 and row.navigation is not None and row.navigation.replans == 2
    assert row.to_dict() == {"task": 0, "collisions": [short], "navigation": {"replans": 2}}
