"""Recording a run: the cameras, the step observer that decides when a frame is taken, and
what each frame shows (the scene, its overlays and a caption).

Frames are taken at fixed sim-time intervals (1 / fps), whatever the physics step; the
recorder only reads the simulation, so a recorded run gives the same result as an
unrecorded one. Frames are encoded on a separate thread (:mod:`robot_nav.render.encoding`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from robot_nav.errors import RenderError
from robot_nav.grid.rasterize import UNMAPPED_GROUP
from robot_nav.render.encoding import ClipFiles
from robot_nav.render.offscreen import make_renderer
from robot_nav.render.overlays import Overlay, caption, draw_overlay, draw_people_trails, draw_sensing
from robot_nav.render.video_params import VideoParams

if TYPE_CHECKING:
    from robot_nav.sim.first_plan import EpisodePlan
    from robot_nav.sim.observation import RunState


@dataclass(frozen=True)
class OverviewCameraPreset:
    """A fixed high camera framing the map: looking down at ``elevation_deg`` from
    ``azimuth_deg``, as far away as a ``fovy_deg`` view needs to fit the map with
    ``margin_factor`` to spare, plus ``extra_distance_m``."""

    fovy_deg: float = 45.0
    """The free camera's vertical field of view: MuJoCo's default ``visual/global/fovy``,
    which the bundled scenes keep."""
    margin_factor: float = 1.08
    """The framed half-height over the map's (1.08: 8 % spare)."""
    extra_distance_m: float = 1.0
    elevation_deg: float = -75.0
    azimuth_deg: float = 90.0
    lookat_z_m: float = 0.0


@dataclass(frozen=True)
class FollowCameraPreset:
    """A chase camera ``distance_m`` behind the robot, looking down at ``elevation_deg`` on a
    point ``lookat_z_m`` above the robot's base, along its heading."""

    distance_m: float = 2.2
    elevation_deg: float = -28.0
    lookat_z_m: float = 0.2


OVERVIEW_CAMERA = OverviewCameraPreset()
"""The ``overview`` camera (and the still's)."""
FOLLOW_CAMERA = FollowCameraPreset()
"""The ``follow`` camera."""


def overview_camera(
    extent: tuple[float, float, float, float], aspect: float, preset: OverviewCameraPreset = OVERVIEW_CAMERA
) -> mujoco.MjvCamera:
    """A fixed high camera framing the rectangle (x0, y0, x1, y1)."""
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    x0, y0, x1, y1 = extent
    camera.lookat[:] = [(x0 + x1) / 2.0, (y0 + y1) / 2.0, preset.lookat_z_m]
    fovy = math.radians(preset.fovy_deg)
    half_height = max((y1 - y0) / 2.0, (x1 - x0) / 2.0 / aspect) * preset.margin_factor
    camera.distance = half_height / math.tan(fovy / 2.0) + preset.extra_distance_m
    camera.elevation = preset.elevation_deg
    camera.azimuth = preset.azimuth_deg
    return camera


def follow_camera(
    x_m: float, y_m: float, yaw_rad: float, preset: FollowCameraPreset = FOLLOW_CAMERA
) -> mujoco.MjvCamera:
    """A chase camera behind and above the robot, looking along its heading."""
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = [x_m, y_m, preset.lookat_z_m]
    camera.distance = preset.distance_m
    camera.elevation = preset.elevation_deg
    camera.azimuth = math.degrees(yaw_rad)
    return camera


@dataclass(frozen=True)
class RecordingProgress:
    """How far a recording has got: ``frames`` taken so far, at ``sim_time_s`` of the run's
    ``time_limit_s`` (a run may end before its limit, so the frame total is not known
    until ``finished``, when the MP4 and the still are written)."""

    scenario: str
    frames: int
    sim_time_s: float
    time_limit_s: float
    finished: bool = False


ProgressCallback = Callable[[RecordingProgress], None]
"""Called after every frame a recorder takes and once when its files are written."""


