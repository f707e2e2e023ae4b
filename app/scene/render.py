"""Rasterising pictures into cut-outs: colour RGBA (alpha = silhouette) plus a line-art ink layer.

SVG goes through resvg (``resvg_py.svg_to_bytes``) with the viewBox cropped to the content box, so the
picture fills the requested size; raster images are decoded with Pillow under a pixel cap (decompression
bombs are refused) and resized with OpenCV. Cut-outs of the same picture at the same size are cached.
"""

from __future__ import annotations

import io
import re
import zlib
from dataclasses import dataclass

import cv2
import numpy as np
import resvg_py
from PIL import Image

from app.caching import ByteBoundedLRU
from app.scene.sources import Fetched, FetchError

#: Largest raster image decoded (pixels); bigger ones are refused as decompression bombs.
MAX_IMAGE_PIXELS = 40_000_000
#: Largest SVG text accepted (bytes).
MAX_SVG_BYTES = 2_000_000
#: Target width of black strokes in the scene raster (px): 1 mm of pen at the default 4 px/mm.
LINE_PX = 4.0
#: Thinnest stroke relative to the nominal one (very large objects keep some weight).
MIN_STROKE_RATIO = 0.35

_VIEWBOX = re.compile(rb'viewBox="[^"]*"')
_HOSTILE_SVG = re.compile(rb"<!DOCTYPE|<!ENTITY|xlink:href=\"(?!#)|href=\"(?!#)|<script|<foreignObject", re.I)


@dataclass(frozen=True)
class Cutout:
    """An object picture at its drawn size: ``colour`` uint8 H x W x 4 (alpha = silhouette), ``line``
    uint8 H x W ink coverage of the black line art (255 = full ink)."""

    colour: np.ndarray
    line: np.ndarray

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.colour.shape[0]), int(self.colour.shape[1]))

    def silhouette(self, threshold: int = 96) -> np.ndarray:
        """Pixels the object covers (fills over what lies behind it): colour alpha or ink."""
        return (self.colour[:, :, 3] >= threshold) | (self.line >= threshold)


def check_svg(data: bytes) -> None:
    """Refuse SVG that could reach outside (entities, external references, scripts) or is too large."""
    if len(data) > MAX_SVG_BYTES:
        raise FetchError(f"SVG of {len(data)} bytes exceeds the cap of {MAX_SVG_BYTES}")
    m = _HOSTILE_SVG.search(data)
    if m:
        raise FetchError(f"SVG refused: it contains {m.group(0).decode(errors='replace')!r} (external content)")


def _stroke_css(fetched: Fetched, w: int) -> str | None:
    """CSS that thins the black strokes of a large rendering towards :data:`LINE_PX` (never thickens)."""
    if fetched.stroke_units is None or fetched.box is None:
        return None
    nominal = float(fetched.stroke_units)
    width = max(nominal * MIN_STROKE_RATIO, min(nominal, LINE_PX * fetched.box[2] / max(w, 1)))
    if width >= nominal:
        return None
    return f'[stroke="#000"], [stroke="#000000"], [stroke="black"] {{ stroke-width: {width:.3f} }}'


def _svg_rgba(data: bytes, box: tuple[float, float, float, float] | None, w: int, h: int,
              css: str | None = None) -> np.ndarray:
    check_svg(data)
    if box is not None:
        vb = f'viewBox="{box[0]} {box[1]} {box[2]} {box[3]}" preserveAspectRatio="none"'.encode()
        data, n = _VIEWBOX.subn(vb, data, count=1)
        if n == 0:
            raise FetchError("SVG has no viewBox to crop")
    try:
        png = resvg_py.svg_to_bytes(svg_string=data.decode("utf-8"), width=int(w), height=int(h),
                                    skip_system_fonts=True, style_sheet=css)
    except Exception as exc:  # resvg raises plain exceptions for malformed SVG
        raise FetchError(f"SVG could not be rendered: {exc}") from exc
    img = np.asarray(Image.open(io.BytesIO(bytes(png))).convert("RGBA"))
    if img.shape[:2] != (h, w):
        img = cv2.resize(img, (w, h), interpolation=cv2.INTER_AREA)
    return img


def decode_raster(data: bytes) -> np.ndarray:
    """Decode a PNG/JPEG/WebP to RGBA, refusing images over :data:`MAX_IMAGE_PIXELS` before decoding."""
    try:
        im = Image.open(io.BytesIO(data))
        w, h = im.size
        if w * h > MAX_IMAGE_PIXELS:
            raise FetchError(f"image of {w} x {h} px refused as a decompression bomb (cap {MAX_IMAGE_PIXELS} px)")
        return np.asarray(im.convert("RGBA"))
    except FetchError:
        raise
    except Image.DecompressionBombError as exc:
        raise FetchError(f"image refused as a decompression bomb: {exc}") from exc
    except Exception as exc:  # Pillow raises many kinds (UnidentifiedImageError, DecompressionBombError, OSError)
        raise FetchError(f"image could not be decoded: {exc}") from exc


