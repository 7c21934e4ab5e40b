"""The navigator's parameters, named after Nav2's (behaviour tree, progress checker and
recovery behaviours)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from robot_nav.config.params import check, param

MODES = ("replanning", "static")
"""``replanning``: sense, update the live costmap, replan and recover; ``static``: plan
once on the map and follow that plan blind (the paper's setting)."""


@dataclass(frozen=True)
class NavigationParams:
    """How an episode navigates.

    ``replan_rate_hz``: periodic replanning on the live costmap (Nav2's 1 Hz rate
    controller); a periodic replan is skipped while the costmap is unchanged since the
    last plan, since it would only find the path being followed again. A path whose
    remaining part crosses a lethal or inscribed cell is replanned at once.

    Recovery behaviours run in turn (clear the obstacle layer within a square of side
    ``reset_distance`` around the robot and wait for the next scan, wait
    ``wait_duration``, spin ``spin_dist``, back up ``backup_dist`` at ``backup_speed``),
    at most ``max_recoveries`` times an episode (Nav2's ``number_of_retries``). One
    starts when a replan finds no path or when the robot has not moved
    ``required_movement_radius`` within ``movement_time_allowance`` (Nav2's simple
    progress checker). When no path is found and no recovery is left, the run ends
    ``no_path``. The robot's progress along its path is searched for no farther than
    ``max_robot_pose_search_dist`` ahead of where it was (Nav2's name, from its
    controllers). Defaults are Nav2's.

    Yielding to people (a world with people and the people layer on): when the robot has
    stood still for ``yield_wait`` with a person it sees within ``yield_distance`` of its
    footprint (surface to surface), it backs off ``yield_backup_dist`` at ``yield_speed``
    (stopping short of anything behind it, people included) to let them by; a yield is
    no recovery (it counts against no ``max_recoveries``) and is listed with them as
    ``yield``.

    Raises ParameterError for an unknown mode or an out-of-range value.
    """

    mode: str = param(
        "replanning", choices=MODES, doc="replanning: sense, replan, recover; static: follow one plan blind"
    )
    replan_rate_hz: float = param(
        1.0,
        yaml="replan_rate",
        unit="Hz",
        gt=0,
        doc="periodic replanning on the live costmap (Nav2's rate controller)",
    )
    max_recoveries: int = param(6, min=0, doc="recoveries an episode may run (Nav2's number_of_retries)")
    reset_distance_m: float = param(
        3.0,
        yaml="reset_distance",
        unit="m",
        min=0,
        doc="side of the square of the obstacle layer a recovery clears",
    )
    wait_duration_s: float = param(
        5.0, yaml="wait_duration", unit="s", min=0, doc="how long the wait recovery waits"
    )
    spin_dist_rad: float = param(
        1.57, yaml="spin_dist", unit="rad", min=0, doc="how far the spin recovery turns"
    )
    spin_speed_radps: float = param(
        1.0, yaml="spin_speed", unit="rad/s", gt=0, doc="how fast the spin recovery turns"
    )
    backup_dist_m: float = param(
        0.3, yaml="backup_dist", unit="m", min=0, doc="how far the backup recovery drives back"
    )
    backup_speed_mps: float = param(
        0.05, yaml="backup_speed", unit="m/s", gt=0, doc="how fast the backup recovery drives back"
    )
    required_movement_radius_m: float = param(
        0.5,
        yaml="required_movement_radius",
        unit="m",
        min=0,
        doc="progress checker: the robot must move this far ...",
    )
    movement_time_allowance_s: float = param(
        10.0,
        yaml="movement_time_allowance",
        unit="s",
        gt=0,
        doc="... within this time, else a recovery starts",
    )
    max_robot_pose_search_dist_m: float = param(
        2.0,
        yaml="max_robot_pose_search_dist",
        unit="m",
        min=0,
        doc="how far ahead along its path the robot's progress is searched",
    )
    yield_distance_m: float = param(
        0.35,
        yaml="yield_distance",
        unit="m",
        min=0,
        doc="a person this close to the footprint (surface to surface) can make the robot yield",
    )
    yield_wait_s: float = param(
        2.0, yaml="yield_wait", unit="s", min=0, doc="how long the robot stands still before it yields"
    )
    yield_backup_dist_m: float = param(
        0.5, yaml="yield_backup_dist", unit="m", min=0, doc="how far a yield backs off"
    )
    yield_speed_mps: float = param(
        0.15, yaml="yield_speed", unit="m/s", gt=0, doc="how fast a yield backs off"
    )

    SECTION: ClassVar[str] = "navigation"

    def __post_init__(self) -> None:
        check(self)

    @property
    def replanning(self) -> bool:
        """Whether the navigator senses and replans (else it follows one plan)."""
        return self.mode == "replanning"
