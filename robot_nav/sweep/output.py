"""What a sweep writes into its output folder besides its rows: the map files its
figures draw on (written as its worlds are built), then summary.json, summary.md,
trajectories.png and outcomes.png, drawn from the rows and the map files alone (nothing
here builds a world)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

from robot_nav.records import SweepRow
from robot_nav.report.colours import CellMap
from robot_nav.report.maps import MAP_FILE, SavedMap, read_map, world_map_path, write_map
from robot_nav.sweep.breakdown import WORST_WORLDS
from robot_nav.sweep.figures import outcomes_figure, trajectories_figure, worlds_figure
from robot_nav.sweep.report import summary_table
from robot_nav.sweep.summary import SweepSummary, as_summary

SUMMARY_FILE = "summary.json"


class _World(Protocol):
    """What a map file needs of a world: its map and the map with what it lacks."""

    @property
    def grid(self) -> CellMap: ...

    @property
    def known_grid(self) -> CellMap: ...


def save_world_map(folder: Path, world: _World, index: int | None = None) -> Path:
    """Write the map file of ``world`` into sweep output ``folder``: ``map.npz`` for the
    one world of a sweep (``index`` None), else ``maps/world_NNNN.npz``."""
    path = folder / MAP_FILE if index is None else world_map_path(folder, index)
    return write_map(path, world.grid, world.known_grid)


def _saved(path: Path) -> SavedMap | None:
    return read_map(path) if path.is_file() else None


def write_reports(
    name: str,
    rows: Sequence[SweepRow],
    summary: SweepSummary | Mapping[str, Any],
    folder: Path,
    world_count: int = 0,
) -> None:
    """Write summary.json (``summary``, or a summary.json object), summary.md,
    outcomes.png and trajectories.png of sweep ``name`` into ``folder``. trajectories.png
    draws the tasks over ``map.npz`` or, over many worlds (``world_count``), over the
    worst worlds' map files (the first worlds when none failed a task); a world without
    its map file is left out of it (no figure when none has one). Raises ParameterError
    for a map file that cannot be read."""
    summary = as_summary(summary)
    (folder / SUMMARY_FILE).write_text(summary.to_json())
    (folder / "summary.md").write_text(f"# Sweep {name}\n\n{summary_table(name, summary)}\n")
    figure = folder / "trajectories.png"
    if not world_count:
        saved = _saved(folder / MAP_FILE)
        if saved is not None:
            trajectories_figure(saved.grid, rows, figure, f"{name}: trajectories", saved.known_grid)
    else:
        shown = summary.worst_worlds or range(min(WORST_WORLDS, world_count))
        panels = []
        for index in shown:
            saved = _saved(world_map_path(folder, index))
            if saved is not None:
                tasks = [row for row in rows if row.world == index]
                panels.append((f"world {index}", saved.grid, saved.known_grid, tasks))
        title = "the worst worlds" if summary.worst_worlds else "the first worlds (every task reached)"
        if panels:
            worlds_figure(panels, figure, title=f"{name}: {title}")
    outcomes_figure(rows, folder / "outcomes.png", title=f"{name}: outcomes")
