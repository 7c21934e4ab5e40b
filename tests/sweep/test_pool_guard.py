"""A script that runs a sweep with workers > 1 and no ``if __name__ == "__main__":``
guard stops with one RobotNavError line saying to add the guard (every worker process
re-imports the script and dies starting a pool of its own), not a BrokenProcessPool."""

from __future__ import annotations

import importlib.machinery
import os
import subprocess
import sys
import types
from pathlib import Path

import pytest

from robot_nav.sweep.backends import GUARD_ADVICE, broken_pool_message
from tests.helpers import REPO_ROOT
from tests.sweep.scenes import write_room_sweep
from tests.timeouts import RUN_S

SWEEP = """\
sweep = load_sweep("room.yaml").with_tasks(count=2)
with LocalBackend(workers=2) as backend:
    run = run_sweep(sweep, "out", backend)
print("rows", len(run.rows))
"""


def sweep_script(guard: str | None = None) -> str:
    """A script that runs a 2-task sweep of the room on 2 workers, its top level under
    ``guard`` (an ``if`` line) or, with None, unguarded."""
    imports = (
        "from robot_nav.sweep.backends import LocalBackend\n"
        "from robot_nav.sweep.runner import run_sweep\n"
        "from robot_nav.sweep.spec import load_sweep\n\n"
    )
    if guard is None:
        return imports + SWEEP
    return imports + guard + "\n" + "".join(f"    {line}\n" for line in SWEEP.splitlines())


def _main_module(monkeypatch: pytest.MonkeyPatch, path: Path | None, run_as: str | None = None) -> None:
    """Make ``path`` the main module: a script, or with ``run_as`` a module run with -m."""
    module = types.ModuleType("__main__")
    if path is not None:
        module.__file__ = str(path)
    if run_as is not None:
        module.__spec__ = importlib.machinery.ModuleSpec(run_as, None, origin=str(path))
    monkeypatch.setitem(sys.modules, "__main__", module)


def test_an_unguarded_script_is_told_to_add_the_guard(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    script = tmp_path / "sweep.py"
    script.write_text(sweep_script())
    _main_module(monkeypatch, script)
    assert GUARD_ADVICE in broken_pool_message()
    _main_module(monkeypatch, script, run_as="sweeps.sweep")  # python -m sweeps.sweep
    assert GUARD_ADVICE in broken_pool_message()
    _main_module(monkeypatch, script, run_as="sweeps.__main__")  # python -m sweeps: never re-imported
    assert GUARD_ADVICE not in broken_pool_message()


@pytest.mark.parametrize(
    "guard", ['if __name__ == "__main__":', "if '__main__' == __name__:", "if __name__ == '__main__':"]
)
def test_a_guarded_script_or_no_script_is_told_a_worker_died(
    guard: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    script = tmp_path / "sweep.py"
    script.write_text(sweep_script(guard))
    _main_module(monkeypatch, script)
    message = broken_pool_message()
    assert GUARD_ADVICE not in message and "ended abruptly" in message and "\n" not in message
    _main_module(monkeypatch, None)  # python -c, an interactive session: nothing is re-imported
    assert broken_pool_message() == message


@pytest.mark.slow
def test_an_unguarded_sweep_script_stops_with_one_line_naming_the_guard(tmp_path: Path) -> None:
    write_room_sweep(tmp_path)
    script = tmp_path / "sweep.py"
    script.write_text(sweep_script())
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(REPO_ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]),
    }
    completed = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=RUN_S
    )
    assert completed.returncode == 1
    # the script's own error line; a dying worker's traceback may be printed after it
    lines = completed.stderr.splitlines()
    errors = [line for line in lines if line.startswith("robot_nav.errors.RobotNavError: ")]
    assert errors and GUARD_ADVICE in errors[-1], completed.stderr
    assert not [line for line in lines if line.startswith("concurrent.futures.process.BrokenProcessPool")]

    script.write_text(sweep_script('if __name__ == "__main__":'))
    completed = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=RUN_S
    )
    assert completed.returncode == 0 and "rows 2" in completed.stdout, completed.stderr
