"""Reading the two sweep outputs of a paired comparison: each folder's summary.json
and results.jsonl (as :mod:`robot_nav.sweep.runner` writes them), checked to be one
sweep's complete output, the pair checked to have run the same tasks, and the map file
the comparison's picture draws on."""

from __future__ import annotations

import filecmp
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.records import SweepRow
from robot_nav.report.maps import MAP_FILE, SavedMap, read_map
from robot_nav.sweep.metrics import OUTCOMES
from robot_nav.sweep.output import SUMMARY_FILE
from robot_nav.sweep.summary import SweepSummary, TaskRecipe

RESULTS_FILE = "results.jsonl"
"""A sweep's rows (as :data:`robot_nav.sweep.runner.RESULTS_FILE`)."""

ROW_KEYS = ("task", "outcome", "start", "goal", "arrival_time_s", "distance_travelled_m", "spl")
"""The keys of a results.jsonl row the comparison reads."""

STACK_KEYS = ("sweep", "source", "robot", "overrides", "settings", "stack", "planner", "controller")
"""The keys of a summary.json that describe the stack it ran, copied into compare.json
where present."""

RERUN_HINT = "run both from the same sweep file with the same --tasks and --seed"


@dataclass(frozen=True)
class SweepOutput:
    """One sweep's output folder, read: its summary.json and its rows of tasks
    0 .. count - 1, sorted by task (rows beyond the count, kept by ``--resume``, left out);
    ``label`` names it in messages ("A" or "B")."""

    folder: Path
    label: str
    summary: SweepSummary
    rows: tuple[SweepRow, ...]

    @property
    def name(self) -> str:
        """The sweep's name (the folder's name when the summary has none)."""
        return str(self.summary.sweep or self.folder.name)

    @property
    def where(self) -> str:
        """The label and the folder, for messages: ``A (runs/base)``."""
        return f"{self.label} ({self.folder})"

    def stack(self) -> dict[str, Any]:
        """What describes the stack that ran: the folder, the sweep's name, the summary's
        :data:`STACK_KEYS` present and ``config``, the settings fingerprint of the rows
        (one string, or the sorted list when rows differ)."""
        stack: dict[str, Any] = {"folder": str(self.folder), "sweep": self.name}
        stack.update({key: self.summary[key] for key in STACK_KEYS if key in self.summary and key != "sweep"})
        # the stack's description is copied as summary.json holds it, older keys included
        configs = sorted({str(row.config) for row in self.rows if row.config is not None})
        stack["config"] = configs[0] if len(configs) == 1 else configs or None
        return stack


def _fail(output_label: str, folder: Path, problem: str) -> ScenarioError:
    return ScenarioError(f"{output_label} ({folder}): {problem}")


def _read_summary(folder: Path, label: str) -> SweepSummary:
    path = folder / SUMMARY_FILE
    try:
        summary = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise _fail(
            label, folder, f"{SUMMARY_FILE} cannot be read ({type(exc).__name__}); rerun the sweep"
        ) from None
    if not isinstance(summary, dict):
        raise _fail(label, folder, f"{SUMMARY_FILE} is not a sweep summary (a JSON object); rerun the sweep")
    recipe = summary.get("task_recipe")
    missing = [key for key in ("scene", "seed", "task_recipe") if key not in summary]
    if not missing and isinstance(recipe, dict):
        missing = [
            f"task_recipe.{key}" for key in ("count", "min_distance_m", "clearance_m") if key not in recipe
        ]
    elif not missing:
        missing = ["task_recipe"]
    if missing:
        raise _fail(
            label, folder, f"{SUMMARY_FILE} has no '{missing[0]}'; it was not written by robot-nav sweep"
        )
    count = recipe["count"]
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        raise _fail(label, folder, f"{SUMMARY_FILE}: task_recipe.count is {count!r}, not a task count >= 1")
    try:
        return SweepSummary.from_dict(summary)
    except (KeyError, TypeError, ValueError, IndexError, ParameterError) as exc:
        raise _fail(
            label, folder, f"{SUMMARY_FILE} is not a sweep summary ({type(exc).__name__}); rerun the sweep"
        ) from None


def _count(summary: SweepSummary) -> int:
    """The task count of a summary :func:`_read_summary` checked."""
    return int(summary.task_recipe.count)  # type: ignore[union-attr, arg-type]


def _read_rows(folder: Path, label: str, count: int) -> tuple[SweepRow, ...]:
    path = folder / RESULTS_FILE
    try:
        lines = path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise _fail(
            label, folder, f"{RESULTS_FILE} cannot be read ({type(exc).__name__}); rerun the sweep"
        ) from None
    rows: dict[int, SweepRow] = {}
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            raise _fail(
                label, folder, f"{RESULTS_FILE} line {number} is not JSON; finish the sweep with --resume"
            ) from None
        index = row.get("task") if isinstance(row, dict) else None
        if isinstance(index, bool) or not isinstance(index, int) or index < 0:
            raise _fail(label, folder, f"{RESULTS_FILE} line {number} is not a sweep row (no task index)")
        missing = next((key for key in ROW_KEYS if key not in row), None)
        if missing is not None:
            raise _fail(label, folder, f"{RESULTS_FILE} line {number} (task {index}) has no '{missing}'")
        if row["outcome"] not in OUTCOMES:
            raise _fail(
                label,
                folder,
                f"{RESULTS_FILE} line {number} (task {index}) has outcome {row['outcome']!r}; "
                f"expected one of {', '.join(OUTCOMES)}",
            )
        if index in rows:
            raise _fail(
                label, folder, f"{RESULTS_FILE} holds task {index} twice (line {number}); rerun the sweep"
            )
        rows[index] = SweepRow.from_dict(row)
    absent = [index for index in range(count) if index not in rows]
    if absent:
        shown = ", ".join(map(str, absent[:5])) + (", ..." if len(absent) > 5 else "")
        raise _fail(
            label,
            folder,
            f"{RESULTS_FILE} lacks {len(absent)} of its {count} tasks ({shown}); "
            "finish the sweep with robot-nav sweep --resume",
        )
    return tuple(rows[index] for index in range(count))


