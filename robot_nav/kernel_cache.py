"""Where robot_nav's compiled numba kernels are cached: a folder of robot_nav's own, per
user, never inside the installed package.

numba caches a ``cache=True`` kernel in ``__pycache__`` beside its source file by default:
in an installed robot_nav that is site-packages, where ``pip uninstall`` does not know the
files (``site-packages/robot_nav/`` survives it and shadows a later editable install) and
a read-only site-packages cannot hold them. :func:`use_robot_nav_folder` registers a cache
locator of robot_nav's own with numba (:class:`RobotNavCacheLocator`, tried before
numba's own locators) that claims robot_nav's own source files only and puts their
kernels in :func:`kernel_cache_dir`. Every other library's kernels go where numba's own
settings (``NUMBA_CACHE_DIR``, ``__pycache__``, ...) put them, as before.

A kernel of robot_nav's is fresh in the cache while its own file and the files of the
robot_nav kernels and named inputs it uses are unchanged (:func:`kernel_source_files`):
numba's own locators stamp a kernel with its own file only, so that a cached kernel would
keep the old code of a kernel it calls from another file after an edit of that file.

Importing this module changes nothing in numba: :func:`robot_nav.runtime.set_up` (which
every entry point calls) registers the locator.
"""

from __future__ import annotations

import functools
import hashlib
import os
import sys
import tempfile
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from types import ModuleType
from typing import Any

from numba.core import caching
from numba.core.dispatcher import Dispatcher

CACHE_DIR_ENV = "ROBOT_NAV_CACHE_DIR"
"""The environment variable naming the folder robot_nav's compiled kernels are cached in
(read when a kernel's cache is located: when its module is imported after
:func:`use_robot_nav_folder`, or by that call for a kernel imported before it)."""

_PACKAGE_DIR = Path(__file__).resolve().parent
"""The robot_nav package this module belongs to: the locator claims the files under it."""


def kernel_cache_dir(environ: Mapping[str, str] | None = None) -> Path:
    """The folder robot_nav's compiled kernels are cached in: ``$ROBOT_NAV_CACHE_DIR``
    when set, else ``$NUMBA_CACHE_DIR`` when set (numba's own setting for every library's
    kernels), else ``$XDG_CACHE_HOME/robot_nav/numba``, else ``~/.cache/robot_nav/numba``.
    ``environ`` defaults to ``os.environ``. Never raises: without a home folder, the
    system's temporary folder stands in for it."""
    env = os.environ if environ is None else environ
    for name in (CACHE_DIR_ENV, "NUMBA_CACHE_DIR"):
        if env.get(name):
            return Path(env[name]).expanduser()
    if env.get("XDG_CACHE_HOME"):
        return Path(env["XDG_CACHE_HOME"]) / "robot_nav" / "numba"
    try:
        return Path.home() / ".cache" / "robot_nav" / "numba"
    except RuntimeError:  # no home folder to be found
        return _fallback_dir()


def _fallback_dir() -> Path:
    """A per-user folder under the system's temporary folder, for when the cache folder
    cannot be written."""
    user = os.getuid() if hasattr(os, "getuid") else "user"
    return Path(tempfile.gettempdir()) / f"robot_nav-{user}" / "numba"


def is_robot_nav_source(py_file: str) -> bool:
    """True when ``py_file`` is a source file of this robot_nav package."""
    try:
        return Path(py_file).resolve().is_relative_to(_PACKAGE_DIR)
    except (OSError, ValueError):
        return False


class RobotNavCacheLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):  # type: ignore[misc]
    """numba's cache locator for robot_nav's own kernels: ``kernel_cache_dir()`` plus
    numba's per-source-folder subfolder (``<folder>_<hash of its path>``), so an installed
    and an editable robot_nav never share a file. A kernel whose file is not robot_nav's
    is left to numba's other locators."""

    def __init__(self, py_func: object, py_file: str, root: Path | None = None) -> None:
        self._py_file = py_file
        self._py_func = py_func
        self._lineno = py_func.__code__.co_firstlineno  # type: ignore[attr-defined]
        base = kernel_cache_dir() if root is None else root
        self._cache_path = str(base / self.get_suitable_cache_subpath(py_file))

    def get_cache_path(self) -> str:
        """The folder this kernel's index and data files go in."""
        return self._cache_path

    def get_source_stamp(self) -> object:
        """The freshness of this kernel's source: its own file's stamp, as numba's own
        locators have it (a hash of its bytes), when it uses no kernel or named input of
        another robot_nav file; else that and the (file, SHA-256 of its bytes) of each of
        those files (:func:`kernel_source_files`), so that an edit of any of them makes
        the cached kernel stale."""
        own = super().get_source_stamp()
        others = kernel_source_files(self._py_func)
        if not others:
            return own
        return own, tuple(_file_stamp(path) for path in others)

    @classmethod
    def from_function(cls, py_func: object, py_file: str) -> RobotNavCacheLocator | None:
        """A locator for a kernel of robot_nav's (None for anyone else's), in the cache
        folder, else (that folder cannot be written) in a per-user temporary folder; None
        when neither can be written (numba's own locators decide then)."""
        if not is_robot_nav_source(py_file) or not os.path.exists(py_file):
            return None
        for root in (None, _fallback_dir()):
            locator = cls(py_func, py_file, root)
            try:
                locator.ensure_cache_path()
            except OSError:
                continue
            return locator
        return None


