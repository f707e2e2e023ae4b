"""The compositor: cut-outs placed in their layout boxes, drawn back to front with real occlusion.

Pure numpy over one canvas. Per object, in ascending z (the layout's drawing order), the visible
silhouette is filled with paper white and then the object's black lines are inked, so an object in front
hides the lines behind it (the scene raster the motion stage binarises). The colour preview alpha-blends
the colour cut-outs in the same order, tinted by colour adjectives. An owner map records which object is
frontmost at each pixel; the per-object masks are the visible silhouettes after occlusion.
"""

from __future__ import annotations

import colorsys
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from app.scene.render import Cutout

#: colour adjective -> RGB (0..1) used to tint the preview (the line art is not affected).
COLOURS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.15, 0.13), "crimson": (0.75, 0.08, 0.2), "scarlet": (0.9, 0.14, 0.0),
    "maroon": (0.5, 0.0, 0.0), "orange": (0.96, 0.55, 0.1), "yellow": (0.98, 0.86, 0.17),
    "gold": (0.9, 0.72, 0.1), "golden": (0.9, 0.72, 0.1), "green": (0.2, 0.65, 0.25), "lime": (0.55, 0.85, 0.2),
    "olive": (0.5, 0.5, 0.1), "blue": (0.2, 0.45, 0.85), "navy": (0.1, 0.15, 0.45), "cyan": (0.1, 0.75, 0.85),
    "turquoise": (0.2, 0.8, 0.75), "teal": (0.0, 0.5, 0.5), "purple": (0.55, 0.25, 0.7),
    "violet": (0.55, 0.35, 0.85), "magenta": (0.85, 0.2, 0.7), "pink": (0.97, 0.6, 0.75),
    "brown": (0.55, 0.35, 0.18), "tan": (0.82, 0.7, 0.5), "beige": (0.9, 0.85, 0.7), "khaki": (0.76, 0.69, 0.5),
    "black": (0.15, 0.15, 0.15), "white": (0.97, 0.97, 0.97), "ivory": (1.0, 1.0, 0.92),
    "cream": (1.0, 0.97, 0.85), "grey": (0.55, 0.55, 0.55), "gray": (0.55, 0.55, 0.55),
    "silver": (0.75, 0.75, 0.78),
}

#: size adjective -> scale factor applied to the fitted picture (about its bottom centre), for layouts that did not
#: scale their boxes (:func:`app.layout.sizing.size_factor` takes the product).
SIZE_FACTORS: dict[str, float] = {
    "tiny": 0.6, "miniature": 0.65, "mini": 0.7, "little": 0.8, "small": 0.8, "short": 0.85, "medium": 1.0,
    "big": 1.2, "large": 1.2, "tall": 1.15, "huge": 1.35, "giant": 1.4, "enormous": 1.4, "massive": 1.35,
}


@dataclass(frozen=True)
class Placement:
    """One object to draw: its cut-out already sized to ``box_px`` (x, y, w, h in canvas px)."""

    id: str
    box_px: tuple[int, int, int, int]
    z: int
    flip: bool
    cutout: Cutout
    colour: str | None = None


def clipped(cutout: Cutout, box_px: tuple[int, int, int, int], flip: bool, clip: tuple[int, int, int, int]
            ) -> Cutout:
    """The cut-out with everything outside the canvas rectangle ``clip`` made transparent and ink-free (the picture
    drawn at ``box_px``, mirrored when ``flip``): an occupant seen only through a window."""
    bx, by, bw, bh = box_px
    cx, cy, cw, ch = clip
    rows = np.zeros(bh, bool)
    rows[max(0, cy - by):max(0, min(bh, cy + ch - by))] = True
    lo, hi = max(0, cx - bx), max(0, min(bw, cx + cw - bx))
    cols = np.zeros(bw, bool)
    if flip:  # picture column j is drawn at canvas column bx + bw - 1 - j
        cols[bw - hi:bw - lo] = True
    else:
        cols[lo:hi] = True
    keep = rows[:, None] & cols[None, :]
    colour = cutout.colour.copy()
    colour[..., 3] = np.where(keep, colour[..., 3], 0)
    return Cutout(colour=colour, line=np.where(keep, cutout.line, 0).astype(cutout.line.dtype))


def fit_box(aspect: float, box: tuple[float, float, float, float], scale: float = 1.0) -> tuple[int, int, int, int]:
    """The largest box of the given width/height ``aspect`` inside ``box`` (px), bottom-aligned and centred
    horizontally, then scaled by ``scale`` about its bottom centre. Returns integer (x, y, w, h), w, h >= 1."""
    bx, by, bw, bh = box
    if bw <= 0 or bh <= 0:
        raise ValueError(f"layout box must have a positive size, got {box}")
    if bw / bh > aspect:
        h = bh
        w = bh * aspect
    else:
        w = bw
        h = bw / aspect
    w, h = w * scale, h * scale
    cx, bottom = bx + bw / 2.0, by + bh
    x0, y0 = cx - w / 2.0, bottom - h
    return (int(round(x0)), int(round(y0)), max(1, int(round(w))), max(1, int(round(h))))


def colour_of(properties: Sequence[str]) -> str | None:
    for p in properties:
        if p.lower() in COLOURS:
            return p.lower()
    return None


