"""Markdown tables that also read well as plain text, and the formatting of the numbers
in them (``–`` for a missing value)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

NONE = "–"
"""How a table shows a missing or non-finite value."""


def _cell(text: object) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]], right: Sequence[bool]) -> str:
    """A Markdown table of ``header`` and ``rows`` (strings; ``|`` escaped, newlines
    flattened), columns right-aligned where ``right`` says so and padded to one width, so
    the table also reads well as plain text."""
    cells = [[_cell(h) for h in header], *[[_cell(c) for c in row] for row in rows]]
    widths = [max(3, *(len(r[i]) for r in cells)) for i in range(len(header))]

    def line(row: Sequence[str]) -> str:
        padded = [c.rjust(w) if r else c.ljust(w) for c, w, r in zip(row, widths, right, strict=True)]
        return "| " + " | ".join(padded) + " |"

    rule = (
        "|"
        + "|".join(
            ("-" * (w + 1) + ":") if r else ("-" * (w + 2)) for w, r in zip(widths, right, strict=True)
        )
        + "|"
    )
    return "\n".join([line(cells[0]), rule, *(line(r) for r in cells[1:])])


def number(value: Any, digits: int) -> str:
    """``value`` with ``digits`` decimals (:data:`NONE` for None or a non-finite value)."""
    if value is None:
        return NONE
    value = float(value)
    if not math.isfinite(value):
        return NONE
    return f"{value:.{digits}f}"


def percent(rate: Any) -> str:
    """A rate in [0, 1] as a percentage with one decimal (:data:`NONE` for None)."""
    return NONE if rate is None else f"{100.0 * float(rate):.1f}"


def interval(ci: Any) -> str:
    """An interval of rates ``(lower, upper)`` as ``[94.3, 98.9]`` percent (:data:`NONE`
    for None)."""
    if ci is None:
        return NONE
    lower, upper = ci
    return f"[{100.0 * float(lower):.1f}, {100.0 * float(upper):.1f}]"
