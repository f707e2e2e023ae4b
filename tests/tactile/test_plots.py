"""The Fig. 5.6-5.17-like PNGs, with and without the truth."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.errors import SketchbotInputError
from app.tactile.plots import Truth, plot_track
from app.tactile.slip import detect
from app.tactile.synthetic import slide

ARTIFACTS = Path(__file__).resolve().parent.parent / "artifacts"


def test_plot_with_the_truth() -> None:
    rate = 47.0
    t = np.arange(250) / rate
    prog = np.clip((t - 1.0) / 3.0, 0, 1)
    path = np.stack([prog * 6.0, prog * 0.5], 1)
    track = detect(slide((14, 6), (3.0, 2.5), path, noise=0.01, seed=11), rate)
    truth = Truth.from_json({"time_s": t.tolist(), "displacement_mm": (path * 3.4).tolist(),
                             "velocity_mm_s": np.gradient(path * 3.4, t, axis=0).tolist(), "onset_s": 1.0})
    png = plot_track(track, truth, title="a 20.4 mm slide")
    img = Image.open(io.BytesIO(png))
    assert img.format == "PNG" and img.size[0] > 600 and img.size[1] > 700  # four panels
    ARTIFACTS.mkdir(exist_ok=True)
    (ARTIFACTS / "tactile_plot.png").write_bytes(png)
    flat = plot_track(detect(np.ones((30, 14, 6)) + np.eye(14, 6)[None], 20.0))
    assert Image.open(io.BytesIO(flat)).size[1] < img.size[1]  # no motion, no truth: two panels


@pytest.mark.parametrize(
    "doc",
    [{}, {"time_s": "soon"}, {"time_s": [0, 1], "displacement_mm": [[0, 0]]}, {"time_s": [0, float("nan")]}],
)
def test_a_bad_truth_is_an_input_error(doc: dict) -> None:
    with pytest.raises(SketchbotInputError, match="truth"):
        Truth.from_json(doc)
