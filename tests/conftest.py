"""Shared fixtures, markers and the hypothesis profile. Shared values and functions are in
:mod:`tests.helpers`: import them from there, never from this module."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from functools import cache
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from robot_nav.control.registry import controller_registry
from robot_nav.kernel_cache import CACHE_DIR_ENV
from robot_nav.planning.registry import planner_registry
from robot_nav.runtime import set_up
from robot_nav.scenario import load_scenario
from robot_nav.sim.result import RunResult
from robot_nav.sim.runner import run_scenario
from tests.helpers import KERNEL_CACHE_DIR, MAPS_DIR, REPO_ROOT
from tests.sweep.scenes import write_room_sweep

settings.register_profile(
    "robot_nav", deadline=None, suppress_health_check=[HealthCheck.too_slow], print_blob=True
)
settings.load_profile("robot_nav")
"""Hypothesis without deadlines or the too-slow health check, on any machine: a test's
speed is the machine's (a first example also loads compiled kernels), never its verdict."""

IMPLY_SLOW = ("gl", "ray", "wheel")
"""Markers whose tests are slow as well (a GL context, a Ray cluster, a wheel build):
``pytest -m "not slow"`` leaves them out, and ``-m "not gl"`` (say) just those."""


def pytest_configure(config: pytest.Config) -> None:
    """The test process is an entry point: robot_nav's kernel cache and work clock set up
    before any test calls a kernel (:func:`robot_nav.runtime.set_up`)."""
    set_up()


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark every test that carries one of :data:`IMPLY_SLOW` slow too. In a pytest-xdist
    worker (``-n``), the slow tests come first, in their order: the fast ones then fill the
    gaps, and no worker is left with a long test at the end while the others are idle."""
    for item in items:
        implied = any(item.get_closest_marker(name) for name in IMPLY_SLOW)
        if implied and item.get_closest_marker("slow") is None:
            item.add_marker(pytest.mark.slow)
    if hasattr(config, "workerinput"):
        items.sort(key=lambda item: item.get_closest_marker("slow") is None)


@pytest.fixture(autouse=True)
def process_registries_restored() -> Iterator[None]:
    """A planner or controller a test registers in the process-wide registries is gone
    after it: a later test in the same worker (a sweep on Ray, say, whose workers are
    handed every registered plugin) never meets a test module's plugin."""
    registries = (planner_registry(), controller_registry())
    before = [set(registry.registered) for registry in registries]
    yield
    for registry, names in zip(registries, before, strict=True):
        for name in set(registry.registered) - names:
            registry.unregister(name)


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


@pytest.fixture(scope="session")
def room_sweep(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``room.yaml``: the default 4 tasks in the tiny walled room of
    :mod:`tests.sweep.scenes`, beside its ``room.xml``; written once for the session, so
    read it and write nothing beside it (a test's own files go into its ``tmp_path``)."""
    return write_room_sweep(tmp_path_factory.mktemp("room"))


@pytest.fixture(scope="session")
def bundled_run() -> Callable[[str], RunResult]:
    """``bundled_run(name)``: what ``run_scenario`` gives for the bundled scenario
    ``scenarios/<name>.yaml``, run once per test process and shared by every test that asks
    (a frozen result: read it, change nothing in it)."""

    @cache
    def run(name: str) -> RunResult:
        return run_scenario(load_scenario(REPO_ROOT / "scenarios" / f"{name}.yaml"))

    return run
