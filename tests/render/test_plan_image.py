"""Plan pictures use the paper's Figure 3 colours and keep the map's orientation."""

import numpy as np

from robot_nav.planning import PlannerConfig, make_planner
from robot_nav.render.plan_image import PlanImageStyle, plan_image
from tests.helpers import grid_from_rows


def test_colours_orientation_and_crop() -> None:
    grid = grid_from_rows(["??????", "?#...?", "?....?", "??????"], radius_m=0.0)
    style = PlanImageStyle(scale=1)
    image = plan_image(grid, style=style)
    assert image.shape == (4, 6, 3)
    assert tuple(image[1, 1]) == style.occupied  # first text row is the top of the picture
    assert tuple(image[2, 2]) == style.free and tuple(image[0, 0]) == style.unknown
    mostly_unknown = grid_from_rows(["?" * 20] * 8 + ["?" * 8 + "...." + "?" * 8] * 3 + ["?" * 20] * 9)
    cropped = plan_image(mostly_unknown, style=PlanImageStyle(scale=2), crop_unknown=True)
    assert cropped.shape[:2] == (3 * 2 + 8, 4 * 2 + 8)  # the known cells plus a 2-cell margin
    assert not np.all(cropped == np.array(style.unknown, dtype=np.uint8))


def test_expansions_and_path_are_drawn() -> None:
    grid = grid_from_rows(["." * 12 for _ in range(8)])
    plan = make_planner(PlannerConfig.of("dijkstra", count_expansions=True)).plan(grid, (0, 0), (7, 11))
    style = PlanImageStyle(scale=4)
    image = plan_image(grid, plan.expansions, plan.cells, style=style)
    colours = {tuple(c) for c in image.reshape(-1, 3)}
    assert style.grid_path in colours
    assert style.expanded_once in colours
