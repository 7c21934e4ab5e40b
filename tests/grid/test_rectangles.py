"""The rectangle partition of a mask: exact cover, no overlap, long runs merged."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robot_nav.errors import ParameterError
from robot_nav.grid.rectangles import cover_with_rectangles, rectangles_mask


@settings(max_examples=150, deadline=None)
@given(
    arrays(np.bool_, st.tuples(st.integers(1, 24), st.integers(1, 24)), elements=st.booleans())
    | arrays(
        np.bool_,
        st.tuples(st.integers(1, 40), st.integers(1, 40)),
        elements=st.sampled_from([True] * 9 + [False]),
    )
)
def test_the_rectangles_cover_exactly_the_set_cells_once(mask: np.ndarray) -> None:
    rectangles = cover_with_rectangles(mask)
    assert rectangles.dtype == np.int64 and rectangles.shape[1] == 4
    assert np.all(rectangles[:, 0] < rectangles[:, 2]) and np.all(rectangles[:, 1] < rectangles[:, 3])
    assert np.all(rectangles >= 0)
    assert np.all(rectangles[:, 2] <= mask.shape[0]) and np.all(rectangles[:, 3] <= mask.shape[1])
    counts = rectangles_mask(rectangles, mask.shape)
    np.testing.assert_array_equal(counts, mask.astype(np.int64))  # every set cell once, no other


def test_hand_counted_shapes() -> None:
    assert cover_with_rectangles(np.zeros((3, 4), dtype=bool)).shape == (0, 4)
    assert cover_with_rectangles(np.ones((5, 7), dtype=bool)).tolist() == [[0, 0, 5, 7]]
    ell = np.array([[1, 1, 1, 1], [1, 0, 0, 0], [1, 0, 0, 0]], dtype=bool)  # row 0 at the bottom
    assert cover_with_rectangles(ell).tolist() == [[0, 0, 1, 4], [1, 0, 3, 1]]
    tall = np.array([[1, 0], [1, 0], [1, 1]], dtype=bool)
    assert cover_with_rectangles(tall).tolist() == [[0, 0, 3, 1], [2, 1, 3, 2]]  # the column in one
    ring = np.ones((4, 4), dtype=bool)
    ring[1:3, 1:3] = False
    assert len(cover_with_rectangles(ring)) == 4


def test_a_mask_must_be_two_dimensional() -> None:
    with pytest.raises(ParameterError, match="2-D mask"):
        cover_with_rectangles(np.ones(5, dtype=bool))
