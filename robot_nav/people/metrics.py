"""Social metrics of a run among people, as pure functions on sampled trajectories, and
their aggregation over a sweep.

A run is sampled once per control tick into a :class:`SocialTrajectory` (times, the
robot's position, heading and velocity, every moving body's position and velocity).
Distances, everywhere below, are from the robot's *surface* to a person's *centre*
(``|p_robot - p_person| - robot_radius``), as HuNavSim measures proxemic zones
(Pérez-Higueras et al. 2023, hunav_evaluator): a zone is a region around a person that
the robot's body enters; a person's radius (0.25 m) lies inside the 0.45 m intimate zone.
Time-to-collision is the exception: it is about the two bodies touching, so it uses both
radii. Times are integrated sample by sample: sample k stands for the interval from its
time to the next sample's (the last sample for none).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields

import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.geometry import wrap_angle
from robot_nav.people.contacts import PersonContact, count_contacts

INTIMATE_ZONE_M = 0.45
"""HuNavSim's intimate zone (Hall's proxemics): within 0.45 m of a person."""
PERSONAL_ZONE_M = 1.2
"""HuNavSim's personal zone: within 1.2 m of a person."""


@dataclass(frozen=True, eq=False)
class SocialTrajectory:
    """A run sampled at T times (increasing ``times_s``): the robot's ``robot_xy_m``
    (T, 2), ``robot_yaw_rad`` (T,) and ``robot_velocity_mps`` (T, 2); M people's
    ``people_xy_m`` and ``people_velocity_mps`` (T, M, 2); the robot's footprint radius
    and the people's radii (M,). Raises ParameterError for arrays of other shapes or
    times that do not increase."""

    times_s: np.ndarray
    robot_xy_m: np.ndarray
    robot_yaw_rad: np.ndarray
    robot_velocity_mps: np.ndarray
    people_xy_m: np.ndarray
    people_velocity_mps: np.ndarray
    robot_radius_m: float
    people_radius_m: np.ndarray

    def __post_init__(self) -> None:
        samples = len(self.times_s)
        people = len(self.people_radius_m)
        expected = {
            "robot_xy_m": (samples, 2),
            "robot_yaw_rad": (samples,),
            "robot_velocity_mps": (samples, 2),
            "people_xy_m": (samples, people, 2),
            "people_velocity_mps": (samples, people, 2),
        }
        for name, shape in expected.items():
            if np.shape(getattr(self, name)) != shape:
                raise ParameterError(
                    f"trajectory {name} must have shape {shape}, got {np.shape(getattr(self, name))}"
                )
        if samples > 1 and not np.all(np.diff(self.times_s) > 0.0):
            raise ParameterError("trajectory times must increase from sample to sample")

    @property
    def people(self) -> int:
        """Moving bodies in the run."""
        return len(self.people_radius_m)

    def durations_s(self) -> np.ndarray:
        """(T,) how long each sample stands for: to the next sample's time, 0 for the last."""
        if len(self.times_s) == 0:
            return np.zeros(0)
        return np.append(np.diff(self.times_s), 0.0)


class TrajectoryRecorder:
    """Collects a :class:`SocialTrajectory` tick by tick."""

    def __init__(self, robot_radius_m: float, people_radius_m: Sequence[float] | np.ndarray) -> None:
        self.robot_radius_m = float(robot_radius_m)
        self.people_radius_m = np.asarray(people_radius_m, dtype=np.float64).copy()
        self._rows: list[tuple[float, float, float, float, float, float, np.ndarray, np.ndarray]] = []

    def record(
        self,
        time_s: float,
        robot_xy_m: Sequence[float],
        robot_yaw_rad: float,
        robot_velocity_mps: Sequence[float],
        people_xy_m: np.ndarray,
        people_velocity_mps: np.ndarray,
    ) -> None:
        """Add one sample (the people arrays are copied)."""
        self._rows.append(
            (
                float(time_s),
                float(robot_xy_m[0]),
                float(robot_xy_m[1]),
                float(robot_yaw_rad),
                float(robot_velocity_mps[0]),
                float(robot_velocity_mps[1]),
                np.array(people_xy_m, dtype=np.float64),
                np.array(people_velocity_mps, dtype=np.float64),
            )
        )

    def trajectory(self) -> SocialTrajectory:
        """The samples so far. Raises ParameterError as :class:`SocialTrajectory` does."""
        people = len(self.people_radius_m)
        rows = self._rows
        scalars = np.array([row[:6] for row in rows], dtype=np.float64).reshape(len(rows), 6)
        return SocialTrajectory(
            times_s=scalars[:, 0],
            robot_xy_m=scalars[:, 1:3],
            robot_yaw_rad=scalars[:, 3],
            robot_velocity_mps=scalars[:, 4:6],
            people_xy_m=np.array([row[6] for row in rows]).reshape(len(rows), people, 2),
            people_velocity_mps=np.array([row[7] for row in rows]).reshape(len(rows), people, 2),
            robot_radius_m=self.robot_radius_m,
            people_radius_m=self.people_radius_m,
        )


