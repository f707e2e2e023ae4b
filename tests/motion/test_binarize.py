from __future__ import annotations

import cv2
import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.motion.binarize import ExtractParams, binarize, global_binarize, local_binarize, otsu_threshold, to_grey


def test_otsu_matches_opencv():
    rng = np.random.default_rng(0)
    img = np.concatenate([rng.normal(60, 10, 5000), rng.normal(190, 15, 7000)]).clip(0, 255).astype(np.uint8)
    img = img.reshape(100, 120)
    cv_t, _ = cv2.threshold(img, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    assert abs(otsu_threshold(img) - cv_t) <= 1


def test_local_binarization_finds_a_faint_line_under_uneven_light():
    # a left-to-right illumination ramp 90..250 with a line 25 grey levels darker than its surroundings
    ramp = np.tile(np.linspace(90, 250, 400), (200, 1))
    ramp[98:102, :] -= 25
    grey = ramp.astype(np.uint8)
    local = local_binarize(grey, 4.0, ExtractParams())
    assert local[98:102, 20:380].mean() > 0.9
    assert local[150:190, :].mean() < 0.01
    # one global threshold cannot separate the line from the dark side of the page
    glob = global_binarize(grey, ExtractParams())
    assert glob[150:190, :100].mean() > 0.5 or glob[98:102, 300:].mean() < 0.5


def test_union_and_speck_removal():
    img = np.full((200, 200), 255, np.uint8)
    cv2.rectangle(img, (50, 50), (150, 150), 0, -1)  # a solid region: global binarization keeps its inside
    img[10, 10] = 0  # a one-pixel speck
    ink = binarize(img, 4.0, ExtractParams())
    assert ink[100, 100] and ink[50, 100]
    assert not ink[10, 10]
    only_local = binarize(img, 4.0, ExtractParams(use_global=False))
    assert not only_local[100, 100]  # adaptive thresholds see a flat dark interior as background


def test_to_grey_accepts_rgb_rgba_bool_float():
    rgb = np.zeros((10, 10, 3), np.uint8)
    assert to_grey(rgb).shape == (10, 10)
    rgba = np.zeros((10, 10, 4), np.uint8)  # fully transparent -> white paper
    assert to_grey(rgba).min() == 255
    assert to_grey(np.ones((5, 5), bool)).max() == 0
    assert to_grey(np.ones((5, 5)) * 1.0).min() == 255


@pytest.mark.parametrize("bad", [np.zeros((0, 5)), np.zeros((3, 3, 5), np.uint8), np.zeros(7)])
def test_bad_rasters(bad):
    with pytest.raises(SketchbotInputError):
        to_grey(bad)


def test_bad_params():
    with pytest.raises(SketchbotInputError, match="pen_width_mm"):
        ExtractParams(pen_width_mm=-1).validate()
    with pytest.raises(SketchbotInputError):
        ExtractParams(use_local=False, use_global=False).validate()
