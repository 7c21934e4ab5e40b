"""The README's first building: its MJCF and YAML blocks are the files in
examples/first_building/, its commands run as printed, and the scenario reaches its goal
(round the box off the map, which a static run drives into)."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import pytest

from robot_nav.cli import main
from tests.helpers import REPO_ROOT

README = REPO_ROOT / "README.md"
FOLDER = "examples/first_building"


def _section() -> str:
    text = README.read_text()
    start = text.index("## A first building\n")
    return text[start : text.index("\n## ", start + 1)]


def _block_after(language: str, phrase: str) -> str:
    """The first ``language`` block of the section whose introducing text (since the
    block before it) holds ``phrase``."""
    section, previous_end = _section(), 0
    for match in re.finditer(r"^```(\w+)\n(.*?)^```", section, re.S | re.M):
        if match.group(1) == language and phrase in section[previous_end : match.start()]:
            return match.group(2)
        previous_end = match.end()
    raise AssertionError(f"the first building has no {language} block introduced by {phrase!r}")


@pytest.mark.parametrize(("language", "name"), [("xml", "building.xml"), ("yaml", "first.yaml")])
def test_the_readme_blocks_are_the_files(language: str, name: str) -> None:
    assert _block_after(language, f"`{FOLDER}/{name}`") == (REPO_ROOT / FOLDER / name).read_text()


def _commands() -> list[list[str]]:
    """The robot-nav commands of the section's bash block, as argument lists."""
    lines = _block_after("bash", "").splitlines()
    return [shlex.split(line, comments=True)[1:] for line in lines if line.startswith("robot-nav ")]


def test_the_commands_run_as_printed_and_the_robot_reaches_the_goal(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "examples").symlink_to(REPO_ROOT / "examples", target_is_directory=True)
    monkeypatch.chdir(tmp_path)  # the repository's examples/, the outputs here
    commands = _commands()
    assert commands == [
        ["show", f"{FOLDER}/first.yaml", "--out", "map.png"],
        ["run", f"{FOLDER}/first.yaml"],
    ]
    for command in commands:
        assert main(command) == 0, command
    assert (tmp_path / "map.png").stat().st_size > 10_000
    result = json.loads((tmp_path / "results" / "first.json").read_text())
    assert result["outcome"] == "reached" and result["collisions"] == []
    assert result["navigation"]["mode"] == "replanning"
    assert any(plan["reason"] == "blocked" for plan in result["navigation"]["plans"]), "sees the box, replans"


def test_a_static_run_drives_into_the_box_off_the_map(tmp_path: Path) -> None:
    scenario = str(REPO_ROOT / FOLDER / "first.yaml")
    out = tmp_path / "static"
    assert main(["run", scenario, "--set", "navigation.mode=static", "--out", str(out)]) == 1
    result = json.loads((out / "first.json").read_text())
    assert result["outcome"] == "collision"
    assert {result["collisions"][0]["other_geom"]} == {"box_off_the_map"}
