"""Videos are rendered here, on the CPU, through EGL (Mesa)."""

import ctypes.util
import io
import json
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np
import pytest

from robot_nav.cli import main
from robot_nav.cli.console import COMPILE_NOTICE
from robot_nav.cli.run import VideoProgress
from robot_nav.kernel_cache import CACHE_DIR_ENV
from robot_nav.render.offscreen import make_renderer
from robot_nav.render.overlays import draw_sensing
from robot_nav.render.recording import RecordingProgress, VideoRecorder, overview_camera
from robot_nav.render.video import VideoParams
from robot_nav.scenario import load_scenario
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sim.episode import run_episode
from robot_nav.sim.result import without_wall_clock
from robot_nav.sim.runner import prepare_run
from tests.helpers import REPO_ROOT
from tests.timeouts import QUICK_S, RUN_S

SCENARIO = REPO_ROOT / "scenarios" / "apartment_hidden_box_static.yaml"
WIDTH, HEIGHT, FPS = 320, 240, 10.0


class RobotMasks:
    """Test observer: the robot's pixels (segmentation render, overview camera) at the
    first and the last step."""

    def __init__(self) -> None:
        self.masks: list[np.ndarray] = []
        self._renderer = None

    def _mask(self, prepared) -> np.ndarray:
        model = prepared.scene.model
        if self._renderer is None:
            self._renderer = make_renderer(model, WIDTH, HEIGHT)
            spec = prepared.grid.spec
            self._camera = overview_camera(
                (
                    spec.origin_x_m,
                    spec.origin_y_m,
                    spec.origin_x_m + spec.width_m,
                    spec.origin_y_m + spec.height_m,
                ),
                WIDTH / HEIGHT,
            )
        self._renderer.update_scene(prepared.data, self._camera, mujoco.MjvOption())
        segmentation = self._renderer.render_segmentation()
        robot_geoms = list(prepared.robot.geom_ids)
        return (segmentation[:, :, 1] == mujoco.mjtObj.mjOBJ_GEOM) & np.isin(
            segmentation[:, :, 0], robot_geoms
        )

    def on_step(self, prepared, state) -> None:
        if not self.masks:
            self.masks.append(self._mask(prepared))

    def on_end(self, prepared, state) -> None:
        self.masks.append(self._mask(prepared))
        self._renderer.close()


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    out = tmp_path_factory.mktemp("video")
    scenario = load_scenario(SCENARIO)
    recorder = VideoRecorder(VideoParams(width=WIDTH, height=HEIGHT, fps=FPS), out)
    masks = RobotMasks()
    result = run_episode(prepare_run(scenario), [recorder, masks])
    return out, recorder, masks, result


@pytest.mark.gl
def test_clip_decodes_with_expected_frames_and_size(recorded) -> None:
    out, recorder, _, result = recorded
    reader = imageio.get_reader(out / "apartment_hidden_box_static.mp4")
    frames = [frame for frame in reader]
    meta = reader.get_meta_data()
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p")
    assert len(frames) == int(np.floor(result.sim_time_s * FPS + 1e-9)) + 1 == recorder.frames_written
    assert abs(len(frames) / FPS - result.sim_time_s) <= 1.0 / FPS
    assert frames[0].shape == (HEIGHT, WIDTH, 3)
    assert (out / "apartment_hidden_box_static.png").is_file()


@pytest.mark.gl
def test_robot_moves_and_overlays_are_drawn(recorded) -> None:
    out, _, masks, _ = recorded
    frames = [frame for frame in imageio.get_reader(out / "apartment_hidden_box_static.mp4")]
    first, last = frames[0].astype(int), frames[-1].astype(int)
    start_mask, end_mask = masks.masks
    assert start_mask.sum() > 5 and end_mask.sum() > 5
    assert not np.array_equal(start_mask, end_mask), "the robot's pixels must move"
    moved = start_mask ^ end_mask
    assert np.abs(first - last).sum(axis=2)[moved].mean() > 30
    cyan = (last[:, :, 0] < 90) & (last[:, :, 1] > 170) & (last[:, :, 2] > 170)
    assert cyan.sum() > 20, "the optimised path (cyan) must be visible"
    orange = (last[:, :, 0] > 180) & (last[:, :, 1] > 90) & (last[:, :, 1] < 190) & (last[:, :, 2] < 110)
    assert orange.sum() > 20, "the hidden obstacle must be marked in the figures' orange"

    # violet, loosely: h264's half-resolution chroma bleeds a thin line's colour
    def violet(frame: np.ndarray) -> np.ndarray:
        return (
            (frame[:, :, 0] > 100) & (frame[:, :, 0] < 230) & (frame[:, :, 1] < 110) & (frame[:, :, 2] > 150)
        )

    assert violet(last).sum() > 20, "the trail (violet) must be visible"
    assert violet(first).sum() < violet(last).sum() / 4, "the trail grows as the robot drives"