def load_sweep_output(folder: str | Path, label: str = "A") -> SweepOutput:
    """Read one sweep's output folder (``results.jsonl`` and ``summary.json``, as
    ``robot-nav sweep --out`` writes them for one sweep); ``label`` names it in errors.

    Raises ScenarioError, in one line naming the folder and the fix, for a path that is
    not a folder, a folder of several sweeps (``robot-nav sweep`` of several files writes
    one subfolder each: compare one of them), a folder without the two files, a summary
    without the scene, seed and task recipe, a row that is not JSON, lacks a key of
    :data:`ROW_KEYS`, has an unknown outcome or repeats a task, and for tasks of the
    recipe's count with no row.
    """
    path = Path(folder)
    if not path.is_dir():
        raise _fail(label, path, "is not a folder; give a sweep's output folder (robot-nav sweep --out)")
    missing = [name for name in (RESULTS_FILE, SUMMARY_FILE) if not (path / name).is_file()]
    if missing:
        sweeps = sorted(sub.name for sub in path.iterdir() if (sub / RESULTS_FILE).is_file())
        if sweeps:
            shown = ", ".join(sweeps[:4]) + (", ..." if len(sweeps) > 4 else "")
            raise _fail(
                label,
                path,
                f"holds {len(sweeps)} sweeps ({shown}), not one; compare one sweep's folder, "
                f"e.g. {path / sweeps[0]}",
            )
        raise _fail(label, path, f"has no {missing[0]}; give a sweep's output folder (robot-nav sweep --out)")
    summary = _read_summary(path, label)
    rows = _read_rows(path, label, _count(summary))
    return SweepOutput(path, label, summary, rows)


def _same_scene(scene_a: str, scene_b: str) -> bool:
    """Whether two summaries name the same scene: the same path, or two files with the
    same content (the same scene in two checkouts)."""
    if scene_a == scene_b:
        return True
    path_a, path_b = Path(scene_a), Path(scene_b)
    try:
        return path_a.is_file() and path_b.is_file() and filecmp.cmp(path_a, path_b, shallow=False)
    except OSError:
        return False


def _difference(a: SweepOutput, b: SweepOutput) -> str | None:
    """What makes the tasks of ``a`` and ``b`` differ, in words, or None when they are
    the same tasks."""
    summary_a, summary_b = a.summary, b.summary
    if not _same_scene(str(summary_a.scene), str(summary_b.scene)):
        return f"the scene is {summary_a.scene} in A and {summary_b.scene} in B"
    if summary_a.seed != summary_b.seed:
        return f"the task seed is {summary_a.seed} in A and {summary_b.seed} in B"
    recipe_a, recipe_b = summary_a.task_recipe or TaskRecipe(), summary_b.task_recipe or TaskRecipe()
    if recipe_a.min_distance_m != recipe_b.min_distance_m:
        return f"tasks.min_distance is {recipe_a.min_distance_m} m in A and {recipe_b.min_distance_m} m in B"
    if recipe_a.clearance_m != recipe_b.clearance_m:
        return f"tasks.clearance is {recipe_a.clearance_m} m in A and {recipe_b.clearance_m} m in B"
    if len(a.rows) != len(b.rows):
        return f"A has {len(a.rows)} tasks and B {len(b.rows)}"
    differing: list[str] = []
    for row_a, row_b in zip(a.rows, b.rows, strict=True):
        if row_a.start != row_b.start:
            differing.append(
                f"task {row_a.task} starts at {list(row_a.start)} in A and {list(row_b.start)} in B"
            )
        elif row_a.goal != row_b.goal:
            differing.append(
                f"task {row_a.task}'s goal is {list(row_a.goal)} in A and {list(row_b.goal)} in B"
            )
    if differing:
        more = len(differing) - 1
        return differing[0] + (f" ({more} more task{'s' if more != 1 else ''} differ)" if more else "")
    return None


def check_same_tasks(a: SweepOutput, b: SweepOutput) -> None:
    """Return when ``a`` and ``b`` ran the same tasks: the same scene (path, or file
    content), task seed and task recipe, the same number of tasks and, task by task, the
    same start and goal.

    Raises ScenarioError otherwise, in one line saying the first thing that differs, e.g.
    ``A (runs/a) and B (runs/b) are not the same tasks: task 3 starts at [...] in A and
    [...] in B; run both from the same sweep file with the same --tasks and --seed``.
    """
    difference = _difference(a, b)
    if difference is not None:
        raise ScenarioError(f"{a.where} and {b.where} are not the same tasks: {difference}; {RERUN_HINT}")


def sweep_map(output: SweepOutput) -> SavedMap | None:
    """The map of the world ``output`` ran on, read from its map file (``map.npz``, which
    sweeps write since their figures stopped building worlds); None when the folder has
    none (an older sweep's output, or a sweep over many worlds): the comparison's picture
    then draws the tasks on plain axes. Raises ScenarioError for a map file that cannot be
    read."""
    path = output.folder / MAP_FILE
    if not path.is_file():
        return None
    try:
        return read_map(path)
    except ParameterError as exc:
        raise _fail(output.label, output.folder, f"{exc}; rerun the sweep") from None