def person_distances_m(trajectory: SocialTrajectory) -> np.ndarray:
    """(T, M): the distance from the robot's surface to each person's centre at each
    sample, ``|p_robot - p_person| - robot_radius`` (negative when the centre is inside
    the robot's footprint)."""
    offsets = trajectory.people_xy_m - trajectory.robot_xy_m[:, None, :]
    return np.hypot(offsets[..., 0], offsets[..., 1]) - trajectory.robot_radius_m


def min_distance_m(trajectory: SocialTrajectory) -> float:
    """Closest distance to any person over the run (robot surface to person centre, as
    HuNavSim's "minimum distance to people"); ``inf`` with no people or no samples."""
    distances = person_distances_m(trajectory)
    return float(distances.min()) if distances.size else math.inf


def zone_time_s(trajectory: SocialTrajectory, zone_m: float) -> float:
    """Time (s) the robot spent closer than ``zone_m`` to at least one person (robot
    surface to person centre): the summed durations of the samples at which the closest
    person is nearer than ``zone_m``. Raises ParameterError for a zone that is not a
    number >= 0."""
    if not (math.isfinite(zone_m) and zone_m >= 0.0):
        raise ParameterError(f"zone radius must be a finite number >= 0 metres, got {zone_m!r}")
    distances = person_distances_m(trajectory)
    if distances.size == 0:
        return 0.0
    inside = distances.min(axis=1) < zone_m
    return float(np.sum(trajectory.durations_s()[inside]))


def intimate_time_s(trajectory: SocialTrajectory) -> float:
    """Time within HuNavSim's intimate zone of a person, 0.45 m (:func:`zone_time_s`;
    Pérez-Higueras et al. 2023, "HuNavSim: A ROS 2 Human Navigation Simulator for
    Benchmarking Human-Aware Robot Navigation")."""
    return zone_time_s(trajectory, INTIMATE_ZONE_M)


def personal_time_s(trajectory: SocialTrajectory) -> float:
    """Time within 1.2 m of a person, HuNavSim's personal zone's outer edge
    (:func:`zone_time_s`). It includes the intimate time: HuNavSim's own "personal space
    intrusions" count the band 0.45-1.2 m only; that band is ``personal - intimate``."""
    return zone_time_s(trajectory, PERSONAL_ZONE_M)


def time_to_collision_s(
    offset_xy_m: np.ndarray, relative_velocity_mps: np.ndarray, reach_m: np.ndarray
) -> np.ndarray:
    """Time until two discs that are apart touch if both keep their velocities,
    element-wise over (..., 2) offsets (other minus robot), (..., 2) relative velocities
    (other minus robot) and (...) sums of radii: the smallest t > 0 with
    ``|offset + t velocity| = reach``. ``inf`` (no collision course) for discs that never
    meet, and for discs already touching or overlapping (``|offset| <= reach``): that is a
    contact (counted by :mod:`robot_nav.people.contacts`), not a forecast of one. The
    robot's disc is its footprint's circumscribed circle, so overlapping discs need not
    be touching bodies: a time of 0 would report a collision course where none was."""
    offset = np.asarray(offset_xy_m, dtype=np.float64)
    velocity = np.asarray(relative_velocity_mps, dtype=np.float64)
    reach = np.asarray(reach_m, dtype=np.float64)
    a = np.einsum("...i,...i->...", velocity, velocity)
    b = 2.0 * np.einsum("...i,...i->...", offset, velocity)
    c = np.einsum("...i,...i->...", offset, offset) - reach * reach
    discriminant = b * b - 4.0 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        root = (-b - np.sqrt(np.maximum(discriminant, 0.0))) / (2.0 * a)
    meets = (c > 0.0) & (a > 0.0) & (b < 0.0) & (discriminant >= 0.0)
    return np.where(meets, root, np.inf)


