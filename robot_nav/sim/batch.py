"""Running many scenarios: one result file each, a summary, and no scenario stopping
the others."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robot_nav.errors import RobotNavError, ScenarioError
from robot_nav.records import write_json
from robot_nav.scenario import find_scenarios, load_scenario
from robot_nav.settings import stack_description
from robot_nav.sim.episode import StepObserver, run_episode
from robot_nav.sim.result import RunResult
from robot_nav.sim.runner import prepare_run
from robot_nav.sim.scene import robot_file


@dataclass(frozen=True)
class BatchEntry:
    """One scenario of a batch: its result, or the error that kept it from running."""

    file: Path
    result: RunResult | None
    invalid: str | None
    stack: dict[str, Any] | None = None
    """The stack the scenario ran (:func:`~robot_nav.settings.stack_description`)."""

    @property
    def passed(self) -> bool:
        """Ran and met its expectation."""
        return self.result is not None and self.result.passed

    def to_dict(self) -> dict[str, object]:
        """The summary.json row."""
        if self.result is None:
            return {
                "file": str(self.file),
                "scenario": self.file.stem,
                "outcome": "invalid",
                "passed": False,
                "error": self.invalid,
            }
        r = self.result.record()
        return {
            "file": str(self.file),
            "scenario": r.scenario,
            "outcome": r.outcome,
            "expected": r.expected,
            "passed": r.passed,
            "arrival_time_s": r.arrival_time_s,
            "sim_time_s": r.sim_time_s,
            "wall_time_s": r.wall_time_s,
            "collisions": len(r.collisions),
            "error": r.error,
            "stack": self.stack,
        }


ObserverFactory = Callable[[Path], Sequence[StepObserver]]
"""Builds the observers for one scenario (given its output folder), e.g. a video recorder."""


def run_batch(
    paths: Sequence[str | Path],
    out_dir: str | Path,
    progress: Callable[[int, int, BatchEntry], None] | None = None,
    observers: ObserverFactory | None = None,
    overrides: Sequence[str] = (),
) -> list[BatchEntry]:
    """Run every scenario found in ``paths``, each read with the ``--set`` ``overrides``;
    write ``<name>.json``, ``<name>.trajectory.csv`` and ``summary.json`` into ``out_dir``.

    Raises ScenarioError only when ``paths`` name nothing runnable; a scenario that is
    invalid or fails is recorded and the batch goes on.
    """
    files = find_scenarios(list(paths))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    entries: list[BatchEntry] = []
    names: dict[str, Path] = {}
    for index, file in enumerate(files, start=1):
        try:
            scenario = load_scenario(file, overrides)
            if scenario.name in names:
                raise ScenarioError(
                    f"{file}: key 'name': {scenario.name!r} is also the name of {names[scenario.name]}, "
                    "and their result files would overwrite each other; give one another name"
                )
            names[scenario.name] = file
            prepared = prepare_run(scenario)
            result = run_episode(prepared, observers(out) if observers is not None else ())
            result.write(out)
            stack = stack_description(scenario.world, scenario.episode, robot_file(scenario.world.robot))
            entry = BatchEntry(file, result, None, stack)
        except RobotNavError as exc:
            entry = BatchEntry(file, None, str(exc))
        entries.append(entry)
        if progress is not None:
            progress(index, len(files), entry)
    summary = {
        "scenarios": len(entries),
        "passed": sum(e.passed for e in entries),
        "overrides": list(overrides),
        "results": [e.to_dict() for e in entries],
    }
    write_json(out / "summary.json", summary)
    return entries
