"""Slip occurrence and slip velocity from any M x N tactile array (chapter 5, eq. 5.1-5.6).

Two correlation methods, as in section 5.2:

* slip occurrence (5.2.1): the correlation coefficient ``r`` of each frame against the first non-zero frame
  (eq. 5.1), an FFT over every K coefficients (eq. 5.2) and a slip when the first frequency component
  ``|F[1]| > eps``;
* slip displacement and velocity (5.2.2): the 2-D cross-correlation of two tactile images (eq. 5.3), its peak
  times the taxel pitch as the displacement (eq. 5.4, vertical along the pad's long side M) and the displacement
  over ``dt = N_sample / f_sample`` as the velocity (eq. 5.5-5.6).

Beyond the seed (``SlipParams.subtaxel=True``, the default):

* each image has its minimum removed (a sensor's offset does not matter) and the correlation is divided by the
  energies of the two images' overlapping parts (normalised cross-correlation): with the zero padding of
  eq. 5.3 the raw peak is pulled towards zero lag when the pad's edge cuts the patch;
* the peak is refined to a fraction of a taxel by a fit through the peak and its two neighbours on each axis
  (``peak_fit``: a Gaussian, i.e. a parabola through the logs, measured better than a parabola on Gaussian and
  flat-topped patches);
* the displacement is accumulated against a *key frame* instead of the first frame: each frame is correlated
  with the current key, and the key moves to the last frame that still matched when the patch has moved
  ``rekey_taxels`` from the key or the normalised peak (the cosine similarity of the two images at the best
  shift) falls under ``rekey_rho`` (the patch changed shape). Small lags keep both images cut alike by the
  pad's edges; re-keying on distance, not on every frame, means the fit's error is paid once per half taxel,
  not once per frame (frame-to-frame integration drifts under noise: bench/tactile_subtaxel.py).

The seed's exact method stays available (``subtaxel=False``): raw images, the first non-zero frame as the only
reference, the integer peak.

Both methods are vectorised over frames (eq. 5.3 at every lag as one matrix product per batch), so a 10-minute
recording at 1 kHz runs in seconds; :class:`StreamingDetector` runs the same method one frame at a time for the
controller and gives the same numbers.

Baselines with the same output: :func:`detect_force_change` (a threshold on the change of the total force) and
:func:`detect_optical_flow` (a pressure-weighted OpenCV Farnebaeck flow over the tactile image, standing in for
the seed's reference [1]).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from app.errors import SketchbotInputError

PeakFit = Literal["parabolic", "gaussian"]

#: Frames per FFT batch at most (a 14 x 6 pad: 27 x 11 lags x 8 bytes x 8192 frames ~ 20 MB).
_MAX_BLOCK = 8192
#: The first batch after a (re-)key is small, so a re-key soon after wastes little work; it doubles after.
_MIN_BLOCK = 64


@dataclass(frozen=True)
class SlipParams:
    """Parameters of :func:`detect`; defaults as in the seed (K = 4, eps = 5e-3, 3.4 mm taxels)."""

    #: K, coefficients per FFT (eq. 5.2).
    k: int = 4
    #: The threshold on ``|F[1]|`` (eq. 5.2); the coefficient is scale-free, so eps is too.
    eps: float = 5e-3
    #: d_taxel, the pitch of the taxels in mm (eq. 5.4).
    taxel_mm: float = 3.4
    #: Sub-taxel peak fit, centred images and key-frame accumulation; False is the seed's integer-peak method.
    subtaxel: bool = True
    #: The fit through the correlation peak and its neighbours (only with ``subtaxel``).
    peak_fit: PeakFit = "gaussian"
    #: Re-key when the normalised correlation peak against the key falls under this (only with ``subtaxel``):
    #: 0 never re-keys (always the first frame), above 1 re-keys on every frame (frame-to-frame integration).
    rekey_rho: float = 0.9
    #: Re-key also when the patch has moved this many taxels from the key (only with ``subtaxel``; 0 = never):
    #: small lags keep the two images' truncation by the pad's edges alike, which biases large lags.
    rekey_taxels: float = 0.5
    #: The velocity's window (eq. 5.5): N_sample = max(1, round(velocity_window_s * f_sample)).
    velocity_window_s: float = 0.1
    #: A frame is "non-zero" (in contact) when some taxel's |value| exceeds this.
    contact: float = 0.0

    def __post_init__(self) -> None:
        if isinstance(self.k, bool) or not isinstance(self.k, int | np.integer) or self.k < 2:
            raise SketchbotInputError(f"K must be an integer of at least 2 (eq. 5.2 needs F[1]); got {self.k!r}")
        for name in ("eps", "taxel_mm", "velocity_window_s"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise SketchbotInputError(f"{name} must be a finite number above 0; got {v!r}")
        if not (math.isfinite(self.rekey_rho) and self.rekey_rho >= 0):
            raise SketchbotInputError(f"rekey_rho must be a finite number of at least 0; got {self.rekey_rho!r}")
        if not (math.isfinite(self.rekey_taxels) and self.rekey_taxels >= 0):
            raise SketchbotInputError(f"rekey_taxels must be a finite number of at least 0; got {self.rekey_taxels!r}")
        if not (math.isfinite(self.contact) and self.contact >= 0):
            raise SketchbotInputError(f"contact must be a finite number of at least 0; got {self.contact!r}")
        if self.peak_fit not in ("parabolic", "gaussian"):
            raise SketchbotInputError(f"peak_fit must be 'parabolic' or 'gaussian'; got {self.peak_fit!r}")

    def n_sample(self, rate_hz: float) -> int:
        """N_sample of eq. 5.5 for this rate."""
        return max(1, round(self.velocity_window_s * rate_hz))


@dataclass
class SlipTrack:
    """Per-frame output of every detector (the DESIGN.md contract of ``tactile detect --json``)."""

    time_s: np.ndarray  # (T,)
    coefficient: np.ndarray  # (T,) r of eq. 5.1 (baselines: their own statistic)
    f1: np.ndarray  # (T,) |F[1]| of eq. 5.2 (baselines: the value compared with their threshold)
    slip: np.ndarray  # (T,) bool
    displacement_mm: np.ndarray  # (T, 2) cumulative [vertical (along M), horizontal (along N)]
    velocity_mm_s: np.ndarray  # (T, 2) [vertical, horizontal]
    onset_s: float | None
    method: str = "correlation"
    threshold: float = 5e-3  # what f1 is compared with
    extra: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """Columns per frame (one list per quantity: ~5x smaller than one object per frame) plus the onset."""
        return {
            "schema": "sketchbot.tactile/1",
            "method": self.method,
            "frames": int(self.time_s.shape[0]),
            "threshold": float(self.threshold),
            "onset_s": None if self.onset_s is None else float(self.onset_s),
            "time_s": self.time_s.tolist(),
            "coefficient": self.coefficient.tolist(),
            "f1": self.f1.tolist(),
            "slip": self.slip.astype(bool).tolist(),
            "displacement_mm": self.displacement_mm.tolist(),
            "velocity_mm_s": self.velocity_mm_s.tolist(),
            **self.extra,
        }


# --------------------------------------------------------------------------------------------------- validation


def check_frames(frames: object) -> np.ndarray:
    """The frames as a float64 (T, M, N) array, or a :class:`SketchbotInputError` saying what is wrong."""
    try:
        a = np.asarray(frames, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise SketchbotInputError(f"tactile frames must be numbers: {exc}") from None
    if a.ndim != 3:
        raise SketchbotInputError(f"tactile frames must have shape (T, M, N); got {a.ndim} dimension(s) {a.shape}")
    t, m, n = a.shape
    if t < 1 or m < 1 or n < 1 or m * n < 2:
        raise SketchbotInputError(f"tactile frames need at least 1 frame of at least 2 taxels; got shape {a.shape}")
    if not np.isfinite(a).all():
        bad = int(np.argmax(~np.isfinite(a).reshape(t, -1).all(axis=1)))
        raise SketchbotInputError(f"tactile frames must be finite; frame {bad} holds NaN or inf")
    return a


def check_rate(rate_hz: object) -> float:
    try:
        r = float(rate_hz)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise SketchbotInputError(f"the sampling rate must be a number in Hz; got {rate_hz!r}") from None
    if not (math.isfinite(r) and r > 0):
        raise SketchbotInputError(f"the sampling rate must be above 0 Hz; got {rate_hz!r}")
    return r


def _check_time(time_s: np.ndarray | None, t: int, rate_hz: float) -> np.ndarray:
    if time_s is None:
        return np.arange(t, dtype=np.float64) / rate_hz
    ts = np.asarray(time_s, dtype=np.float64)
    if ts.shape != (t,):
        raise SketchbotInputError(f"time_s must have one value per frame ({t}); got shape {ts.shape}")
    if not np.isfinite(ts).all():
        raise SketchbotInputError("time_s must be finite")
    if t > 1 and not (np.diff(ts) > 0).all():
        raise SketchbotInputError("time_s must increase strictly")
    return ts


def _amax(flat: np.ndarray) -> np.ndarray:
    """max |value| of each row, without an |flat| temporary (it is a 400 MB one for 10 minutes at 1 kHz)."""
    return np.maximum(flat.max(axis=1), -flat.min(axis=1))


def _contact_mask(flat: np.ndarray, contact: float) -> np.ndarray:
    mask = _amax(flat) > contact
    if not mask.any():
        raise SketchbotInputError(
            f"every frame is zero (no taxel above {contact}): eq. 5.1 needs a first non-zero frame"
        )
    return mask


# ------------------------------------------------------------------------------------------ eq. 5.1 and 5.2


def _patternless(flat: np.ndarray, spread: np.ndarray) -> np.ndarray:
    """Rows of ``flat`` (T, MN) whose centred norm ``spread`` is rounding noise: a uniform image, no pattern.

    Relative to the signal's own magnitude, so counts in the thousands and pascals in the 1e5 alike.
    """
    return spread <= 1e-12 * np.maximum(1.0, _amax(flat)) * math.sqrt(flat.shape[1])


def correlation_coefficient(flat: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Eq. 5.1 for each row of ``flat`` (T, MN) against ``reference`` (MN,): Pearson's r.

    r is invariant to the signal's offset and (positive) scale, which is why one eps serves pressure, voltage
    and counts. Where a frame or the reference has no variance r is undefined; we take r = 1 when both are flat
    (no pattern to disagree about) and r = 0 when only one is (a pattern appeared or vanished).
    """
    xc = reference - reference.mean()
    yc = flat - flat.mean(axis=1, keepdims=True)
    sx = float(np.sqrt(xc @ xc))
    sy = np.sqrt(np.einsum("ij,ij->i", yc, yc))
    flat_x = bool(_patternless(reference[None], np.array([sx]))[0])
    flat_y = _patternless(flat, sy)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = (yc @ xc) / (sx * sy)
    r = np.where(flat_y, 1.0, 0.0) if flat_x else np.where(flat_y, 0.0, r)
    return np.clip(r, -1.0, 1.0)


