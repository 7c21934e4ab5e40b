"""The checkout's folders, and the user's kernel cache folder as it was when the tests began."""

from __future__ import annotations

from pathlib import Path

from robot_nav.kernel_cache import kernel_cache_dir

REPO_ROOT = Path(__file__).resolve().parents[2]
"""The checkout's root (the folder holding ``pyproject.toml``)."""

MAPS_DIR = REPO_ROOT / "assets" / "maps"
"""The in-repo benchmark maps."""

KERNEL_CACHE_DIR = kernel_cache_dir()
"""The user's kernel cache folder, read when the tests start (``tests/conftest.py``
imports this module before any test moves $XDG_CACHE_HOME): the subprocesses the tests
start load the kernels from it rather than compile them anew."""
