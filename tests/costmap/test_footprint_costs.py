"""The costmap of a robot that is not round: INSCRIBED cells within the inscribed radius,
"possibly in collision" cells out to the circumscribed radius (Nav2's
``possibly_circumscribed_cost``), on a hand-built grid."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot_nav.costmap import INSCRIBED, LETHAL, MAX_NON_OBSTACLE, InflationParams, inflation_costmap
from robot_nav.errors import ParameterError
from robot_nav.robot.footprint import Footprint
from robot_nav.robot.spec import RobotSpec
from robot_nav.settings import WorldSettings
from robot_nav.sim.world import build_world
from tests.helpers import REPO_ROOT, grid_from_rows

RECTANGLE = Footprint.polygon([[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]])


def test_cells_within_the_inscribed_radius_are_inscribed_and_out_to_the_circumscribed_possibly() -> None:
    # one obstacle in a row of 0.1 m cells: distances 0.0, 0.1, ... 1.0 m
    grid = grid_from_rows(["#..........."], resolution_m=0.1)
    inscribed_m, circumscribed_m = RECTANGLE.inscribed_radius_m, RECTANGLE.circumscribed_radius_m
    params = InflationParams(inscribed_m, 0.8, 5.0, circumscribed_radius_m=circumscribed_m)
    costs = inflation_costmap(grid, params).cost[0].tolist()
    threshold = params.possibly_circumscribed_cost
    assert threshold == math.floor(MAX_NON_OBSTACLE * math.exp(-5.0 * (math.hypot(0.3, 0.2) - 0.2)))
    distances = [0.1 * k for k in range(len(costs))]
    assert costs[0] == LETHAL
    for distance, cost in zip(distances[1:], costs[1:], strict=True):
        if distance <= inscribed_m + 1e-9:  # 0.1 and 0.2 m: the footprint surely touches
            assert cost == INSCRIBED
        elif distance <= circumscribed_m:  # 0.3 m: it may, by its heading
            assert threshold <= cost < INSCRIBED
        else:  # beyond: no heading touches
            assert cost < threshold
    assert costs[1] == costs[2] == INSCRIBED and costs[3] >= threshold > costs[4]  # every band met


def test_round_robot_costs_are_unchanged_by_naming_its_circumscribed_radius() -> None:
    grid = grid_from_rows(["#.....", "..#...", "......", "....?."], resolution_m=0.05)
    round_costs = inflation_costmap(grid, InflationParams(0.1, 0.3, 5.0)).cost
    named = InflationParams(0.1, 0.3, 5.0, circumscribed_radius_m=0.1)
    assert np.array_equal(inflation_costmap(grid, named).cost, round_costs)
    assert named.possibly_circumscribed_cost == InflationParams(0.1).possibly_circumscribed_cost == INSCRIBED


@pytest.mark.parametrize("circumscribed_m", [0.05, 0.9, math.nan])
def test_circumscribed_radius_must_lie_between_inscribed_and_inflation(circumscribed_m: float) -> None:
    with pytest.raises(ParameterError, match="circumscribed_radius_m"):
        InflationParams(0.1, 0.6, circumscribed_radius_m=circumscribed_m)


def test_world_costmap_takes_a_given_footprints_radii_and_keeps_a_round_robots() -> None:
    """Opt-in: a scenario's ``robot.footprint`` sets the costmap's inscribed and
    circumscribed radii (each plus a cell, as the world allows for rasterisation); without
    one the costmap is the round robot's, as before."""
    scene = REPO_ROOT / "assets" / "scenes" / "apartment.xml"
    round_world = build_world(WorldSettings(scene=scene))
    params = round_world.costmap.params
    cell_m = round_world.grid.spec.resolution_m
    assert params.circumscribed_radius_m is None
    assert params.inscribed_radius_m == round_world.robot.geometry.footprint_radius_m + cell_m
    given = RobotSpec(footprint=((0.25, 0.15), (-0.2, 0.15), (-0.2, -0.15), (0.25, -0.15)))
    world = build_world(WorldSettings(scene=scene, robot=given))
    params = world.costmap.params
    assert params.inscribed_radius_m == pytest.approx(0.15 + cell_m)
    assert params.circumscribed_radius_m == pytest.approx(math.hypot(0.25, 0.15) + cell_m)
    assert params.possibly_circumscribed_cost < INSCRIBED
