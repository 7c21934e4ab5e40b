"""Floor plans drawn by recursive subdivision: they tile the building, every room is
reachable through doors, loops appear only when asked for."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.worlds import BuildingParams, FloorPlan, SpaceKind, building_preset
from robot_nav.worlds.building import building_rng
from robot_nav.worlds.plan import WallAxis, draw_floor_plan, split_rooms

TOLERANCE_M = 1e-9


def _plan(params: BuildingParams, seed: int) -> FloorPlan:
    return draw_floor_plan(params, building_rng(seed, 0))


def _check_tiling(plan: FloorPlan, params: BuildingParams) -> None:
    rects = [space.rect for space in plan.spaces]
    assert sum(r.area_m2 for r in rects) == pytest.approx(plan.outline.area_m2)
    for first, second in itertools.combinations(rects, 2):
        assert not first.overlaps(second)
    for space in plan.spaces:
        assert plan.outline.contains_rect(space.rect)
        if space.kind is SpaceKind.ROOM:
            assert min(space.rect.size_x_m, space.rect.size_y_m) >= params.min_room_side_m - TOLERANCE_M


def _check_doors(plan: FloorPlan, params: BuildingParams) -> None:
    for door in plan.doors:
        assert params.door_width_min_m - TOLERANCE_M <= door.width_m <= params.door_width_max_m + TOLERANCE_M
        first, second = (plan.spaces[i].rect for i in door.spaces)
        # the doorway lies on the wall the two spaces share, a jamb's length from its ends
        if door.along is WallAxis.X:
            assert door.line_m in (first.y0_m, first.y1_m) and door.line_m in (second.y0_m, second.y1_m)
            low, high = max(first.x0_m, second.x0_m), min(first.x1_m, second.x1_m)
        else:
            assert door.line_m in (first.x0_m, first.x1_m) and door.line_m in (second.x0_m, second.x1_m)
            low, high = max(first.y0_m, second.y0_m), min(first.y1_m, second.y1_m)
        assert low + params.door_jamb_m - TOLERANCE_M <= door.start_m
        assert door.end_m <= high - params.door_jamb_m + TOLERANCE_M


@pytest.mark.parametrize("preset", ["apartment", "office"])
@pytest.mark.parametrize("seed", range(6))
def test_a_plan_tiles_the_building_and_joins_every_space(preset: str, seed: int) -> None:
    params = building_preset(preset)
    plan = _plan(params, seed)
    assert plan.room_count == params.room_count
    assert plan.corridor_count == (1 if params.corridor_width_m > 0 else 0)
    _check_tiling(plan, params)
    _check_doors(plan, params)
    assert plan.component_count() == 1  # every room reachable through doors
    assert plan.cycle_count() == len(plan.doors) - len(plan.spaces) + 1


@settings(max_examples=60, deadline=None)
@given(
    width_ticks=st.integers(60, 400),
    depth_ticks=st.integers(60, 300),
    fraction=st.floats(0.0, 1.0),
    seed=st.integers(0, 10_000),
)
def test_every_room_count_that_fits_is_laid_out(
    width_ticks: int, depth_ticks: int, fraction: float, seed: int
) -> None:
    # the subdivision alone (the door tree may still ask for a redraw): never stuck short of the count
    probe = BuildingParams(width_m=width_ticks * 0.05, depth_m=depth_ticks * 0.05, room_count=1)
    count = max(1, round(fraction * probe.room_capacity()))
    params = BuildingParams(
        width_m=probe.width_m, depth_m=probe.depth_m, room_count=count, furniture_density=0.0
    )
    side = params.ticks(params.min_room_side_m)
    rooms = split_rooms((0, 0, width_ticks, depth_ticks), count, side, building_rng(seed, 0))
    assert len(rooms) == count
    # the rooms tile the rectangle, each at least a side wide and deep
    assert sum((x1 - x0) * (y1 - y0) for x0, y0, x1, y1 in rooms) == width_ticks * depth_ticks
    for x0, y0, x1, y1 in rooms:
        assert x0 >= 0 and x0 + side <= x1 <= width_ticks and y0 >= 0 and y0 + side <= y1 <= depth_ticks
    for (ax0, ay0, ax1, ay1), (bx0, by0, bx1, by1) in itertools.combinations(rooms, 2):
        assert min(ax1, bx1) <= max(ax0, bx0) or min(ay1, by1) <= max(ay0, by0)  # no overlap


def test_the_office_rooms_beside_the_corridor_open_onto_it() -> None:
    params = building_preset("office")
    for seed in range(4):
        plan = _plan(params, seed)
        corridor = next(s for s in plan.spaces if s.kind is SpaceKind.CORRIDOR)
        joined = {i for door in plan.doors if corridor.index in door.spaces for i in door.spaces}
        for space in plan.spaces:
            rect, hall = space.rect, corridor.rect
            touches = (rect.y1_m == hall.y0_m or rect.y0_m == hall.y1_m) and (
                min(rect.x1_m, hall.x1_m) - max(rect.x0_m, hall.x0_m) >= 1.5
            )
            if space.kind is SpaceKind.ROOM and touches:
                assert space.index in joined, (seed, space.name)


@pytest.mark.parametrize("preset", ["apartment", "office"])
def test_no_loops_without_extra_doors_and_loops_with_them(preset: str) -> None:
    tree = building_preset(preset, loop_probability=0.0)
    looped = building_preset(preset, loop_probability=1.0)
    for seed in range(8):
        plan = _plan(tree, seed)
        assert plan.cycle_count() == 0 and not any(door.loop for door in plan.doors)
        assert len(plan.doors) == len(plan.spaces) - 1
        plan = _plan(looped, seed)
        assert plan.cycle_count() > 0
        assert plan.cycle_count() == sum(1 for door in plan.doors if door.loop)


def test_walls_leave_the_doorways_open_and_close_the_corners() -> None:
    plan = _plan(BuildingParams(), 3)
    for door in plan.doors:
        middle = 0.5 * (door.start_m + door.end_m)
        on_line = [w for w in plan.walls if w.along is door.along and w.line_m == door.line_m]
        assert not any(w.start_m < middle < w.end_m for w in on_line)
        assert any(abs(w.end_m - door.start_m) < TOLERANCE_M for w in on_line)  # a jamb at each side
        assert any(abs(w.start_m - door.end_m) < TOLERANCE_M for w in on_line)
    half = plan.wall_thickness_m / 2
    outer = [w for w in plan.walls if w.along is WallAxis.X and w.line_m == 0.0]
    assert min(w.start_m for w in outer) == pytest.approx(-half)  # runs on past the corner


def test_a_plan_record_reads_back() -> None:
    plan = _plan(building_preset("office"), 5)
    again = FloorPlan.from_dict(plan.to_dict())
    assert again == plan


def test_the_same_generator_state_gives_the_same_plan() -> None:
    params = building_preset("office")
    assert _plan(params, 11) == _plan(params, 11)
    assert _plan(params, 11) != _plan(params, 12)
    assert np.isclose(_plan(params, 11).outline.area_m2, 24 * 14)
