"""The picture of a paired comparison (compare.png): the arrival times of the tasks both
stacks reached, B against A, beside the map with the tasks that changed outcome, each
drawn as the two runs drove it (A's path and B's, their collision points, the people's
contacts), over the map with the obstacles it lacks in orange.

A panel is drawn only where it has something to show: no map panel when no task changed
outcome, no arrival panel when no task was reached by both (the title says so).

Drawn through matplotlib's object API (``Figure`` and ``savefig``), never pyplot, like
every figure (:mod:`robot_nav.report.colours`), from the rows and map file the sweeps
wrote (:mod:`robot_nav.sweep.compare_load`): nothing here builds a world.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle
from scipy import ndimage

from robot_nav.outcomes import Outcome
from robot_nav.records import SweepRow
from robot_nav.report.colours import (
    COLLISION_COLOUR,
    OTHER_OUTCOME_COLOUR,
    OUTCOME_COLOURS,
    UNMAPPED_COLOUR,
    CellMap,
    map_extent,
    map_image,
    save_figure,
    settle_layout,
    unmapped_cells,
)
from robot_nav.report.labels import Label, place_labels
from robot_nav.report.people import PEOPLE_COLOUR, contact_points, draw_people, people_handles, people_paths
from robot_nav.sweep.compare_markdown import difference_text
from robot_nav.sweep.compare_stats import ChangedTask, PairedComparison

PANEL_HEIGHT_IN = 4.6
"""The height of both panels in inches."""

SCATTER_COLOUR = "#1f77b4"
"""The colour of the paired arrival points."""

HIT_BOX_REACH_M = 0.6
"""An unmapped box within this distance of a collision point is outlined as the one hit."""

TITLE_CHAR_IN = 0.1
"""The width of a character of the title (11 points) in inches, with room to spare: the
figure is at least as wide as its title's longest line."""

A_PATH_COLOUR = "#4d4d4d"
"""A's driven path of a changed task (dotted); B's is in the colour of B's outcome."""


@dataclass(frozen=True, eq=False)
class DrivenTask:
    """A task that changed outcome as both runs drove it: the outcomes, start and goal,
    each run's driven path (``(N, 2)``, metres), collision points and people's contacts
    (``(K, 2)``), and the paths of the people of B's run (one ``(M, 2)`` each)."""

    changed: ChangedTask
    path_a: np.ndarray
    path_b: np.ndarray
    hits_a: np.ndarray
    hits_b: np.ndarray
    contacts_a: np.ndarray
    contacts_b: np.ndarray
    people_b: tuple[np.ndarray, ...] = ()


def _xy(values: Any) -> np.ndarray:
    array = np.asarray(values if values is not None else [], dtype=np.float64)
    return array.reshape(-1, array.shape[-1])[:, :2] if array.size else np.zeros((0, 2))


def _hits(row: SweepRow) -> np.ndarray:
    return _xy([collision.position for collision in row.collisions])


def driven_tasks(
    comparison: PairedComparison, rows_a: Sequence[SweepRow], rows_b: Sequence[SweepRow]
) -> tuple[DrivenTask, ...]:
    """The changed tasks of ``comparison`` with what A's and B's rows (each sweep's rows by
    task, as :class:`~robot_nav.sweep.compare_load.SweepOutput` holds them) recorded of
    them; a task either sweep has no row for is left out."""
    by_task_a = {row.task: row for row in rows_a}
    by_task_b = {row.task: row for row in rows_b}
    driven = []
    for task in comparison.changed_tasks:
        row_a, row_b = by_task_a.get(task.task), by_task_b.get(task.task)
        if row_a is None or row_b is None:
            continue
        driven.append(
            DrivenTask(
                changed=task,
                path_a=_xy(row_a.trajectory_xy),
                path_b=_xy(row_b.trajectory_xy),
                hits_a=_hits(row_a),
                hits_b=_hits(row_b),
                contacts_a=contact_points(row_a),
                contacts_b=contact_points(row_b),
                people_b=people_paths(row_b),
            )
        )
    return tuple(driven)


