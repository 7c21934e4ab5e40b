"""A sweep leaves nothing behind: killed with SIGKILL, its pool workers, their fork
server and multiprocessing's resource tracker are gone within seconds; stopped with
Ctrl-C (SIGINT to the terminal's process group) or SIGTERM, it exits 130 / 143 with one
line saying so, every finished row on disk, and ``--resume`` completes it."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.helpers import REPO_ROOT
from tests.sweep.scenes import write_room_sweep
from tests.timeouts import EXIT_S, RUN_S

TASKS = 24

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc (Linux)"),
]


def _session(sid: int) -> list[str]:
    """The live processes of session ``sid`` (zombies left out): 'pid command' each."""
    alive = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            text = stat.read_text()
            command = (stat.parent / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:  # gone meanwhile
            continue
        fields = text[text.rindex(")") + 2 :].split()
        state, session = fields[0], int(fields[3])
        if session == sid and state not in ("Z", "X"):
            alive.append(f"{stat.parent.name} {command[:120]}")
    return alive


def _kill_session(sid: int) -> None:
    """SIGKILL whatever of session ``sid`` is still alive (a failed test's leftovers)."""
    for entry in _session(sid):
        with contextlib.suppress(ProcessLookupError):
            os.kill(int(entry.split()[0]), signal.SIGKILL)


def _wait_until_gone(sid: int) -> list[str]:
    """The processes of session ``sid`` still alive after waiting for them at most
    EXIT_S (an empty list as soon as none is)."""
    deadline = time.monotonic() + EXIT_S
    left = _session(sid)
    while left and time.monotonic() < deadline:
        time.sleep(0.1)
        left = _session(sid)
    return left


def _start(folder: Path, *extra: str) -> subprocess.Popen[bytes]:
    """``robot-nav sweep room.yaml --workers 2`` in ``folder``, in a session of its own
    (as a terminal's foreground job is in a process group of its own)."""
    env = {**os.environ, "PYTHONPATH": str(REPO_ROOT)}
    command = [sys.executable, "-m", "robot_nav", "sweep", "room.yaml", "--workers", "2", "--out", "out"]
    command += extra
    with (folder / "stdout.txt").open("wb") as out, (folder / "stderr.txt").open("wb") as err:
        return subprocess.Popen(command, cwd=folder, env=env, stdout=out, stderr=err, start_new_session=True)


def _rows(folder: Path) -> list[dict[str, object]]:
    path = folder / "out" / "results.jsonl"
    return [json.loads(line) for line in path.read_text().splitlines()] if path.exists() else []


def _wait_for_a_row(process: subprocess.Popen[bytes], folder: Path) -> None:
    """Wait until the sweep has written its first row, with its workers running."""
    deadline = time.monotonic() + RUN_S
    path = folder / "out" / "results.jsonl"
    while not (path.exists() and path.read_text().strip()):
        assert process.poll() is None, (folder / "stderr.txt").read_text()
        assert time.monotonic() < deadline, "no row written in time"
        time.sleep(0.05)
    # the sweep's process, the resource tracker, the fork server and two workers
    assert len(_session(process.pid)) >= 4, _session(process.pid)


@pytest.fixture
def sweep_folder(tmp_path: Path) -> Path:
    """A folder holding ``room.yaml``: :data:`TASKS` tasks in the tiny walled room."""
    write_room_sweep(tmp_path, f"tasks: {{count: {TASKS}, seed: 3, min_distance: 1.5, clearance: 0.3}}\n")
    return tmp_path


def test_a_killed_sweep_leaves_no_process_behind(sweep_folder: Path) -> None:
    process = _start(sweep_folder)
    try:
        _wait_for_a_row(process, sweep_folder)
        assert len(_rows(sweep_folder)) < TASKS, "the sweep finished before it could be killed"
        process.kill()
        process.wait(timeout=EXIT_S)
        assert _wait_until_gone(process.pid) == []
    finally:
        if process.poll() is None:
            process.kill()
        _kill_session(process.pid)


@pytest.mark.parametrize(
    ("name", "to_group", "resume"),
    # Ctrl-C reaches the whole group; a service manager the process. --resume does not
    # depend on what stopped the sweep: it is run after one of the two
    [("SIGINT", True, True), ("SIGTERM", False, False)],
)
def test_a_stopped_sweep_keeps_its_rows_says_so_in_one_line_and_resumes(
    sweep_folder: Path, name: str, to_group: bool, resume: bool
) -> None:
    process = _start(sweep_folder)
    try:
        _wait_for_a_row(process, sweep_folder)
        (os.killpg if to_group else os.kill)(process.pid, signal.Signals[name])
        code = process.wait(timeout=RUN_S)
    finally:
        if process.poll() is None:
            process.kill()
        _kill_session(process.pid)
    stderr = (sweep_folder / "stderr.txt").read_text()
    assert code == 128 + signal.Signals[name], stderr
    assert "Traceback" not in stderr
    lines = stderr.strip().splitlines()
    stopped = [line for line in lines if "stopped" in line]
    assert stopped == [lines[-1]], stderr
    assert lines[-1] == (
        f"robot-nav sweep: stopped by {name}; the finished tasks are in results.jsonl under out/; "
        "add --resume to run the rest"
    )
    assert _wait_until_gone(process.pid) == []

    kept = {row["task"]: row for row in _rows(sweep_folder)}  # every line is a whole row
    assert 1 <= len(kept) < TASKS
    if not resume:
        return
    resumed = _start(sweep_folder, "--resume")
    assert resumed.wait(timeout=RUN_S) == 0, (sweep_folder / "stderr.txt").read_text()
    rows = _rows(sweep_folder)
    assert sorted(row["task"] for row in rows) == list(range(TASKS))
    final = {row["task"]: row for row in rows}
    assert all(final[index] == row for index, row in kept.items())
    assert (sweep_folder / "out" / "summary.json").exists()
