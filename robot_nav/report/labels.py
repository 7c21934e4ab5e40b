"""Text labels placed apart: each label beside its point, moved round it (farther out,
with a thin leader line) until it overlaps no label placed before it and stays inside
its axes.

Placement works in display pixels, so it runs on a figure whose layout is settled
(:func:`robot_nav.report.colours.settle_layout`) and freezes that layout afterwards: the
figure is then saved as the labels were placed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from matplotlib.axes import Axes
from matplotlib.text import Annotation
from matplotlib.transforms import Bbox

RADII_PT = (3.0, 9.0, 16.0, 25.0, 36.0, 50.0)
"""How far from its point a label may stand (points), nearest first."""

DIRECTIONS = 8
"""The directions round a point tried at each radius (from up-right, anticlockwise)."""

LEADER_FROM_PT = 9.0
"""A label at least this far from its point gets a thin line to it."""

GAP_PX = 3.0
"""The space kept between two labels (their white backing included)."""

BACKING = {"boxstyle": "square,pad=0.1", "facecolor": "white", "edgecolor": "none", "alpha": 0.75}
"""The box behind a label, so it reads over the lines it lies on."""


@dataclass(frozen=True)
class Label:
    """A label to place: its text, the point (data coordinates) and its colour."""

    text: str
    x: float
    y: float
    colour: str


def _box(anchor: tuple[float, float], size: tuple[float, float], angle: float, radius_px: float) -> Bbox:
    """The box of a label ``size`` (pixels) standing ``radius_px`` from ``anchor`` in the
    direction ``angle``, the side facing the point nearest it."""
    ax_, ay_ = anchor
    width, height = size
    cos, sin = math.cos(angle), math.sin(angle)
    cx = ax_ + radius_px * cos + (0.0 if abs(cos) < 1e-9 else math.copysign(width / 2, cos))
    cy = ay_ + radius_px * sin + (0.0 if abs(sin) < 1e-9 else math.copysign(height / 2, sin))
    return Bbox.from_bounds(cx - width / 2, cy - height / 2, width, height)


def _overlap(box: Bbox, others: Sequence[Bbox]) -> float:
    """The area ``box`` shares with ``others`` (pixels squared)."""
    total = 0.0
    for other in others:
        width = min(box.x1, other.x1) - max(box.x0, other.x0) + GAP_PX
        height = min(box.y1, other.y1) - max(box.y0, other.y0) + GAP_PX
        if width > 0 and height > 0:
            total += width * height
    return total


def _inside(box: Bbox, frame: Bbox) -> bool:
    return box.x0 >= frame.x0 and box.x1 <= frame.x1 and box.y0 >= frame.y0 and box.y1 <= frame.y1


def place_labels(ax: Axes, labels: Sequence[Label], fontsize: float = 7.0) -> list[Annotation]:
    """Add ``labels`` to ``ax``, each where it overlaps no label placed before it and lies
    inside the axes (the candidate with the least overlap when none is free), and return
    their annotations. The figure's layout must be settled; it is frozen afterwards."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    points_to_px = fig.dpi / 72.0
    placed: list[Bbox] = []
    annotations: list[Annotation] = []
    for label in labels:
        anchor = tuple(ax.transData.transform((label.x, label.y)))
        probe = ax.text(0, 0, label.text, fontsize=fontsize)
        extent = probe.get_window_extent(renderer)
        probe.remove()
        size = (extent.width, extent.height)
        best: tuple[float, float, float, Bbox] | None = None
        for radius_pt in RADII_PT:
            for step in range(DIRECTIONS):
                angle = math.pi / 4 + 2 * math.pi * step / DIRECTIONS
                box = _box(anchor, size, angle, radius_pt * points_to_px)
                cost = _overlap(box, placed) + (0.0 if _inside(box, frame) else 1e9)
                if best is None or cost < best[0]:
                    best = (cost, radius_pt, angle, box)
            if best is not None and best[0] == 0.0:
                break
        assert best is not None
        _, radius_pt, angle, box = best
        placed.append(box)
        centre_px = ((box.x0 + box.x1) / 2 - anchor[0], (box.y0 + box.y1) / 2 - anchor[1])
        annotation = ax.annotate(
            label.text,
            (label.x, label.y),
            xytext=(centre_px[0] / points_to_px, centre_px[1] / points_to_px),
            textcoords="offset points",
            ha="center",
            va="center",
            fontsize=fontsize,
            color=label.colour,
            zorder=5,
            bbox=BACKING,
            arrowprops=(
                {"arrowstyle": "-", "color": label.colour, "linewidth": 0.5, "shrinkA": 0, "shrinkB": 0}
                if radius_pt >= LEADER_FROM_PT
                else None
            ),
        )
        annotations.append(annotation)
    fig.set_layout_engine("none")
    return annotations
