import json
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from robot_nav.errors import ParameterError
from robot_nav.sweep.metrics import OUTCOMES, SweepStats, spl, sweep_stats, wilson_interval


def row(outcome, spl_value=0.0, arrival_s=None, collisions=0, path_ratio=None, clearance_m=0.5, task=0):
    """A sweep row with only the fields that matter here filled in by hand."""
    return {
        "task": task,
        "seed": 0,
        "scenario": "test",
        "start": [0.0, 0.0, 0.0],
        "goal": [1.0, 1.0],
        "outcome": outcome,
        "arrival_time_s": arrival_s,
        "sim_time_s": 10.0,
        "wall_time_s": 0.1,
        "collisions": [
            {
                "time_s": 1.0,
                "position": [0.5, 0.5],
                "robot_geom": "base",
                "other_geom": "wall",
                "other_body": "world",
                "penetration_m": 0.001,
            }
        ]
        * collisions,
        "distance_travelled_m": 1.0,
        "shortest_path_m": 1.0,
        "spl": spl_value,
        "path_ratio": path_ratio,
        "min_clearance_m": clearance_m,
        "plan": None,
        "error": None,
        "trajectory_xy": [],
    }


# ---------------------------------------------------------------------------- SPL


def test_spl_reached_longer_than_shortest():
    assert spl(True, 4.0, 5.0) == pytest.approx(0.8)


def test_spl_reached_shorter_than_shortest_is_one():
    # the grid's shortest path can be a little longer than the driven one (corner cutting)
    assert spl(True, 4.0, 3.9) == 1.0
    assert spl(True, 4.0, 4.0) == 1.0


def test_spl_not_reached_is_zero():
    assert spl(False, 4.0, 5.0) == 0.0
    assert spl(False, 4.0, 1.0) == 0.0


def test_spl_start_on_goal():
    assert spl(True, 0.0, 0.0) == 1.0
    assert spl(True, 0.0, 0.5) == 0.0


@pytest.mark.parametrize(
    ("shortest_m", "travelled_m"),
    [(-1.0, 2.0), (2.0, -0.1), (math.nan, 1.0), (1.0, math.inf), (math.inf, 1.0)],
)
@pytest.mark.parametrize("reached", [True, False])
def test_spl_bad_lengths_raise(reached, shortest_m, travelled_m):
    with pytest.raises(ParameterError):
        spl(reached, shortest_m, travelled_m)


@given(
    st.booleans(),
    st.floats(0.0, 1e6, allow_nan=False),
    st.floats(0.0, 1e6, allow_nan=False),
)
def test_spl_in_unit_interval(reached, shortest_m, travelled_m):
    assert 0.0 <= spl(reached, shortest_m, travelled_m) <= 1.0


# ---------------------------------------------------------------------------- Wilson


def test_wilson_eight_of_ten():
    lower, upper = wilson_interval(8, 10)
    assert lower == pytest.approx(0.4902, abs=1e-4)
    assert upper == pytest.approx(0.9433, abs=1e-4)


def test_wilson_hand_computed_one_of_four():
    # p = 0.25, n = 4, z = 1.96: centre (0.25 + 0.4802) / 1.9604, half 0.99980 * sqrt(0.046875 + 0.060025)
    z = 1.96
    lower, upper = wilson_interval(1, 4, z)
    centre = (0.25 + z * z / 8) / (1 + z * z / 4)
    half = z / (1 + z * z / 4) * math.sqrt(0.25 * 0.75 / 4 + z * z / 64)
    assert (lower, upper) == pytest.approx((centre - half, centre + half))
    assert lower == pytest.approx(0.0456, abs=1e-4)
    assert upper == pytest.approx(0.6994, abs=1e-4)


def test_wilson_extremes():
    lower, upper = wilson_interval(0, 10)
    assert lower == 0.0
    assert upper == pytest.approx(0.2775, abs=1e-4)
    lower, upper = wilson_interval(10, 10)
    assert upper == 1.0
    assert lower == pytest.approx(0.7225, abs=1e-4)


def test_wilson_no_trials():
    assert wilson_interval(0, 0) == (0.0, 1.0)


@pytest.mark.parametrize(("successes", "trials"), [(11, 10), (-1, 10), (0, -1), (1, 0)])
def test_wilson_bad_counts_raise(successes, trials):
    with pytest.raises(ParameterError):
        wilson_interval(successes, trials)


@pytest.mark.parametrize("z", [0.0, -1.0, math.nan, math.inf])
def test_wilson_bad_z_raises(z):
    with pytest.raises(ParameterError):
        wilson_interval(1, 2, z)


@st.composite
def counts(draw):
    trials = draw(st.integers(0, 100_000))
    return draw(st.integers(0, trials)), trials


