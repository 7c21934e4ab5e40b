"""``robot-nav import-map --unmapped``: the walls in geom group 3, so the lidar sees them
and the robot hits them, but they are never on the map (as a sweep's unmapped boxes)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from robot_nav.cli import main
from robot_nav.grid.rasterize import UNMAPPED_GROUP, HeightBand, RasterParams, rasterize_model

BAND = HeightBand(0.01, 0.19)

# a 6 x 5 room at 0.5 m cells, top row first: walls all round, one free cell wide inside
PIXELS = [
    [0, 0, 0, 0, 0, 0],
    [0, 254, 254, 254, 254, 0],
    [0, 254, 254, 254, 254, 0],
    [0, 254, 254, 254, 254, 0],
    [0, 0, 0, 0, 0, 0],
]


def _write_map(folder: Path) -> Path:
    header = f"P5\n{len(PIXELS[0])} {len(PIXELS)}\n255\n".encode()
    (folder / "room.pgm").write_bytes(header + bytes(v for row in PIXELS for v in row))
    path = folder / "room.yaml"
    path.write_text("image: room.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n")
    return path


def _imported(tmp_path: Path, *flags: str) -> tuple[mujoco.MjModel, mujoco.MjData, str]:
    out = tmp_path / f"world{len(flags)}.xml"
    assert main(["import-map", str(_write_map(tmp_path)), "--out", str(out), *flags]) == 0
    model = mujoco.MjModel.from_xml_path(str(out))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data, out.read_text()


def _walls(model: mujoco.MjModel) -> list[int]:
    return [g for g in range(model.ngeom) if int(model.geom_type[g]) == mujoco.mjtGeom.mjGEOM_BOX]


def test_unmapped_walls_are_hit_and_seen_but_never_mapped(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    params = RasterParams(resolution_m=0.1, supersample=1)
    mapped, mapped_data, _ = _imported(tmp_path)
    model, data, xml = _imported(tmp_path, "--unmapped")
    assert capsys.readouterr().out.strip().endswith(", unmapped: seen by the lidar, never on the map")
    walls = _walls(model)
    assert len(walls) == len(_walls(mapped)) > 0
    assert all(int(model.geom_group[g]) == UNMAPPED_GROUP for g in walls)
    assert all(int(model.geom_contype[g]) == 1 and int(model.geom_conaffinity[g]) == 1 for g in walls)
    assert f"geom group {UNMAPPED_GROUP}: seen by the lidar, never mapped" in xml
    assert rasterize_model(mapped, mapped_data, BAND, params=params).occupied.any()
    assert not rasterize_model(model, data, BAND, params=params).occupied.any()
    # a ray from inside the room, as the lidar casts it (every geom group), meets the east wall
    geom = np.array([-1], dtype=np.int32)
    start, east = np.array([1.5, 1.25, 0.1]), np.array([1.0, 0.0, 0.0])
    distance_m = mujoco.mj_ray(model, data, start, east, None, 1, -1, geom)
    assert geom[0] in walls and distance_m == pytest.approx(1.0)
