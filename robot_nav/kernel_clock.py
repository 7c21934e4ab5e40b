"""The clock robot_nav's wall-clock fields are measured with: the wall clock, stopped
while numba loads a compiled kernel from its cache or compiles one.

A kernel is loaded (or compiled) the first time a process calls it, which can take far
longer than the call itself: a first plan that searched for 6 ms took half a second of
wall time. Timed with :func:`work_clock`, a plan, an episode or a world build measures
its own work, whichever kernels it happened to be the first to call. The time numba
spent is counted by a listener on numba's ``numba:compiler_lock`` event (numba holds its
compiler lock while it loads or compiles any kernel), registered by :func:`start_timing`
(which :func:`robot_nav.runtime.set_up` calls); it changes nothing in how numba compiles
or caches. Importing this module registers nothing.
"""

from __future__ import annotations

import time

from numba.core import event

COMPILER_LOCK_EVENT = "numba:compiler_lock"
"""numba's event around each time it holds its compiler lock (loading or compiling)."""


class _KernelLoadTimer:
    """The seconds numba held its compiler lock since :meth:`start` (0 before it)."""

    def __init__(self) -> None:
        self._listener = event.TimingListener()
        self._started = False

    @property
    def started(self) -> bool:
        """Whether the listener is registered with numba."""
        return self._started

    def start(self) -> bool:
        """Register the listener with numba (once). Returns whether this call did."""
        if self._started:
            return False
        event.register(COMPILER_LOCK_EVENT, self._listener)
        self._started = True
        return True

    def seconds(self) -> float:
        """Seconds spent loading or compiling kernels since :meth:`start`."""
        return self._listener.duration if self._listener.done else 0.0


_TIMER = _KernelLoadTimer()


def start_timing() -> bool:
    """Count from now on the time this process spends in numba's compiler (idempotent).
    Returns whether this call started it (False: it was counting already)."""
    return _TIMER.start()


def is_timing() -> bool:
    """Whether :func:`start_timing` has been called in this process."""
    return _TIMER.started


def kernel_load_s() -> float:
    """Seconds this process has spent in numba's compiler (loading kernels from the cache
    or compiling them, any library's) since :func:`start_timing`; 0 before it."""
    return _TIMER.seconds()


def work_clock() -> float:
    """A reading in seconds of ``time.perf_counter()`` less :func:`kernel_load_s`: the
    difference of two readings is the wall time between them less the time numba spent
    loading or compiling kernels in between (once :func:`start_timing` has been called;
    before it, the plain wall time). Meaningful only as such a difference, within one
    process (the time of other threads' kernel loads is left out as well)."""
    return time.perf_counter() - kernel_load_s()