def transition_style(outcome_a: str, outcome_b: str) -> tuple[str, str]:
    """``(colour, line style)`` of a changed task's B path on the map: the colour of B's
    outcome (:data:`~robot_nav.report.colours.OUTCOME_COLOURS`), solid where A reached
    the goal (B lost the task), dashed where A did not."""
    colour = OUTCOME_COLOURS.get(outcome_b, OTHER_OUTCOME_COLOUR)
    return colour, "-" if outcome_a == Outcome.REACHED else "--"


def _arrivals_panel(ax: Axes, comparison: PairedComparison) -> None:
    arrivals = comparison.difference("arrival_time_s")
    values_a, values_b = np.asarray(arrivals.values_a), np.asarray(arrivals.values_b)
    ax.set_xlabel("A arrival time [s]")
    ax.set_ylabel("B arrival time [s]")
    ax.set_title(f"arrival time, {len(arrivals.tasks)} tasks both reached", fontsize=10)
    low = float(min(values_a.min(), values_b.min()))
    high = float(max(values_a.max(), values_b.max()))
    pad = max(0.05 * (high - low), 0.5)
    limits = (max(0.0, low - pad), high + pad)
    ax.plot(limits, limits, color="#7f7f7f", linewidth=0.9, linestyle="--", zorder=1)
    ax.scatter(values_a, values_b, s=16.0, color=SCATTER_COLOUR, alpha=0.7, edgecolors="none", zorder=2)
    ax.set_xlim(*limits)
    ax.set_ylim(*limits)
    ax.set_aspect("equal")
    faster = int(np.count_nonzero(values_b < values_a))
    ax.text(
        0.03,
        0.97,
        f"B - A: {difference_text(arrivals)} s\nB faster on {faster} of {len(values_a)}\n"
        "below the line: B faster",
        ha="left",
        va="top",
        fontsize=8,
        transform=ax.transAxes,
    )


def _task_points(changed: Sequence[ChangedTask], driven: Sequence[DrivenTask] = ()) -> np.ndarray:
    points = [task.start[:2] for task in changed] + [task.goal[:2] for task in changed]
    stacked = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    return np.vstack([stacked, *(d.path_a for d in driven), *(d.path_b for d in driven)])


def _draw_task(ax: Axes, task: DrivenTask | ChangedTask) -> Label:
    """Draw one changed task (its two paths where known, start, goal, collision points and
    contacts); returns the label numbering it, at the end of B's path (else its start)."""
    changed = task.changed if isinstance(task, DrivenTask) else task
    colour, style = transition_style(changed.outcome_a, changed.outcome_b)
    (x0, y0), (x1, y1) = changed.start[:2], changed.goal[:2]
    end = (x0, y0)
    if isinstance(task, DrivenTask):
        if len(task.path_a) >= 2:
            ax.plot(*task.path_a.T, color=A_PATH_COLOUR, linestyle=":", linewidth=1.1, zorder=3, gid="path_a")
        if len(task.path_b) >= 2:
            ax.plot(*task.path_b.T, color=colour, linestyle=style, linewidth=1.4, zorder=3, gid="path_b")
            end = (float(task.path_b[-1, 0]), float(task.path_b[-1, 1]))
        for points, marker in ((task.hits_a, "+"), (task.hits_b, "x")):
            if len(points):
                ax.scatter(*points.T, marker=marker, s=40.0, color=COLLISION_COLOUR, linewidths=1.3, zorder=5)
        for points, face in ((task.contacts_a, "none"), (task.contacts_b, PEOPLE_COLOUR)):
            if len(points):
                ax.scatter(*points.T, marker="D", s=22.0, facecolors=face, edgecolors=PEOPLE_COLOUR, zorder=5)
    ax.scatter([x0], [y0], s=28.0, marker="o", facecolors="white", edgecolors=colour, zorder=4)
    ax.scatter([x1], [y1], s=60.0, marker="*", color=colour, edgecolors="black", linewidths=0.3, zorder=4)
    return Label(str(changed.task), end[0], end[1], "black")


