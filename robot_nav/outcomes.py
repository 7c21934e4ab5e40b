"""How a run ends: one name for each outcome, the same strings in every result file."""

from __future__ import annotations

import enum


class Outcome(enum.StrEnum):
    """The outcome of a run (a ``str``: it compares equal to, and is written as, its value).

    ``REACHED``: the base came within the goal tolerance without a collision;
    ``COLLISION``: a robot geom touched a non-floor geom; ``TIMEOUT``: the time limit
    passed; ``NO_PATH``: no path to the goal was left; ``ERROR``: MuJoCo warned or the
    state went non-finite.
    """

    REACHED = "reached"
    COLLISION = "collision"
    TIMEOUT = "timeout"
    NO_PATH = "no_path"
    ERROR = "error"


EXPECTABLE: tuple[Outcome, ...] = (Outcome.REACHED, Outcome.COLLISION, Outcome.TIMEOUT, Outcome.NO_PATH)
"""The outcomes a scenario may expect (an error is never expected)."""
