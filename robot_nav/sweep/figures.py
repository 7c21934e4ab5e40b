"""Figures of sweeps: every task's trajectory over the map (one world, or small
multiples of several), and the outcomes, arrival times and SPL of the tasks.

Drawn through matplotlib's object API (:mod:`robot_nav.report.colours`), from rows and a
map read from files: nothing here builds a world.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from robot_nav.errors import ParameterError
from robot_nav.records import SweepRow, sweep_rows
from robot_nav.report.colours import (
    COLLISION_COLOUR,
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
from robot_nav.report.people import PEOPLE_COLOUR, contact_points, draw_row_people, people_handles
from robot_nav.sweep.metrics import OUTCOMES, checked_outcome

Rows = Sequence[SweepRow | Mapping[str, Any]]
"""A sweep's rows: records, or results.jsonl lines' objects."""


def _counts(rows: Sequence[SweepRow]) -> dict[str, int]:
    counts = dict.fromkeys(OUTCOMES, 0)
    for index, row in enumerate(rows):
        counts[checked_outcome(row, index)] += 1
    return counts


def _points(values: Any, width: int) -> np.ndarray:
    """(N, width) float array of the first ``width`` coordinates of each point."""
    if values is None:
        return np.zeros((0, width))
    array = np.asarray(values, dtype=np.float64)
    if array.size == 0:
        return np.zeros((0, width))
    return array.reshape(-1, array.shape[-1])[:, :width]


@dataclass(frozen=True)
class _Drawn:
    """What a trajectory panel drew besides the paths: collision points, contacts with
    people, and whether people's and patrols' paths."""

    hits: int = 0
    contacts: int = 0
    crowd: bool = False
    patrols: bool = False

    def __add__(self, other: _Drawn) -> _Drawn:
        return _Drawn(
            self.hits + other.hits,
            self.contacts + other.contacts,
            self.crowd or other.crowd,
            self.patrols or other.patrols,
        )


def _draw_trajectories(
    ax: Any,
    grid: CellMap,
    rows: Sequence[SweepRow],
    marker_size: float,
    known_grid: CellMap | None = None,
) -> tuple[_Drawn, list[Label]]:
    """Draw the map (with the obstacles it lacks, from ``known_grid``) and every row's
    trajectory (coloured by outcome), start, goal and collisions on ``ax``; returns the
    number of collision points drawn and the labels numbering the tasks that did not
    reach their goal, where they ended (placed once the layout is settled,
    :func:`~robot_nav.report.labels.place_labels`)."""
    extent = map_extent(grid)
    ax.imshow(map_image(grid, known_grid), origin="lower", extent=extent, interpolation="nearest", zorder=0)
    segments: dict[str, list[np.ndarray]] = {outcome: [] for outcome in OUTCOMES}
    starts, goals, hits, contacts = [], [], [], []
    labels: list[Label] = []
    crowd, patrols = draw_row_people(ax, rows)
    for index, row in enumerate(rows):
        outcome = checked_outcome(row, index)
        trajectory = _points(row.trajectory_xy, 2)
        if len(trajectory) >= 2:
            segments[outcome].append(trajectory)
        starts.append(_points(row.start, 2))
        goals.append(_points(row.goal, 2))
        for event in row.collisions:
            hits.append(_points(event.position, 2))
        contacts.append(contact_points(row))
        if outcome != "reached" and len(trajectory):
            end = trajectory[-1]
            text = str(row.task if row.has("task") else index)
            labels.append(Label(text, float(end[0]), float(end[1]), OUTCOME_COLOURS[outcome]))
    for outcome, lines in segments.items():
        if lines:
            collection = LineCollection(lines, colors=OUTCOME_COLOURS[outcome], linewidths=0.9, alpha=0.8)
            collection.set_zorder(2)
            ax.add_collection(collection)
    for points, style in (
        (starts, {"marker": "o", "facecolors": "none", "edgecolors": "#1f77b4", "linewidths": 0.8}),
        (goals, {"marker": "*", "c": "#e6b800", "edgecolors": "#5a4500", "linewidths": 0.4}),
        (hits, {"marker": "x", "c": COLLISION_COLOUR, "linewidths": 1.2}),
        (contacts, {"marker": "D", "c": PEOPLE_COLOUR, "edgecolors": "white", "linewidths": 0.4}),
    ):
        stacked = np.vstack(points) if points else np.zeros((0, 2))
        if len(stacked):
            ax.scatter(stacked[:, 0], stacked[:, 1], s=marker_size * 1.6, zorder=3, **style)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    stacked_contacts = sum(len(points) for points in contacts)
    return _Drawn(len(hits), stacked_contacts, crowd, patrols), labels


def _legend_handles(counts: Mapping[str, int], drawn: _Drawn, unmapped: bool = False) -> list[Line2D]:
    handles = [
        Line2D([], [], color=OUTCOME_COLOURS[o], linewidth=1.5, label=f"{o} ({counts[o]})") for o in OUTCOMES
    ]
    handles += [
        Line2D([], [], linestyle="none", marker="o", markerfacecolor="none", color="#1f77b4", label="start"),
        Line2D(
            [], [], linestyle="none", marker="*", color="#e6b800", markeredgecolor="#5a4500", label="goal"
        ),
        Line2D(
            [],
            [],
            linestyle="none",
            marker="x",
            color=COLLISION_COLOUR,
            label=f"collision point ({drawn.hits})",
        ),
    ]
    contacts = [(f"contact with a person ({drawn.contacts})", PEOPLE_COLOUR)] if drawn.contacts else []
    handles += people_handles(drawn.crowd, contacts, drawn.patrols)
    if unmapped:
        handles.append(
            Line2D(
                [], [], linestyle="none", marker="s", color=UNMAPPED_COLOUR, label="obstacle not on the map"
            )
        )
    return handles


def trajectories_figure(
    grid: CellMap,
    rows: Rows,
    path: str | Path,
    title: str = "",
    known_grid: CellMap | None = None,
) -> Path:
    """Write :func:`trajectories_plot` of the arguments as a PNG to ``path`` (parent
    folders created) and return the path. Raises ParameterError as it does."""
    return save_figure(trajectories_plot(grid, rows, title, known_grid), path)


def trajectories_plot(
    grid: CellMap,
    rows: Rows,
    title: str = "",
    known_grid: CellMap | None = None,
) -> Figure:
    """The figure of every task's driven trajectory over the map.

    The map shows occupied cells dark, inflated light grey, free white and unknown mid
    grey, and, given ``known_grid`` (the map with the obstacles it lacks, as a world's
    ``known_grid``), the cells of those obstacles orange, in metres (x right, y up,
    equal aspect). Each ``trajectory_xy`` is a thin line
    in its outcome's colour (:data:`OUTCOME_COLOURS`; one ``LineCollection`` per outcome,
    so hundreds of tasks draw quickly), the legend gives every outcome's count, each
    collision position is a red ``x``, starts are circles and goals stars, and every task
    that did not reach its goal is numbered where it ended (labels placed apart). The
    layout is settled at the saving resolution, so axis labels and the legend lie inside
    the figure. Returns the figure.

    Raises ParameterError for a row whose outcome is not one of :data:`OUTCOMES`.
    """
    rows = sweep_rows(rows)
    counts = _counts(rows)
    spec = grid.spec
    aspect = spec.height_m / spec.width_m
    width_in = 8.0
    fig = Figure(figsize=(width_in + 2.2, min(12.0, max(3.5, width_in * aspect + 0.8))), layout="constrained")
    ax = fig.add_subplot()
    drawn, labels = _draw_trajectories(ax, grid, rows, 22.0 if len(rows) <= 50 else 10.0, known_grid)
    unmapped = known_grid is not None and bool(unmapped_cells(grid, known_grid).any())
    fig.legend(
        handles=_legend_handles(counts, drawn, unmapped),
        loc="outside right upper",
        fontsize=8,
        frameon=False,
    )
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title or f"{len(rows)} tasks")
    settle_layout(fig)
    place_labels(ax, labels)
    return fig


def worlds_figure(
    panels: Sequence[tuple[str, CellMap, CellMap | None, Rows]],
    path: str | Path,
    title: str = "",
) -> Path:
    """Write :func:`worlds_plot` of ``panels`` as a PNG to ``path`` (parent folders
    created) and return the path. Raises ParameterError as it does."""
    return save_figure(worlds_plot(panels, title), path)


def worlds_plot(panels: Sequence[tuple[str, CellMap, CellMap | None, Rows]], title: str = "") -> Figure:
    """Small multiples: one panel per (label, grid, known grid or None, rows), each drawn as
    :func:`trajectories_figure` draws its one map, three to a row; the legend counts
    every panel's rows. Returns the figure.

    Raises ParameterError for no panel or a row whose outcome is not one of
    :data:`OUTCOMES`."""
    if not panels:
        raise ParameterError("a small multiple needs at least one world")
    columns = min(3, len(panels))
    rows_of_panels = math.ceil(len(panels) / columns)
    fig = Figure(figsize=(4.2 * columns + 2.0, 3.6 * rows_of_panels + 0.6), layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows_of_panels, columns, squeeze=False)).ravel()
    drawn = _Drawn()
    unmapped = False
    every_row: list[SweepRow] = []
    panel_labels: list[tuple[Any, list[Label]]] = []
    for ax, (label, grid, known_grid, panel_rows) in zip(axes, panels, strict=False):
        rows = sweep_rows(panel_rows)
        panel, labels = _draw_trajectories(ax, grid, rows, 12.0, known_grid)
        drawn += panel
        panel_labels.append((ax, labels))
        unmapped = unmapped or (known_grid is not None and bool(unmapped_cells(grid, known_grid).any()))
        reached = sum(row.reached for row in rows)
        ax.set_title(f"{label}: {reached}/{len(rows)} reached", fontsize=9)
        ax.tick_params(labelsize=7)
        every_row.extend(rows)
    for ax in axes[len(panels) :]:
        ax.set_axis_off()
    fig.legend(
        handles=_legend_handles(_counts(every_row), drawn, unmapped),
        loc="outside right upper",
        fontsize=8,
        frameon=False,
    )
    if title:
        fig.suptitle(title)
    settle_layout(fig)
    for ax, labels in panel_labels:
        place_labels(ax, labels)
    return fig


def _bins(count: int) -> int:
    return int(np.clip(round(math.sqrt(max(count, 1))), 5, 30))


def outcomes_figure(rows: Rows, path: str | Path, title: str = "") -> Path:
    """Write a PNG to ``path`` with three panels: the count of every outcome (bars in
    :data:`OUTCOME_COLOURS`), a histogram of the arrival times of the reached tasks and a
    histogram of every task's SPL over [0, 1]. Parent folders are created. Returns the
    path written.

    Raises ParameterError for a row whose outcome is not one of :data:`OUTCOMES`.
    """
    rows = sweep_rows(rows)
    counts = _counts(rows)
    arrivals_s = [float(row.arrival_time_s) for row in rows if row.reached and row.arrival_time_s is not None]
    spl_values = [float(row.spl) for row in rows if row.spl is not None]

    fig = Figure(figsize=(13.0, 4.0), layout="constrained")
    bars_ax, arrival_ax, spl_ax = fig.subplots(1, 3)
    bars = bars_ax.bar(
        list(OUTCOMES), [counts[o] for o in OUTCOMES], color=[OUTCOME_COLOURS[o] for o in OUTCOMES]
    )
    bars_ax.bar_label(bars, fontsize=8)
    bars_ax.set_ylabel("tasks")
    bars_ax.set_title("outcomes")
    bars_ax.tick_params(axis="x", labelsize=8)
    bars_ax.margins(y=0.12)

    if arrivals_s:
        arrival_ax.hist(
            arrivals_s,
            bins=_bins(len(arrivals_s)),
            color=OUTCOME_COLOURS["reached"],
            edgecolor="white",
            linewidth=0.5,
        )
    else:
        arrival_ax.text(
            0.5, 0.5, "no task reached its goal", ha="center", va="center", transform=arrival_ax.transAxes
        )
    arrival_ax.set_xlabel("arrival time [s]")
    arrival_ax.set_ylabel("reached tasks")
    arrival_ax.set_title(f"arrival time ({len(arrivals_s)} reached)")

    if spl_values:
        spl_ax.hist(spl_values, bins=20, range=(0.0, 1.0), color="#1f77b4", edgecolor="white", linewidth=0.5)
        spl_ax.axvline(float(np.mean(spl_values)), color="black", linewidth=1.0, linestyle="--")
    spl_ax.set_xlim(0.0, 1.0)
    spl_ax.set_xlabel("SPL")
    spl_ax.set_ylabel("tasks")
    spl_ax.set_title(f"SPL (mean {np.mean(spl_values):.3f})" if spl_values else "SPL")

    if title:
        fig.suptitle(title)
    return save_figure(fig, path)
