"""docs/configuration.md is generated from the parameter declarations and up to date."""

from __future__ import annotations

import importlib.util
import sys
from types import ModuleType

from robot_nav.config import yaml_keys
from robot_nav.control import RegulatedPurePursuitParams
from robot_nav.sweep.settings import TaskParams
from tests.helpers import REPO_ROOT


def _script() -> ModuleType:
    scripts = str(REPO_ROOT / "scripts")
    if scripts not in sys.path:  # the script imports its folder's _results helpers
        sys.path.insert(0, scripts)
    spec = importlib.util.spec_from_file_location(
        "config_reference", REPO_ROOT / "scripts" / "config_reference.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_committed_page_is_what_the_declarations_generate() -> None:
    page = REPO_ROOT / "docs" / "configuration.md"
    assert page.read_text() == _script().render(), "run python scripts/config_reference.py"


def test_the_page_lists_every_declared_key_with_its_bound() -> None:
    text = _script().render()
    for key in yaml_keys(RegulatedPurePursuitParams):
        assert f"| `controller.{key}` |" in text
    for key in yaml_keys(TaskParams):
        assert f"| `tasks.{key}` |" in text
    assert "| `grid.resolution` | m | `0.05` | > 0 |" in text
