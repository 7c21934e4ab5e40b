"""scripts/compare_sweep_rows.py: rows compared task by task, wall-clock fields aside."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S


def write_rows(folder: Path, rows: list[dict[str, object]]) -> None:
    (folder / "room").mkdir(parents=True)
    (folder / "room" / "results.jsonl").write_text("".join(json.dumps(row) + "\n" for row in rows))


def compare(before: Path, after: Path) -> subprocess.CompletedProcess[str]:
    script = REPO_ROOT / "scripts" / "compare_sweep_rows.py"
    return subprocess.run(
        [sys.executable, str(script), str(before), str(after)], capture_output=True, text=True, timeout=RUN_S
    )


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_wall_clock_and_order_do_not_count_but_outcomes_do(tmp_path: Path) -> None:
    rows = [
        {"task": 0, "outcome": "reached", "wall_time_s": 0.1, "config": "a"},
        {"task": 1, "outcome": "reached", "wall_time_s": 0.2, "config": "a"},
    ]
    write_rows(tmp_path / "before", rows)
    write_rows(tmp_path / "same", [{**rows[1], "wall_time_s": 9.0, "config": "b"}, rows[0]])
    write_rows(tmp_path / "changed", [rows[0], {**rows[1], "outcome": "collision"}])
    same = compare(tmp_path / "before", tmp_path / "same")
    assert same.returncode == 0 and "room: 2 tasks compared, 2 identical" in same.stdout
    changed = compare(tmp_path / "before", tmp_path / "changed")
    assert changed.returncode == 1 and "task 1 differs in outcome" in changed.stdout
