"""Videos of runs (off-screen MuJoCo rendering, H.264 MP4) with the plan, the trail, the goal
and collisions drawn into the 3D scene: what the CLI and sweeps use.

This module holds the picklable recipe for recorders in worker processes
(:class:`VideoSpec`) and names a video's settings (:class:`VideoParams`, declared in
:mod:`robot_nav.render.video_params`); it imports neither MuJoCo nor GL at import, so
the CLI can offer its options cheaply (the recorder is imported when one is made).
Off-screen rendering starts in :mod:`robot_nav.render.offscreen`. The recorder itself is
:class:`robot_nav.render.recording.VideoRecorder`; what it draws is in
:mod:`robot_nav.render.overlays`, how it writes files in :mod:`robot_nav.render.encoding`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from robot_nav.errors import RenderError
from robot_nav.render.video_params import CAMERAS, MIN_SIZE_PX, VideoParams

__all__ = ["CAMERAS", "MIN_SIZE_PX", "VideoParams", "VideoSpec"]

if TYPE_CHECKING:
    from robot_nav.render.recording import ProgressCallback, VideoRecorder


@dataclass(frozen=True)
class VideoSpec:
    """Which runs to record and how: a picklable recipe for video observers, so worker
    processes can build them. A sweep records every ``every``-th task (0, every, ...)."""

    params: VideoParams = field(default_factory=VideoParams)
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
