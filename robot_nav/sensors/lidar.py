"""A planar laser scanner simulated with MuJoCo's ``mj_multiRay``: one call per scan.

The scanner sits at a site on the robot and casts ``rays`` rays spread evenly over
``fov`` radians, centred on the site's heading and level with the floor (a planar
scanner: only the site's yaw turns the fan, so the rays never meet a level floor). The
robot's own body is excluded from the cast; a return on an upward-facing world plane
(the floor) or on the robot's other bodies is no valid reading, and every other geom
MuJoCo's ray casts see is seen, mapped or not (``mj_multiRay`` skips fully transparent
geoms, alpha 0). A reading is the hit distance plus Gaussian noise from a generator
seeded with ``seed`` at every reset (same seed, same scans); ``inf`` means no return
within ``range_max``, ``nan`` no valid reading (closer than ``range_min``, or on the
robot or the floor).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import mujoco
import numba
import numpy as np

from robot_nav.config.params import check, param
from robot_nav.errors import field_error

FULL_TURN_TOLERANCE_RAD = 1e-5
"""A field of view within this of 2 pi, or above it up to :data:`FOV_MAX_RAD`, is a full
turn (2 pi written to five decimals, 6.28319, is one)."""
FOV_MAX_RAD = round(2.0 * math.pi, 4)
"""The widest field of view accepted: 2 pi rounded up to four decimals (6.2832)."""


@dataclass(frozen=True)
class LidarParams:
    """The scanner, with defaults of a common indoor 360-degree scanner (an RPLIDAR A1
    class sensor: 360 readings a turn, 0.12-12 m, 10 Hz, about 1 cm noise).

    ``site`` names the site on the robot the scanner sits at; ``rate_hz`` is on sim
    time. Raises ParameterError for out-of-range values.
    """

    SECTION: ClassVar[str] = "sensors.lidar"

    enabled: bool = param(True, doc="whether the robot scans (false: no lidar, no live costmap updates)")
    site: str = param("lidar", doc="the site on the robot the scanner sits at")
    rays: int = param(360, min=1, doc="readings a scan")
    fov_rad: float = param(
        2.0 * math.pi,
        yaml="fov",
        unit="rad",
        gt=0,
        max=FOV_MAX_RAD,
        doc="field of view (from 2 pi less 1e-5 up: a full turn)",
    )
    range_min_m: float = param(0.12, yaml="range_min", unit="m", min=0, doc="nearer returns read nan")
    range_max_m: float = param(12.0, yaml="range_max", unit="m", gt=0, doc="farther returns read inf")
    rate_hz: float = param(10.0, yaml="rate", unit="Hz", gt=0, doc="scans per sim second")
    noise_std_m: float = param(0.01, yaml="noise_std", unit="m", min=0, doc="Gaussian range noise")
    seed: int = param(0, min=0, doc="seed of the noise")

    def __post_init__(self) -> None:
        check(self)
        if self.range_min_m >= self.range_max_m:
            raise field_error(
                type(self),
                "range_min_m",
                f"{self.range_min_m} must be below range_max_m ({self.range_max_m})",
            )

    @property
    def angles_rad(self) -> np.ndarray:
        """Ray angles relative to the site's heading, counter-clockwise, first to last."""
        if self.fov_rad >= 2.0 * math.pi - FULL_TURN_TOLERANCE_RAD:
            return -math.pi + np.arange(self.rays) * (2.0 * math.pi / self.rays)
        if self.rays == 1:
            return np.zeros(1)
        return np.linspace(-self.fov_rad / 2.0, self.fov_rad / 2.0, self.rays)


@dataclass(frozen=True, eq=False)
class LidarScan:
    """One scan: the sensor's world position and heading when it was taken, the rays'
    world angles and their ranges (metres; ``inf`` no return, ``nan`` too close)."""

    time_s: float
    x_m: float
    y_m: float
    yaw_rad: float
    angles_rad: np.ndarray
    ranges_m: np.ndarray
    geom_ids: np.ndarray | None = None
    """The geom each ray hit (-1: none), for a people tracker."""

    def hits_m(self) -> np.ndarray:
        """(N, 2) world points of the finite returns."""
        valid = np.isfinite(self.ranges_m)
        ranges = self.ranges_m[valid]
        angles = self.angles_rad[valid]
        return np.column_stack([self.x_m + ranges * np.cos(angles), self.y_m + ranges * np.sin(angles)])


