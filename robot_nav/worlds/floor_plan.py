"""Floor plans as values: rooms and corridors as rectangles tiling the building, the doors
between them and the wall boxes (:class:`FloorPlan`; drawn by
:mod:`robot_nav.worlds.plan_drawing`). Metres; x east, y north, the outline's
lower-left corner at the origin."""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any

import numpy as np

from robot_nav.errors import MapFormatError, RobotNavError


class PlanDrawError(RobotNavError):
    """One draw of a floor plan could not be completed (the generator draws again)."""


class SpaceKind(enum.StrEnum):
    """What a space of the plan is."""

    ROOM = "room"
    CORRIDOR = "corridor"


class WallAxis(enum.StrEnum):
    """The direction a wall runs: ``x`` (a wall at constant y) or ``y`` (at constant x)."""

    X = "x"
    Y = "y"


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle, x in [``x0_m``, ``x1_m``] and y in [``y0_m``, ``y1_m``]."""

    x0_m: float
    y0_m: float
    x1_m: float
    y1_m: float

    @property
    def size_x_m(self) -> float:
        """Extent along x."""
        return self.x1_m - self.x0_m

    @property
    def size_y_m(self) -> float:
        """Extent along y."""
        return self.y1_m - self.y0_m

    @property
    def area_m2(self) -> float:
        """Area in square metres."""
        return self.size_x_m * self.size_y_m

    @property
    def centre_xy_m(self) -> tuple[float, float]:
        """The centre."""
        return (0.5 * (self.x0_m + self.x1_m), 0.5 * (self.y0_m + self.y1_m))

    def shrunk(self, margin_m: float) -> Rect:
        """This rectangle with every side moved inwards by ``margin_m`` (outwards if
        negative); may be empty (x0 > x1) when the margin exceeds half a side."""
        return Rect(self.x0_m + margin_m, self.y0_m + margin_m, self.x1_m - margin_m, self.y1_m - margin_m)

    def overlaps(self, other: Rect) -> bool:
        """Whether the interiors of the two rectangles meet."""
        return (
            self.x0_m < other.x1_m
            and other.x0_m < self.x1_m
            and self.y0_m < other.y1_m
            and other.y0_m < self.y1_m
        )

    def contains_rect(self, other: Rect) -> bool:
        """Whether ``other`` lies inside this rectangle (edges may touch)."""
        return (
            self.x0_m <= other.x0_m
            and other.x1_m <= self.x1_m
            and self.y0_m <= other.y0_m
            and other.y1_m <= self.y1_m
        )

    def contains(self, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
        """Which points lie in the half-open rectangle [x0, x1) x [y0, y1)."""
        return (x_m >= self.x0_m) & (x_m < self.x1_m) & (y_m >= self.y0_m) & (y_m < self.y1_m)

    def as_list(self) -> list[float]:
        """``[x0, y0, x1, y1]``."""
        return [self.x0_m, self.y0_m, self.x1_m, self.y1_m]


@dataclass(frozen=True)
class Space:
    """A room or corridor: ``index`` in the plan, its rectangle between wall centre
    lines, and a name (``room_3``, ``corridor``)."""

    index: int
    kind: SpaceKind
    rect: Rect
    name: str


@dataclass(frozen=True)
class WallSegment:
    """A straight wall box: running along ``along`` on the line ``line_m`` (the wall's
    centre line: y for a wall along x, x for one along y), from ``start_m`` to ``end_m``
    along it (corner overlaps included, so walls close their corners)."""

    along: WallAxis
    line_m: float
    start_m: float
    end_m: float


@dataclass(frozen=True)
class Door:
    """A doorway between ``spaces`` (two space indices, lower first): the gap from
    ``start_m`` to ``end_m`` in the wall that runs along ``along`` on the line
    ``line_m``. ``loop`` is True for an extra door (one not on the spanning tree)."""

    index: int
    spaces: tuple[int, int]
    along: WallAxis
    line_m: float
    start_m: float
    end_m: float
    loop: bool

    @property
    def width_m(self) -> float:
        """The doorway's clear width."""
        return self.end_m - self.start_m

    @property
    def centre_xy_m(self) -> tuple[float, float]:
        """The centre of the doorway."""
        middle = 0.5 * (self.start_m + self.end_m)
        return (middle, self.line_m) if self.along is WallAxis.X else (self.line_m, middle)

    @property
    def endpoints_xy_m(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """The doorway's two jambs on the wall's centre line."""
        if self.along is WallAxis.X:
            return ((self.start_m, self.line_m), (self.end_m, self.line_m))
        return ((self.line_m, self.start_m), (self.line_m, self.end_m))

    def clear_zone(self, depth_m: float, beside_m: float) -> Rect:
        """The rectangle kept free of furniture: ``depth_m`` either side of the wall,
        ``beside_m`` past each jamb."""
        if self.along is WallAxis.X:
            return Rect(
                self.start_m - beside_m, self.line_m - depth_m, self.end_m + beside_m, self.line_m + depth_m
            )
        return Rect(
            self.line_m - depth_m, self.start_m - beside_m, self.line_m + depth_m, self.end_m + beside_m
        )


@dataclass(frozen=True)
class FloorPlan:
    """A building's plan: the ``outline`` (outer walls' centre lines), the spaces, the
    doors and the wall boxes (``wall_thickness_m`` thick)."""

    outline: Rect
    spaces: tuple[Space, ...]
    doors: tuple[Door, ...]
    walls: tuple[WallSegment, ...]
    wall_thickness_m: float

    @property
    def room_count(self) -> int:
        """Spaces of kind room."""
        return sum(1 for space in self.spaces if space.kind is SpaceKind.ROOM)

    @property
    def corridor_count(self) -> int:
        """Spaces of kind corridor."""
        return sum(1 for space in self.spaces if space.kind is SpaceKind.CORRIDOR)

    def component_count(self) -> int:
        """Connected components of the room graph (spaces joined by doors)."""
        parent = list(range(len(self.spaces)))
        for door in self.doors:
            join(parent, *door.spaces)
        return len({find_root(parent, index) for index in range(len(self.spaces))})

    def cycle_count(self) -> int:
        """Independent cycles of the room graph: doors - spaces + components (0 for a
        tree: one route between any two rooms)."""
        return len(self.doors) - len(self.spaces) + self.component_count()

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready record of the plan (:meth:`from_dict` reads it back)."""
        return {
            "outline": self.outline.as_list(),
            "wall_thickness": self.wall_thickness_m,
            "spaces": [{"kind": s.kind.value, "name": s.name, "rect": s.rect.as_list()} for s in self.spaces],
            "doors": [
                {
                    "spaces": list(d.spaces),
                    "along": d.along.value,
                    "line": d.line_m,
                    "start": d.start_m,
                    "end": d.end_m,
                    "loop": d.loop,
                }
                for d in self.doors
            ],
            "walls": [[w.along.value, w.line_m, w.start_m, w.end_m] for w in self.walls],
        }

    @classmethod
    def from_dict(cls, record: dict[str, Any]) -> FloorPlan:
        """The plan :meth:`to_dict` wrote. Raises MapFormatError for a malformed record."""
        try:
            spaces = tuple(
                Space(i, SpaceKind(s["kind"]), Rect(*map(float, s["rect"])), str(s["name"]))
                for i, s in enumerate(record["spaces"])
            )
            doors = tuple(
                Door(
                    i,
                    (int(d["spaces"][0]), int(d["spaces"][1])),
                    WallAxis(d["along"]),
                    float(d["line"]),
                    float(d["start"]),
                    float(d["end"]),
                    bool(d["loop"]),
                )
                for i, d in enumerate(record["doors"])
            )
            walls = tuple(
                WallSegment(WallAxis(w[0]), float(w[1]), float(w[2]), float(w[3])) for w in record["walls"]
            )
            return cls(
                Rect(*map(float, record["outline"])), spaces, doors, walls, float(record["wall_thickness"])
            )
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            raise MapFormatError(f"not a floor plan record: {exc}") from None


def find_root(parent: list[int], node: int) -> int:
    """The root of ``node``'s set in the union-find forest ``parent`` (halving paths)."""
    while parent[node] != node:
        parent[node] = parent[parent[node]]
        node = parent[node]
    return node


def join(parent: list[int], first: int, second: int) -> bool:
    """Join the sets of two nodes; False when they were already one."""
    root_first, root_second = find_root(parent, first), find_root(parent, second)
    if root_first == root_second:
        return False
    parent[max(root_first, root_second)] = min(root_first, root_second)
    return True
