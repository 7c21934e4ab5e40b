"""Off-screen videos of runs (MuJoCo's Renderer, H.264 MP4 through imageio-ffmpeg) with the
plan, the trail, the goal and collisions drawn into the 3D scene.

Frames are taken at fixed sim-time intervals (1 / fps), whatever the physics step; the
recorder only reads the simulation, so a recorded run gives the same result as an
unrecorded one. Frames are encoded on a separate thread.
"""

from __future__ import annotations

import itertools
import math
import os
import queue
import subprocess
import sys
import threading
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import mujoco
import numpy as np

import robot_nav
from robot_nav.errors import RenderError
from robot_nav.geometry import yaw_of
from robot_nav.grid.rasterize import UNMAPPED_GROUP

if TYPE_CHECKING:
    from robot_nav.sensors.lidar import LidarScan
    from robot_nav.sim.episode import Episode, RunState

CAMERAS = ("overview", "follow", "both")
_RGBA_GRID_PATH = (0.1, 0.35, 1.0, 1.0)
_RGBA_SMOOTH_PATH = (0.0, 1.0, 1.0, 1.0)
_RGBA_TRAIL = (1.0, 0.5, 0.0, 1.0)
_RGBA_GOAL = (0.0, 1.0, 0.3, 1.0)
_RGBA_START = (0.25, 0.25, 1.0, 1.0)
_RGBA_COLLISION = (1.0, 0.0, 0.0, 0.9)
_RGBA_HIDDEN = (1.0, 0.0, 1.0, 0.3)
_RGBA_SCAN = (1.0, 0.15, 0.15, 0.5)
_RGBA_MARKED = (1.0, 0.9, 0.0, 0.9)
OVERLAY_EMISSION = 0.7
"""Overlays glow so their colours read the same under any lighting (cyan path being
followed, blue start and first grid path, orange trail, green goal, red collisions and lidar rays,
yellow cells the obstacle layer marked, magenta hidden obstacles)."""
MARKER_POST_M = 3.0
"""Height of the start's and the goal's posts: above the walls, so the overview shows
both even inside a closed room."""
MAX_DRAWN_RAYS = 120
"""Lidar rays drawn per frame (every k-th ray of a denser scan)."""
MAX_DRAWN_MARKS = 600
"""Marked cells drawn per frame (every k-th of more)."""
MARKS_Z_M = 0.2
"""Rays and marked cells (cubes) are drawn this high: about the bundled scanner's plane."""


@dataclass(frozen=True)
class VideoParams:
    """Camera (``overview``, ``follow`` or ``both`` side by side), frame size, frame rate."""

    camera: str = "overview"
    width: int = 640
    height: int = 480
    fps: float = 20.0
    quality: int = 7

    def __post_init__(self) -> None:
        if self.camera not in CAMERAS:
            raise RenderError(f"unknown camera {self.camera!r}; choose one of {', '.join(CAMERAS)}")
        if self.width < 16 or self.height < 16 or self.width % 2 or self.height % 2:
            raise RenderError(
                f"video size must be even and at least 16 x 16, got {self.width} x {self.height}"
            )
        if not self.fps > 0:
            raise RenderError(f"fps must be positive, got {self.fps}")


def make_renderer(model: mujoco.MjModel, width: int, height: int) -> mujoco.Renderer:
    """A Renderer whose off-screen buffer fits ``width`` x ``height`` (the model's buffer
    is enlarged if needed). Raises RenderError with a fix when OpenGL cannot start."""
    model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), width)
    model.vis.global_.offheight = max(int(model.vis.global_.offheight), height)
    if robot_nav.GL_PROBLEM is not None:
        raise RenderError(f"cannot render: {robot_nav.GL_PROBLEM}; {_what_works()}")
    try:
        return mujoco.Renderer(model, height, width)
    except Exception as exc:
        backend = os.environ.get("MUJOCO_GL", "")
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise RenderError(
            f"cannot start off-screen rendering with MUJOCO_GL={backend!r} ({reason}); {_what_works()}"
        ) from None


OFFSCREEN_BACKENDS = ("egl", "osmesa")
"""The MUJOCO_GL values that render without a display."""


