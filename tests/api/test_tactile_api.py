"""POST /api/tactile/detect: an uploaded recording in, the per-frame JSON of `tactile detect` out."""

from __future__ import annotations

import base64
import io

import numpy as np
import pytest

from app.tactile.recording import Recording, save_csv
from app.tactile.slip import detect
from app.tactile.synthetic import slide
from tests.api.problems import is_problem


def _slide(frames: int = 120, rate: float = 47.0) -> np.ndarray:
    t = np.arange(frames) / rate
    prog = np.clip((t - 0.5) / 1.5, 0, 1)
    return slide((14, 6), (3.0, 2.5), np.stack([prog * 4.0, prog * 0.5], 1), noise=0.005, seed=4)


def _npy(a: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, a, allow_pickle=False)
    return buf.getvalue()


def test_an_npy_upload_gives_the_same_json_as_detect(client):
    frames = _slide()
    resp = client.post("/api/tactile/detect?rate=47", files={"file": ("slide.npy", _npy(frames))})
    assert resp.status_code == 200, resp.text
    doc = resp.json()
    want = detect(frames, 47.0)
    assert doc["frames"] == 120 and doc["shape"] == [14, 6] and doc["rate_hz"] == 47.0
    assert doc["onset_s"] == want.onset_s and doc["onset_s"] is not None
    np.testing.assert_allclose(doc["displacement_mm"], want.displacement_mm)
    assert doc["slip"] == want.slip.tolist()
    assert "plot_png" not in doc


def test_a_csv_upload_takes_its_rate_from_the_time_column_and_can_plot(client, tmp_path):
    frames = _slide(60, 20.0)
    path = tmp_path / "slide.csv"
    save_csv(path, Recording(frames, 20.0, np.arange(60) / 20.0))
    resp = client.post("/api/tactile/detect?plot=true&method=integer", files={"file": ("s.csv", path.read_bytes())})
    assert resp.status_code == 200, resp.text
    doc = resp.json()
    assert doc["rate_hz"] == pytest.approx(20.0) and doc["method"] == "correlation-integer"
    png = base64.b64decode(doc["plot_png"].split(",", 1)[1])
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_recordings_are_problems(client):
    cases = [
        ("a.npy", _npy(np.ones((5, 14))), "?rate=20"),  # wrong rank
        ("a.npy", _npy(np.full((5, 14, 6), np.nan)), "?rate=20"),
        ("a.npy", _npy(np.zeros((5, 14, 6))), "?rate=20"),  # no contact in any frame
        ("a.npy", _npy(np.ones((5, 14, 6))), ""),  # a .npy has no time column: the rate is needed
        ("a.npy", b"not an array", "?rate=20"),
        ("a.txt", b"0,1,2\n", ""),  # 2 values, not 84
        ("a.png", b"\x89PNG", "?rate=20"),
    ]
    for name, data, query in cases:
        problem = is_problem(client.post(f"/api/tactile/detect{query}", files={"file": (name, data)}), 422)
        assert name in problem["detail"] or "frame" in problem["detail"] or "rate" in problem["detail"]
    for query in ("?rate=0", "?rate=20&k=1", "?rate=20&eps=-1", "?rate=20&shape=14by6"):
        is_problem(client.post(f"/api/tactile/detect{query}", files={"file": ("a.npy", _npy(_slide(10)))}), 422)


def test_a_recording_over_the_limit_is_413(make_client):
    client = make_client(tactile_max_upload_bytes=10_000)
    small = _npy(_slide(5))  # 5 x 84 x 8 bytes + header: under 10 000
    assert client.post("/api/tactile/detect?rate=20", files={"file": ("a.npy", small)}).status_code == 200
    big = _npy(_slide(40))  # ~27 KB: over the limit, but under the body limit's multipart slack
    problem = is_problem(client.post("/api/tactile/detect?rate=20", files={"file": ("a.npy", big)}), 413)
    assert "10000" in problem["detail"]
    huge = _npy(np.ones((200, 14, 6)))  # ~134 KB: over the body limit too, refused before the route
    is_problem(client.post("/api/tactile/detect?rate=20", files={"file": ("a.npy", huge)}), 413)
