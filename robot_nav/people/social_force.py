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
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numba
import numpy as np

from robot_nav.errors import ParameterError

NO_EVENT = 0
"""Kernel event code: nothing for the caller to do."""
ARRIVED = 1
"""Kernel event code: the person is within the goal tolerance of its route's end."""
OFF_ROUTE = 2
"""Kernel event code: the person was pushed farther than ``replan_distance_m`` from its
route; plan again to the same goal."""
STALLED = 3
"""Kernel event code: the person made no progress along its route for ``stall_time_s``;
choose another goal."""

CUTOFF_RANGES = 8.0
"""People farther apart than this many ``agent_range_m`` (plus their radii and their
relative motion over the anticipation time) exert no force on each other: the force
there is below exp(-8), 0.03 %, of the strength."""

FACING_TIME_S = 0.3
"""Time constant of the heading a body is drawn with: the facing direction relaxes to
the velocity over this time, so a body does not spin at every jostle."""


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

    relaxation_time_s: float = 0.5
    agent_strength_mps2: float = 4.0
    agent_range_m: float = 0.4
    wall_strength_mps2: float = 6.0
    wall_range_m: float = 0.15
    field_of_view_rad: float = math.radians(200.0)
    behind_weight: float = 0.5
    max_speed_factor: float = 1.3
    lookahead_m: float = 0.8
    replan_distance_m: float = 1.0
    stall_time_s: float = 4.0
    anticipation_s: float = 0.5
    evade_right_weight: float = 0.3

    KEYS: ClassVar[dict[str, str]] = {
        "relaxation_time": "relaxation_time_s",
        "agent_strength": "agent_strength_mps2",
        "agent_range": "agent_range_m",
        "wall_strength": "wall_strength_mps2",
        "wall_range": "wall_range_m",
        "field_of_view": "field_of_view_rad",
        "behind_weight": "behind_weight",
        "max_speed_factor": "max_speed_factor",
        "lookahead": "lookahead_m",
        "replan_distance": "replan_distance_m",
        "stall_time": "stall_time_s",
        "anticipation": "anticipation_s",
        "evade_right_weight": "evade_right_weight",
    }
    """YAML keys of ``people.crowd.social_force`` -> fields."""

    def __post_init__(self) -> None:
        for key, name in self.KEYS.items():
            value = getattr(self, name)
            if isinstance(value, bool) or not (isinstance(value, int | float) and math.isfinite(value)):
                raise ParameterError(
                    f"people.crowd.social_force.{key} must be a finite number, got {value!r}"
                )
        positive = (
            "relaxation_time",
            "agent_range",
            "wall_range",
            "lookahead",
            "replan_distance",
            "stall_time",
        )
        for key in positive:
            if not getattr(self, self.KEYS[key]) > 0.0:
                raise ParameterError(
                    f"people.crowd.social_force.{key} must be > 0, got {getattr(self, self.KEYS[key])}"
                )
        for key in ("agent_strength", "wall_strength"):
            if not getattr(self, self.KEYS[key]) >= 0.0:
                raise ParameterError(
                    f"people.crowd.social_force.{key} must be >= 0, got {getattr(self, self.KEYS[key])}"
                )
        if not 0.0 < self.field_of_view_rad <= 2.0 * math.pi:
            raise ParameterError(
                "people.crowd.social_force.field_of_view must be in (0, 2 pi] radians, "
                f"got {self.field_of_view_rad}"
            )
        if not 0.0 <= self.behind_weight <= 1.0:
            raise ParameterError(
                f"people.crowd.social_force.behind_weight must be in [0, 1], got {self.behind_weight}"
            )
        if not self.max_speed_factor >= 1.0:
            raise ParameterError(
                f"people.crowd.social_force.max_speed_factor must be >= 1, got {self.max_speed_factor}"
            )

    def packed(self) -> np.ndarray:
        """The constants as the kernel reads them (a float64 array; see :func:`crowd_step`)."""
        return np.array(
            [
                self.relaxation_time_s,
                self.agent_strength_mps2,
                self.agent_range_m,
                self.wall_strength_mps2,
                self.wall_range_m,
                math.cos(0.5 * self.field_of_view_rad),
                self.behind_weight,
                self.max_speed_factor,
                self.lookahead_m,
                self.replan_distance_m,
                self.stall_time_s,
                FACING_TIME_S,
                self.anticipation_s,
                self.evade_right_weight,
            ],
            dtype=np.float64,
        )