def _what_works() -> str:
    """Which off-screen backends start here (each tried in a fresh interpreter, since
    MuJoCo picks its backend once per process), as the fix to suggest."""
    probe = "import mujoco; context = mujoco.GLContext(16, 16); context.make_current(); context.free()"
    working = []
    for backend in OFFSCREEN_BACKENDS:
        env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "ROBOT_NAV_GL_PROBLEM")}
        env["MUJOCO_GL"] = backend
        try:
            completed = subprocess.run(
                [sys.executable, "-c", probe], env=env, capture_output=True, timeout=60
            )
        except (OSError, subprocess.TimeoutExpired):
            continue
        if completed.returncode == 0:
            working.append(backend)
    if working:
        return (
            " or ".join(f"MUJOCO_GL={backend}" for backend in working) + " works here; or run without --video"
        )
    return (
        "no off-screen backend works here: install EGL (apt-get install libegl1 libgl1-mesa-dri) or "
        "OSMesa (apt-get install libosmesa6), or run without --video"
    )


def check_rendering() -> None:
    """Start and stop a tiny renderer. Raises RenderError if rendering is impossible."""
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><geom size='1' type='sphere'/></worldbody></mujoco>"
    )
    make_renderer(model, 32, 32).close()


def _add_geom(scene: mujoco.MjvScene, geom_type: int, size, pos, rgba, mat=None) -> None:
    if scene.ngeom >= scene.maxgeom:
        return
    geom = scene.geoms[scene.ngeom]
    mujoco.mjv_initGeom(
        geom,
        geom_type,
        np.asarray(size, float),
        np.asarray(pos, float),
        np.eye(3).ravel() if mat is None else np.asarray(mat, float).ravel(),
        np.asarray(rgba, np.float32),
    )
    geom.emission = OVERLAY_EMISSION
    geom.category = mujoco.mjtCatBit.mjCAT_DECOR
    scene.ngeom += 1


def _add_polyline(
    scene: mujoco.MjvScene, points_xy: np.ndarray, z_m: float, width_px: float, rgba, max_segments: int = 30
) -> None:
    """Draw a polyline as GL lines ``width_px`` pixels wide (cheap even on a software
    renderer), decimated to at most ``max_segments`` segments."""
    if len(points_xy) < 2:
        return
    step = max(1, math.ceil((len(points_xy) - 1) / max_segments))
    points = (
        points_xy[::step]
        if (len(points_xy) - 1) % step == 0
        else np.vstack([points_xy[::step], points_xy[-1:]])
    )
    for begin, end in itertools.pairwise(points):
        if scene.ngeom >= scene.maxgeom:
            return
        if np.allclose(begin, end):
            continue
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(
            geom,
            mujoco.mjtGeom.mjGEOM_LINE,
            np.zeros(3),
            np.zeros(3),
            np.eye(3).ravel(),
            np.asarray(rgba, np.float32),
        )
        mujoco.mjv_connector(
            geom,
            mujoco.mjtGeom.mjGEOM_LINE,
            width_px,
            np.array([begin[0], begin[1], z_m]),
            np.array([end[0], end[1], z_m]),
        )
        geom.emission = OVERLAY_EMISSION
        geom.category = mujoco.mjtCatBit.mjCAT_DECOR
        scene.ngeom += 1


@dataclass(frozen=True)
class Overlay:
    """What is drawn into the scene besides the model itself."""

    grid_path_m: np.ndarray
    smooth_path_m: np.ndarray
    goal_xy_m: tuple[float, float]
    goal_tolerance_m: float
    hidden_geoms: tuple[int, ...]
    start_xy_m: tuple[float, float] | None = None


