"""The crowd kernel's named inputs (:func:`robot_nav.people.social_force_step.crowd_step`):
NamedTuples of arrays and floats, which numba passes to a compiled function as they are.
:class:`ForceConstants` holds the model's constants (from
:class:`~robot_nav.people.social_force.SocialForceParams` by its ``constants`` method),
:class:`People` the per-person arrays the step updates, :class:`Routes` every person's
route laid out in one array, :class:`MovingDiscs` the robot and the patrols of a tick and
:class:`WalkGrid` the walkable cells and the nearest blocked cell of each.

Numba types a NamedTuple argument in Python, element by element (tens of microseconds
for the crowd's 26 arrays and numbers), a plain tuple in C: the crowd hands
:func:`~robot_nav.people.social_force_step.crowd_step` the plain tuples of these, which
it turns back into these NamedTuples inside."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

FACING_TIME_S = 0.3
"""Time constant of the heading a body is drawn with: the facing direction relaxes to
the velocity over this time, so a body does not spin at every jostle."""


class ForceConstants(NamedTuple):
    """The model's constants as the kernel reads them (all float): the
    :class:`~robot_nav.people.social_force.SocialForceParams` fields, the cosine of half
    the field of view, the facing time constant and the crowd's radius and goal
    tolerance."""

    relaxation_time_s: float
    agent_strength_mps2: float
    agent_range_m: float
    wall_strength_mps2: float
    wall_range_m: float
    cos_half_view: float
    behind_weight: float
    max_speed_factor: float
    lookahead_m: float
    replan_distance_m: float
    stall_time_s: float
    facing_time_s: float
    anticipation_s: float
    evade_right_weight: float
    radius_m: float
    goal_tolerance_m: float


class People(NamedTuple):
    """The N people, as the arrays the kernel updates in place: (N, 2) ``positions``,
    ``velocities`` and ``facing`` (the smoothed direction they are drawn facing, with its
    angle in (N,) ``headings``), (N,) preferred speeds ``desired_speed``, progress
    ``route_index`` (int64, an index into :attr:`Routes.points`), ``stall_s`` (the time
    since each last progressed), ``steers_around_robot`` (bool), the (N,) int8
    ``events`` written each tick and ``scratch``, (N, 2) work space."""

    positions: np.ndarray
    velocities: np.ndarray
    facing: np.ndarray
    headings: np.ndarray
    desired_speed: np.ndarray
    route_index: np.ndarray
    stall_s: np.ndarray
    steers_around_robot: np.ndarray
    events: np.ndarray
    scratch: np.ndarray


class Routes(NamedTuple):
    """Every person's route in one (P, 2) array ``points``: person i's is
    ``points[begin[i]:end[i]]``; ``arc`` (P,) each point's distance along its route from
    its first."""

    points: np.ndarray
    arc: np.ndarray
    begin: np.ndarray
    end: np.ndarray


class MovingDiscs(NamedTuple):
    """The moving discs of a tick, the robot first, then the patrols: (K, 2) centres
    ``xy`` and velocities ``velocity``, (K,) radii ``radius`` (float64)."""

    xy: np.ndarray
    velocity: np.ndarray
    radius: np.ndarray


class WalkGrid(NamedTuple):
    """The grid people walk on: ``walkable`` (rows, cols) bool and ``nearest_blocked``
    (rows, cols, 2: the centre of the blocked cell nearest to each cell, nan without
    one), of origin (``origin_x_m``, ``origin_y_m``) and cell size ``cell_m``."""

    walkable: np.ndarray
    nearest_blocked: np.ndarray
    origin_x_m: float
    origin_y_m: float
    cell_m: float
