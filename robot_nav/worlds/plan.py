"""Floor plans: the values (:mod:`robot_nav.worlds.floor_plan`) and their drawing by
recursive subdivision (:mod:`robot_nav.worlds.plan_drawing`), importable from here as
before."""

from robot_nav.worlds.floor_plan import (
    Door,
    FloorPlan,
    PlanDrawError,
    Rect,
    Space,
    SpaceKind,
    WallAxis,
    WallSegment,
)
from robot_nav.worlds.plan_drawing import CUT_JITTER, TickRect, draw_floor_plan, split_rooms

__all__ = [
    "CUT_JITTER",
    "Door",
    "FloorPlan",
    "PlanDrawError",
    "Rect",
    "Space",
    "SpaceKind",
    "TickRect",
    "WallAxis",
    "WallSegment",
    "draw_floor_plan",
    "split_rooms",
]
