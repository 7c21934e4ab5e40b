"""A pytest plugin: scenario and sweep files as test items, so CI jobs get pytest's
reports (``--junitxml``), selection (``-k``), ``-x`` and pytest-xdist's ``-n`` for free.

    pytest --robot-nav scenarios/

With ``--robot-nav``, every ``*.yaml`` / ``*.yml`` file pytest collects (the paths given
on the command line, walked as pytest walks them) becomes one test item: a scenario file
passes when its run meets its ``expect``, a sweep file (one with ``tasks:``) when the
sweep meets its ``expect`` (or, without one, when it ran). A failure says the outcome, the
expectation, the arrival time and each collision; an invalid file fails with its one-line
error. Without ``--robot-nav`` the plugin collects nothing. It is registered under the
``pytest11`` entry point, so installing robot_nav installs it; it imports nothing of the
simulation until a file is collected, so other pytest sessions of the environment pay
nothing for it.
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pytest

from robot_nav.errors import RobotNavError

if TYPE_CHECKING:
    from robot_nav.records import RunRecord

OPTION = "--robot-nav"


def pytest_addoption(parser: pytest.Parser) -> None:
    """Add ``--robot-nav``."""
    group = parser.getgroup("robot-nav", "robot_nav scenarios and sweeps as tests")
    group.addoption(
        OPTION,
        action="store_true",
        default=False,
        help="collect every scenario or sweep *.yaml under the given paths as a test",
    )


def pytest_configure(config: pytest.Config) -> None:
    """With ``--robot-nav``, set up the process to run robot_nav
    (:func:`robot_nav.runtime.set_up`); without it, nothing (numba is not imported)."""
    if config.getoption(OPTION):
        from robot_nav.runtime import set_up

        set_up()


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> pytest.Collector | None:
    """A YAML file becomes a :class:`NavigationFile` when ``--robot-nav`` is given."""
    if not parent.config.getoption(OPTION) or file_path.suffix not in (".yaml", ".yml"):
        return None
    return NavigationFile.from_parent(parent, path=file_path)


class NavigationFailure(Exception):
    """A scenario or sweep missed its expectation; the message says how."""


class NavigationFile(pytest.File):
    """A scenario or sweep file: one item, named after the file."""

    def collect(self) -> Iterator[pytest.Item]:
        """One :class:`ScenarioItem` or :class:`SweepItem` (by whether the file has ``tasks``)."""
        from robot_nav.scenario import load_document
        from robot_nav.sweep.spec import is_sweep_document

        try:
            _, document = load_document(self.path)
        except RobotNavError:
            document = None  # the item reports the error when it runs
        item_type = SweepItem if is_sweep_document(document) else ScenarioItem
        yield item_type.from_parent(self, name=self.path.stem)


class _NavigationItem(pytest.Item):
    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException], style: Any = None) -> str:
        """The expectation that was missed, or the file's one-line error."""
        if isinstance(excinfo.value, NavigationFailure | RobotNavError):
            return str(excinfo.value)
        return str(super().repr_failure(excinfo))

    def reportinfo(self) -> tuple[Path, int, str]:
        return self.path, 0, f"robot-nav: {self.name}"


class ScenarioItem(_NavigationItem):
    """Runs one scenario file headless."""

    def runtest(self) -> None:
        """Run the scenario. Raises NavigationFailure when it misses its ``expect`` and the
        file's RobotNavError when it is invalid."""
        from robot_nav.scenario import load_scenario
        from robot_nav.sim.runner import run_scenario

        record = run_scenario(load_scenario(self.path)).record()
        if not record.passed:
            raise NavigationFailure(failure_message(self.path, record))


def failure_message(path: Path, record: RunRecord) -> str:
    """Why the run of scenario file ``path`` missed its ``expect``, read from its record
    (as its result file holds it): the outcome, the expectation, the arrival and sim
    times, each collision, the error and why the navigator ended the run."""
    arrival = f"{record.arrival_time_s:.2f} s" if record.arrival_time_s is not None else "none"
    lines = [
        f"{path}: outcome {record.outcome}, expected {record.expected}; "
        f"arrival {arrival}, sim time {record.sim_time_s:.2f} s",
    ]
    for event in record.collisions:
        x_m, y_m = event.position
        lines.append(
            f"  collision at {event.time_s:.3f} s: {event.robot_geom} with {event.other_geom} "
            f"at ({x_m:.2f}, {y_m:.2f}) m"
        )
    if record.error is not None:
        lines.append(f"  error: {record.error}")
    if record.navigation.end_reason is not None:
        lines.append(f"  navigator: {record.navigation.end_reason}")
    return "\n".join(lines)


def _expectation(expect: Any) -> str:
    parts = []
    if expect.min_success is not None:
        parts.append(f"success >= {100 * expect.min_success:.1f} %")
    if expect.max_collisions is not None:
        parts.append(f"at most {expect.max_collisions} tasks with a collision")
    return " and ".join(parts)


class SweepItem(_NavigationItem):
    """Runs one sweep file in this process (one worker)."""

    def runtest(self) -> None:
        """Run the sweep into a temporary folder. Raises NavigationFailure when it misses
        its ``expect`` and the file's RobotNavError when it is invalid."""
        from robot_nav.sweep.backends import LocalBackend
        from robot_nav.sweep.runner import run_sweep
        from robot_nav.sweep.spec import load_sweep

        sweep = load_sweep(self.path)
        with (
            tempfile.TemporaryDirectory(prefix="robot-nav-sweep-") as out,
            LocalBackend(workers=1) as backend,
        ):
            run = run_sweep(sweep, out, backend)
        if run.expect_met:
            return
        summary = run.summary
        low, high = summary.success_ci95 or (0.0, 1.0)
        raise NavigationFailure(
            f"{self.path}: success {100 * (summary.success_rate or 0.0):.1f} % "
            f"[{100 * low:.1f}, {100 * high:.1f}] over {summary.tasks} tasks, "
            f"{summary.collided_tasks} with a collision; expected {_expectation(sweep.expect)}"
        )
