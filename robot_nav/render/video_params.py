"""A video's settings: the camera, the frame size and rate and the encoder's quality.

Imports neither MuJoCo nor GL, so the CLI can offer its options cheaply; the recorder
(:mod:`robot_nav.render.recording`) and the sweep's recipe (:mod:`robot_nav.render.video`)
both read them from here.
"""

from __future__ import annotations

from dataclasses import dataclass

from robot_nav.errors import RenderError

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
