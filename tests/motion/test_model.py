from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.motion.model import Drawing, pen_up_length


def test_strokes_become_read_only_float_copies_and_empty_ones_go():
    mine = np.array([[0, 0], [3, 4]])  # integers
    d = Drawing(100, 50, [mine, np.zeros((0, 2)), [[7.0, 7.0]]])
    assert len(d.strokes) == 2  # the empty stroke is left out, the dot kept
    assert all(s.dtype == np.float64 and s.shape[1] == 2 and s.flags.c_contiguous for s in d.strokes)
    mine[1] = [9, 9]  # the caller's array changes; the drawing's does not
    assert d.strokes[0].tolist() == [[0.0, 0.0], [3.0, 4.0]]
    with pytest.raises(ValueError, match="read-only"):
        d.strokes[0][0, 0] = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        d.strokes = []  # type: ignore[misc]
    assert d.pen_down_length() == pytest.approx(5.0)
    assert d.pen_up_length() == pytest.approx(np.hypot(4.0, 3.0))
    assert pen_up_length(d.strokes) == d.pen_up_length()


@pytest.mark.parametrize(("strokes", "match"), [
    ([np.zeros((3, 3))], r"stroke 0 must be an \(N, 2\) array of points, got shape \(3, 3\)"),
    ([np.zeros((2, 2)), np.zeros(4)], r"stroke 1 must be an \(N, 2\) array"),
    ([[]], r"stroke 0 must be an \(N, 2\) array"),
    ([np.zeros((2, 2)), np.array([[0.0, 1.0], [np.nan, 1.0]])], r"point 1 of stroke 1 has a non-finite coordinate"),
    ([np.array([[np.inf, 0.0]])], r"point 0 of stroke 0 has a non-finite coordinate"),
])
def test_bad_strokes_are_named(strokes, match):
    with pytest.raises(SketchbotInputError, match=match):
        Drawing(10, 10, strokes)


@pytest.mark.parametrize("size", [(0, 10), (10, -1), (float("nan"), 10), (10, float("inf")), (True, 10), ("10", 10)])
def test_bad_page_sizes(size):
    with pytest.raises(SketchbotInputError, match="page size must be positive millimetres"):
        Drawing(*size)


def test_a_replaced_drawing_is_checked_again():
    d = Drawing(10, 10, [np.zeros((2, 2))])
    with pytest.raises(SketchbotInputError, match="non-finite"):
        dataclasses.replace(d, strokes=[np.array([[0.0, np.inf]])])
    assert Drawing(np.float32(10), np.int64(5)).strokes == []
