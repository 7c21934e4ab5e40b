"""The lidar's faults (issue 26): a ray that gets no return, a scan that is lost and a
scanner mounted off its site, each seeded and off by default; one bad value per key."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.scenario import load_scenario
from robot_nav.sensors.lidar import LidarParams
from tests.sensors.test_lidar import SENSOR_YAW, _distance_to_walls, _lidar
from tests.sweep.scenes import ROOM_XML

RAYS = 360


def _scans(params: LidarParams, count: int) -> list:
    lidar, data = _lidar(params)
    scans = []
    for _ in range(count):
        scans.append(lidar.scan(data))
        data.time += 1.0 / params.rate_hz
    return scans


def _binomial_bounds(trials: int, probability: float) -> tuple[float, float]:
    """A band of five standard deviations round the expected share (the test is
    seeded, so it cannot flicker; the band says the share is what was asked)."""
    spread = 5.0 * math.sqrt(probability * (1.0 - probability) / trials)
    return probability - spread, probability + spread


def test_without_faults_a_scan_is_what_it_always_was() -> None:
    plain, faulty_off = (
        _scans(LidarParams(rays=RAYS), 5)[-1],
        _scans(LidarParams(rays=RAYS, ray_dropout=0.0, scan_dropout=0.0, mount_error=(0, 0, 0)), 5)[-1],
    )
    np.testing.assert_array_equal(plain.ranges_m, faulty_off.ranges_m)


def test_a_dropped_ray_reads_no_return_at_the_asked_rate_and_the_noise_is_unchanged() -> None:
    scans = _scans(LidarParams(rays=RAYS, ray_dropout=0.2, seed=4), 40)
    lost = np.concatenate([np.isinf(scan.ranges_m) for scan in scans])  # the room's walls are all in range
    low, high = _binomial_bounds(lost.size, 0.2)
    assert low <= lost.mean() <= high
    assert all(np.all(scan.geom_ids[np.isinf(scan.ranges_m)] == -1) for scan in scans)
    plain = _scans(LidarParams(rays=RAYS, seed=4), 40)
    for faulty, clean in zip(scans, plain, strict=True):  # the kept rays carry the same noise
        kept = np.isfinite(faulty.ranges_m)
        np.testing.assert_array_equal(faulty.ranges_m[kept], clean.ranges_m[kept])
    again = _scans(LidarParams(rays=RAYS, ray_dropout=0.2, seed=4), 40)
    assert all(np.array_equal(a.ranges_m, b.ranges_m) for a, b in zip(scans, again, strict=True))


def test_a_lost_scan_is_none_at_the_asked_rate_and_the_schedule_goes_on() -> None:
    params = LidarParams(rays=8, scan_dropout=0.3, seed=2)
    lidar, data = _lidar(params)
    outcomes = []
    for _ in range(400):
        assert lidar.due(float(data.time))
        outcomes.append(lidar.scan(data) is None)
        assert not lidar.due(float(data.time))  # the next one is a period away, lost or not
        data.time += 1.0 / params.rate_hz
    low, high = _binomial_bounds(len(outcomes), 0.3)
    assert low <= np.mean(outcomes) <= high
    lidar.reset()
    data.time = 0.0
    first = [lidar.scan(data) is None for _ in range(20)]
    assert first == outcomes[:20]  # reseeded at every reset


def test_a_scanner_mounted_off_its_site_casts_from_where_it_sits_and_reports_the_site() -> None:
    forward_m, turn_rad = 0.3, 0.1
    lidar, data = _lidar(LidarParams(rays=72, noise_std_m=0.0, mount_error=(forward_m, 0.0, turn_rad)))
    scan = lidar.scan(data)
    true_lidar, _ = _lidar(LidarParams(rays=72, noise_std_m=0.0))
    site = true_lidar.scan(data)
    assert (scan.x_m, scan.y_m, scan.yaw_rad) == (site.x_m, site.y_m, site.yaw_rad)  # what the robot believes
    np.testing.assert_allclose(scan.angles_rad, site.angles_rad)
    # the ray reported straight ahead was cast from 0.3 m further on, 0.1 rad to the left
    ahead = int(np.argmin(np.abs(scan.angles_rad - SENSOR_YAW)))
    shifted_x = 0.5 + forward_m * math.cos(SENSOR_YAW)
    shifted_y = -0.3 + forward_m * math.sin(SENSOR_YAW)
    angle = SENSOR_YAW + turn_rad
    hits = []
    for wall, along, start in ((2.0, math.cos(angle), shifted_x), (2.0, math.sin(angle), shifted_y)):
        if along > 1e-12:
            hits.append((wall - start) / along)
    assert scan.ranges_m[ahead] == pytest.approx(min(hits), abs=1e-9)
    assert scan.ranges_m[ahead] != pytest.approx(_distance_to_walls(SENSOR_YAW), abs=1e-3)


@pytest.mark.parametrize(
    ("body", "key"),
    [
        ("{ray_dropout: 1.5}", "sensors.lidar.ray_dropout"),
        ("{scan_dropout: -0.1}", "sensors.lidar.scan_dropout"),
        ("{mount_error: [0.1, 0.0]}", "sensors.lidar.mount_error"),
        ("{mount_error: [0.1, .inf, 0.0]}", "sensors.lidar.mount_error"),
    ],
)
def test_a_bad_fault_value_is_one_line_naming_the_key(tmp_path: Path, body: str, key: str) -> None:
    (tmp_path / "room.xml").write_text(ROOM_XML)
    path = tmp_path / "task.yaml"
    path.write_text(
        f"scene: room.xml\nstart: [-1.0, 0.0, 0.0]\ngoal: [1.0, 0.0]\nsensors: {{lidar: {body}}}\n"
    )
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    text = str(caught.value)
    assert "task.yaml" in text and f"'{key}'" in text and "\n" not in text


def test_the_params_refuse_a_probability_over_one() -> None:
    with pytest.raises(ParameterError, match="ray_dropout"):
        LidarParams(ray_dropout=2.0)
