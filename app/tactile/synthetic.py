"""Hand-made tactile recordings with known answers, for the tests and the benches.

Not a sensor model (that is :mod:`app.tactile.pad`, built from the physics world's contacts): these are
analytic patches sampled at the taxel centres, so a shift by a fraction of a taxel is exact.
"""

from __future__ import annotations

import numpy as np


def gaussian_patch(
    shape: tuple[int, int],
    centre: tuple[float, float],
    sigma: float | tuple[float, float] = 1.2,
    amplitude: float = 1.0,
) -> np.ndarray:
    """An (M, N) image of a Gaussian contact centred at ``centre`` (row, column, in taxels, may be fractional)."""
    m, n = shape
    sv, sh = (sigma, sigma) if np.isscalar(sigma) else sigma  # type: ignore[misc]
    rows = (np.arange(m) - centre[0])[:, None] / sv
    cols = (np.arange(n) - centre[1])[None, :] / sh
    return amplitude * np.exp(-0.5 * (rows**2 + cols**2))


def disc_patch(
    shape: tuple[int, int], centre: tuple[float, float], radius: float = 2.0, soft: float = 0.5
) -> np.ndarray:
    """A flat-topped contact (a pressed disc with a soft edge ``soft`` taxels wide): not Gaussian-shaped."""
    m, n = shape
    r = np.hypot((np.arange(m) - centre[0])[:, None], (np.arange(n) - centre[1])[None, :])
    return 1.0 / (1.0 + np.exp((r - radius) / soft))


def slide(
    shape: tuple[int, int],
    start: tuple[float, float],
    path_taxels: np.ndarray,
    patch: str = "gaussian",
    sigma: np.ndarray | float = 1.2,
    amplitude: np.ndarray | float = 1.0,
    noise: float = 0.0,
    seed: int = 0,
) -> np.ndarray:
    """Frames (T, M, N) of a patch moved by ``path_taxels`` (T, 2) [vertical, horizontal] from ``start``.

    ``sigma`` (taxels; a disc's radius is 1.6 sigma) may vary per frame ((T,)) to change the patch's shape
    while it moves; ``amplitude`` likewise (the grip force); ``noise`` is the standard deviation of seeded
    Gaussian sensor noise.
    """
    path = np.asarray(path_taxels, dtype=np.float64)
    t = path.shape[0]
    sig = np.broadcast_to(np.asarray(sigma, dtype=np.float64), (t,))
    amp = np.broadcast_to(np.asarray(amplitude, dtype=np.float64), (t,))
    out = np.empty((t, *shape))
    for i in range(t):
        c = (start[0] + path[i, 0], start[1] + path[i, 1])
        img = gaussian_patch(shape, c, float(sig[i])) if patch == "gaussian" else disc_patch(shape, c, 1.6 * sig[i])
        out[i] = amp[i] * img
    if noise > 0:
        out += np.random.default_rng(seed).normal(0.0, noise, out.shape)
    return out
