"""The CLI's console helpers: progress lines, the compile notice, once-per-user hints."""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

import numba
import pytest

from robot_nav.cli import main
from robot_nav.cli.console import (
    COMPILE_NOTICE,
    ProgressLine,
    compile_notice,
    first_time_for_user,
    user_cache_dir,
)
from robot_nav.planning import kernels
from robot_nav.planning.search import search_kernel
from tests.timeouts import RUN_S


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


class _Clock:
    def __init__(self) -> None:
        self.now_s = 0.0

    def __call__(self) -> float:
        return self.now_s


def test_progress_off_a_terminal_is_plain_lines_now_and_then() -> None:
    stream, clock = io.StringIO(), _Clock()
    line = ProgressLine(stream, plain_every_s=5.0, clock=clock)
    assert not line.interactive
    shown = []
    for done in range(1, 11):
        clock.now_s = done * 1.0
        shown.append(line.show(f"{done}/10", last=done == 10))
    assert "\r" not in stream.getvalue()
    assert stream.getvalue().splitlines() == ["1/10", "6/10", "10/10"]  # first, every 5 s, last
    assert shown.count(True) == 3


def test_progress_on_a_terminal_is_one_line_redrawn_in_place() -> None:
    stream, clock = _Terminal(), _Clock()
    line = ProgressLine(stream, plain_every_s=5.0, clock=clock)
    assert line.interactive
    line.show("long text")
    line.show("short")
    line.show("done", last=True)
    assert stream.getvalue() == "\rlong text\rshort    \rdone \n"  # padded over the longer text


def test_bench_progress_has_no_carriage_return_off_a_terminal(maps_dir: Path, capsys) -> None:
    arena = maps_dir / "movingai" / "dao" / "arena.map"
    assert main(["bench", str(arena), "--methods", "astar", "--limit", "4"]) == 0
    err = capsys.readouterr().err
    assert "\r" not in err
    assert err.splitlines()[-1] == "  4/4 problems"


def _function_in_module(module: str):  # type: ignore[no-untyped-def]
    """A fresh (never compiled) numba function whose ``__module__`` is ``module``."""
    namespace = {"__name__": module}
    exec("def probe(x):\n    return x + 1\n", namespace)
    return numba.njit(namespace["probe"])


def test_compile_notice_once_and_only_for_a_robot_nav_compile() -> None:
    stream = io.StringIO()
    with compile_notice(stream, also_compile=lambda: None):
        _function_in_module("elsewhere.module")(1)
        assert stream.getvalue() == ""  # not ours
        ours = _function_in_module("robot_nav.compile_probe")
        assert ours(1) == 2
        assert stream.getvalue() == COMPILE_NOTICE + "\n"
        ours(2.5)  # another signature compiles again: no second notice
        _function_in_module("robot_nav.compile_probe")(3)
    assert stream.getvalue() == COMPILE_NOTICE + "\n"
    _function_in_module("robot_nav.compile_probe")(4)  # after the block: nothing heard
    assert stream.getvalue() == COMPILE_NOTICE + "\n"


def test_a_block_that_compiled_then_compiles_the_tool_kernels_too() -> None:
    calls: list[str] = []
    with compile_notice(io.StringIO(), also_compile=lambda: calls.append("tools")):
        assert calls == []
    assert calls == []  # nothing compiled: nothing more either
    with compile_notice(io.StringIO(), also_compile=lambda: calls.append("tools")):
        _function_in_module("robot_nav.compile_probe")(1)
        assert calls == []  # not before the block's own work is done
    assert calls == ["tools"]
    with pytest.raises(KeyError), compile_notice(io.StringIO(), also_compile=lambda: calls.append("tools")):
        _function_in_module("robot_nav.compile_probe")(1)
        raise KeyError("the command failed")
    assert calls == ["tools"]  # a failed command is not held up


TOOL_WARM_UP_PROBE = """
import numpy as np
from robot_nav.planning.kernels import compile_listener
from robot_nav.runtime import set_up
from robot_nav.sim.warmup import warm_up_tool_kernels
from robot_nav.grid.rectangles import cover_with_rectangles

set_up()
warmed, late = [], []
with compile_listener(warmed.append):
    warm_up_tool_kernels()
walls = np.zeros((6, 9), dtype=np.uint8)  # not bool, and sliced: converted as import-map's are
walls[0, :], walls[:, 0], walls[2:5, 4] = 1, 1, 1
with compile_listener(late.append):
    assert len(cover_with_rectangles(walls == 1)) == 3
    cover_with_rectangles(walls.T[::2, :])
print(len(warmed) > 0, late)
"""


def test_the_tool_warm_up_gives_import_map_every_signature_it_calls(tmp_path: Path) -> None:
    # a fresh process and an empty cache: the warm-up compiles, import-map's calls then compile nothing
    paths = [str(Path(__file__).parents[2]), os.environ.get("PYTHONPATH", "")]
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join(path for path in paths if path),
        "ROBOT_NAV_CACHE_DIR": str(tmp_path / "numba_cache"),
    }
    done = subprocess.run(
        [sys.executable, "-c", TOOL_WARM_UP_PROBE], env=env, capture_output=True, text=True, timeout=RUN_S
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["True", "[]"]


def test_compile_listener_is_silent_for_a_kernel_already_compiled() -> None:
    search_kernel(kernels.HEURISTIC_OCTILE, False)
    heard: list[str] = []
    with kernels.compile_listener(heard.append):
        search_kernel(kernels.HEURISTIC_OCTILE, False)
    assert heard == []


def test_a_hint_is_shown_once_per_user(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert user_cache_dir() == tmp_path / "xdg" / "robot_nav"
    assert first_time_for_user("some-hint")
    assert not first_time_for_user("some-hint")
    assert first_time_for_user("another-hint")
    assert (tmp_path / "xdg" / "robot_nav" / "hints" / "some-hint").is_file()


def test_a_relative_xdg_cache_home_is_ignored(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/cache")
    monkeypatch.setenv("HOME", str(tmp_path))
    assert user_cache_dir() == tmp_path / ".cache" / "robot_nav"


def test_an_unwritable_cache_shows_the_hint_every_time(tmp_path: Path) -> None:
    blocked = tmp_path / "not_a_folder"
    blocked.write_text("a file where the cache folder would go")
    assert first_time_for_user("some-hint", blocked)
    assert first_time_for_user("some-hint", blocked)
    if os.geteuid() != 0:  # root writes into read-only folders
        read_only = tmp_path / "read_only"
        read_only.mkdir(mode=0o500)
        assert first_time_for_user("some-hint", read_only)
        assert first_time_for_user("some-hint", read_only)
