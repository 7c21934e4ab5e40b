"""Generated worlds built for the bundled robot: byte-identical for a seed, every room
reachable on the world's own inflated grid, doors of the drawn width in the rasterised
grid, generator bugs caught and redrawn, impossible requests refused in one line."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from robot_nav.errors import ParameterError, SceneError
from robot_nav.grid.occupancy import CellClass, GridSpec
from robot_nav.grid.regions import free_region_labels
from robot_nav.worlds import (
    BuildingParams,
    GeneratedWorld,
    building_preset,
    draw_building,
    generate_world,
    space_labels,
)
from robot_nav.worlds import building as building_module
from robot_nav.worlds.furniture import DOOR_CLEAR_BESIDE_M, FurniturePiece
from robot_nav.worlds.plan import Door, WallAxis
from tests.timeouts import RUN_S


@pytest.fixture(scope="module")
def apartment(tmp_path_factory: pytest.TempPathFactory) -> GeneratedWorld:
    path = tmp_path_factory.mktemp("apartment") / "world.xml"
    return generate_world(building_preset("apartment", loop_probability=1.0), 4, path)


@pytest.fixture(scope="module")
def office(tmp_path_factory: pytest.TempPathFactory) -> GeneratedWorld:
    path = tmp_path_factory.mktemp("office") / "world.xml"
    params = building_preset("office", door_width_min_m=0.9, door_width_max_m=0.9, loop_probability=0.0)
    return generate_world(params, 7, path)


DIGEST = """
import hashlib
from robot_nav.worlds import building_preset, draw_building
texts = [draw_building(building_preset(p), s).xml() for p in ("apartment", "office") for s in range(5)]
print(hashlib.sha256("".join(texts).encode()).hexdigest())
"""


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_the_bytes_do_not_depend_on_the_process() -> None:
    digests = set()
    for hash_seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        done = subprocess.run(
            [sys.executable, "-c", DIGEST], capture_output=True, text=True, env=env, timeout=RUN_S
        )
        assert done.returncode == 0, done.stderr
        digests.add(done.stdout.strip())
    assert len(digests) == 1


def test_the_same_seed_and_options_give_byte_identical_mjcf(tmp_path: Path) -> None:
    params = building_preset("office")
    first = draw_building(params, 21).xml()
    assert draw_building(params, 21).xml() == first
    assert draw_building(params, 22).xml() != first
    assert draw_building(replace(params, loop_probability=0.9), 21).xml() != first
    one = generate_world(BuildingParams(), 5, tmp_path / "a.xml")
    two = generate_world(BuildingParams(), 5, tmp_path / "b.xml")
    assert (tmp_path / "a.xml").read_bytes() == (tmp_path / "b.xml").read_bytes()
    assert one.building.record() == two.building.record()


@pytest.mark.parametrize("world_name", ["apartment", "office"])
def test_every_room_is_reachable_on_the_world_grid(world_name: str, request: pytest.FixtureRequest) -> None:
    generated: GeneratedWorld = request.getfixturevalue(world_name)
    assert generated.reachability.passed and generated.reachability.unreachable == ()
    grid = generated.world.grid
    labels, inside = free_region_labels(grid)
    main = int(np.argmax(np.bincount(labels[inside])))
    spaces = space_labels(generated.building.plan, grid.spec)
    for space in generated.building.plan.spaces:
        cells = (spaces == space.index) & inside
        assert np.count_nonzero(cells & (labels == main)) > 0, space.name
        # nearly all of the room: at most a pocket under a table is cut off
        assert np.count_nonzero(cells & (labels != main)) * grid.spec.resolution_m**2 <= 0.5


def _door_gap_cells(occupied: np.ndarray, spec: GridSpec, door: Door) -> int:
    """The run of free cells along the wall's line of cells through the doorway's middle."""
    inside_wall = door.line_m - 0.025  # a line through the wall, off the cell edges
    middle = 0.5 * (door.start_m + door.end_m)
    if door.along is WallAxis.X:
        row, index = spec.world_to_cell(middle, inside_wall)
        line = occupied[row, :]
    else:
        index, col = spec.world_to_cell(inside_wall, middle)
        line = occupied[:, col]
    assert not line[index]
    low, high = index, index
    while not line[low - 1]:
        low -= 1
    while not line[high + 1]:
        high += 1
    return high - low + 1


@pytest.mark.parametrize("world_name", ["apartment", "office"])
def test_doors_of_the_drawn_width_show_in_the_rasterised_grid(
    world_name: str, request: pytest.FixtureRequest
) -> None:
    generated: GeneratedWorld = request.getfixturevalue(world_name)
    grid = generated.world.grid
    occupied = grid.classes == CellClass.OCCUPIED
    resolution = grid.spec.resolution_m
    for door in generated.building.plan.doors:
        assert _door_gap_cells(occupied, grid.spec, door) * resolution == pytest.approx(door.width_m), door
        # and the robot passes: the doorway's middle is a FREE cell of the inflated grid
        x_m, y_m = door.centre_xy_m
        assert grid.traversable[grid.spec.world_to_cell(x_m, y_m)], door


def test_requested_door_width_is_the_drawn_width(office: GeneratedWorld) -> None:
    assert {round(door.width_m, 9) for door in office.building.plan.doors} == {0.9}


def test_loops_when_asked_for_and_none_otherwise(apartment: GeneratedWorld, office: GeneratedWorld) -> None:
    assert (
        apartment.metrics.cycle_count > 0
        and apartment.metrics.loop_door_count == apartment.metrics.cycle_count
    )
    assert office.metrics.cycle_count == 0 and office.metrics.door_count == office.metrics.room_count


def test_world_metrics_count_the_plan(apartment: GeneratedWorld) -> None:
    metrics, plan = apartment.metrics, apartment.building.plan
    assert (metrics.room_count, metrics.corridor_count, metrics.door_count) == (5, 0, len(plan.doors))
    assert metrics.cycle_count == len(plan.doors) - 5 + 1
    assert 0.0 < metrics.free_area_m2 < metrics.floor_area_m2 < 12 * 9
    assert metrics.floor_area_m2 == pytest.approx(
        sum((s.rect.size_x_m - 0.1) * (s.rect.size_y_m - 0.1) for s in plan.spaces)
    )
    assert set(metrics.to_dict()) >= {"room_count", "door_count", "cycle_count", "free_area_m2"}


def test_furniture_keeps_clear_of_every_doorway(apartment: GeneratedWorld, office: GeneratedWorld) -> None:
    for generated in (apartment, office):
        params = generated.building.params
        zones = [
            d.clear_zone(params.door_clear_depth_m, DOOR_CLEAR_BESIDE_M)
            for d in generated.building.plan.doors
        ]
        assert generated.building.furniture
        for piece in generated.building.furniture:
            assert not any(piece.footprint.overlaps(zone) for zone in zones), piece


def test_the_scan_passes_under_tables_but_not_their_legs(office: GeneratedWorld) -> None:
    grid = office.world.grid
    tables = [p for p in office.building.furniture if p.kind in ("table", "desk")]
    assert tables
    for table in tables:
        assert grid.class_at(*grid.spec.world_to_cell(table.x_m, table.y_m)) is not CellClass.OCCUPIED
        yaw = table.yaw_rad
        local = np.array([table.length_m / 2 - 0.06, table.depth_m / 2 - 0.06])
        leg = np.array(
            [
                math.cos(yaw) * local[0] - math.sin(yaw) * local[1],
                math.sin(yaw) * local[0] + math.cos(yaw) * local[1],
            ]
        )
        assert (
            grid.class_at(*grid.spec.world_to_cell(table.x_m + leg[0], table.y_m + leg[1]))
            is CellClass.OCCUPIED
        )


def _blocking_sofa(plan, params, rng):  # type: ignore[no-untyped-def]
    """Furniture with a generator bug: a sofa across the first door of the plan (on a
    tree plan, that cuts the building in two)."""
    door = plan.doors[0]
    x_m, y_m = door.centre_xy_m
    first = plan.spaces[door.spaces[0]].rect
    if door.along is WallAxis.X:  # the door is in a wall along x: the sofa lies along x below it
        offset = -0.5 if first.y1_m == door.line_m else 0.5
        return (FurniturePiece("sofa", door.spaces[0], x_m, y_m + offset, 0.0, 2.0, 0.85, 0.85),)
    offset = -0.5 if first.x1_m == door.line_m else 0.5
    return (FurniturePiece("sofa", door.spaces[0], x_m + offset, y_m, math.pi / 2, 2.0, 0.85, 0.85),)


def test_a_door_closed_by_furniture_is_caught_and_redrawn(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real = building_module.furnish
    calls = []

    def furnish_badly_once(plan, params, rng):  # type: ignore[no-untyped-def]
        calls.append(1)
        return _blocking_sofa(plan, params, rng) if len(calls) == 1 else real(plan, params, rng)

    monkeypatch.setattr(building_module, "furnish", furnish_badly_once)
    generated = generate_world(BuildingParams(loop_probability=0.0), 8, tmp_path / "w.xml")
    assert generated.draws == 2 and generated.building.draw == 1
    assert generated.reachability.passed


def test_a_generator_that_always_fails_gives_up_in_one_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(building_module, "furnish", _blocking_sofa)
    path = tmp_path / "w.xml"
    with pytest.raises(SceneError) as exc:
        generate_world(BuildingParams(loop_probability=0.0, max_attempts=2), 8, path)
    message = str(exc.value)
    assert "\n" not in message and "none of 2 draws passed the reachability check" in message
    assert "no way into room_" in message
    assert not path.exists()


def test_doors_narrower_than_the_robot_are_refused_in_one_line(tmp_path: Path) -> None:
    path = tmp_path / "w.xml"
    with pytest.raises(ParameterError) as exc:
        generate_world(BuildingParams(door_width_min_m=0.5, door_width_max_m=0.55), 1, path)
    message = str(exc.value)
    assert "\n" not in message
    assert message.startswith(
        "building option 'door_width_min_m': 0.5 m is narrower than the robot's inflated"
    )
    assert message.endswith("set door_width_min_m to at least 0.60")
    assert not path.exists()
    with pytest.raises(ParameterError, match="'furniture_gap_m': 0.4 m is narrower"):
        generate_world(BuildingParams(furniture_gap_m=0.4), 1, path)


def test_a_negative_seed_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ParameterError, match="seed must be a whole number >= 0"):
        generate_world(BuildingParams(), -1, tmp_path / "w.xml")
