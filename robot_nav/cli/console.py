"""What the CLI commands share on the console: progress lines that suit where stderr goes,
the notice that numba is compiling the kernels, and hints shown once per user.

Part of the CLI (it prints); library code reports through callbacks instead.
"""

from __future__ import annotations

import contextlib
import os
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TextIO

PLAIN_PROGRESS_EVERY_S = 5.0
"""Seconds between progress lines when stderr is not a terminal (CI logs)."""

COMPILE_NOTICE = "compiling the numba kernels (first run only, up to half a minute)..."
"""Shown once, on stderr, when a command has to compile a kernel (an empty or stale
numba cache); never when the kernels load from the cache."""

HINT_MARKERS_DIR = "hints"
"""Folder under :func:`user_cache_dir` holding one empty file per hint already shown."""


def is_terminal(stream: TextIO) -> bool:
    """True when ``stream`` is an interactive terminal (False for a pipe, a file, a CI
    log or a closed stream)."""
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):
        return False


class ProgressLine:
    """One progress line on ``stream`` (stderr by default).

    On a terminal the line is redrawn in place (a carriage return, padded over a longer
    previous text) at most every ``terminal_every_s`` seconds. Anywhere else (a pipe, a
    file, a CI log) it is a plain line, at most every ``plain_every_s`` seconds, so a log
    gets neither carriage returns nor a flood. The first and the last (``last=True``)
    states are always shown; the last ends the line.
    """

    def __init__(
        self,
        stream: TextIO | None = None,
        plain_every_s: float = PLAIN_PROGRESS_EVERY_S,
        terminal_every_s: float = 0.0,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.stream = sys.stderr if stream is None else stream
        self.interactive = is_terminal(self.stream)
        self.every_s = terminal_every_s if self.interactive else plain_every_s
        self.clock = clock
        self._shown_s: float | None = None
        self._width = 0

    def show(self, text: str, last: bool = False) -> bool:
        """Show ``text`` as the current progress (``last``: the final state). Returns
        whether anything was written."""
        now = self.clock()
        if not last and self._shown_s is not None and now - self._shown_s < self.every_s:
            return False
        self._shown_s = now
        if self.interactive:
            end = "\n" if last else ""
            print(f"\r{text.ljust(self._width)}", end=end, file=self.stream, flush=True)
            self._width = 0 if last else len(text)
        else:
            print(text, file=self.stream, flush=True)
        return True


def _compile_tool_kernels() -> None:
    from robot_nav.sim.warmup import warm_up_tool_kernels

    warm_up_tool_kernels()


@contextlib.contextmanager
def compile_notice(
    stream: TextIO | None = None,
    notice: str = COMPILE_NOTICE,
    also_compile: Callable[[], None] = _compile_tool_kernels,
) -> Iterator[None]:
    """While the block runs, print ``notice`` once on ``stream`` (stderr) at the moment
    numba starts compiling one of robot_nav's kernels in this process; nothing when
    every kernel loads from numba's cache or is compiled already.

    When the notice was shown and the block ends without an error, ``also_compile`` runs
    (by default :func:`robot_nav.sim.warmup.warm_up_tool_kernels`: the kernels of the
    commands that run no episode, such as ``import-map``), still under the notice, so
    that the notice's "first run only" holds: a later command finds its kernels cached
    whichever command compiled first."""
    from robot_nav.planning.kernels import compile_listener

    shown = False

    def announce(name: str) -> None:
        nonlocal shown
        if shown:
            return
        shown = True
        with contextlib.suppress(OSError, ValueError):  # a closed stderr must not fail a compile
            print(notice, file=sys.stderr if stream is None else stream, flush=True)

    with compile_listener(announce):
        yield
        if shown:
            also_compile()


def user_cache_dir() -> Path:
    """``$XDG_CACHE_HOME/robot_nav`` (when that is an absolute path), else
    ``~/.cache/robot_nav``. Raises RuntimeError when there is no home directory."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    root = Path(base) if base and Path(base).is_absolute() else Path.home() / ".cache"
    return root / "robot_nav"


def first_time_for_user(hint: str, cache_dir: Path | None = None) -> bool:
    """True the first time ``hint`` (a file name) is asked about for this user, which is
    then remembered by an empty marker file under ``cache_dir`` (default
    :func:`user_cache_dir`); False afterwards. When the marker cannot be read or written
    (no home, a read-only cache) the answer is True: the hint is shown, never an error."""
    try:
        marker = (user_cache_dir() if cache_dir is None else cache_dir) / HINT_MARKERS_DIR / hint
        if marker.exists():
            return False
        marker.parent.mkdir(parents=True, exist_ok=True)
        marker.touch()
    except (OSError, RuntimeError):
        pass
    return True