def kernel_source_files(py_func: Callable[..., Any]) -> tuple[str, ...]:
    """The robot_nav source files other than ``py_func``'s own whose code numba may
    compile into ``py_func``'s kernel, sorted: the files of the robot_nav kernels
    (numba dispatchers) and named inputs (NamedTuple classes) among the globals of
    ``py_func``'s module, and so on through those kernels' modules. A name imported into
    the module counts whether or not the kernel uses it (a needless recompile at worst)."""
    own = py_func.__code__.co_filename
    files: set[str] = set()
    pending = [getattr(py_func, "__globals__", {})]
    seen_modules: set[int] = set()
    while pending:
        namespace = pending.pop()
        if id(namespace) in seen_modules:
            continue
        seen_modules.add(id(namespace))
        for value in list(namespace.values()):
            path, inner = _compiled_source(value)
            if path is None or path == own or not is_robot_nav_source(path):
                continue
            files.add(path)
            if inner is not None:
                pending.append(inner)
    return tuple(sorted(files))


def _compiled_source(value: object) -> tuple[str | None, dict[str, Any] | None]:
    """(the source file, the module globals to follow) of a kernel or a NamedTuple class
    that numba can compile into a kernel; (None, None) for anything else."""
    if isinstance(value, Dispatcher):
        return value.py_func.__code__.co_filename, value.py_func.__globals__
    if isinstance(value, type) and issubclass(value, tuple) and hasattr(value, "_fields"):
        module = sys.modules.get(value.__module__)
        return getattr(module, "__file__", None), None
    return None, None


def _file_stamp(path: str) -> tuple[str, bytes]:
    """(the file's name under the package, the SHA-256 of its bytes); a file that cannot
    be read has an empty digest (stale against any stamp taken while it could)."""
    try:
        stat = os.stat(path)
        digest = _digest(path, stat.st_mtime, stat.st_size)
    except OSError:
        digest = b""
    try:
        name = Path(path).resolve().relative_to(_PACKAGE_DIR).as_posix()
    except (OSError, ValueError):
        name = Path(path).name
    return name, digest


@functools.cache
def _digest(path: str, mtime: float, size: int) -> bytes:
    """The SHA-256 of a file's bytes, read again whenever its modification time or size
    (the cache key, with the path) changes."""
    return hashlib.sha256(Path(path).read_bytes()).digest()


def _locator_classes() -> list[type]:
    """numba's list of cache locators, tried in order for each ``cache=True`` kernel when
    its decorator runs. numba 0.59-0.6x name the class holding the list ``_CacheImpl``,
    later ones ``CacheImpl``."""
    impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl
    return impl._locator_classes  # type: ignore[no-any-return]


def is_registered() -> bool:
    """Whether :class:`RobotNavCacheLocator` is in numba's list of locators."""
    return RobotNavCacheLocator in _locator_classes()


def use_robot_nav_folder() -> bool:
    """Cache robot_nav's kernels in :func:`kernel_cache_dir` from now on: put
    :class:`RobotNavCacheLocator` first in numba's list of locators (once) and move the
    cache of every robot_nav kernel already decorated (its module imported before this
    call) to it (:func:`relocate_kernels`). Returns whether the locator was registered by
    this call (False: it was already). ``NUMBA_CACHE_LOCATOR_CLASSES``, when set,
    replaces numba's list, and this one with it: the user's choice wins. Never raises."""
    if is_registered():
        return False
    _locator_classes().insert(0, RobotNavCacheLocator)
    relocate_kernels(module for name, module in list(sys.modules.items()) if _is_robot_nav_module(name))
    return True


def _is_robot_nav_module(name: str) -> bool:
    return name == "robot_nav" or name.startswith("robot_nav.")


def relocate_kernels(modules: Iterable[ModuleType]) -> int:
    """Locate anew the cache of each ``cache=True`` kernel of robot_nav's defined at the
    top level of ``modules`` (numba chose a kernel's locator when its decorator ran, with
    whatever locators numba had then): a kernel already compiled in this process keeps
    its compiled code, and its next compile or cache load uses the locators numba has
    now. Returns the number of kernels whose cache was located anew."""
    relocated = 0
    for module in modules:
        for value in list(vars(module).values()):
            if _needs_locating(value):
                value.enable_caching()
                relocated += 1
    return relocated


def _needs_locating(value: object) -> bool:
    """Whether ``value`` is a caching kernel of robot_nav's whose cache is not located
    by :class:`RobotNavCacheLocator`."""
    if not isinstance(value, Dispatcher):
        return False
    impl = getattr(getattr(value, "_cache", None), "_impl", None)
    if impl is None:  # not cached (numba's NullCache)
        return False
    if isinstance(impl.locator, RobotNavCacheLocator):
        return False
    return is_robot_nav_source(value.py_func.__code__.co_filename)
