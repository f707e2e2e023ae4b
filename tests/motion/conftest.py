from __future__ import annotations

import cv2
import numpy as np
import pytest


@pytest.fixture
def line_art() -> np.ndarray:
    """A 1188 x 840 px (4 px/mm, A4) raster of black lines ~3 px wide: a square, a circle, a T and a zig-zag."""
    img = np.full((840, 1188), 255, np.uint8)
    cv2.rectangle(img, (100, 100), (300, 300), 0, 3)
    cv2.circle(img, (600, 400), 120, 0, 3)
    cv2.line(img, (800, 100), (1100, 100), 0, 3)
    cv2.line(img, (950, 100), (950, 350), 0, 3)
    pts = np.array([[100, 600], [200, 700], [300, 600], [400, 700], [500, 600]], np.int32)
    cv2.polylines(img, [pts], False, 0, 3)
    return img
