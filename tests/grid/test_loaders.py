from pathlib import Path

import numpy as np
import pytest

from robot_nav.errors import MapFormatError, OutOfBounds
from robot_nav.grid import (
    CellClass,
    load_array,
    load_image,
    load_movingai_map,
    load_movingai_scen,
    load_ros_map,
)
from robot_nav.grid.loaders import load_map

F, X, U = CellClass.FREE, CellClass.OCCUPIED, CellClass.UNKNOWN


def write_pgm(path: Path, pixels: list[list[int]], maxval: int = 255) -> None:
    height, width = len(pixels), len(pixels[0])
    header = f"P5\n# written by the test\n{width} {height}\n{maxval}\n".encode()
    path.write_bytes(header + bytes(v for row in pixels for v in row))


# image rows top to bottom; 0 black, 254 white, 205 grey (map_saver's values)
PIXELS = [
    [0, 254, 254, 205],
    [254, 254, 0, 205],
    [100, 254, 254, 254],
]


def test_ros_map_matches_hand_counted_cells(tmp_path: Path) -> None:
    write_pgm(tmp_path / "tiny.pgm", PIXELS)
    (tmp_path / "tiny.yaml").write_text(
        "image: tiny.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    grid = load_ros_map(tmp_path / "tiny.yaml")
    # occ = 1 - p/255: 0 -> 1.0 occupied; 254 -> 0.004 free; 205 -> 0.196 unknown;
    # 100 -> 0.608 unknown. Grid row 0 is the image's bottom row.
    expected_bottom_up = np.array(
        [
            [U, F, F, F],
            [F, F, X, U],
            [X, F, F, U],
        ]
    )
    np.testing.assert_array_equal(grid.cells, expected_bottom_up)
    assert grid.spec.resolution_m == 0.5
    assert grid.spec.world_to_cell(-1.0, 2.0) == (0, 0)  # origin is the lower-left pixel
    assert grid.spec.world_to_cell(-1.0 + 0.5 * 2.1, 2.0 + 0.5 * 1.1) == (1, 2)  # the black pixel
    assert int(grid.occupied.sum()) == 2 and int((grid.cells == U).sum()) == 3


def test_ros_negate_and_thresholds(tmp_path: Path) -> None:
    write_pgm(tmp_path / "tiny.pgm", PIXELS)
    (tmp_path / "neg.yaml").write_text(
        "image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n"
        "occupied_thresh: 0.5\nfree_thresh: 0.3\n"
    )
    grid = load_ros_map(tmp_path / "neg.yaml")
    # negate: occ = p/255: 0 -> free, 254 -> occupied, 205 (0.80) occupied, 100 (0.39) unknown
    expected_bottom_up = np.array(
        [
            [U, X, X, X],
            [X, X, F, X],
            [F, X, X, X],
        ]
    )
    np.testing.assert_array_equal(grid.cells, expected_bottom_up)


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ("resolution: 1\norigin: [0, 0, 0]\n", "image"),
        ("image: tiny.pgm\norigin: [0, 0, 0]\n", "resolution"),
        ("image: tiny.pgm\nresolution: 1\norigin: [0, 0]\n", "origin"),
        ("image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n", "origin"),
        ("image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: scale\n", "mode"),
        ("image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0]\nfree_thresh: 0.9\n", "free_thresh"),
        ("image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0]\ncolour: 3\n", "colour"),
        ("image: missing.pgm\nresolution: 1\norigin: [0, 0, 0]\n", "image"),
    ],
)
def test_bad_ros_yaml_names_file_and_key(tmp_path: Path, text: str, key: str) -> None:
    write_pgm(tmp_path / "tiny.pgm", PIXELS)
    (tmp_path / "bad.yaml").write_text(text)
    with pytest.raises(MapFormatError, match=rf"bad\.yaml.*'{key}'"):
        load_ros_map(tmp_path / "bad.yaml")


def test_truncated_pgm_raises(tmp_path: Path) -> None:
    (tmp_path / "short.pgm").write_bytes(b"P5\n4 4\n255\n\x00\x00")
    (tmp_path / "m.yaml").write_text("image: short.pgm\nresolution: 1\norigin: [0, 0, 0]\n")
    with pytest.raises(MapFormatError, match="short.pgm.*truncated"):
        load_ros_map(tmp_path / "m.yaml")


MOVINGAI = "type octile\nheight 3\nwidth 4\nmap\n.@..\n..T.\nG.S.\n"


