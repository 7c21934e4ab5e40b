"""Every Python example in the README runs as a script, exactly as printed.

Each ```python block of README.md is saved as a script file (under the name its first
line gives, ``# my_control.py``, else a numbered one) and run with a fresh interpreter
whose working folder is the repository root as the README's relative paths see it: a
temporary folder whose entries link to the repository's own, so that what the examples
write (``results/``, ``sweeps/``) stays out of the checkout. A block that only defines
things (a module meant to be imported) passes by running without an error.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S

README = REPO_ROOT / "README.md"

# what the examples write at the repository root, and what is no input of theirs
_NOT_LINKED = {"results", "sweeps", "sweep_results", "out", "build", "dist"}


def python_blocks() -> list[str]:
    """The code of every ```python block of README.md, in order."""
    return re.findall(r"^```python\n(.*?)^```", README.read_text(), re.S | re.M)


def script_name(code: str, index: int) -> str:
    """The file name a block asks for on its first line (``# name.py``), else one by its
    position."""
    match = re.match(r"#\s*([A-Za-z_]\w*\.py)\s*$", code.splitlines()[0] if code else "")
    return match.group(1) if match else f"readme_example_{index}.py"


def _repository_root_in(folder: Path) -> Path:
    """A folder whose entries are links to the repository root's (outputs left out)."""
    root = folder / "root"
    root.mkdir()
    for entry in REPO_ROOT.iterdir():
        if entry.name not in _NOT_LINKED and not entry.name.startswith("."):
            (root / entry.name).symlink_to(entry, target_is_directory=entry.is_dir())
    return root


def _blocks_with_ids() -> list[pytest.param]:
    return [
        pytest.param(index, code, id=f"{index}-{script_name(code, index)}")
        for index, code in enumerate(python_blocks())
    ]


def test_the_readme_has_python_examples() -> None:
    names = [script_name(code, index) for index, code in enumerate(python_blocks())]
    assert len(names) >= 4 and "my_control.py" in names, names


def test_every_example_that_starts_a_process_pool_guards_its_top_level() -> None:
    """Worker processes re-import the main module: a script that starts a pool without the
    guard would start it again in every worker."""
    for code in python_blocks():
        if re.search(r"(LocalBackend|make_backend)\(", code) and "workers=1)" not in code:
            assert re.search(r'^if __name__ == "__main__":$', code, re.M), code


@pytest.mark.slow
@pytest.mark.parametrize(("index", "code"), _blocks_with_ids())
def test_the_example_runs_as_a_script(index: int, code: str, tmp_path: Path) -> None:
    scripts = tmp_path / "scripts"
    scripts.mkdir()
    script = scripts / script_name(code, index)
    script.write_text(code)
    root = _repository_root_in(tmp_path)
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(REPO_ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]),
        "MPLBACKEND": "Agg",
    }
    completed = subprocess.run(
        [sys.executable, str(script)], cwd=root, env=env, capture_output=True, text=True, timeout=RUN_S
    )
    assert completed.returncode == 0, f"README block {index}:\n{code}\n{completed.stdout}\n{completed.stderr}"
