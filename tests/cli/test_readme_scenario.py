"""The README's example scenarios agree with the bundled files they name."""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from robot_nav.scenario import load_scenario
from tests.helpers import REPO_ROOT

README = REPO_ROOT / "README.md"
BUNDLED = "scenarios/apartment_kitchen_to_bedroom.yaml"


def _block_after(phrase: str) -> str:
    """The first yaml block whose introducing paragraph (the text since the block
    before it) contains ``phrase``."""
    previous_end = 0
    text = README.read_text()
    for match in re.finditer(r"```yaml\n(.*?)```", text, re.S):
        if phrase in text[previous_end : match.start()]:
            return match.group(1)
        previous_end = match.end()
    raise AssertionError(f"README.md has no yaml block introduced by {phrase!r}")


def test_the_readme_example_is_the_bundled_file() -> None:
    example = yaml.safe_load(_block_after(f"`{BUNDLED}`, as bundled"))
    assert example == yaml.safe_load((REPO_ROOT / BUNDLED).read_text())


def test_the_spelt_out_example_is_that_scenario_with_every_key(tmp_path: Path) -> None:
    bundled = yaml.safe_load((REPO_ROOT / BUNDLED).read_text())
    full = yaml.safe_load(_block_after("with every key spelt out"))
    assert full["name"] == Path(BUNDLED).stem
    for key, value in bundled.items():  # the bundled file's values, and more keys
        if isinstance(value, dict):
            assert value.items() <= full[key].items(), key
        else:
            assert full[key] == value, key
    # every key is one the loader takes: load it from a folder beside the bundled ones
    for key in ("scene", "robot"):
        full[key] = str((REPO_ROOT / "scenarios" / full[key]).resolve())
    path = tmp_path / "full.yaml"
    path.write_text(yaml.safe_dump(full))
    scenario = load_scenario(path)
    assert scenario.name == Path(BUNDLED).stem and scenario.world.unmapped is not None


def test_the_readme_cites_the_paper_by_its_title() -> None:
    paper = REPO_ROOT.parent / "shared" / "paper" / "improved-astar-indoor-robots.md"
    title = "Path Planning for Indoor Mobile Robots based on Improved A* Algorithm"
    if paper.is_file():  # beside the checkout in the workspace; the title is its first line
        assert paper.read_text().splitlines()[0].lstrip("# ").strip() == title
    assert title.replace("*", r"\*") in " ".join(README.read_text().split())  # wrapped or not
