"""Every Python example in the README and the docs pages runs as a script, exactly as
printed.

Each ```python block of README.md and of every docs/*.md page is saved as a script file
(under the name its first line gives, ``# my_control.py``, else a numbered one) and run
with a fresh interpreter whose working folder is the repository root as the pages'
relative paths see it (the examples name files from the repository root): a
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

from tests.docs_pages import REPO_ROOT, blocks, label, pages
from tests.timeouts import RUN_S

# what the examples write at the repository root, and what is no input of theirs
_NOT_LINKED = {"results", "sweeps", "sweep_results", "out", "build", "dist"}


def python_blocks() -> list[tuple[str, str]]:
    """Every ```python block of README.md and the docs pages, in order, as (page, code)."""
    return [(label(path), code) for path in pages() for code in blocks(path, "python")]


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
        pytest.param(index, page, code, id=f"{page}-{index}-{script_name(code, index)}")
        for index, (page, code) in enumerate(python_blocks())
    ]


def test_the_pages_have_python_examples() -> None:
    examples = python_blocks()
    names = [script_name(code, index) for index, (_, code) in enumerate(examples)]
    assert len(names) >= 4 and "my_control.py" in names, names
    assert "README.md" in {page for page, _ in examples}, "the README's quickstart has one"


def test_every_example_that_starts_a_process_pool_guards_its_top_level() -> None:
    """Worker processes re-import the main module: a script that starts a pool without the
    guard would start it again in every worker."""
    for _, code in python_blocks():
        if re.search(r"(LocalBackend|make_backend)\(", code) and "workers=1)" not in code:
            assert re.search(r'^if __name__ == "__main__":$', code, re.M), code


@pytest.mark.slow
@pytest.mark.parametrize(("index", "page", "code"), _blocks_with_ids())
def test_the_example_runs_as_a_script(index: int, page: str, code: str, tmp_path: Path) -> None:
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
    assert completed.returncode == 0, (
        f"{page}, block {index}:\n{code}\n{completed.stdout}\n{completed.stderr}"
    )
