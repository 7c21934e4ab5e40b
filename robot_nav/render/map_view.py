"""A picture of a world's map before running it: the rasterised and inflated grid with
metre axes and a legend, unmapped obstacles, and a scenario's start, goal and first plan.

Drawn with matplotlib's object API (``Figure`` and ``savefig``, never pyplot), so no
display and no OpenGL backend is needed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from robot_nav.geometry import Pose2D
from robot_nav.grid.inflate import InflatedGrid
from robot_nav.grid.occupancy import CellClass
from robot_nav.report.palette import UNMAPPED_HEX
from robot_nav.report.people import PATROL_COLOUR, PEOPLE_COLOUR

_COLOURS = {
    CellClass.FREE: "#ffffff",
    CellClass.INFLATED: "#d9c7e8",
    CellClass.OCCUPIED: "#202020",
    CellClass.UNKNOWN: "#9e9e9e",
}
UNMAPPED_FILL = UNMAPPED_HEX
"""The cells of obstacles left off the map: the colour every figure and video gives them."""
_START, _GOAL = "#1f77b4", "#2ca02c"
_GRID_PATH, _PATH = "#d62728", "#17becf"


@dataclass(frozen=True, eq=False)
class MapView:
    """What to draw: the map, optionally the grid with unmapped obstacles on it, a
    start pose, a goal with its tolerance, and paths (world (N, 2) polylines)."""

    title: str
    grid: InflatedGrid
    known_grid: InflatedGrid | None = None
    start: Pose2D | None = None
    goal_xy_m: tuple[float, float] | None = None
    goal_tolerance_m: float = 0.0
    grid_path_m: np.ndarray | None = None
    path_m: np.ndarray | None = None
    note: str | None = None
    people_xy_m: np.ndarray | None = None
    """Where the crowd's people start, ``(n, 2)`` (None: no crowd drawn)."""
    people_radius_m: float = 0.25
    patrol_routes_m: tuple[np.ndarray, ...] = ()
    """Each patrol's waypoints, ``(k, 2)``, in the order it walks them."""


def map_figure(view: MapView) -> Figure:
    """The figure of ``view``: cells coloured by class (white free, lilac inflated, black
    occupied, grey unknown, orange unmapped), the patrols' routes and where the crowd
    starts, x and y in metres, a legend."""
    spec = view.grid.spec
    extent = (
        spec.origin_x_m,
        spec.origin_x_m + spec.width_m,
        spec.origin_y_m,
        spec.origin_y_m + spec.height_m,
    )
    aspect = spec.height_m / spec.width_m
    figure = Figure(figsize=(9.0, max(3.0, 9.0 * aspect) + 0.8), layout="constrained")
    axes = figure.add_subplot()
    palette = ListedColormap([_COLOURS[CellClass(code)] for code in range(4)] + [UNMAPPED_FILL])
    image = view.grid.classes.astype(np.int16)
    handles = [Patch(facecolor=_COLOURS[c], edgecolor="#808080", label=c.name.lower()) for c in _COLOURS]
    if view.known_grid is not None and view.known_grid is not view.grid:
        unmapped = (view.known_grid.classes == CellClass.OCCUPIED) & (view.grid.classes != CellClass.OCCUPIED)
        if unmapped.any():
            image[unmapped] = 4
            handles.append(Patch(facecolor=UNMAPPED_FILL, label="unmapped (left off the map)"))
    axes.imshow(image, origin="lower", extent=extent, cmap=palette, vmin=0, vmax=4, interpolation="nearest")
    for points, colour, label, width in (
        (view.grid_path_m, _GRID_PATH, "first plan (grid path)", 1.0),
        (view.path_m, _PATH, "path followed (smoothed)", 2.0),
    ):
        if points is not None and len(points) > 1:
            axes.plot(points[:, 0], points[:, 1], color=colour, linewidth=width)
            handles.append(Line2D([], [], color=colour, linewidth=width, label=label))
    handles += _draw_people(axes, view)
    if view.start is not None:
        start = view.start
        length_m = 0.06 * max(spec.width_m, spec.height_m)
        axes.plot(start.x_m, start.y_m, "o", color=_START, markersize=8)
        axes.annotate(
            "",
            xy=(
                start.x_m + length_m * math.cos(start.yaw_rad),
                start.y_m + length_m * math.sin(start.yaw_rad),
            ),
            xytext=(start.x_m, start.y_m),
            arrowprops={"arrowstyle": "->", "color": _START, "linewidth": 2},
        )
        handles.append(Line2D([], [], color=_START, marker="o", linestyle="", label="start (arrow: yaw)"))
    if view.goal_xy_m is not None:
        axes.plot(*view.goal_xy_m, "*", color=_GOAL, markersize=14)
        if view.goal_tolerance_m > 0:
            axes.add_patch(Circle(view.goal_xy_m, view.goal_tolerance_m, fill=False, color=_GOAL))
        handles.append(Line2D([], [], color=_GOAL, marker="*", linestyle="", markersize=12, label="goal"))
    axes.set_xlim(extent[0], extent[1])
    axes.set_ylim(extent[2], extent[3])
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.set_aspect("equal")
    axes.grid(True, color="#b0b0b0", linewidth=0.4, alpha=0.6)
    subtitle = (
        f"{spec.cols} x {spec.rows} cells of {spec.resolution_m:g} m, inflated by {view.grid.radius_m:.2f} m"
    )
    axes.set_title(f"{view.title}\n{subtitle}" + (f"\n{view.note}" if view.note else ""), fontsize=10)
    axes.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    return figure


def _draw_people(axes, view: MapView) -> list[Line2D]:
    """Draw the patrols' routes (dashed, waypoints as squares) and where the crowd's people
    start (circles as wide as a person); returns their legend entries."""
    handles = []
    for route in view.patrol_routes_m:
        axes.plot(route[:, 0], route[:, 1], "--s", color=PATROL_COLOUR, linewidth=1.4, markersize=4)
    if view.patrol_routes_m:
        label = f"patrol route ({len(view.patrol_routes_m)})"
        handles.append(
            Line2D([], [], color=PATROL_COLOUR, linestyle="--", marker="s", markersize=4, label=label)
        )
    if view.people_xy_m is not None and len(view.people_xy_m):
        for x_m, y_m in view.people_xy_m:
            axes.add_patch(Circle((x_m, y_m), view.people_radius_m, color=PEOPLE_COLOUR, alpha=0.7))
        label = f"person of the crowd at the start ({len(view.people_xy_m)})"
        handles.append(Line2D([], [], color=PEOPLE_COLOUR, marker="o", linestyle="", alpha=0.7, label=label))
    return handles


def write_map_png(view: MapView, path: str | Path, dpi: int = 110) -> Path:
    """Write the figure of ``view`` as a PNG (parent folders are created)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    map_figure(view).savefig(target, dpi=dpi, bbox_inches="tight", pad_inches=0.15)
    return target
