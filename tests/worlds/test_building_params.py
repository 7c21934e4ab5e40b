"""The generator's options: defaults, presets and one-line errors for impossible requests."""

from __future__ import annotations

import pytest

from robot_nav.config import yaml_keys
from robot_nav.errors import ParameterError, UnknownName
from robot_nav.worlds import PRESET_NAMES, BuildingParams, FurnitureMix, building_preset


def _one_line(exc: pytest.ExceptionInfo) -> str:
    message = str(exc.value)
    assert "\n" not in message
    return message


def test_the_presets_are_an_apartment_and_an_office() -> None:
    apartment, office = building_preset("apartment"), building_preset("office")
    assert PRESET_NAMES == ("apartment", "office")
    assert apartment == BuildingParams()
    assert (apartment.width_m, apartment.depth_m, apartment.room_count, apartment.corridor_width_m) == (
        12,
        9,
        5,
        0,
    )
    assert (
        office.corridor_width_m == 2.0 and office.room_count == 10 and office.width_m * office.depth_m > 300
    )
    assert building_preset("office", room_count=12).room_count == 12


def test_unknown_presets_and_options_are_named() -> None:
    with pytest.raises(
        UnknownName, match="unknown building preset 'castle'; choose one of apartment, office"
    ):
        building_preset("castle")
    with pytest.raises(ParameterError, match="building option 'rooms': unknown"):
        building_preset("apartment", rooms=3)


def test_keys_name_every_option_field() -> None:
    params = BuildingParams()
    assert set(yaml_keys(BuildingParams).values()) <= set(vars(params))
    assert params.options()["rooms"] == 5 and params.options()["furniture"]["table"] == 1.0


@pytest.mark.parametrize(
    ("changes", "option", "fix"),
    [
        ({"room_count": 40}, "room_count", "at most 12 do); lower room_count"),
        ({"room_count": 0}, "room_count", "expected a whole number >= 1"),
        ({"door_width_min_m": 1.2, "door_width_max_m": 1.0}, "door_width_max_m", "must be >= 1.2"),
        ({"door_width_min_m": 2.0, "door_width_max_m": 2.0}, "door_width_min_m", "raise min_room_side_m"),
        ({"loop_probability": 1.5}, "loop_probability", "from 0 to 1"),
        ({"furniture_density": 0.7}, "furniture_density", "use at most 0.5"),
        ({"floor_material": "lava"}, "floor_material", "choose one of"),
        ({"corridor_width_m": 5.0}, "corridor_width_m", "narrow the corridor or enlarge the building"),
        ({"corridor_width_m": 0.5}, "corridor_width_m", "narrower than the doors"),
        ({"corridor_width_m": 2.0, "room_count": 1}, "room_count", "at least 2 rooms"),
        ({"width_m": 1.0}, "width_m", "must be >= 2.5"),
        ({"max_attempts": 0}, "max_attempts", "whole number >= 1"),
        ({"wall_thickness_m": float("nan")}, "wall_thickness_m", "expected a number"),
        ({"furniture": FurnitureMix(0, 0, 0, 0, 0)}, "furniture", "every weight is 0"),
    ],
)
def test_an_impossible_request_is_one_line_naming_the_option(changes: dict, option: str, fix: str) -> None:
    with pytest.raises(ParameterError) as exc:
        BuildingParams(**changes)
    message = _one_line(exc)
    assert message.startswith(f"building option '{option}': ")
    assert fix in message


def test_the_room_capacity_counts_whole_rooms() -> None:
    assert BuildingParams().room_capacity() == 4 * 3  # 12 x 9 m in rooms of 2.5 m
    assert building_preset("office").room_capacity() == 8 * 4  # 24 m long, 12 m across beside the corridor
    assert BuildingParams(room_count=12).room_count == 12  # exactly the capacity is fine
