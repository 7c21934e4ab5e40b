"""Social metrics on hand-made trajectories, with values worked out by hand, and their
aggregation over a sweep."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_nav.errors import ParameterError
from robot_nav.people.contacts import attribute_contact
from robot_nav.people.metrics import (
    SocialMetrics,
    SocialTrajectory,
    TrajectoryRecorder,
    intimate_time_s,
    jerk_rms_mps3,
    min_distance_m,
    min_time_to_collision_s,
    path_irregularity_rad_per_m,
    personal_time_s,
    social_metrics,
    summarize_social,
    time_to_collision_s,
)

ROBOT_RADIUS_M = 0.2


def straight_past_a_person() -> SocialTrajectory:
    """The robot drives along y = 0 from x = 0 to x = 4 at 1 m/s, sampled every 0.5 s
    (t = 0 .. 4), heading +x; one person stands at (2, 1), another at (10, 10)."""
    times = np.arange(9) * 0.5
    robot = np.column_stack([times, np.zeros(9)])
    people = np.broadcast_to(np.array([[2.0, 1.0], [10.0, 10.0]]), (9, 2, 2)).copy()
    return SocialTrajectory(
        times_s=times,
        robot_xy_m=robot,
        robot_yaw_rad=np.zeros(9),
        robot_velocity_mps=np.tile([1.0, 0.0], (9, 1)),
        people_xy_m=people,
        people_velocity_mps=np.zeros((9, 2, 2)),
        robot_radius_m=ROBOT_RADIUS_M,
        people_radius_m=np.array([0.25, 0.25]),
    )


def test_distances_are_from_the_robot_surface_to_the_person_centre() -> None:
    # closest at x = 2: centre distance 1, minus the robot's 0.2 m
    assert min_distance_m(straight_past_a_person()) == pytest.approx(0.8)


def test_zone_times_sum_the_samples_inside_the_zone() -> None:
    """Surface distances to the person at x = 0, 0.5, ..., 4: sqrt((x-2)^2 + 1) - 0.2 =
    2.036, 1.603, 1.214, 0.918, 0.8, 0.918, 1.214, 1.603, 2.036. Within 1.2 m: x = 1.5,
    2, 2.5 (three samples of 0.5 s); within 0.45 m: none."""
    trajectory = straight_past_a_person()
    assert personal_time_s(trajectory) == pytest.approx(1.5)
    assert intimate_time_s(trajectory) == 0.0


def test_intimate_time_counts_only_the_closest_samples() -> None:
    """A person at (2, 0.5): surface distances 0.5 - 0.2 = 0.3 at x = 2 and
    sqrt(0.25 + 0.25) - 0.2 = 0.507 at x = 1.5 and 2.5: one sample in the intimate zone;
    the last sample (t = 4) stands for no time."""
    trajectory = straight_past_a_person()
    people = trajectory.people_xy_m.copy()
    people[:, 0] = [2.0, 0.5]
    near = SocialTrajectory(**{**trajectory.__dict__, "people_xy_m": people})
    assert intimate_time_s(near) == pytest.approx(0.5)
    # at (4, 0.45) only the last sample is inside (0.25 m; 0.473 m at x = 3.5), and it
    # stands for no time
    people[:, 0] = [4.0, 0.45]
    assert intimate_time_s(SocialTrajectory(**{**trajectory.__dict__, "people_xy_m": people})) == 0.0


def test_time_to_collision_of_two_discs() -> None:
    # head-on: 3 m apart, closing at 2 m/s, radii 0.2 + 0.25: touch after (3 - 0.45) / 2
    assert time_to_collision_s(np.array([3.0, 0.0]), np.array([-2.0, 0.0]), np.array(0.45)) == pytest.approx(
        1.275
    )
    # offset by 0.3 m sideways: |(3 - 2t, 0.3)| = 0.45 -> 3 - 2t = sqrt(0.45^2 - 0.09)
    expected = (3.0 - math.sqrt(0.45**2 - 0.09)) / 2.0
    assert time_to_collision_s(np.array([3.0, 0.3]), np.array([-2.0, 0.0]), np.array(0.45)) == pytest.approx(
        expected
    )
    # passing 0.5 m wide, moving apart, or no relative motion: never
    assert time_to_collision_s(np.array([3.0, 0.5]), np.array([-2.0, 0.0]), np.array(0.45)) == math.inf
    assert time_to_collision_s(np.array([3.0, 0.0]), np.array([2.0, 0.0]), np.array(0.45)) == math.inf
    assert time_to_collision_s(np.array([3.0, 0.0]), np.array([0.0, 0.0]), np.array(0.45)) == math.inf


def test_time_to_collision_parallel_and_diverging_courses_are_none() -> None:
    # side by side 1 m apart, both at 1 m/s along +x: no relative motion
    robot_v, person_v = np.array([1.0, 0.0]), np.array([1.0, 0.0])
    assert time_to_collision_s(np.array([0.0, 1.0]), person_v - robot_v, np.array(0.45)) == math.inf
    # parallel lanes 0.6 m apart, the person coming the other way: they pass, never touch
    assert time_to_collision_s(np.array([3.0, 0.6]), np.array([-2.0, 0.0]), np.array(0.45)) == math.inf
    # diverging: the person ahead walks away faster than the robot follows
    assert time_to_collision_s(np.array([1.0, 0.0]), np.array([0.5, 0.0]), np.array(0.45)) == math.inf
    # diverging at an angle: already past the closest approach
    assert time_to_collision_s(np.array([-1.0, 1.0]), np.array([-1.0, 0.0]), np.array(0.45)) == math.inf


def test_time_to_collision_of_discs_already_touching_is_none() -> None:
    # overlapping or touching discs are a contact, not a forecast: closing, still or apart
    for velocity in ([-1.0, 0.0], [0.0, 0.0], [1.0, 0.0]):
        for gap_m in (0.4, 0.45):
            ttc = time_to_collision_s(np.array([gap_m, 0.0]), np.array(velocity), np.array(0.45))
            assert ttc == math.inf


def test_a_run_beside_a_person_with_overlapping_discs_has_no_time_to_collision() -> None:
    """The robot (footprint 0.2 m) stands 0.4 m from a standing person (0.25 m): the discs
    overlap (0.4 < 0.45) though no contact happened; then it drives off +x, away from
    them. Nothing was on a collision course: written as null, not 0."""
    trajectory = SocialTrajectory(
        times_s=np.array([0.0, 1.0, 2.0]),
        robot_xy_m=np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0]]),
        robot_yaw_rad=np.zeros(3),
        robot_velocity_mps=np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]),
        people_xy_m=np.array([[[-0.4, 0.0]], [[-0.4, 0.0]], [[-0.4, 0.0]]]),
        people_velocity_mps=np.zeros((3, 1, 2)),
        robot_radius_m=0.2,
        people_radius_m=np.array([0.25]),
    )
    assert min_time_to_collision_s(trajectory) == math.inf
    metrics = social_metrics(trajectory, [], (5.0, 0.0))
    assert metrics.to_dict()["min_time_to_collision_s"] is None


def test_min_time_to_collision_over_a_run() -> None:
    """The robot drives +x at 1 m/s towards a person at (4, 0) walking -x at 1 m/s,
    sampled at t = 0 and t = 1: gaps 4 and 2 m, closing at 2 m/s, reach 0.45 m."""
    trajectory = SocialTrajectory(
        times_s=np.array([0.0, 1.0]),
        robot_xy_m=np.array([[0.0, 0.0], [1.0, 0.0]]),
        robot_yaw_rad=np.zeros(2),
        robot_velocity_mps=np.array([[1.0, 0.0], [1.0, 0.0]]),
        people_xy_m=np.array([[[4.0, 0.0]], [[3.0, 0.0]]]),
        people_velocity_mps=np.array([[[-1.0, 0.0]], [[-1.0, 0.0]]]),
        robot_radius_m=0.2,
        people_radius_m=np.array([0.25]),
    )
    assert min_time_to_collision_s(trajectory) == pytest.approx((2.0 - 0.45) / 2.0)
    assert min_time_to_collision_s(straight_past_a_person()) == math.inf


def test_path_irregularity_of_a_detour() -> None:
    """Start at (0, 0) facing +y, goal at (2, 0): the direct path turns pi/2 once. The
    robot turns to -pi/4 (3 pi/4 of turning), drives to (1, -1), turns to +pi/4 (pi/2)
    and drives to (2, 0): 3 pi/4 + pi/2 = 5 pi/4 in all, 3 pi/4 of it unnecessary, over
    a path of 2 sqrt(2) m."""
    trajectory = SocialTrajectory(
        times_s=np.arange(5.0),
        robot_xy_m=np.array([[0.0, 0.0], [0.0, 0.0], [1.0, -1.0], [1.0, -1.0], [2.0, 0.0]]),
        robot_yaw_rad=np.array([math.pi / 2, -math.pi / 4, -math.pi / 4, math.pi / 4, math.pi / 4]),
        robot_velocity_mps=np.zeros((5, 2)),
        people_xy_m=np.zeros((5, 0, 2)),
        people_velocity_mps=np.zeros((5, 0, 2)),
        robot_radius_m=0.2,
        people_radius_m=np.zeros(0),
    )
    expected = (3 * math.pi / 4) / (2.0 * math.sqrt(2.0))
    assert path_irregularity_rad_per_m(trajectory, (2.0, 0.0)) == pytest.approx(expected)
    # a straight run facing the goal has none
    assert path_irregularity_rad_per_m(straight_past_a_person(), (4.0, 0.0)) == 0.0


def test_path_irregularity_wraps_heading_changes() -> None:
    """Facing the goal, the robot turns to 3 rad, then its heading reads -3 rad: a
    further turn of 2 pi - 6 = 0.283 rad (not 6 rad); 3.283 rad unnecessary over 4 m."""
    trajectory = straight_past_a_person()
    yaw = np.zeros(9)
    yaw[4] = 3.0
    yaw[5:] = -3.0
    turned = SocialTrajectory(**{**trajectory.__dict__, "robot_yaw_rad": yaw})
    expected = (3.0 + 2.0 * math.pi - 6.0) / 4.0
    assert path_irregularity_rad_per_m(turned, (4.0, 0.0)) == pytest.approx(expected)
    still = SocialTrajectory(**{**trajectory.__dict__, "robot_xy_m": np.zeros((9, 2))})
    assert math.isnan(path_irregularity_rad_per_m(still, (4.0, 0.0)))


def test_jerk_of_hand_made_motions() -> None:
    """x = t^3 has jerk 6 everywhere, whatever the sampling; uniform motion has none."""
    times = np.array([0.0, 0.1, 0.25, 0.3, 0.7, 1.0])
    cubic = SocialTrajectory(
        times_s=times,
        robot_xy_m=np.column_stack([times**3, 2.0 * times**2]),
        robot_yaw_rad=np.zeros(6),
        robot_velocity_mps=np.zeros((6, 2)),
        people_xy_m=np.zeros((6, 0, 2)),
        people_velocity_mps=np.zeros((6, 0, 2)),
        robot_radius_m=0.2,
        people_radius_m=np.zeros(0),
    )
    assert jerk_rms_mps3(cubic) == pytest.approx(6.0)
    assert jerk_rms_mps3(straight_past_a_person()) == pytest.approx(0.0, abs=1e-9)
    # a step in speed: at rest, then 1 m/s from t = 1 on, sampled every second (x = 0, 0,
    # 1, 2): speeds 0, 1, 1; accelerations (1 - 0) / 2 and 0; jerk 6 (0 - 0.5) / 3 = -1
    step = SocialTrajectory(
        times_s=np.arange(4.0),
        robot_xy_m=np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]),
        robot_yaw_rad=np.zeros(4),
        robot_velocity_mps=np.zeros((4, 2)),
        people_xy_m=np.zeros((4, 0, 2)),
        people_velocity_mps=np.zeros((4, 0, 2)),
        robot_radius_m=0.2,
        people_radius_m=np.zeros(0),
    )
    assert jerk_rms_mps3(step) == pytest.approx(1.0)
    assert math.isnan(jerk_rms_mps3(SocialTrajectory(**{**step.__dict__} | _first(step, 3))))


def _first(trajectory: SocialTrajectory, samples: int) -> dict[str, object]:
    names = (
        "times_s",
        "robot_xy_m",
        "robot_yaw_rad",
        "robot_velocity_mps",
        "people_xy_m",
        "people_velocity_mps",
    )
    return {name: getattr(trajectory, name)[:samples] for name in names}


def test_metrics_of_a_run_and_their_json() -> None:
    contacts = [
        attribute_contact(1.0, 0, "person_0", (1.0, 0.0), (1.0, 0.0), (1.4, 0.0), (0.0, 0.0)),
        attribute_contact(2.0, 0, "person_0", (2.0, 0.0), (0.0, 0.0), (2.4, 0.0), (-1.0, 0.0)),
        attribute_contact(3.0, 0, "person_0", (3.0, 0.0), (0.0, 0.0), (3.4, 0.0), (-1.0, 0.0)),
    ]
    metrics = social_metrics(straight_past_a_person(), contacts, (4.0, 0.0))
    assert metrics.people == 2
    assert (metrics.robot_caused_contacts, metrics.person_caused_contacts) == (1, 2)
    assert metrics.personal_time_s == pytest.approx(1.5)
    row = metrics.to_dict()
    assert row["min_time_to_collision_s"] is None  # inf: never on a collision course
    assert row["min_distance_m"] == pytest.approx(0.8)
    again = SocialMetrics.from_dict(row)
    assert again.min_time_to_collision_s == math.inf
    assert again.to_dict() == row
    with pytest.raises(ParameterError, match="lack"):
        SocialMetrics.from_dict({"people": 1})


def test_summary_over_a_sweep() -> None:
    def metrics(distance: float, robot: int, person: int, ttc: float) -> SocialMetrics:
        return SocialMetrics(6, distance, 1.0, 4.0, ttc, robot, person, 0.1, 2.0)

    summary = summarize_social(
        [
            metrics(0.5, 0, 0, math.inf),
            metrics(0.1, 1, 0, 0.5),
            metrics(0.3, 0, 2, 1.5),
            metrics(0.9, 0, 0, 2.5),
        ]
    )
    assert summary.tasks == 4
    assert summary.mean_min_distance_m == pytest.approx(0.45)
    assert summary.min_min_distance_m == pytest.approx(0.1)
    assert summary.mean_min_time_to_collision_s == pytest.approx(1.5)  # the finite ones
    assert summary.min_min_time_to_collision_s == pytest.approx(0.5)
    assert (summary.robot_caused_contacts, summary.person_caused_contacts) == (1, 2)
    assert summary.robot_contact_task_fraction == pytest.approx(0.25)
    assert summary.person_contact_task_fraction == pytest.approx(0.25)
    assert summary.max_personal_time_s == pytest.approx(4.0)
    empty = summarize_social([]).to_dict()
    assert empty["tasks"] == 0 and empty["mean_min_distance_m"] is None


def test_recorder_builds_the_trajectory_and_shapes_are_checked() -> None:
    recorder = TrajectoryRecorder(0.2, [0.25])
    for k in range(3):
        recorder.record(0.1 * k, (0.1 * k, 0.0), 0.0, (1.0, 0.0), np.array([[2.0, 0.0]]), np.zeros((1, 2)))
    trajectory = recorder.trajectory()
    assert trajectory.people_xy_m.shape == (3, 1, 2)
    assert min_distance_m(trajectory) == pytest.approx(2.0 - 0.2 - 0.2)
    with pytest.raises(ParameterError, match="shape"):
        SocialTrajectory(**{**trajectory.__dict__, "robot_yaw_rad": np.zeros(2)})
    with pytest.raises(ParameterError, match="increase"):
        SocialTrajectory(**{**trajectory.__dict__, "times_s": np.array([0.0, 0.0, 0.1])})


@settings(max_examples=40, deadline=None)
@given(
    offset=st.tuples(st.floats(-5, 5), st.floats(-5, 5)),
    velocity=st.tuples(st.floats(-3, 3), st.floats(-3, 3)),
    reach=st.floats(0.1, 1.0),
)
def test_time_to_collision_is_when_the_discs_touch(offset, velocity, reach) -> None:
    ttc = float(time_to_collision_s(np.array(offset), np.array(velocity), np.array(reach)))
    assert ttc > 0.0
    if math.hypot(*offset) <= reach:
        assert ttc == math.inf  # already touching: a contact, not a forecast
    elif math.isfinite(ttc):
        at = np.array(offset) + ttc * np.array(velocity)
        assert math.hypot(*at) == pytest.approx(reach, abs=1e-6)
        # and not before: half-way there they were farther apart
        half = np.array(offset) + 0.5 * ttc * np.array(velocity)
        assert math.hypot(*half) > reach - 1e-9
    else:
        # never closer than reach along the ray of times >= 0
        times = np.linspace(0.0, 10.0, 201)
        path = np.array(offset)[None, :] + times[:, None] * np.array(velocity)[None, :]
        assert np.hypot(path[:, 0], path[:, 1]).min() >= reach - 1e-6
