from __future__ import annotations

import cv2
import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.motion.binarize import ExtractParams, binarize, global_binarize, local_binarize, otsu_threshold, to_grey


def otsu_by_definition(grey: np.ndarray) -> int:
    """Otsu's threshold from its definition (the code OpenCV's call replaced): the first grey level t that
    maximises w0 w1 (mu0 - mu1)^2 over the histogram, class 0 = levels <= t; 0 when no t splits the image."""
    hist = np.bincount(grey.ravel(), minlength=256).astype(np.float64)
    levels = np.arange(256, dtype=np.float64)
    w0 = np.cumsum(hist)
    m0 = np.cumsum(hist * levels)
    w1 = hist.sum() - w0
    with np.errstate(divide="ignore", invalid="ignore"):
        between = w0 * w1 * (m0 / w0 - (m0[-1] - m0) / w1) ** 2
    return int(np.argmax(np.nan_to_num(between, nan=-1.0)))


def _images() -> dict[str, np.ndarray]:
    rng = np.random.default_rng(0)
    bimodal = np.concatenate([rng.normal(60, 10, 5000), rng.normal(190, 15, 7000)]).clip(0, 255).astype(np.uint8)
    few_lines = np.full((300, 400), 250, np.uint8)
    cv2.line(few_lines, (10, 10), (390, 290), 20, 2)
    few_lines = (few_lines.astype(int) + rng.integers(-4, 5, few_lines.shape)).clip(0, 255).astype(np.uint8)
    two_levels = np.where(rng.random((50, 60)) < 0.3, 40, 210).astype(np.uint8)
    one_dot = np.full((20, 20), 255, np.uint8)
    one_dot[3, 4] = 0
    return {
        "bimodal": bimodal.reshape(100, 120),
        "uniform noise": rng.integers(0, 256, (80, 90)).astype(np.uint8),
        "a few lines on paper": few_lines,
        "two grey levels": two_levels,
        "one dark pixel": one_dot,
        "constant black": np.zeros((30, 30), np.uint8),
        "constant grey": np.full((30, 30), 128, np.uint8),
        "constant white": np.full((30, 30), 255, np.uint8),
        "ramp": np.tile(np.arange(256, dtype=np.uint8), (4, 1)),
    }


@pytest.mark.parametrize("name", list(_images()))
def test_otsu_is_the_definitions_threshold(name):
    grey = _images()[name]
    assert otsu_threshold(grey) == otsu_by_definition(grey)


def test_otsu_on_two_grey_levels_and_a_constant_image():
    two = np.where(np.arange(100).reshape(10, 10) < 30, 40, 210).astype(np.uint8)
    assert otsu_threshold(two) == 40  # the first level of the plateau 40..209: only the dark level is ink
    assert (global_binarize(two, ExtractParams()) == (two == 40)).all()
    assert not global_binarize(np.full((10, 10), 90, np.uint8), ExtractParams()).any()  # no contrast, no ink


def test_otsu_on_the_line_art(line_art):
    assert otsu_threshold(line_art) == otsu_by_definition(line_art)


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
