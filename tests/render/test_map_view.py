"""``robot-nav show``: the map with start, goal and plan drawn, from a scenario, a sweep or
a scene, without any OpenGL backend."""

import os
import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np

from robot_nav.cli import main
from robot_nav.render.map_view import MapView, map_figure
from robot_nav.report.palette import UNMAPPED_HEX
from robot_nav.report.people import PATROL_COLOUR
from tests.helpers import REPO_ROOT, grid_from_rows
from tests.timeouts import RUN_S


def _rgb(hex_colour: str) -> tuple[int, int, int]:
    return tuple(int(hex_colour[i : i + 2], 16) for i in (1, 3, 5))  # type: ignore[return-value]


UNMAPPED_RGB = _rgb(UNMAPPED_HEX)


def _pixels_like(image: np.ndarray, rgb: tuple[int, int, int], tolerance: int = 30) -> int:
    return int((np.abs(image[..., :3].astype(int) - np.array(rgb)).max(axis=-1) <= tolerance).sum())


def test_a_scenario_shows_its_start_goal_plan_and_unmapped_box(tmp_path: Path, capsys) -> None:
    out = tmp_path / "view.png"
    assert main(["show", str(REPO_ROOT / "scenarios" / "apartment_hidden_box.yaml"), "--out", str(out)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    image = iio.imread(out)
    assert image.shape[1] > 600
    assert _pixels_like(image, (0x1F, 0x77, 0xB4)) > 20, "the start (blue)"
    assert _pixels_like(image, (0x2C, 0xA0, 0x2C)) > 20, "the goal (green)"
    assert _pixels_like(image, (0x17, 0xBE, 0xCF)) > 50, "the path followed (cyan)"
    assert _pixels_like(image, UNMAPPED_RGB) > 50, "the box left off the map (orange)"


def test_a_scene_and_a_sweep_show_their_maps(tmp_path: Path) -> None:
    scene = REPO_ROOT / "assets" / "scenes" / "office.xml"
    sweep = REPO_ROOT / "scenarios" / "sweeps" / "warehouse_clutter.yaml"
    for source, name in ((scene, "office.png"), (sweep, "clutter.png")):
        assert main(["show", str(source), "--out", str(tmp_path / name)]) == 0
    clutter = iio.imread(tmp_path / "clutter.png")
    assert _pixels_like(clutter, UNMAPPED_RGB) > 50, "the sweep's five unmapped boxes"
    assert _pixels_like(iio.imread(tmp_path / "office.png"), (0x20, 0x20, 0x20)) > 1000, "walls"


def test_other_files_are_one_line_errors(tmp_path: Path, capsys) -> None:
    assert main(["show", str(REPO_ROOT / "README.md")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "expected a scenario or sweep .yaml, or an MJCF scene .xml" in err[0]
    assert main(["show", str(tmp_path / "missing.xml")]) == 2


def test_show_needs_no_gl_backend(tmp_path: Path) -> None:
    env = {"PATH": os.environ["PATH"], "HOME": os.environ.get("HOME", "/tmp"), "MUJOCO_GL": "osmesa"}
    scenario = REPO_ROOT / "scenarios" / "office_west_to_meeting.yaml"
    completed = subprocess.run(
        [sys.executable, "-m", "robot_nav", "show", str(scenario), "--out", str(tmp_path / "v.png")],
        env=env,
        capture_output=True,
        text=True,
        timeout=RUN_S,
    )
    assert completed.returncode == 0, completed.stderr
    assert (tmp_path / "v.png").stat().st_size > 10_000


def test_the_map_draws_the_patrols_routes_and_where_the_crowd_starts() -> None:
    grid = grid_from_rows(["........", "........", "........", "........"], resolution_m=1.0)
    view = MapView(
        "people",
        grid,
        people_xy_m=np.array([[1.5, 1.5], [5.5, 2.5]]),
        patrol_routes_m=(np.array([[1.0, 3.0], [7.0, 3.0]]),),
    )
    figure = map_figure(view)
    axes = figure.axes[0]
    legend = {text.get_text() for text in axes.get_legend().get_texts()}
    assert {"patrol route (1)", "person of the crowd at the start (2)"} <= legend
    assert len(axes.patches) == 2
    route = [line for line in axes.get_lines() if line.get_color() == PATROL_COLOUR]
    assert len(route) == 1 and np.allclose(route[0].get_xydata(), [[1.0, 3.0], [7.0, 3.0]])


def test_a_scenario_with_a_patrol_shows_its_route(tmp_path: Path) -> None:
    out = tmp_path / "patrol.png"
    assert (
        main(["show", str(REPO_ROOT / "scenarios" / "office_corridor_person_ahead.yaml"), "--out", str(out)])
        == 0
    )
    assert _pixels_like(iio.imread(out), _rgb(PATROL_COLOUR), tolerance=20) > 30, "the patrol's route"
