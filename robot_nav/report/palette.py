"""The colours shared by figures and videos, without matplotlib (a recorder imports
them): one colour for the obstacles the map lacks (unmapped boxes) everywhere, one for
the people."""

from __future__ import annotations

UNMAPPED_COLOUR = (0.93, 0.55, 0.15)
"""The colour of cells occupied by obstacles the map lacks (unmapped boxes), in every
figure, in ``robot-nav show`` and in videos (:data:`UNMAPPED_HEX`, :func:`unmapped_rgba`)."""

UNMAPPED_HEX = "#ed8c26"
""":data:`UNMAPPED_COLOUR` as a hex string."""


def unmapped_rgba(alpha: float) -> tuple[float, float, float, float]:
    """:data:`UNMAPPED_COLOUR` with opacity ``alpha`` (a video's halo of an unmapped box)."""
    return (*UNMAPPED_COLOUR, float(alpha))


PEOPLE_COLOUR = "#e377c2"
"""The colour of the people's paths and of the robot's contacts with them (pink), in
figures and videos; no outcome has it."""


def people_rgba(alpha: float) -> tuple[float, float, float, float]:
    """:data:`PEOPLE_COLOUR` as RGBA (0-1) with opacity ``alpha`` (a video's trail)."""
    red, green, blue = (int(PEOPLE_COLOUR[i : i + 2], 16) / 255.0 for i in (1, 3, 5))
    return (red, green, blue, float(alpha))
