"""The tactile pad as a sensor model (section 5.3): a 14 × 6 array of resistive taxels under a silicone cover.

The seed's pads (Weiss Robotics) measure 24.4 × 51.4 × 5.4 mm; their 14 × 6 cells at 3.4 mm pitch cover a sensing
area of 20.4 × 47.6 mm, so the frame around the cells is (24.4 − 20.4) / 2 = 2.0 mm across and
(51.4 − 47.6) / 2 = 1.9 mm along the pad: the numbers agree. Each cell reads the normal pressure over its square.

Pad frame (millimetres): origin at the centre of the sensing area, ``u`` along the long side ("vertical" in the
seed's words, the rows: row 0 at u < 0, the end nearer the gripper's palm), ``v`` along the short side (the
columns). A point force ``F`` at ``(u, v)`` is spread by the cover into a Gaussian pressure of width
``kernel_sigma_mm`` (a cover of thickness ~ 2 mm spreads a point load over a few millimetres); a taxel reads the
mean of that pressure over its own square, which is the Gaussian integrated exactly with the error function,
so a contact that moves by a fraction of a pitch changes the image smoothly (what sub-taxel refinement needs).

Pure numpy/scipy: no simulator. :func:`pressure_image` makes the noiseless image, :func:`add_noise` the reading.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import erf

from app.errors import SketchbotInputError

#: kPa per N/mm² (a taxel reads pressure; forces come in newtons over millimetre squares).
KPA_PER_N_MM2 = 1000.0
#: The silicone cover spreads a point load over a few millimetres: about its thickness.
DEFAULT_KERNEL_SIGMA_MM = 2.0
#: Sensor noise and range: ~0.5 kPa of noise on a range of 250 kPa read with 12 bits, the order of a resistive
#: pressure array (the seed's DSA 9205 class).
DEFAULT_NOISE_KPA = 0.5
DEFAULT_FULL_SCALE_KPA = 250.0
DEFAULT_BITS = 12


@dataclass(frozen=True)
class PadGeometry:
    """Rows along the long side, columns along the short side, pitch between cell centres, the pad's outline."""

    rows: int = 14
    cols: int = 6
    pitch_mm: float = 3.4
    length_mm: float = 51.4
    width_mm: float = 24.4
    thickness_mm: float = 5.4

    def __post_init__(self) -> None:
        if self.rows < 1 or self.cols < 1:
            raise SketchbotInputError(f"a pad needs at least one taxel, not {self.rows} × {self.cols}")
        if not self.pitch_mm > 0:
            raise SketchbotInputError(f"taxel pitch must be > 0 mm, not {self.pitch_mm}")
        if self.rows * self.pitch_mm > self.length_mm + 1e-9 or self.cols * self.pitch_mm > self.width_mm + 1e-9:
            raise SketchbotInputError(
                f"{self.rows} × {self.cols} taxels at {self.pitch_mm} mm do not fit a "
                f"{self.length_mm} × {self.width_mm} mm pad"
            )

    @property
    def shape(self) -> tuple[int, int]:
        return (self.rows, self.cols)

    @property
    def sensing_mm(self) -> tuple[float, float]:
        """The sensing area (long side, short side), mm."""
        return (self.rows * self.pitch_mm, self.cols * self.pitch_mm)

    def row_centres(self) -> np.ndarray:
        return (np.arange(self.rows) - (self.rows - 1) / 2.0) * self.pitch_mm

    def col_centres(self) -> np.ndarray:
        return (np.arange(self.cols) - (self.cols - 1) / 2.0) * self.pitch_mm


def _cell_weights(centres: np.ndarray, half: float, at: np.ndarray, sigma: float) -> np.ndarray:
    """(cells, points): the share of a unit 1-D Gaussian at ``at`` that falls inside each cell."""
    s = sigma * np.sqrt(2.0)
    hi = (centres[:, None] + half - at[None, :]) / s
    lo = (centres[:, None] - half - at[None, :]) / s
    return 0.5 * (erf(hi) - erf(lo))


def pressure_image(
    points_mm: np.ndarray,
    forces_n: np.ndarray,
    geometry: PadGeometry = PadGeometry(),
    kernel_sigma_mm: float = DEFAULT_KERNEL_SIGMA_MM,
) -> np.ndarray:
    """The noiseless reading (rows × cols, kPa) of normal forces ``forces_n`` (P,) at ``points_mm`` (P, 2) = (u, v).

    Each force is spread by the cover's Gaussian kernel; a taxel reads the mean pressure over its square
    (the kernel integrated over the square, divided by the square's area). Force that the kernel carries
    outside the sensing area is not read, as on the real pad. Negative forces are refused (contacts push).
    """
    pts = np.asarray(points_mm, dtype=float).reshape(-1, 2)
    f = np.asarray(forces_n, dtype=float).reshape(-1)
    if pts.shape[0] != f.shape[0]:
        raise SketchbotInputError(f"{pts.shape[0]} contact points but {f.shape[0]} forces")
    if not (np.all(np.isfinite(pts)) and np.all(np.isfinite(f))):
        raise SketchbotInputError("contact points and forces must be finite")
    if np.any(f < 0):
        raise SketchbotInputError("normal forces must be ≥ 0 N")
    if not kernel_sigma_mm > 0:
        raise SketchbotInputError(f"kernel width must be > 0 mm, not {kernel_sigma_mm}")
    g = geometry
    if pts.shape[0] == 0:
        return np.zeros(g.shape)
    half = g.pitch_mm / 2.0
    wu = _cell_weights(g.row_centres(), half, pts[:, 0], kernel_sigma_mm)  # (rows, P)
    wv = _cell_weights(g.col_centres(), half, pts[:, 1], kernel_sigma_mm)  # (cols, P)
    newtons = (wu * f[None, :]) @ wv.T  # force on each cell
    return newtons / (g.pitch_mm * g.pitch_mm) * KPA_PER_N_MM2


def add_noise(
    image: np.ndarray,
    rng: np.random.Generator,
    noise_kpa: float = DEFAULT_NOISE_KPA,
    full_scale_kpa: float = DEFAULT_FULL_SCALE_KPA,
    bits: int = DEFAULT_BITS,
) -> np.ndarray:
    """The reading: Gaussian noise of ``noise_kpa``, clipped to [0, full scale] and quantised to ``bits``.

    An unloaded cell reads 0 whatever the noise (a resistive cell has no negative reading), so a pad with no
    contact gives the all-zero frames the detectors skip before the first non-zero frame.
    """
    if noise_kpa < 0 or not full_scale_kpa > 0 or not 1 <= bits <= 24:
        raise SketchbotInputError("noise must be ≥ 0, full scale > 0 and bits in 1 … 24")
    img = np.asarray(image, dtype=float)
    noisy = img + rng.normal(0.0, noise_kpa, size=img.shape) if noise_kpa > 0 else img.copy()
    lsb = full_scale_kpa / (2**bits - 1)
    return np.round(np.clip(noisy, 0.0, full_scale_kpa) / lsb) * lsb


def centroid_mm(image: np.ndarray, geometry: PadGeometry = PadGeometry()) -> tuple[float, float] | None:
    """The pressure-weighted centre (u, v) of an image in the pad frame, or None for an unloaded pad."""
    img = np.asarray(image, dtype=float)
    total = float(img.sum())
    if total <= 0:
        return None
    u = float((img.sum(axis=1) * geometry.row_centres()).sum() / total)
    v = float((img.sum(axis=0) * geometry.col_centres()).sum() / total)
    return (u, v)
