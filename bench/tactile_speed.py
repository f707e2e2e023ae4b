"""Benchmark: `detect` on a 10-minute recording at 1 kHz of a 14 x 6 pad (600 000 frames), issue 15's target < 5 s.

The recording is synthetic and seeded: a Gaussian contact (sigma 1.2 taxels) held for 4 minutes, sliding 36.9 mm
at constant speed for 2 minutes while it widens, held again, plus sensor noise (1 % of the peak). Timed in the same
run, best of ``--repeat``:
  * ours: ``detect`` with the defaults (sub-taxel peak, key frames);
  * seed: ``detect`` with ``subtaxel=False`` (the seed's integer peak against the first frame);
  * numpy pass: ``frames.sum(axis=(1, 2))``, one plain read of every taxel of every frame (the floor of any
    method), and eq. 5.1 alone (Pearson's r of every frame against the first, unchunked).
Printed: the seconds of each, and ours / seed and ours / numpy pass. The machine is shared: read the ratios.

    .venv/bin/python bench/tactile_speed.py              # the full 600 000 frames
    .venv/bin/python bench/tactile_speed.py --minutes 1  # a quick look
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.tactile.slip import SlipParams, correlation_coefficient, detect  # noqa: E402

SHAPE = (14, 6)


def recording(minutes: float, rate: float = 1000.0, seed: int = 0) -> np.ndarray:
    """(T, 14, 6) frames of a separable Gaussian patch (built in chunks: ~400 MB for 10 minutes)."""
    t_total = int(round(minutes * 60 * rate))
    m, n = SHAPE
    rng = np.random.default_rng(seed)
    out = np.empty((t_total, m, n))
    rows, cols = np.arange(m), np.arange(n)
    hold, slide = 0.4 * t_total, 0.2 * t_total
    for s in range(0, t_total, 50_000):
        i = np.arange(s, min(t_total, s + 50_000))
        prog = np.clip((i - hold) / slide, 0.0, 1.0)
        cv, ch = 1.6 + prog * 36.9 / 3.4, 2.5 + 0.3 * prog
        sig = 1.2 + 0.2 * prog
        gv = np.exp(-0.5 * ((rows[None, :] - cv[:, None]) / sig[:, None]) ** 2)
        gh = np.exp(-0.5 * ((cols[None, :] - ch[:, None]) / sig[:, None]) ** 2)
        out[i] = gv[:, :, None] * gh[:, None, :] + rng.normal(0.0, 0.01, (i.size, m, n))
    return out


def best(fn, repeat: int) -> float:  # noqa: ANN001
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()
    frames = recording(args.minutes)
    t, m, n = frames.shape
    print(f"recording: {t} frames of {m}x{n} at 1000 Hz ({args.minutes:g} min, {frames.nbytes / 1e6:.0f} MB)")
    flat = frames.reshape(t, m * n)
    t_numpy = best(lambda: frames.sum(axis=(1, 2)), args.repeat)
    t_eq51 = best(lambda: correlation_coefficient(flat, flat[0]), args.repeat)
    t_seed = best(lambda: detect(frames, 1000.0, SlipParams(subtaxel=False)), args.repeat)
    t_ours = best(lambda: detect(frames, 1000.0), args.repeat)
    track = detect(frames, 1000.0)
    print(f"numpy pass (sum):          {t_numpy:7.3f} s")
    print(f"eq. 5.1 alone:             {t_eq51:7.3f} s")
    print(f"seed (integer peak):       {t_seed:7.3f} s")
    print(f"ours (sub-taxel, keyed):   {t_ours:7.3f} s   target < 5 s: {'met' if t_ours < 5 else 'MISSED'}")
    print(f"ratio ours / seed:       {t_ours / t_seed:6.2f}")
    print(f"ratio ours / numpy pass: {t_ours / t_numpy:6.2f}")
    print(f"ratio ours / eq. 5.1:    {t_ours / t_eq51:6.2f}")
    print(f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)")
    print(f"(check: onset {track.onset_s} s, final displacement [v, h] = "
          f"[{track.displacement_mm[-1, 0]:.2f}, {track.displacement_mm[-1, 1]:.2f}] mm for [36.90, 1.02])")


if __name__ == "__main__":
    main()
