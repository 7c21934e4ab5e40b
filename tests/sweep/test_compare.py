"""robot_nav.sweep.compare: two sweep outputs of the same tasks, paired task by task, on
hand-made rows."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.report.maps import MAP_FILE, write_map
from robot_nav.sweep.compare import (
    OUTPUT_FILES,
    PAIRED_METRICS,
    RERUN_HINT,
    PairedDifference,
    compare_folders,
    comparison_markdown,
    difference_text,
    load_sweep_output,
    sweep_map,
    write_comparison,
)
from robot_nav.sweep.compare_figures import comparison_figure, transition_style
from robot_nav.sweep.metrics import wilson_interval
from robot_nav.sweep.paired import BootstrapInterval
from robot_nav.sweep.report import OUTCOME_COLOURS
from tests.helpers import grid_from_rows
from tests.sweep.outputs import outputs, summary_of, sweep_row, write_output

R, C, T = "reached", "collision", "timeout"
OUTCOMES_A = [R, R, R, R, R, C]
OUTCOMES_B = [R, C, C, T, R, R]


def test_paired_figures_of_hand_made_rows(tmp_path: Path) -> None:
    comparison = compare_folders(*outputs(tmp_path, OUTCOMES_A, OUTCOMES_B))
    assert comparison.tasks == 6
    assert (comparison.reached_a, comparison.reached_b) == (5, 3)
    assert comparison.success_a == pytest.approx(5 / 6) and comparison.success_b == pytest.approx(3 / 6)
    assert comparison.success_a_ci95 == wilson_interval(5, 6)
    assert comparison.success_b_ci95 == wilson_interval(3, 6)
    # reached by A only: tasks 1, 2, 3; by B only: task 5 -> p = 2 (1 + 4) / 16
    assert (comparison.only_a_reached, comparison.only_b_reached) == (3, 1)
    assert comparison.mcnemar_p == pytest.approx(0.625)
    transitions = comparison.transitions
    assert transitions.count(R, R) == 2 and transitions.count(R, C) == 2
    assert transitions.count(R, T) == 1 and transitions.count(C, R) == 1 and transitions.tasks == 6
    assert [(t.task, t.outcome_a, t.outcome_b) for t in comparison.changed_tasks] == [
        (1, R, C),
        (2, R, C),
        (3, R, T),
        (5, C, R),
    ]
    assert comparison.changed_tasks[0].start == (2.0, 0.5, 0.25) and comparison.changed_tasks[0].goal == (
        4.0,
        2.5,
    )
    # tasks 0 and 4 reached by both: B arrives 2 s sooner on paths 0.5 m longer, every time
    arrival = comparison.difference("arrival_time_s")
    assert arrival.tasks == (0, 4) and arrival.values_a == (10.0, 14.0) and arrival.values_b == (8.0, 12.0)
    assert arrival.interval is not None
    assert (arrival.interval.lower, arrival.interval.mean, arrival.interval.upper) == (-2.0, -2.0, -2.0)
    path = comparison.difference("path_length_m").interval
    assert path is not None and path.lower == path.mean == path.upper == pytest.approx(0.5)
    spl = comparison.difference("spl")
    assert spl.mean_a == pytest.approx(0.8) and spl.mean_b == pytest.approx(4 / 5.5)
    assert spl.interval is not None and spl.interval.mean == pytest.approx(4 / 5.5 - 0.8)
    assert not comparison.b_significantly_worse and not comparison.b_significantly_better
    with pytest.raises(ParameterError, match="no paired difference 'speed'"):
        comparison.difference("speed")


def test_b_significantly_worse_needs_a_small_p_and_a_lower_success(tmp_path: Path) -> None:
    worse = compare_folders(*outputs(tmp_path / "worse", [R] * 6, [C] * 6))
    assert worse.mcnemar_p == pytest.approx(2 / 64)
    assert worse.b_significantly_worse and not worse.b_significantly_better
    assert "significantly worse" in worse.verdict
    assert not compare_folders(
        *outputs(tmp_path / "worse", [R] * 6, [C] * 6), alpha=0.01
    ).b_significantly_worse
    better = compare_folders(*outputs(tmp_path / "better", [C] * 6, [R] * 6))
    assert better.b_significantly_better and not better.b_significantly_worse
    five = compare_folders(*outputs(tmp_path / "five", [R] * 5, [C] * 5))  # p = 0.0625
    assert five.mcnemar_p == pytest.approx(0.0625) and not five.b_significantly_worse
    assert five.difference("arrival_time_s").interval is None


@pytest.mark.parametrize("alpha", [0.0, 1.0, -0.1, 2.0])
def test_alpha_outside_zero_one_is_refused(tmp_path: Path, alpha: float) -> None:
    with pytest.raises(ParameterError, match="alpha"):
        compare_folders(*outputs(tmp_path, [R], [R]), alpha=alpha)


def _refusal(tmp_path: Path) -> str:
    with pytest.raises(ScenarioError) as caught:
        compare_folders(tmp_path / "a", tmp_path / "b")
    message = str(caught.value)
    assert "\n" not in message
    assert message.startswith(f"A ({tmp_path / 'a'}) and B ({tmp_path / 'b'}) are not the same tasks: ")
    assert message.endswith(RERUN_HINT)
    return message


def test_another_seed_is_refused(tmp_path: Path) -> None:
    write_output(tmp_path / "a", [sweep_row(i) for i in range(3)])
    write_output(tmp_path / "b", [sweep_row(i, seed=2) for i in range(3)], seed=2)
    assert "the task seed is 1 in A and 2 in B" in _refusal(tmp_path)


def test_another_start_is_refused(tmp_path: Path) -> None:
    rows = [sweep_row(i) for i in range(5)]
    write_output(tmp_path / "a", rows)
    moved = [dict(row) for row in rows]
    moved[3]["start"] = [9.0, 9.0, 0.0]
    moved[4]["start"] = [8.0, 8.0, 0.0]
    write_output(tmp_path / "b", moved)
    message = _refusal(tmp_path)
    assert "task 3 starts at [4.0, 0.5, 0.75] in A and [9.0, 9.0, 0.0] in B (1 more task differ)" in message


def test_another_goal_is_refused(tmp_path: Path) -> None:
    rows = [sweep_row(i) for i in range(2)]
    write_output(tmp_path / "a", rows)
    write_output(tmp_path / "b", [rows[0], {**rows[1], "goal": [1.0, 1.0]}])
    assert "task 1's goal is [4.0, 2.5] in A and [1.0, 1.0] in B" in _refusal(tmp_path)


def test_another_task_count_is_refused(tmp_path: Path) -> None:
    write_output(tmp_path / "a", [sweep_row(i) for i in range(6)])
    write_output(tmp_path / "b", [sweep_row(i) for i in range(5)])
    assert "A has 6 tasks and B 5" in _refusal(tmp_path)


def test_another_recipe_is_refused(tmp_path: Path) -> None:
    write_output(tmp_path / "a", [sweep_row(0)])
    write_output(tmp_path / "b", [sweep_row(0)], min_distance_m=2.0)
    assert "tasks.min_distance is 1.5 m in A and 2.0 m in B" in _refusal(tmp_path)


def test_another_scene_is_refused_and_the_same_scene_elsewhere_is_not(tmp_path: Path) -> None:
    write_output(tmp_path / "a", [sweep_row(0)], scene="/x/office.xml")
    write_output(tmp_path / "b", [sweep_row(0)], scene="/x/warehouse.xml")
    assert "the scene is /x/office.xml in A and /x/warehouse.xml in B" in _refusal(tmp_path)
    for name in ("one", "two"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "room.xml").write_text("<mujoco/>\n")
    write_output(tmp_path / "c", [sweep_row(0)], scene=str(tmp_path / "one" / "room.xml"))
    write_output(tmp_path / "d", [sweep_row(0)], scene=str(tmp_path / "two" / "room.xml"))
    assert compare_folders(tmp_path / "c", tmp_path / "d").tasks == 1


def test_rows_beyond_the_recipes_count_are_left_out(tmp_path: Path) -> None:
    rows = [sweep_row(i) for i in range(6)]
    folder = write_output(tmp_path / "a", rows, count=4)
    assert [row.task for row in load_sweep_output(folder).rows] == [0, 1, 2, 3]


def test_rows_are_paired_by_task_not_by_line(tmp_path: Path) -> None:
    rows = [sweep_row(i, o) for i, o in enumerate([R, C, R])]
    write_output(tmp_path / "a", rows)
    write_output(tmp_path / "b", rows[::-1])
    comparison = compare_folders(tmp_path / "a", tmp_path / "b")
    assert comparison.changed_tasks == () and comparison.mcnemar_p == 1.0


def _load_error(folder: Path) -> str:
    with pytest.raises(ScenarioError) as caught:
        load_sweep_output(folder, "B")
    message = str(caught.value)
    assert "\n" not in message and message.startswith(f"B ({folder}): ")
    return message


def test_folders_that_are_not_one_sweeps_output_are_refused(tmp_path: Path) -> None:
    assert "is not a folder" in _load_error(tmp_path / "missing")
    (tmp_path / "empty").mkdir()
    assert "has no results.jsonl" in _load_error(tmp_path / "empty")
    write_output(tmp_path / "several" / "office", [sweep_row(0)])
    write_output(tmp_path / "several" / "warehouse", [sweep_row(0)])
    message = _load_error(tmp_path / "several")
    assert "holds 2 sweeps (office, warehouse), not one" in message
    assert str(tmp_path / "several" / "office") in message


@pytest.mark.parametrize(
    ("lines", "summary_change", "expected"),
    [
        (None, {"task_recipe": None}, "has no 'task_recipe'"),
        (None, {"seed": None}, "has no 'seed'"),
        (["{not json"], {}, "line 1 is not JSON"),
        ([json.dumps({"outcome": "reached"})], {}, "line 1 is not a sweep row"),
        ([json.dumps({k: v for k, v in sweep_row(0).items() if k != "spl"})], {}, "has no 'spl'"),
        ([json.dumps(sweep_row(0, "crashed"))], {}, "outcome 'crashed'"),
        ([json.dumps(sweep_row(0))] * 2, {}, "holds task 0 twice"),
        ([json.dumps(sweep_row(0))], {"count": 4}, "lacks 3 of its 4 tasks (1, 2, 3)"),
    ],
)
def test_bad_outputs_are_one_line_naming_the_folder(
    tmp_path: Path, lines: list[str] | None, summary_change: dict, expected: str
) -> None:
    rows = [sweep_row(0)]
    summary = summary_of(rows, count=summary_change.pop("count", None))
    for key, value in summary_change.items():
        if value is None:
            del summary[key]
    folder = write_output(tmp_path / "b", rows, summary)
    if lines is not None:
        (folder / "results.jsonl").write_text("\n".join(lines) + "\n")
    assert expected in _load_error(folder)


def test_compare_json_keys_and_stacks(tmp_path: Path) -> None:
    folder_a, folder_b = outputs(tmp_path, OUTCOMES_A, OUTCOMES_B)
    summary_b = json.loads((folder_b / "summary.json").read_text())
    summary_b["overrides"] = {"controller.type": "pure_pursuit"}
    (folder_b / "summary.json").write_text(json.dumps(summary_b))
    payload = json.loads(json.dumps(compare_folders(folder_a, folder_b).to_dict()))
    for key in ("tasks", "success_a", "success_b", "mcnemar_p", "transitions", "changed_tasks"):
        assert key in payload
    assert payload["tasks"] == 6 and payload["mcnemar_p"] == pytest.approx(0.625)
    assert payload["transitions"]["reached"]["collision"] == 2
    assert payload["changed_tasks"][0] == {
        "task": 1,
        "a": R,
        "b": C,
        "start": [2.0, 0.5, 0.25],
        "goal": [4.0, 2.5],
    }
    assert [t["task"] for t in payload["changed_tasks"]] == [1, 2, 3, 5]
    assert payload["differences"]["arrival_time_s"]["difference"]["mean"] == -2.0
    assert payload["differences"]["arrival_time_s"]["tasks"] == 2
    assert payload["a"]["config"] == "aaaaaaaaaaaaaaaa" and payload["b"]["config"] == "bbbbbbbbbbbbbbbb"
    assert (
        payload["b"]["overrides"] == {"controller.type": "pure_pursuit"} and "overrides" not in payload["a"]
    )
    assert payload["a"]["folder"] == str(folder_a) and payload["alpha"] == 0.05
    assert payload["b_significantly_worse"] is False


def test_markdown_lists_the_table_the_verdict_and_the_changed_tasks(tmp_path: Path) -> None:
    text = comparison_markdown(compare_folders(*outputs(tmp_path, OUTCOMES_A, OUTCOMES_B)))
    assert "| success % [95 % CI], 6 tasks" in text
    assert "83.3 [43.6, 97.0]" in text and "50.0 [18.8, 81.2]" in text
    assert "0.625" in text and "no significant difference in success" in text
    assert "-2.00 [-2.00, -2.00]" in text  # arrival time, B - A
    assert "| A reached   |" in text and "B collision" in text
    assert "## Tasks that changed outcome (4)" in text
    for task, a, b in ((1, R, C), (2, R, C), (3, R, T), (5, C, R)):
        assert f"| {task:>4} | {a:<9} | {b:<9} |" in text
    assert "(compare.png)" in text


def _is_png(path: Path) -> None:
    with Image.open(path) as image:
        assert image.format == "PNG" and image.width > 400 and image.height > 300


def test_write_comparison_writes_the_three_files(tmp_path: Path) -> None:
    comparison = compare_folders(*outputs(tmp_path, OUTCOMES_A, OUTCOMES_B))
    written = write_comparison(comparison, tmp_path / "out" / "nested")
    assert [path.name for path in written] == list(OUTPUT_FILES)
    assert all(path.is_file() for path in written)
    assert json.loads(written[1].read_text())["tasks"] == 6
    _is_png(written[2])


@pytest.mark.parametrize(
    ("outcomes_a", "outcomes_b"), [([R] * 3, [R] * 3), ([C] * 3, [T] * 3), ([R, C], [C, R])]
)
def test_the_picture_draws_without_changes_without_common_arrivals_and_on_a_map(
    tmp_path: Path, outcomes_a: list[str], outcomes_b: list[str]
) -> None:
    comparison = compare_folders(*outputs(tmp_path, outcomes_a, outcomes_b))
    _is_png(comparison_figure(comparison, tmp_path / "plain.png"))
    grid = grid_from_rows(["......", ".#....", "......", "......", "......"], resolution_m=1.0)
    _is_png(comparison_figure(comparison, tmp_path / "map.png", grid))


def test_transition_style_is_the_colour_of_bs_outcome_solid_where_a_reached() -> None:
    assert transition_style(R, C) == (OUTCOME_COLOURS[C], "-")
    assert transition_style(C, R) == (OUTCOME_COLOURS[R], "--")


def test_sweep_map_is_the_map_file_the_sweep_saved_and_none_without_one(tmp_path: Path) -> None:
    grid = grid_from_rows(["......", ".#....", "......"], resolution_m=0.5)
    known = grid_from_rows(["......", ".#..#.", "......"], resolution_m=0.5)
    folder = write_output(tmp_path / "a", [sweep_row(0)])
    assert sweep_map(load_sweep_output(folder)) is None  # an output from before sweeps saved their map
    write_map(folder / MAP_FILE, grid, known)
    saved = sweep_map(load_sweep_output(folder))
    assert saved is not None and saved.grid.spec == grid.spec
    assert np.array_equal(saved.grid.classes, grid.classes)
    assert np.array_equal(saved.known_grid.classes, known.classes)
    (folder / MAP_FILE).write_bytes(b"not a map")
    with pytest.raises(ScenarioError, match="map.npz"):
        sweep_map(load_sweep_output(folder))


def test_a_difference_that_rounds_to_zero_reads_plus_zero() -> None:
    interval = BootstrapInterval(-1e-5, -2e-4, 3e-5, 3, 0.95, 10_000, 0)
    assert difference_text(
        PairedDifference(PAIRED_METRICS[0], (0, 1, 2), (1.0,) * 3, (1.0,) * 3, interval)
    ) == ("+0.000 [+0.000, +0.000]")
    assert difference_text(PairedDifference(PAIRED_METRICS[1], (), (), (), None)) == "–"
