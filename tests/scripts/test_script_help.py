"""Every script answers ``--help`` (exit code 0, arguments it needs or not) with a whole
first sentence of its docstring as the description."""

from __future__ import annotations

import ast
import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S

SCRIPTS = sorted(path for path in (REPO_ROOT / "scripts").glob("*.py") if not path.name.startswith("_"))


def _results_module() -> ModuleType:
    spec = importlib.util.spec_from_file_location("_results", REPO_ROOT / "scripts" / "_results.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_first_sentence_is_a_whole_one() -> None:
    first_sentence = _results_module().first_sentence
    doc = """Compare two folders task by task, wall-clock fields aside: how a change
    that should not alter behaviour is shown to leave ``every`` row as it was (see
    scripts/run_sweeps.py, 1e-6 or 0.5 m). Then more.

    python x.py
    """
    assert first_sentence(doc) == (
        "Compare two folders task by task, wall-clock fields aside: how a change that should not "
        "alter behaviour is shown to leave every row as it was (see scripts/run_sweeps.py, 1e-6 or 0.5 m)."
    )
    assert first_sentence("One line.") == "One line."
    for broken in (None, "", "An introduction to a list:\n\n* one."):
        with pytest.raises(ValueError, match="no whole sentence"):
            first_sentence(broken)


def _description(help_text: str) -> str:
    """The description of argparse's help: the paragraph after the usage, on one line."""
    paragraphs = help_text.strip().split("\n\n")
    assert paragraphs[0].startswith("usage: ") and len(paragraphs) > 2, help_text
    return " ".join(paragraphs[1].split())


HELP_RUNNER = """
import contextlib, io, json, runpy, sys
from pathlib import Path

answers = {}
for path in sys.argv[1:]:
    sys.argv, sys.path[0] = [path, "--help"], str(Path(path).parent)  # as python SCRIPT --help
    out, err = io.StringIO(), io.StringIO()
    code = 0
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            runpy.run_path(path, run_name="__main__")
        except SystemExit as stop:
            code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
    answers[path] = [code, out.getvalue(), err.getvalue()]
print(json.dumps(answers))
"""
"""Runs each script given as ``python SCRIPT --help`` would, one after another in one
process (one interpreter start and one robot_nav import for all of them), and prints each
one's exit code, stdout and stderr as JSON."""


@pytest.fixture(scope="module")
def help_answers() -> dict[str, list]:
    """Every script's ``--help``: its exit code, stdout and stderr, by path."""
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(REPO_ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]),
    }
    done = subprocess.run(
        [sys.executable, "-c", HELP_RUNNER, *map(str, SCRIPTS)],
        capture_output=True,
        text=True,
        env=env,
        timeout=RUN_S,
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


@pytest.mark.slow
@pytest.mark.parametrize("script", SCRIPTS, ids=[path.name for path in SCRIPTS])
def test_the_script_answers_help_with_a_whole_sentence(script: Path, help_answers: dict[str, list]) -> None:
    code, stdout, stderr = help_answers[str(script)]
    assert code == 0, stderr
    description = _description(stdout)
    assert description.endswith(".") and description[0].isupper(), description
    docstring = ast.get_docstring(ast.parse(script.read_text()))
    expected = _results_module().first_sentence(docstring)  # argparse wraps at spaces and hyphens
    assert "".join(description.split()) == "".join(expected.split()), (description, expected)