def first_frequency_component(r: np.ndarray, k: int) -> np.ndarray:
    """Eq. 5.2: |F[1]| of the last K coefficients at every frame (the first K-1 frames padded with r[0])."""
    padded = np.concatenate([np.full(k - 1, r[0]), r])
    windows = np.lib.stride_tricks.sliding_window_view(padded, k)
    w1 = np.exp(-2j * np.pi * np.arange(k) / k)
    # A constant offset only moves F[0]; removing the window's first value makes a still window exactly 0.
    return np.abs((windows - windows[:, :1]) @ w1)


# ------------------------------------------------------------------------------------------ eq. 5.3 and 5.4


def shift_matrix(x: np.ndarray) -> np.ndarray:
    """(M*N, (2M-1)(2N-1)): column (M-1+k)(2N-1) + (N-1+l) is X shifted by k rows and l columns (zero fill),
    flattened, so that ``Y.ravel() @ shift_matrix(X)`` is eq. 5.3 at every lag at once.

    Why a matrix and not an FFT: for a pad of 14 x 6 taxels a batched FFT costs ~25 us a frame (pocketfft's
    per-transform overhead dominates) while one BLAS product of the whole batch costs ~1 us (bench).
    """
    m, n = x.shape
    pad = np.zeros((3 * m - 2, 3 * n - 2))
    pad[m - 1 : 2 * m - 1, n - 1 : 2 * n - 1] = x
    windows = np.lib.stride_tricks.sliding_window_view(pad, (m, n))  # windows[i, j] = pad[i:i+m, j:j+n]
    return np.ascontiguousarray(windows[::-1, ::-1].reshape((2 * m - 1) * (2 * n - 1), m * n).T)


