"""Hearing numba compile robot_nav's kernels: :func:`compile_listener` tells a caller (the
CLI) when a compile actually happens, so that it can say why the first run is slow; this
module prints nothing."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator

from numba.core import event as numba_event

COMPILE_EVENT = "numba:compile"
"""numba's event (numba.core.event) broadcast around each compile of a dispatcher: after
a miss in its on-disk cache, never for a load from that cache or a signature already
compiled in this process."""


class _CompileListener(numba_event.Listener):
    """Passes the start of each compile of a ``package`` function on to a callback."""

    def __init__(self, on_compile: Callable[[str], None], package: str) -> None:
        self._on_compile = on_compile
        self._package = package

    def on_start(self, event: numba_event.Event) -> None:
        data = event.data if isinstance(event.data, dict) else {}
        py_func = getattr(data.get("dispatcher"), "py_func", None)
        module = getattr(py_func, "__module__", None) or ""
        if module == self._package or module.startswith(self._package + "."):
            self._on_compile(f"{module}.{py_func.__qualname__}")

    def on_end(self, event: numba_event.Event) -> None:
        """Nothing: the callback hears of the start only."""


@contextlib.contextmanager
def compile_listener(on_compile: Callable[[str], None], package: str = "robot_nav") -> Iterator[None]:
    """While the block runs, call ``on_compile(name)`` (module and qualified name of the
    function) each time numba begins compiling a function of ``package`` in this
    process: a search kernel variant (see :func:`search_kernel`), or any other of the
    package's compiled kernels (costmap, smoothing, control). Nothing is called when a
    kernel loads from numba's on-disk cache or is already compiled in this process, so a
    call means the cache was empty (a first run) or stale (the kernel's source changed).
    A kernel compiled inside another kernel's compile is reported too, after it; compiles
    in other processes (sweep workers) are not seen."""
    with numba_event.install_listener(COMPILE_EVENT, _CompileListener(on_compile, package)):
        yield
