"""Bad video values are one line naming the option that sets them."""

from __future__ import annotations

import pytest

from robot_nav.errors import RenderError
from robot_nav.render.video import VideoParams, VideoSpec


@pytest.mark.parametrize(
    ("values", "option"),
    [
        ({"width": 7}, "--width"),
        ({"height": 0}, "--height"),
        ({"fps": 0.0}, "--fps"),
        ({"camera": "top"}, "top"),
    ],
)
def test_bad_video_params_name_their_option(values: dict[str, object], option: str) -> None:
    with pytest.raises(RenderError, match=option) as caught:
        VideoParams(**values)  # type: ignore[arg-type]
    assert "\n" not in str(caught.value)


def test_a_sweep_records_every_nth_task_with_n_at_least_one() -> None:
    with pytest.raises(RenderError, match="--video-every N"):
        VideoSpec(every=0)
    assert [VideoSpec(every=3).records(task) for task in range(4)] == [True, False, False, True]
