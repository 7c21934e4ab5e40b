"""Which tasks a sweep records: the tasks named with --task/--only whatever --video-every
says, every N-th task otherwise; the one line when videos were asked for and none was
recorded; ``videos/`` in the closing line when videos were written."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import replace
from pathlib import Path

import pytest

from robot_nav.cli import build_parser, main
from robot_nav.cli.sweep import closing_lines
from robot_nav.records import SweepRow
from robot_nav.render.video import VideoParams, VideoSpec
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import recorded_here, run_sweep
from robot_nav.sweep.spec import load_sweep
from robot_nav.sweep.worker import TaskRequest
from tests.sweep.scenes import write_room_sweep


class NotingBackend:
    """Runs every request on one local worker without its recorder, noting which tasks
    were to be recorded."""

    name = "local"
    workers = 1

    def __init__(self) -> None:
        self.inner = LocalBackend(1)
        self.recorded: list[int] = []

    def run(self, requests: Sequence[TaskRequest], world: object = None) -> Iterator[SweepRow]:
        self.recorded += [item.task.index for item in requests if item.video is not None]
        yield from self.inner.run([replace(item, video=None) for item in requests], world)  # type: ignore[arg-type]

    def start(self) -> None:
        self.inner.start()

    def close(self) -> None:
        self.inner.close()


def test_named_tasks_are_recorded_whatever_video_every_says() -> None:
    every_ten = VideoSpec(VideoParams(), every=10)
    assert [i for i in range(25) if recorded_here(every_ten, None, i)] == [0, 10, 20]
    assert recorded_here(every_ten, (17,), 17) and recorded_here(every_ten, (3, 17), 3)
    assert not recorded_here(None, (17,), 17)


def test_a_sweep_of_named_tasks_records_each_of_them(tmp_path: Path) -> None:
    sweep = load_sweep(write_room_sweep(tmp_path, "tasks: {count: 3, seed: 3, min_distance: 1.5}\n"))
    backend = NotingBackend()
    video = VideoSpec(VideoParams(), every=10)
    run = run_sweep(sweep, tmp_path / "out", backend, video=video, only=[1, 2])  # type: ignore[arg-type]
    assert backend.recorded == [1, 2] and run.videos == (1, 2)
    backend = NotingBackend()
    run = run_sweep(sweep, tmp_path / "all", backend, video=video)  # type: ignore[arg-type]
    assert backend.recorded == [0] and run.videos == (0,)
    run = run_sweep(sweep, tmp_path / "all", NotingBackend(), resume=True, video=video)  # type: ignore[arg-type]
    assert run.videos == ()  # every task was in results.jsonl already


def test_the_closing_lines_say_why_no_video_and_list_videos(tmp_path: Path) -> None:
    parser = build_parser()
    resumed = parser.parse_args(["sweep", "s.yaml", "--video", "--resume", "--video-every", "4"])
    lines = closing_lines(resumed, (), tmp_path)
    assert len(lines) == 2 and lines[0].startswith("no video recorded: the tasks --video-every 4 records")
    assert "videos/" not in lines[1]
    failed = parser.parse_args(["sweep", "s.yaml", "--video-failed"])
    assert closing_lines(failed, (), tmp_path)[0].startswith("no video recorded: no task failed")
    written = closing_lines(parser.parse_args(["sweep", "s.yaml", "--video"]), (0,), tmp_path)
    assert len(written) == 1 and written[0].endswith(", videos/)")
    assert closing_lines(parser.parse_args(["sweep", "s.yaml"]), (), tmp_path) == [
        f"results in {tmp_path}/ (results.jsonl, summary.json, summary.md, trajectories.png, outcomes.png)"
    ]


@pytest.mark.gl
def test_task_and_video_record_that_task(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write_room_sweep(tmp_path, "tasks: {count: 2, seed: 3, min_distance: 1.5}\n")
    out = tmp_path / "out"
    video = ["--video", "--width", "96", "--height", "64", "--fps", "2"]
    assert main(["sweep", str(path), "--out", str(out), "--workers", "1", "--task", "1", *video]) == 0
    assert (out / "videos" / "room-0001.mp4").is_file()
    assert capsys.readouterr().out.strip().splitlines()[-1].endswith(", videos/)")
