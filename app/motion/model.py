"""Data model of the motion stage: a drawing as strokes in millimetres on a page.

Like vpype's LineCollection, a stroke is a plain numpy array; here (N, 2) float64 in mm,
page origin top-left, y down (SVG convention). Pen-up travel goes from one stroke's last point
to the next stroke's first point.

A :class:`Drawing` is checked once, when it is made (as ``LineCollection.append`` does), so its consumers
(paths, robot, exports) need not check again: the page is a positive finite size, every stroke an (N, 2)
float64 array of finite coordinates with N >= 1 (a single point is a dot: the pen goes down and up there),
empty strokes are left out, and the arrays are the drawing's own read-only copies.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

import numpy as np

from app.errors import SketchbotInputError

A4_LANDSCAPE_MM = (297.0, 210.0)


def valid_strokes(strokes: list[np.ndarray]) -> list[np.ndarray]:
    """Read-only float64 copies of ``strokes``, empty ones left out; :class:`SketchbotInputError` naming the
    first stroke that is not an (N, 2) array of points or has a non-finite coordinate."""
    out: list[np.ndarray] = []
    for i, stroke in enumerate(strokes):
        a = np.array(stroke, dtype=np.float64, order="C")  # a copy: the caller's array may change later
        if a.ndim != 2 or a.shape[1] != 2:
            raise SketchbotInputError(f"stroke {i} must be an (N, 2) array of points, got shape {a.shape}")
        if not len(a):
            continue
        finite = np.isfinite(a).all(axis=1)
        if not finite.all():
            j = int(np.flatnonzero(~finite)[0])
            raise SketchbotInputError(f"point {j} of stroke {i} has a non-finite coordinate: {a[j].tolist()}")
        a.flags.writeable = False
        out.append(a)
    return out


def pen_up_length(strokes: list[np.ndarray]) -> float:
    """Pen-up travel (mm) of drawing ``strokes`` in order: each stroke's end to the next stroke's start."""
    if len(strokes) < 2:
        return 0.0
    ends = np.array([s[-1] for s in strokes[:-1]])
    starts = np.array([s[0] for s in strokes[1:]])
    return float(np.linalg.norm(starts - ends, axis=1).sum())


@dataclass(frozen=True)
class Drawing:
    """Strokes on a page of ``width_mm`` x ``height_mm``, checked when made (see the module docstring).

    Frozen, and its strokes are read-only: a changed drawing is a new ``Drawing`` (or ``dataclasses.replace``),
    which is checked again.
    """

    width_mm: float
    height_mm: float
    strokes: list[np.ndarray] = field(default_factory=list)

    def __post_init__(self) -> None:
        for name in ("width_mm", "height_mm"):
            value = getattr(self, name)
            if isinstance(value, bool) or not (isinstance(value, numbers.Real) and value > 0 and math.isfinite(value)):
                raise SketchbotInputError(f"the page size must be positive millimetres, got {name}={value!r}")
        object.__setattr__(self, "strokes", valid_strokes(self.strokes))

    def pen_down_length(self) -> float:
        return float(sum(np.linalg.norm(np.diff(s, axis=0), axis=1).sum() for s in self.strokes))

    def pen_up_length(self) -> float:
        return pen_up_length(self.strokes)
