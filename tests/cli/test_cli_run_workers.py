"""``robot-nav run DIR --workers N``: the scenarios of a folder run in N worker processes,
every result file and the summary as with one worker (wall-clock fields aside)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robot_nav.cli import main
from robot_nav.records import without_wall_clock
from tests.sweep.scenes import ROOM_XML

SCENARIOS = {
    "east": "start: [-2.0, -1.2, 0.0]\ngoal: [2.0, -1.2]\n",
    "north": "start: [-2.0, -1.2, 1.57]\ngoal: [-2.0, 1.2]\n",
    "around": "start: [-2.0, 0.0, 0.0]\ngoal: [2.0, 0.0]\n",
    "bad": "start: [-2.0, 0.0, 0.0]\n",  # no goal: invalid, recorded as such either way
}


def _results(out: Path) -> dict[str, object]:
    found: dict[str, object] = {}
    for path in sorted(out.glob("*.json")):
        document = json.loads(path.read_text())
        if path.name == "summary.json":
            for row in document["results"]:
                row.pop("wall_time_s", None)
            found[path.name] = document
        else:
            found[path.name] = without_wall_clock(document)
    for path in sorted(out.glob("*.trajectory.csv")):
        found[path.name] = path.read_text()
    return found


def test_workers_give_the_results_of_one(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "scenarios"
    folder.mkdir()
    (folder / "room.xml").write_text(ROOM_XML)
    for name, body in SCENARIOS.items():
        (folder / f"{name}.yaml").write_text(f"name: {name}\nscene: room.xml\n{body}limits: {{time: 20}}\n")
    codes = [main(["run", str(folder), "--out", str(tmp_path / f"w{n}"), f"--workers={n}"]) for n in (1, 2)]
    assert codes == [2, 2]  # the bad scenario makes both exit 2
    one, two = _results(tmp_path / "w1"), _results(tmp_path / "w2")
    assert len(one) == 1 + 2 * 3  # the summary, a result and a trajectory per scenario that ran
    assert one == two
    err = capsys.readouterr().err
    assert err.count("[4/4]") == 2


def test_workers_below_one_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "a.yaml").write_text("scene: room.xml\nstart: [0, 0, 0]\ngoal: [1, 0]\n")
    assert main(["run", str(tmp_path), "--workers", "0", "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err.strip() == "robot-nav run: error: --workers must be at least 1, got 0"
