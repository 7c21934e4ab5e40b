"""The suite's own shape: shared values come from ``tests.helpers`` (a conftest module is
pytest's, never imported by a test), and a fixture name means one fixture."""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

from tests.helpers import REPO_ROOT

TESTS = REPO_ROOT / "tests"


def _modules() -> dict[Path, ast.Module]:
    return {path: ast.parse(path.read_text(), str(path)) for path in sorted(TESTS.rglob("*.py"))}


def _imports_conftest(node: ast.AST) -> bool:
    if isinstance(node, ast.ImportFrom):
        return node.module is not None and node.module.split(".")[-1] == "conftest"
    if isinstance(node, ast.Import):
        return any(alias.name.split(".")[-1] == "conftest" for alias in node.names)
    return False


def _is_fixture(decorator: ast.expr) -> bool:
    target = decorator.func if isinstance(decorator, ast.Call) else decorator
    return ast.unparse(target) in ("pytest.fixture", "fixture")


def test_no_test_imports_from_a_conftest_module() -> None:
    offenders = [
        f"{path.relative_to(REPO_ROOT)}:{node.lineno}"
        for path, module in _modules().items()
        for node in ast.walk(module)
        if _imports_conftest(node)
    ]
    assert not offenders, f"import shared values from tests.helpers, not a conftest: {offenders}"


def test_each_fixture_name_is_defined_once() -> None:
    defined: dict[str, list[str]] = defaultdict(list)
    for path, module in _modules().items():
        for node in ast.walk(module):
            if isinstance(node, ast.FunctionDef) and any(map(_is_fixture, node.decorator_list)):
                defined[node.name].append(str(path.relative_to(REPO_ROOT)))
    twice = {name: paths for name, paths in defined.items() if len(paths) > 1}
    assert not twice, f"one fixture per name (share it from tests/conftest.py or rename it): {twice}"
