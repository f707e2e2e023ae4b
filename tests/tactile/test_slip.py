"""The equations of chapter 5 on hand-made arrays with known answers."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal

from app.errors import SketchbotInputError
from app.tactile.slip import (
    SlipParams,
    StreamingDetector,
    cross_correlation,
    detect,
    first_frequency_component,
)
from app.tactile.synthetic import gaussian_patch, slide

PAD = (14, 6)


def test_eq_5_1_is_pearson_against_the_first_non_zero_frame() -> None:
    rng = np.random.default_rng(0)
    frames = rng.random((5, *PAD))
    frames[0] = 0.0
    r = detect(frames, 20.0).coefficient
    assert r[0] == 1.0  # before contact
    for t in range(1, 5):
        assert r[t] == pytest.approx(np.corrcoef(frames[1].ravel(), frames[t].ravel())[0, 1], abs=1e-12)


def test_eq_5_2_is_the_first_dft_bin_of_the_last_k_coefficients() -> None:
    r = np.array([1.0, 0.99, 0.97, 0.94, 0.9, 0.85])
    f1 = first_frequency_component(r, 4)
    for t in range(3, 6):
        assert f1[t] == pytest.approx(abs(np.fft.fft(r[t - 3 : t + 1])[1]), abs=1e-12)
    assert f1[0] == 0.0  # padded with r[0]: a constant window


def test_eq_5_3_matches_scipy_correlate() -> None:
    rng = np.random.default_rng(1)
    x, y = rng.random(PAD), rng.random((3, *PAD))
    c = cross_correlation(y, x)
    for i in range(3):
        np.testing.assert_allclose(c[i], scipy.signal.correlate(y[i], x, mode="full"), atol=1e-10)


@pytest.mark.parametrize("shift", [0.0, 0.1, 0.25, 0.4, 0.5, 0.63, 0.8, 1.37])
def test_a_patch_shifted_by_sub_taxel_amounts(shift: float) -> None:
    path = np.array([[0.0, 0.0], [shift, 0.3 * shift]])
    frames = slide(PAD, (6.0, 2.5), path, sigma=1.0)
    ours = detect(frames, 20.0).displacement_mm[-1] / 3.4
    seed = detect(frames, 20.0, SlipParams(subtaxel=False)).displacement_mm[-1] / 3.4
    assert np.abs(ours - path[-1]).max() < 0.03
    assert np.abs(seed - path[-1]).max() <= 0.5 + 1e-9
    assert np.all(seed == np.round(seed))  # the seed's displacement is a whole number of taxels


def test_a_constant_array_neither_slips_nor_moves() -> None:
    for frames in (np.full((30, *PAD), 7.0), np.repeat(gaussian_patch(PAD, (6, 2.5))[None], 30, axis=0)):
        for p in (SlipParams(), SlipParams(subtaxel=False)):
            tr = detect(frames, 20.0, p)
            assert not tr.slip.any() and tr.onset_s is None
            np.testing.assert_allclose(tr.coefficient, 1.0, atol=1e-12)
            np.testing.assert_allclose(tr.displacement_mm, 0.0, atol=1e-9)
            np.testing.assert_allclose(tr.velocity_mm_s, 0.0, atol=1e-9)


def test_streaming_gives_the_batch_numbers() -> None:
    t = np.arange(200) / 47.0
    prog = np.clip((t - 1.0) / 3.0, 0, 1)
    frames = slide(PAD, (2.0, 2.5), np.stack([prog * 8.0, prog * 0.5], 1), noise=0.01, seed=3)
    for p in (SlipParams(), SlipParams(subtaxel=False)):
        tr = detect(frames, 47.0, p)
        sd = StreamingDetector(PAD, 47.0, p)
        for i, f in enumerate(frames):
            slip, d, v = sd.push(f)
            assert slip == tr.slip[i]
            np.testing.assert_allclose(d, tr.displacement_mm[i], atol=1e-9)
            np.testing.assert_allclose(v, tr.velocity_mm_s[i], atol=1e-6)


@pytest.mark.parametrize(
    ("frames", "rate", "params"),
    [
        (np.ones((5, 14)), 20.0, {}),
        (np.full((5, 14, 6), np.nan), 20.0, {}),
        (np.zeros((5, 14, 6)), 20.0, {}),
        (np.ones((5, 14, 6)), 0.0, {}),
        (np.ones((5, 14, 6)), 20.0, {"k": 1}),
    ],
)
def test_bad_input_is_a_clear_error(frames: np.ndarray, rate: float, params: dict) -> None:
    with pytest.raises(SketchbotInputError):
        detect(frames, rate, SlipParams(**params))
