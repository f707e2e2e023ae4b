"""Rasterising pictures: content-box crop, pen-width strokes, caching."""

from __future__ import annotations

import numpy as np

from app.scene import EmbeddedLibrary, Fetched
from app.scene.render import LINE_PX, CutoutCache, content_aspect, rasterise


def _stroke_width_px(line: np.ndarray) -> float:
    """Median run length of ink along rows: about the drawn stroke width."""
    ink = line > 128
    runs = []
    for row in ink[:: max(1, ink.shape[0] // 60)]:
        d = np.diff(np.concatenate([[0], row.astype(np.int8), [0]]))
        starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
        runs += list(ends - starts)
    return float(np.median(runs))


def test_big_renders_keep_about_one_pen_width(library: EmbeddedLibrary) -> None:
    key = library.search("elephant")[0].key
    small = library.cutout(key, 72, 60)
    big = library.cutout(key, 720, 600)
    nominal_big = 2.0 * 720 / library.assets[key].box[2]  # what the unscaled 2-unit stroke would be
    assert _stroke_width_px(big.line) < 0.5 * nominal_big
    assert _stroke_width_px(big.line) <= 2 * LINE_PX
    assert _stroke_width_px(small.line) >= 1.0


def test_content_box_fills_the_cutout(library: EmbeddedLibrary) -> None:
    a = library.assets[library.search("bicycle")[0].key]
    f = library.fetch(library.search("bicycle")[0])
    assert abs(content_aspect(f) - a.aspect) < 1e-9
    cut = rasterise(f, 200, int(round(200 / a.aspect)))
    sil = cut.silhouette()
    m = 200 // 12  # the box keeps a one-unit margin (of ~60 units)
    assert sil[:, :m].any() and sil[:, -m:].any() and sil[:m].any() and sil[-m:].any()


def test_cutout_cache_is_content_addressed() -> None:
    svg_a = b'<svg viewBox="0 0 10 10" xmlns="http://www.w3.org/2000/svg"><rect width="10" height="10"/></svg>'
    svg_b = b'<svg viewBox="0 0 10 10" xmlns="http://www.w3.org/2000/svg"><rect width="5" height="10"/></svg>'
    cache = CutoutCache(max_items=2)
    a = cache.get("same-key", Fetched(svg_a, "image/svg+xml"), 10, 10)
    b = cache.get("same-key", Fetched(svg_b, "image/svg+xml"), 10, 10)
    assert (a.colour[:, :, 3] > 0).sum() == 100 and (b.colour[:, :, 3] > 0).sum() == 50
    assert cache.get("same-key", Fetched(svg_a, "image/svg+xml"), 10, 10) is a
    assert not a.colour.flags.writeable  # shared cut-outs are read-only


def test_cutout_cache_is_bounded_by_bytes() -> None:
    svg = b'<svg viewBox="0 0 10 10" xmlns="http://www.w3.org/2000/svg"><rect width="10" height="10"/></svg>'
    cache = CutoutCache(max_items=1000, max_bytes=2 * 2**20)
    for size in range(100, 400, 10):  # 30 cut-outs of up to 400 x 400 px, far more than 2 MiB together
        cache.get("k", Fetched(svg, "image/svg+xml"), size, size)
    assert cache.bytes <= 2 * 2**20 and 0 < len(cache) < 30
