"""Thinking takes time: the latency of the planner and of the controller, in sim seconds.

A scenario's ``timing`` says how long a plan and a command take to arrive:

- ``instant`` (the default): no time at all, as a robot_nav run always had;
- ``model``: a deterministic latency, a fixed part plus (for the planner) a part per node
  the search expanded, so rows stay reproducible;
- ``measured``: the plan's or command's own wall time times ``scale``, for a user who
  wants their real planner's speed to count (not reproducible: results say so).

While a plan is pending the robot keeps following its previous path, or holds still
when it has none, as Nav2's planner and controller servers do, and the navigator asks
for no other plan but a recovery's, which takes the pending one's place
(:class:`PlanInbox`); a command computed at time t takes effect at the
first tick at or after t plus the controller's latency, the previous one holding until
then (:class:`CommandDelay`). A plug-in planner or controller gets the same treatment
with no change to it.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field, replace
from typing import ClassVar

import numpy as np

from robot_nav.config.params import check, param
from robot_nav.control.base import STOP, VelocityCommand
from robot_nav.navigation.records import PlanRecord

TIMING_MODES = ("instant", "model", "measured")
"""The ways a latency is worked out (module docstring)."""

TIME_EPSILON_S = 1e-9
"""Sim times this close count as equal (a latency that is a whole number of ticks)."""


@dataclass(frozen=True)
class PlannerTimingParams:
    """How long a plan takes to arrive (module docstring): in ``model`` mode ``fixed_s``
    plus ``per_node_s`` per node expanded, in ``measured`` mode the plan's wall time
    times ``scale``."""

    SECTION: ClassVar[str] = "timing.planner"

    mode: str = param("instant", choices=TIMING_MODES, doc="instant, model or measured")
    fixed_s: float = param(0.0, yaml="fixed", unit="s", min=0, doc="model: the latency of every plan")
    per_node_s: float = param(
        0.0, yaml="per_node", unit="s", min=0, doc="model: the latency per node the search expanded"
    )
    scale: float = param(1.0, gt=0, doc="measured: the plan's wall time is multiplied by this")

    def __post_init__(self) -> None:
        check(self)

    def latency_s(self, nodes_expanded: int, wall_time_s: float) -> float:
        """The latency of a plan that expanded ``nodes_expanded`` nodes in ``wall_time_s``."""
        if self.mode == "model":
            return self.fixed_s + self.per_node_s * max(0, nodes_expanded)
        if self.mode == "measured":
            return self.scale * max(0.0, wall_time_s)
        return 0.0


@dataclass(frozen=True)
class ControllerTimingParams:
    """How long a command takes to arrive (module docstring): in ``model`` mode
    ``fixed_s``, in ``measured`` mode the command's wall time times ``scale``."""

    SECTION: ClassVar[str] = "timing.controller"

    mode: str = param("instant", choices=TIMING_MODES, doc="instant, model or measured")
    fixed_s: float = param(0.0, yaml="fixed", unit="s", min=0, doc="model: the latency of every command")
    scale: float = param(1.0, gt=0, doc="measured: the command's wall time is multiplied by this")

    def __post_init__(self) -> None:
        check(self)

    def latency_s(self, wall_time_s: float) -> float:
        """The latency of a command worked out in ``wall_time_s``."""
        if self.mode == "model":
            return self.fixed_s
        if self.mode == "measured":
            return self.scale * max(0.0, wall_time_s)
        return 0.0


@dataclass(frozen=True)
class TimingSettings:
    """The planner's and the controller's latency (``timing.planner``,
    ``timing.controller``)."""

    planner: PlannerTimingParams = field(default_factory=PlannerTimingParams)
    controller: ControllerTimingParams = field(default_factory=ControllerTimingParams)

    @property
    def instant(self) -> bool:
        """Whether both think in no time (today's behaviour, the default)."""
        return self.planner.mode == "instant" and self.controller.mode == "instant"

    @property
    def reproducible(self) -> bool:
        """Whether a run's rows do not depend on the machine (no ``measured`` mode)."""
        return "measured" not in (self.planner.mode, self.controller.mode)

    def to_dict(self) -> dict[str, object]:
        """What a result says of the timing: each mode, and whether it is reproducible."""
        return {
            "planner": self.planner.mode,
            "controller": self.controller.mode,
            "reproducible": self.reproducible,
        }


class CommandDelay:
    """Commands in the order they were worked out, each taking effect ``latency`` after
    its time: :meth:`apply` returns the command in effect (STOP before the first
    arrives)."""

    def __init__(self, params: ControllerTimingParams) -> None:
        self.params = params
        self._queue: deque[tuple[float, VelocityCommand]] = deque()
        self._current = STOP
        self._latencies_s = 0.0
        self._commands = 0

    @property
    def mean_latency_s(self) -> float:
        """The mean latency of the commands applied so far (0 before any)."""
        return self._latencies_s / self._commands if self._commands else 0.0

    def apply(self, time_s: float, command: VelocityCommand, wall_time_s: float) -> VelocityCommand:
        """The command in effect at ``time_s`` once ``command``, worked out at ``time_s``
        in ``wall_time_s``, is queued (itself, when its latency is 0)."""
        latency_s = self.params.latency_s(wall_time_s)
        self._latencies_s += latency_s
        self._commands += 1
        self._queue.append((time_s + latency_s, command))
        while self._queue and self._queue[0][0] <= time_s + TIME_EPSILON_S:
            _, self._current = self._queue.popleft()
        return self._current


@dataclass(frozen=True)
class PendingPlan:
    """A plan worked out at ``record.time_s`` that arrives at ``due_s``: why it was asked
    for, its record (with its ``latency_s``) and its path (None: it found none)."""

    due_s: float
    reason: str
    record: PlanRecord
    path_m: np.ndarray | None


class PlanInbox:
    """The plan on its way to a navigator: at most one, a newer one taking its place (as
    Nav2's planner server preempts a goal)."""

    def __init__(self, params: PlannerTimingParams) -> None:
        self.params = params
        self.pending: PendingPlan | None = None

    def hold(self, time_s: float, reason: str, record: PlanRecord, path_m: np.ndarray | None) -> bool:
        """Hold a plan worked out at ``time_s`` until its latency has passed; False (and
        nothing held) when it takes no time, so it is taken at once."""
        latency_s = self.params.latency_s(record.nodes, record.planning_wall_time_s)
        if latency_s <= 0.0:
            self.pending = None
            return False
        timed = replace(record, latency_s=latency_s)
        self.pending = PendingPlan(time_s + latency_s, reason, timed, path_m)
        return True

    def arrived(self, time_s: float) -> PendingPlan | None:
        """The held plan, no longer held, once it is due at ``time_s``; None before."""
        pending = self.pending
        if pending is None or time_s + TIME_EPSILON_S < pending.due_s:
            return None
        self.pending = None
        return pending
