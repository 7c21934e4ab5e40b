"""The package stays in modules a reader can hold in mind: no module of robot_nav over
:data:`MAX_MODULE_LINES` lines, no class over :data:`MAX_CLASS_LINES` (issue 24)."""

from __future__ import annotations

import ast
from pathlib import Path

from tests.helpers import REPO_ROOT

PACKAGE = REPO_ROOT / "robot_nav"
MAX_MODULE_LINES = 450
MAX_CLASS_LINES = 250


def _modules() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


def _class_lengths(source: str) -> list[tuple[str, int]]:
    """(name, lines from its first decorator or ``class`` line to its last) of every
    class in ``source``, nested ones included."""
    lengths = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ClassDef):
            first = min([node.lineno, *(item.lineno for item in node.decorator_list)])
            assert node.end_lineno is not None
            lengths.append((node.name, node.end_lineno - first + 1))
    return lengths


def test_the_scan_sees_the_package_and_measures_classes() -> None:
    assert len(_modules()) > 100
    source = "@dataclass\nclass A:\n    x: int\n\n    class B:\n        y: int\n"
    assert sorted(_class_lengths(source)) == [("A", 6), ("B", 2)]


def test_no_module_is_over_the_limit() -> None:
    long = {
        str(path.relative_to(REPO_ROOT)): count
        for path in _modules()
        if (count := len(path.read_text().splitlines())) > MAX_MODULE_LINES
    }
    assert long == {}, f"split these modules along their concerns (lines): {long}"


def test_no_class_is_over_the_limit() -> None:
    long = {
        f"{path.relative_to(REPO_ROOT)}::{name}": count
        for path in _modules()
        for name, count in _class_lengths(path.read_text())
        if count > MAX_CLASS_LINES
    }
    assert long == {}, f"move a concern out of these classes (lines): {long}"
