"""The docs items of the figures' issue: every lidar key documented where a user reads
(the README, docs/scenarios.md and the generated docs/configuration.md), no stale count
of the bundled scenarios, and the plug-in docs' way to time a search without its first
compile."""

from __future__ import annotations

import re

import pytest

from robot_nav.config.params import yaml_keys
from robot_nav.sensors.lidar import LidarParams
from tests.helpers import REPO_ROOT

LIDAR_KEYS = sorted(yaml_keys(LidarParams))


@pytest.mark.parametrize("page", ["README.md", "docs/scenarios.md"])
def test_every_lidar_key_is_named_on_the_page(page: str) -> None:
    text = (REPO_ROOT / page).read_text()
    missing = [key for key in LIDAR_KEYS if f"`{key}`" not in text and f" {key}:" not in text]
    assert not missing, f"{page} does not name the lidar's {', '.join(missing)}"


def test_the_configuration_reference_lists_every_lidar_key() -> None:
    text = (REPO_ROOT / "docs" / "configuration.md").read_text()
    assert all(f"`sensors.lidar.{key}`" in text for key in LIDAR_KEYS)
    assert {"fov", "site"} <= set(LIDAR_KEYS)


def test_the_cache_timings_give_no_stale_count_of_the_bundled_scenarios() -> None:
    bundled = len(list((REPO_ROOT / "scenarios").glob("*.yaml")))
    for page in ("README.md", "docs/getting-started.md", "docs/development.md"):
        for count in re.findall(r"(\d+) (?:bundled )?scenarios", (REPO_ROOT / page).read_text()):
            assert int(count) == bundled, f"{page} speaks of {count} scenarios; there are {bundled}"


def test_the_plugin_docs_time_a_search_without_its_first_compile() -> None:
    text = (REPO_ROOT / "docs" / "plugins.md").read_text()
    assert "robot_nav.kernel_clock" in text and "work_clock()" in text and "kernel_load_s" in text
