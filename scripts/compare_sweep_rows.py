"""Compare two sweep output folders task by task, wall-clock fields aside: how a change
that should not alter behaviour (a refactor, a faster kernel) is shown to leave every
row of the bundled sweeps as it was.

    python scripts/run_sweeps.py --out /tmp/before        # on the old code (a git worktree)
    python scripts/run_sweeps.py --out /tmp/after         # on the new code
    python scripts/compare_sweep_rows.py /tmp/before /tmp/after

Each sweep present in both folders (a subfolder with results.jsonl, or the folders
themselves) gets one line: rows compared, rows identical, and the first task that
differs with the keys that differ, and every key that differs in any row with its count.
``--ignore KEY`` leaves out a key that the change was meant to alter. Exit code 1 when any
row differs.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from _results import first_sentence

from robot_nav.sim.result import without_wall_clock
from robot_nav.sweep.runner import RESULTS_FILE

IGNORED_KEYS = ("config",)
"""Row keys that name the code's configuration rather than the result (the sweep's
fingerprint changes when a settings class gains a field)."""


def rows_by_task(path: Path, ignored: tuple[str, ...] = ()) -> dict[int, dict[str, Any]]:
    """The rows of a results.jsonl, wall-clock fields, :data:`IGNORED_KEYS` and ``ignored``
    dropped."""
    rows = {}
    for line in path.read_text().splitlines():
        row = json.loads(line)
        for key in IGNORED_KEYS + ignored:
            row.pop(key, None)
        rows[int(row["task"])] = without_wall_clock(row)
    return rows


def differing_keys(
    old: dict[int, dict[str, Any]], new: dict[int, dict[str, Any]], tasks: list[int]
) -> list[str]:
    """Every key whose value differs between ``old`` and ``new`` in one of ``tasks``, with
    the number of rows it differs in (``key (n)``), most frequent first."""
    counts: dict[str, int] = {}
    for task in tasks:
        for key in set(old[task]) | set(new[task]):
            if old[task].get(key) != new[task].get(key):
                counts[key] = counts.get(key, 0) + 1
    return [f"{key} ({count})" for key, count in sorted(counts.items(), key=lambda item: (-item[1], item[0]))]


def sweep_folders(root: Path) -> dict[str, Path]:
    """Sweep name -> results.jsonl under ``root`` (one sweep's folder, or a folder of them)."""
    if (root / RESULTS_FILE).is_file():
        return {root.name: root / RESULTS_FILE}
    return {sub.name: sub / RESULTS_FILE for sub in sorted(root.iterdir()) if (sub / RESULTS_FILE).is_file()}


def main() -> int:
    parser = argparse.ArgumentParser(description=first_sentence(__doc__))
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument(
        "--ignore",
        action="append",
        default=[],
        metavar="KEY",
        help="a row key left out of the comparison (one that a change meant to alter); repeatable",
    )
    args = parser.parse_args()
    ignored = tuple(args.ignore)
    before, after = sweep_folders(args.before), sweep_folders(args.after)
    common = sorted(set(before) & set(after))
    if not common:
        print(f"no sweep is in both {args.before} and {args.after}", file=sys.stderr)
        return 2
    differ = False
    for name in common:
        old, new = rows_by_task(before[name], ignored), rows_by_task(after[name], ignored)
        tasks = sorted(set(old) & set(new))
        changed = [task for task in tasks if old[task] != new[task]]
        line = f"{name}: {len(tasks)} tasks compared, {len(tasks) - len(changed)} identical"
        if changed:
            first = changed[0]
            keys = sorted(
                k for k in set(old[first]) | set(new[first]) if old[first].get(k) != new[first].get(k)
            )
            line += f"; task {first} differs in {', '.join(keys)}"
            line += f"; keys that differ in any row: {', '.join(differing_keys(old, new, changed))}"
        differ = differ or bool(changed) or len(old) != len(new)
        print(line)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