def draw_overlay(
    scene: mujoco.MjvScene,
    model: mujoco.MjModel,
    data: mujoco.MjData,
    overlay: Overlay,
    trail_m: np.ndarray,
    collisions_xy: list[tuple[float, float]],
) -> None:
    """Add the plan, trail, start (a blue disc and post), goal (a green disc and post),
    collision markers and hidden-obstacle halos to ``scene``."""
    if overlay.start_xy_m is not None:
        x_m, y_m = overlay.start_xy_m
        _add_geom(scene, mujoco.mjtGeom.mjGEOM_CYLINDER, [0.3, 0.006, 0], [x_m, y_m, 0.006], _RGBA_START)
        _add_geom(
            scene,
            mujoco.mjtGeom.mjGEOM_CYLINDER,
            [0.03, MARKER_POST_M / 2.0, 0],
            [x_m, y_m, MARKER_POST_M / 2.0],
            _RGBA_START,
        )
    _add_polyline(scene, overlay.grid_path_m, 0.012, 2.0, _RGBA_GRID_PATH)
    _add_polyline(scene, overlay.smooth_path_m, 0.02, 4.0, _RGBA_SMOOTH_PATH)
    _add_polyline(scene, trail_m, 0.03, 3.0, _RGBA_TRAIL)
    _add_geom(
        scene,
        mujoco.mjtGeom.mjGEOM_CYLINDER,
        [overlay.goal_tolerance_m, 0.01, 0],
        [overlay.goal_xy_m[0], overlay.goal_xy_m[1], 0.01],
        _RGBA_GOAL,
    )
    _add_geom(
        scene,
        mujoco.mjtGeom.mjGEOM_CYLINDER,
        [0.03, MARKER_POST_M / 2.0, 0],
        [overlay.goal_xy_m[0], overlay.goal_xy_m[1], MARKER_POST_M / 2.0],
        _RGBA_GOAL,
    )
    for x_m, y_m in collisions_xy:
        _add_geom(scene, mujoco.mjtGeom.mjGEOM_SPHERE, [0.12, 0, 0], [x_m, y_m, 0.35], _RGBA_COLLISION)
    for geom_id in overlay.hidden_geoms:
        half = np.asarray(model.geom_rbound[geom_id]) * np.ones(3) * 0.8 + 0.05
        _add_geom(
            scene,
            mujoco.mjtGeom.mjGEOM_BOX,
            half,
            data.geom_xpos[geom_id],
            _RGBA_HIDDEN,
            data.geom_xmat[geom_id],
        )


def draw_sensing(
    scene: mujoco.MjvScene, scan: LidarScan | None, marked_xy_m: np.ndarray, cell_m: float
) -> None:
    """Add the latest scan (a ray from the sensor to each return) and the obstacle layer's
    marked cells (small cubes at :data:`MARKS_Z_M`) to ``scene``."""
    if scan is not None and len(scan.ranges_m):
        step = max(1, math.ceil(len(scan.ranges_m) / MAX_DRAWN_RAYS))
        for angle, distance in zip(scan.angles_rad[::step], scan.ranges_m[::step], strict=True):
            if not math.isfinite(distance):
                continue
            end = np.array([scan.x_m + distance * math.cos(angle), scan.y_m + distance * math.sin(angle)])
            _add_polyline(scene, np.array([[scan.x_m, scan.y_m], end]), MARKS_Z_M, 1.0, _RGBA_SCAN)
    step = max(1, math.ceil(len(marked_xy_m) / MAX_DRAWN_MARKS))
    for x_m, y_m in marked_xy_m[::step]:
        _add_geom(
            scene,
            mujoco.mjtGeom.mjGEOM_BOX,
            [cell_m / 2.0] * 3,
            [x_m, y_m, MARKS_Z_M],
            _RGBA_MARKED,
        )


def overview_camera(extent: tuple[float, float, float, float], aspect: float) -> mujoco.MjvCamera:
    """A fixed high camera framing the rectangle (x0, y0, x1, y1)."""
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    x0, y0, x1, y1 = extent
    camera.lookat[:] = [(x0 + x1) / 2.0, (y0 + y1) / 2.0, 0.0]
    fovy = math.radians(45.0)
    half_height = max((y1 - y0) / 2.0, (x1 - x0) / 2.0 / aspect) * 1.08
    camera.distance = half_height / math.tan(fovy / 2.0) + 1.0
    camera.elevation = -75.0
    camera.azimuth = 90.0
    return camera


def follow_camera(x_m: float, y_m: float, yaw_rad: float) -> mujoco.MjvCamera:
    """A chase camera behind and above the robot, looking along its heading."""
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = [x_m, y_m, 0.2]
    camera.distance = 2.2
    camera.elevation = -28.0
    camera.azimuth = math.degrees(yaw_rad)
    return camera