def min_time_to_collision_s(trajectory: SocialTrajectory) -> float:
    """The smallest time-to-collision between the robot and any person over the run,
    each sample's states extrapolated at constant velocity (:func:`time_to_collision_s`
    of the two discs, robot and person radii), the measure SocNavBench reports (Biswas et
    al. 2022, "SocNavBench: A Grounded Simulation Testing Framework for Evaluating Social
    Navigation"); ``inf`` (written as null: absent, not 0) when no person is ever on a
    collision course, that is at no sample do the apart discs of the robot and a person
    close in on a course that makes them touch."""
    if trajectory.people == 0 or len(trajectory.times_s) == 0:
        return math.inf
    offsets = trajectory.people_xy_m - trajectory.robot_xy_m[:, None, :]
    velocities = trajectory.people_velocity_mps - trajectory.robot_velocity_mps[:, None, :]
    reach = trajectory.robot_radius_m + trajectory.people_radius_m[None, :]
    return float(time_to_collision_s(offsets, velocities, np.broadcast_to(reach, offsets.shape[:2])).min())


def path_length_m(trajectory: SocialTrajectory) -> float:
    """The length of the robot's sampled path (sum of the steps between samples)."""
    steps = np.diff(trajectory.robot_xy_m, axis=0)
    return float(np.sum(np.hypot(steps[:, 0], steps[:, 1])))


def path_irregularity_rad_per_m(trajectory: SocialTrajectory, goal_xy_m: Sequence[float]) -> float:
    """Unnecessary turning per metre of path (Kirby 2010, "Social Robot Navigation", PhD
    thesis, CMU; used by Guzzi et al. 2013): the robot's total rotation (the summed
    absolute heading changes between samples, each wrapped to [-pi, pi)) minus the
    rotation the most direct path needs (turning once from the start heading to face the
    goal), at least 0, divided by the path length. ``nan`` when the robot did not move
    (a path of length 0)."""
    length_m = path_length_m(trajectory)
    if length_m <= 0.0:
        return math.nan
    yaw = trajectory.robot_yaw_rad
    total_rad = float(np.sum(np.abs(wrap_angle(np.diff(yaw)))))
    start = trajectory.robot_xy_m[0]
    bearing = math.atan2(float(goal_xy_m[1]) - start[1], float(goal_xy_m[0]) - start[0])
    needed_rad = abs(float(wrap_angle(bearing - float(yaw[0]))))
    return max(total_rad - needed_rad, 0.0) / length_m


def jerk_rms_mps3(trajectory: SocialTrajectory) -> float:
    """Root mean square jerk of the robot's planar motion (m/s^3): the magnitude of the
    third time derivative of the base position, estimated at every four successive
    samples by six times their third divided difference (exact for a cubic, whatever the
    spacing of the samples), then ``sqrt(mean |jerk|^2)``. ``nan`` with fewer than four
    samples."""
    times = trajectory.times_s
    points = trajectory.robot_xy_m
    if len(times) < 4:
        return math.nan
    first = (points[1:] - points[:-1]) / (times[1:] - times[:-1])[:, None]
    second = (first[1:] - first[:-1]) / (times[2:] - times[:-2])[:, None]
    third = (second[1:] - second[:-1]) / (times[3:] - times[:-3])[:, None]
    jerk = 6.0 * third
    return float(math.sqrt(np.mean(np.einsum("ij,ij->i", jerk, jerk))))


