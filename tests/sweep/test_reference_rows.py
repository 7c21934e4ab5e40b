"""The reference stack's rows on the bundled sweeps stay what they were recorded as
(tests/data/sweep_rows, written by scripts/record_reference_rows.py from the code before
a change): a refactor that alters what the robot does fails here, row and key named. A
key rows gained since the recording is not compared; every recorded key must be there,
with its recorded value."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robot_nav.sim.result import without_wall_clock
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import find_sweeps, load_sweep
from tests.helpers import REPO_ROOT

SWEEPS = find_sweeps([REPO_ROOT / "scenarios" / "sweeps"])
REFERENCE_DIR = REPO_ROOT / "tests" / "data" / "sweep_rows"


def _kept(row: dict) -> dict:
    """A row as the reference keeps it (scripts/record_reference_rows.py)."""
    kept = without_wall_clock(row)
    kept.pop("config", None)
    return kept


@pytest.mark.slow  # the first tasks of every bundled sweep: minutes
@pytest.mark.parametrize("path", SWEEPS, ids=[p.stem for p in SWEEPS])
def test_the_first_rows_of_every_bundled_sweep_are_unchanged(path: Path, tmp_path: Path) -> None:
    reference = [json.loads(line) for line in (REFERENCE_DIR / f"{path.stem}.jsonl").read_text().splitlines()]
    with LocalBackend(workers=1) as backend:
        run = run_sweep(load_sweep(path).with_tasks(count=len(reference)), tmp_path, backend)
    for expected, row in zip(reference, run.rows, strict=True):
        got = _kept(
            row
        )  # keys added since the reference was recorded (a row's difficulty) are new, not changed
        changed = sorted(key for key in expected if expected[key] != got.get(key))
        assert not changed, f"{path.stem} task {expected['task']}: {', '.join(changed)} changed"