def caption(frame: np.ndarray, lines: list[str]) -> np.ndarray:
    """Write text lines into the top-left corner of an RGB frame (on a dark box)."""
    from PIL import Image, ImageDraw, ImageFont

    image = Image.fromarray(frame)
    draw = ImageDraw.Draw(image)
    font = ImageFont.load_default()
    line_height = 12
    width = max(int(draw.textlength(line, font=font)) for line in lines) + 10
    draw.rectangle([0, 0, width, line_height * len(lines) + 6], fill=(0, 0, 0))
    for index, line in enumerate(lines):
        draw.text((5, 3 + index * line_height), line, fill=(255, 255, 255), font=font)
    return np.asarray(image)


class _Encoder:
    """Encodes frames on a thread: H.264, yuv420p, MP4."""

    def __init__(self, path: Path, fps: float, quality: int) -> None:
        import imageio.v2 as imageio

        path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = imageio.get_writer(
            str(path),
            fps=fps,
            codec="libx264",
            pixelformat="yuv420p",
            quality=quality,
            macro_block_size=2,
            format="FFMPEG",
        )
        self._queue: queue.Queue[np.ndarray | None] = queue.Queue(maxsize=16)
        self._error: Exception | None = None
        self._thread = threading.Thread(target=self._work, daemon=True)
        self._thread.start()

    def _work(self) -> None:
        while True:
            frame = self._queue.get()
            if frame is None:
                break
            try:
                self._writer.append_data(frame)
            except Exception as exc:  # keep draining; report on close
                self._error = exc
        self._writer.close()

    def add(self, frame: np.ndarray) -> None:
        self._queue.put(frame)

    def close(self) -> None:
        self._queue.put(None)
        self._thread.join()
        if self._error is not None:
            raise RenderError(f"video encoding failed: {self._error}")


