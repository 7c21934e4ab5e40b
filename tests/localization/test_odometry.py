"""Localisation by wheel odometry (issue 26): the estimate follows the truth on a clean
straight drive and drifts when the wheels slip; encoder and gyro faults are seeded; the
stack senses from its estimate; the default knows the truth and writes nothing new."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from robot_nav.control.base import VelocityCommand
from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.geometry import Pose2D
from robot_nav.localization.frames import into_belief
from robot_nav.localization.params import LocalizationParams
from robot_nav.scenario import load_scenario
from robot_nav.sensors.lidar import LidarScan
from robot_nav.sim.episode import Episode, run_episode
from robot_nav.sim.first_plan import plan_episode
from robot_nav.sim.world import World, build_world
from robot_nav.sweep.backends import LocalBackend
from robot_nav.sweep.runner import run_sweep
from robot_nav.sweep.spec import load_sweep
from tests.sweep.scenes import walled_room, write_room_sweep

HALL = walled_room("hall", 4.0, 1.5)


def _scenario(folder: Path, body: str = ""):
    (folder / "hall.xml").write_text(HALL)
    path = folder / "task.yaml"
    path.write_text(
        f"scene: hall.xml\nstart: [-3.0, 0.0, 0.0]\ngoal: [3.0, 0.0]\nlimits: {{time: 60}}\n{body}"
    )
    return load_scenario(path)


@pytest.fixture(scope="module")
def hall(tmp_path_factory: pytest.TempPathFactory) -> tuple[World, object]:
    scenario = _scenario(tmp_path_factory.mktemp("hall"), "localization: {mode: odometry}\n")
    return build_world(scenario.world), scenario


def _drive(world: World, scenario, command: VelocityCommand, ticks: int) -> Episode:
    episode = Episode(world, reference=False)
    episode.reset(scenario)
    for _ in range(ticks):
        episode.step(command)
    return episode


def _error_m(episode: Episode) -> float:
    observation = episode.observation()
    estimate = observation.estimated_pose
    assert estimate is not None
    return math.hypot(estimate.x_m - observation.pose.x_m, estimate.y_m - observation.pose.y_m)


def test_on_a_clean_straight_drive_the_estimate_follows_the_truth(hall) -> None:
    world, scenario = hall
    episode = _drive(world, scenario, VelocityCommand(0.3, 0.0), 80)  # 4 s, about 1.2 m
    observation = episode.observation()
    driven_m = observation.pose.x_m - scenario.start.x_m
    assert driven_m > 1.0
    assert _error_m(episode) < 0.01 * driven_m  # within a centimetre a metre
    assert abs(observation.estimated_pose.yaw_rad - observation.pose.yaw_rad) < 0.01


def test_when_the_wheels_slip_the_estimate_drifts(hall) -> None:
    world, scenario = hall
    clean = _error_m(_drive(world, scenario, VelocityCommand(0.3, 0.0), 80))
    model = world.scene.model
    friction = model.geom_friction.copy()
    try:
        model.geom_friction[:] = [0.02, 0.005, 0.0001]  # ice (a contact takes the larger friction)
        slipping = _drive(world, scenario, VelocityCommand(0.3, 0.0), 80)
        assert _error_m(slipping) > 0.1 and _error_m(slipping) > 10 * clean
    finally:
        model.geom_friction[:] = friction


def test_encoder_and_gyro_faults_are_seeded(tmp_path: Path) -> None:
    faults = "encoder_ticks: 512, encoder_noise: 0.01, gyro: true, gyro_noise: 0.02"
    body = f"localization: {{mode: odometry, {faults}}}\n"
    scenario = _scenario(tmp_path, body)
    world = build_world(scenario.world)
    runs = [run_episode(plan_episode(world, scenario)) for _ in range(2)]
    assert runs[0].localization == runs[1].localization
    assert np.array_equal(runs[0].trajectory, runs[1].trajectory)
    other = replace(
        scenario,
        episode=replace(scenario.episode, localization=replace(scenario.episode.localization, seed=9)),
    )
    assert run_episode(plan_episode(world, other)).localization != runs[0].localization


def test_a_biased_gyro_drifts_the_heading_the_results_measure_it(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path, "localization: {mode: odometry, gyro: true, gyro_bias: 0.02}\n")
    result = run_episode(plan_episode(build_world(scenario.world), scenario))
    section = result.localization
    assert section is not None and section["mode"] == "odometry"
    assert section["yaw_rmse_rad"] > 0.05 and section["max_error_m"] >= section["rmse_m"] > 0.0
    assert set(section) == {"mode", "rmse_m", "max_error_m", "final_error_m", "yaw_rmse_rad", "drift_per_m"}
    assert result.to_dict()["localization"] == section


def test_the_default_knows_the_truth_and_writes_no_localization(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path)
    world = build_world(scenario.world)
    episode = Episode(world)
    observation = episode.reset(scenario)
    assert observation.estimated_pose is None and observation.estimated_velocity is None
    result = run_episode(plan_episode(world, scenario))
    assert result.localization is None and "localization" not in result.to_dict()


def test_readings_move_into_the_belief_rigidly() -> None:
    truth, estimate = Pose2D(1.0, 2.0, 0.3), Pose2D(1.2, 1.9, 0.5)
    angles = np.array([0.0, 1.0, 2.5])
    scan = LidarScan(0.0, 1.1, 2.0, 0.3, angles + 0.3, np.array([1.0, 2.0, 0.5]))
    moved, _ = into_belief(scan, None, truth, estimate)
    assert moved is not None

    # a hit's position relative to the robot is the same in either frame
    def relative(points: np.ndarray, pose: Pose2D) -> np.ndarray:
        offsets = points - (pose.x_m, pose.y_m)
        cos_yaw, sin_yaw = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
        return offsets @ np.array([[cos_yaw, -sin_yaw], [sin_yaw, cos_yaw]])

    np.testing.assert_allclose(relative(moved.hits_m(), estimate), relative(scan.hits_m(), truth), atol=1e-12)
    assert moved.yaw_rad == pytest.approx(0.5)
    assert into_belief(scan, None, truth, truth)[0] is scan


@pytest.mark.parametrize(
    ("body", "key"),
    [
        ("localization: {mode: amcl}", "localization.mode"),
        ("localization: {mode: odometry, encoder_ticks: -4}", "localization.encoder_ticks"),
        ("localization: {encoder_noise: .nan}", "localization.encoder_noise"),
        ("localization: {gyro: sometimes}", "localization.gyro"),
        ("localization: {gyro_noise: -0.1}", "localization.gyro_noise"),
        ("localization: {odometer: true}", "localization.odometer"),
    ],
)
def test_a_bad_localization_value_is_one_line_naming_the_key(tmp_path: Path, body: str, key: str) -> None:
    with pytest.raises(ScenarioError) as caught:
        _scenario(tmp_path, body + "\n")
    text = str(caught.value)
    assert "task.yaml" in text and f"'{key}'" in text and "\n" not in text


def test_the_params_refuse_a_mode_that_does_not_exist() -> None:
    with pytest.raises(ParameterError, match="mode"):
        LocalizationParams(mode="slam")


def test_sweep_rows_and_summary_carry_the_errors_only_where_the_robot_estimated(tmp_path: Path) -> None:
    tasks = "tasks: {count: 2, seed: 3, min_distance: 1.5, clearance: 0.3}\n"
    runs = {}
    for name, body in (("odometry", "localization: {mode: odometry}\n"), ("truth", "")):
        folder = tmp_path / name
        folder.mkdir()
        with LocalBackend(workers=1) as backend:
            runs[name] = run_sweep(
                load_sweep(write_room_sweep(folder, tasks + body)), folder / "out", backend
            )
    estimated = runs["odometry"]
    sections = [row["localization"] for row in estimated.rows]
    figures = estimated.summary.to_dict()["localization"]
    assert figures["modes"] == ["odometry"] and figures["tasks"] == 2
    assert figures["rmse_mean_m"] == pytest.approx(sum(s["rmse_m"] for s in sections) / 2)
    assert figures["max_error_m"] == max(s["max_error_m"] for s in sections)
    truth = runs["truth"]
    assert "localization" not in truth.summary.to_dict() and all(
        "localization" not in row for row in truth.rows
    )
