"""The one set-up of a process that runs robot_nav: where its compiled kernels are cached
and the clock that leaves kernel loading out of wall-clock fields.

Importing any robot_nav module changes no global state of numba, MuJoCo or the
environment; :func:`set_up` makes the two changes robot_nav needs in numba, explicitly:

- robot_nav's cache locator goes first in numba's list of cache locators, so that every
  ``cache=True`` kernel of robot_nav's is cached in robot_nav's own folder
  (:mod:`robot_nav.kernel_cache`), the kernels of modules imported before the call
  included;
- a listener on numba's compiler lock counts the time spent loading or compiling
  kernels, which :func:`~robot_nav.kernel_clock.work_clock` leaves out
  (:mod:`robot_nav.kernel_clock`).

Every entry point calls it before any kernel runs: the CLI, the pytest plugin (with
``--robot-nav``), the Gymnasium environment, sweep workers (local pool and Ray), and the
public functions that build or run something (``build_world``, ``make_planner``,
``make_controller``, ``warm_up_kernels``, ``run_sweep``). Code that calls a kernel
outside those (a grid or costmap function on its own) calls :func:`set_up` first;
without it, numba caches those kernels where its own settings say (``__pycache__``
beside the modules) and work-clock readings include kernel loading.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from robot_nav import kernel_cache, kernel_clock


@dataclass(frozen=True)
class RuntimeState:
    """What :func:`set_up` has done in this process."""

    kernel_cache_dir: Path
    """The folder robot_nav's kernels are cached in once set up (read from the environment now)."""
    cache_located: bool
    """Whether robot_nav's cache locator is registered with numba."""
    timing_kernel_loads: bool
    """Whether the compiler-lock listener counts kernel loading."""

    @property
    def is_set_up(self) -> bool:
        """Whether both changes are in place."""
        return self.cache_located and self.timing_kernel_loads


def set_up() -> None:
    """Make this process ready to run robot_nav's kernels (see the module docstring).
    Idempotent and cheap after the first call; never raises."""
    if kernel_cache.is_registered() and kernel_clock.is_timing():
        return
    kernel_clock.start_timing()
    kernel_cache.use_robot_nav_folder()


def state() -> RuntimeState:
    """What :func:`set_up` has done in this process (nothing is changed)."""
    return RuntimeState(
        kernel_cache.kernel_cache_dir(), kernel_cache.is_registered(), kernel_clock.is_timing()
    )
