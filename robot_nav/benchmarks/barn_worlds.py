"""BARN's worlds as the worlds of a sweep: ``worlds: {barn: {...}}`` in a sweep file runs
BARN's one task (:class:`~robot_nav.benchmarks.barn.BarnRules`) in each of the chosen
worlds, whose scenes are written into the sweep's output folder
(``worlds/barn_NNN.xml``)::

    worlds: {barn: {mapped: false}}                      # all 300, lidar only
    worlds: {barn: {first: 0, count: 100, step: 3}}      # every third, on the map
    worlds: {barn: {file: imported/barn_worlds.npz}}     # imported by robot-nav import-barn

This module holds the settings only (no MuJoCo, no sweep code), so the sweep's settings
can name them; :mod:`robot_nav.sweep.barn` prepares the worlds and reports.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from robot_nav.benchmarks.barn import WORLD_COUNT, BarnRules, BarnWorld, load_worlds
from robot_nav.errors import MapFormatError, ParameterError

if TYPE_CHECKING:
    from robot_nav.config.reader import DocumentReader

BARN_KEYS = ("first", "count", "step", "mapped", "file")
"""The keys of ``worlds.barn``."""


def _whole(value: object, minimum: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= minimum


@dataclass(frozen=True)
class BarnWorlds:
    """BARN worlds ``first``, ``first + step``, ... (``count`` of them; None: as many as
    the worlds hold from ``first`` on, filled in when made) of the bundled 300 or of
    ``file`` (a file :func:`~robot_nav.benchmarks.barn.save_worlds` wrote, the k-th world
    of the file being world k), the cylinders on the map (``mapped``) or off it, for the
    lidar alone.
    Raises ParameterError naming the key for a bad value or worlds the bundled 300 lack."""

    first: int = 0
    count: int | None = None
    step: int = 1
    mapped: bool = True
    file: Path | None = None

    def __post_init__(self) -> None:
        for key, minimum in (("first", 0), ("step", 1)):
            if not _whole(getattr(self, key), minimum):
                raise ParameterError(
                    f"expected a whole number >= {minimum}, got {getattr(self, key)!r}",
                    key=f"worlds.barn.{key}",
                )
        if self.count is not None and not _whole(self.count, 1):
            raise ParameterError(f"expected a whole number >= 1, got {self.count!r}", key="worlds.barn.count")
        available = WORLD_COUNT if self.file is None else world_count_of(self.file)
        if self.count is None:
            object.__setattr__(self, "count", max(0, -(-(available - self.first) // self.step)))
        last = self.first + (self.count - 1) * self.step
        if self.count < 1 or last >= available:
            where = "BARN has" if self.file is None else f"{self.file} holds"
            raise ParameterError(
                f"{where} worlds 0-{available - 1}; these settings ask for world {last}", key="worlds.barn"
            )

    def barn_index(self, index: int) -> int:
        """The BARN world (its number, or its place in ``file``) of sweep world ``index``."""
        return self.first + index * self.step

    def world(self, index: int) -> BarnWorld:
        """The BARN world of sweep world ``index``. Raises MapFormatError for a bad file
        and ParameterError for a world the file lacks."""
        loaded = worlds_of(self.file)
        place = self.barn_index(index)
        if not 0 <= place < len(loaded):
            raise ParameterError(f"worlds.barn: there is no world {place} (0-{len(loaded) - 1})")
        return loaded[place]

    def optimal_path_m(self, index: int, rules: BarnRules | None = None) -> float:
        """The length of the shortest path BARN's score takes in sweep world ``index``
        (:meth:`~robot_nav.benchmarks.barn.BarnWorld.optimal_path_m`: BARN's own path).
        Raises as :meth:`world` and ParameterError for a world without a path."""
        return self.world(index).optimal_path_m(rules)

    def scene_of(self, index: int, folder: Path) -> Path:
        """Where the scene of sweep world ``index`` is written in a sweep writing into
        ``folder``."""
        return folder / "worlds" / f"barn_{self.barn_index(index):03d}.xml"


@functools.lru_cache(maxsize=4)
def worlds_of(file: Path | None) -> tuple[BarnWorld, ...]:
    """The worlds of ``file`` (None: the bundled 300), read once per process."""
    return load_worlds(file)


def world_count_of(path: Path) -> int:
    """How many worlds a file of BARN worlds holds. Raises MapFormatError for a file that
    is not one."""
    try:
        with np.load(path) as data:
            return len(data["indices"])
    except (OSError, KeyError, ValueError) as exc:
        raise MapFormatError(f"{path}: not a file of BARN worlds ({exc})") from None


def read_barn_worlds(reader: DocumentReader, raw: Any) -> BarnWorlds:
    """``worlds.barn`` of a sweep document (an empty mapping or null: all 300, on the
    map). Raises ScenarioError naming the key."""
    doc = reader.mapping(raw, "worlds.barn", BARN_KEYS)
    values: dict[str, Any] = {}
    for key in ("first", "count", "step"):
        if key in doc:
            values[key] = reader.whole(doc[key], f"worlds.barn.{key}")
    if "mapped" in doc:
        values["mapped"] = reader.boolean(doc["mapped"], "worlds.barn.mapped")
    if "file" in doc:
        values["file"] = reader.file(doc["file"], "worlds.barn.file")
    return reader.build(BarnWorlds, "", **values)
