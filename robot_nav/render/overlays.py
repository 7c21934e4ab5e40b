"""What a video draws over the simulated scene: the plan, the trail, the start and the goal
(discs and posts), collisions, hidden-obstacle halos, lidar rays and marked cells, and the
caption written into the frame's corner.

Overlays are decor geoms added to a :class:`mujoco.MjvScene` after ``update_scene``; they
never touch the model or the simulation. Lengths are metres, line widths pixels.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from robot_nav.report.palette import people_rgba, unmapped_rgba

if TYPE_CHECKING:
    from robot_nav.sensors.lidar import LidarScan

Rgba = tuple[float, float, float, float]

_RGBA_GRID_PATH: Rgba = (0.1, 0.35, 1.0, 1.0)
_RGBA_SMOOTH_PATH: Rgba = (0.0, 1.0, 1.0, 1.0)
RGBA_TRAIL: Rgba = (0.6, 0.0, 0.9, 1.0)
"""The robot's trail (violet: the orange is the unmapped boxes', pink the people's)."""
_RGBA_GOAL: Rgba = (0.0, 1.0, 0.3, 1.0)
_RGBA_START: Rgba = (0.25, 0.25, 1.0, 1.0)
_RGBA_COLLISION: Rgba = (1.0, 0.0, 0.0, 0.9)
RGBA_UNMAPPED: Rgba = unmapped_rgba(0.45)
"""The halo of an obstacle hidden from the map, in the figures' orange."""
_RGBA_SCAN: Rgba = (1.0, 0.15, 0.15, 0.5)
_RGBA_MARKED: Rgba = (1.0, 0.9, 0.0, 0.9)
OVERLAY_EMISSION = 0.7
"""Overlays glow so their colours read the same under any lighting (cyan path being
followed, blue start and first grid path, violet trail, pink people's trails, green goal, red collisions and
lidar rays, yellow cells the obstacle layer marked, obstacles hidden from the map in the
orange every figure gives them, :data:`robot_nav.report.colours.UNMAPPED_COLOUR`)."""


@dataclass(frozen=True)
class LineStyle:
    """How a polyline is drawn: at height ``z_m``, ``width_px`` pixels wide, in ``rgba``."""

    z_m: float
    width_px: float
    rgba: Rgba


GRID_PATH_LINE = LineStyle(z_m=0.012, width_px=2.0, rgba=_RGBA_GRID_PATH)
"""The grid planner's path (blue, thin, lowest)."""
SMOOTH_PATH_LINE = LineStyle(z_m=0.02, width_px=4.0, rgba=_RGBA_SMOOTH_PATH)
"""The path being followed (cyan, widest)."""
TRAIL_LINE = LineStyle(z_m=0.03, width_px=3.0, rgba=RGBA_TRAIL)
"""Where the robot has been (violet, on top)."""
PEOPLE_TRAIL_LINE = LineStyle(z_m=0.025, width_px=2.0, rgba=people_rgba(0.8))
"""The paths the people and moving boxes have walked: each their last
:data:`PEOPLE_TRAIL_POINTS` positions, fading out towards the oldest."""
PEOPLE_TRAIL_POINTS = 40
"""The positions of a person's trail drawn (at 20 frames a second: the last 2 s)."""
PEOPLE_TRAIL_MIN_ALPHA = 0.05
"""The opacity of the oldest drawn piece of a person's trail (the newest is the line's)."""
MAX_POLYLINE_SEGMENTS = 30
"""A path or trail is decimated to at most this many segments."""

MARKER_POST_M = 3.0
"""Height of the start's and the goal's posts: above the walls, so the overview shows
both even inside a closed room."""
MARKER_POST_RADIUS_M = 0.03
START_DISC_RADIUS_M = 0.3
START_DISC_HALF_HEIGHT_M = 0.006
"""The start's disc lies on the floor (its centre this high); the goal's disc is as wide
as the goal tolerance."""
GOAL_DISC_HALF_HEIGHT_M = 0.01
COLLISION_MARK_RADIUS_M = 0.12
COLLISION_MARK_Z_M = 0.35
"""A collision is a red sphere this high over the contact point."""
HIDDEN_HALO_SCALE = 0.8
HIDDEN_HALO_MARGIN_M = 0.05
"""A hidden obstacle's halo is a box of half-size ``rbound * scale + margin`` per axis."""

