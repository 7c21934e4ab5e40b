"""The proximity guard: proves that no contact can begin during the next control tick, so
an episode can step the physics of that tick in one call without per-step checks."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from robot_nav.grid.inflate import clearance_map
from robot_nav.grid.occupancy import GridSpec
from robot_nav.grid.rasterize import HeightBand, geom_shape, rasterize_shapes
from robot_nav.grid.shapes import ShapeType, dilated
from robot_nav.sim.scene import ComposedScene


class ProximityGuard:
    """Says when no contact between the robot and a non-floor geom can begin during the
    next control tick, so the physics can be stepped without per-step checks.

    It maps every geom the robot can collide with (hidden ones included) over the robot's
    height plus a margin, each dilated by a cell diagonal so that any cell a geom touches
    is marked; the base is then at least ``clearance - resolution * sqrt(2)`` from every
    such geom. People (mocap bodies moved between ticks, standing still within one) are
    not mapped: a tick is clear only when every person's disc also lies farther from the
    base than the robot can reach in the tick (:meth:`clear`'s ``people``). The guard is
    off (never clear) when any other body than the robot and the people can move.
    """

    ACCELERATION_BOUND_MPS2 = 20.0
    """No point of a robot on a floor and touching nothing else accelerates faster than
    this (2 g; floor friction and motor torque allow far less)."""
    HEIGHT_MARGIN_M = 0.05
    """Geoms this far below the robot's lowest or above its highest collision point are
    mapped too, so that a robot that pitches or bounces a little is still covered."""

    def __init__(
        self,
        scene: ComposedScene,
        data: mujoco.MjData,
        spec: GridSpec,
        tick_s: float,
        people_bodies: frozenset[int] = frozenset(),
    ) -> None:
        model, robot = scene.model, scene.robot
        robot_geoms = list(robot.collision_geom_ids)
        movable = [
            b
            for b in range(1, model.nbody)
            if b not in robot.body_ids
            and b not in people_bodies
            and (model.body_jntnum[b] > 0 or model.body_mocapid[b] >= 0)
        ]
        self.enabled = not movable
        self._robot = robot
        self._spec = spec
        self.tick_s = tick_s
        """The control tick the guard's bounds are for (s)."""
        self._footprint_m = robot.geometry.footprint_radius_m
        if not self.enabled:
            return
        robot_type = np.bitwise_or.reduce(model.geom_contype[robot_geoms])
        robot_affinity = np.bitwise_or.reduce(model.geom_conaffinity[robot_geoms])
        diagonal = spec.resolution_m * math.sqrt(2.0)
        shapes = [
            dilated(geom_shape(model, data, g), diagonal / 2.0)
            for g in range(model.ngeom)
            if int(model.geom_bodyid[g]) not in robot.body_ids
            and int(model.geom_bodyid[g]) not in people_bodies
            and model.geom_type[g] != ShapeType.PLANE
            and ((model.geom_contype[g] & robot_affinity) or (model.geom_conaffinity[g] & robot_type))
        ]
        margin = float(model.geom_margin.max()) if model.ngeom else 0.0
        reach_m = self.HEIGHT_MARGIN_M + margin
        band = HeightBand(robot.geometry.bottom_z_m - reach_m, robot.geometry.top_z_m + reach_m)
        grid = rasterize_shapes(shapes, spec, band)
        self._clearance = clearance_map(grid)
        self._needed_m = self._footprint_m + diagonal + margin
        self._people_needed_m = self._footprint_m + margin

    def travels_m(self, data: mujoco.MjData) -> tuple[float, float]:
        """Upper bounds on how far the base and how far any point of the robot can move
        during the next tick, from the current velocity: ``(base, whole robot)`` in
        metres (the speed over the tick, plus what the largest acceleration,
        :data:`ACCELERATION_BOUND_MPS2`, adds; the whole robot's adds the yaw rate times
        the footprint radius to the speed)."""
        address = self._robot.dof_address
        vx, vy, _, _, _, yaw_rate = data.qvel[address : address + 6].tolist()
        speed = math.hypot(vx, vy)
        tick = self.tick_s
        slack_m = 0.5 * self.ACCELERATION_BOUND_MPS2 * tick * tick
        base_m = speed * tick + slack_m
        speed += abs(yaw_rate) * self._footprint_m
        return base_m, speed * tick + slack_m

    def travel_m(self, data: mujoco.MjData, whole_robot: bool = True) -> float:
        """One of :meth:`travels_m`'s bounds: any point of the robot's, or with
        ``whole_robot=False`` the base's."""
        base_m, whole_m = self.travels_m(data)
        return whole_m if whole_robot else base_m

    def clear(
        self,
        data: mujoco.MjData,
        x_m: float,
        y_m: float,
        people: tuple[np.ndarray, np.ndarray] | None = None,
        travel_m: float | None = None,
    ) -> bool:
        """True if no robot contact can begin within one tick from base position (x, y),
        given the robot's current velocity and, with ``people`` ((M, 2) centres, (M,)
        radii of the discs they stand in for the tick), the people. ``travel_m``: what
        :meth:`travel_m` returns now, when the caller has it already."""
        if not self.enabled:
            return False
        travel = self.travel_m(data) if travel_m is None else travel_m
        if people is not None and len(people[1]):
            centres, radii = people
            reach = radii + (self._people_needed_m + travel)
            offsets = centres - (x_m, y_m)
            if (np.einsum("ij,ij->i", offsets, offsets) <= reach * reach).any():
                return False
        spec = self._spec
        col = math.floor((x_m - spec.origin_x_m) / spec.resolution_m)
        row = math.floor((y_m - spec.origin_y_m) / spec.resolution_m)
        if not (0 <= row < spec.rows and 0 <= col < spec.cols):
            return False
        return bool(self._clearance[row, col] > self._needed_m + travel)