class Lidar:
    """A scanner at a site of a compiled model; :meth:`scan` reads the current state.

    ``robot_body_ids`` are the robot's bodies: the one the site is on is excluded from
    the cast, returns on the others are dropped.
    """

    def __init__(
        self, model: mujoco.MjModel, site_id: int, robot_body_ids: frozenset[int], params: LidarParams
    ) -> None:
        self.params = params
        self.model = model
        self.site_id = site_id
        self._body = int(model.site_bodyid[site_id])
        self._offsets = params.angles_rad
        count = params.rays
        self._directions = np.zeros((count, 3))
        self._flat_directions = self._directions.ravel()
        self._noise = np.zeros(count)
        self._distances = np.zeros(count)
        self._dropped = np.array(
            [int(model.geom_bodyid[g]) in robot_body_ids or _is_floor(model, g) for g in range(model.ngeom)],
            dtype=np.bool_,
        )
        self._rng = np.random.default_rng(params.seed)
        self.next_time_s = 0.0

    def reset(self) -> None:
        """Start a new episode: the noise generator is reseeded and the next scan is due at once."""
        self._rng = np.random.default_rng(self.params.seed)
        self.next_time_s = 0.0

    def due(self, time_s: float) -> bool:
        """Whether a scan is due at sim time ``time_s``."""
        return time_s + 1e-9 >= self.next_time_s

    def scan(self, data: mujoco.MjData) -> LidarScan:
        """Cast the rays from the site's current pose (one ``mj_multiRay`` call) and
        schedule the next scan one period later."""
        params = self.params
        origin = data.site_xpos[self.site_id]
        frame = data.site_xmat[self.site_id]
        yaw_rad = math.atan2(frame[3], frame[0])
        angles = yaw_rad + self._offsets
        np.cos(angles, out=self._directions[:, 0])
        np.sin(angles, out=self._directions[:, 1])
        geom_ids = np.empty(params.rays, dtype=np.int32)
        mujoco.mj_multiRay(
            self.model,
            data,
            origin,
            self._flat_directions,
            None,
            1,
            self._body,
            geom_ids,
            self._distances,
            None,
            params.rays,
            params.range_max_m,
        )
        noise_std_m = params.noise_std_m
        if noise_std_m > 0.0:
            self._rng.standard_normal(out=self._noise)  # the draws of normal(0, std, rays)
        ranges = np.empty(params.rays)
        finish_ranges(
            self._distances,
            geom_ids,
            self._noise,
            noise_std_m,
            params.range_min_m,
            params.range_max_m,
            self._dropped,
            ranges,
        )
        time_s = float(data.time)
        self.next_time_s += 1.0 / params.rate_hz
        if self.next_time_s <= time_s + 1e-9:  # a scan was missed: the control rate is slower
            self.next_time_s = time_s + 1.0 / params.rate_hz
        return LidarScan(time_s, float(origin[0]), float(origin[1]), yaw_rad, angles, ranges, geom_ids)


@numba.njit(cache=True)
def finish_ranges(  # type: ignore[no-untyped-def]
    distances, geom_ids, noise, noise_std_m, range_min_m, range_max_m, dropped, ranges
):
    """Write the readings of a cast to ``ranges``: the distance plus ``noise_std_m``
    times the standard normal draw ``noise`` (no noise when the std is 0); ``inf`` for
    no return or one beyond ``range_max_m``; ``nan`` for one closer than ``range_min_m``
    or on a geom ``dropped`` marks (the robot, the floor)."""
    for i in range(len(ranges)):
        reading = distances[i] + noise_std_m * noise[i] if noise_std_m > 0.0 else distances[i]
        geom = geom_ids[i]
        if geom < 0 or reading > range_max_m:
            reading = math.inf
        elif reading < range_min_m:
            reading = math.nan
        if geom >= 0 and dropped[geom]:
            reading = math.nan
        ranges[i] = reading


def _is_floor(model: mujoco.MjModel, geom: int) -> bool:
    """A plane on a world-fixed body whose normal points up."""
    if int(model.geom_type[geom]) != mujoco.mjtGeom.mjGEOM_PLANE:
        return False
    normal = np.zeros(3)
    mujoco.mju_rotVecQuat(normal, np.array([0.0, 0.0, 1.0]), model.geom_quat[geom])
    return int(model.body_rootid[int(model.geom_bodyid[geom])]) == 0 and normal[2] > 0.99


def find_lidar_site(model: mujoco.MjModel, name: str, prefix: str) -> int:
    """The id of the robot's site ``name`` (composed under ``prefix``), or -1 when the
    robot has none."""
    return int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, prefix + name))


def robot_site_names(model: mujoco.MjModel, prefix: str) -> list[str]:
    """The names (without ``prefix``) of the robot's sites: the sites composed under
    ``prefix``, in the model's order."""
    names = (mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_SITE, site) or "" for site in range(model.nsite))
    return [name[len(prefix) :] for name in names if name.startswith(prefix) and len(name) > len(prefix)]
