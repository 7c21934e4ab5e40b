"""Footprints with Nav2's semantics: the outline of boxes and cylinders, the inscribed and
circumscribed radii, padding, and one clear error per bad footprint."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from robot_nav.errors import ScenarioError
from robot_nav.robot.footprint import (
    CIRCLE_VERTICES,
    Footprint,
    FootprintError,
    GeomOutline,
    outline_footprint,
)
from robot_nav.robot.spec import RobotSpec
from robot_nav.scenario import load_scenario
from robot_nav.sim.scene import compose_scene
from tests.robot.test_model import small_robot

REPO_ROOT = Path(__file__).resolve().parents[2]
JACKAL = [[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]]


def two_wheeler(base_geom: str) -> str:
    """A robot whose base has the one collision geom ``base_geom`` (wheels inside it)."""
    return f"""
<mujoco><worldbody><body name='body'><freejoint/>
  {base_geom}
  <body pos='0 0.1 0.04'><joint name='j_l' type='hinge' axis='0 1 0'/>
    <geom type='cylinder' size='0.04 0.01' zaxis='0 1 0' mass='0.2'/></body>
  <body pos='0 -0.1 0.04'><joint name='j_r' type='hinge' axis='0 1 0'/>
    <geom type='cylinder' size='0.04 0.01' zaxis='0 1 0' mass='0.2'/></body>
</body></worldbody><actuator><velocity name='m_l' joint='j_l' kv='0.5'/>
<velocity name='m_r' joint='j_r' kv='0.5'/></actuator></mujoco>"""


def test_box_base_gives_its_rectangle(tmp_path: Path) -> None:
    xml = two_wheeler("<geom type='box' size='0.25 0.2 0.05' pos='0 0 0.08' mass='2'/>")
    scene, spec = small_robot(tmp_path, xml)
    footprint = compose_scene(scene, spec).robot.geometry.footprint
    assert not footprint.is_circle
    corners = sorted((round(x, 9), round(y, 9)) for x, y in footprint.points_m)
    assert corners == [(-0.25, -0.2), (-0.25, 0.2), (0.25, -0.2), (0.25, 0.2)]
    assert footprint.inscribed_radius_m == pytest.approx(0.2)
    assert footprint.circumscribed_radius_m == pytest.approx(math.hypot(0.25, 0.2))


def test_rotated_base_outline_is_in_the_base_frame(tmp_path: Path) -> None:
    """The outline is taken in the base's frame, whatever the yaw the file gives the base."""
    xml = two_wheeler("<geom type='box' size='0.25 0.2 0.05' pos='0 0 0.08' mass='2'/>").replace(
        "<body name='body'>", "<body name='body' euler='0 0 40'>"
    )
    scene, spec = small_robot(tmp_path, xml)
    footprint = compose_scene(scene, spec).robot.geometry.footprint
    xs = [x for x, _ in footprint.points_m]
    ys = [y for _, y in footprint.points_m]
    assert max(xs) == pytest.approx(0.25) and min(ys) == pytest.approx(-0.2)


def test_cylinder_base_stays_a_circle(tmp_path: Path) -> None:
    xml = two_wheeler("<geom type='cylinder' size='0.18 0.04' pos='0 0 0.08' mass='2'/>")
    scene, spec = small_robot(tmp_path, xml)
    geometry = compose_scene(scene, spec).robot.geometry
    assert geometry.footprint.is_circle
    assert geometry.footprint.radius_m == pytest.approx(0.18)
    assert geometry.footprint.inscribed_radius_m == geometry.footprint.circumscribed_radius_m


def test_builtin_robot_is_a_circle_of_its_footprint_radius() -> None:
    geometry = compose_scene(REPO_ROOT / "assets" / "scenes" / "apartment.xml", RobotSpec()).robot.geometry
    assert geometry.footprint.is_circle
    assert geometry.footprint.radius_m == geometry.footprint_radius_m  # the bumper's corner, as before


