"""compare.png draws what happened: each changed task's two driven paths, the collision
points, the people's contacts and the obstacles the map lacks, over the sweep's map file,
and only the panels that have something to show."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.collections import PathCollection
from PIL import Image

from robot_nav.report.colours import UNMAPPED_COLOUR
from robot_nav.report.maps import MAP_FILE, write_map
from robot_nav.sweep.compare import compare_outputs, load_sweep_output, sweep_map, write_comparison
from robot_nav.sweep.compare_figures import comparison_plot, driven_tasks
from tests.helpers import grid_from_rows
from tests.report.test_figure_layout import _texts_outside
from tests.sweep.outputs import sweep_row, write_output

R, C, T = "reached", "collision", "timeout"
MAP = ["......", ".#....", "......", "......", "......"]
KNOWN = ["......", ".#....", "......", "..#...", "......"]  # a box beside the collision at (2, 1)


def _detour(task: int, dy: float) -> list[list[float]]:
    """A driven path of task ``task`` that bends ``dy`` metres off the straight line."""
    row = sweep_row(task)
    (x0, y0), (x1, y1) = row["start"][:2], row["goal"]
    return [[x0, y0], [(x0 + x1) / 2, (y0 + y1) / 2 + dy], [x1, y1]]


def _pair(root: Path, outcomes_a: list[str], outcomes_b: list[str], people: bool = False) -> tuple:
    rows = {}
    for label, outcomes, dy in (("a", outcomes_a, 0.5), ("b", outcomes_b, -0.7)):
        rows[label] = []
        for task, outcome in enumerate(outcomes):
            row = sweep_row(task, outcome, arrival_s=10.0 + task)
            row["trajectory_xy"] = _detour(task, dy)
            if people:
                contacts = [{"position": [3.0, 1.5 + task], "person": "person_0"}] if label == "b" else []
                row["people"] = {
                    "contacts": contacts,
                    "names": ["person_0", "patrol_0"],
                    "paths_xy": [[[0.5, 0.5], [1.0, 1.0], [1.5, 1.5]], [[5.0, 0.5], [5.0, 3.5]]],
                }
            rows[label].append(row)
    a = load_sweep_output(write_output(root / "a", rows["a"]), "A")
    b = load_sweep_output(write_output(root / "b", rows["b"]), "B")
    return a, b, compare_outputs(a, b)


def _lines(fig, gid: str) -> list:
    return [line for ax in fig.axes for line in ax.get_lines() if line.get_gid() == gid]


def test_each_changed_task_is_drawn_as_both_runs_drove_it(tmp_path: Path) -> None:
    a, b, comparison = _pair(tmp_path, [R, R, C, R], [R, C, R, T])
    driven = driven_tasks(comparison, a.rows, b.rows)
    assert [d.changed.task for d in driven] == [1, 2, 3]
    grid, known = grid_from_rows(MAP, 1.0), grid_from_rows(KNOWN, 1.0)
    fig = comparison_plot(comparison, grid, known_grid=known, driven=driven)
    assert len(fig.axes) == 2
    paths_a, paths_b = _lines(fig, "path_a"), _lines(fig, "path_b")
    assert len(paths_a) == len(paths_b) == 3
    assert np.allclose(paths_b[0].get_xydata(), _detour(1, -0.7))
    assert np.allclose(paths_a[1].get_xydata(), _detour(2, 0.5))
    # no straight start-to-goal arrows: every line on the map bends
    assert all(len(line.get_xydata()) > 2 for line in paths_a + paths_b)
    markers = {
        tuple(np.round(offset, 3))
        for collection in fig.axes[1].collections
        if isinstance(collection, PathCollection)
        for offset in collection.get_offsets()
    }
    assert (2.0, 1.0) in markers, "the collision points are drawn"
    image = fig.axes[1].get_images()[0].get_array()
    assert np.any(np.all(np.isclose(image, UNMAPPED_COLOUR), axis=-1)), "the unmapped box is orange"
    texts = {t.get_text() for t in fig.axes[1].texts}
    assert {"1", "2", "3"} <= texts
    assert not _texts_outside(fig)
    hit = [p for p in fig.axes[1].patches if p.get_gid() == "hit_box"]
    assert len(hit) == 1, "the unmapped box beside the collision point is outlined"
    assert hit[0].get_x() < 2.5 < hit[0].get_x() + hit[0].get_width()
    legend = {t.get_text() for t in fig.axes[1].get_legend().get_texts()}
    assert {"one hit (1)", "A's path", "obstacle not on the map", "B's collision", "A's collision"} <= legend


def test_no_changed_task_leaves_no_empty_map_panel(tmp_path: Path) -> None:
    _, _, comparison = _pair(tmp_path, [R, R, C], [R, R, C])
    fig = comparison_plot(comparison, grid_from_rows(MAP, 1.0))
    assert len(fig.axes) == 1
    assert "no task changed outcome" in fig._suptitle.get_text()
    assert not _texts_outside(fig), "a one-panel figure keeps its whole title"


def test_no_task_reached_by_both_leaves_only_the_map(tmp_path: Path) -> None:
    a, b, comparison = _pair(tmp_path, [C, T], [T, C])
    fig = comparison_plot(comparison, driven=driven_tasks(comparison, a.rows, b.rows))
    assert len(fig.axes) == 1 and len(_lines(fig, "path_b")) == 2
    assert "no task reached by both" in fig._suptitle.get_text()
    assert not _texts_outside(fig)


def test_nothing_to_draw_says_so(tmp_path: Path) -> None:
    _, _, comparison = _pair(tmp_path, [C, C], [C, C])
    fig = comparison_plot(comparison)
    words = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
    assert "no task reached by both" in words and "no task changed outcome" in words


def test_contacts_and_people_paths_of_a_crowd_sweep(tmp_path: Path) -> None:
    a, b, comparison = _pair(tmp_path, [R, R], [R, C], people=True)
    fig = comparison_plot(comparison, driven=driven_tasks(comparison, a.rows, b.rows))
    ax = fig.axes[-1]
    assert any(c.get_gid() == "people" for c in ax.collections)
    legend = {t.get_text() for t in ax.get_legend().get_texts()}
    assert "B's contact with a person" in legend and "people's paths (fading: earlier)" in legend


def test_write_comparison_draws_the_paths_over_the_sweeps_map_file(tmp_path: Path) -> None:
    a, b, comparison = _pair(tmp_path, [R, R, C], [R, C, R])
    write_map(a.folder / MAP_FILE, grid_from_rows(MAP, 1.0), grid_from_rows(KNOWN, 1.0))
    written = write_comparison(comparison, tmp_path / "out", sweep_map(a), (a, b))
    with Image.open(written[2]) as image:
        assert image.format == "PNG" and image.width > 400
