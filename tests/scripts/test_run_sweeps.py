"""scripts/run_sweeps.py --from: the tables it makes of the summaries robot-nav sweep wrote."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S

TERCILES = ("easy", "medium", "hard")
SUITES = ("apartment_suite", "apartment_suite_fast", "office_suite", "office_suite_fast")


def _summary(worlds: list[dict[str, object]]) -> dict[str, object]:
    return {
        "sweep": "suite",
        "tasks": 3,
        "success_rate": 2 / 3,
        "collided_tasks": 1,
        "collision_rate": 1 / 3,
        "spl_mean": 0.6,
        "success_ci95": [0.21, 0.94],
        "outcomes": {"reached": 2, "collision": 1, "timeout": 0, "no_path": 0, "error": 0},
        "arrival_time_s": {"mean": 10.0, "median": 10.0, "p95": 12.0},
        "navigation": {"replans_mean": 0.0, "recoveries": 0, "tasks_with_recoveries": 0},
        "episodes_per_s": 1.0,
        "worlds": worlds,
        "by_difficulty": {tercile: {"success_rate": 1.0, "spl_mean": 0.9} for tercile in TERCILES},
        "barn_score_mean": 0.4,
    }


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_worlds_with_a_failure_are_those_that_ran_and_failed(tmp_path: Path) -> None:
    worlds = [
        {"world": 0, "tasks": 2, "success_rate": 1.0, "spl_mean": 0.9},
        {"world": 1, "tasks": 1, "success_rate": 0.0, "spl_mean": 0.0},
        {"world": 2, "tasks": 0, "success_rate": 0.0, "spl_mean": 0.0},  # no task of it ran (--only)
    ]
    for name in SUITES:
        (tmp_path / name).mkdir()
        (tmp_path / name / "summary.json").write_text(json.dumps(_summary(worlds)))
    script = REPO_ROOT / "scripts" / "run_sweeps.py"
    done = subprocess.run(
        [sys.executable, str(script), "--suite", "generated", "--from", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=RUN_S,
    )
    assert done.returncode == 0, done.stderr
    suite_lines = [line for line in done.stdout.splitlines() if line.startswith("| office_suite_fast ")]
    assert len(suite_lines) == 2 and suite_lines[1].rstrip(" |").endswith("| 1 (1)")