MAX_DRAWN_RAYS = 120
"""Lidar rays drawn per frame (every k-th ray of a denser scan)."""
MAX_DRAWN_MARKS = 600
"""Marked cells drawn per frame (every k-th of more)."""
MARKS_Z_M = 0.2
"""Rays and marked cells (cubes) are drawn this high: about the bundled scanner's plane."""
SCAN_RAY_WIDTH_PX = 1.0

CAPTION_FONT_FRACTION = 1 / 30
"""The caption's font is this share of the frame's height (within the bounds below)."""
CAPTION_FONT_PX = (7, 13)
"""The smallest and largest caption font, pixels."""
CAPTION_MAX_HEIGHT_FRACTION = 0.2
"""The caption's box is at most this share of the frame's height: the lines that do not
fit are left off, the last first (callers list the most important lines first)."""
CAPTION_MARGIN_X_PX = 4
CAPTION_MARGIN_Y_PX = 2
"""The caption's text starts this far into its box, which is as much wider and taller."""
CAPTION_BOX_RGB = (0, 0, 0)
CAPTION_TEXT_RGB = (255, 255, 255)


def _add_geom(scene: mujoco.MjvScene, geom_type: int, size, pos, rgba, mat=None) -> None:
    if scene.ngeom >= scene.maxgeom:
        return
    geom = scene.geoms[scene.ngeom]
    mujoco.mjv_initGeom(
        geom,
        geom_type,
        np.asarray(size, float),
        np.asarray(pos, float),
        np.eye(3).ravel() if mat is None else np.asarray(mat, float).ravel(),
        np.asarray(rgba, np.float32),
    )
    geom.emission = OVERLAY_EMISSION
    geom.category = mujoco.mjtCatBit.mjCAT_DECOR
    scene.ngeom += 1


def _add_polyline(
    scene: mujoco.MjvScene,
    points_xy: np.ndarray,
    z_m: float,
    width_px: float,
    rgba,
    max_segments: int = MAX_POLYLINE_SEGMENTS,
) -> None:
    """Draw a polyline as GL lines ``width_px`` pixels wide (cheap even on a software
    renderer), decimated to at most ``max_segments`` segments."""
    if len(points_xy) < 2:
        return
    step = max(1, math.ceil((len(points_xy) - 1) / max_segments))
    points = (
        points_xy[::step]
        if (len(points_xy) - 1) % step == 0
        else np.vstack([points_xy[::step], points_xy[-1:]])
    )
    for begin, end in itertools.pairwise(points):
        if scene.ngeom >= scene.maxgeom:
            return
        if np.allclose(begin, end):
            continue
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(
            geom,
            mujoco.mjtGeom.mjGEOM_LINE,
            np.zeros(3),
            np.zeros(3),
            np.eye(3).ravel(),
            np.asarray(rgba, np.float32),
        )
        mujoco.mjv_connector(
            geom,
            mujoco.mjtGeom.mjGEOM_LINE,
            width_px,
            np.array([begin[0], begin[1], z_m]),
            np.array([end[0], end[1], z_m]),
        )
        geom.emission = OVERLAY_EMISSION
        geom.category = mujoco.mjtCatBit.mjCAT_DECOR
        scene.ngeom += 1


def _add_styled_polyline(scene: mujoco.MjvScene, points_xy: np.ndarray, style: LineStyle) -> None:
    _add_polyline(scene, points_xy, style.z_m, style.width_px, style.rgba)


def _add_post(scene: mujoco.MjvScene, x_m: float, y_m: float, rgba: Rgba) -> None:
    """A thin vertical post :data:`MARKER_POST_M` tall standing on (x_m, y_m)."""
    _add_geom(
        scene,
        mujoco.mjtGeom.mjGEOM_CYLINDER,
        [MARKER_POST_RADIUS_M, MARKER_POST_M / 2.0, 0],
        [x_m, y_m, MARKER_POST_M / 2.0],
        rgba,
    )


