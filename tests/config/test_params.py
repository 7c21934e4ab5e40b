"""Parameters declared once: a declaration checks the Python API's values, the reader
reads and names the key from it, and a plugin's params without declarations still read
by their KEYS or field names."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import pytest

from robot_nav.config import DocumentReader, check, error_key, key_of, param, problem_of, yaml_keys
from robot_nav.errors import ParameterError, ScenarioError, field_error


@dataclass(frozen=True)
class _Wheel:
    SECTION: ClassVar[str] = "robot.wheel"

    radius_m: float = param(0.05, yaml="radius", unit="m", gt=0, doc="the tyre's radius")
    spokes: int = param(6, min=3, max=12)
    size_m: tuple[float, float] = param((0.1, 0.02), yaml="size", gt=0, meaning="diameter, width in metres")
    note: str | None = param(None)

    def __post_init__(self) -> None:
        check(self)
        if self.size_m[1] > self.size_m[0]:
            raise field_error(type(self), "size_m", "width must not exceed radius_m * 2")


def test_the_declaration_checks_the_python_api_and_names_the_field() -> None:
    with pytest.raises(ParameterError, match=r"^_Wheel\.radius_m: must be > 0 m, got 0\.0$") as info:
        _Wheel(radius_m=0.0)
    assert (info.value.owner, info.value.field, info.value.problem) == (
        _Wheel,
        "radius_m",
        "must be > 0 m, got 0.0",
    )
    with pytest.raises(ParameterError, match=r"spokes: expected a whole number from 3 to 12, got 2"):
        _Wheel(spokes=2)
    with pytest.raises(
        ParameterError, match=r"size_m: expected \[diameter, width in metres\], got \(0\.1,\)"
    ):
        _Wheel(size_m=(0.1,))  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="expected a non-empty string"):
        _Wheel(note="")
    assert _Wheel(note=None).note is None and _Wheel(radius_m=1).radius_m == 1


def test_the_boundary_names_the_key_and_speaks_in_keys() -> None:
    assert yaml_keys(_Wheel) == {"radius": "radius_m", "spokes": "spokes", "size": "size_m", "note": "note"}
    assert (
        key_of(_Wheel, "size_m") == "robot.wheel.size"
        and key_of(_Wheel, "spokes", 2) == "robot.wheel[2].spokes"
    )
    with pytest.raises(ParameterError) as info:
        _Wheel(size_m=(0.1, 0.2))
    assert error_key(info.value) == "robot.wheel.size"
    assert problem_of(info.value) == "width must not exceed radius * 2"


def test_the_reader_reads_a_section_by_its_declarations(tmp_path) -> None:
    reader = DocumentReader(tmp_path / "w.yaml")
    wheel = reader.params({"radius": 1, "size": [0.3, 0.1]}, "robot.wheel", _Wheel)
    assert wheel == _Wheel(radius_m=1.0, size_m=(0.3, 0.1)) and isinstance(wheel.radius_m, float)
    cases = [
        ({"radios": 1}, "key 'robot.wheel.radios': unknown key; did you mean 'radius'?"),
        ({"radius": "big"}, "key 'robot.wheel.radius': expected a number, got 'big'"),
        ({"size": [1]}, "key 'robot.wheel.size': expected [diameter, width in metres], got [1]"),
        ({"spokes": 20}, "key 'robot.wheel.spokes': expected a whole number from 3 to 12, got 20"),
        ({"size": [0.1, 0.2]}, "key 'robot.wheel.size': width must not exceed radius * 2"),
    ]
    for doc, said in cases:
        with pytest.raises(ScenarioError) as info:
            reader.params(doc, "robot.wheel", _Wheel)
        assert str(info.value).startswith(f"{tmp_path / 'w.yaml'}: {said}"), str(info.value)


@dataclass(frozen=True)
class _PluginParams:
    KEYS: ClassVar[dict[str, str]] = {"top_speed": "top_speed_mps"}
    top_speed_mps: float = 1.0


@dataclass(frozen=True)
class _BareParams:
    gain: float = 1.0


def test_a_plugins_params_without_declarations_read_by_keys_or_field_names() -> None:
    assert yaml_keys(_PluginParams) == {"top_speed": "top_speed_mps"}
    assert yaml_keys(_BareParams) == {"gain": "gain"}
    reader = DocumentReader(None)
    assert reader.params({"top_speed": 2}, "controller", _PluginParams).top_speed_mps == 2.0
