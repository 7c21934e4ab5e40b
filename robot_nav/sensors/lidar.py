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

Faults, all off by default and all seeded (from ``seed``, on a stream of their own, so
the noise draws are those of a scanner without faults): ``ray_dropout``, the probability
that a ray gets no return (it reads ``inf``, as a dark or glancing surface gives a real
scanner; the live costmap clears along it as along any ray without a return);
``scan_dropout``, the probability that a whole scan is lost (the navigator gets none that
period); ``mount_error``, how far the scanner really sits from its site (x, y in metres
and yaw in radians, in the site's frame): the rays are cast from there while the scan
reports the site's pose, as a robot with a mis-measured mounting believes.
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
    seed: int = param(0, min=0, doc="seed of the noise and the faults")
    ray_dropout: float = param(0.0, min=0, max=1, doc="probability that a ray gets no return (reads inf)")
    scan_dropout: float = param(0.0, min=0, max=1, doc="probability that a whole scan is lost")
    mount_error: tuple[float, float, float] = param(
        (0.0, 0.0, 0.0),
        unit="m, m, rad",
        meaning="x, y in metres and yaw in radians",
        doc="where the scanner really sits, in its site's frame (the scan reports the site's pose)",
    )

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
        self._fault_rng = _fault_generator(params.seed)
        self.next_time_s = 0.0

    def reset(self) -> None:
        """Start a new episode: the noise and fault generators are reseeded and the next
        scan is due at once."""
        self._rng = np.random.default_rng(self.params.seed)
        self._fault_rng = _fault_generator(self.params.seed)
        self.next_time_s = 0.0

    def due(self, time_s: float) -> bool:
        """Whether a scan is due at sim time ``time_s``."""
        return time_s + 1e-9 >= self.next_time_s

    def scan(self, data: mujoco.MjData) -> LidarScan | None:
        """Cast the rays from the scanner's current pose (one ``mj_multiRay`` call) and
        schedule the next scan one period later; None when the scan is lost
        (``scan_dropout``)."""
        params = self.params
        time_s = float(data.time)
        self._schedule(time_s)
        if params.scan_dropout > 0.0 and self._fault_rng.random() < params.scan_dropout:
            return None
        site = data.site_xpos[self.site_id]
        frame = data.site_xmat[self.site_id]
        yaw_rad = math.atan2(frame[3], frame[0])
        origin, cast_yaw_rad = self._mounted(site, yaw_rad)
        angles = yaw_rad + self._offsets
        np.cos(cast_yaw_rad + self._offsets, out=self._directions[:, 0])
        np.sin(cast_yaw_rad + self._offsets, out=self._directions[:, 1])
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
        if params.ray_dropout > 0.0:
            lost = self._fault_rng.random(params.rays) < params.ray_dropout
            ranges[lost] = math.inf
            geom_ids[lost] = -1
        return LidarScan(time_s, float(site[0]), float(site[1]), yaw_rad, angles, ranges, geom_ids)

    def _schedule(self, time_s: float) -> None:
        """The next scan one period after the one due now (or after ``time_s`` when the
        control rate is slower than the scanner's and one was missed)."""
        self.next_time_s += 1.0 / self.params.rate_hz
        if self.next_time_s <= time_s + 1e-9:
            self.next_time_s = time_s + 1.0 / self.params.rate_hz

    def _mounted(self, site_xyz: np.ndarray, site_yaw_rad: float) -> tuple[np.ndarray, float]:
        """Where the rays really start and which way the scanner really faces, given the
        site's position and heading (``mount_error``)."""
        dx_m, dy_m, dyaw_rad = self.params.mount_error
        if dx_m == 0.0 and dy_m == 0.0 and dyaw_rad == 0.0:
            return site_xyz, site_yaw_rad
        cos_yaw, sin_yaw = math.cos(site_yaw_rad), math.sin(site_yaw_rad)
        origin = np.array(site_xyz, dtype=np.float64)
        origin[0] += dx_m * cos_yaw - dy_m * sin_yaw
        origin[1] += dx_m * sin_yaw + dy_m * cos_yaw
        return origin, site_yaw_rad + dyaw_rad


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


def _fault_generator(seed: int) -> np.random.Generator:
    """The faults' generator: a stream of ``seed``'s own, apart from the noise's."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(1,)))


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
