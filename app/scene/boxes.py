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


def layout_box(box: tuple[int, int, int, int], width: int, height: int) -> tuple[float, float, float, float]:
    """A canvas box as a layout box (shares of the canvas width and height): what the layout says of a thing drawn
    there."""
    x, y, w, h = box
    return (x / width, y / height, w / width, h / height)


def intersection(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> tuple[int, int, int, int]:
    """The part of box ``a`` inside box ``b`` (zero width or height when they do not overlap)."""
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    return (x0, y0, max(0, x1 - x0), max(0, y1 - y0))


def picture_point(box: tuple[int, int, int, int], flip: bool, content: tuple[float, float, float, float],
                  x: float, y: float) -> tuple[float, float]:
    """A point given in a picture's own units (``content`` its content box) as drawn at canvas box ``box``
    (mirrored when ``flip``), in canvas px."""
    px, py, pw, ph = box
    fx, fy = (x - content[0]) / content[2], (y - content[1]) / content[3]
    if flip:
        fx = 1.0 - fx
    return px + fx * pw, py + fy * ph
