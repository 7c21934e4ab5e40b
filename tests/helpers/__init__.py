"""What the tests share besides fixtures: the checkout's paths and grids drawn as text.

Fixtures live in ``tests/conftest.py`` (pytest hands them to the tests by name); plain
values and functions live here and are imported (``from tests.helpers import REPO_ROOT``),
never from a conftest module.
"""

from __future__ import annotations

from tests.helpers.grids import grid_from_mask, grid_from_rows
from tests.helpers.paths import KERNEL_CACHE_DIR, MAPS_DIR, REPO_ROOT

__all__ = ["KERNEL_CACHE_DIR", "MAPS_DIR", "REPO_ROOT", "grid_from_mask", "grid_from_rows"]
