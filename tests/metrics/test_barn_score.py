"""The BARN score on hand numbers: success x optimal / clip(actual, 2 x optimal, 8 x optimal)."""

from __future__ import annotations

import pytest

from robot_nav.errors import ParameterError
from robot_nav.metrics import BarnScoreParams, barn_score, optimal_time_s


def test_the_optimal_time_is_the_shortest_path_at_top_speed() -> None:
    assert optimal_time_s(10.0, 0.5) == 20.0
    with pytest.raises(ParameterError, match="speed must be positive"):
        optimal_time_s(10.0, 0.0)
    with pytest.raises(ParameterError, match="shortest path length"):
        optimal_time_s(-1.0, 0.5)


@pytest.mark.parametrize(
    ("actual_s", "score"),
    [
        (25.0, 0.5),  # faster than twice the optimal 20 s: clipped up to 40 s
        (40.0, 0.5),
        (50.0, 0.4),  # 20 / 50
        (100.0, 0.2),
        (160.0, 0.125),  # 8 x optimal
        (500.0, 0.125),  # slower: clipped down to 160 s
    ],
)
def test_a_successful_run_scores_optimal_over_its_clipped_time(actual_s: float, score: float) -> None:
    assert barn_score(True, 10.0, 0.5, actual_s) == pytest.approx(score)


def test_a_failed_run_scores_nothing_whatever_its_time() -> None:
    assert barn_score(False, 10.0, 0.5, 30.0) == 0.0
    assert barn_score(False, 10.0, 0.5, None) == 0.0


def test_other_clip_factors() -> None:
    # clipped at 4 x optimal instead: 20 s optimal, 50 s actual -> 20 / 80
    assert barn_score(True, 10.0, 0.5, 50.0, BarnScoreParams(min_factor=4.0)) == pytest.approx(0.25)
    with pytest.raises(ParameterError, match="min_factor <= max_factor"):
        BarnScoreParams(min_factor=9.0)


def test_a_success_needs_a_time_and_a_task_of_some_length() -> None:
    with pytest.raises(ParameterError, match="needs its time"):
        barn_score(True, 10.0, 0.5, None)
    with pytest.raises(ParameterError, match="positive optimal time"):
        barn_score(True, 0.0, 0.5, 3.0)
