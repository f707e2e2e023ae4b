"""Stroke-extraction benchmark: an A4 raster at 10 px/mm (2970 x 2100 px) -> strokes, target < 2 s.

The raster is OpenMoji line art composed into a scene (when /tmp/om/package/black/svg exists), else a synthetic
line drawing (lines, circles, a filled block). Baseline measured in the same run: OpenCV's own pass over the same
raster (Otsu threshold + findContours, no centrelines, no simplification), so the ratio says what the
centreline tracing costs over the cheapest vectorisation.

    .venv/bin/python bench/strokes_bench.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import glob
import io
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.motion.binarize import ExtractParams  # noqa: E402
from app.motion.paths import drawing_stats  # noqa: E402
from app.motion.strokes import extract_drawing  # noqa: E402

W, H = 2970, 2100
HATCH = ExtractParams(hatch=True)


def openmoji_raster(seed: int = 0, count: int = 16) -> np.ndarray | None:
    files = sorted(glob.glob("/tmp/om/package/black/svg/*.svg"))
    if not files:
        return None
    import resvg_py
    from PIL import Image

    rng = np.random.default_rng(seed)
    canvas = Image.new("L", (W, H), 255)
    for f in rng.choice(files, size=count, replace=False):
        size = int(rng.integers(400, 800))
        png = resvg_py.svg_to_bytes(svg_path=str(f), width=size, height=size)
        im = Image.open(io.BytesIO(bytes(png))).convert("RGBA")
        canvas.paste(im.convert("L"), (int(rng.integers(0, W - size)), int(rng.integers(0, H - size))), im)
    return np.array(canvas)


def synthetic_raster(seed: int = 0, dense: bool = False) -> np.ndarray:
    """Line art: 0.6 mm lines up to 100 mm long, circles, one filled block; ``dense``: 300 page-long 0.7 mm lines
    and 100 circles (a stress case with ~45% ink and ~13,000 strokes)."""
    rng = np.random.default_rng(seed)
    img = np.full((H, W), 255, np.uint8)
    if dense:
        for _ in range(300):
            p = rng.integers(0, [W, H], size=(2, 2))
            cv2.line(img, tuple(map(int, p[0])), tuple(map(int, p[1])), 0, 7)
        for _ in range(100):
            c = rng.integers(0, [W, H])
            cv2.circle(img, tuple(map(int, c)), int(rng.integers(20, 200)), 0, 6)
    else:
        for _ in range(250):
            p = rng.integers(0, [W, H], size=2)
            q = np.clip(p + rng.normal(size=2) * 400, 0, [W - 1, H - 1]).astype(int)
            cv2.line(img, tuple(map(int, p)), tuple(map(int, q)), 0, 6)
        for _ in range(60):
            c = rng.integers(0, [W, H])
            cv2.circle(img, tuple(map(int, c)), int(rng.integers(20, 200)), 0, 6)
    cv2.rectangle(img, (100, 100), (400, 300), 0, -1)
    return img


def opencv_baseline(img: np.ndarray) -> int:
    _, ink = cv2.threshold(img, 0, 255, cv2.THRESH_BINARY_INV + cv2.THRESH_OTSU)
    contours, _ = cv2.findContours(ink, cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
    return len(contours)


def timed(fn, repeat: int) -> tuple[float, object]:  # type: ignore[no-untyped-def]
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    cases = []
    om = openmoji_raster()
    if om is not None:
        cases.append(("OpenMoji scene", om))
    cases.append(("synthetic line art", synthetic_raster()))
    cases.append(("dense stress case (45% ink)", synthetic_raster(dense=True)))
    for name, img in cases:
        t_base, n_contours = timed(lambda img=img: opencv_baseline(img), args.repeat)
        t_ours, drawing = timed(lambda img=img: extract_drawing(img, page_mm=(297.0, 210.0)), args.repeat)
        t_hatch, _ = timed(lambda img=img: extract_drawing(img, params=HATCH), args.repeat)
        stats = drawing_stats(drawing)  # type: ignore[arg-type]
        print(f"## {name}: {W} x {H} px (10 px/mm), ink fraction {float((img < 128).mean()):.3f}")
        print(f"opencv threshold + findContours : {t_base:7.3f} s ({n_contours} contours)")
        print(f"sketchbot extract_drawing       : {t_ours:7.3f} s ({stats['strokes']} strokes, "
              f"{stats['pen_down_mm']:.0f} mm)  ratio x{t_ours / t_base:.1f}  target < 2 s: "
              f"{'OK' if t_ours < 2.0 else 'MISS'}")
        print(f"  with hatching                 : {t_hatch:7.3f} s")


if __name__ == "__main__":
    main()