@pytest.mark.gl
def test_recording_does_not_change_the_result(recorded) -> None:
    _, _, _, with_video = recorded
    plain = run_episode(prepare_run(load_scenario(SCENARIO)))
    assert without_wall_clock(with_video.to_dict()) == without_wall_clock(plain.to_dict())


@pytest.mark.gl
def test_both_cameras_side_by_side_and_progress_of_each_frame(tmp_path: Path) -> None:
    scenario = load_scenario(SCENARIO)
    scenario = replace(scenario, episode=replace(scenario.episode, time_limit_s=0.5))
    progress: list[RecordingProgress] = []
    recorder = VideoRecorder(
        VideoParams(camera="both", width=320, height=120, fps=4.0), tmp_path, on_progress=progress.append
    )
    run_episode(prepare_run(scenario), [recorder])
    frames = [frame for frame in imageio.get_reader(tmp_path / f"{scenario.name}.mp4")]
    assert frames[0].shape == (120, 320, 3) and len(frames) == 3
    assert [p.frames for p in progress] == [1, 2, 3, 3] and [p.finished for p in progress][-2:] == [
        False,
        True,
    ]
    assert all(p.scenario == scenario.name and p.time_limit_s == 0.5 for p in progress)
    assert progress[0].sim_time_s == 0.0 and progress[-1].sim_time_s == pytest.approx(0.5, abs=0.01)
    assert progress[-1].frames == recorder.frames_written == len(frames)


class _Stream(io.StringIO):
    def __init__(self, tty: bool) -> None:
        super().__init__()
        self.tty = tty

    def isatty(self) -> bool:
        return self.tty


def _show_progress(monkeypatch: pytest.MonkeyPatch, tty: bool, wall_s: list[float]) -> str:
    """What VideoProgress writes for a frame at each wall time (sim 0.5 s apart), then the end."""
    stream, clock = _Stream(tty), iter([*wall_s, wall_s[-1]])
    monkeypatch.setattr(sys, "stderr", stream)
    show = VideoProgress(clock=lambda: next(clock))
    for index in range(len(wall_s)):
        show(RecordingProgress("room", index + 1, index * 0.5, 60.0))
    show(RecordingProgress("room", len(wall_s), (len(wall_s) - 1) * 0.5, 60.0, finished=True))
    return stream.getvalue()