def test_carrier_outline_holds_its_chassis() -> None:
    spec = RobotSpec(
        file=REPO_ROOT / "assets" / "robots" / "carrier.xml",
        base="carrier",
        left_wheel="wheel_l",
        right_wheel="wheel_r",
        left_actuator="drive_l",
        right_actuator="drive_r",
    )
    geometry = compose_scene(REPO_ROOT / "assets" / "scenes" / "warehouse.xml", spec).robot.geometry
    footprint = geometry.footprint
    assert not footprint.is_circle
    assert footprint.inscribed_radius_m == pytest.approx(0.22)  # the chassis' side
    assert footprint.circumscribed_radius_m == pytest.approx(geometry.footprint_radius_m)


def test_given_footprint_replaces_the_outline_and_is_padded(tmp_path: Path) -> None:
    xml = two_wheeler("<geom type='cylinder' size='0.18 0.04' pos='0 0 0.08' mass='2'/>")
    scene, spec = small_robot(tmp_path, xml, footprint=tuple(map(tuple, JACKAL)), footprint_padding_m=0.01)
    footprint = compose_scene(scene, spec).robot.geometry.footprint
    expected = [(0.264, 0.225), (-0.264, 0.225), (-0.264, -0.225), (0.264, -0.225)]
    assert np.allclose(footprint.points_m, expected)


def test_radii_follow_nav2_min_and_max_distances() -> None:
    rectangle = Footprint.polygon(JACKAL)
    assert rectangle.inscribed_radius_m == pytest.approx(0.215)
    assert rectangle.circumscribed_radius_m == pytest.approx(math.hypot(0.254, 0.215))
    # an off-centre triangle: the nearest point is on an edge, the farthest a vertex
    triangle = Footprint.polygon([[1.0, 0.0], [-0.5, 1.0], [-0.5, -1.0]])
    assert triangle.inscribed_radius_m == pytest.approx(0.5)
    assert triangle.circumscribed_radius_m == pytest.approx(math.hypot(0.5, 1.0))
    circle = Footprint.circle(0.3)
    assert circle.inscribed_radius_m == circle.circumscribed_radius_m == 0.3
    assert len(circle.vertices_m()) == CIRCLE_VERTICES


def test_padding_moves_each_coordinate_by_its_sign() -> None:
    """Nav2's padFootprint: x and y each move outward by the padding; a zero coordinate
    stays; a negative padding shrinks."""
    diamond = Footprint.polygon([[0.4, 0.0], [0.0, 0.3], [-0.4, 0.0], [0.0, -0.3]])
    assert np.allclose(diamond.padded(0.05).points_m, [(0.45, 0.0), (0.0, 0.35), (-0.45, 0.0), (0.0, -0.35)])
    rectangle = Footprint.polygon(JACKAL).padded(-0.015)
    assert rectangle.inscribed_radius_m == pytest.approx(0.2)
    assert Footprint.circle(0.2).padded(0.05).radius_m == pytest.approx(0.25)
    assert Footprint.polygon(JACKAL).padded(0.0) == Footprint.polygon(JACKAL)


def test_pose_transform_rotates_then_translates() -> None:
    square = Footprint.polygon([[0.1, 0.1], [-0.1, 0.1], [-0.1, -0.1], [0.1, -0.1]])
    world = square.at_pose(2.0, 3.0, math.pi / 2)
    assert world[0] == pytest.approx((1.9, 3.1))


@pytest.mark.parametrize(
    ("points", "problem"),
    [
        ([[0.2, 0.1], [-0.2, 0.1]], "at least 3 points"),
        ([[0.2, 0.2], [-0.2, -0.2], [0.2, -0.2], [-0.2, 0.2]], "not a simple polygon"),  # a bow tie
        ([[0.2, 0.2], [0.2, 0.2], [-0.2, 0.0]], "not a simple polygon"),  # a repeated point
        ([[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]], "origin"),  # the origin outside
        ([[0.0, 0.0], [0.2, 0.0], [0.0, 0.2]], "origin"),  # the origin on a vertex
        ([[0.2, "x"], [-0.2, 0.1], [0.0, -0.2]], "two finite numbers"),
    ],
)
def test_bad_footprint_is_one_error_naming_the_key(points: list, problem: str) -> None:
    with pytest.raises(FootprintError) as raised:
        Footprint.polygon(points)
    message = str(raised.value)
    assert message.startswith("footprint") and problem in message and "\n" not in message


