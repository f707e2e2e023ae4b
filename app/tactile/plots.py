"""Plots like Fig. 5.6-5.17: the correlation coefficient, |F[1]| against eps (red above, blue below, as in the
seed), and the slip displacement and velocity against the truth when it is known. PNG bytes, by matplotlib's
Agg backend (matplotlib is a runtime dependency: pymatching already required it; see pyproject.toml).
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from typing import Any

import numpy as np

from app.errors import SketchbotInputError
from app.tactile.slip import SlipTrack

#: Points drawn per curve at most; longer recordings are drawn with every k-th frame (the slip marks are
#: kept: any frame flagged in a stride marks it).
MAX_POINTS = 4000


@dataclass
class Truth:
    """What the simulator (or a camera, as Fig. 5.17's) says happened; any part may be missing."""

    time_s: np.ndarray
    displacement_mm: np.ndarray | None = None  # (T, 2) [vertical, horizontal]
    velocity_mm_s: np.ndarray | None = None  # (T, 2)
    onset_s: float | None = None

    @classmethod
    def from_json(cls, doc: dict[str, Any]) -> Truth:
        """From ``{"time_s": [...], "displacement_mm": [[v, h], ...], "velocity_mm_s": [...], "onset_s": s}``."""
        try:
            ts = np.asarray(doc["time_s"], dtype=np.float64)
            if ts.ndim != 1 or not np.isfinite(ts).all():
                raise ValueError("time_s must be a list of finite numbers")
            out = cls(time_s=ts, onset_s=None if doc.get("onset_s") is None else float(doc["onset_s"]))
            for key in ("displacement_mm", "velocity_mm_s"):
                if doc.get(key) is not None:
                    a = np.asarray(doc[key], dtype=np.float64)
                    if a.shape != (ts.size, 2) or not np.isfinite(a).all():
                        raise ValueError(f"{key} must be [vertical, horizontal] per time, finite")
                    setattr(out, key, a)
        except (KeyError, TypeError, ValueError) as exc:
            raise SketchbotInputError(f"the truth file is not usable: {exc}") from None
        return out


def _stride(n: int) -> int:
    return max(1, -(-n // MAX_POINTS))


def plot_track(track: SlipTrack, truth: Truth | None = None, title: str | None = None) -> bytes:
    """The figure as PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = _stride(track.time_s.size)
    t = track.time_s[::k]
    has_motion = bool(np.abs(track.displacement_mm).max() > 0) or truth is not None
    rows = 4 if has_motion else 2
    fig, axes = plt.subplots(rows, 1, figsize=(7.5, 2.0 * rows + 0.6), sharex=True, squeeze=False)
    ax = axes[:, 0]
    fig.suptitle(title or f"slip detection ({track.method})", fontsize=10)

    ax[0].plot(t, track.coefficient[::k], color="black", lw=0.9)
    ax[0].set_ylabel("correlation\ncoefficient r" if track.method.startswith("correlation") else "statistic")

    f1 = track.f1[::k]
    flagged = np.add.reduceat(track.slip.astype(int), np.arange(0, track.slip.size, k)) > 0
    ax[1].plot(t, f1, color="0.7", lw=0.6)
    ax[1].scatter(t[~flagged], f1[~flagged], s=4, color="tab:blue", label="no slip")
    ax[1].scatter(t[flagged], f1[flagged], s=4, color="tab:red", label="slip")
    ax[1].axhline(track.threshold, color="tab:red", lw=0.8, ls="--", label=f"threshold {track.threshold:g}")
    ax[1].set_ylabel("|F[1]|" if track.method.startswith("correlation") else "compared value")
    ax[1].legend(fontsize=7, loc="upper left", ncol=3)

    onsets = [(track.onset_s, "tab:red", "detected onset")]
    if truth is not None and truth.onset_s is not None:
        onsets.append((truth.onset_s, "tab:green", "true onset"))
    if has_motion:
        for i, (what, unit) in enumerate((("displacement_mm", "mm"), ("velocity_mm_s", "mm/s"))):
            a = ax[2 + i]
            series = getattr(track, what)[::k]
            a.plot(t, series[:, 0], color="tab:blue", lw=1.0, label="vertical")
            a.plot(t, series[:, 1], color="tab:orange", lw=1.0, label="horizontal")
            got = None if truth is None else getattr(truth, what)
            if got is not None and truth is not None:
                kt = _stride(truth.time_s.size)
                a.plot(truth.time_s[::kt], got[::kt, 0], color="tab:blue", lw=0.8, ls="--", label="vertical (truth)")
                a.plot(truth.time_s[::kt], got[::kt, 1], color="tab:orange", lw=0.8, ls="--",
                       label="horizontal (truth)")
            a.set_ylabel(f"{'displacement' if i == 0 else 'velocity'}\n({unit})")
            a.legend(fontsize=7, loc="upper left", ncol=2)
    for a in ax:
        for at, colour, _label in onsets:
            if at is not None:
                a.axvline(at, color=colour, lw=0.7, ls=":")
        a.grid(alpha=0.3)
        a.tick_params(labelsize=8)
    ax[-1].set_xlabel("time (s)")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return buf.getvalue()