def _raster_rgba(data: bytes, box: tuple[float, float, float, float] | None, w: int, h: int) -> np.ndarray:
    img = decode_raster(data)
    if box is not None:
        x, y, bw, bh = (int(round(v)) for v in box)
        img = img[y: y + bh, x: x + bw]
    interp = cv2.INTER_AREA if img.shape[1] > w else cv2.INTER_LINEAR
    return cv2.resize(img, (w, h), interpolation=interp)


def content_aspect(fetched: Fetched) -> float:
    """Width / height of the picture's content (what fitting into a layout box keeps)."""
    if fetched.box is not None:
        return float(fetched.box[2]) / float(fetched.box[3])
    if fetched.media_type == "image/svg+xml":
        m = re.search(rb'viewBox="\s*[-\d.]+[ ,]+[-\d.]+[ ,]+([\d.]+)[ ,]+([\d.]+)', fetched.data)
        return float(m.group(1)) / float(m.group(2)) if m else 1.0
    img = decode_raster(fetched.data)
    return img.shape[1] / img.shape[0]


def _rgba(data: bytes, media_type: str, box: tuple[float, float, float, float] | None, w: int, h: int,
          css: str | None = None) -> np.ndarray:
    if media_type == "image/svg+xml":
        return _svg_rgba(data, box, w, h, css)
    return _raster_rgba(data, box, w, h)


def derive_line_art(colour: np.ndarray) -> np.ndarray:
    """Ink for a picture that has no line art (a photo cut-out): its outline plus strong colour edges."""
    alpha = colour[:, :, 3].astype(np.float32) / 255.0
    rgb = colour[:, :, :3].astype(np.float32) * alpha[:, :, None] + 255.0 * (1.0 - alpha[:, :, None])
    grey = cv2.GaussianBlur(cv2.cvtColor(rgb.astype(np.uint8), cv2.COLOR_RGB2GRAY), (3, 3), 0)
    edges = cv2.Canny(grey, 60, 160)
    sil = (colour[:, :, 3] > 128).astype(np.uint8) * 255
    outline = cv2.morphologyEx(sil, cv2.MORPH_GRADIENT, np.ones((3, 3), np.uint8))
    return np.maximum(edges, outline)


class CutoutCache:
    """LRU cache of cut-outs, content-addressed: keyed by (picture key, checksum of its bytes, width, height),
    so one cache can serve every source and generator of the process. Bounded by count and by the bytes
    of the arrays it holds (a cut-out of a large object is a hundred times one of a small one)."""

    def __init__(self, max_items: int = 512, max_bytes: int = 96 * 2**20) -> None:
        self._items: ByteBoundedLRU[tuple[str, int, int, int], Cutout] = ByteBoundedLRU(max_bytes, max_items)
        self.max_items = max_items

    def __len__(self) -> int:
        return len(self._items)

    @property
    def bytes(self) -> int:
        return self._items.bytes

    def get(self, key: str, fetched: Fetched, w: int, h: int) -> Cutout:
        digest = zlib.crc32(fetched.line_data or b"", zlib.crc32(fetched.data)) ^ len(fetched.data)
        k = (key, digest, int(w), int(h))
        hit = self._items.get(k)
        if hit is not None:
            return hit
        cut = rasterise(fetched, int(w), int(h))
        self._items.put(k, cut)
        return cut


#: The process-wide cut-out cache generators share by default.
SHARED_CUTOUTS = CutoutCache(max_items=1024, max_bytes=128 * 2**20)


def rasterise(fetched: Fetched, w: int, h: int) -> Cutout:
    """Render a fetched picture to a :class:`Cutout` of exactly w x h pixels (content box stretched to it;
    callers keep the aspect by choosing w / h = :func:`content_aspect`)."""
    if w < 1 or h < 1:
        raise ValueError(f"cut-out size must be positive, got {w} x {h}")
    css = _stroke_css(fetched, w)
    colour = _rgba(fetched.data, fetched.media_type, fetched.box, w, h, css)
    if fetched.line_data is not None:
        line = _rgba(fetched.line_data, fetched.line_media_type or fetched.media_type, fetched.box, w, h, css)
        # line art is black on transparent: ink = alpha weighted by darkness
        ink = line[:, :, 3].astype(np.float32) * (1.0 - line[:, :, :3].mean(axis=2) / 255.0)
        line_ink = np.clip(ink, 0, 255).astype(np.uint8)
    else:
        line_ink = derive_line_art(colour)
    colour.setflags(write=False)
    line_ink.setflags(write=False)
    return Cutout(colour=colour, line=line_ink)
