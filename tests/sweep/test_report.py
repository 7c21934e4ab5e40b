import numpy as np
import pytest
from PIL import Image

from robot_nav.errors import ParameterError
from robot_nav.sweep.metrics import OUTCOMES
from robot_nav.sweep.report import (
    OUTCOME_COLOURS,
    outcomes_figure,
    summary_table,
    sweeps_table,
    trajectories_figure,
    unmapped_cells,
)
from tests.helpers import grid_from_rows

SUMMARY = {
    "tasks": 200,
    "outcomes": {"reached": 195, "collision": 3, "timeout": 1, "no_path": 1, "error": 0},
    "success_rate": 0.975,
    "success_ci95": [0.94275, 0.98935],
    "collision_rate": 0.015,
    "collided_tasks": 3,
    "spl_mean": 0.9123,
    "arrival_time_s": {"mean": 12.345, "median": 11.8, "p95": 20.125},
    "navigation": {"replans_mean": 2.5, "recoveries": 4, "tasks_with_recoveries": 3},
    "wall_time_s": 12.34,
    "episodes_per_s": 16.21,
    "workers": 8,
    "backend": "process",
    "seed": 7,
    "expect": {"min_success": 0.95, "max_collisions": 2},
    "expect_met": False,
}


def task_row(outcome, trajectory, collisions=(), arrival_s=None, spl_value=0.0):
    return {
        "task": 0,
        "seed": 0,
        "scenario": "tiny",
        "start": [*trajectory[0], 0.0],
        "goal": list(trajectory[-1]),
        "outcome": outcome,
        "arrival_time_s": arrival_s,
        "sim_time_s": 5.0,
        "wall_time_s": 0.1,
        "collisions": [
            {
                "time_s": 1.0,
                "position": list(p),
                "robot_geom": "base",
                "other_geom": "wall",
                "other_body": "world",
                "penetration_m": 0.001,
            }
            for p in collisions
        ],
        "distance_travelled_m": 5.0,
        "shortest_path_m": 5.0,
        "spl": spl_value,
        "path_ratio": 1.0 if outcome == "reached" else None,
        "min_clearance_m": 0.5,
        "plan": None,
        "error": None,
        "trajectory_xy": [list(p) for p in trajectory],
    }


# ---------------------------------------------------------------------------- tables


def test_summary_table_holds_the_numbers():
    table = summary_table("office_200", SUMMARY)
    lines = table.splitlines()
    assert all(line.startswith("|") and line.endswith("|") for line in lines)
    assert set(lines[1]) <= {"|", "-", ":"}
    assert "office_200" in table
    assert "200" in table
    assert "97.5 % [94.3, 98.9]" in table
    for outcome, count in SUMMARY["outcomes"].items():
        assert any(outcome in line and line.rstrip(" |").endswith(str(count)) for line in lines)
    assert "1.5 % (3 tasks)" in table
    assert "0.912" in table
    assert "12.35 / 11.80 / 20.12 s" in table or "12.35 / 11.80 / 20.13 s" in table
    assert "16.21" in table
    assert "12.3 s" in table
    assert "process" in table
    assert "8" in table
    assert "success ≥ 95.0 %" in table
    assert "≤ 2" in table
    assert "NO" in table


def test_summary_table_without_expectation_or_arrivals():
    summary = dict(SUMMARY, expect=None, expect_met=True)
    summary["arrival_time_s"] = {"mean": None, "median": None, "p95": None}
    table = summary_table("s", summary)
    assert "expectation" not in table
    assert "– / – / – s" in table


def test_summary_table_escapes_pipes():
    table = summary_table("a|b", SUMMARY)
    assert "a\\|b" in table