@numba.njit(cache=True)
def _agent_force(away_x, away_y, shift_x, shift_y, reach, strength, range_m):  # type: ignore[no-untyped-def]
    """The repulsion on a person from another, by Helbing & Johansson's elliptical
    specification II: ``strength * exp(-(b - reach) / range_m) * grad b``, where
    ``away`` is the vector from the other to the person, ``shift`` the other's motion
    relative to the person over the anticipation time, and b the semi-minor axis of the
    ellipse through the person with foci at the other's position now and after the
    shift (``b = |away|`` without relative motion, the circular specification)."""
    distance = math.hypot(away_x, away_y)
    ahead_x = away_x - shift_x
    ahead_y = away_y - shift_y
    ahead = math.hypot(ahead_x, ahead_y)
    span = distance + ahead
    shift_sq = shift_x * shift_x + shift_y * shift_y
    b = 0.5 * math.sqrt(max(span * span - shift_sq, 0.0))
    if b <= 1e-9 or distance <= 1e-9:
        return 0.0, 0.0
    scale = strength * math.exp(-(b - reach) / range_m) * span / (4.0 * b)
    grad_x = away_x / distance
    grad_y = away_y / distance
    if ahead > 1e-9:
        grad_x += ahead_x / ahead
        grad_y += ahead_y / ahead
    return scale * grad_x, scale * grad_y


@numba.njit(cache=True)
def _walkable_at(walkable, origin_x, origin_y, cell_m, x, y):  # type: ignore[no-untyped-def]
    """Whether world point (x, y) lies in a walkable cell (False off the grid)."""
    col = math.floor((x - origin_x) / cell_m)
    row = math.floor((y - origin_y) / cell_m)
    rows, cols = walkable.shape
    if row < 0 or row >= rows or col < 0 or col >= cols:
        return False
    return walkable[row, col]


@numba.njit(cache=True)
def _wall_vector(nearest_blocked, origin_x, origin_y, cell_m, x, y):  # type: ignore[no-untyped-def]
    """(distance, nx, ny): distance from (x, y) to the square of the blocked cell nearest
    to its cell and the unit vector pointing away from it; distance inf when there is
    none (a map without obstacles, or off the grid)."""
    col = math.floor((x - origin_x) / cell_m)
    row = math.floor((y - origin_y) / cell_m)
    rows, cols = nearest_blocked.shape[0], nearest_blocked.shape[1]
    if row < 0 or row >= rows or col < 0 or col >= cols:
        return math.inf, 0.0, 0.0
    blocked_x = nearest_blocked[row, col, 0]
    blocked_y = nearest_blocked[row, col, 1]
    if math.isnan(blocked_x):
        return math.inf, 0.0, 0.0
    half = 0.5 * cell_m
    offset_x = x - blocked_x
    offset_y = y - blocked_y
    out_x = math.copysign(max(abs(offset_x) - half, 0.0), offset_x)
    out_y = math.copysign(max(abs(offset_y) - half, 0.0), offset_y)
    distance = math.hypot(out_x, out_y)
    if distance <= 1e-12:
        # inside the square (never for a walkable position): push away from its centre
        norm = math.hypot(offset_x, offset_y)
        if norm <= 1e-12:
            return 0.0, 1.0, 0.0
        return 0.0, offset_x / norm, offset_y / norm
    return distance, out_x / distance, out_y / distance


