"""Recordings on disk: .npy and CSV, their round trips and every way a file can be wrong."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import SketchbotInputError, TooLargeError
from app.tactile.recording import Recording, load_recording, parse_shape, read_recording, save_csv, save_npy


def _rec(t: int = 12, shape: tuple[int, int] = (14, 6), rate: float = 47.0) -> Recording:
    frames = np.random.default_rng(0).random((t, *shape)) * 1e3
    return Recording(frames, rate, np.arange(t) / rate)


def test_npy_round_trip(tmp_path) -> None:
    rec = _rec()
    save_npy(tmp_path / "r.npy", rec)
    back = load_recording(tmp_path / "r.npy", rate_hz=47.0)
    np.testing.assert_array_equal(back.frames, rec.frames)
    np.testing.assert_allclose(back.time_s, rec.time_s)
    assert back.rate_hz == 47.0


def test_csv_round_trip_with_and_without_header(tmp_path) -> None:
    rec = _rec(shape=(5, 3))
    save_csv(tmp_path / "r.csv", rec)
    back = load_recording(tmp_path / "r.csv", shape=(5, 3))
    np.testing.assert_array_equal(back.frames, rec.frames)  # repr-exact
    np.testing.assert_array_equal(back.time_s, rec.time_s)
    assert back.rate_hz == pytest.approx(47.0)
    body = (tmp_path / "r.csv").read_text().splitlines()[1:]
    (tmp_path / "n.csv").write_text("\n".join(body) + "\n")
    np.testing.assert_array_equal(load_recording(tmp_path / "n.csv", shape=(5, 3)).frames, rec.frames)
    # a rate given wins over the time column (the times stay as recorded)
    assert load_recording(tmp_path / "r.csv", rate_hz=50.0, shape=(5, 3)).rate_hz == 50.0


def test_parse_shape() -> None:
    assert parse_shape("14x6") == (14, 6) and parse_shape(" 20X8 ") == (20, 8)
    for bad in ("14", "14x", "0x6", "a x b", "14*6"):
        with pytest.raises(SketchbotInputError, match="MxN"):
            parse_shape(bad)


@pytest.mark.parametrize(
    ("name", "data", "kwargs", "word"),
    [
        ("r.csv", b"0,1,2,3\n", {"shape": (14, 6)}, "85 columns"),
        ("r.csv", b"time,a\n", {}, "no frames"),
        ("r.csv", b"0,x" + b",1" * 83 + b"\n", {}, "numbers"),
        ("r.csv", b"0" + b",nan" * 84 + b"\n", {}, "NaN"),
        ("r.csv", b"0" + b",1" * 84 + b"\n0" + b",2" * 84 + b"\n", {}, "increase"),
        ("r.csv", b"0" + b",1" * 84 + b"\n", {}, "rate"),  # one frame: no interval to take the rate from
        ("r.csv", b"\xff\xfe", {}, "UTF-8"),
        ("r.npy", b"garbage", {"rate_hz": 20.0}, "npy"),
        ("r.json", b"{}", {"rate_hz": 20.0}, ".npy or a .csv"),
    ],
)
def test_bad_files_say_what_is_wrong(name: str, data: bytes, kwargs: dict, word: str) -> None:
    with pytest.raises(SketchbotInputError, match=word):
        read_recording(data, name, **kwargs)


def test_npy_checks(tmp_path) -> None:
    np.save(tmp_path / "s.npy", np.array(["a", "b"]))
    with pytest.raises(SketchbotInputError, match="dtype"):
        load_recording(tmp_path / "s.npy", rate_hz=20.0)
    np.save(tmp_path / "o.npy", np.array([{"a": 1}], dtype=object))
    with pytest.raises(SketchbotInputError, match="npy"):  # never unpickled
        load_recording(tmp_path / "o.npy", rate_hz=20.0)
    np.save(tmp_path / "r2.npy", np.ones((4, 14)))
    with pytest.raises(SketchbotInputError, match=r"\(T, M, N\)"):
        load_recording(tmp_path / "r2.npy", rate_hz=20.0)
    np.save(tmp_path / "r3.npy", np.ones((4, 14, 6)))
    with pytest.raises(SketchbotInputError, match="rate"):
        load_recording(tmp_path / "r3.npy")
    with pytest.raises(SketchbotInputError, match="cannot read"):
        load_recording(tmp_path / "missing.npy", rate_hz=20.0)
    with pytest.raises(SketchbotInputError, match="not a file"):
        load_recording(tmp_path, rate_hz=20.0)


def test_the_size_limit_is_checked_before_reading(tmp_path) -> None:
    save_npy(tmp_path / "r.npy", _rec(100))
    size = (tmp_path / "r.npy").stat().st_size
    with pytest.raises(TooLargeError, match=str(size - 1)):
        load_recording(tmp_path / "r.npy", rate_hz=47.0, max_bytes=size - 1)
    assert load_recording(tmp_path / "r.npy", rate_hz=47.0, max_bytes=size).frames.shape == (100, 14, 6)
    with pytest.raises(TooLargeError):
        read_recording(b"x" * 11, "r.npy", rate_hz=1.0, max_bytes=10)
