"""The crowd's social force step, compiled (numba, cached on disk): one tick of every
person, in place (the model and its two hard rules: :mod:`robot_nav.people.social_force`),
with named inputs (:mod:`robot_nav.people.crowd_inputs`). The step and the kernels it
calls live in this one file: numba's disk cache notices a change to a kernel's own file
only."""

from __future__ import annotations

import math

import numba

from robot_nav.people.crowd_inputs import ForceConstants, MovingDiscs, People, Routes, WalkGrid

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
def crowd_step(dt_s, constant_values, people_values, route_values, disc_values, grid_values):  # type: ignore[no-untyped-def]
    """One tick of ``dt_s`` seconds of the crowd, in place: the forces, the integration
    under the wall rule, the bodies pushed apart, then the velocities and headings.

    The inputs are the plain tuples (``tuple(people)``, ...) of the NamedTuples of
    :mod:`robot_nav.people.crowd_inputs` (numba types a plain tuple at the call in C, a
    NamedTuple in Python, element by element: tens of microseconds for the crowd's 26
    arrays and numbers, every tick), named again here: the model's
    :class:`~robot_nav.people.crowd_inputs.ForceConstants`, the
    :class:`~robot_nav.people.crowd_inputs.People` (whose arrays are updated in place),
    their :class:`~robot_nav.people.crowd_inputs.Routes`, the
    :class:`~robot_nav.people.crowd_inputs.MovingDiscs` of this tick (the robot first,
    then patrols; K rows, K may be 0) and the
    :class:`~robot_nav.people.crowd_inputs.WalkGrid` people walk on. People never overlap
    a disc, and steer around each but the robot, which person i steers around only where
    ``people.steers_around_robot[i]`` (the others bump into it). Writes one event code
    per person into ``people.events`` (:data:`NO_EVENT`, :data:`ARRIVED`,
    :data:`OFF_ROUTE`, :data:`STALLED`) and returns how many are not :data:`NO_EVENT`.
    """
    constants = ForceConstants(*constant_values)
    people = People(*people_values)
    discs = MovingDiscs(*disc_values)
    grid = WalkGrid(*grid_values)
    _forces(dt_s, constants, people, Routes(*route_values), discs, grid)
    _integrate(dt_s, constants, people, grid)
    _separate(constants, people, discs, grid)
    return _settle(dt_s, constants, people)


@numba.njit(cache=True)
def _forces(dt_s, constants, people, routes, discs, grid):  # type: ignore[no-untyped-def]
    """Follow the routes (progress, stall time and events) and write each person's
    acceleration into ``people.scratch``: the driving term, the other people's and the
    discs' repulsion and the nearest wall's, all from the positions at the start of the
    tick."""
    tau = constants.relaxation_time_s
    agent_strength = constants.agent_strength_mps2
    agent_range = constants.agent_range_m
    wall_strength = constants.wall_strength_mps2
    wall_range = constants.wall_range_m
    cos_half_view = constants.cos_half_view
    behind_weight = constants.behind_weight
    lookahead_m = constants.lookahead_m
    replan_distance_m = constants.replan_distance_m
    stall_time_s = constants.stall_time_s
    anticipation_s = constants.anticipation_s
    evade_right_weight = constants.evade_right_weight
    radius_m = constants.radius_m
    goal_tolerance_m = constants.goal_tolerance_m
    positions, velocities, desired_speed = people.positions, people.velocities, people.desired_speed
    route_index, stall_s, robot_steers = people.route_index, people.stall_s, people.steers_around_robot
    events, scratch = people.events, people.scratch
    route_points, route_arc, route_begin, route_end = routes.points, routes.arc, routes.begin, routes.end
    others_xy, others_velocity, others_radius = discs.xy, discs.velocity, discs.radius
    walkable, nearest_blocked, cell_m = grid.walkable, grid.nearest_blocked, grid.cell_m
    origin_x, origin_y = grid.origin_x_m, grid.origin_y_m
    count = positions.shape[0]
    others = others_xy.shape[0]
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


@numba.njit(cache=True)
def _integrate(dt_s, constants, people, grid):  # type: ignore[no-untyped-def]
    """Integrate the accelerations in ``people.scratch``, cap the speeds and keep out of
    walls (the wall rule): ``people.scratch`` becomes the new positions."""
    positions, velocities, scratch = people.positions, people.velocities, people.scratch
    desired_speed, max_speed_factor = people.desired_speed, constants.max_speed_factor
    walkable, nearest_blocked, cell_m = grid.walkable, grid.nearest_blocked, grid.cell_m
    origin_x, origin_y = grid.origin_x_m, grid.origin_y_m
    for i in range(positions.shape[0]):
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


@numba.njit(cache=True)
def _separate(constants, people, discs, grid):  # type: ignore[no-untyped-def]
    """The body rule on the new positions in ``people.scratch``: push overlapping people
    apart by half the overlap each, and people out of the moving discs by the whole
    overlap, each only into a walkable cell."""
    scratch, radius_m = people.scratch, constants.radius_m
    others_xy, others_radius = discs.xy, discs.radius
    walkable, nearest_blocked, cell_m = grid.walkable, grid.nearest_blocked, grid.cell_m
    origin_x, origin_y = grid.origin_x_m, grid.origin_y_m
    count = scratch.shape[0]
    others = others_xy.shape[0]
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


@numba.njit(cache=True)
def _settle(dt_s, constants, people):  # type: ignore[no-untyped-def]
    """Move the people to the new positions in ``people.scratch``: the velocity is the
    motion made, the drawn heading turns towards it. Returns how many events happened."""
    positions, velocities, facing, headings = (
        people.positions,
        people.velocities,
        people.facing,
        people.headings,
    )
    events, scratch = people.events, people.scratch
    blend = min(1.0, dt_s / constants.facing_time_s)
    happened = 0
    for i in range(positions.shape[0]):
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
