"""The README is an entry point and the docs pages hold the rest: the README is short,
carries the test command CI runs, and links every page; every relative link of every page
resolves (file and heading); every ``robot-nav`` command of a ```bash block parses as the
CLI reads it and names files that exist; the README's quick ``run`` and ``show`` commands
run as printed."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from robot_nav.cli import build_parser
from tests.docs_pages import (
    DOCS,
    README,
    REPO_ROOT,
    blocks,
    command_lines,
    heading_anchors,
    label,
    links,
    pages,
)
from tests.timeouts import RUN_S

TEST_COMMAND = 'python3 -m pip install -e ".[test]" && python3 -m pytest -q'
# the folders of the repository a command's arguments may name
_REPOSITORY_FOLDERS = ("scenarios/", "assets/", "examples/", "docs/", "scripts/")


def test_the_readme_is_an_entry_point() -> None:
    lines = README.read_text().splitlines()
    assert len(lines) <= 200, f"README.md has {len(lines)} lines; move the detail into docs/"
    first_paragraph = " ".join(lines[2:6])
    assert "indoor robot navigation testbed" in first_paragraph, "what it is comes first"


def test_the_readme_carries_the_test_command_that_ci_runs() -> None:
    assert TEST_COMMAND in [code.strip() for code in blocks(README, "bash")]
    assert TEST_COMMAND in (REPO_ROOT / ".ci" / "run").read_text().splitlines()


def test_the_readme_links_every_docs_page() -> None:
    linked = {(README.parent / target.partition("#")[0]).resolve() for target in links(README)}
    missing = [label(path) for path in sorted(DOCS.glob("*.md")) if path.resolve() not in linked]
    assert not missing, f"README.md links no {missing}"


def test_the_readme_shows_a_picture_that_exists() -> None:
    pictures = [target for target in links(README) if target.endswith(".png")]
    assert pictures and all((README.parent / target).is_file() for target in pictures), pictures


@pytest.mark.parametrize("path", pages(), ids=label)
def test_every_relative_link_resolves(path: Path) -> None:
    broken = []
    for target in links(path):
        if "://" in target or target.startswith("mailto:"):
            continue
        file, _, anchor = target.partition("#")
        destination = (path.parent / file).resolve() if file else path
        if not destination.exists():
            broken.append(f"{target} (no file)")
        elif anchor and destination.suffix == ".md" and anchor not in heading_anchors(destination):
            broken.append(f"{target} (no heading #{anchor} in {label(destination)})")
    assert not broken, f"{label(path)}: {broken}"


def _commands() -> list[pytest.param]:
    return [
        pytest.param(path, argv, id=f"{label(path)}:{' '.join(argv)[:60]}")
        for path in pages()
        for argv in command_lines(path)
    ]


def test_the_pages_show_commands_of_every_kind() -> None:
    used = {argv[0] for path in pages() for argv in command_lines(path)}
    assert {"run", "sweep", "compare", "show", "generate", "import-map", "plan", "bench"} <= used, used


@pytest.mark.parametrize(("path", "argv"), _commands())
def test_every_command_parses_and_names_files_that_exist(path: Path, argv: list[str]) -> None:
    try:
        build_parser().parse_args(argv)
    except SystemExit as exc:  # argparse's way of refusing arguments
        pytest.fail(f"{label(path)}: robot-nav {' '.join(argv)} is refused by the parser ({exc})")
    named = [word for word in argv if word.startswith(_REPOSITORY_FOLDERS)]
    missing = [word for word in named if not (REPO_ROOT / word).exists()]
    assert not missing, f"{label(path)}: robot-nav {' '.join(argv)} names missing {missing}"


def _quick_readme_commands() -> list[list[str]]:
    """The README's ``run`` and ``show`` commands of one file (a folder of scenarios, a
    video or a sweep takes minutes)."""
    return [
        argv
        for argv in command_lines(README)
        if argv[0] in ("run", "show") and argv[1].endswith(".yaml") and "--video" not in argv
    ]


def _repository_root_in(folder: Path) -> Path:
    """A folder whose entries link to the repository root's, so that outputs stay out of
    the checkout."""
    root = folder / "root"
    root.mkdir()
    for entry in REPO_ROOT.iterdir():
        if entry.name not in {"results", "sweeps", "cmp"} and not entry.name.startswith("."):
            (root / entry.name).symlink_to(entry, target_is_directory=entry.is_dir())
    return root


@pytest.mark.slow
def test_the_readme_quick_commands_run_as_printed(tmp_path: Path) -> None:
    commands = _quick_readme_commands()
    assert [argv[0] for argv in commands] == ["run", "show"], commands
    root = _repository_root_in(tmp_path)
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(REPO_ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]),
        "MPLBACKEND": "Agg",
    }
    for argv in commands:
        completed = subprocess.run(
            [sys.executable, "-m", "robot_nav", *argv],
            cwd=root,
            env=env,
            capture_output=True,
            text=True,
            timeout=RUN_S,
        )
        assert completed.returncode == 0, (
            f"robot-nav {' '.join(argv)}:\n{completed.stdout}\n{completed.stderr}"
        )
    assert (root / "results" / "summary.json").is_file() and (root / "map.png").stat().st_size > 10_000
