"""The paired comparison of two sweep outputs of the same tasks: stack A (the baseline)
against stack B (the change), task by task.

Reads two sweep output folders (:mod:`robot_nav.sweep.compare_load`), refuses a pair that
did not run the same tasks and computes a :class:`PairedComparison`
(:mod:`robot_nav.sweep.compare_stats`). It renders as ``compare.json``
(:meth:`PairedComparison.to_dict`), ``compare.md`` (:func:`comparison_markdown`,
:mod:`robot_nav.sweep.compare_markdown`) and ``compare.png``
(:mod:`robot_nav.sweep.compare_figures`), written by :func:`write_comparison`. Every name
of those modules stays importable from here.
"""

from __future__ import annotations

from pathlib import Path

from robot_nav.records import write_json
from robot_nav.report.colours import CellMap
from robot_nav.report.maps import SavedMap
from robot_nav.sweep.compare_figures import comparison_figure, driven_tasks
from robot_nav.sweep.compare_load import (
    RERUN_HINT,
    ROW_KEYS,
    STACK_KEYS,
    SweepOutput,
    check_same_tasks,
    load_sweep_output,
    sweep_map,
)
from robot_nav.sweep.compare_markdown import (
    COMPARE_JSON,
    COMPARE_MD,
    COMPARE_PNG,
    OUTPUT_FILES,
    changed_tasks_table,
    comparison_markdown,
    comparison_table,
    difference_text,
    transitions_table,
)
from robot_nav.sweep.compare_stats import (
    ALPHA,
    PAIRED_METRICS,
    ChangedTask,
    PairedComparison,
    PairedDifference,
    PairedMetric,
    compare_folders,
    compare_outputs,
)

__all__ = [
    "ALPHA",
    "COMPARE_JSON",
    "COMPARE_MD",
    "COMPARE_PNG",
    "OUTPUT_FILES",
    "PAIRED_METRICS",
    "RERUN_HINT",
    "ROW_KEYS",
    "STACK_KEYS",
    "ChangedTask",
    "PairedComparison",
    "PairedDifference",
    "PairedMetric",
    "SweepOutput",
    "changed_tasks_table",
    "check_same_tasks",
    "compare_folders",
    "compare_outputs",
    "comparison_markdown",
    "comparison_table",
    "difference_text",
    "load_sweep_output",
    "sweep_map",
    "transitions_table",
    "write_comparison",
]


def write_comparison(
    comparison: PairedComparison,
    out_dir: str | Path,
    grid: CellMap | SavedMap | None = None,
    outputs: tuple[SweepOutput, SweepOutput] | None = None,
) -> list[Path]:
    """Write compare.md, compare.json and compare.png (:func:`comparison_markdown`,
    :meth:`PairedComparison.to_dict`, :func:`~robot_nav.sweep.compare_figures.comparison_figure`
    over ``grid``: a map, or a sweep's map file as :func:`sweep_map` reads it, whose
    obstacles missing from the map are drawn too; the changed tasks' driven paths from
    ``outputs``, the two sweep outputs compared, when given) into ``out_dir``, created if
    missing. Returns the paths written, in :data:`OUTPUT_FILES`' order."""
    folder = Path(out_dir)
    folder.mkdir(parents=True, exist_ok=True)
    markdown_path, json_path, picture_path = (folder / name for name in OUTPUT_FILES)
    markdown_path.write_text(comparison_markdown(comparison))
    write_json(json_path, comparison.to_dict())
    driven = driven_tasks(comparison, outputs[0].rows, outputs[1].rows) if outputs is not None else ()
    if isinstance(grid, SavedMap):
        comparison_figure(comparison, picture_path, grid.grid, known_grid=grid.known_grid, driven=driven)
    else:
        comparison_figure(comparison, picture_path, grid, driven=driven)
    return [markdown_path, json_path, picture_path]
