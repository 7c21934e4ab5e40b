"""scripts/check_optimality.py: one map on request, and docs/results.md is rewritten only
with --write."""

from __future__ import annotations

import subprocess
import sys

import pytest

from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S

RESULTS = REPO_ROOT / "docs" / "results.md"


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_one_map_is_checked_and_the_results_file_is_left_alone() -> None:
    before = RESULTS.read_bytes()
    done = subprocess.run(
        [sys.executable, str(REPO_ROOT / "scripts" / "check_optimality.py"), "--map", "dao/arena"],
        capture_output=True,
        text=True,
        timeout=RUN_S,
        cwd=REPO_ROOT,
    )
    assert done.returncode == 0, done.stderr
    rows = [line.strip("|").split(" | ") for line in done.stdout.splitlines() if line.startswith("| dao/")]
    assert len(rows) == 1
    *checked, wall_s = (cell.strip() for cell in rows[0])
    assert checked == ["dao/arena.map", "160", "160/160 optimal", "160/160 optimal", "160/160 optimal"]
    assert wall_s.isdigit()  # the wall-clock column: a figure of this machine's speed, never asserted
    assert RESULTS.read_bytes() == before


def test_write_with_one_map_is_refused() -> None:
    done = subprocess.run(
        [sys.executable, str(REPO_ROOT / "scripts" / "check_optimality.py"), "--map", "dao/arena", "--write"],
        capture_output=True,
        text=True,
        timeout=RUN_S,
        cwd=REPO_ROOT,
    )
    assert done.returncode != 0 and "--write" in done.stderr