class EpisodeView:
    """Pictures of an episode's current state through one off-screen renderer: the scene
    from the ``params`` camera(s), with the plan, the path being followed, the trail, the
    start, the goal, collisions, the lidar and the cells it marks drawn in, and a caption.
    Only reads the simulation. Raises RenderError when rendering cannot start."""

    def __init__(self, plan: EpisodePlan, params: VideoParams) -> None:
        self.params = params
        views = 2 if params.camera == "both" else 1
        self._view_width = params.width // views
        self._model = plan.scene.model
        self._renderer = make_renderer(self._model, self._view_width, params.height)
        self._option = mujoco.MjvOption()
        self._option.geomgroup[UNMAPPED_GROUP] = 1
        self.aim(plan)

    def aim(self, plan: EpisodePlan) -> None:
        """Show the episode of ``plan`` from now on (a plan in the same world: the
        renderer is kept). Raises RenderError for a plan in another world."""
        if plan.scene.model is not self._model:
            raise RenderError("an episode view shows the episodes of one world; make a new view")
        model, spec = self._model, plan.grid.spec
        self._extent = (
            spec.origin_x_m,
            spec.origin_y_m,
            spec.origin_x_m + spec.width_m,
            spec.origin_y_m + spec.height_m,
        )
        route = plan.route
        robot_bodies = plan.robot.body_ids
        hidden = tuple(
            g
            for g in range(model.ngeom)
            if int(model.geom_group[g]) == UNMAPPED_GROUP and int(model.geom_bodyid[g]) not in robot_bodies
        )
        self._overlay = Overlay(
            grid_path_m=route.plan.world_points(spec) if route is not None else np.zeros((0, 2)),
            smooth_path_m=plan.path_m,
            goal_xy_m=plan.scenario.goal_xy_m,
            goal_tolerance_m=plan.scenario.episode.goal_tolerance_m,
            hidden_geoms=hidden,
            start_xy_m=(plan.scenario.start.x_m, plan.scenario.start.y_m),
        )
        self._plan = plan

    def _view(
        self,
        camera: mujoco.MjvCamera,
        state: RunState,
        trail_m: np.ndarray,
        marked_m: np.ndarray,
        people_trails_m: list[np.ndarray] | None = None,
    ) -> np.ndarray:
        """One camera's picture with the overlays (``trail_m``: the trail so far;
        ``marked_m``: the centres of the cells the live costmap marks)."""
        plan = self._plan
        self._renderer.update_scene(plan.data, camera, self._option)
        overlay = self._overlay
        if len(state.path_m):
            overlay = replace(overlay, smooth_path_m=state.path_m)
        draw_overlay(
            self._renderer.scene,
            plan.scene.model,
            plan.data,
            overlay,
            trail_m,
            [(c.x_m, c.y_m) for c in state.collisions],
        )
        if people_trails_m:
            draw_people_trails(self._renderer.scene, people_trails_m)
        live = plan.world.live_costmap
        draw_sensing(self._renderer.scene, state.scan, marked_m, live.grid.spec.resolution_m)
        return self._renderer.render()

    def _marked_m(self) -> np.ndarray:
        """The centres of the cells the live costmap marks, (n, 2): worked out once per
        frame, whatever the number of cameras."""
        live = self._plan.world.live_costmap
        if not live.marked_cells:
            return np.zeros((0, 2))
        return live.grid.spec.cells_to_world(np.argwhere(live.marked))

    def frame(
        self,
        state: RunState,
        trail_m: np.ndarray,
        outcome: str | None = None,
        people_trails_m: list[np.ndarray] | None = None,
    ) -> np.ndarray:
        """The current state from the camera(s), captioned (``outcome`` once known), with
        the people's paths when given: (height, width, 3) uint8."""
        plan = self._plan
        data = plan.data
        pose = plan.robot.pose(data)
        cameras = []
        if self.params.camera in ("overview", "both"):
            cameras.append(overview_camera(self._extent, self._view_width / self.params.height))
        if self.params.camera in ("follow", "both"):
            cameras.append(follow_camera(pose.x_m, pose.y_m, pose.yaw_rad))
        marked_m = self._marked_m()
        views = [self._view(camera, state, trail_m, marked_m, people_trails_m) for camera in cameras]
        frame = np.concatenate(views, axis=1) if len(views) > 1 else views[0]
        lines = [
            f"{plan.scenario.name}",
            f"t = {data.time:6.2f} s   v = {state.command.linear_mps:4.2f} m/s",
        ]
        if outcome is not None:
            lines.append(f"outcome: {outcome}")
        if state.collisions:
            lines.append(f"collisions: {len(state.collisions)}")
        if self._overlay.hidden_geoms:
            lines.append("orange: not on the map, violet: trail")
        if state.scan is not None:
            lines.append("red: lidar rays, yellow: cells seen as obstacles")
        if state.people is not None:
            lines.append("pink: the people's paths")
        return caption(frame, lines)

    def still(
        self, state: RunState, trail_m: np.ndarray, people_trails_m: list[np.ndarray] | None = None
    ) -> np.ndarray:
        """The overview of the end of the run, captioned with its outcome."""
        aspect = self._view_width / self.params.height
        still = self._view(
            overview_camera(self._extent, aspect), state, trail_m, self._marked_m(), people_trails_m
        )
        plan = self._plan
        lines = [plan.scenario.name, f"outcome: {state.outcome}   t = {plan.data.time:.2f} s"]
        return caption(still, lines)

    def close(self) -> None:
        """Free the renderer."""
        self._renderer.close()


