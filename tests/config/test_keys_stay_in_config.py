"""No YAML key in an error string outside the configuration layer (robot_nav/config/)
and the CLI: domain code raises errors naming its settings class and field
(``field_error``), and the boundary writes the file and key. The scan reads the
source (no import): the keys are those the settings classes declare (their ``SECTION``
and their ``param(...)`` fields), and an error string is a string inside a ``raise``
or inside a call of an ``...Error`` type or ``field_error``; the key a document reader
passes on as data (``reader.fail(KEY, ...)``, ``key=KEY``) is no error string."""

from __future__ import annotations

import ast
import re
from collections.abc import Iterable, Iterator
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "robot_nav"
BOUNDARY = ("config", "cli")
"""The folders of robot_nav that write the file-and-key lines."""

_ERROR_MAKERS = ("field_error", "section_error", "fields_error")


def declared_keys(trees: Iterable[ast.Module]) -> set[str]:
    """The dotted document keys the settings classes of ``trees`` declare: each class's
    ``SECTION`` joined with the YAML key (or name) of each ``param(...)`` field."""
    keys: set[str] = set()
    for tree in trees:
        for cls in (node for node in ast.walk(tree) if isinstance(node, ast.ClassDef)):
            section, names = None, []
            for statement in cls.body:
                if not isinstance(statement, ast.AnnAssign) or not isinstance(statement.target, ast.Name):
                    continue
                value = statement.value
                if statement.target.id == "SECTION" and isinstance(value, ast.Constant):
                    section = value.value
                elif isinstance(value, ast.Call) and getattr(value.func, "id", None) == "param":
                    yaml = [
                        k.value.value
                        for k in value.keywords
                        if k.arg == "yaml" and isinstance(k.value, ast.Constant)
                    ]
                    names.append(yaml[0] if yaml else statement.target.id)
            if isinstance(section, str):
                keys |= {".".join(part for part in (section, name) if part) for name in names}
                keys |= {section} if section else set()
    return keys


def _name(call: ast.Call) -> str:
    func = call.func
    return func.id if isinstance(func, ast.Name) else func.attr if isinstance(func, ast.Attribute) else ""


def _error_nodes(tree: ast.Module) -> Iterator[ast.expr]:
    for node in ast.walk(tree):
        if isinstance(node, ast.Raise) and node.exc is not None:
            yield node.exc
        elif isinstance(node, ast.Call) and (_name(node).endswith("Error") or _name(node) in _ERROR_MAKERS):
            yield node


def _passed_keys(node: ast.AST) -> set[int]:
    """The ids of the nodes under ``node`` that pass a key on as data: the first argument
    of a ``fail`` call and a ``key=`` argument."""
    passed: set[int] = set()
    for call in (n for n in ast.walk(node) if isinstance(n, ast.Call)):
        values = [k.value for k in call.keywords if k.arg == "key"]
        if _name(call) == "fail" and call.args:
            values.append(call.args[0])
        passed |= {id(n) for value in values for n in ast.walk(value)}
    return passed


def key_findings(source: str, keys: set[str]) -> list[tuple[int, str]]:
    """(line, what) for each error string of ``source`` that names a document key: one
    holding ``key '`` or a dotted declared key, or a class's ``SECTION`` written into
    it; and each use of ``key_of`` (a key made to be written into a message)."""
    tree = ast.parse(source)
    dotted = sorted((k for k in keys if "." in k), key=len, reverse=True)
    pattern = re.compile(r"key '" + "".join(rf"|(?<![\w.]){re.escape(k)}(?![\w])" for k in dotted))
    found: set[tuple[int, str]] = set()
    for node in _error_nodes(tree):
        passed = _passed_keys(node)
        for text in (n for n in ast.walk(node) if isinstance(n, ast.Constant) and id(n) not in passed):
            if isinstance(text.value, str) and (match := pattern.search(text.value)):
                found.add((text.lineno, f"error string names {match.group()!r}"))
        for value in (n for n in ast.walk(node) if isinstance(n, ast.FormattedValue)):
            if any(isinstance(n, ast.Attribute) and n.attr == "SECTION" for n in ast.walk(value)):
                found.add((value.lineno, "a SECTION written into an error string"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and _name(node) == "key_of":
            found.add((node.lineno, "key_of(...) outside the configuration layer"))
    return sorted(found)


def _modules() -> dict[Path, ast.Module]:
    return {path: ast.parse(path.read_text()) for path in sorted(PACKAGE.rglob("*.py"))}


def test_no_error_string_outside_the_configuration_layer_names_a_key() -> None:
    modules = _modules()
    keys = declared_keys(modules.values())
    assert {"grid.margin", "sensors.lidar.site", "tasks.min_distance", "robot"} <= keys
    findings = [
        f"{path.relative_to(PACKAGE.parent)}:{line}: {what}"
        for path, tree in modules.items()
        if path.relative_to(PACKAGE).parts[0] not in BOUNDARY
        for line, what in key_findings(path.read_text(), keys)
    ]
    assert not findings, "raise field_error(...) and let the boundary name the key:\n" + "\n".join(findings)


KEYS = {"grid", "grid.margin", "sensors.lidar.site", "sensors.lidar"}


def test_the_scan_finds_a_key_written_into_an_error() -> None:
    bad = """
def f(path, margin):
    if margin < 0:
        raise ScenarioError(f"{path}: key 'grid.margin': must be at least 0")
    raise ParameterError(f"the footprint plus grid.margin {margin} m")
"""
    assert [line for line, _ in key_findings(bad, KEYS)] == [4, 5]


def test_the_scan_finds_key_of_and_a_section_in_a_message() -> None:
    bad = """
def f(path):
    hint = f"set {key_of(LidarParams, 'site')}"
    raise SceneError(f"{path}: no site under {LidarParams.SECTION}; {hint}")
"""
    assert [line for line, _ in key_findings(bad, KEYS)] == [3, 4]


def test_the_scan_lets_a_key_pass_as_data_and_field_names_in_words() -> None:
    good = """
def f(reader, margin):
    if margin < 0:
        raise reader.fail("grid.margin", "must be at least 0")
    raise field_error(GridSettings, "margin_m", f"plus {mention(GridSettings, 'margin_m')} {margin} m")
"""
    assert key_findings(good, KEYS) == []


def test_declared_keys_are_read_from_sections_and_params() -> None:
    source = """
class GridSettings:
    SECTION: ClassVar[str] = "grid"
    margin_m: float = param(0.1, yaml="margin", unit="m")
    border_m: float = param(0.0)
    cache: dict = field(default_factory=dict)
"""
    assert declared_keys([ast.parse(source)]) == {"grid", "grid.margin", "grid.border_m"}