class VideoRecorder:
    """A run observer that writes ``<scenario>.mp4`` and ``<scenario>.png`` into a folder.

    Frame k shows the state at sim time k / fps (the first physics step at or after it);
    the last frame shows the end of the run with its outcome, so the video lasts the
    run's sim time to within one frame.
    """

    def __init__(self, params: VideoParams, out_dir: str | Path) -> None:
        self.params = params
        self.out_dir = Path(out_dir)
        self._renderer: mujoco.Renderer | None = None
        self._pending: np.ndarray | None = None
        self._frames = 0
        self._trail: list[tuple[float, float]] = []
        self.video_path: Path | None = None
        self.still_path: Path | None = None

    @property
    def frames_written(self) -> int:
        """Frames handed to the encoder so far."""
        return self._frames

    def _setup(self, episode: Episode) -> None:
        params = self.params
        views = 2 if params.camera == "both" else 1
        self._view_width = params.width // views
        model = episode.scene.model
        self._renderer = make_renderer(model, self._view_width, params.height)
        self._option = mujoco.MjvOption()
        self._option.geomgroup[UNMAPPED_GROUP] = 1
        spec = episode.grid.spec
        self._extent = (
            spec.origin_x_m,
            spec.origin_y_m,
            spec.origin_x_m + spec.width_m,
            spec.origin_y_m + spec.height_m,
        )
        route = episode.route
        hidden = tuple(
            g
            for g in range(model.ngeom)
            if int(model.geom_group[g]) == UNMAPPED_GROUP
            and int(model.geom_bodyid[g]) not in episode.scene.robot_body_ids
        )
        self._overlay = Overlay(
            grid_path_m=route.plan.world_points(spec) if route is not None else np.zeros((0, 2)),
            smooth_path_m=episode.path_m,
            goal_xy_m=episode.scenario.goal_xy_m,
            goal_tolerance_m=episode.scenario.episode.goal_tolerance_m,
            hidden_geoms=hidden,
            start_xy_m=(episode.scenario.start.x_m, episode.scenario.start.y_m),
        )
        name = episode.scenario.name
        self.video_path = self.out_dir / f"{name}.mp4"
        self.still_path = self.out_dir / f"{name}.png"
        self._encoder = _Encoder(self.video_path, params.fps, params.quality)

    def _view(self, episode: Episode, camera: mujoco.MjvCamera, state: RunState) -> np.ndarray:
        assert self._renderer is not None
        self._renderer.update_scene(episode.data, camera, self._option)
        overlay = self._overlay
        if len(state.path_m):
            overlay = replace(overlay, smooth_path_m=state.path_m)
        draw_overlay(
            self._renderer.scene,
            episode.scene.model,
            episode.data,
            overlay,
            np.array(self._trail).reshape(-1, 2),
            [(c.x_m, c.y_m) for c in state.collisions],
        )
        live = episode.world.live_costmap
        marked = (
            live.grid.spec.cells_to_world(np.argwhere(live.marked)) if live.marked_cells else np.zeros((0, 2))
        )
        draw_sensing(self._renderer.scene, state.scan, marked, live.grid.spec.resolution_m)
        return self._renderer.render()

    def _frame(self, episode: Episode, state: RunState, outcome: str | None) -> np.ndarray:
        data, base = episode.data, episode.scene.base_body_id
        x_m, y_m = float(data.xpos[base, 0]), float(data.xpos[base, 1])
        cameras = []
        if self.params.camera in ("overview", "both"):
            cameras.append(overview_camera(self._extent, self._view_width / self.params.height))
        if self.params.camera in ("follow", "both"):
            cameras.append(follow_camera(x_m, y_m, yaw_of(data.xquat[base])))
        views = [self._view(episode, camera, state) for camera in cameras]
        frame = np.concatenate(views, axis=1) if len(views) > 1 else views[0]
        lines = [
            f"{episode.scenario.name}",
            f"t = {data.time:6.2f} s   v = {state.command.linear_mps:4.2f} m/s",
        ]
        if state.collisions:
            lines.append(f"collisions: {len(state.collisions)}")
        if outcome is not None:
            lines.append(f"outcome: {outcome}")
        if self._overlay.hidden_geoms:
            lines.append("magenta: hidden from map")
        if state.scan is not None:
            lines.append("red: lidar rays, yellow: cells seen as obstacles")
        return caption(frame, lines)

    def on_step(self, episode: Episode, state: RunState) -> None:
        """Render a frame when the sim time reaches the next frame time."""
        if self._renderer is None:
            self._setup(episode)
        data = episode.data
        if data.time + 1e-9 < self._frames / self.params.fps:
            return
        base = episode.scene.base_body_id
        self._trail.append((float(data.xpos[base, 0]), float(data.xpos[base, 1])))
        if self._pending is not None:
            self._encoder.add(self._pending)
        self._pending = self._frame(episode, state, None)
        self._frames += 1

    def on_end(self, episode: Episode, state: RunState) -> None:
        """Finish the video with the final state and outcome, and write the still."""
        if self._renderer is None:
            self._setup(episode)
            self._frames += 1
        base = episode.scene.base_body_id
        self._trail.append((float(episode.data.xpos[base, 0]), float(episode.data.xpos[base, 1])))
        self._encoder.add(self._frame(episode, state, state.outcome))
        self._pending = None
        self._encoder.close()
        self._write_still(episode, state)
        if self._renderer is not None:
            self._renderer.close()
        self._renderer = None

    def _write_still(self, episode: Episode, state: RunState) -> None:
        from robot_nav.render.plan_image import write_png

        aspect = self._view_width / self.params.height
        still = self._view(episode, overview_camera(self._extent, aspect), state)
        lines = [episode.scenario.name, f"outcome: {state.outcome}   t = {episode.data.time:.2f} s"]
        assert self.still_path is not None
        write_png(self.still_path, caption(still, lines))


@dataclass(frozen=True)
class VideoSpec:
    """Which runs to record and how: a picklable recipe for video observers, so worker
    processes can build them. A sweep records every ``every``-th task (0, every, ...)."""

    params: VideoParams = VideoParams()
    every: int = 1

    def __post_init__(self) -> None:
        if self.every < 1:
            raise RenderError(f"record every N-th task needs N >= 1, got {self.every}")

    def records(self, task_index: int) -> bool:
        """Whether task ``task_index`` of a sweep is recorded."""
        return task_index % self.every == 0

    def observers(self, out_dir: Path) -> list[VideoRecorder]:
        """A fresh recorder writing into ``out_dir`` (one per run)."""
        return [VideoRecorder(self.params, out_dir)]
