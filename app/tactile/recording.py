"""Tactile recordings on disk: ``.npy`` of shape (T, M, N), or CSV with a time column and M·N values per row.

The CSV's values of one frame are in row-major order (row 0 of the pad first, M along the pad's long side); an
optional header line is skipped. Every problem with a file is a :class:`SketchbotInputError` naming it.
"""

from __future__ import annotations

import io
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.errors import SketchbotInputError, TooLargeError
from app.tactile.slip import check_frames, check_rate

#: The pad of the seed (Weiss Robotics, 14 x 6 taxels): the shape of a CSV's frames unless told otherwise.
DEFAULT_SHAPE = (14, 6)
#: Largest file read by default: 10 minutes of a 14 x 6 pad at 1 kHz is ~400 MB as .npy.
DEFAULT_MAX_BYTES = 1 << 30


@dataclass
class Recording:
    frames: np.ndarray  # (T, M, N) float64
    rate_hz: float
    time_s: np.ndarray  # (T,)


def parse_shape(text: str) -> tuple[int, int]:
    """``"14x6"`` -> (14, 6)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", text)
    if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
        raise SketchbotInputError(f"a pad shape is written MxN (e.g. 14x6); got {text!r}")
    return int(m.group(1)), int(m.group(2))


def _make(frames: np.ndarray, rate_hz: float | None, time_s: np.ndarray | None, what: str) -> Recording:
    a = check_frames(frames)
    t = a.shape[0]
    if time_s is not None:
        ts = np.asarray(time_s, dtype=np.float64)
        if not np.isfinite(ts).all():
            raise SketchbotInputError(f"{what}: the time column must be finite")
        if t > 1 and not (np.diff(ts) > 0).all():
            bad = int(np.argmax(np.diff(ts) <= 0)) + 1
            raise SketchbotInputError(f"{what}: the time column must increase strictly (frame {bad} does not)")
        if rate_hz is None:
            if t < 2:
                raise SketchbotInputError(f"{what}: one frame gives no rate; pass the rate in Hz")
            rate_hz = (t - 1) / float(ts[-1] - ts[0])  # the mean interval: exact for a uniform clock
    if rate_hz is None:
        raise SketchbotInputError(f"{what}: a .npy recording has no time column; pass the rate in Hz")
    rate = check_rate(rate_hz)
    if time_s is None:
        ts = np.arange(t, dtype=np.float64) / rate
    return Recording(frames=a, rate_hz=rate, time_s=ts)


def read_recording(
    data: bytes,
    name: str,
    rate_hz: float | None = None,
    shape: tuple[int, int] = DEFAULT_SHAPE,
    max_bytes: int = DEFAULT_MAX_BYTES,
) -> Recording:
    """A recording from the bytes of a file called ``name`` (its suffix says the format)."""
    if len(data) > max_bytes:
        raise TooLargeError(f"{name}: {len(data)} bytes is over the limit of {max_bytes} bytes")
    suffix = Path(name).suffix.lower()
    if suffix == ".npy":
        try:
            frames = np.load(io.BytesIO(data), allow_pickle=False)
        except (ValueError, OSError, EOFError) as exc:
            raise SketchbotInputError(f"{name}: not a readable .npy array ({exc})") from None
        if frames.dtype.kind not in "biuf":
            raise SketchbotInputError(f"{name}: the array must hold numbers; got dtype {frames.dtype}")
        return _make(frames, rate_hz, None, name)
    if suffix in (".csv", ".txt"):
        return _read_csv(data, name, rate_hz, shape)
    raise SketchbotInputError(f"{name}: a recording is a .npy or a .csv file")


def _numeric(line: str) -> bool:
    """Does the line start with a number (a frame's time)? If not, it is a header."""
    try:
        float(line.split(",", 1)[0])
    except ValueError:
        return False
    return True


def _read_csv(data: bytes, name: str, rate_hz: float | None, shape: tuple[int, int]) -> Recording:
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise SketchbotInputError(f"{name}: a CSV recording must be UTF-8 text") from None
    lines = text.splitlines()
    skip = 1 if lines and not _numeric(lines[0]) else 0  # a header line
    m, n = shape
    width = 1 + m * n
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "input contained no data": answered below
            table = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=skip, ndmin=2, dtype=np.float64)
    except ValueError as exc:
        raise SketchbotInputError(f"{name}: not a CSV of numbers ({exc})") from None
    if table.shape[0] == 0:
        raise SketchbotInputError(f"{name}: no frames")
    if table.shape[1] != width:
        raise SketchbotInputError(
            f"{name}: each row must hold a time and {m}x{n} = {m * n} values ({width} columns); "
            f"got {table.shape[1]} (pass the pad's shape as MxN if it is not {m}x{n})"
        )
    if not np.isfinite(table).all():
        row = int(np.argmax(~np.isfinite(table).all(axis=1)))
        raise SketchbotInputError(f"{name}: frame {row} holds NaN or inf")
    return _make(table[:, 1:].reshape(-1, m, n), rate_hz, table[:, 0], name)


def load_recording(
    path: Path | str,
    rate_hz: float | None = None,
    shape: tuple[int, int] = DEFAULT_SHAPE,
    max_bytes: int = DEFAULT_MAX_BYTES,
) -> Recording:
    """Read a .npy (T, M, N) or CSV recording; the file's size is checked before it is read."""
    p = Path(path)
    try:
        size = p.stat().st_size
    except OSError as exc:
        raise SketchbotInputError(f"{p}: cannot read the recording ({exc.strerror or exc})") from None
    if not p.is_file():
        raise SketchbotInputError(f"{p}: not a file")
    if size > max_bytes:
        raise TooLargeError(f"{p}: {size} bytes is over the limit of {max_bytes} bytes")
    return read_recording(p.read_bytes(), str(p), rate_hz, shape, max_bytes)


def save_npy(path: Path | str, recording: Recording) -> None:
    """The frames as (T, M, N) float64; the rate is not stored (a .npy holds one array)."""
    np.save(Path(path), np.asarray(recording.frames, dtype=np.float64), allow_pickle=False)


def save_csv(path: Path | str, recording: Recording) -> None:
    """A header ``time_s,r0c0,r0c1,...`` then one row per frame: the time and the M·N values row by row."""
    t, m, n = recording.frames.shape
    header = ",".join(["time_s"] + [f"r{i}c{j}" for i in range(m) for j in range(n)])
    table = np.column_stack([recording.time_s, recording.frames.reshape(t, m * n)])
    # repr-exact floats, so a round trip gives the same frames.
    np.savetxt(Path(path), table, delimiter=",", header=header, comments="", fmt="%.17g")