@dataclass(frozen=True)
class SocialMetrics:
    """A run's social metrics (see each function for the definition): ``people`` moving
    bodies; :func:`min_distance_m`, :func:`intimate_time_s`, :func:`personal_time_s`,
    :func:`min_time_to_collision_s`; robot- and person-caused contacts
    (:mod:`robot_nav.people.contacts`); :func:`path_irregularity_rad_per_m` and
    :func:`jerk_rms_mps3`. Infinite or nan values (no person, no collision course, no
    motion) are written as null by :meth:`to_dict`."""

    people: int
    min_distance_m: float
    intimate_time_s: float
    personal_time_s: float
    min_time_to_collision_s: float
    robot_caused_contacts: int
    person_caused_contacts: int
    path_irregularity_rad_per_m: float
    jerk_rms_mps3: float

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict (non-finite numbers as None)."""
        return {f.name: _finite_or_none(getattr(self, f.name)) for f in fields(self)}

    @classmethod
    def from_dict(cls, values: Mapping[str, object]) -> SocialMetrics:
        """The metrics :meth:`to_dict` wrote (None read back as nan, or inf for the two
        quantities that are infinite when undefined: min distance and time-to-collision).
        Raises ParameterError for a missing key."""
        missing = [f.name for f in fields(cls) if f.name not in values]
        if missing:
            raise ParameterError(f"social metrics lack {', '.join(missing)}")
        read: dict[str, object] = {}
        for f in fields(cls):
            value = values[f.name]
            if f.name in ("people", "robot_caused_contacts", "person_caused_contacts"):
                read[f.name] = int(value)  # type: ignore[call-overload]
            elif value is None:
                read[f.name] = (
                    math.inf if f.name in ("min_distance_m", "min_time_to_collision_s") else math.nan
                )
            else:
                read[f.name] = float(value)  # type: ignore[arg-type]
        return cls(**read)  # type: ignore[arg-type]


def social_metrics(
    trajectory: SocialTrajectory, contacts: Sequence[PersonContact], goal_xy_m: Sequence[float]
) -> SocialMetrics:
    """Every social metric of one run: ``trajectory`` sampled once per tick, ``contacts``
    its attributed robot-person contacts, ``goal_xy_m`` its goal."""
    robot_caused, person_caused = count_contacts(contacts)
    return SocialMetrics(
        people=trajectory.people,
        min_distance_m=min_distance_m(trajectory),
        intimate_time_s=intimate_time_s(trajectory),
        personal_time_s=personal_time_s(trajectory),
        min_time_to_collision_s=min_time_to_collision_s(trajectory),
        robot_caused_contacts=robot_caused,
        person_caused_contacts=person_caused,
        path_irregularity_rad_per_m=path_irregularity_rad_per_m(trajectory, goal_xy_m),
        jerk_rms_mps3=jerk_rms_mps3(trajectory),
    )


@dataclass(frozen=True)
class SocialSummary:
    """Social metrics over a sweep's ``tasks``: means (over the tasks where the value is
    finite; nan when none is) and extremes, contact totals and the fractions of tasks with
    at least one robot-caused and one person-caused contact."""

    tasks: int
    mean_min_distance_m: float
    min_min_distance_m: float
    mean_intimate_time_s: float
    max_intimate_time_s: float
    mean_personal_time_s: float
    max_personal_time_s: float
    mean_min_time_to_collision_s: float
    min_min_time_to_collision_s: float
    robot_caused_contacts: int
    person_caused_contacts: int
    robot_contact_task_fraction: float
    person_contact_task_fraction: float
    mean_path_irregularity_rad_per_m: float
    max_path_irregularity_rad_per_m: float
    mean_jerk_rms_mps3: float
    max_jerk_rms_mps3: float

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict (non-finite numbers as None)."""
        return {f.name: _finite_or_none(getattr(self, f.name)) for f in fields(self)}


def summarize_social(results: Sequence[SocialMetrics]) -> SocialSummary:
    """Aggregate the social metrics of a sweep's tasks (see :class:`SocialSummary`)."""

    def values(name: str) -> np.ndarray:
        array = np.array([getattr(result, name) for result in results], dtype=np.float64)
        return array[np.isfinite(array)]

    def mean(name: str) -> float:
        finite = values(name)
        return float(np.mean(finite)) if finite.size else math.nan

    def extreme(name: str, pick: str) -> float:
        array = np.array([getattr(result, name) for result in results], dtype=np.float64)
        array = array[~np.isnan(array)]
        if not array.size:
            return math.nan
        return float(array.max() if pick == "max" else array.min())

    tasks = len(results)
    robot_tasks = sum(1 for result in results if result.robot_caused_contacts > 0)
    person_tasks = sum(1 for result in results if result.person_caused_contacts > 0)
    return SocialSummary(
        tasks=tasks,
        mean_min_distance_m=mean("min_distance_m"),
        min_min_distance_m=extreme("min_distance_m", "min"),
        mean_intimate_time_s=mean("intimate_time_s"),
        max_intimate_time_s=extreme("intimate_time_s", "max"),
        mean_personal_time_s=mean("personal_time_s"),
        max_personal_time_s=extreme("personal_time_s", "max"),
        mean_min_time_to_collision_s=mean("min_time_to_collision_s"),
        min_min_time_to_collision_s=extreme("min_time_to_collision_s", "min"),
        robot_caused_contacts=sum(result.robot_caused_contacts for result in results),
        person_caused_contacts=sum(result.person_caused_contacts for result in results),
        robot_contact_task_fraction=robot_tasks / tasks if tasks else math.nan,
        person_contact_task_fraction=person_tasks / tasks if tasks else math.nan,
        mean_path_irregularity_rad_per_m=mean("path_irregularity_rad_per_m"),
        max_path_irregularity_rad_per_m=extreme("path_irregularity_rad_per_m", "max"),
        mean_jerk_rms_mps3=mean("jerk_rms_mps3"),
        max_jerk_rms_mps3=extreme("jerk_rms_mps3", "max"),
    )


def _finite_or_none(value: object) -> object:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