def test_sweeps_table_one_row_per_sweep():
    other = dict(
        SUMMARY, expect=None, tasks=10, success_rate=1.0, success_ci95=[0.7225, 1.0], navigation=None
    )
    table = sweeps_table([("first", SUMMARY), ("second", other)])
    lines = table.splitlines()
    assert len(lines) == 4
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    assert header == [
        "sweep",
        "tasks",
        "success %",
        "CI95",
        "collisions",
        "timeouts",
        "no_path",
        "SPL",
        "arrival median s",
        "replans/task",
        "recoveries",
        "eps/s",
        "expect met",
    ]
    first = [c.strip() for c in lines[2].strip("|").split("|")]
    assert first == [
        "first",
        "200",
        "97.5",
        "[94.3, 98.9]",
        "3",
        "1",
        "1",
        "0.912",
        "11.80",
        "2.5",
        "4",
        "16.21",
        "NO",
    ]
    second = [c.strip() for c in lines[3].strip("|").split("|")]
    assert second[:4] == ["second", "10", "100.0", "[72.2, 100.0]"] or second[:4] == [
        "second",
        "10",
        "100.0",
        "[72.3, 100.0]",
    ]
    assert second[-1] == "–"


# ---------------------------------------------------------------------------- figures


@pytest.fixture
def tiny_grid():
    # 12 x 8 cells of 0.5 m: a wall across the middle with a gap, some unknown cells
    rows = [
        "????........",
        "............",
        "............",
        "#####...####",
        "............",
        "............",
        "............",
        "............",
    ]
    return grid_from_rows(rows, resolution_m=0.5, radius_m=0.5)


def load_png(path):
    assert path.is_file() and path.stat().st_size > 0
    with Image.open(path) as image:
        assert image.format == "PNG"
        assert image.width > 0 and image.height > 0
        return np.asarray(image.convert("RGB")).astype(np.int64)


def pixels_near(image, hex_colour, tolerance=60):
    rgb = np.array([int(hex_colour[i : i + 2], 16) for i in (1, 3, 5)])
    return int((np.abs(image - rgb).sum(axis=2) < tolerance).sum())


def dominated_by(image, channel, margin=40):
    """Pixels whose ``channel`` (0 red, 1 green) exceeds both others by ``margin``: lines
    drawn half-transparent over the map keep their hue, not their exact colour."""
    others = np.delete(image, channel, axis=2).max(axis=2)
    return int((image[:, :, channel] - others > margin).sum())


def test_trajectories_figure_draws_the_tasks(tmp_path, tiny_grid):
    rows = [
        task_row("reached", [(0.5, 0.5), (3.0, 1.0), (3.0, 3.5), (5.5, 3.5)], arrival_s=4.0, spl_value=0.9),
        task_row("collision", [(0.5, 1.0), (1.5, 1.5), (2.0, 1.9)], collisions=[(2.0, 1.9)]),
    ]
    drawn = load_png(trajectories_figure(tiny_grid, rows, tmp_path / "drawn.png", "tiny"))
    empty = load_png(trajectories_figure(tiny_grid, [], tmp_path / "empty.png", "tiny"))
    assert drawn.shape == empty.shape
    assert not np.array_equal(drawn, empty)
    # the legend has a swatch of every colour either way; the lines and markers add more
    assert dominated_by(drawn, 1) > dominated_by(empty, 1) + 200
    assert dominated_by(drawn, 0) > dominated_by(empty, 0) + 100
    # the map is there: dark occupied, light grey inflated and mid grey unknown cells
    assert pixels_near(empty, "#262626", 20) > 100
    assert pixels_near(empty, "#d9d9d9", 20) > 100
    assert pixels_near(empty, "#8c8c8c", 20) > 100


def test_trajectories_figure_draws_the_obstacles_the_map_lacks(tmp_path, tiny_grid):
    """Given the known grid, the cells of the unmapped boxes are orange (and only then):
    a detour round a box reads as one."""
    rows = [
        "????........",
        "............",
        "............",
        "#####...####",
        "............",
        "......##....",
        "......##....",
        "............",
    ]
    known = grid_from_rows(rows, resolution_m=0.5, radius_m=0.5)
    plain = load_png(trajectories_figure(tiny_grid, [], tmp_path / "plain.png", "tiny"))
    same = load_png(trajectories_figure(tiny_grid, [], tmp_path / "same.png", "tiny", tiny_grid))
    boxed = load_png(trajectories_figure(tiny_grid, [], tmp_path / "boxed.png", "tiny", known))
    orange = "#ed8c26"
    assert pixels_near(plain, orange, 30) == 0
    assert np.array_equal(plain, same)
    # four cells of 0.5 m, tens of pixels each, plus the legend's swatch
    assert pixels_near(boxed, orange, 30) > 400
    assert not unmapped_cells(tiny_grid, tiny_grid).any()
    assert unmapped_cells(tiny_grid, known).sum() == 4


