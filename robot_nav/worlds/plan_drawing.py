"""Drawing a floor plan (:func:`draw_floor_plan`).

Method: recursive subdivision (a binary space partition), with an optional corridor
spine. The building's rectangle (or, with a corridor, each strip beside the corridor)
is cut in two, across its longer side more often than not, at a jittered point that
leaves each half room for its share of the rooms, until every piece is one room. Why
this method: it tiles the outline exactly (no gaps or slivers to clean up), its rooms
are rectangles with shared straight walls (so doors are intervals on wall lines and
walls are a few boxes), every requested room count that fits is reached by the
counting rule below, and a corridor spine with rooms on both sides is the layout of
most offices, while plain subdivision gives apartment-like plans. Room growth would
give less regular rooms but needs repair of the leftover space; a grid of cells gives
rooms of one size.

Counting rule: a rectangle ``w`` x ``h`` holds ``floor(w / s) * floor(h / s)`` rooms of
side at least ``s``; a cut is placed only where both halves hold their share, so the
subdivision never strands a room.

Doors: the room graph's nodes are the spaces (rooms and the corridor); two spaces that
share a wall long enough for the narrowest door plus a jamb at each end may get a door.
A random spanning tree over those pairs gets doors (corridor pairs first, so every room
touching the corridor opens onto it), so every space is reachable; every other pair gets
an extra door with the loop probability, each extra door closing a cycle.

All coordinates are whole multiples of the snap length while drawing (integer "ticks"),
and metres in the plan; x east, y north, the outline's lower-left corner at the origin.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from robot_nav.worlds.floor_plan import (
    Door,
    FloorPlan,
    PlanDrawError,
    Rect,
    Space,
    SpaceKind,
    WallAxis,
    WallSegment,
    find_root,
    join,
)
from robot_nav.worlds.params import BuildingParams

CUT_JITTER = 0.15
"""A cut lands within this fraction of the side's length of the proportional point."""

# ---- drawing, in integer ticks ------------------------------------------------------

TickRect = tuple[int, int, int, int]
"""(x0, y0, x1, y1) in ticks."""


