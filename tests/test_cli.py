import json
from pathlib import Path

import numpy as np
import pytest

from robot_nav.cli import main


@pytest.fixture
def small_map(tmp_path: Path) -> Path:
    text = "type octile\nheight 4\nwidth 6\nmap\n......\n.@@@@.\n......\n......\n"
    (tmp_path / "m.map").write_text(text)
    (tmp_path / "m.map.scen").write_text(
        "version 1\n0\tm.map\t6\t4\t0\t0\t5\t0\t5\n0\tm.map\t6\t4\t0\t0\t0\t3\t3\n"
    )
    return tmp_path / "m.map"


def test_plan_writes_json_and_png(small_map: Path, tmp_path: Path, capsys) -> None:
    code = main(
        [
            "plan",
            str(small_map),
            "--start",
            "0",
            "3",
            "--goal",
            "5",
            "0",
            "--method",
            "astar",
            "--json",
            str(tmp_path / "p.json"),
            "--png",
            str(tmp_path / "p.png"),
        ]
    )
    assert code == 0
    result = json.loads((tmp_path / "p.json").read_text())
    assert result["cells"][0] == [0, 0] and result["cells"][-1] == [3, 5]  # rows flipped
    assert result["length_cells"] == pytest.approx(6 + np.sqrt(2))
    import imageio.v3 as iio

    assert iio.imread(tmp_path / "p.png").ndim == 3
    assert "nodes expanded" in capsys.readouterr().out


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_bench_writes_records(small_map: Path, tmp_path: Path, capsys) -> None:
    code = main(
        [
            "bench",
            str(small_map),
            "--methods",
            "dijkstra,astar:manhattan,improved_astar",
            "--json",
            str(tmp_path / "b.json"),
        ]
    )
    assert code == 0
    records = json.loads((tmp_path / "b.json").read_text())
    assert len(records) == 6
    keys = {
        "problem",
        "method",
        "found",
        "length",
        "optimal",
        "nodes",
        "search_wall_time_s",
        "turns",
        "smoothed_length",
        "smoothed_turns",
    }
    assert keys <= set(records[0])
    assert {r["method"] for r in records} == {"dijkstra", "astar:manhattan", "improved_astar"}
    dijkstra = [r for r in records if r["method"] == "dijkstra"]
    assert [r["length"] for r in dijkstra] == pytest.approx([5.0, 3.0])
    out = capsys.readouterr().out
    assert "subopt" in out and "improved_astar" in out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["plan", "MAP", "--start", "0", "3", "--goal", "9", "9"], "outside"),
        (
            ["plan", "MAP", "--start", "1", "1", "--goal", "5", "0"],
            "--start (column 1, row 1 from the top, as m.map counts them) is an obstacle",
        ),
        (
            ["plan", "MAP", "--start", "0", "3", "--goal", "0", "1", "--inflate", "1"],
            "--goal (column 0, row 1 from the top, as m.map counts them) is within the inflation radius",
        ),
        (
            ["plan", "MAP", "--start", "0", "3", "--goal", "5", "0", "--method", "rrt"],
            "unknown planner 'rrt'; choose one of dijkstra, astar",
        ),
        (
            ["plan", "MAP", "--start", "0", "3", "--goal", "5", "0", "--heuristic", "nope"],
            "argument --heuristic: invalid choice: 'nope' (choose from 'chebyshev'",
        ),
        (["plan", "missing.map", "--start", "0", "3", "--goal", "5", "0"], "not found"),
        (["bench", "MAP", "--methods", "astar,foo"], "unknown planner 'foo'"),
        (["bench", "MAP", "--limit", "0"], "--limit"),
        (["plan", "MAP", "--start", "0"], "expected 2 arguments"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(small_map: Path, argv, message, capsys) -> None:
    argv = [str(small_map) if a == "MAP" else a for a in argv]
    with pytest.raises(SystemExit) as exit_info:
        raise SystemExit(main(argv))
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err