@numba.njit(cache=True)
def _move(walkable, nearest_blocked, origin_x, origin_y, cell_m, x, y, dx, dy):  # type: ignore[no-untyped-def]
    """The position reached from (x, y) by the move (dx, dy) under the wall rule: the move
    itself if it ends in a walkable cell, else its part along the nearest wall, else its x
    or its y part alone (the longer first), else no move."""
    if _walkable_at(walkable, origin_x, origin_y, cell_m, x + dx, y + dy):
        return x + dx, y + dy
    _, normal_x, normal_y = _wall_vector(nearest_blocked, origin_x, origin_y, cell_m, x, y)
    into = dx * normal_x + dy * normal_y
    if into < 0.0:
        slide_x = dx - into * normal_x
        slide_y = dy - into * normal_y
        if _walkable_at(walkable, origin_x, origin_y, cell_m, x + slide_x, y + slide_y):
            return x + slide_x, y + slide_y
    if abs(dx) >= abs(dy):
        if _walkable_at(walkable, origin_x, origin_y, cell_m, x + dx, y):
            return x + dx, y
        if _walkable_at(walkable, origin_x, origin_y, cell_m, x, y + dy):
            return x, y + dy
    else:
        if _walkable_at(walkable, origin_x, origin_y, cell_m, x, y + dy):
            return x, y + dy
        if _walkable_at(walkable, origin_x, origin_y, cell_m, x + dx, y):
            return x + dx, y
    return x, y


@numba.njit(cache=True)
def _visible(walkable, origin_x, origin_y, cell_m, x, y, to_x, to_y):  # type: ignore[no-untyped-def]
    """Whether the segment from (x, y) to (to_x, to_y) runs through walkable cells only
    (tested at steps of at most a cell)."""
    length = math.hypot(to_x - x, to_y - y)
    steps = math.ceil(length / cell_m)
    for step in range(1, steps + 1):
        fraction = step / steps
        if not _walkable_at(
            walkable, origin_x, origin_y, cell_m, x + fraction * (to_x - x), y + fraction * (to_y - y)
        ):
            return False
    return True


@numba.njit(cache=True)
def _follow_route(  # type: ignore[no-untyped-def]
    route_points, route_arc, end, index, x, y, lookahead_m, walkable, origin_x, origin_y, cell_m
):
    """(nearest index, its distance, carrot x, carrot y): the route point nearest to (x, y)
    among those from ``index`` up to ``lookahead_m`` + 1 m of route beyond it
    (``route_arc``: each point's distance along its route), and the carrot: the point
    ``lookahead_m`` of route beyond that one (the route's end when shorter) when the
    straight line from (x, y) to it runs through walkable cells, else a point between the
    nearest and it that such a line reaches, found by bisection (the nearest point when
    none is)."""
    best = index
    best_sq = (route_points[index, 0] - x) ** 2 + (route_points[index, 1] - y) ** 2
    horizon = route_arc[index] + lookahead_m + 1.0
    k = index + 1
    while k < end and route_arc[k - 1] < horizon:
        distance_sq = (route_points[k, 0] - x) ** 2 + (route_points[k, 1] - y) ** 2
        if distance_sq < best_sq:
            best, best_sq = k, distance_sq
        k += 1
    carrot = best
    target = route_arc[best] + lookahead_m
    while carrot + 1 < end and route_arc[carrot] < target:
        carrot += 1
    if not _visible(
        walkable, origin_x, origin_y, cell_m, x, y, route_points[carrot, 0], route_points[carrot, 1]
    ):
        # bisect for a visible point between the nearest (taken as seen) and the carrot
        seen = best
        hidden = carrot
        while hidden - seen > 1:
            middle = (seen + hidden) // 2
            if _visible(
                walkable, origin_x, origin_y, cell_m, x, y, route_points[middle, 0], route_points[middle, 1]
            ):
                seen = middle
            else:
                hidden = middle
        carrot = seen
    return best, math.sqrt(best_sq), route_points[carrot, 0], route_points[carrot, 1]


