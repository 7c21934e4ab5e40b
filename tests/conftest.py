"""Shared fixtures and helpers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

from robot_nav.grid import GridSpec, InflatedGrid, OccupancyGrid, inflate
from robot_nav.kernel_cache import CACHE_DIR_ENV, kernel_cache_dir
from robot_nav.runtime import set_up

settings.register_profile(
    "robot_nav", deadline=None, suppress_health_check=[HealthCheck.too_slow], print_blob=True
)
settings.load_profile("robot_nav")
"""Hypothesis without deadlines or the too-slow health check, on any machine: a test's
speed is the machine's (a first example also loads compiled kernels), never its verdict."""

REPO_ROOT = Path(__file__).resolve().parents[1]
MAPS_DIR = REPO_ROOT / "assets" / "maps"
KERNEL_CACHE_DIR = kernel_cache_dir()
"""The user's kernel cache folder, read before any test moves $XDG_CACHE_HOME: the
subprocesses the tests start load the kernels from it rather than compile them anew."""


def grid_from_rows(
    rows_top_down: list[str], resolution_m: float = 1.0, radius_m: float = 0.0
) -> InflatedGrid:
    """A grid drawn as text ('#' occupied, '?' unknown, anything else free), first string
    at the top, inflated by ``radius_m``."""
    occupied = np.array([[ch == "#" for ch in row] for row in rows_top_down])[::-1]
    unknown = np.array([[ch == "?" for ch in row] for row in rows_top_down])[::-1]
    spec = GridSpec(len(rows_top_down), len(rows_top_down[0]), resolution_m)
    return inflate(OccupancyGrid.from_masks(spec, occupied, unknown), radius_m)


def grid_from_mask(occupied: np.ndarray, resolution_m: float = 1.0) -> InflatedGrid:
    """A grid from a boolean occupied mask (row 0 at the bottom), not inflated."""
    spec = GridSpec(occupied.shape[0], occupied.shape[1], resolution_m)
    return inflate(OccupancyGrid.from_masks(spec, occupied), 0.0)


IMPLY_SLOW = ("gl", "ray", "wheel")
"""Markers whose tests are slow as well (a GL context, a Ray cluster, a wheel build):
``pytest -m "not slow"`` leaves them out, and ``-m "not gl"`` (say) just those."""


def pytest_configure(config: pytest.Config) -> None:
    """The test process is an entry point: robot_nav's kernel cache and work clock set up
    before any test calls a kernel (:func:`robot_nav.runtime.set_up`)."""
    set_up()


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark every test that carries one of :data:`IMPLY_SLOW` slow too."""
    for item in items:
        implied = any(item.get_closest_marker(name) for name in IMPLY_SLOW)
        if implied and item.get_closest_marker("slow") is None:
            item.add_marker(pytest.mark.slow)


@pytest.fixture(autouse=True)
def user_cache_in_tmp(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch) -> None:
    """Hints shown once per user remember it under $XDG_CACHE_HOME: keep that out of the
    real home and fresh for every test (the compiled kernels stay in the user's folder,
    named by $ROBOT_NAV_CACHE_DIR, unless a test gives them a folder of its own)."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("xdg_cache")))
    monkeypatch.setenv(CACHE_DIR_ENV, str(KERNEL_CACHE_DIR))


@pytest.fixture
def maps_dir() -> Path:
    """The in-repo benchmark maps folder (assets/maps); a missing folder fails the test."""
    assert MAPS_DIR.is_dir(), f"benchmark maps not found at {MAPS_DIR}"
    return MAPS_DIR