def cross_correlation(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Eq. 5.3 of every frame of ``y`` (B, M, N) against ``x`` (M, N): (B, 2M-1, 2N-1).

    Index (M-1+k, N-1+l) holds C(k, l): Y shifted by k rows and l columns from X peaks there (real signals, so
    the conjugate of eq. 5.3 is the signal itself). Equal to ``scipy.signal.correlate(Y, X, "full")``.
    """
    b, m, n = y.shape
    return (y.reshape(b, m * n) @ shift_matrix(x)).reshape(b, 2 * m - 1, 2 * n - 1)


#: Lags at which either image keeps less than this share of its energy in the overlap are not candidates.
_MIN_OVERLAP = 0.5


#: Lags (taxels, each axis) searched around the key first; a peak on this window's border is searched again
#: over every lag. The key moves every ``rekey_taxels``, so the true lag is rarely beyond it; 7 x 7 lags instead
#: of 27 x 11 make the search ~5x cheaper on a 14 x 6 pad.
_LAG_RADIUS = 3


class _Key:
    """A reference image (the key frame) with what every frame's correlation against it needs."""

    def __init__(self, x: np.ndarray) -> None:
        m, n = x.shape
        rv, rh = min(_LAG_RADIUS, m - 1), min(_LAG_RADIUS, n - 1)
        full = {
            "s": shift_matrix(x),
            "window": shift_matrix(np.ones_like(x)),  # Y^2 @ window: Y's energy in the overlap at each lag
            "ex": shift_matrix(x * x).sum(axis=0),  # X's energy in the overlap at each lag
        }
        lags = np.arange((2 * m - 1) * (2 * n - 1)).reshape(2 * m - 1, 2 * n - 1)
        near = lags[m - 1 - rv : m + rv, n - 1 - rh : n + rh].ravel()
        self.full = (full["s"], full["window"], full["ex"], (2 * m - 1, 2 * n - 1))
        self.near = (full["s"][:, near], full["window"][:, near], full["ex"][near], (2 * rv + 1, 2 * rh + 1))
        self.narrower = rv < m - 1 or rh < n - 1
        self.tx = float(np.sum(x * x))
        self.nx = math.sqrt(self.tx)

    def _search(self, y: np.ndarray, y2: np.ndarray, ty: np.ndarray, lags: tuple, fit: PeakFit) -> tuple:
        s, window, ex, shape = lags
        c = y @ s
        ey = y2 @ window
        candidates = (ex >= _MIN_OVERLAP * self.tx) & (ey >= _MIN_OVERLAP * ty[:, None])
        with np.errstate(invalid="ignore", divide="ignore"):
            ncc = np.where((ex > 0) & (ey > 0), c / np.sqrt(ex * ey), 0.0)
        b = y.shape[0]
        lag, _ = correlation_peaks(ncc.reshape(b, *shape), True, fit, candidates.reshape(b, *shape))
        return lag, c.max(axis=1)

    def refined(self, y: np.ndarray, fit: PeakFit) -> tuple[np.ndarray, np.ndarray]:
        """Sub-taxel lags (B, 2) of ``y`` (B, MN) and the normalised peak rho (B,).

        The lag is the refined peak of eq. 5.3 divided by the energies of the two overlapping parts
        (normalised cross-correlation), the peak sought among lags whose overlap holds at least half of both
        images. Why: with zero padding, eq. 5.3 sums fewer products at larger lags, so a patch cut by the pad's
        edge pulls the raw peak towards zero lag; on the overlap alone a pure shift gives exactly 1. rho is the
        raw peak over the full norms (the cosine similarity at the best shift), which falls when the patch
        changes shape *or* leaves the pad.
        """
        y2 = y * y
        ty = y2.sum(axis=1)
        lag, peak = self._search(y, y2, ty, self.near, fit)
        if self.narrower:
            rv, rh = (self.near[3][0] - 1) // 2, (self.near[3][1] - 1) // 2
            m, n = (self.full[3][0] + 1) // 2, (self.full[3][1] + 1) // 2
            edge = ((np.abs(np.round(lag[:, 0])) >= rv) & (rv < m - 1)) | (
                (np.abs(np.round(lag[:, 1])) >= rh) & (rh < n - 1)
            )
            if edge.any():
                i = np.flatnonzero(edge)
                lag[i], peak[i] = self._search(y[i], y2[i], ty[i], self.full, fit)
        return lag, peak / (self.nx * np.sqrt(ty))


def _fit_offset(cm: np.ndarray, c0: np.ndarray, cp: np.ndarray, fit: PeakFit) -> np.ndarray:
    """Sub-sample offset of a peak from its value c0 and its neighbours cm (at -1) and cp (at +1)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        den = cm - 2.0 * c0 + cp
        off = np.where(den < 0, 0.5 * (cm - cp) / den, 0.0)
        if fit == "gaussian":
            # A parabola through the logs: exact for a Gaussian peak; needs the three values above 0.
            ok = (cm > 0) & (c0 > 0) & (cp > 0)
            lm, l0, lp = (np.log(np.where(ok, v, 1.0)) for v in (cm, c0, cp))
            lden = lm - 2.0 * l0 + lp
            goff = np.where(ok & (lden < 0), 0.5 * (lm - lp) / lden, np.nan)
            off = np.where(np.isfinite(goff), goff, off)
    return np.clip(np.nan_to_num(off), -0.5, 0.5)


def correlation_peaks(
    c: np.ndarray, refine: bool, fit: PeakFit = "gaussian", candidates: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The (k, l) lag of the maximum of each map in ``c`` (B, P, Q) (eq. 5.4 without the pitch) and its value,
    the maximum taken over ``candidates`` when given (the neighbours of the fit need not be candidates).

    With ``refine`` the lag is refined on each axis by :func:`_fit_offset`; a peak on the border of the map
    keeps its integer lag on that axis (no neighbour to fit).
    """
    b, p, q = c.shape
    flat = c.reshape(b, p * q)
    i = (flat if candidates is None else np.where(candidates.reshape(b, p * q), flat, -np.inf)).argmax(axis=1)
    rows, cols = np.divmod(i, q)
    rng = np.arange(b)
    peak = flat[rng, i]
    lag = np.stack([rows - (p - 1) // 2, cols - (q - 1) // 2], axis=1).astype(np.float64)
    if refine:
        for axis, (idx, size) in enumerate(((rows, p), (cols, q))):
            inner = (idx > 0) & (idx < size - 1)
            lo = np.where(inner, idx - 1, idx)
            hi = np.where(inner, idx + 1, idx)
            if axis == 0:
                cm, cp = c[rng, lo, cols], c[rng, hi, cols]
            else:
                cm, cp = c[rng, rows, lo], c[rng, rows, hi]
            lag[:, axis] += np.where(inner, _fit_offset(cm, peak, cp, fit), 0.0)
    return lag, peak


# ------------------------------------------------------------------------------------------- displacement


def _seed_displacement(frames: np.ndarray, usable: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The seed's eq. 5.3-5.4: raw images against the first non-zero frame, integer peak (in taxels)."""
    t, m, n = frames.shape
    lag = np.zeros((t, 2))
    idx = np.flatnonzero(usable)
    s_x = shift_matrix(x)
    for s in range(0, idx.size, _MAX_BLOCK):
        sel = idx[s : s + _MAX_BLOCK]
        c = frames[sel].reshape(sel.size, m * n) @ s_x
        lag[sel] = correlation_peaks(c.reshape(sel.size, 2 * m - 1, 2 * n - 1), refine=False)[0]
    return lag


def _rekey(lag: np.ndarray, rho: np.ndarray, p: SlipParams) -> np.ndarray:
    """Frames too far from their key to trust: decorrelated, or moved ``rekey_taxels`` or more."""
    far = np.hypot(lag[:, 0], lag[:, 1]) >= p.rekey_taxels if p.rekey_taxels > 0 else False
    return (rho < p.rekey_rho) | far


def _keyed_segment(z: np.ndarray, a: int, b: int, offset: np.ndarray, p: SlipParams) -> np.ndarray:
    """Key-frame accumulation over the contiguous usable frames [a, b) of ``z`` (T, M, N), in taxels, starting
    at ``offset``."""
    t, m, n = z.shape
    zf = z.reshape(t, m * n)
    out = np.empty((b - a, 2))
    key, dk = a, offset.copy()
    ref = _Key(z[key])
    out[0] = dk
    s, block = a + 1, _MIN_BLOCK
    while s < b:
        e = min(b, s + block)
        lag, rho = ref.refined(zf[s:e], p.peak_fit)
        bad = np.flatnonzero(_rekey(lag, rho, p))
        if bad.size == 0:
            out[s - a : e - a] = dk + lag
            s, block = e, min(2 * block, _MAX_BLOCK)
            continue
        j = int(bad[0])
        out[s - a : s + j - a] = dk + lag[:j]
        if s + j - 1 != key:
            key = s + j - 1  # the last frame that still matched: its displacement is well determined
            dk = out[key - a].copy()
            s += j
        else:
            # Decorrelated right after the key (a sudden change): take the estimate and key on this frame.
            out[s - a] = dk + lag[0]
            key, dk = s, out[s - a].copy()
            s += 1
        ref = _Key(z[key])
        block = _MIN_BLOCK
    return out


def _segments(usable: np.ndarray) -> list[tuple[int, int]]:
    """Runs [a, b) of consecutive usable frames."""
    d = np.diff(np.concatenate([[0], usable.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist(), strict=True))


def _hold(values: np.ndarray, known: np.ndarray) -> np.ndarray:
    """Forward-fill rows where ``known`` is False with the last known row (zeros before the first)."""
    idx = np.where(known, np.arange(known.size), -1)
    np.maximum.accumulate(idx, out=idx)
    held = np.where((idx >= 0)[:, None], values[np.maximum(idx, 0)], 0.0)
    return held


def _velocity(d_mm: np.ndarray, rate_hz: float, n_sample: int) -> np.ndarray:
    """Eq. 5.5-5.6: (d[t] - d[t - N]) / (N / f), with the window shortened to t samples at the start."""
    t = d_mm.shape[0]
    back = np.maximum(np.arange(t) - n_sample, 0)
    n = (np.arange(t) - back).astype(np.float64)
    v = np.zeros_like(d_mm)
    ok = n > 0
    v[ok] = (d_mm[ok] - d_mm[back[ok]]) / (n[ok, None] / rate_hz)
    return v


def _onset(slip: np.ndarray, time_s: np.ndarray) -> float | None:
    return float(time_s[int(np.argmax(slip))]) if slip.any() else None


def detect(
    frames: np.ndarray,
    rate_hz: float,
    params: SlipParams | None = None,
    time_s: np.ndarray | None = None,
) -> SlipTrack:
    """Slip flag (eq. 5.1-5.2), cumulative displacement (eq. 5.3-5.4) and velocity (eq. 5.5-5.6) per frame.

    ``frames`` is (T, M, N) in any signal unit, M the pad's long side ("vertical"). Frames before the first
    non-zero one have r = 1 and no displacement; a later frame with no contact (or no pattern) holds the last
    displacement, and the next frame with contact becomes a new key.
    """
    p = params or SlipParams()
    a = check_frames(frames)
    rate = check_rate(rate_hz)
    ts = _check_time(time_s, a.shape[0], rate)
    t, m, n = a.shape
    flat = a.reshape(t, m * n)
    contact = _contact_mask(flat, p.contact)
    first = int(np.argmax(contact))

    r = correlation_coefficient(flat, flat[first])
    r[:first] = 1.0  # nothing touches the pad yet: nothing to slip
    f1 = first_frequency_component(r, p.k)
    slip = f1 > p.eps

    if p.subtaxel:
        z = a - a.min(axis=(1, 2), keepdims=True)
        norm = np.sqrt(np.einsum("tij,tij->t", z, z))
        # A frame with contact but no pattern (uniform) says nothing about where the patch is.
        usable = contact & ~_patternless(flat, norm)
        lag = np.zeros((t, 2))
        offset = np.zeros(2)
        for s, e in _segments(usable):
            lag[s:e] = _keyed_segment(z, s, e, offset, p)
            offset = lag[e - 1]  # held over the gap; the next run starts from it
    else:
        usable = contact
        lag = _seed_displacement(a, usable, a[first])
    lag = _hold(lag, usable)
    d_mm = lag * p.taxel_mm
    v = _velocity(d_mm, rate, p.n_sample(rate))
    return SlipTrack(
        time_s=ts, coefficient=r, f1=f1, slip=slip, displacement_mm=d_mm, velocity_mm_s=v,
        onset_s=_onset(slip, ts), method="correlation" if p.subtaxel else "correlation-integer",
        threshold=p.eps,
    )


# ---------------------------------------------------------------------------------------------- streaming


class StreamingDetector:
    """:func:`detect` one frame at a time (for the controller's loop); the same numbers as the batch call."""

    def __init__(self, shape: tuple[int, int], rate_hz: float, params: SlipParams | None = None) -> None:
        if len(shape) != 2 or shape[0] < 1 or shape[1] < 1 or shape[0] * shape[1] < 2:
            raise SketchbotInputError(f"the pad's shape must be (M, N) with at least 2 taxels; got {shape!r}")
        self.shape = (int(shape[0]), int(shape[1]))
        self.rate_hz = check_rate(rate_hz)
        self.params = params or SlipParams()
        self._n = self.params.n_sample(self.rate_hz)
        self.frames_seen = 0
        self._x: np.ndarray | None = None  # eq. 5.1's reference (raw), the first non-zero frame
        self._r: deque[float] = deque(maxlen=self.params.k)
        self._d: deque[np.ndarray] = deque(maxlen=self._n + 1)
        self._lag = np.zeros(2)
        # (centred image, its norm, its lag in taxels) of the key and of the last usable frame.
        self._key: tuple[_Key, np.ndarray] | None = None
        self._prev: tuple[np.ndarray, np.ndarray] | None = None
        self._prev_is_key = False
        self.coefficient = 1.0
        self.f1 = 0.0
        self.onset_frame: int | None = None

    def push(self, frame: np.ndarray) -> tuple[bool, np.ndarray, np.ndarray]:
        """One frame (M, N) in; (slip, displacement_mm [v, h], velocity_mm_s [v, h]) out."""
        y = check_frames(np.asarray(frame, dtype=np.float64)[None])[0]
        if y.shape != self.shape:
            raise SketchbotInputError(f"frame shape {y.shape} differs from the pad's {self.shape}")
        p = self.params
        flat = y.reshape(-1)
        contact = bool(np.abs(flat).max() > p.contact)
        if self._x is None and contact:
            self._x = flat.copy()
        r = 1.0 if self._x is None else float(correlation_coefficient(flat[None], self._x)[0])
        if not self._r:
            self._r.extend([r] * (p.k - 1))
        self._r.append(r)
        w = np.asarray(self._r)
        f1 = float(np.abs((w - w[0]) @ np.exp(-2j * np.pi * np.arange(p.k) / p.k)))
        slip = f1 > p.eps
        if self._x is not None:
            self._track(y, contact)
        d_mm = self._lag * p.taxel_mm
        self._d.append(d_mm.copy())
        back = len(self._d) - 1
        v = (d_mm - self._d[0]) / (back / self.rate_hz) if back > 0 else np.zeros(2)
        self.coefficient, self.f1 = r, f1
        if slip and self.onset_frame is None:
            self.onset_frame = self.frames_seen
        self.frames_seen += 1
        return slip, d_mm, v

    def _track(self, y: np.ndarray, contact: bool) -> None:
        p = self.params
        if not p.subtaxel:
            if contact:
                assert self._x is not None
                c = cross_correlation(y[None], self._x.reshape(self.shape))
                self._lag = correlation_peaks(c, refine=False)[0][0]
            return
        z = y - y.min()
        norm = float(np.sqrt(np.sum(z * z)))
        if not contact or _patternless(y.reshape(1, -1), np.array([norm]))[0]:
            self._key = self._prev = None  # the lag is held; the next usable frame is a new key
            return
        if self._key is None:
            self._key, self._prev, self._prev_is_key = (_Key(z), self._lag.copy()), (z, self._lag.copy()), True
            return
        lag, bad = self._against_key(z)
        if bad:
            if not self._prev_is_key:  # re-key on the last frame that still matched, as detect() does
                assert self._prev is not None
                self._key, self._prev_is_key = (_Key(self._prev[0]), self._prev[1]), True
                lag, bad = self._against_key(z)
            if bad:  # decorrelated right after the key: take the estimate, key on this frame
                self._lag = lag
                self._key, self._prev, self._prev_is_key = (_Key(z), lag.copy()), (z, lag.copy()), True
                return
        self._lag = lag
        self._prev, self._prev_is_key = (z, lag.copy()), False

    def _against_key(self, z: np.ndarray) -> tuple[np.ndarray, bool]:
        """The lag from the key plus the key's lag, and whether this frame is too far from the key."""
        assert self._key is not None
        ref, klag = self._key
        lag, rho = ref.refined(z.reshape(1, -1), self.params.peak_fit)
        return klag + lag[0], bool(_rekey(lag, rho, self.params)[0])


# ---------------------------------------------------------------------------------------------- baselines


def detect_force_change(
    frames: np.ndarray,
    rate_hz: float,
    threshold: float = 0.05,
    k: int = 4,
    time_s: np.ndarray | None = None,
    contact: float = 0.0,
) -> SlipTrack:
    """Baseline: slip when the total force changes by more than ``threshold`` (a fraction of the total force
    at first contact) over the last K frames. ``coefficient`` holds F(t) / F_ref, ``f1`` the relative change;
    it measures no displacement (zeros)."""
    SlipParams(k=k, eps=threshold)  # the same checks of K and the threshold
    a = check_frames(frames)
    rate = check_rate(rate_hz)
    ts = _check_time(time_s, a.shape[0], rate)
    t = a.shape[0]
    flat = a.reshape(t, -1)
    first = int(np.argmax(_contact_mask(flat, contact)))
    total = flat.sum(axis=1)
    ref = abs(total[first]) or float(np.abs(flat[first]).sum())
    back = np.maximum(np.arange(t) - (k - 1), 0)
    change = np.abs(total - total[back]) / ref
    change[:first] = 0.0
    slip = change > threshold
    zeros = np.zeros((t, 2))
    return SlipTrack(
        time_s=ts, coefficient=total / ref, f1=change, slip=slip, displacement_mm=zeros, velocity_mm_s=zeros.copy(),
        onset_s=_onset(slip, ts), method="force-change", threshold=threshold,
    )


def detect_optical_flow(
    frames: np.ndarray,
    rate_hz: float,
    taxel_mm: float = 3.4,
    threshold_mm_s: float = 2.0,
    upsample: int = 8,
    velocity_window_s: float = 0.1,
    time_s: np.ndarray | None = None,
) -> SlipTrack:
    """Baseline: a slip vector from OpenCV's Farnebaeck optical flow between consecutive tactile images.

    The images are scaled to 8 bits over the recording's range and upsampled ``upsample`` times (Farnebaeck's
    polynomial expansion needs more than 6 pixels across); the slip vector is the flow averaged with the
    pressure as weight, integrated over frames. Slip when the speed over the velocity window (eq. 5.5-5.6)
    exceeds ``threshold_mm_s``. ``coefficient`` holds the slip vector's length in taxels per frame.
    """
    import cv2  # only this baseline needs OpenCV

    p = SlipParams(taxel_mm=taxel_mm, eps=threshold_mm_s, velocity_window_s=velocity_window_s)
    a = check_frames(frames)
    rate = check_rate(rate_hz)
    ts = _check_time(time_s, a.shape[0], rate)
    t, m, n = a.shape
    lo, hi = float(a.min()), float(a.max())
    scale = 255.0 / (hi - lo) if hi > lo else 0.0
    img = np.round((a - lo) * scale).astype(np.uint8)
    size = (n * upsample, m * upsample)  # cv2 sizes are (width, height)
    big = [cv2.resize(f, size, interpolation=cv2.INTER_CUBIC) for f in img]
    step = np.zeros((t, 2))
    for i in range(1, t):
        flow = cv2.calcOpticalFlowFarneback(big[i - 1], big[i], None, 0.5, 1, 2 * upsample + 1, 3, 5, 1.1, 0)
        w = big[i].astype(np.float64) + big[i - 1]
        sw = w.sum()
        if sw > 0:
            # flow[..., 0] is along the columns (horizontal), flow[..., 1] along the rows (vertical).
            step[i] = [(flow[..., 1] * w).sum() / sw / upsample, (flow[..., 0] * w).sum() / sw / upsample]
    d_mm = np.cumsum(step, axis=0) * taxel_mm
    v = _velocity(d_mm, rate, p.n_sample(rate))
    speed = np.hypot(v[:, 0], v[:, 1])
    slip = speed > threshold_mm_s
    return SlipTrack(
        time_s=ts, coefficient=np.hypot(step[:, 0], step[:, 1]), f1=speed, slip=slip, displacement_mm=d_mm,
        velocity_mm_s=v, onset_s=_onset(slip, ts), method="optical-flow", threshold=threshold_mm_s,
    )
