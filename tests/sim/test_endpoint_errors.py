"""Start and goal errors say the point the user wrote and the cell it falls in, not the
cell's centre (a start written (-2.25, 3) is not reported as (-2.22, 3.03))."""

from pathlib import Path

import pytest

from robot_nav.errors import ScenarioError
from robot_nav.scenario import scenario_from_dict
from robot_nav.sim.runner import prepare_run

# a 6 m x 8 m room cut in two by a wall along y = 0, a pillar around (-2.25, 3)
ROOM = """
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="4 5 0.1"/>
    <geom name="north" type="box" size="3 0.1 0.5" pos="0 4 0.5"/>
    <geom name="south" type="box" size="3 0.1 0.5" pos="0 -4 0.5"/>
    <geom name="east" type="box" size="0.1 4 0.5" pos="3 0 0.5"/>
    <geom name="west" type="box" size="0.1 4 0.5" pos="-3 0 0.5"/>
    <geom name="middle" type="box" size="3 0.1 0.5" pos="0 0 0.5"/>
    <geom name="pillar" type="box" size="0.2 0.2 0.5" pos="-2.25 3 0.5"/>
  </worldbody>
</mujoco>
"""


def _prepare(tmp_path: Path, start: list[float], goal: list[float]):
    (tmp_path / "room.xml").write_text(ROOM)
    doc = {"scene": "room.xml", "start": start, "goal": goal}
    return prepare_run(scenario_from_dict(doc, tmp_path / "x.yaml"))


def _cell(plan, x_m: float, y_m: float) -> str:
    row, col = plan.world.cell_of(x_m, y_m)
    return rf"cell \(row {row}, col {col}\)"


def test_a_start_in_an_obstacle_names_the_point_as_written_and_its_cell(tmp_path: Path) -> None:
    free = _prepare(tmp_path, [1.0, 2.0, 0.0], [1.0, 3.0])
    with pytest.raises(ScenarioError) as caught:
        _prepare(tmp_path, [-2.25, 3.0, 0.0], [1.0, 3.0])
    message = str(caught.value)
    assert "key 'start': start (-2.25, 3.00) falls in " in message
    assert "an obstacle; move the start to free space" in message
    cell_centre = free.world.grid.spec.cell_to_world(*free.world.cell_of(-2.25, 3.0))
    assert f"({cell_centre[0]:.2f}, {cell_centre[1]:.2f})" not in message  # not the snapped centre
    with pytest.raises(ScenarioError, match=_cell(free, -2.25, 3.0)):
        _prepare(tmp_path, [-2.25, 3.0, 0.0], [1.0, 3.0])


def test_a_goal_near_a_wall_is_occupied_after_inflation(tmp_path: Path) -> None:
    free = _prepare(tmp_path, [1.0, 2.0, 0.0], [1.0, 3.0])
    with pytest.raises(
        ScenarioError,
        match=rf"key 'goal': goal \(2\.777, 1\.00\) falls in {_cell(free, 2.777, 1.0)}, occupied after "
        r"inflation; move the goal to free space or reduce the inflation radius \(the inflation radius, ",
    ):
        _prepare(tmp_path, [1.0, 2.0, 0.0], [2.777, 1.0])


def test_a_goal_off_the_map_falls_in_no_cell(tmp_path: Path) -> None:
    with pytest.raises(
        ScenarioError, match=r"key 'goal': goal \(40\.00, 7\.00\) falls in no cell: it is outside"
    ):
        _prepare(tmp_path, [1.0, 2.0, 0.0], [40.0, 7.0])


def test_no_path_names_both_points_as_written_and_their_cells(tmp_path: Path) -> None:
    plan = _prepare(tmp_path, [1.0, 2.0, 0.0], [1.25, -2.0])
    assert plan.route is None and plan.unreachable is not None
    assert plan.unreachable.detail.startswith(
        f"start (1.00, 2.00) falls in cell (row {plan.world.cell_of(1.0, 2.0)[0]}, "
    )
    assert " and goal (1.25, -2.00) falls in cell (row " in plan.unreachable.detail
    assert "no path from" in plan.unreachable.detail
