"""What figures draw of the people of a run, from its row's ``people`` (a sweep among
people records each moving body's ``names`` and ``paths_xy``, and every ``contacts``
entry's ``position``): the crowd's paths and the patrols' fading from faint (where they
started) to strong (where they were at the end), and the robot's contacts with them."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba
from matplotlib.lines import Line2D

from robot_nav.report.palette import PEOPLE_COLOUR

__all__ = [
    "PATROL_COLOUR",
    "PEOPLE_COLOUR",
    "contact_points",
    "draw_people",
    "draw_row_people",
    "people_handles",
    "people_names",
    "people_paths",
]


PATROL_COLOUR = "#8c564b"
"""The colour of a patrol's path (a person or a cart walking its waypoints)."""

PATROL_PREFIX = "patrol_"
"""The name a patrol's body starts with (:data:`robot_nav.people.bodies.PATROL_PREFIX`)."""

PATH_ALPHA = (0.08, 0.6)
"""A person's path fades from this opacity at its start to this at its end."""


def _people(row: Any) -> dict[str, Any]:
    people = row.get("people") if hasattr(row, "get") else None
    return people if isinstance(people, dict) else {}


def people_paths(row: Any) -> tuple[np.ndarray, ...]:
    """The paths (``(N, 2)``, metres) of the people of a row (a :class:`SweepRow` or a
    results.jsonl object), in the order of its ``people.names``; none for a row without
    people or from before rows kept them."""
    paths = _people(row).get("paths_xy") or []
    return tuple(np.asarray(path, dtype=np.float64).reshape(-1, 2) for path in paths)


def people_names(row: Any) -> tuple[str, ...]:
    """The names of a row's moving bodies (``person_0`` ..., ``patrol_0`` ...)."""
    return tuple(str(name) for name in _people(row).get("names") or [])


def contact_points(row: Any) -> np.ndarray:
    """``(K, 2)``: where the robot was at each of a row's contacts with a person."""
    contacts = _people(row).get("contacts") or []
    points = [c["position"][:2] for c in contacts if isinstance(c, dict) and c.get("position") is not None]
    return np.asarray(points, dtype=np.float64).reshape(-1, 2)


def _fading(path: np.ndarray, colour: str, strongest: float) -> tuple[np.ndarray, list[tuple]]:
    """The segments of ``path`` and their colours, fading from faint at its start to
    ``strongest`` at its end."""
    segments = np.stack([path[:-1], path[1:]], axis=1)
    base = to_rgba(colour)
    alphas = np.linspace(PATH_ALPHA[0] * strongest / PATH_ALPHA[1], strongest, len(segments))
    return segments, [(*base[:3], float(alpha)) for alpha in alphas]


def draw_people(
    ax: Axes, paths: Sequence[np.ndarray], patrols: Sequence[bool] = (), strongest: float = PATH_ALPHA[1]
) -> tuple[bool, bool]:
    """Draw the people's ``paths`` on ``ax`` (one line collection), each fading from faint
    at its start to ``strongest`` at its end, a patrol's (``patrols[i]`` true) in
    :data:`PATROL_COLOUR`; returns whether any crowd path and any patrol path was drawn."""
    segments, colours = [], []
    crowd = patrol_drawn = False
    for index, path in enumerate(paths):
        if len(path) < 2:
            continue
        patrol = index < len(patrols) and patrols[index]
        crowd, patrol_drawn = crowd or not patrol, patrol_drawn or patrol
        lines, line_colours = _fading(path, PATROL_COLOUR if patrol else PEOPLE_COLOUR, strongest)
        segments.append(lines)
        colours += line_colours
    if segments:
        collection = LineCollection(np.concatenate(segments), colors=colours, linewidths=0.8, zorder=1.5)
        collection.set_gid("people")
        ax.add_collection(collection)
    return crowd, patrol_drawn


def draw_row_people(ax: Axes, rows: Sequence[Any]) -> tuple[bool, bool]:
    """Draw the people's paths of every row on ``ax``, fainter the more rows there are;
    returns whether any crowd path and any patrol path was drawn."""
    paths: list[np.ndarray] = []
    patrols: list[bool] = []
    for row in rows:
        names = people_names(row)
        for index, path in enumerate(people_paths(row)):
            paths.append(path)
            patrols.append(index < len(names) and names[index].startswith(PATROL_PREFIX))
    strongest = PATH_ALPHA[1] * min(1.0, float(np.sqrt(10.0 / max(len(rows), 1))))
    return draw_people(ax, paths, patrols, max(strongest, 0.12))


def people_handles(
    crowd: bool, contacts: Sequence[tuple[str, str]] = (), patrols: bool = False
) -> list[Line2D]:
    """Legend entries: the people's paths (``crowd``), the patrols' (``patrols``), and one
    diamond per ``contacts`` entry ``(label, face colour)``."""
    handles = []
    if crowd:
        handles.append(
            Line2D([], [], color=PEOPLE_COLOUR, linewidth=1.2, label="people's paths (fading: earlier)")
        )
    if patrols:
        handles.append(Line2D([], [], color=PATROL_COLOUR, linewidth=1.2, label="patrols' paths"))
    for label, face in contacts:
        handles.append(
            Line2D(
                [], [], linestyle="none", marker="D", markersize=5, markerfacecolor=face,
                markeredgecolor=PEOPLE_COLOUR, label=label,
            )
        )  # fmt: skip
    return handles
