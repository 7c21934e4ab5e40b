"""The configuration boundary: domain code raises field errors in Python's names (other
parameters it names as mentions), and only the boundary writes the file and the keys."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import pytest

from robot_nav.config import DocumentReader, located, param, reported
from robot_nav.errors import (
    MapFormatError,
    ParameterError,
    ScenarioError,
    SceneError,
    field_error,
    fields_error,
    mention,
    section_error,
)


@dataclass(frozen=True)
class _Grid:
    SECTION: ClassVar[str] = "grid"

    margin_m: float = param(0.1, yaml="margin", unit="m", min=0)
    border_m: float = param(0.5, yaml="border", unit="m", min=0)


@dataclass(frozen=True)
class _Task:
    SECTION: ClassVar[str] = ""

    start: tuple[float, float] = param((0.0, 0.0))


def _near_a_wall() -> ParameterError:
    return field_error(
        _Task,
        "start",
        f"too near a wall; lower {mention(_Grid, 'margin_m')}",
        mentions=((_Grid, "margin_m"),),
    )


def test_a_field_error_speaks_python_and_the_boundary_the_document() -> None:
    error = _near_a_wall()
    assert str(error) == "_Task.start: too near a wall; lower _Grid.margin_m"
    assert str(located("x.yaml", error)) == "x.yaml: key 'start': too near a wall; lower grid.margin"


def test_reported_turns_a_field_error_into_the_line_of_its_kind() -> None:
    line = r"^x\.yaml: key 'start': too near a wall; lower grid\.margin$"
    with pytest.raises(ScenarioError, match=line), reported("x.yaml"):
        raise _near_a_wall()
    with (
        pytest.raises(SceneError, match=r"^robot\.xml: key 'grid\.border': "),
        reported("robot.xml", SceneError),
    ):
        raise field_error(_Grid, "border_m", "too wide")


def test_reported_passes_an_error_that_names_no_parameter() -> None:
    plain = ParameterError("--workers must be at least 1, got 0")
    with pytest.raises(ParameterError) as raised, reported("x.yaml"):
        raise plain
    assert raised.value is plain


def test_a_section_error_names_the_section_and_a_fields_error_each_key() -> None:
    whole = section_error(_Grid, f"too coarse for {mention(_Task, 'start')}", ((_Task, "start"),))
    assert str(whole) == "_Grid: too coarse for _Task.start"
    assert str(located("x.yaml", whole)) == "x.yaml: key 'grid': too coarse for start"
    parts = (field_error(_Grid, "margin_m", "negative"), field_error(_Grid, "border_m", "negative"))
    both = fields_error(_Grid, f"2 values under {mention(_Grid)} are wrong", parts, ((_Grid, None),))
    assert str(both) == "2 values under _Grid are wrong: _Grid.margin_m: negative; _Grid.border_m: negative"
    assert str(located("x.yaml", both)) == (
        "x.yaml: 2 values under grid are wrong: key 'grid.margin': negative; key 'grid.border': negative"
    )


def test_a_reader_makes_errors_of_its_kind() -> None:
    reader = DocumentReader(Path("map.yaml"), kind=MapFormatError)
    assert isinstance(reader.fail("origin", "bad"), MapFormatError)
    assert str(reader.fail("origin", "bad")) == "map.yaml: key 'origin': bad"
    assert str(reader.problem("not a mapping")) == "map.yaml: not a mapping"
    assert str(reader.located(_near_a_wall())) == "map.yaml: key 'start': too near a wall; lower grid.margin"