@numba.njit(cache=True)
def crowd_step(  # type: ignore[no-untyped-def]
    dt_s,
    params,
    radius_m,
    goal_tolerance_m,
    positions,
    velocities,
    facing,
    headings,
    desired_speed,
    route_points,
    route_arc,
    route_begin,
    route_end,
    route_index,
    stall_s,
    others_xy,
    others_velocity,
    others_radius,
    robot_steers,
    walkable,
    nearest_blocked,
    origin_x,
    origin_y,
    cell_m,
    events,
    scratch,
):
    """One tick of the crowd, in place.

    ``params`` is :meth:`SocialForceParams.packed`; people have (N, 2) ``positions``,
    ``velocities`` and ``facing`` (the smoothed direction they are drawn facing, with its
    angle in ``headings``), (N,) preferred speeds, and routes: person i's route is
    ``route_points[route_begin[i]:route_end[i]]`` (``route_arc``: each point's distance
    along its route from its first), its progress ``route_index[i]`` (an index into
    ``route_points``) and ``stall_s[i]`` the time since it last progressed.
    The moving discs (the robot first, then patrols) are ``others_*`` (K rows, K may be
    0); people never overlap any, and steer around each but the robot, which person i
    steers around only where ``robot_steers[i]`` (the others bump into it).
    ``walkable`` (rows, cols) and ``nearest_blocked`` (rows, cols, 2: the centre of the
    blocked cell nearest to each cell, nan without one) describe the grid
    of origin (``origin_x``, ``origin_y``) and cell size ``cell_m``. Writes one event code
    per person into ``events`` (:data:`NO_EVENT`, :data:`ARRIVED`, :data:`OFF_ROUTE`,
    :data:`STALLED`) and returns how many are not :data:`NO_EVENT`; ``scratch`` (N, 2) is
    work space (the accelerations, then the new positions).
    """
    tau = params[0]
    agent_strength = params[1]
    agent_range = params[2]
    wall_strength = params[3]
    wall_range = params[4]
    cos_half_view = params[5]
    behind_weight = params[6]
    max_speed_factor = params[7]
    lookahead_m = params[8]
    replan_distance_m = params[9]
    stall_time_s = params[10]
    facing_time_s = params[11]
    anticipation_s = params[12]
    evade_right_weight = params[13]
    count = positions.shape[0]
    others = others_xy.shape[0]
    # forces, all from the positions at the start of the tick (scratch: accelerations)
    for i in range(count):
        x = positions[i, 0]
        y = positions[i, 1]
        events[i] = NO_EVENT
        begin = route_begin[i]
        end = route_end[i]
        index = max(route_index[i], begin)
        nearest, off_route_m, carrot_x, carrot_y = _follow_route(
            route_points, route_arc, end, index, x, y, lookahead_m, walkable, origin_x, origin_y, cell_m
        )
        if nearest > route_index[i]:
            route_index[i] = nearest
            stall_s[i] = 0.0
        else:
            stall_s[i] += dt_s
        goal_x = route_points[end - 1, 0]
        goal_y = route_points[end - 1, 1]
        if math.hypot(goal_x - x, goal_y - y) <= goal_tolerance_m:
            events[i] = ARRIVED
        elif off_route_m > replan_distance_m:
            events[i] = OFF_ROUTE
        elif stall_s[i] > stall_time_s:
            events[i] = STALLED
        to_x = carrot_x - x
        to_y = carrot_y - y
        to_norm = math.hypot(to_x, to_y)
        if to_norm > 1e-9 and events[i] != ARRIVED:
            dir_x = to_x / to_norm
            dir_y = to_y / to_norm
            speed = desired_speed[i]
        else:
            dir_x = 0.0
            dir_y = 0.0
            speed = 0.0
        force_x = (speed * dir_x - velocities[i, 0]) / tau
        force_y = (speed * dir_y - velocities[i, 1]) / tau
        for j in range(count + others):
            if j == i or (j == count and not robot_steers[i]):
                continue
            if j < count:
                other_x = positions[j, 0]
                other_y = positions[j, 1]
                reach = radius_m + radius_m
            else:
                other_x = others_xy[j - count, 0]
                other_y = others_xy[j - count, 1]
                reach = radius_m + others_radius[j - count]
            if j < count:
                other_vx = velocities[j, 0]
                other_vy = velocities[j, 1]
            else:
                other_vx = others_velocity[j - count, 0]
                other_vy = others_velocity[j - count, 1]
            away_x = x - other_x
            away_y = y - other_y
            shift_x = (other_vx - velocities[i, 0]) * anticipation_s
            shift_y = (other_vy - velocities[i, 1]) * anticipation_s
            # b >= distance - |shift|: beyond the cut-off the force is below exp(-8) A
            reach_out = reach + abs(shift_x) + abs(shift_y) + CUTOFF_RANGES * agent_range
            distance_sq = away_x * away_x + away_y * away_y
            if distance_sq > reach_out * reach_out or distance_sq <= 1e-18:
                continue
            distance = math.sqrt(distance_sq)
            push_x, push_y = _agent_force(
                away_x,
                away_y,
                shift_x,
                shift_y,
                reach,
                agent_strength,
                agent_range,
            )
            in_view = -(away_x * dir_x + away_y * dir_y) >= cos_half_view * distance
            if not in_view and speed > 0.0:
                push_x *= behind_weight
                push_y *= behind_weight
            closing = (other_vx - velocities[i, 0]) * away_x + (other_vy - velocities[i, 1]) * away_y > 0.0
            if in_view and closing and speed > 0.0:
                # step aside to the right of the desired direction
                side = evade_right_weight * math.hypot(push_x, push_y)
                push_x += side * dir_y
                push_y -= side * dir_x
            force_x += push_x
            force_y += push_y
        wall_m, normal_x, normal_y = _wall_vector(nearest_blocked, origin_x, origin_y, cell_m, x, y)
        if wall_m < math.inf:
            magnitude = wall_strength * math.exp(-(wall_m - radius_m) / wall_range)
            force_x += magnitude * normal_x
            force_y += magnitude * normal_y
        scratch[i, 0] = force_x
        scratch[i, 1] = force_y
    # integrate, cap the speed and keep out of walls (scratch: the new positions)
    for i in range(count):
        x = positions[i, 0]
        y = positions[i, 1]
        new_vx = velocities[i, 0] + scratch[i, 0] * dt_s
        new_vy = velocities[i, 1] + scratch[i, 1] * dt_s
        top = max_speed_factor * desired_speed[i]
        speed = math.hypot(new_vx, new_vy)
        if speed > top:
            new_vx *= top / speed
            new_vy *= top / speed
        new_x, new_y = _move(
            walkable, nearest_blocked, origin_x, origin_y, cell_m, x, y, new_vx * dt_s, new_vy * dt_s
        )
        scratch[i, 0] = new_x
        scratch[i, 1] = new_y
    # bodies: push overlapping people apart, and people out of the moving discs
    for i in range(count):
        for j in range(i + 1, count):
            away_x = scratch[i, 0] - scratch[j, 0]
            away_y = scratch[i, 1] - scratch[j, 1]
            distance = math.hypot(away_x, away_y)
            overlap = 2.0 * radius_m - distance
            if overlap <= 0.0:
                continue
            if distance <= 1e-9:
                away_x, away_y, distance = 1.0, 0.0, 1.0
            half_x = 0.5 * overlap * away_x / distance
            half_y = 0.5 * overlap * away_y / distance
            scratch[i, 0], scratch[i, 1] = _move(
                walkable,
                nearest_blocked,
                origin_x,
                origin_y,
                cell_m,
                scratch[i, 0],
                scratch[i, 1],
                half_x,
                half_y,
            )
            scratch[j, 0], scratch[j, 1] = _move(
                walkable,
                nearest_blocked,
                origin_x,
                origin_y,
                cell_m,
                scratch[j, 0],
                scratch[j, 1],
                -half_x,
                -half_y,
            )
        for k in range(others):
            away_x = scratch[i, 0] - others_xy[k, 0]
            away_y = scratch[i, 1] - others_xy[k, 1]
            distance = math.hypot(away_x, away_y)
            overlap = radius_m + others_radius[k] - distance
            if overlap <= 0.0 or distance <= 1e-9:
                continue
            scratch[i, 0], scratch[i, 1] = _move(
                walkable,
                nearest_blocked,
                origin_x,
                origin_y,
                cell_m,
                scratch[i, 0],
                scratch[i, 1],
                overlap * away_x / distance,
                overlap * away_y / distance,
            )
    # the velocity is the motion made; the drawn heading turns towards it
    blend = min(1.0, dt_s / facing_time_s)
    happened = 0
    for i in range(count):
        if events[i] != NO_EVENT:
            happened += 1
        velocities[i, 0] = (scratch[i, 0] - positions[i, 0]) / dt_s
        velocities[i, 1] = (scratch[i, 1] - positions[i, 1]) / dt_s
        positions[i, 0] = scratch[i, 0]
        positions[i, 1] = scratch[i, 1]
        facing[i, 0] += blend * (velocities[i, 0] - facing[i, 0])
        facing[i, 1] += blend * (velocities[i, 1] - facing[i, 1])
        if math.hypot(facing[i, 0], facing[i, 1]) > 0.05:
            headings[i] = math.atan2(facing[i, 1], facing[i, 0])
    return happened
