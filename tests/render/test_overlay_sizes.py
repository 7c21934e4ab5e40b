"""What a video draws is sized to its frame and coloured as the figures are: the caption
a small strip of a 320 x 240 frame, unmapped boxes in the figures' orange, the people's
trails fading towards their oldest piece."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from robot_nav.render import map_view, overlays
from robot_nav.render.overlays import (
    CAPTION_MAX_HEIGHT_FRACTION,
    PEOPLE_TRAIL_LINE,
    PEOPLE_TRAIL_POINTS,
    caption,
    caption_layout,
    draw_people_trails,
    fading_alphas,
)
from robot_nav.report import colours
from robot_nav.report.palette import UNMAPPED_COLOUR, UNMAPPED_HEX
from robot_nav.report.people import PEOPLE_COLOUR

LINES = [
    "apartment_hidden_box_static",
    "t =  12.30 s   v = 0.48 m/s",
    "outcome: reached",
    "collisions: 1",
    "orange: not on the map, violet: trail",
    "red: lidar rays, yellow: cells seen as obstacles",
    "pink: the people's paths",
]


def _box_rows(frame: np.ndarray) -> int:
    """The rows of a white frame the caption's dark box covers (in its first column)."""
    return int(np.count_nonzero(frame[:, 0].sum(axis=1) == 0))


@pytest.mark.parametrize(("width", "height"), [(320, 240), (640, 480), (1280, 720), (160, 120)])
def test_the_caption_is_a_small_strip_of_any_frame(width: int, height: int) -> None:
    white = np.full((height, width, 3), 255, dtype=np.uint8)
    framed = caption(white, LINES)
    assert framed.shape == white.shape
    covered = _box_rows(framed)
    assert 0 < covered <= CAPTION_MAX_HEIGHT_FRACTION * height + 1
    assert np.count_nonzero(framed[:, :, 0] < 128) < 0.2 * width * height


def test_a_320_by_240_caption_keeps_the_first_lines_and_leaves_off_the_last() -> None:
    layout = caption_layout(240, len(LINES))
    assert 2 <= layout.lines < len(LINES)
    assert layout.height_px <= 0.2 * 240
    assert caption_layout(2000, 3).lines == 3


def test_one_colour_for_unmapped_boxes_in_figures_show_and_videos() -> None:
    assert colours.UNMAPPED_COLOUR == UNMAPPED_COLOUR
    assert "#" + "".join(f"{round(c * 255):02x}" for c in UNMAPPED_COLOUR) == UNMAPPED_HEX
    assert map_view.UNMAPPED_FILL == UNMAPPED_HEX
    assert overlays.RGBA_UNMAPPED[:3] == UNMAPPED_COLOUR
    assert overlays.RGBA_TRAIL[:3] != UNMAPPED_COLOUR
    pink = tuple(int(PEOPLE_COLOUR[i : i + 2], 16) / 255 for i in (1, 3, 5))
    assert np.allclose(PEOPLE_TRAIL_LINE.rgba[:3], pink, atol=0.01), "people: the figures' pink"


def test_fading_alphas_rise_from_the_oldest_piece_to_the_newest() -> None:
    alphas = fading_alphas(10, 0.8)
    assert len(alphas) == 10 and np.all(np.diff(alphas) > 0)
    assert alphas[-1] == pytest.approx(0.8) and alphas[0] < 0.1
    assert len(fading_alphas(0, 0.8)) == 0


def test_people_trails_draw_only_their_recent_part_fading_out() -> None:
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><geom size='1 1 .1' type='plane'/></worldbody></mujoco>"
    )
    scene = mujoco.MjvScene(model, maxgeom=1000)
    long_trail = np.column_stack([np.linspace(0.0, 10.0, 200), np.zeros(200)])
    short_trail = np.array([[0.0, 1.0], [1.0, 1.0], [2.0, 1.0]])
    draw_people_trails(scene, [long_trail, short_trail])
    assert scene.ngeom == (PEOPLE_TRAIL_POINTS - 1) + 2
    alphas = np.array([scene.geoms[i].rgba[3] for i in range(PEOPLE_TRAIL_POINTS - 1)])
    assert np.all(np.diff(alphas) > 0) and alphas[-1] == pytest.approx(PEOPLE_TRAIL_LINE.rgba[3], abs=1e-6)
    starts = [scene.geoms[i].pos[0] for i in range(PEOPLE_TRAIL_POINTS - 1)]
    assert min(starts) > 7.5, "only the newest part of a long trail is drawn"
