"""Running many scenarios: one result file each, a summary, and no scenario stopping
the others."""

from __future__ import annotations

import concurrent.futures
import math
import multiprocessing
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robot_nav.config.reader import located
from robot_nav.errors import ParameterError, RobotNavError, field_error
from robot_nav.records import write_json
from robot_nav.runtime import set_up
from robot_nav.scenario import Scenario, find_scenarios, load_scenario
from robot_nav.settings import stack_description
from robot_nav.sim.barn_score import scored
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
            **({"barn_score": r.barn_score} if r.barn_score is not None else {}),
        }


ObserverFactory = Callable[[Path], Sequence[StepObserver]]
"""Builds the observers for one scenario (given its output folder), e.g. a video recorder."""


def run_batch(
    paths: Sequence[str | Path],
    out_dir: str | Path,
    progress: Callable[[int, int, BatchEntry], None] | None = None,
    observers: ObserverFactory | None = None,
    overrides: Sequence[str] = (),
    workers: int = 1,
) -> list[BatchEntry]:
    """Run every scenario found in ``paths``, each read with the ``--set`` ``overrides``;
    write ``<name>.json``, ``<name>.trajectory.csv`` and ``summary.json`` into ``out_dir``.

    With ``workers`` > 1 the scenarios run in that many worker processes (``observers``
    must then pickle); the entries, their files and the summary are those of one worker,
    and ``progress`` hears of each scenario as it finishes (its first argument counting
    the finished ones). The scenarios are read, and their names checked, in this process.

    Raises ParameterError for ``workers`` < 1, ScenarioError only when ``paths`` name
    nothing runnable; a scenario that is invalid or fails is recorded and the batch goes on.
    """
    if workers < 1:
        raise ParameterError(f"--workers must be at least 1, got {workers}")
    files = find_scenarios(list(paths))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    loaded = _load_all(files, overrides)
    entries: list[BatchEntry | None] = [None] * len(files)
    for done, (index, entry) in enumerate(_run_all(files, loaded, out, observers, workers), start=1):
        if entry.result is not None:
            entry.result.write(out)
        entries[index] = entry
        if progress is not None:
            progress(done if workers > 1 else index + 1, len(files), entry)
    finished = [entry for entry in entries if entry is not None]
    summary = {
        "scenarios": len(finished),
        "passed": sum(e.passed for e in finished),
        "overrides": list(overrides),
        "results": [e.to_dict() for e in finished],
    }
    scores = [
        e.result.barn_score for e in finished if e.result is not None and e.result.barn_score is not None
    ]
    if scores:  # the scenarios that name barn_score
        summary["barn_score_mean"] = math.fsum(scores) / len(scores)
    write_json(out / "summary.json", summary)
    return finished


def _load_all(files: Sequence[Path], overrides: Sequence[str]) -> list[Scenario | str]:
    """Each file's scenario, or the error that keeps it from running (a bad file, or a
    name another file of the batch has already)."""
    loaded: list[Scenario | str] = []
    names: dict[str, Path] = {}
    for file in files:
        try:
            scenario = load_scenario(file, overrides)
            if scenario.name in names:
                problem = (
                    f"{scenario.name!r} is also the name of {names[scenario.name]}, "
                    "and their result files would overwrite each other; give one another name"
                )
                raise located(file, field_error(Scenario, "name", problem))
            names[scenario.name] = file
            loaded.append(scenario)
        except RobotNavError as exc:
            loaded.append(str(exc))
    return loaded


def _run_all(
    files: Sequence[Path],
    loaded: Sequence[Scenario | str],
    out: Path,
    observers: ObserverFactory | None,
    workers: int,
) -> Iterator[tuple[int, BatchEntry]]:
    """(index, entry) of every file: in order in this process with one worker, else as
    the pool's processes finish them."""
    if workers == 1:
        for index, (file, item) in enumerate(zip(files, loaded, strict=True)):
            yield index, _entry(file, item, out, observers)
        return
    context = multiprocessing.get_context(
        "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    )
    with concurrent.futures.ProcessPoolExecutor(workers, mp_context=context) as pool:
        futures = {
            pool.submit(_entry, file, item, out, observers): index
            for index, (file, item) in enumerate(zip(files, loaded, strict=True))
        }
        try:
            for future in concurrent.futures.as_completed(futures):
                yield futures[future], future.result()
        finally:
            for future in futures:
                future.cancel()


def _entry(file: Path, item: Scenario | str, out: Path, observers: ObserverFactory | None) -> BatchEntry:
    """The entry of one scenario (``item``; a string is the error that kept it from
    loading): run, or the error that kept it from running. Its files are not written."""
    if isinstance(item, str):
        return BatchEntry(file, None, item)
    set_up()  # the kernel cache in a worker process (nothing after the first call)
    try:
        prepared = prepare_run(item)
        result = scored(prepared, run_episode(prepared, observers(out) if observers is not None else ()))
        stack = stack_description(item.world, item.episode, robot_file(item.world.robot))
        return BatchEntry(file, result, None, stack)
    except RobotNavError as exc:
        return BatchEntry(file, None, str(exc))