def test_unmapped_cells_need_grids_of_one_shape(tiny_grid):
    other = grid_from_rows(["...", "..."], resolution_m=0.5, radius_m=0.5)
    with pytest.raises(ParameterError, match="known grid"):
        unmapped_cells(tiny_grid, other)


def test_trajectories_figure_many_tasks(tmp_path, tiny_grid):
    rng = np.random.default_rng(0)
    rows = []
    for index in range(200):
        outcome = OUTCOMES[index % len(OUTCOMES)]
        walk = np.cumsum(rng.normal(0.0, 0.05, size=(300, 2)), axis=0) + 3.0
        hits = [tuple(walk[-1])] if outcome == "collision" else []
        rows.append(task_row(outcome, [tuple(p) for p in walk], collisions=hits))
    load_png(trajectories_figure(tiny_grid, rows, tmp_path / "sub" / "many.png", "200 tasks"))


def test_trajectories_figure_unknown_outcome_raises(tmp_path, tiny_grid):
    with pytest.raises(ParameterError):
        trajectories_figure(tiny_grid, [task_row("lost", [(0.5, 0.5), (1.0, 1.0)])], tmp_path / "x.png", "")


def test_outcomes_figure(tmp_path):
    rows = [
        task_row("reached", [(0.0, 0.0), (1.0, 1.0)], arrival_s=3.0 + i, spl_value=0.8 + 0.01 * i)
        for i in range(10)
    ]
    rows += [task_row("timeout", [(0.0, 0.0), (1.0, 0.0)]), task_row("no_path", [(0.0, 0.0)])]
    image = load_png(outcomes_figure(rows, tmp_path / "outcomes.png", "outcomes"))
    assert pixels_near(image, OUTCOME_COLOURS["reached"]) > 100
    assert pixels_near(image, OUTCOME_COLOURS["timeout"]) > 20
    # no reached task: the arrival panel says so instead of failing
    load_png(outcomes_figure(rows[10:], tmp_path / "none_reached.png", "none"))
    load_png(outcomes_figure([], tmp_path / "empty.png", ""))


def test_reports_draw_the_map_the_sweep_saved_without_building_a_world(tmp_path, tiny_grid):
    from robot_nav.records import sweep_rows
    from robot_nav.report.maps import MAP_FILE, world_map_path, write_map
    from robot_nav.sweep.output import write_reports

    rows = sweep_rows(
        [task_row("reached", [(0.5, 0.5), (3.0, 1.0), (5.5, 3.5)], arrival_s=4.0, spl_value=0.9)]
    )
    summary = {**SUMMARY, "tasks": 1}
    write_reports("tiny", rows, summary, tmp_path)
    assert not (tmp_path / "trajectories.png").exists()  # no map file: no map to draw on
    assert (tmp_path / "summary.json").is_file() and (tmp_path / "outcomes.png").is_file()
    write_map(tmp_path / MAP_FILE, tiny_grid, tiny_grid)
    write_reports("tiny", rows, summary, tmp_path)
    assert pixels_near(load_png(tmp_path / "trajectories.png"), "#262626") > 0  # the wall's dark cells
    many = tmp_path / "many"
    write_map(world_map_path(many, 1), tiny_grid, tiny_grid)
    world_rows = [row.with_keys(world=1) for row in rows]
    write_reports("many", world_rows, {**summary, "world_count": 2, "worst_worlds": [1]}, many, world_count=2)
    load_png(many / "trajectories.png")
