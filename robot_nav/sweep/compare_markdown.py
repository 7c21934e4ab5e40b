"""A paired comparison as Markdown (compare.md, and the table the CLI prints): the paired
table, the verdict, the outcome transitions and the tasks that changed outcome."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

from robot_nav.outcomes import Outcome
from robot_nav.report.tables import markdown_table
from robot_nav.sweep.compare_stats import ChangedTask, PairedComparison, PairedDifference, p_text
from robot_nav.sweep.paired import BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED, Transitions

COMPARE_JSON = "compare.json"
COMPARE_MD = "compare.md"
COMPARE_PNG = "compare.png"
OUTPUT_FILES = (COMPARE_MD, COMPARE_JSON, COMPARE_PNG)
"""The files ``robot-nav compare`` writes into its output folder."""


def _rate(rate: float, interval: tuple[float, float]) -> str:
    return f"{100.0 * rate:.1f} [{100.0 * interval[0]:.1f}, {100.0 * interval[1]:.1f}]"


def _signed(value: float, digits: int) -> str:
    rounded = round(value, digits) + 0.0  # no "-0.000" for a difference that rounds to zero
    return f"{rounded:+.{digits}f}"


def _number(value: float | None, digits: int) -> str:
    return "–" if value is None else f"{value:.{digits}f}"


def difference_text(difference: PairedDifference) -> str:
    """``+0.012 [-0.004, +0.030]``: the mean difference B - A and its bootstrap interval
    (``–`` without tasks both reached)."""
    interval, digits = difference.interval, difference.metric.digits
    if interval is None:
        return "–"
    return (
        f"{_signed(interval.mean, digits)} [{_signed(interval.lower, digits)}, "
        f"{_signed(interval.upper, digits)}]"
    )


def comparison_table(comparison: PairedComparison) -> str:
    """The paired table as Markdown (also readable as plain text): success of A and B with
    their 95 % Wilson intervals and the difference in points, McNemar's p-value with the
    discordant pairs, and each paired difference over the tasks both reached (A's mean,
    B's mean, B - A with its 95 % bootstrap interval)."""
    c = comparison
    rows: list[tuple[str, str, str, str]] = [
        (
            f"success % [95 % CI], {c.tasks} tasks",
            _rate(c.success_a, c.success_a_ci95),
            _rate(c.success_b, c.success_b_ci95),
            f"{100.0 * (c.success_b - c.success_a):+.1f} points",
        ),
        (
            "McNemar exact p (reached by A only / B only)",
            str(c.only_a_reached),
            str(c.only_b_reached),
            p_text(c.mcnemar_p),
        ),
    ]
    for difference in c.differences:
        metric = difference.metric
        unit = f" {metric.unit}" if metric.unit else ""
        rows.append(
            (
                f"{metric.label}{unit}, {len(difference.tasks)} tasks both reached",
                _number(difference.mean_a, metric.digits),
                _number(difference.mean_b, metric.digits),
                difference_text(difference),
            )
        )
    return markdown_table(("", "A", "B", "B - A [95 % CI]"), rows, (False, True, True, True))


def transitions_table(transitions: Transitions) -> str:
    """The outcome transitions as Markdown: one row per outcome of A, one column per
    outcome of B, over the outcomes either stack ended with."""
    seen = [
        name
        for i, name in enumerate(transitions.outcomes)
        if any(transitions.counts[i]) or any(row[i] for row in transitions.counts)
    ] or [str(Outcome.REACHED)]
    rows = [(f"A {name}", *(str(transitions.count(name, column)) for column in seen)) for name in seen]
    return markdown_table(("", *(f"B {name}" for name in seen)), rows, (False, *([True] * len(seen))))


def changed_tasks_table(changed: Sequence[ChangedTask]) -> str:
    """The tasks that changed outcome as Markdown: task, outcome in A, outcome in B,
    start (x, y, yaw) and goal (x, y)."""
    rows = [
        (
            str(task.task),
            task.outcome_a,
            task.outcome_b,
            ", ".join(f"{v:g}" for v in task.start),
            ", ".join(f"{v:g}" for v in task.goal),
        )
        for task in changed
    ]
    return markdown_table(
        ("task", "A", "B", "start x, y [m], yaw [rad]", "goal x, y [m]"),
        rows,
        (True, False, False, False, False),
    )


def _stack_line(label: str, stack: Mapping[str, Any]) -> str:
    parts = [f"`{stack['folder']}`", f"sweep {stack['sweep']}"]
    if stack.get("config"):
        parts.append(f"settings {stack['config']}")
    for key in ("overrides", "planner", "controller", "stack", "settings"):
        if stack.get(key):
            parts.append(f"{key} `{json.dumps(stack[key], sort_keys=True)}`")
    return f"- {label}: " + ", ".join(parts)


def comparison_markdown(comparison: PairedComparison) -> str:
    """The compare.md content: a heading, which folder is A and which B, the paired
    table (:func:`comparison_table`), the verdict, the outcome transitions and the tasks
    that changed outcome (to rerun them), and the picture."""
    c = comparison
    changed = changed_tasks_table(c.changed_tasks) if c.changed_tasks else "No task changed outcome."
    lines = [
        f"# {c.sweep}: B against A on the same {c.tasks} tasks",
        "",
        _stack_line("A", c.stack_a),
        _stack_line("B", c.stack_b),
        "",
        comparison_table(c),
        "",
        f"**Verdict:** {c.verdict}.",
        "",
        "Differences are B - A over the tasks both reached, with 95 % paired bootstrap intervals "
        f"({BOOTSTRAP_RESAMPLES} resamples, seed {BOOTSTRAP_SEED}); success intervals are Wilson's.",
        "",
        "## Outcome transitions (rows: A, columns: B)",
        "",
        transitions_table(c.transitions),
        "",
        f"## Tasks that changed outcome ({len(c.changed_tasks)})",
        "",
        changed,
        "",
        f"![paired arrival times and changed tasks]({COMPARE_PNG})",
    ]
    return "\n".join(lines) + "\n"