@dataclass(frozen=True)
class Overlay:
    """What is drawn into the scene besides the model itself."""

    grid_path_m: np.ndarray
    smooth_path_m: np.ndarray
    goal_xy_m: tuple[float, float]
    goal_tolerance_m: float
    hidden_geoms: tuple[int, ...]
    start_xy_m: tuple[float, float] | None = None


def fading_alphas(pieces: int, newest_alpha: float) -> np.ndarray:
    """The opacity of each of ``pieces`` pieces of a trail, oldest first: rising evenly
    from :data:`PEOPLE_TRAIL_MIN_ALPHA` to ``newest_alpha``."""
    if pieces <= 0:
        return np.zeros(0)
    if pieces == 1:
        return np.array([newest_alpha])
    return np.linspace(PEOPLE_TRAIL_MIN_ALPHA, newest_alpha, pieces)


def draw_people_trails(scene: mujoco.MjvScene, trails_m: list[np.ndarray]) -> None:
    """Add the paths the people walked (one (N, 2) polyline each) to ``scene``: each
    one's last :data:`PEOPLE_TRAIL_POINTS` positions, every piece fainter than the next
    (:func:`fading_alphas`), so a still shows where each went last, not a tangle."""
    style = PEOPLE_TRAIL_LINE
    for trail in trails_m:
        recent = np.asarray(trail, dtype=np.float64)[-PEOPLE_TRAIL_POINTS:]
        pieces = max(0, len(recent) - 1)
        for index, alpha in enumerate(fading_alphas(pieces, style.rgba[3])):
            rgba = (*style.rgba[:3], float(alpha))
            _add_polyline(scene, recent[index : index + 2], style.z_m, style.width_px, rgba, max_segments=1)


def draw_overlay(
    scene: mujoco.MjvScene,
    model: mujoco.MjModel,
    data: mujoco.MjData,
    overlay: Overlay,
    trail_m: np.ndarray,
    collisions_xy: list[tuple[float, float]],
) -> None:
    """Add the plan, trail, start (a blue disc and post), goal (a green disc and post),
    collision markers and hidden-obstacle halos to ``scene``."""
    if overlay.start_xy_m is not None:
        x_m, y_m = overlay.start_xy_m
        _add_geom(
            scene,
            mujoco.mjtGeom.mjGEOM_CYLINDER,
            [START_DISC_RADIUS_M, START_DISC_HALF_HEIGHT_M, 0],
            [x_m, y_m, START_DISC_HALF_HEIGHT_M],
            _RGBA_START,
        )
        _add_post(scene, x_m, y_m, _RGBA_START)
    _add_styled_polyline(scene, overlay.grid_path_m, GRID_PATH_LINE)
    _add_styled_polyline(scene, overlay.smooth_path_m, SMOOTH_PATH_LINE)
    _add_styled_polyline(scene, trail_m, TRAIL_LINE)
    goal_x_m, goal_y_m = overlay.goal_xy_m
    _add_geom(
        scene,
        mujoco.mjtGeom.mjGEOM_CYLINDER,
        [overlay.goal_tolerance_m, GOAL_DISC_HALF_HEIGHT_M, 0],
        [goal_x_m, goal_y_m, GOAL_DISC_HALF_HEIGHT_M],
        _RGBA_GOAL,
    )
    _add_post(scene, goal_x_m, goal_y_m, _RGBA_GOAL)
    for x_m, y_m in collisions_xy:
        _add_geom(
            scene,
            mujoco.mjtGeom.mjGEOM_SPHERE,
            [COLLISION_MARK_RADIUS_M, 0, 0],
            [x_m, y_m, COLLISION_MARK_Z_M],
            _RGBA_COLLISION,
        )
    for geom_id in overlay.hidden_geoms:
        half = np.asarray(model.geom_rbound[geom_id]) * np.ones(3) * HIDDEN_HALO_SCALE + HIDDEN_HALO_MARGIN_M
        _add_geom(
            scene,
            mujoco.mjtGeom.mjGEOM_BOX,
            half,
            data.geom_xpos[geom_id],
            RGBA_UNMAPPED,
            data.geom_xmat[geom_id],
        )


