"""Sweep figures show everything they draw: no text off the figure at any number of
tasks, and the numbers of the failed tasks placed apart."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.text import Annotation, Text
from matplotlib.transforms import Bbox

from robot_nav.grid.occupancy import CellClass, GridSpec
from robot_nav.report.colours import settle_layout
from robot_nav.report.labels import Label, place_labels
from robot_nav.report.maps import MapLayer
from robot_nav.sweep.figures import trajectories_plot, worlds_plot


def _grid(rows: int = 60, cols: int = 75) -> tuple[MapLayer, MapLayer]:
    spec = GridSpec(rows, cols, 0.2, -1.5, -1.5)
    classes = np.full(spec.shape, CellClass.FREE, dtype=np.uint8)
    classes[0, :] = classes[-1, :] = classes[:, 0] = classes[:, -1] = CellClass.OCCUPIED
    known = classes.copy()
    known[20:25, 30:35] = CellClass.OCCUPIED
    return MapLayer(spec, classes), MapLayer(spec, known)


def _rows(count: int) -> list[dict]:
    """``count`` tasks, every fifth failing, the failures ending at one point."""
    rng = np.random.default_rng(3)
    rows = []
    for task in range(count):
        start, goal = rng.uniform(0.5, 10.0, 2), rng.uniform(0.5, 10.0, 2)
        failed = task % 5 == 1
        end = np.array([4.0, 4.0]) if failed else goal
        line = np.linspace(start, end, 12).round(3).tolist()
        rows.append(
            {
                "task": task,
                "start": [*start, 0.0],
                "goal": list(goal),
                "outcome": ("collision" if task % 2 else "timeout") if failed else "reached",
                "collisions": [{"time_s": 3.0, "position": end.tolist()}] if failed and task % 2 else [],
                "trajectory_xy": line,
                "arrival_time_s": None if failed else 10.0,
                "spl": 0.0 if failed else 0.9,
            }
        )
    return rows


def _texts_outside(fig: Figure) -> list[str]:
    """What of ``fig`` lies off it: "tight bbox" when what is drawn reaches past the
    figure's edge, and the texts (labels, titles, legend entries, task numbers) that do."""
    settle_layout(fig)
    renderer = fig.canvas.get_renderer()
    frame = fig.bbox
    drawn = fig.get_tightbbox(renderer)  # inches
    width_in, height_in = fig.get_size_inches()
    outside = []
    if drawn.x0 < -0.01 or drawn.y0 < -0.01 or drawn.x1 > width_in + 0.01 or drawn.y1 > height_in + 0.01:
        outside.append("tight bbox")
    ticks = {id(t) for ax in fig.axes for t in ax.get_xticklabels() + ax.get_yticklabels()}
    for text in fig.findobj(Text):
        if not text.get_visible() or not text.get_text() or id(text) in ticks:
            continue
        box = text.get_window_extent(renderer)
        off = box.x0 < frame.x0 - 0.5 or box.y0 < frame.y0 - 0.5
        if off or box.x1 > frame.x1 + 0.5 or box.y1 > frame.y1 + 0.5:
            outside.append(text.get_text())
    return outside


@pytest.mark.parametrize("count", [1, 40, pytest.param(200, marks=pytest.mark.slow)])
def test_the_trajectory_figure_keeps_every_text_inside_at_any_number_of_tasks(count: int) -> None:
    grid, known = _grid()
    fig = trajectories_plot(grid, _rows(count), "a sweep: trajectories", known)
    assert not _texts_outside(fig)
    assert any(t.get_text() == "obstacle not on the map" for t in fig.findobj(Text))


@pytest.mark.parametrize("shape", [(40, 160), (160, 40)])
def test_wide_and_tall_maps_keep_their_axis_labels_and_legend(shape: tuple[int, int]) -> None:
    grid, known = _grid(*shape)
    assert not _texts_outside(trajectories_plot(grid, _rows(40), "", known))


def test_small_multiples_keep_every_text_inside() -> None:
    grid, known = _grid(30, 40)
    panels = [(f"world {i}", grid, known, _rows(6)) for i in range(4)]
    assert not _texts_outside(worlds_plot(panels, "worst worlds"))


def _text_box(text: Text, renderer) -> Bbox:
    """The box of a label's text alone (an annotation's own extent takes in its leader)."""
    if isinstance(text, Annotation):
        text.update_positions(renderer)
    return Text.get_window_extent(text, renderer)


def _overlapping(boxes: list) -> list[tuple[int, int]]:
    return [
        (i, j) for i in range(len(boxes)) for j in range(i + 1, len(boxes)) if boxes[i].overlaps(boxes[j])
    ]


def test_failure_labels_ending_at_one_point_do_not_overlap() -> None:
    grid, known = _grid()
    rows = _rows(40)
    fig = trajectories_plot(grid, rows, "", known)
    renderer = fig.canvas.get_renderer()
    failed = {str(r["task"]) for r in rows if r["outcome"] != "reached"}
    ax = fig.axes[0]
    labels = [t for t in ax.texts if t.get_text() in failed]
    assert len(labels) == len(failed) == 8
    boxes = [_text_box(t, renderer) for t in labels]
    assert not _overlapping(boxes)
    frame = ax.get_window_extent(renderer)
    assert all(frame.x0 <= b.x0 and b.x1 <= frame.x1 and frame.y0 <= b.y0 and b.y1 <= frame.y1 for b in boxes)


def test_labels_are_placed_apart_and_far_ones_get_a_leader_line() -> None:
    fig = Figure(figsize=(4, 4), layout="constrained")
    ax = fig.add_subplot()
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 10)
    settle_layout(fig)
    annotations = place_labels(ax, [Label(str(100 + i), 5.0, 5.0, "red") for i in range(12)])
    renderer = fig.canvas.get_renderer()
    assert not _overlapping([_text_box(a, renderer) for a in annotations])
    assert annotations[0].arrow_patch is None
    assert any(a.arrow_patch is not None for a in annotations[1:])
