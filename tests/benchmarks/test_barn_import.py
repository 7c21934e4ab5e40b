"""BARN's worlds read from a checkout of the-barn-challenge (a hand-made one here: Gazebo
world files of cylinder models and a path file), written as MJCF scenes of cylinders on
the lattice, on the map or off it, and the ``robot-nav import-barn`` command."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from robot_nav.benchmarks.barn import CYLINDER_RADIUS_M, BarnWorld, lattice_points_m, load_worlds
from robot_nav.benchmarks.barn_import import PATHS_FOLDER, WORLDS_FOLDER, read_checkout, read_world
from robot_nav.benchmarks.barn_scene import barn_scene_xml, write_barn_scene
from robot_nav.cli import main
from robot_nav.errors import MapFormatError
from robot_nav.grid.rasterize import UNMAPPED_GROUP, HeightBand, RasterParams, rasterize_model

CYLINDER_MODEL = """<model name='unit_cylinder_{n}'><static>1</static>
<pose frame=''>{x:.6f} {y:.6f} 0 0 0 0</pose><link name='link'><collision name='collision'>
<geometry><cylinder><radius>{radius}</radius><length>1</length></cylinder></geometry></collision>
</link></model>"""


def gazebo_world(points: list[tuple[float, float]], radius: str = "0.075000") -> str:
    """A Gazebo world file with a ground plane, a cylinder at each point, and a state
    section that repeats the models' poses (as BARN's files do)."""
    models = "".join(CYLINDER_MODEL.format(n=n, x=x, y=y, radius=radius) for n, (x, y) in enumerate(points))
    state = "".join(f"<model name='unit_cylinder_{n}'><pose>9 9 0 0 0 0</pose></model>" for n in range(2))
    ground = "<model name='ground_plane'><static>1</static><link name='link'/></model>"
    return f"<sdf version='1.6'><world name='default'>{ground}{models}<state>{state}</state></world></sdf>"


def checkout(folder: Path, worlds: dict[int, list[tuple[float, float]]]) -> Path:
    """A hand-made checkout holding ``worlds`` (number -> cylinder points) and a path for each."""
    (folder / PATHS_FOLDER).mkdir(parents=True)
    for index, points in worlds.items():
        (folder / WORLDS_FOLDER / f"world_{index}.world").write_text(gazebo_world(points))
        np.save(folder / PATHS_FOLDER / f"path_{index}.npy", np.array([[15, 0], [15, 29]]))
    return folder


POINTS = [(-4.425, 0.075), (-0.075, 0.075), (-2.325, 6.075)]
"""Lattice points (row 0, columns 0 and 29; row 40, column 14)."""


def test_a_world_file_becomes_its_lattice_and_path(tmp_path: Path) -> None:
    world = read_world(checkout(tmp_path, {3: POINTS}), 3)
    assert world.index == 3
    assert sorted(zip(*np.nonzero(world.occupied), strict=True)) == [(0, 0), (0, 29), (40, 14)]
    assert world.path_cells.tolist() == [[15, 0], [15, 29]]
    # BARN's length: start, the path's points at (0.15 px - 4.575, 0.15 py + 5.075), goal
    points = np.array([[-2.25, 3.0], [-2.325, 5.075], [-2.325, 9.425], [-2.25, 13.0]])
    assert world.optimal_path_m() == pytest.approx(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def test_a_bad_checkout_is_one_error_naming_the_file(tmp_path: Path) -> None:
    with pytest.raises(MapFormatError, match="expected a checkout of https://github.com/Daffan"):
        read_checkout(tmp_path, [0])
    folder = checkout(tmp_path / "off", {0: [(-4.4, 0.075)]})
    with pytest.raises(MapFormatError, match=r"world_0.world: a cylinder at \(-4.4000, 0.0750\) is off"):
        read_world(folder, 0)
    (folder / WORLDS_FOLDER / "world_1.world").write_text(gazebo_world(POINTS, radius="0.1"))
    with pytest.raises(MapFormatError, match="radius 0.1, not 0.075"):
        read_world(folder, 1)


def test_a_scene_is_barns_cylinders_on_the_map_or_off_it() -> None:
    world = load_worlds()[0]
    for mapped in (True, False):
        model = mujoco.MjModel.from_xml_string(barn_scene_xml(world, mapped))
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        cylinders = np.flatnonzero(model.geom_type == mujoco.mjtGeom.mjGEOM_CYLINDER)
        assert len(cylinders) == world.occupied.sum()
        assert np.allclose(model.geom_size[cylinders, 0], CYLINDER_RADIUS_M)
        assert np.allclose(data.geom_xpos[cylinders, :2], world.cylinder_centres_m())
        assert (model.geom_group[cylinders] == (0 if mapped else UNMAPPED_GROUP)).all()
        grid = rasterize_model(model, data, HeightBand(0.02, 0.3), (), RasterParams(0.05, 0.5, 1))
        xs, ys = world.cylinder_centres_m().T
        cells = [grid.spec.world_to_cell(x, y) for x, y in zip(xs, ys, strict=True)]
        assert all(grid.occupied[cell] == mapped for cell in cells)
        assert grid.spec.world_to_cell(-2.25, 13.0)  # the floor reaches past the goal
        assert not grid.occupied[grid.spec.world_to_cell(-2.25, 13.0)]


def test_import_barn_writes_scenes_and_the_compact_file(tmp_path: Path, capsys) -> None:
    folder = checkout(tmp_path / "checkout", {0: POINTS, 1: POINTS[:2], 2: POINTS[1:]})
    out = tmp_path / "out"
    assert main(["import-barn", str(folder), "--out", str(out), "--worlds", "0,2", "--lidar"]) == 0
    assert "2 BARN worlds (5 cylinders, off the map)" in capsys.readouterr().out
    assert sorted(p.name for p in out.iterdir()) == ["barn_worlds.npz", "world_000.xml", "world_002.xml"]
    assert f'group="{UNMAPPED_GROUP}"' in (out / "world_002.xml").read_text()
    back = load_worlds(out / "barn_worlds.npz")
    assert [w.index for w in back] == [0, 2]
    assert back[0].occupied.sum() == 3 and back[1].path_cells.tolist() == [[15, 0], [15, 29]]
    assert main(["import-barn", str(tmp_path / "none"), "--out", str(out)]) == 2
    assert "expected a checkout of" in capsys.readouterr().err


def test_a_written_scene_compiles(tmp_path: Path) -> None:
    occupied = np.zeros((64, 30), dtype=bool)
    occupied[0, :] = True
    path = write_barn_scene(BarnWorld(5, occupied), tmp_path / "sub" / "w.xml")
    model = mujoco.MjModel.from_xml_path(str(path))
    assert int((model.geom_type == mujoco.mjtGeom.mjGEOM_CYLINDER).sum()) == 30
    assert lattice_points_m(np.array([0]), np.array([29]))[0] == pytest.approx([-0.075, 0.075])
