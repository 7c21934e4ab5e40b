"""The picture of a paired comparison (compare.png): the arrival times of the tasks both
stacks reached, B against A, beside the map with the tasks that changed outcome.

Drawn through matplotlib's object API (``Figure`` and ``savefig``), never pyplot, like
every figure (:mod:`robot_nav.report.colours`).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from robot_nav.outcomes import Outcome
from robot_nav.report.colours import OTHER_OUTCOME_COLOUR, OUTCOME_COLOURS, CellMap, map_image, save_figure
from robot_nav.sweep.compare_markdown import difference_text
from robot_nav.sweep.compare_stats import ChangedTask, PairedComparison

PANEL_HEIGHT_IN = 4.6
"""The height of both panels in inches."""

SCATTER_COLOUR = "#1f77b4"
"""The colour of the paired arrival points."""


def transition_style(outcome_a: str, outcome_b: str) -> tuple[str, str]:
    """``(colour, line style)`` of a changed task on the map: the colour of B's outcome
    (:data:`~robot_nav.report.colours.OUTCOME_COLOURS`), solid where A reached the goal (B
    lost the task), dashed where A did not."""
    colour = OUTCOME_COLOURS.get(outcome_b, OTHER_OUTCOME_COLOUR)
    return colour, "-" if outcome_a == Outcome.REACHED else "--"


def _arrivals_panel(ax: Axes, comparison: PairedComparison) -> None:
    arrivals = comparison.difference("arrival_time_s")
    ax.set_xlabel("A arrival time [s]")
    ax.set_ylabel("B arrival time [s]")
    ax.set_title(f"arrival time, {len(arrivals.tasks)} tasks both reached", fontsize=10)
    if not arrivals.tasks:
        ax.text(0.5, 0.5, "no task reached by both", ha="center", va="center", transform=ax.transAxes)
        return
    values_a, values_b = np.asarray(arrivals.values_a), np.asarray(arrivals.values_b)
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


def _task_points(changed: Sequence[ChangedTask]) -> np.ndarray:
    points = [task.start[:2] for task in changed] + [task.goal[:2] for task in changed]
    return np.asarray(points, dtype=np.float64).reshape(-1, 2)


def _map_panel(ax: Axes, comparison: PairedComparison, grid: CellMap | None) -> None:
    changed = comparison.changed_tasks
    if grid is not None:
        spec = grid.spec
        extent = (
            spec.origin_x_m,
            spec.origin_x_m + spec.width_m,
            spec.origin_y_m,
            spec.origin_y_m + spec.height_m,
        )
        ax.imshow(map_image(grid), origin="lower", extent=extent, interpolation="nearest", zorder=0)
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
    elif changed:
        points = _task_points(changed)
        low, high = points.min(axis=0), points.max(axis=0)
        pad = np.maximum(0.1 * (high - low), 1.0)
        ax.set_xlim(low[0] - pad[0], high[0] + pad[0])
        ax.set_ylim(low[1] - pad[1], high[1] + pad[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{len(changed)} tasks changed outcome (start o, goal *)", fontsize=10)
    if not changed:
        ax.text(0.5, 0.5, "no task changed outcome", ha="center", va="center", transform=ax.transAxes)
        return

    counts: dict[tuple[str, str], int] = {}
    for task in changed:
        key = (task.outcome_a, task.outcome_b)
        counts[key] = counts.get(key, 0) + 1
        colour, style = transition_style(*key)
        (x0, y0), (x1, y1) = task.start[:2], task.goal[:2]
        ax.annotate(
            "",
            xy=(x1, y1),
            xytext=(x0, y0),
            arrowprops={"arrowstyle": "-|>", "color": colour, "linestyle": style, "linewidth": 1.3},
            zorder=3,
        )
        ax.scatter([x0], [y0], s=28.0, marker="o", facecolors="white", edgecolors=colour, zorder=4)
        ax.scatter([x1], [y1], s=60.0, marker="*", color=colour, edgecolors="black", linewidths=0.3, zorder=4)
        ax.annotate(
            str(task.task),
            (x0, y0),
            xytext=(3, 3),
            textcoords="offset points",
            fontsize=7,
            color="black",
            zorder=5,
        )
    handles = []
    for (outcome_a, outcome_b), count in sorted(counts.items(), key=lambda item: -item[1]):
        colour, style = transition_style(outcome_a, outcome_b)
        handles.append(
            Line2D(
                [],
                [],
                color=colour,
                linestyle=style,
                linewidth=1.5,
                label=f"{outcome_a} → {outcome_b} ({count})",
            )
        )
    ax.legend(
        handles=handles,
        title="A → B",
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        fontsize=8,
        title_fontsize=8,
        frameon=False,
    )


def _map_width_in(comparison: PairedComparison, grid: CellMap | None) -> float:
    if grid is not None:
        aspect = grid.spec.height_m / grid.spec.width_m
    elif comparison.changed_tasks:
        span = np.ptp(_task_points(comparison.changed_tasks), axis=0) + 2.0
        aspect = float(span[1] / span[0])
    else:
        aspect = 1.0
    return float(np.clip(PANEL_HEIGHT_IN / max(aspect, 1e-6), 3.0, 9.0))


def comparison_figure(
    comparison: PairedComparison, path: str | Path, grid: CellMap | None = None, title: str = ""
) -> Path:
    """Write compare.png to ``path``: on the left the arrival times of the tasks both
    stacks reached (A on x, B on y, the line y = x: points below it are tasks B drove
    faster; the mean difference and its bootstrap interval in a corner), on the right the
    tasks that changed outcome, each an arrow from its start to its goal in the colour of
    B's outcome (solid where A had reached the goal, dashed where it had not; the legend
    counts each transition) over ``grid`` drawn as the sweep's trajectory map is, or on
    plain axes without a grid. Parent folders are created. Returns the path written."""
    map_width_in = _map_width_in(comparison, grid)
    legend_in = 2.0 if comparison.changed_tasks else 0.3
    fig = Figure(
        figsize=(PANEL_HEIGHT_IN + map_width_in + legend_in + 0.8, PANEL_HEIGHT_IN + 0.9),
        layout="constrained",
    )
    arrivals_ax, map_ax = fig.subplots(1, 2, width_ratios=(PANEL_HEIGHT_IN, map_width_in + legend_in))
    _arrivals_panel(arrivals_ax, comparison)
    _map_panel(map_ax, comparison, grid)
    c = comparison
    fig.suptitle(
        title
        or f"{c.sweep}: B against A on {c.tasks} tasks; success {100 * c.success_a:.1f} % → "
        f"{100 * c.success_b:.1f} %, McNemar p = {c.mcnemar_p:.3g}",
        fontsize=11,
    )
    return save_figure(fig, path)