class VideoRecorder:
    """A run observer that writes ``<scenario>.mp4`` and ``<scenario>.png`` into a folder.

    Frame k shows the state at sim time k / fps (the first physics step at or after it);
    the last frame shows the end of the run with its outcome, so the video lasts the
    run's sim time to within one frame. ``on_progress``, if given, hears of every frame
    taken and of the end (:class:`RecordingProgress`).
    """

    def __init__(
        self, params: VideoParams, out_dir: str | Path, on_progress: ProgressCallback | None = None
    ) -> None:
        self.params = params
        self.out_dir = Path(out_dir)
        self.on_progress = on_progress
        self._view: EpisodeView | None = None
        self._pending: np.ndarray | None = None
        self._frames = 0
        self._trail: list[tuple[float, float]] = []
        self._people_trail: list[np.ndarray] = []
        self._files: ClipFiles | None = None

    @property
    def video_path(self) -> Path | None:
        """The MP4 (known once the run has started)."""
        return self._files.video_path if self._files is not None else None

    @property
    def still_path(self) -> Path | None:
        """The still PNG (known once the run has started)."""
        return self._files.still_path if self._files is not None else None

    @property
    def frames_written(self) -> int:
        """Frames handed to the encoder so far."""
        return self._frames

    def _setup(self, plan: EpisodePlan) -> EpisodeView:
        self._view = EpisodeView(plan, self.params)
        self._files = ClipFiles(self.out_dir, plan.scenario.name, self.params.fps, self.params.quality)
        return self._view

    def _trail_m(self) -> np.ndarray:
        return np.array(self._trail).reshape(-1, 2)

    def _people_trails_m(self) -> list[np.ndarray] | None:
        """Each person's path so far, (N, 2) per person (None without people)."""
        if not self._people_trail:
            return None
        stacked = np.stack(self._people_trail)  # (frames, people, 2)
        return [stacked[:, person] for person in range(stacked.shape[1])]

    def _note(self, plan: EpisodePlan, state: RunState) -> None:
        """Add the robot's and the people's positions now to their trails."""
        self._trail.append(plan.robot.position_xy(plan.data))
        if state.people is not None:
            self._people_trail.append(state.people.positions_m.copy())

    def _report(self, plan: EpisodePlan, finished: bool) -> None:
        if self.on_progress is not None:
            self.on_progress(
                RecordingProgress(
                    scenario=plan.scenario.name,
                    frames=self._frames,
                    sim_time_s=float(plan.data.time),
                    time_limit_s=float(plan.scenario.episode.time_limit_s),
                    finished=finished,
                )
            )

    def on_step(self, plan: EpisodePlan, state: RunState) -> None:
        """Render a frame when the sim time reaches the next frame time."""
        view = self._view if self._view is not None else self._setup(plan)
        data = plan.data
        if data.time + 1e-9 < self._frames / self.params.fps:
            return
        self._note(plan, state)
        assert self._files is not None
        if self._pending is not None:
            self._files.add_frame(self._pending)
        self._pending = view.frame(state, self._trail_m(), None, self._people_trails_m())
        self._frames += 1
        self._report(plan, finished=False)

    def on_end(self, plan: EpisodePlan, state: RunState) -> None:
        """Finish the video with the final state and outcome, and write the still."""
        view = self._view
        if view is None:
            view = self._setup(plan)
            self._frames += 1
        assert self._files is not None
        self._note(plan, state)
        people_trails = self._people_trails_m()
        self._files.add_frame(view.frame(state, self._trail_m(), state.outcome, people_trails))
        self._pending = None
        self._files.close_video()
        self._files.write_still(view.still(state, self._trail_m(), people_trails))
        view.close()
        self._view = None
        self._report(plan, finished=True)
