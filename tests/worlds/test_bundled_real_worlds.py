"""The bundled real-map worlds (assets/scenes/real/): up to date with their maps, say
where they come from, small, and one free region for the built-in robot."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from robot_nav.assets import builtin_path
from robot_nav.grid.regions import free_region_labels
from robot_nav.settings import WorldSettings
from robot_nav.sim.world import build_world
from tests.helpers import REPO_ROOT
from tests.timeouts import RUN_S

REAL = REPO_ROOT / "assets" / "scenes" / "real"
WORLDS = {
    "willow_garage.xml": ("willow-2010-02-18-0.10", "LICENSE-BSD"),
    "depot.xml": ("nav2_bringup/maps/depot", "LICENSE-Apache-2.0"),
    "tb3_sandbox.xml": ("nav2_bringup/maps/tb3_sandbox", "LICENSE-Apache-2.0"),
}


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_the_bundled_worlds_are_what_the_script_makes() -> None:
    script = REPO_ROOT / "scripts" / "import_real_maps.py"
    done = subprocess.run(
        [sys.executable, str(script), "--check"], capture_output=True, text=True, timeout=RUN_S
    )
    assert done.returncode == 0, done.stderr


@pytest.mark.parametrize("name", sorted(WORLDS))
def test_a_bundled_world_names_its_source_licence_and_command(name: str) -> None:
    text = (REAL / name).read_text()
    header = text[: text.index("-->")]
    source, licence = WORLDS[name]
    assert source in header and f"see {licence} beside this file" in header
    assert "python scripts/import_real_maps.py" in header
    assert (REAL / licence).is_file()
    assert len(text.encode()) < 300_000
    assert builtin_path(f"builtin:scenes/real/{name}") == REAL / name


@pytest.mark.parametrize("name", ["depot.xml", "tb3_sandbox.xml"])
def test_the_robot_reaches_all_of_a_bundled_world(name: str) -> None:
    world = build_world(WorldSettings(scene=REAL / name))
    labels, inside = free_region_labels(world.grid)
    regions = np.unique(labels[inside])
    assert len(regions) == 1  # one FREE region inside: every part reachable
