"""The sweep's plain progress line keeps coming while a task runs (a recorded task can
take minutes), and stops with the last task."""

from __future__ import annotations

import io
import time

from robot_nav.cli.sweep import ProgressDisplay


def _lines(stream: io.StringIO) -> list[str]:
    return stream.getvalue().splitlines()


def test_the_line_repeats_while_no_task_finishes_and_stops_at_the_last() -> None:
    stream = io.StringIO()
    display = ProgressDisplay("room", every_s=0.02, stream=stream)
    try:
        display(0, 1, 0)
        deadline = time.monotonic() + 30.0
        while len(_lines(stream)) < 3 and time.monotonic() < deadline:
            time.sleep(0.01)
        waiting = _lines(stream)
        assert len(waiting) >= 3, waiting  # the first line and two repeats, no task finished
        assert all(line.startswith("room: 0/1 tasks, success -, ") for line in waiting)
        display(1, 1, 1)
    finally:
        display.close()
    final = _lines(stream)
    assert final[-1].startswith("room: 1/1 tasks, success 100.0 %, ")
    time.sleep(0.1)
    assert _lines(stream) == final  # nothing after the last task
