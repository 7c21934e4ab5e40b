"""Reading a YAML document: the file parsed (:func:`load_document`) and the command
line's ``--set KEY=VALUE`` overrides applied to it (:func:`apply_overrides`), each error
one line naming the file and, where there is one, the key."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from robot_nav.errors import ScenarioError


def apply_overrides(doc: Any, overrides: Sequence[str], label: str) -> Any:
    """The parsed document with each ``KEY=VALUE`` of ``overrides`` set (a dotted KEY
    reaches into mappings, creating those missing; VALUE is read as YAML), as editing the
    file ``label`` would. Raises ScenarioError for an override that is not KEY=VALUE or
    that reaches through a key whose value is no mapping."""
    if not overrides:
        return doc
    document = dict(doc) if isinstance(doc, dict) else {}
    for override in overrides:
        dotted, equals, text = override.partition("=")
        keys = dotted.strip().split(".")
        if not equals or not all(keys):
            raise ScenarioError(
                f"--set {override!r}: expected KEY=VALUE with a dotted KEY, "
                "e.g. controller.desired_linear_vel=0.8"
            )
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise ScenarioError(f"--set {override!r}: the value is not valid YAML ({exc})") from None
        holder = document
        for depth, key in enumerate(keys[:-1]):
            inner = holder.get(key)
            if inner is None:
                inner = {}
            elif not isinstance(inner, dict):
                reached = ".".join(keys[: depth + 1])
                raise ScenarioError(
                    f"{label}: --set {override!r}: key '{reached}' holds {inner!r}, not a mapping"
                )
            holder[key] = inner = dict(inner)
            holder = inner
        holder[keys[-1]] = value
    return document


def load_document(path: str | Path) -> tuple[Path, Any]:
    """Read a YAML file: its absolute path and parsed content. Raises ScenarioError."""
    path = Path(path).resolve()
    try:
        return path, yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ScenarioError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise ScenarioError(f"{path}: is a folder, not a YAML file") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}, column {mark.column + 1}:" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ScenarioError(f"{path}:{where} not valid YAML: {problem}") from None
