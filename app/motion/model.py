"""Data model of the motion stage: a drawing as strokes in millimetres on a page.

Like vpype's LineCollection, a stroke is a plain numpy array; here (N, 2) float64 in mm,
page origin top-left, y down (SVG convention). Pen-up travel goes from one stroke's last point
to the next stroke's first point.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

A4_LANDSCAPE_MM = (297.0, 210.0)


@dataclass
class Drawing:
    width_mm: float
    height_mm: float
    strokes: list[np.ndarray] = field(default_factory=list)

    def pen_down_length(self) -> float:
        return float(sum(np.linalg.norm(np.diff(s, axis=0), axis=1).sum() for s in self.strokes if len(s) > 1))

    def pen_up_length(self) -> float:
        if len(self.strokes) < 2:
            return 0.0
        ends = np.array([s[-1] for s in self.strokes[:-1]])
        starts = np.array([s[0] for s in self.strokes[1:]])
        return float(np.linalg.norm(starts - ends, axis=1).sum())