def tint(rgba: np.ndarray, colour: str) -> np.ndarray:
    """Recolour the coloured (saturated) parts of a colour cut-out towards ``colour``, keeping shading.

    Grey and black pixels (outlines, wheels, shadows) keep their colour; white/black/grey targets change the
    lightness instead of the hue.
    """
    target = COLOURS[colour]
    rgb = rgba[:, :, :3].astype(np.float32) / 255.0
    mx, mn = rgb.max(axis=2), rgb.min(axis=2)
    sat = np.where(mx > 1e-6, (mx - mn) / np.maximum(mx, 1e-6), 0.0)
    paint = (sat > 0.18) & (rgba[:, :, 3] > 0)
    light = 0.299 * rgb[:, :, 0] + 0.587 * rgb[:, :, 1] + 0.114 * rgb[:, :, 2]
    tl = 0.299 * target[0] + 0.587 * target[1] + 0.114 * target[2]
    # keep each pixel's relative lightness: shade = its lightness over the mean painted lightness
    mean_l = float(light[paint].mean()) if paint.any() else 0.5
    shade = np.clip(light / max(mean_l, 1e-3), 0.5, 1.5)
    h, s, _ = colorsys.rgb_to_hsv(*target)
    new = np.empty_like(rgb)
    base = np.array(target, np.float32)
    new[:] = np.clip(base[None, None, :] * shade[:, :, None], 0.0, 1.0)
    if s < 0.1:  # achromatic target: lightness only
        new[:] = np.clip(tl * shade, 0.0, 1.0)[:, :, None]
    out = rgba.copy()
    out[:, :, :3] = np.where(paint[:, :, None], (new * 255.0 + 0.5).astype(np.uint8), rgba[:, :, :3])
    del h
    return out


def _clip(box: tuple[int, int, int, int], width: int, height: int) -> tuple[slice, slice, slice, slice] | None:
    """Canvas and cut-out slices of a box clipped to the canvas (None when entirely outside)."""
    x, y, w, h = box
    x0, y0, x1, y1 = max(0, x), max(0, y), min(width, x + w), min(height, y + h)
    if x1 <= x0 or y1 <= y0:
        return None
    return slice(y0, y1), slice(x0, x1), slice(y0 - y, y1 - y), slice(x0 - x, x1 - x)


@dataclass(frozen=True)
class Paper:
    """The canvas before any object: the background's raster and colour preview (computed once per context)."""

    raster: np.ndarray  # H x W uint8
    preview: np.ndarray  # H x W x 3 uint8

    @classmethod
    def blank(cls, width: int, height: int) -> Paper:
        return cls(np.full((height, width), 255, np.uint8), np.full((height, width, 3), 255, np.uint8))

    @classmethod
    def from_background(cls, background: Cutout) -> Paper:
        bg = background.colour.astype(np.float32)
        a = bg[:, :, 3:4] / 255.0
        preview = bg[:, :, :3] * a + 255.0 * (1.0 - a)
        preview *= (1.0 - background.line.astype(np.float32) / 255.0)[:, :, None]
        raster = (255 - background.line).astype(np.uint8)
        return cls(raster, np.clip(preview + 0.5, 0, 255).astype(np.uint8))


def silhouette(colour: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Where a cut-out covers what is behind it: its colour's opaque pixels and its lines (bool, H x W)."""
    return (colour[:, :, 3] >= 96) | (line >= 96)


def compose(
    width: int,
    height: int,
    placements: Sequence[Placement],
    background: Cutout | Paper | None = None,
) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
    """Draw the placements back to front; returns (raster H x W uint8, preview H x W x 3 uint8, masks).

    Occlusion: for each object (ascending z, ties in the given order) the canvas under its silhouette is
    set to white before its lines are inked (min with 255 - ink), so nearer objects hide farther lines.
    """
    if background is None:
        paper = Paper.blank(width, height)
    elif isinstance(background, Paper):
        paper = background
    else:
        paper = Paper.from_background(background)
    if paper.raster.shape != (height, width):
        raise ValueError(f"background is {paper.raster.shape}, canvas is {(height, width)}")
    raster = paper.raster.copy()
    preview = paper.preview.copy()
    owner = np.full((height, width), -1, np.int16)
    order = sorted(range(len(placements)), key=lambda i: placements[i].z)
    boxes: dict[int, tuple[slice, slice]] = {}
    for i in order:
        p = placements[i]
        sl = _clip(p.box_px, width, height)
        if sl is None:
            continue
        cy, cx, oy, ox = sl
        boxes[i] = (cy, cx)
        colour, line = p.cutout.colour, p.cutout.line
        if colour.shape[:2] != (p.box_px[3], p.box_px[2]):
            raise ValueError(f"cut-out of {p.id} is {colour.shape[:2]}, box is {p.box_px[3]} x {p.box_px[2]}")
        if p.flip:
            colour, line = colour[:, ::-1], line[:, ::-1]
        colour, line = colour[oy, ox], line[oy, ox]
        if p.colour and p.colour in COLOURS:
            colour = tint(colour, p.colour)
        sil = silhouette(colour, line)
        # raster: paper under the silhouette, then the ink
        r = raster[cy, cx]
        r[sil] = 255
        np.minimum(r, 255 - line, out=r)
        # preview: alpha blend the colour picture over the white-filled silhouette, then darken by the ink
        pv = preview[cy, cx]
        base = pv.astype(np.float32)
        base[sil] = 255.0
        a = colour[:, :, 3:4].astype(np.float32) / 255.0
        out = colour[:, :, :3].astype(np.float32) * a + base * (1.0 - a)
        out *= (1.0 - line.astype(np.float32) / 255.0)[:, :, None]
        pv[:] = np.clip(out + 0.5, 0, 255).astype(np.uint8)
        owner[cy, cx][sil] = i
    masks: dict[str, np.ndarray] = {}
    for i, p in enumerate(placements):
        m = np.zeros((height, width), bool)
        if i in boxes:
            cy, cx = boxes[i]
            m[cy, cx] = owner[cy, cx] == i
        masks[p.id] = m
    return raster, preview, masks
