"""Sweeps among people draw their people: the rows keep each moving body's path, and
trajectories.png draws the crowd's and the patrols' paths (fading) and the contacts."""

from __future__ import annotations

import numpy as np

from robot_nav.people.bodies import PATROL_PREFIX
from robot_nav.report import people as report_people
from robot_nav.report.people import contact_points, people_paths
from robot_nav.sim.log import PEOPLE_PATH_SPACING_S, people_paths_xy
from robot_nav.sweep.figures import trajectories_plot
from tests.report.test_figure_layout import _grid, _rows, _texts_outside


def _crowd_rows() -> list[dict]:
    rows = _rows(4)
    for row in rows:
        row["people"] = {
            "contacts": [{"position": [3.0, 3.0], "person": "person_0"}] if row["task"] == 1 else [],
            "names": ["person_0", "patrol_0"],
            "paths_xy": [[[1.0, 1.0], [2.0, 1.5], [3.0, 2.0]], [[6.0, 1.0], [6.0, 5.0], [6.0, 1.0]]],
        }
    return rows


def test_people_paths_keep_one_position_per_spacing_and_the_last() -> None:
    times = np.arange(0.0, 2.05, 0.05)
    xy = np.stack([np.column_stack([times, times * 0 + k]) for k in range(3)], axis=1)  # (T, 3, 2)
    paths = people_paths_xy(times, xy)
    assert len(paths) == 3
    expected = int(np.floor(times[-1] / PEOPLE_PATH_SPACING_S)) + 1
    assert len(paths[0]) in (expected, expected + 1)
    assert paths[2][0] == [0.0, 2.0] and paths[0][-1] == [round(times[-1], 2), 0.0]
    assert people_paths_xy(np.zeros(0), np.zeros((0, 2, 2))) == [[], []]


def test_rows_give_their_people_paths_and_contacts() -> None:
    row = _crowd_rows()[1]
    paths = people_paths(row)
    assert len(paths) == 2 and paths[0].shape == (3, 2)
    assert np.allclose(contact_points(row), [[3.0, 3.0]])
    assert people_paths({"people": None}) == () and len(contact_points({})) == 0
    assert report_people.PATROL_PREFIX == PATROL_PREFIX


def test_trajectories_draw_the_people_the_patrols_and_the_contacts() -> None:
    grid, known = _grid()
    fig = trajectories_plot(grid, _crowd_rows(), "crowd", known)
    ax = fig.axes[0]
    people = [c for c in ax.collections if c.get_gid() == "people"]
    assert len(people) == 1 and len(people[0].get_segments()) == 4 * (2 + 2)
    alphas = people[0].get_colors()[:2, 3]
    assert alphas[0] < alphas[1], "a path fades towards its start"
    legend = {t.get_text() for t in fig.legends[0].get_texts()}
    assert {"people's paths (fading: earlier)", "patrols' paths", "contact with a person (1)"} <= legend
    assert not _texts_outside(fig)


def test_rows_without_people_draw_no_people() -> None:
    grid, known = _grid()
    fig = trajectories_plot(grid, _rows(3), "", known)
    assert not [c for c in fig.axes[0].collections if c.get_gid() == "people"]
    legend = {t.get_text() for t in fig.legends[0].get_texts()}
    assert not any("people" in text or "person" in text for text in legend)
