"""The files a recording writes: ``<name>.mp4`` (H.264, yuv420p, encoded on a thread through
imageio-ffmpeg) and the still ``<name>.png``."""

from __future__ import annotations

import queue
import threading
from pathlib import Path

import numpy as np

from robot_nav.errors import RenderError

VIDEO_CODEC = "libx264"
PIXEL_FORMAT = "yuv420p"
MACRO_BLOCK_PX = 2
"""Frame sizes need only be even (yuv420p), so ffmpeg is not asked to pad to 16."""
ENCODER_QUEUE_FRAMES = 16
"""Frames waiting for the encoding thread before the recorder blocks."""


class Mp4Encoder:
    """Encodes frames on a thread: H.264, yuv420p, MP4."""

    def __init__(self, path: Path, fps: float, quality: int) -> None:
        import imageio.v2 as imageio

        path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = imageio.get_writer(
            str(path),
            fps=fps,
            codec=VIDEO_CODEC,
            pixelformat=PIXEL_FORMAT,
            quality=quality,
            macro_block_size=MACRO_BLOCK_PX,
            format="FFMPEG",
        )
        self._queue: queue.Queue[np.ndarray | None] = queue.Queue(maxsize=ENCODER_QUEUE_FRAMES)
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
        """Queue a frame (blocks while the queue is full)."""
        self._queue.put(frame)

    def close(self) -> None:
        """Encode what is queued and close the file. Raises RenderError if encoding failed."""
        self._queue.put(None)
        self._thread.join()
        if self._error is not None:
            raise RenderError(f"video encoding failed: {self._error}")


class ClipFiles:
    """``<name>.mp4`` and ``<name>.png`` in ``out_dir``: the MP4's encoder starts at once."""

    def __init__(self, out_dir: Path, name: str, fps: float, quality: int) -> None:
        self.video_path = out_dir / f"{name}.mp4"
        self.still_path = out_dir / f"{name}.png"
        self._encoder = Mp4Encoder(self.video_path, fps, quality)

    def add_frame(self, frame: np.ndarray) -> None:
        """Append a frame to the MP4."""
        self._encoder.add(frame)

    def close_video(self) -> None:
        """Finish the MP4. Raises RenderError if encoding failed."""
        self._encoder.close()

    def write_still(self, image: np.ndarray) -> None:
        """Write the still PNG."""
        from robot_nav.render.plan_image import write_png

        write_png(self.still_path, image)