def test_padding_that_loses_the_origin_names_the_padding_key() -> None:
    with pytest.raises(FootprintError, match=r"^footprint_padding_m: .*origin"):
        # a base long ahead of its axle: shrunk by 0.15 m, its rear edge passes the origin
        Footprint.polygon([[0.5, 0.2], [-0.1, 0.2], [-0.1, -0.2], [0.5, -0.2]]).padded(-0.15)


@pytest.mark.parametrize(
    ("robot", "key", "problem"),
    [
        ("{footprint: [[0.2, 0.1], [-0.2, 0.1]]}", "robot.footprint", "at least 3 points"),
        ("{footprint: [[0.2, 0.2], [-0.2, -0.2], [0.2, -0.2], [-0.2, 0.2]]}", "robot.footprint", "simple"),
        ("{footprint: [[1, 1], [2, 1], [2, 2]]}", "robot.footprint", "origin"),
        ("{footprint: 3}", "robot.footprint", "x, y in metres"),
        ("{footprint: [[0.2, 0.1, 0.0], [-0.2, 0.1], [0.0, -0.2]]}", "robot.footprint", "x, y in metres"),
        ("{footprint_padding: big}", "robot.footprint_padding", "expected a number"),
    ],
)
def test_scenario_footprint_errors_name_the_key(tmp_path: Path, robot: str, key: str, problem: str) -> None:
    path = tmp_path / "case.yaml"
    scene = REPO_ROOT / "assets" / "scenes" / "apartment.xml"
    path.write_text(f"scene: {scene}\nstart: [1, 2, 0]\ngoal: [3, 4]\nrobot: {robot}\n")
    with pytest.raises(ScenarioError) as raised:
        load_scenario(path)
    message = str(raised.value)
    assert f"'{key}'" in message and problem in message and "\n" not in message
    assert message.count("robot.footprint") == 1  # the key once, not repeated in the problem


def test_scenario_reads_footprint_and_padding(tmp_path: Path) -> None:
    path = tmp_path / "case.yaml"
    scene = REPO_ROOT / "assets" / "scenes" / "apartment.xml"
    path.write_text(
        f"scene: {scene}\nstart: [1, 2, 0]\ngoal: [3, 4]\n"
        "robot: {footprint: [[0.25, 0.2], [-0.25, 0.2], [-0.25, -0.2], [0.25, -0.2]],\n"
        "        footprint_padding: 0.02}\n"
    )
    spec = load_scenario(path).world.robot
    assert spec.footprint == ((0.25, 0.2), (-0.25, 0.2), (-0.25, -0.2), (0.25, -0.2))
    assert spec.footprint_padding_m == 0.02


def test_outline_that_leaves_the_origin_outside_asks_for_the_footprint() -> None:
    ahead = GeomOutline(np.array([[0.1, -0.1], [0.5, -0.1], [0.5, 0.1], [0.1, 0.1]]), round_on_axis=False)
    with pytest.raises(FootprintError, match=r"^footprint: the outline .* give the footprint$"):
        outline_footprint([ahead])


def test_footprint_is_a_polygon_or_a_circle() -> None:
    with pytest.raises(FootprintError, match="one of them"):
        Footprint()
    with pytest.raises(FootprintError, match="one of them"):
        Footprint(points_m=((0.1, 0.1), (-0.1, 0.1), (0.0, -0.1)), radius_m=0.2)
    with pytest.raises(FootprintError, match="positive radius"):
        Footprint.circle(0.0)


def test_bundled_jackal_outline_is_its_rectangle() -> None:
    jackal = RobotSpec(file=REPO_ROOT / "assets" / "robots" / "jackal.xml")
    footprint = compose_scene(
        REPO_ROOT / "assets" / "scenes" / "apartment.xml", jackal
    ).robot.geometry.footprint
    corners = sorted((round(x, 6), round(y, 6)) for x, y in footprint.points_m)
    assert corners == [(-0.254, -0.215), (-0.254, 0.215), (0.254, -0.215), (0.254, 0.215)]
    assert footprint.inscribed_radius_m == pytest.approx(0.215)
    assert footprint.circumscribed_radius_m == pytest.approx(math.hypot(0.254, 0.215))