def _legend(
    ax: Axes,
    changed: Sequence[ChangedTask],
    driven: Sequence[DrivenTask],
    unmapped: bool,
    crowd: bool,
    hit_boxes: int = 0,
) -> None:
    counts: dict[tuple[str, str], int] = {}
    for task in changed:
        key = (task.outcome_a, task.outcome_b)
        counts[key] = counts.get(key, 0) + 1
    handles = []
    for (outcome_a, outcome_b), count in sorted(counts.items(), key=lambda item: -item[1]):
        colour, style = transition_style(outcome_a, outcome_b)
        label = f"{outcome_a} → {outcome_b} ({count})"
        handles.append(Line2D([], [], color=colour, linestyle=style, linewidth=1.5, label=label))
    if driven:
        handles.append(Line2D([], [], color=A_PATH_COLOUR, linestyle=":", linewidth=1.2, label="A's path"))
    if any(len(d.hits_a) for d in driven):
        handles.append(
            Line2D([], [], linestyle="none", marker="+", color=COLLISION_COLOUR, label="A's collision")
        )
    if any(len(d.hits_b) for d in driven):
        handles.append(
            Line2D([], [], linestyle="none", marker="x", color=COLLISION_COLOUR, label="B's collision")
        )
    contacts = [
        (label, face)
        for label, face, shown in (
            ("A's contact with a person", "none", any(len(d.contacts_a) for d in driven)),
            ("B's contact with a person", PEOPLE_COLOUR, any(len(d.contacts_b) for d in driven)),
        )
        if shown
    ]
    handles += people_handles(crowd, contacts)
    if unmapped:
        handles.append(
            Line2D(
                [], [], linestyle="none", marker="s", color=UNMAPPED_COLOUR, label="obstacle not on the map"
            )
        )
    if hit_boxes:
        style = {"marker": "s", "markerfacecolor": "none", "markeredgecolor": COLLISION_COLOUR}
        handles.append(Line2D([], [], linestyle="none", label=f"one hit ({hit_boxes})", **style))
    ax.legend(
        handles=handles,
        title="A → B (B's path)",
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        fontsize=8,
        title_fontsize=8,
        frameon=False,
    )