def _capacity(length: int, across: int, side: int) -> int:
    return (length // side) * (across // side)


def split_rooms(rect: TickRect, count: int, side: int, rng: np.random.Generator) -> list[TickRect]:
    """``rect`` cut into ``count`` rooms of at least ``side`` ticks a side by the counting
    rule (see the module docstring): the rooms tile ``rect``. Every count up to
    ``floor(width / side) * floor(depth / side)`` is reached. Raises PlanDrawError for a
    count that does not fit."""
    rooms: list[TickRect] = []
    _split(rect, count, side, rng, rooms)
    return rooms


def _split(rect: TickRect, count: int, side: int, rng: np.random.Generator, out: list[TickRect]) -> None:
    """Cut ``rect`` into ``count`` rooms of at least ``side`` a side (appended to ``out``)."""
    if count == 1:
        out.append(rect)
        return
    x0, y0, x1, y1 = rect
    width, depth = x1 - x0, y1 - y0
    prefer_x = rng.random() < width * width / (width * width + depth * depth)
    jitter = rng.uniform(-CUT_JITTER, CUT_JITTER)
    firsts = sorted(range(1, count), key=lambda n: (abs(2 * n - count), n))
    if rng.random() < 0.5:  # which of two equally balanced shares comes first
        firsts = sorted(firsts, key=lambda n: (abs(2 * n - count), -n))
    for axis in ("x", "y") if prefer_x else ("y", "x"):
        length, across = (width, depth) if axis == "x" else (depth, width)
        per_strip = across // side
        if per_strip == 0:
            continue
        for first in firsts:
            low = side * math.ceil(first / per_strip)
            high = length - side * math.ceil((count - first) / per_strip)
            if low > high:
                continue
            cut = min(high, max(low, round(length * (first / count + jitter))))
            if axis == "x":
                halves = ((x0, y0, x0 + cut, y1), (x0 + cut, y0, x1, y1))
            else:
                halves = ((x0, y0, x1, y0 + cut), (x0, y0 + cut, x1, y1))
            _split(halves[0], first, side, rng, out)
            _split(halves[1], count - first, side, rng, out)
            return
    raise PlanDrawError(f"cannot cut {width} x {depth} ticks into {count} rooms")


def _corridor_layout(params: BuildingParams, rng: np.random.Generator) -> tuple[list[TickRect], TickRect]:
    """Rooms on both sides of a corridor along the longer side, and the corridor."""
    ticks = params.ticks
    width, depth = ticks(params.width_m), ticks(params.depth_m)
    side, corridor, count = ticks(params.min_room_side_m), ticks(params.corridor_width_m), params.room_count
    along_x = width >= depth
    length, across = (width, depth) if along_x else (depth, width)
    strips = across - corridor
    wanted = round(rng.uniform(0.35, 0.65) * strips)
    best: tuple[int, int, int] | None = None  # (distance from wanted, first strip, rooms there)
    for first_strip in range(side, strips - side + 1):
        second_strip = strips - first_strip
        share = min(count - 1, max(1, round(count * first_strip / strips)))
        for rooms in sorted(range(1, count), key=lambda n: abs(n - share)):
            fits = _capacity(length, first_strip, side) >= rooms
            if fits and _capacity(length, second_strip, side) >= count - rooms:
                candidate = (abs(first_strip - wanted), first_strip, rooms)
                if best is None or candidate < best:
                    best = candidate
                break
    if best is None:
        raise PlanDrawError("no corridor position leaves room for every room")
    _, first_strip, rooms = best
    strip_rects = [(0, 0, length, first_strip), (0, first_strip + corridor, length, across)]
    corridor_rect = (0, first_strip, length, first_strip + corridor)
    out: list[TickRect] = []
    _split(strip_rects[0], rooms, side, rng, out)
    _split(strip_rects[1], count - rooms, side, rng, out)
    if along_x:
        return out, corridor_rect
    return [_swap_axes(r) for r in out], _swap_axes(corridor_rect)


def _swap_axes(rect: TickRect) -> TickRect:
    """The rectangle mirrored about the diagonal (x and y swapped)."""
    return (rect[1], rect[0], rect[3], rect[2])


@dataclass(frozen=True)
class _SharedWall:
    first: int
    second: int
    along: WallAxis
    line: int
    start: int
    end: int


def _shared_walls(rects: Sequence[TickRect]) -> list[_SharedWall]:
    """Every stretch of wall two rectangles share, pairs in index order."""
    shared = []
    for i, a in enumerate(rects):
        for j in range(i + 1, len(rects)):
            b = rects[j]
            if a[2] == b[0] or b[2] == a[0]:  # side by side: a wall along y
                start, end = max(a[1], b[1]), min(a[3], b[3])
                if end > start:
                    shared.append(_SharedWall(i, j, WallAxis.Y, a[2] if a[2] == b[0] else a[0], start, end))
            if a[3] == b[1] or b[3] == a[1]:  # one above the other: a wall along x
                start, end = max(a[0], b[0]), min(a[2], b[2])
                if end > start:
                    shared.append(_SharedWall(i, j, WallAxis.X, a[3] if a[3] == b[1] else a[1], start, end))
    return shared


def _door_intervals(
    params: BuildingParams, rects: Sequence[TickRect], corridor: int | None, rng: np.random.Generator
) -> list[tuple[_SharedWall, int, int, bool]]:
    """(wall, door start, door end, loop) for every door, in ticks: widths on the snap
    lattice from the minimum (rounded up) to the maximum (rounded down, but never below
    the minimum)."""
    jamb = math.ceil(params.door_jamb_m / params.snap_m - 1e-9)
    narrowest = math.ceil(params.door_width_min_m / params.snap_m - 1e-9)
    widest = max(narrowest, math.floor(params.door_width_max_m / params.snap_m + 1e-9))
    eligible = [w for w in _shared_walls(rects) if w.end - w.start >= narrowest + 2 * jamb]
    keys = rng.random(len(eligible))
    order = sorted(
        range(len(eligible)),
        key=lambda k: (0 if corridor in (eligible[k].first, eligible[k].second) else 1, keys[k]),
    )
    parent = list(range(len(rects)))
    in_tree = [False] * len(eligible)
    for k in order:
        in_tree[k] = join(parent, eligible[k].first, eligible[k].second)
    if len({find_root(parent, i) for i in range(len(rects))}) > 1:
        raise PlanDrawError("some rooms share no wall long enough for a door")
    doors = []
    for k, wall in enumerate(eligible):
        loop = not in_tree[k]
        if loop and not rng.random() < params.loop_probability:
            continue
        most = min(widest, wall.end - wall.start - 2 * jamb)
        door_width = int(rng.integers(narrowest, most + 1))
        start = int(rng.integers(wall.start + jamb, wall.end - jamb - door_width + 1))
        doors.append((wall, start, start + door_width, loop))
    return doors


def _union_intervals(intervals: list[tuple[int, int]]) -> list[tuple[int, int]]:
    merged: list[tuple[int, int]] = []
    for start, end in sorted(intervals):
        if merged and start <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], end))
        else:
            merged.append((start, end))
    return merged


