"""Parameters declared once: a settings dataclass's field says, in its metadata, its YAML
key (Nav2's name where Nav2 has one), its unit, its bounds and what it means; its
default is the field's. :func:`check` validates an instance from those declarations, so
the Python API and the YAML reader refuse the same values with the same words.

A settings class declares where it is read with ``SECTION`` (a dotted path in a scenario
or sweep document, ``""`` for the top level), and its fields with :func:`param`::

    @dataclass(frozen=True)
    class GridSettings:
        SECTION: ClassVar[str] = "grid"
        resolution_m: float = param(0.05, yaml="resolution", unit="m", gt=0, doc="...")

        def __post_init__(self) -> None:
            check(self)

A field without a declaration is no key (a nested settings object, a value only the
Python API sets). A params type that declares nothing (a plugin's) is read by its
``KEYS`` mapping where it has one, else by its field names.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import numbers
import os
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import Any

from robot_nav.errors import field_error

METADATA_KEY = "robot_nav.param"
"""The key of a field's :class:`Param` in its dataclass metadata."""


@dataclass(frozen=True)
class Param:
    """What a field declares: its YAML key (None: the field's name), its unit, its
    bounds (``min``/``max`` inclusive, ``gt``/``lt`` exclusive; for a list, of each item),
    whether a number must be finite, the strings a string may be, what the items of a
    list mean (``"x, y in metres"``) and a line of documentation."""

    yaml: str | None = None
    unit: str | None = None
    min: float | None = None
    max: float | None = None
    gt: float | None = None
    lt: float | None = None
    finite: bool = True
    choices: tuple[str, ...] | None = None
    meaning: str | None = None
    doc: str = ""

    def bounds(self) -> str:
        """The bounds in words: ``> 0``, ``>= 0 and <= 1`` ('' without bounds)."""
        if self.min is not None and self.max is not None and self.gt is None and self.lt is None:
            return f"from {self.min:g} to {self.max:g}"
        parts = [
            f"{symbol} {limit:g}"
            for symbol, limit in ((">", self.gt), (">=", self.min), ("<", self.lt), ("<=", self.max))
            if limit is not None
        ]
        return " and ".join(parts)


def param(
    default: Any = dataclasses.MISSING,
    *,
    default_factory: Callable[[], Any] | Any = dataclasses.MISSING,
    repr: bool = True,
    yaml: str | None = None,
    unit: str | None = None,
    min: float | None = None,
    max: float | None = None,
    gt: float | None = None,
    lt: float | None = None,
    finite: bool = True,
    choices: tuple[str, ...] | None = None,
    meaning: str | None = None,
    doc: str = "",
) -> Any:
    """A dataclass field declared as a parameter (see the module docstring)."""
    declared = Param(yaml, unit, min, max, gt, lt, finite, choices, meaning, doc)
    return dataclasses.field(
        default=default, default_factory=default_factory, repr=repr, metadata={METADATA_KEY: declared}
    )


@functools.cache
def hints(cls: type) -> dict[str, Any]:
    """The resolved type hints of a dataclass's fields."""
    return typing.get_type_hints(cls)


@functools.cache
def declarations(cls: type) -> tuple[tuple[str, Param], ...]:
    """The declared fields of ``cls``: (field name, declaration), in field order."""
    return tuple(
        (item.name, item.metadata[METADATA_KEY])
        for item in dataclasses.fields(cls)
        if METADATA_KEY in item.metadata
    )


def declaration(cls: type, field: str) -> Param | None:
    """The declaration of ``cls``'s ``field`` (None where it declares none)."""
    return dict(declarations(cls)).get(field)


def yaml_keys(cls: type) -> dict[str, str]:
    """YAML key -> field of a params type: its declarations; for a type that declares
    none, its ``KEYS`` mapping where it has one, else every field under its own name."""
    declared = declarations(cls)
    if declared:
        return {(spec.yaml or name): name for name, spec in declared}
    keys = getattr(cls, "KEYS", None)
    if keys is not None:
        return dict(keys)
    return {item.name: item.name for item in dataclasses.fields(cls)}


def keys_within(section: str, *classes: type) -> set[str]:
    """The keys directly under ``section`` that fields of ``classes`` declare with a
    dotted YAML key (``limits.time`` -> ``time`` within ``limits``)."""
    prefix = f"{section}."
    return {
        key[len(prefix) :]
        for cls in classes
        for key in yaml_keys(cls)
        if key.startswith(prefix) and "." not in key[len(prefix) :]
    }


