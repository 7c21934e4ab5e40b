"""Videos of runs (off-screen MuJoCo rendering, H.264 MP4) with the plan, the trail, the goal
and collisions drawn into the 3D scene: what the CLI and sweeps use.

This module holds a video's settings (:class:`VideoParams`), the picklable recipe for
recorders in worker processes (:class:`VideoSpec`), and the start of off-screen rendering
(:func:`make_renderer`, :func:`check_rendering`). The recorder itself is
:class:`robot_nav.render.recording.VideoRecorder`; what it draws is in
:mod:`robot_nav.render.overlays`, how it writes files in :mod:`robot_nav.render.encoding`.
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import mujoco

import robot_nav
from robot_nav.errors import RenderError, first_line

if TYPE_CHECKING:
    from robot_nav.render.recording import ProgressCallback, VideoRecorder

CAMERAS = ("overview", "follow", "both")
MIN_SIZE_PX = 16
"""The smallest video width and height (each must also be even, for yuv420p)."""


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
        small = self.width < MIN_SIZE_PX or self.height < MIN_SIZE_PX
        if small or self.width % 2 or self.height % 2:
            raise RenderError(
                f"video width and height (--width, --height) must be even and at least "
                f"{MIN_SIZE_PX} x {MIN_SIZE_PX}, got {self.width} x {self.height}"
            )
        if not self.fps > 0:
            raise RenderError(f"video fps (--fps) must be positive, got {self.fps}")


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
        reason = first_line(exc)
        raise RenderError(
            f"cannot start off-screen rendering with MUJOCO_GL={backend!r} ({reason}); {_what_works()}"
        ) from None


OFFSCREEN_BACKENDS = ("egl", "osmesa")
"""The MUJOCO_GL values that render without a display."""
BACKEND_PROBE_TIMEOUT_S = 60
"""How long one backend's trial (a fresh interpreter making a GL context) may take."""
CHECK_RENDER_SIZE_PX = 32
"""The side of the renderer :func:`check_rendering` starts."""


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
                [sys.executable, "-c", probe], env=env, capture_output=True, timeout=BACKEND_PROBE_TIMEOUT_S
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
    make_renderer(model, CHECK_RENDER_SIZE_PX, CHECK_RENDER_SIZE_PX).close()


@dataclass(frozen=True)
class VideoSpec:
    """Which runs to record and how: a picklable recipe for video observers, so worker
    processes can build them. A sweep records every ``every``-th task (0, every, ...)."""

    params: VideoParams = VideoParams()
    every: int = 1

    def __post_init__(self) -> None:
        if self.every < 1:
            raise RenderError(f"recording every N-th task (--video-every N) needs N >= 1, got {self.every}")

    def records(self, task_index: int) -> bool:
        """Whether task ``task_index`` of a sweep is recorded."""
        return task_index % self.every == 0

    def observers(self, out_dir: Path, on_progress: ProgressCallback | None = None) -> list[VideoRecorder]:
        """A fresh recorder writing into ``out_dir`` (one per run), telling ``on_progress``
        (if given) of each frame."""
        from robot_nav.render.recording import VideoRecorder

        return [VideoRecorder(self.params, out_dir, on_progress)]
