"""A fake planner and controller for the navigator's tests: what the navigator decides
is checked without a search, a controller or physics."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from robot_nav.control.base import VelocityCommand
from robot_nav.errors import NoPathFound
from robot_nav.geometry import Pose2D
from robot_nav.navigation.global_planner import GlobalPath

DRIVE = VelocityCommand(0.4, 0.1)
"""What the fake controller always asks for."""


class FakeController:
    """Follows nothing: keeps the paths it is given and answers every tick with DRIVE."""

    name = "fake"
    stop_reason = None

    def __init__(self) -> None:
        self.paths: list[np.ndarray] = []
        self.ticks = 0

    def reset(self) -> None:
        self.paths.clear()

    def set_path(self, path_points_m: np.ndarray) -> None:
        self.paths.append(np.array(path_points_m, dtype=np.float64))

    def command(self, pose: Pose2D, measured: VelocityCommand, dt_s: float) -> VelocityCommand:
        self.ticks += 1
        return DRIVE


def straight_path(points_m: list[tuple[float, float]], nodes: int = 7) -> GlobalPath:
    """A global path along ``points_m`` whose search expanded ``nodes`` nodes."""
    route = SimpleNamespace(plan=SimpleNamespace(nodes_expanded=nodes))
    return GlobalPath(route, np.array(points_m, dtype=np.float64), 0.0)  # type: ignore[arg-type]


class FakePlanner:
    """Plans the straight line from the start cell's centre to the goal, or (``found``
    False) finds no path; keeps the start cells it was asked from."""

    def __init__(self, found: bool = True) -> None:
        self.found = found
        self.starts: list[tuple[int, int]] = []

    def plan(self, grid, costmap, start_cell, goal_cell) -> GlobalPath:  # type: ignore[no-untyped-def]
        self.starts.append(start_cell)
        if not self.found:
            raise NoPathFound("walled in", nodes_expanded=42)
        start_xy, goal_xy = grid.spec.cells_to_world(np.array([start_cell, goal_cell]))
        return straight_path([tuple(start_xy), tuple(goal_xy)])