def yaml_key(cls: type, field: str) -> str:
    """The YAML key of ``cls``'s ``field`` (the field's name where nothing maps it)."""
    return next((key for key, name in yaml_keys(cls).items() if name == field), field)


def check(obj: object) -> None:
    """Validate every declared field of the dataclass ``obj`` against its type and its
    declaration. Raises ParameterError naming the class and field (:func:`field_error`)."""
    cls = type(obj)
    types_of = hints(cls)
    for name, spec in declarations(cls):
        problem = value_problem(getattr(obj, name), types_of[name], spec)
        if problem is not None:
            raise field_error(cls, name, problem)


def value_problem(value: Any, hint: Any, spec: Param) -> str | None:
    """What is wrong with ``value`` as a field of type ``hint`` declared ``spec`` (None:
    nothing)."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (typing.Union, types.UnionType) and type(None) in args:
        if value is None:
            return None
        others = [arg for arg in args if arg is not type(None)]
        problem = value_problem(value, others[0], spec) if len(others) == 1 else None
        return problem.replace(", got ", " (or null), got ", 1) if problem else None
    if origin is tuple:
        return _tuple_problem(value, args, spec)
    if hint is bool:
        return None if isinstance(value, bool) else f"expected true or false, got {value!r}"
    if hint is int:
        return _whole_problem(value, spec)
    if hint is float:
        return _number_problem(value, spec)
    if hint is str:
        return _string_problem(value, spec)
    if isinstance(hint, type) and issubclass(hint, Enum):
        allowed = spec.choices or tuple(hint)
        try:
            if hint(value) in allowed:
                return None
        except ValueError:
            pass
        return f"expected one of {', '.join(str(getattr(m, 'value', m)) for m in allowed)}, got {value!r}"
    if hint is Path:
        return None if isinstance(value, str | os.PathLike) else f"expected a path, got {value!r}"
    if isinstance(hint, type) and not isinstance(value, hint):
        return f"expected {hint.__name__}, got {value!r}"
    return None


def _tuple_problem(value: Any, args: tuple[Any, ...], spec: Param) -> str | None:
    length = None if (len(args) == 2 and args[1] is Ellipsis) else len(args)
    if not isinstance(value, tuple) or (length is not None and len(value) != length):
        shape = f"[{spec.meaning}]" if spec.meaning else f"a tuple of {length or 'any number of'} values"
        return f"expected {shape}, got {value!r}"
    for item in value:
        problem = value_problem(item, args[0], spec)
        if problem is not None and spec.meaning is not None:
            bounds = spec.bounds()
            each = f", each {bounds}{' ' + spec.unit if spec.unit else ''}" if bounds else ""
            return f"expected [{spec.meaning}]{each}, got {list(value)!r}"
        if problem is not None:
            return problem
    return None


def _whole_problem(value: Any, spec: Param) -> str | None:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or not _within(value, spec):
        bounds = spec.bounds()
        return f"expected a whole number{' ' + bounds if bounds else ''}, got {value!r}"
    return None


def _number_problem(value: Any, spec: Param) -> str | None:
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or math.isnan(value):
        return f"expected a number, got {value!r}"
    if spec.finite and not math.isfinite(value):
        return f"expected a finite number, got {value!r}"
    if not _within(value, spec):
        unit = f" {spec.unit}" if spec.unit else ""
        return f"must be {spec.bounds()}{unit}, got {value!r}"
    return None


def _string_problem(value: Any, spec: Param) -> str | None:
    if spec.choices is not None:
        if value not in spec.choices:
            return f"expected one of {', '.join(spec.choices)}, got {value!r}"
        return None
    if not isinstance(value, str) or not value:
        return f"expected a non-empty string, got {value!r}"
    return None


def _within(value: Any, spec: Param) -> bool:
    return (
        (spec.gt is None or value > spec.gt)
        and (spec.min is None or value >= spec.min)
        and (spec.lt is None or value < spec.lt)
        and (spec.max is None or value <= spec.max)
    )


def section_of(cls: type) -> str | None:
    """Where a settings class is read in a scenario or sweep document (its ``SECTION``;
    None where it does not say)."""
    return getattr(cls, "SECTION", None)