def test_movingai_map_flips_rows_and_scen_converts_cells(tmp_path: Path) -> None:
    (tmp_path / "m.map").write_text(MOVINGAI)
    grid = load_movingai_map(tmp_path / "m.map")
    assert grid.spec.shape == (3, 4)
    # file row 0 ".@.." is the top, i.e. grid row 2
    assert grid.cells[2, 1] == X and grid.cells[1, 2] == X and grid.occupied.sum() == 2
    (tmp_path / "m.map.scen").write_text("version 1\n0\tm.map\t4\t3\t0\t0\t3\t2\t3.41421356\n")
    (problem,) = load_movingai_scen(tmp_path / "m.map.scen", grid)
    assert problem.start_cell == (2, 0) and problem.goal_cell == (0, 3)
    assert problem.optimal_length == pytest.approx(3.41421356)
    loaded = load_map(tmp_path / "m.map")
    assert loaded.point_to_cell(3, 2) == (0, 3)
    with pytest.raises(OutOfBounds):
        loaded.point_to_cell(4, 0)


@pytest.mark.parametrize(
    ("text", "line"),
    [
        ("type octile\nheight 3\nwidth 4\nmap\n.@..\n..X.\nG.S.\n", "line 6"),
        ("type octile\nheight 3\nwidth 4\nmap\n.@..\n..T\nG.S.\n", "line 6"),
        ("type octile\nheight three\nwidth 4\nmap\n", "line 2"),
        ("type octile\nheight 3\nwidth 4\nmap\n.@..\n", "only 1"),
        ("type octile\nheight 3\nmap\n", "line 3"),
    ],
)
def test_bad_movingai_maps_name_the_line(tmp_path: Path, text: str, line: str) -> None:
    (tmp_path / "bad.map").write_text(text)
    with pytest.raises(MapFormatError, match=rf"bad\.map.*{line}"):
        load_movingai_map(tmp_path / "bad.map")


def test_bad_scen_names_the_line(tmp_path: Path) -> None:
    (tmp_path / "m.map").write_text(MOVINGAI)
    grid = load_movingai_map(tmp_path / "m.map")
    (tmp_path / "bad.scen").write_text("version 1\n0\tm.map\t4\t3\t0\t0\t3\t2\t3.4\n0\tm.map\t4\t3\t0\t0\n")
    with pytest.raises(MapFormatError, match=r"bad\.scen: line 3"):
        load_movingai_scen(tmp_path / "bad.scen", grid)
    (tmp_path / "wrong.scen").write_text("version 1\n0\tm.map\t5\t3\t0\t0\t3\t2\t3.4\n")
    with pytest.raises(MapFormatError, match="line 2.*5 x 3"):
        load_movingai_scen(tmp_path / "wrong.scen", grid)


def test_array_and_image_loaders(tmp_path: Path) -> None:
    values = np.array([[0, 1, -1], [0, 0, 100]])
    np.save(tmp_path / "a.npy", values)
    grid = load_array(tmp_path / "a.npy", resolution_m=0.25)
    np.testing.assert_array_equal(grid.cells, [[F, X, U], [F, F, X]])
    assert load_array(values.astype(bool)).occupied.sum() == 3
    with pytest.raises(MapFormatError, match="2-D"):
        load_array(np.zeros(3))
    with pytest.raises(MapFormatError, match="NaN"):
        load_array(np.array([[0.0, np.nan]]))
    import imageio.v3 as iio

    iio.imwrite(tmp_path / "m.png", np.array([[0, 255], [255, 255]], dtype=np.uint8))
    image_grid = load_image(tmp_path / "m.png")
    assert image_grid.cells[1, 0] == X and image_grid.occupied.sum() == 1  # top-left pixel
    with pytest.raises(MapFormatError, match="unknown map format"):
        load_map(tmp_path / "m.txt")
    (tmp_path / "junk.png").write_text("not an image")
    with pytest.raises(MapFormatError, match="junk.png"):
        load_image(tmp_path / "junk.png")


def test_shared_maps_load(maps_dir: Path) -> None:
    willow = load_ros_map(maps_dir / "ros_maps" / "willow-2010-02-18-0.10.yaml")
    assert willow.spec.shape == (608, 566) and willow.spec.resolution_m == pytest.approx(0.1)
    berlin = load_movingai_map(maps_dir / "movingai" / "street" / "Berlin_0_512.map")  # CRLF
    assert berlin.spec.shape == (512, 512)
