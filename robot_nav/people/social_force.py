"""The crowd model: a social force model (Helbing & Molnár 1995) in one numba kernel.

Why social force and not ORCA (van den Berg et al. 2011): walls here are an occupancy
grid, and a force model takes them as they are, from the distance transform's nearest
blocked cell, where ORCA needs them as line segments extracted from the grid; a force
model is a closed form per pair (no linear program per agent and step), so a crowd of
6-20 costs a few microseconds a step; and it is what the crowd simulators the issue
measures against use (HuNavSim, pedsim in arena-rosnav), so the social metrics read the
same way. ORCA's agents are also collision-free by construction and share the avoidance
effort, which a person who ignores the robot does not, and which people do not quite do
either; social force people can be pushed into each other and brush a wall, which is why
the step below adds two hard rules after the forces.

The model, per person i with position p, velocity v, preferred speed v0 and radius r,
integrated with semi-implicit Euler at the control tick dt:

* driving term (relaxation to the desired velocity): ``(v0 e - v) / tau``, ``e`` the unit
  vector to a carrot ``lookahead_m`` ahead along the person's route, pulled back along
  the route until the straight line to it runs through walkable cells (the route is the
  person's A* path on the grid, so e points through doorways, never through walls);
* agent repulsion, for every other person and every moving disc j (the robot, for
  reacting people; patrols): ``A exp(-(b - r - r_j) / B) grad b``, Helbing & Johansson's
  elliptical specification II (2009, the anticipating form of Helbing & Molnár's
  potential): b is the semi-minor axis of the ellipse through i whose foci are j now and
  j moved by the relative velocity over ``anticipation_s``, so people ease away from
  someone walking at them sooner than from someone standing; b is the centre distance
  without relative motion (the circular specification of Helbing, Farkas & Vicsek 2000,
  without their contact forces). Weighted by 1 when j lies within the field of view of
  half-angle ``field_of_view_rad / 2`` about e and by ``behind_weight`` otherwise
  (Helbing & Molnár's anisotropy: 200 degrees and c = 0.5). When j is in view and
  closing in, ``evade_right_weight`` times the push is added to the right of e: the
  preference for passing on the right (Helbing & Molnár discuss it; Moussaïd et al. 2009
  measured it), which breaks the deadlock of two people meeting exactly head-on;
* wall repulsion from the nearest blocked cell (a distance transform of the grid, with
  the nearest cell of every cell precomputed): ``A_w exp(-(d_w - r) / B_w) n_w`` with d_w
  the distance from p to that cell's square and n_w pointing away from it;
* speed cap: ``|v| <= max_speed_factor * v0`` (Helbing & Molnár's v_max = 1.3 v0).

Then two hard rules, which the forces alone cannot promise at a 50 ms tick:

* walls: a person's centre only ever moves into a *walkable* cell (a FREE cell of the
  person's inflated grid, in the region people use); a move into any other cell is
  replaced by its component along the wall, then by a move along x or y alone, and
  failing all of these the person stays put. A walkable cell's centre is more than the
  radius plus a cell diagonal from every blocked cell centre, so the person's disc never
  overlaps a blocked cell (see :mod:`robot_nav.people.routes`);
* bodies: overlapping people are pushed apart by half the overlap each, and a person
  overlapping a moving disc by the whole overlap, each only into a walkable cell.

A person's velocity is what it actually moved in the tick divided by dt, so a person
stopped by a wall reports speed 0. Everything is deterministic: same inputs, same
outputs, bit for bit.

The step is compiled, in :mod:`robot_nav.people.social_force_step`, with the named inputs
of :mod:`robot_nav.people.crowd_inputs` (their names stay importable from here); this
module holds the model's parameters.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

from robot_nav.config.params import check, param
from robot_nav.people.crowd_inputs import FACING_TIME_S, ForceConstants, MovingDiscs, People, Routes, WalkGrid
from robot_nav.people.social_force_step import (
    ARRIVED,
    CUTOFF_RANGES,
    NO_EVENT,
    OFF_ROUTE,
    STALLED,
    crowd_step,
)

__all__ = [
    "ARRIVED",
    "CUTOFF_RANGES",
    "FACING_TIME_S",
    "NO_EVENT",
    "OFF_ROUTE",
    "STALLED",
    "ForceConstants",
    "MovingDiscs",
    "People",
    "Routes",
    "SocialForceParams",
    "WalkGrid",
    "crowd_step",
]


@dataclass(frozen=True)
class SocialForceParams:
    """Constants of the social force model and of route following (see the module
    docstring for where each enters).

    Defaults: ``relaxation_time_s`` 0.5 s, the 200-degree field of view with weight 0.5
    behind and the speed cap 1.3 v0 are Helbing & Molnár's; the ranges are of their order
    (0.4 m for people, 0.15 m for walls) and the strengths were tuned at a 50 ms tick:
    two people meeting head-on at 1.2 m/s in a 2 m corridor pass 0.28 m apart (surface
    to surface) about a second later than if alone, a person stays stable beside a wall
    and in a 0.9 m doorway. A person follows a carrot ``lookahead_m`` ahead along the
    route, plans again when pushed farther than ``replan_distance_m`` from it, and gives
    up on a goal after ``stall_time_s`` without progress (waiting at a doorway someone
    else holds, for instance). Raises ParameterError for a value out of range.
    """

    SECTION: ClassVar[str] = "people.crowd.social_force"

    relaxation_time_s: float = param(
        0.5, yaml="relaxation_time", unit="s", gt=0, doc="time to relax to the preferred velocity"
    )
    agent_strength_mps2: float = param(
        4.0, yaml="agent_strength", unit="m/s^2", min=0, doc="strength of another person's push"
    )
    agent_range_m: float = param(0.4, yaml="agent_range", unit="m", gt=0, doc="range of a person's push")
    wall_strength_mps2: float = param(
        6.0, yaml="wall_strength", unit="m/s^2", min=0, doc="strength of a wall's push"
    )
    wall_range_m: float = param(0.15, yaml="wall_range", unit="m", gt=0, doc="range of a wall's push")
    field_of_view_rad: float = param(
        math.radians(200.0), yaml="field_of_view", unit="rad", gt=0, max=2.0 * math.pi,
        doc="pushes from outside it count behind_weight",
    )  # fmt: skip
    behind_weight: float = param(0.5, min=0, max=1, doc="weight of a push from behind")
    max_speed_factor: float = param(1.3, min=1, doc="speed cap, times the preferred speed")
    lookahead_m: float = param(0.8, yaml="lookahead", unit="m", gt=0, doc="carrot distance along the route")
    replan_distance_m: float = param(
        1.0, yaml="replan_distance", unit="m", gt=0, doc="pushed this far off the carrot, plan again"
    )
    stall_time_s: float = param(
        4.0, yaml="stall_time", unit="s", gt=0, doc="give up on a goal after this long without progress"
    )
    anticipation_s: float = param(
        0.5, yaml="anticipation", unit="s", doc="how far ahead relative motion is anticipated"
    )
    evade_right_weight: float = param(0.3, doc="weight of the push to the right when meeting head-on")

    def __post_init__(self) -> None:
        check(self)

    def constants(self, radius_m: float, goal_tolerance_m: float) -> ForceConstants:
        """These constants as the crowd kernel reads them, for people of ``radius_m`` who
        arrive within ``goal_tolerance_m`` of a goal."""
        return ForceConstants(
            float(self.relaxation_time_s),
            float(self.agent_strength_mps2),
            float(self.agent_range_m),
            float(self.wall_strength_mps2),
            float(self.wall_range_m),
            math.cos(0.5 * self.field_of_view_rad),
            float(self.behind_weight),
            float(self.max_speed_factor),
            float(self.lookahead_m),
            float(self.replan_distance_m),
            float(self.stall_time_s),
            FACING_TIME_S,
            float(self.anticipation_s),
            float(self.evade_right_weight),
            float(radius_m),
            float(goal_tolerance_m),
        )
