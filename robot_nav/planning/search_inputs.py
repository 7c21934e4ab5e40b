"""The search kernels' named inputs (:func:`robot_nav.planning.kernels.search_kernel`):
NamedTuples of arrays and numbers. A planner passes their plain tuples
(``tuple(buffers)``, ...), which numba types in C (a NamedTuple it types in Python,
element by element); the kernel turns them back into these NamedTuples inside."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class SearchBuffers(NamedTuple):
    """A workspace's buffers (see :class:`~robot_nav.planning.planners.SearchWorkspace`):
    the padded ``passable`` mask, two sides of per-cell ``best_g``, ``mark`` and
    ``parent_step``, the two heaps of ``capacity`` entries each in ``heap``, and the
    query's ``generation`` (per-cell state is valid where ``mark >= generation``)."""

    passable: np.ndarray
    best_g: np.ndarray
    mark: np.ndarray
    parent_step: np.ndarray
    heap: np.ndarray
    capacity: int
    generation: int


class SearchCosts(NamedTuple):
    """What a search prices and counts: the flat uint8 ``cost`` per cell (empty for a
    search without costs), ``cost_penalty`` (256 values: the penalty of each cost) and
    ``counts`` (flat int32 expansions per cell, zeroed by the caller; empty for none)."""

    cost: np.ndarray
    cost_penalty: np.ndarray
    counts: np.ndarray


class SearchQuery(NamedTuple):
    """One query on a ``rows`` x ``cols`` grid: flat ``start`` and ``goal`` cells,
    ``neighbours`` (4 or 8), the heuristic's ``weight``, the start-goal ``line`` (a, b, c,
    norm) with its ``line_weight`` and ``goal_weight`` (the combined heuristic's), and the
    priority strategy's ``increment_limit`` (inf: plain A*)."""

    rows: int
    cols: int
    start: int
    goal: int
    neighbours: int
    weight: float
    line: np.ndarray
    line_weight: float
    goal_weight: float
    increment_limit: float