def test_progress_off_a_terminal_is_a_plain_line_every_ten_seconds_and_at_the_end(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    text = _show_progress(monkeypatch, tty=False, wall_s=[0.0, 4.0, 9.9, 10.0, 15.0, 20.5, 21.0])
    assert "\r" not in text
    assert text.splitlines() == [
        "room: video at 0.0 of 60 s sim, frame 1",
        "room: video at 1.5 of 60 s sim, frame 4",
        "room: video at 2.5 of 60 s sim, frame 6",
        "room: video written, 7 frames, 3.0 s sim",
    ]


def test_progress_on_a_terminal_redraws_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    text = _show_progress(monkeypatch, tty=True, wall_s=[0.0, 0.1, 0.3, 0.6])
    assert text.count("\n") == 1 and text.endswith("\n")
    assert text.rstrip("\n").split("\r")[1:] == [
        "room: video at 0.0 of 60 s sim, frame 1",
        "room: video at 1.0 of 60 s sim, frame 3",
        "room: video at 1.5 of 60 s sim, frame 4",
        "room: video written, 4 frames, 1.5 s sim",
    ]


@pytest.mark.gl
def test_cli_video_shows_progress_as_plain_lines_off_a_terminal(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scene = REPO_ROOT / "assets" / "scenes" / "apartment_hidden_box.xml"
    short = tmp_path / "short.yaml"
    short.write_text(
        f"scene: {scene}\nstart: [5.3, 3.6, -0.6]\ngoal: [8.0, 1.6]\nlimits: {{time: 1}}\nexpect: timeout\n"
    )
    options = ["--video", "--width", "32", "--height", "24", "--fps", "4"]
    assert main(["run", str(short), "--out", str(tmp_path / "out"), *options]) == 0
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line != COMPILE_NOTICE]  # shown on a cold numba cache
    assert "\r" not in err
    assert lines[0] == "short: video at 0.0 of 1 s sim, frame 1"
    assert all(line.startswith("short: video at ") for line in lines[1:-2])  # one per 10 s of a slow machine
    assert lines[-2:] == ["short: video written, 5 frames, 1.0 s sim", "[1/1] ok   short: timeout"]


@pytest.mark.gl
def test_video_draws_the_scan_and_the_live_path(tmp_path: Path) -> None:
    # the replanning copy of the scenario: the box is in view from the start
    scenario = load_scenario(REPO_ROOT / "scenarios" / "apartment_hidden_box.yaml")
    scenario = replace(scenario, episode=replace(scenario.episode, time_limit_s=1.0))
    recorder = VideoRecorder(VideoParams(width=320, height=240, fps=4.0), tmp_path)
    result = run_episode(prepare_run(scenario), [recorder])
    assert len(result.scans) >= 10 and result.navigation.replans >= 1
    still = imageio.imread(tmp_path / f"{scenario.name}.png").astype(int)
    red, green, blue = still[..., 0], still[..., 1], still[..., 2]
    assert ((red > 200) & (green < 120) & (blue < 120)).sum() > 20, "lidar rays are drawn red"
    cyan = (red < 80) & (green > 200) & (blue > 200)
    # the live path goes round through the bedroom (the upper half of the picture)
    assert cyan[: still.shape[0] // 2].sum() > 20


def test_sensing_overlay_adds_a_ray_per_return_and_a_cube_per_marked_cell() -> None:
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><geom size='1' type='sphere'/></worldbody></mujoco>"
    )
    scene = mujoco.MjvScene(model, maxgeom=1000)
    angles = np.linspace(-np.pi, np.pi, 8, endpoint=False)
    ranges = np.array([1.0, 2.0, np.inf, np.nan, 1.5, 1.5, 1.5, 1.5])
    scan = LidarScan(0.0, 0.5, 0.5, 0.0, angles, ranges)
    marked = np.array([[1.0, 1.0], [1.05, 1.0], [2.0, 3.0]])
    draw_sensing(scene, scan, marked, 0.05)
    assert scene.ngeom == 6 + 3, "one ray per finite return, one cube per marked cell"
    cubes = [scene.geoms[i] for i in range(6, 9)]
    assert all(int(geom.type) == int(mujoco.mjtGeom.mjGEOM_BOX) for geom in cubes)
    np.testing.assert_allclose([geom.pos[:2] for geom in cubes], marked)


def _clean_env(**overrides: str) -> dict[str, str]:
    """An environment that carries nothing from the test process (whose MuJoCo import
    set PYOPENGL_PLATFORM, for one) but what finds Python, this checkout's robot_nav and
    the compiled kernels."""
    env = {"PATH": os.environ["PATH"], "HOME": os.environ.get("HOME", "/tmp"), "PYTHONPATH": str(REPO_ROOT)}
    env[CACHE_DIR_ENV] = os.environ[CACHE_DIR_ENV]  # set for every test (tests/conftest.py)
    env.update(overrides)
    return env


def _cli(env: dict[str, str], out: Path, video: bool = True) -> subprocess.CompletedProcess:
    options = ["--video", "--width", "320", "--height", "240", "--fps", "8"] if video else []
    return subprocess.run(
        [sys.executable, "-m", "robot_nav", "run", str(SCENARIO), "--out", str(out), *options],
        capture_output=True,
        text=True,
        env=env,
        timeout=RUN_S,
        cwd=out.parent,
    )


_SHOW_GL = (
    "import os, sys; before = dict(os.environ); modules = dict(sys.modules); "
    "import robot_nav, robot_nav.sim.world, robot_nav.pytest_plugin, robot_nav.render.offscreen as gl; "
    "kept = all(sys.modules.get(name) is module for name, module in modules.items()); "
    "print(os.environ.get('MUJOCO_GL'), gl.backend(), dict(os.environ) == before, kept)"
)


def _import_robot_nav(env: dict[str, str]) -> str:
    completed = subprocess.run(
        [sys.executable, "-c", _SHOW_GL], env=env, capture_output=True, text=True, timeout=QUICK_S
    )
    assert completed.returncode == 0, completed.stderr
    return completed.stdout.strip()


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_importing_robot_nav_changes_nothing_and_egl_is_chosen_unless_the_user_chose() -> None:
    assert _import_robot_nav(_clean_env()) == "None egl True True"
    # MuJoCo itself sets PYOPENGL_PLATFORM when it loads the backend the user chose
    assert _import_robot_nav(_clean_env(MUJOCO_GL="osmesa")).split()[:2] == ["osmesa", "osmesa"]


def test_a_backend_mujoco_refuses_is_one_line(tmp_path: Path) -> None:
    # MuJoCo refuses an unknown backend when it is imported: the run says so and how to fix it
    completed = _cli(_clean_env(MUJOCO_GL="nonsense"), tmp_path / "plain", video=False)
    lines = completed.stderr.strip().splitlines()
    assert completed.returncode == 2 and len(lines) == 1, completed.stderr
    assert "MUJOCO_GL='nonsense'" in lines[0] and "unset it" in lines[0]


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_a_headless_run_never_needs_a_gl_backend(tmp_path: Path) -> None:
    # whether or not OSMesa is installed, a run without --video must work
    completed = _cli(_clean_env(MUJOCO_GL="osmesa"), tmp_path / "out", video=False)
    assert completed.returncode == 0, completed.stderr
    assert "Traceback" not in completed.stderr


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
@pytest.mark.skipif(ctypes.util.find_library("OSMesa") is not None, reason="OSMesa is installed here")
def test_unavailable_backend_is_one_line_and_exit_2(tmp_path: Path) -> None:
    completed = _cli(_clean_env(MUJOCO_GL="osmesa"), tmp_path / "out")
    assert completed.returncode == 2
    lines = completed.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in completed.stderr
    # depending on PyOpenGL, OSMesa fails when MuJoCo is imported or when a context is made
    assert "MUJOCO_GL='osmesa'" in lines[0] and "MUJOCO_GL=egl works here" in lines[0]
    assert not list(tmp_path.glob("out/*.json")), "nothing runs when rendering cannot start"


@pytest.mark.gl
def test_cli_video_writes_mp4_beside_the_result(tmp_path: Path) -> None:
    completed = _cli(_clean_env(), tmp_path / "out")
    assert completed.returncode == 0, completed.stderr
    assert (tmp_path / "out" / "apartment_hidden_box_static.mp4").stat().st_size > 1000
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["passed"] == 1


@pytest.mark.gl
def test_the_still_of_a_no_path_run_shows_start_and_goal(tmp_path: Path) -> None:
    scenario = load_scenario(REPO_ROOT / "scenarios" / "office_locked_closet.yaml")
    recorder = VideoRecorder(VideoParams(width=640, height=480, fps=4.0), tmp_path)
    result = run_episode(prepare_run(scenario), [recorder])
    assert result.outcome == "no_path"
    still = imageio.imread(tmp_path / f"{scenario.name}.png").astype(int)
    red, green, blue = still[..., 0], still[..., 1], still[..., 2]
    assert ((blue > 200) & (red < 120) & (green < 120)).sum() > 10, "the start (blue disc)"
    assert ((green > 200) & (red < 100) & (blue < 150)).sum() > 10, "the goal (green disc)"