@given(counts())
def test_wilson_within_unit_interval_and_contains_estimate(successes_trials):
    successes, trials = successes_trials
    lower, upper = wilson_interval(successes, trials)
    assert 0.0 <= lower <= upper <= 1.0
    if trials:
        assert lower <= successes / trials <= upper


@given(st.integers(1, 50), st.integers(0, 50), st.integers(2, 20))
def test_wilson_narrows_with_more_trials_at_a_fixed_rate(trials, successes, factor):
    successes = min(successes, trials)
    lower, upper = wilson_interval(successes, trials)
    more_lower, more_upper = wilson_interval(successes * factor, trials * factor)
    assert more_upper - more_lower < upper - lower


# ---------------------------------------------------------------------------- sweep_stats


def hand_made_rows():
    return [
        row("reached", 1.0, arrival_s=10.0, path_ratio=1.1, clearance_m=0.40, task=0),
        row("reached", 0.8, arrival_s=20.0, path_ratio=1.3, clearance_m=0.30, task=1),
        row("reached", 0.5, arrival_s=30.0, path_ratio=1.2, collisions=1, clearance_m=0.05, task=2),
        row("reached", 0.9, arrival_s=40.0, path_ratio=None, clearance_m=None, task=3),
        row("collision", 0.0, collisions=2, clearance_m=0.0, task=4),
        row("timeout", 0.0, clearance_m=0.2, task=5),
        row("no_path", 0.0, clearance_m=None, task=6),
        row("error", 0.0, clearance_m=0.25, task=7),
    ]


def test_sweep_stats_hand_made():
    stats = sweep_stats(hand_made_rows())
    assert stats.tasks == 8
    assert list(stats.outcomes) == list(OUTCOMES)
    assert stats.outcomes == {"reached": 4, "collision": 1, "timeout": 1, "no_path": 1, "error": 1}
    assert stats.success_rate == 0.5
    assert stats.success_ci95 == wilson_interval(4, 8)
    assert stats.collided_tasks == 2
    assert stats.collision_rate == 0.25
    assert stats.spl_mean == pytest.approx((1.0 + 0.8 + 0.5 + 0.9) / 8)
    assert stats.arrival_time_s["mean"] == pytest.approx(25.0)
    assert stats.arrival_time_s["median"] == pytest.approx(25.0)
    # linear interpolation: rank 0.95 * 3 = 2.85 between 30 and 40
    assert stats.arrival_time_s["p95"] == pytest.approx(38.5)
    assert stats.path_ratio_median == pytest.approx(1.2)
    assert stats.min_clearance_m == 0.0


def test_sweep_stats_p95_is_numpys_default():
    arrivals = [3.0, 1.0, 7.5, 2.25, 9.0, 4.0, 5.5]
    stats = sweep_stats([row("reached", 1.0, arrival_s=a) for a in arrivals])
    assert stats.arrival_time_s["p95"] == pytest.approx(float(np.percentile(arrivals, 95)))
    assert stats.arrival_time_s["median"] == 4.0


def test_sweep_stats_empty():
    stats = sweep_stats([])
    assert stats.tasks == 0
    assert stats.outcomes == dict.fromkeys(OUTCOMES, 0)
    assert stats.success_rate == 0.0
    assert stats.collision_rate == 0.0
    assert stats.spl_mean == 0.0
    assert stats.success_ci95 == (0.0, 1.0)
    assert stats.arrival_time_s == {"mean": None, "median": None, "p95": None}
    assert stats.path_ratio_median is None
    assert stats.min_clearance_m is None


def test_sweep_stats_none_reached():
    stats = sweep_stats([row("timeout"), row("collision", collisions=1)])
    assert stats.arrival_time_s == {"mean": None, "median": None, "p95": None}
    assert stats.path_ratio_median is None
    assert stats.success_ci95[0] == 0.0


def test_sweep_stats_to_dict_is_json_ready():
    stats = sweep_stats(hand_made_rows())
    data = stats.to_dict()
    assert json.loads(json.dumps(data)) == data
    assert data["success_ci95"] == list(stats.success_ci95)
    assert list(data["outcomes"]) == list(OUTCOMES)
    assert isinstance(stats, SweepStats)


def test_sweep_stats_unknown_outcome_raises():
    with pytest.raises(ParameterError, match="row 1"):
        sweep_stats([row("reached", 1.0, arrival_s=1.0), row("invalid")])


def test_sweep_stats_missing_key_raises():
    broken = row("reached", 1.0, arrival_s=1.0)
    del broken["spl"]
    with pytest.raises(ParameterError, match="'spl'"):
        sweep_stats([broken])
