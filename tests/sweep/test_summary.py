"""The typed sweep summary: summary.json read and written back unchanged, and a sweep's
summary holding the keys, in the order, that the summary.json of the dict-based code held
(tests/data/summaries/: files that code wrote, paths shortened to ROOT and OUT)."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from robot_nav.people import SocialSummary
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.summary import GroupFigures, SweepSummary, WorldFigures
from tests.sweep.scenes import write_room_sweep

SUMMARIES = Path(__file__).resolve().parents[1] / "data" / "summaries"
WRITTEN_BEFORE = sorted(SUMMARIES.glob("*.json"))


def shape(value: Any) -> Any:
    """The keys of ``value``, nested, in order (lists: the shape of each item)."""
    if isinstance(value, dict):
        return [(key, shape(item)) for key, item in value.items()]
    if isinstance(value, list):
        return [shape(item) for item in value]
    return None


@pytest.mark.parametrize("path", WRITTEN_BEFORE, ids=[path.stem for path in WRITTEN_BEFORE])
def test_a_summary_file_reads_into_the_record_and_back_unchanged(path: Path) -> None:
    text = path.read_text()
    summary = SweepSummary.from_json(text)
    assert summary.to_json() == text
    assert SweepSummary.from_json(summary.to_json()) == summary
    assert summary.key_order is not None and summary.extra == {}  # every key known
    assert summary.tasks == json.loads(text)["tasks"] and summary["tasks"] == summary.tasks


def test_parts_of_a_summary_read_typed() -> None:
    crowd = SweepSummary.from_json((SUMMARIES / "office_crowd_reacting.json").read_text())
    assert isinstance(crowd.people, SocialSummary) and crowd.worlds is None and "worlds" not in crowd
    assert crowd.people.tasks == crowd.tasks == 2
    suite = SweepSummary.from_json((SUMMARIES / "office_suite_fast.json").read_text())
    assert suite.people is None and suite.world_count == len(suite.worlds or ()) == 3
    assert all(isinstance(world, WorldFigures) for world in suite.worlds or ())
    assert suite.by_difficulty is not None
    assert all(isinstance(group, GroupFigures) for group in suite.by_difficulty.values())
    assert suite.task_recipe is not None and suite.task_recipe.count == 1


def test_a_summary_built_here_writes_only_the_keys_that_apply() -> None:
    room = SweepSummary.from_json((SUMMARIES / "room.json").read_text())
    built = replace(room, key_order=None)
    assert built.to_json() == room.to_json()
    people = SocialSummary(**{name: math.inf for name in SocialSummary.__dataclass_fields__})
    crowd = replace(built, people=people)
    document = crowd.to_dict()
    assert list(document).index("people") == list(document).index("by_difficulty") + 1
    assert set(document["people"].values()) == {None}  # no infinity in JSON


def test_a_sweeps_summary_json_has_the_old_keys_and_is_its_record(tmp_path: Path) -> None:
    sweep_file = write_room_sweep(tmp_path, "tasks: {count: 3, seed: 3, min_distance: 1.5, clearance: 0.3}\n")
    with LocalBackend(1) as backend:
        run = run_sweep(load_sweep(sweep_file), tmp_path / "out", backend)
    text = (tmp_path / "out" / "summary.json").read_text()
    assert text == run.summary.to_json()
    assert SweepSummary.from_json(text) == replace(run.summary, key_order=tuple(json.loads(text)))
    before = json.loads((SUMMARIES / "room.json").read_text())
    assert shape(json.loads(text)) == shape(before)
