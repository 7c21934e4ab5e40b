"""What a navigator records of an episode: its plans and recovery behaviours, and how it
ended one (the run's ``navigation`` section, :class:`~robot_nav.sim.result.NavigationSummary`)."""

from __future__ import annotations

from dataclasses import dataclass

from robot_nav.navigation.global_planner import GlobalPath
from robot_nav.outcomes import Outcome
from robot_nav.planning.postprocess import Path

PLAN_REASONS = ("initial", "periodic", "blocked", "recovery")
NO_PATH = "no path"
NO_PROGRESS = "no progress"
KEPT = "kept the current path"
"""The ``detail`` of a periodic plan that found a path but kept the one being followed:
the new path went back where the robot gave a path up as blocked (since its last
recovery)."""
YIELD = "yield"
"""The behaviour (listed with the recoveries) that backs off to let people by."""


@dataclass(frozen=True)
class PlanRecord:
    """One plan of an episode: when (sim time), why (:data:`PLAN_REASONS`), whether a path
    was found (else ``detail`` says why not), the nodes the search expanded (0 when it
    did not run: start or goal blocked), its wall time (``planning_wall_time_s``: search,
    post-processing and smoothing, kernel loading left out), the path's length (0 without)."""

    time_s: float
    reason: str
    found: bool
    nodes: int
    planning_wall_time_s: float
    length_m: float
    detail: str | None = None
    latency_s: float | None = None
    """How long after ``time_s`` the plan arrived (``timing.planner``; None: at once, the
    instant mode, which a record leaves out)."""

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict (``latency_s`` only where the plan took time)."""
        values = dict(self.__dict__)
        if values["latency_s"] is None:
            del values["latency_s"]
        return values


@dataclass(frozen=True)
class RecoveryRecord:
    """A recovery behaviour started at ``time_s`` at (x_m, y_m) because of ``trigger``
    (no path or no progress)."""

    time_s: float
    behaviour: str
    trigger: str
    x_m: float
    y_m: float

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return {
            "time_s": self.time_s,
            "behaviour": self.behaviour,
            "trigger": self.trigger,
            "position": [self.x_m, self.y_m],
        }


@dataclass(frozen=True)
class NavigationEnd:
    """The navigator ends the episode: ``outcome`` with ``reason``."""

    outcome: Outcome
    reason: str


def plan_record(time_s: float, reason: str, path: GlobalPath) -> PlanRecord:
    """The record of a plan that found a path."""
    length_m = Path(path.path_m).length_m
    nodes = path.route.plan.nodes_expanded
    return PlanRecord(time_s, reason, True, nodes, path.planning_wall_time_s, length_m)
