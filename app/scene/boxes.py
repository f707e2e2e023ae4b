"""Box arithmetic in scene pixels: (x, y, w, h), origin top-left, y down; results are integer boxes in the canvas."""

from __future__ import annotations


def clamp_box(x: float, y: float, w: float, h: float, width: int, height: int) -> tuple[int, int, int, int]:
    """Shift a box inside the canvas (shrinking it about its bottom centre first if it is larger)."""
    s = min(1.0, width / w, height / h)
    if s < 1.0:
        cx, bottom = x + w / 2, y + h
        w, h = w * s, h * s
        x, y = cx - w / 2, bottom - h
    x = min(max(x, 0.0), width - w)
    y = min(max(y, 0.0), height - h)
    return (int(round(x)), int(round(y)), max(1, int(round(w))), max(1, int(round(h))))


def scale_box(box: tuple[int, int, int, int], factor: float, width: int, height: int) -> tuple[int, int, int, int]:
    """Scale about the bottom centre, clamped to the canvas."""
    x, y, w, h = box
    nw, nh = w * factor, h * factor
    cx, bottom = x + w / 2, y + h
    return clamp_box(cx - nw / 2, bottom - nh, nw, nh, width, height)


def shift_box(box: tuple[int, int, int, int], dx: float, dy: float, width: int, height: int,
              ) -> tuple[int, int, int, int]:
    """Moved by (dx, dy) px, clamped to the canvas."""
    x, y, w, h = box
    return clamp_box(x + dx, y + dy, w, h, width, height)