def _walls(
    rects: Sequence[TickRect],
    doors: Sequence[tuple[_SharedWall, int, int, bool]],
    snap_m: float,
    half_m: float,
) -> tuple[WallSegment, ...]:
    """The wall boxes: every room edge once, minus the doorways; ends that are not a
    doorway's jamb run on by half a wall so corners close."""
    edges: dict[tuple[WallAxis, int], list[tuple[int, int]]] = {}
    for x0, y0, x1, y1 in rects:
        for line in (y0, y1):
            edges.setdefault((WallAxis.X, line), []).append((x0, x1))
        for line in (x0, x1):
            edges.setdefault((WallAxis.Y, line), []).append((y0, y1))
    gaps: dict[tuple[WallAxis, int], list[tuple[int, int]]] = {}
    for wall, start, end, _ in doors:
        gaps.setdefault((wall.along, wall.line), []).append((start, end))
    segments = []
    for key in sorted(edges):
        along, line = key
        for start, end in _union_intervals(edges[key]):
            pieces = [(start, end, False, False)]  # (start, end, starts at a jamb, ends at a jamb)
            for gap_start, gap_end in sorted(gaps.get(key, [])):
                next_pieces = []
                for piece_start, piece_end, open_start, open_end in pieces:
                    if gap_end <= piece_start or gap_start >= piece_end:
                        next_pieces.append((piece_start, piece_end, open_start, open_end))
                        continue
                    if gap_start > piece_start:
                        next_pieces.append((piece_start, gap_start, open_start, True))
                    if gap_end < piece_end:
                        next_pieces.append((gap_end, piece_end, True, open_end))
                pieces = next_pieces
            for piece_start, piece_end, open_start, open_end in pieces:
                segments.append(
                    WallSegment(
                        along,
                        _metres(line, snap_m),
                        _metres(piece_start, snap_m) - (0.0 if open_start else half_m),
                        _metres(piece_end, snap_m) + (0.0 if open_end else half_m),
                    )
                )
    return tuple(segments)


def _metres(ticks: int, snap_m: float) -> float:
    return round(ticks * snap_m, 9)


def _rect(rect: TickRect, snap_m: float) -> Rect:
    return Rect(*(_metres(value, snap_m) for value in rect))


def draw_floor_plan(params: BuildingParams, rng: np.random.Generator) -> FloorPlan:
    """One floor plan drawn from ``rng`` (deterministic for a given generator state).

    Raises PlanDrawError when this draw cannot place the rooms or join them (the caller
    draws again from another seed).
    """
    ticks = params.ticks
    width, depth = ticks(params.width_m), ticks(params.depth_m)
    side = ticks(params.min_room_side_m)
    corridor_rect: TickRect | None = None
    if params.corridor_width_m > 0.0:
        rooms, corridor_rect = _corridor_layout(params, rng)
    else:
        rooms = split_rooms((0, 0, width, depth), params.room_count, side, rng)
    rects = [*rooms, *([corridor_rect] if corridor_rect is not None else [])]
    corridor_index = len(rooms) if corridor_rect is not None else None
    doors = _door_intervals(params, rects, corridor_index, rng)
    snap = params.snap_m
    spaces = tuple(Space(i, SpaceKind.ROOM, _rect(r, snap), f"room_{i}") for i, r in enumerate(rooms)) + (
        (Space(len(rooms), SpaceKind.CORRIDOR, _rect(corridor_rect, snap), "corridor"),)
        if corridor_rect
        else ()
    )
    door_records = tuple(
        Door(
            index,
            (wall.first, wall.second),
            wall.along,
            _metres(wall.line, snap),
            _metres(start, snap),
            _metres(end, snap),
            loop,
        )
        for index, (wall, start, end, loop) in enumerate(doors)
    )
    return FloorPlan(
        outline=_rect((0, 0, width, depth), snap),
        spaces=spaces,
        doors=door_records,
        walls=_walls(rects, doors, snap, params.wall_thickness_m / 2.0),
        wall_thickness_m=params.wall_thickness_m,
    )