def draw_sensing(
    scene: mujoco.MjvScene, scan: LidarScan | None, marked_xy_m: np.ndarray, cell_m: float
) -> None:
    """Add the latest scan (a ray from the sensor to each return) and the obstacle layer's
    marked cells (small cubes at :data:`MARKS_Z_M`) to ``scene``."""
    if scan is not None and len(scan.ranges_m):
        step = max(1, math.ceil(len(scan.ranges_m) / MAX_DRAWN_RAYS))
        for angle, distance in zip(scan.angles_rad[::step], scan.ranges_m[::step], strict=True):
            if not math.isfinite(distance):
                continue
            end = np.array([scan.x_m + distance * math.cos(angle), scan.y_m + distance * math.sin(angle)])
            _add_polyline(
                scene, np.array([[scan.x_m, scan.y_m], end]), MARKS_Z_M, SCAN_RAY_WIDTH_PX, _RGBA_SCAN
            )
    step = max(1, math.ceil(len(marked_xy_m) / MAX_DRAWN_MARKS))
    for x_m, y_m in marked_xy_m[::step]:
        _add_geom(
            scene,
            mujoco.mjtGeom.mjGEOM_BOX,
            [cell_m / 2.0] * 3,
            [x_m, y_m, MARKS_Z_M],
            _RGBA_MARKED,
        )


@dataclass(frozen=True)
class CaptionLayout:
    """How a caption fits a frame: its font size and line height (pixels) and how many
    of its lines are shown."""

    font_px: int
    line_height_px: int
    lines: int

    @property
    def height_px(self) -> int:
        """The caption box's height."""
        return self.line_height_px * self.lines + 2 * CAPTION_MARGIN_Y_PX


def caption_layout(frame_height_px: int, lines: int) -> CaptionLayout:
    """The caption of ``lines`` lines on a frame ``frame_height_px`` tall: a font of
    :data:`CAPTION_FONT_FRACTION` of the height (within :data:`CAPTION_FONT_PX`), and as
    many lines as fit in :data:`CAPTION_MAX_HEIGHT_FRACTION` of the height (at least one)."""
    low, high = CAPTION_FONT_PX
    font_px = int(min(high, max(low, round(frame_height_px * CAPTION_FONT_FRACTION))))
    line_height_px = font_px + 2
    room_px = frame_height_px * CAPTION_MAX_HEIGHT_FRACTION - 2 * CAPTION_MARGIN_Y_PX
    return CaptionLayout(font_px, line_height_px, max(1, min(lines, int(room_px // line_height_px))))


def caption(frame: np.ndarray, lines: list[str]) -> np.ndarray:
    """Write text lines into the top-left corner of an RGB frame, on a dark box sized to
    the frame (:func:`caption_layout`): the lines that do not fit are left off, the last
    first, and a line wider than the frame is cut."""
    from PIL import Image, ImageDraw, ImageFont

    image = Image.fromarray(frame)
    draw = ImageDraw.Draw(image)
    layout = caption_layout(image.height, len(lines))
    font = ImageFont.load_default(size=layout.font_px)
    shown = lines[: layout.lines]
    width = max(int(draw.textlength(line, font=font)) for line in shown) + 2 * CAPTION_MARGIN_X_PX
    draw.rectangle([0, 0, min(width, image.width - 1), layout.height_px], fill=CAPTION_BOX_RGB)
    for index, line in enumerate(shown):
        position = (CAPTION_MARGIN_X_PX, CAPTION_MARGIN_Y_PX + index * layout.line_height_px)
        draw.text(position, line, fill=CAPTION_TEXT_RGB, font=font)
    return np.asarray(image)
