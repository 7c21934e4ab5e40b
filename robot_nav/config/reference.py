"""The reference of a document's keys, from the declarations: one row a key (its dotted
name, unit, default, bound and meaning), as Markdown tables.
(``scripts/config_reference.py`` lays out the scenario and sweep reference with it.)"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable
from dataclasses import dataclass
from enum import Enum
from typing import Any

from robot_nav.config.params import Param, declarations, yaml_keys
from robot_nav.config.reader import join_key


@dataclass(frozen=True)
class Row:
    """One key of a reference table."""

    key: str
    unit: str = ""
    default: str = ""
    bound: str = ""
    doc: str = ""


def value_text(value: Any) -> str:
    """A default as a YAML reader would write it: ``null``, ``true``, ``[0.3, 0.6]``."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Enum):
        return str(value.value)
    if isinstance(value, float):
        return "inf" if math.isinf(value) else f"{value:.6g}"
    if isinstance(value, tuple | list):
        return "[" + ", ".join(value_text(item) for item in value) + "]"
    if dataclasses.is_dataclass(value):
        return "(see below)"
    return str(value)


def _default(item: dataclasses.Field[Any]) -> str:
    if item.default is not dataclasses.MISSING:
        return value_text(item.default)
    if item.default_factory is not dataclasses.MISSING:
        return value_text(item.default_factory())
    return "required"


def rows(cls: type, section: str = "", only: str | None = None) -> list[Row]:
    """A row for every declared field of ``cls`` read under ``section`` (its ``SECTION``
    by default); with ``only``, those whose key lies directly in that section."""
    where = getattr(cls, "SECTION", "") if section == "" else section
    fields = {item.name: item for item in dataclasses.fields(cls)}
    declared = declarations(cls) or tuple((name, Param(yaml=key)) for key, name in yaml_keys(cls).items())
    found = []
    for name, spec in declared:  # a type that declares nothing: its keys, defaults only
        key = join_key(where, spec.yaml or name)
        if only is not None and key.rpartition(".")[0] != only:
            continue
        bound = spec.bounds()
        if spec.choices:
            bound = "one of " + ", ".join(str(getattr(c, "value", c)) for c in spec.choices)
        found.append(Row(key, spec.unit or "", _default(fields[name]), bound, spec.doc))
    return found


def table(entries: Iterable[Row]) -> str:
    """The rows as a Markdown table."""
    lines = ["| key | unit | default | bound | meaning |", "|---|---|---|---|---|"]
    for row in entries:
        cells = (f"`{row.key}`", row.unit, f"`{row.default}`" if row.default else "", row.bound, row.doc)
        lines.append("| " + " | ".join(cell.replace("|", "\\|") for cell in cells) + " |")
    return "\n".join(lines)