def _map_panel(
    ax: Axes,
    comparison: PairedComparison,
    grid: CellMap | None,
    known_grid: CellMap | None,
    driven: Sequence[DrivenTask],
) -> list[Label]:
    changed = comparison.changed_tasks
    if grid is not None:
        extent = map_extent(grid)
        ax.imshow(
            map_image(grid, known_grid), origin="lower", extent=extent, interpolation="nearest", zorder=0
        )
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
    else:
        points = _task_points(changed, driven)
        low, high = points.min(axis=0), points.max(axis=0)
        pad = np.maximum(0.1 * (high - low), 1.0)
        ax.set_xlim(low[0] - pad[0], high[0] + pad[0])
        ax.set_ylim(low[1] - pad[1], high[1] + pad[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    how = "as driven" if driven else "start o, goal *; no paths in the rows"
    ax.set_title(f"{len(changed)} tasks changed outcome ({how})", fontsize=10)
    crowd, _ = draw_people(ax, [path for task in driven for path in task.people_b])
    by_task = {task.changed.task: task for task in driven}
    labels = [_draw_task(ax, by_task.get(task.task, task)) for task in changed]
    unmapped = grid is not None and known_grid is not None and bool(unmapped_cells(grid, known_grid).any())
    hit_boxes = _outline_hit_boxes(ax, grid, known_grid, driven) if unmapped else 0
    _legend(ax, changed, driven, unmapped, crowd, hit_boxes)
    return labels


def _outline_hit_boxes(ax: Axes, grid: CellMap, known_grid: CellMap, driven: Sequence[DrivenTask]) -> int:
    """Outline (red) each unmapped box, a connected patch of the cells the map lacks,
    that lies within :data:`HIT_BOX_REACH_M` of a collision point of either run; returns
    how many were outlined."""
    hits = np.vstack([np.zeros((0, 2)), *(d.hits_a for d in driven), *(d.hits_b for d in driven)])
    if not len(hits):
        return 0
    boxes, _ = ndimage.label(unmapped_cells(grid, known_grid))
    spec = grid.spec
    outlined = 0
    for index, window in enumerate(ndimage.find_objects(boxes), start=1):
        if window is None:
            continue
        rows, cols = np.nonzero(boxes[window] == index)
        centres = spec.cells_to_world(np.column_stack([rows + window[0].start, cols + window[1].start]))
        reach = np.min(np.linalg.norm(centres[:, None, :] - hits[None, :, :], axis=-1))
        if reach > HIT_BOX_REACH_M + spec.resolution_m / np.sqrt(2.0):  # from a cell's edge
            continue
        x0 = spec.origin_x_m + window[1].start * spec.resolution_m
        y0 = spec.origin_y_m + window[0].start * spec.resolution_m
        width = (window[1].stop - window[1].start) * spec.resolution_m
        height = (window[0].stop - window[0].start) * spec.resolution_m
        margin = spec.resolution_m
        rectangle = Rectangle(
            (x0 - margin, y0 - margin), width + 2 * margin, height + 2 * margin,
            fill=False, edgecolor=COLLISION_COLOUR, linewidth=1.2, zorder=4, gid="hit_box",
        )  # fmt: skip
        ax.add_patch(rectangle)
        outlined += 1
    return outlined


def _map_width_in(comparison: PairedComparison, grid: CellMap | None, driven: Sequence[DrivenTask]) -> float:
    if grid is not None:
        aspect = grid.spec.height_m / grid.spec.width_m
    else:
        span = np.ptp(_task_points(comparison.changed_tasks, driven), axis=0) + 2.0
        aspect = float(span[1] / span[0])
    return float(np.clip(PANEL_HEIGHT_IN / max(aspect, 1e-6), 3.0, 9.0))


def comparison_figure(
    comparison: PairedComparison,
    path: str | Path,
    grid: CellMap | None = None,
    title: str = "",
    known_grid: CellMap | None = None,
    driven: Sequence[DrivenTask] = (),
) -> Path:
    """Write compare.png to ``path`` and return it: :func:`comparison_plot` of the
    arguments. Parent folders are created."""
    return save_figure(comparison_plot(comparison, grid, title, known_grid, driven), path)


def comparison_plot(
    comparison: PairedComparison,
    grid: CellMap | None = None,
    title: str = "",
    known_grid: CellMap | None = None,
    driven: Sequence[DrivenTask] = (),
) -> Figure:
    """The picture of ``comparison``: on the left the arrival times of the tasks both
    stacks reached (A on x, B on y, the line y = x: points below it are tasks B drove
    faster; the mean difference and its bootstrap interval in a corner), on the right the
    tasks that changed outcome over ``grid`` (with ``known_grid``'s obstacles the map
    lacks in orange; plain axes without a grid): each ``driven`` task's path in A (grey,
    dotted) and in B (the colour of B's outcome, solid where A had reached the goal,
    dashed where not), A's collision points ``+`` and B's ``x``, people's contacts
    (diamonds, filled in B) and B's people's paths, numbered at the end of B's path; a
    changed task without its rows' paths is its start and goal only. The legend counts
    each transition. A panel with nothing to show is left out and the title says so."""
    arrivals = bool(comparison.difference("arrival_time_s").tasks)
    changed = bool(comparison.changed_tasks)
    missing = [
        text
        for text, shown in (("no task reached by both", arrivals), ("no task changed outcome", changed))
        if not shown
    ]
    c = comparison
    heading = (title or f"{c.sweep}: B against A on {c.tasks} tasks").splitlines()
    if not title:
        heading.append(
            f"success {100 * c.success_a:.1f} % → {100 * c.success_b:.1f} %, McNemar p = {c.mcnemar_p:.3g}"
        )
    widths = ([PANEL_HEIGHT_IN] if arrivals else []) + (
        [_map_width_in(comparison, grid, driven) + 2.2] if changed else []
    )
    if widths:
        heading += ["; ".join(missing)] if missing else []
    title_in = TITLE_CHAR_IN * max(len(line) for line in heading)
    size_in = (max(sum(widths or [PANEL_HEIGHT_IN]) + 0.8, title_in), PANEL_HEIGHT_IN + 0.9)
    fig = Figure(figsize=size_in, layout="constrained")
    axes = list(np.atleast_1d(fig.subplots(1, len(widths), width_ratios=widths))) if widths else []
    if arrivals:
        _arrivals_panel(axes[0], comparison)
    labels = _map_panel(axes[-1], comparison, grid, known_grid, driven) if changed else []
    if not widths:
        ax = fig.add_subplot()
        ax.set_axis_off()
        ax.text(0.5, 0.5, "\n".join(missing), ha="center", va="center", fontsize=12, transform=ax.transAxes)
    fig.suptitle("\n".join(heading), fontsize=11)
    settle_layout(fig)
    if labels:
        place_labels(axes[-1], labels)
    return fig
