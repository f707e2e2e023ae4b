"""Pen-path planning benchmark: sketchbot's plan_paths against vpype on the same SVGs, in the same run.

Inputs (each as generated and shuffled: random order and directions):
- random segments (uniform positions, normal directions, ~8 mm long);
- photo contours: Canny edge contours of an Abstract Scenes picture (shared data) or, without it, of a synthetic
  photograph (smooth random field with shading and noise);
- OpenMoji line art composed into a scene (resvg raster -> sketchbot stroke extraction), when OpenMoji SVGs exist.

For each: vpype ``linemerge linesort`` and ``linemerge linesort --two-opt`` and ours; pen-up length (mm), pen
lifts, wall time; our ratio to vpype's best pen-up and to its time; and two lower bounds:
- MST: the minimum spanning tree over stroke ends where each stroke's own ends (every vertex for a closed
  stroke) are joined at zero cost;
- matching (up to 8,000 odd nodes; :func:`matching_lower_bound`): the pen-up moves of any plan, plus one
  free move from its last point back to its first, join up every odd-degree node of the line network
  (crossings are nodes: the pen may turn there), so they cost at least a minimum perfect matching of those
  nodes with two free partners, and at least half the assignment problem over them (the matching's LP
  relaxation; ``scipy.optimize.linear_sum_assignment``). The network is the one ``plan_paths`` draws
  (:func:`node_crossings` + :func:`merge_strokes`), so the bound holds for vpype's plans (which never turn at a
  crossing) as well as for ours. Then the matching itself, with two free ends (:func:`open_matching`): tight,
  but a bound only up to its k-nearest restriction.

Pen-up length is counted the same way for all: vpype's ``pen_up_length`` and ``Drawing.pen_up_length`` both sum
the moves from each stroke's end to the next stroke's start (the move from the pen's home to the first stroke is
not counted by either), on the same SVG as read back from disk.

``--long S`` adds a reference row: ``plan_paths`` with an S-second budget and the TSP solver on the whole tour up
to 8,000 nodes (about the optimum: compare with the target, which is a ratio to vpype's best).

    .venv/bin/python bench/paths_bench.py [--quick] [--n 2000] [--big 20000] [--long 30] [--only NAME]
"""

from __future__ import annotations

import argparse
import glob
import importlib.util
import io
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import minimum_spanning_tree
from scipy.spatial import Delaunay
from scipy.spatial.distance import cdist

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.motion.export import drawing_to_svg, svg_to_drawing  # noqa: E402
from app.motion.model import Drawing  # noqa: E402
from app.motion.paths import PathParams, merge_strokes, node_crossings, plan_paths  # noqa: E402
from app.motion.strokes import extract_drawing  # noqa: E402

PX_MM = 25.4 / 96.0
SHARED = Path(__file__).resolve().parents[2] / "shared" / "data"


def random_segments(n: int, seed: int) -> Drawing:
    rng = np.random.default_rng(seed)
    a = rng.uniform([5, 5], [292, 205], size=(n, 2))
    b = np.clip(a + rng.normal(size=(n, 2)) * 8.0, 0, [297, 210])
    return Drawing(297, 210, [np.stack([p, q]) for p, q in zip(a, b, strict=True)])


def random_lines(n: int, seed: int) -> Drawing:
    """Like ``vpype random``: segments whose two ends are uniform over the page."""
    rng = np.random.default_rng(seed)
    a = rng.uniform([0, 0], [297, 210], size=(n, 2))
    b = rng.uniform([0, 0], [297, 210], size=(n, 2))
    return Drawing(297, 210, [np.stack([p, q]) for p, q in zip(a, b, strict=True)])


def synthetic_photo(seed: int, shape=(840, 1188)) -> np.ndarray:
    rng = np.random.default_rng(seed)
    field = np.zeros(shape, np.float32)
    for scale in (4, 8, 16, 32):
        small = rng.normal(size=(shape[0] // (128 // scale) + 2, shape[1] // (128 // scale) + 2)).astype(np.float32)
        field += cv2.resize(small, (shape[1], shape[0]), interpolation=cv2.INTER_CUBIC) / scale**0.5
    yy, xx = np.mgrid[0:shape[0], 0:shape[1]]
    field += (xx / shape[1]) * 1.5
    field += rng.normal(scale=0.05, size=shape).astype(np.float32)
    img = cv2.normalize(field, None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)
    return img


def _photographs() -> list[Path]:
    """Real photographs shipped inside scikit-image's wheel (camera, coffee, astronaut, chelsea), if installed."""
    spec = importlib.util.find_spec("skimage")
    if spec is None or not spec.submodule_search_locations:
        return []
    data = Path(list(spec.submodule_search_locations)[0]) / "data"
    return [data / f for f in ("camera.png", "coffee.png", "astronaut.png", "chelsea.png") if (data / f).exists()]


def photo_contours(seed: int, levels: int = 5) -> tuple[Drawing, str]:
    """Closed iso-contours of a blurred photograph at several grey levels, fitted on the page, simplified."""
    photos = _photographs()
    if photos:
        src = photos[seed % len(photos)]
        img = cv2.imread(str(src), cv2.IMREAD_GRAYSCALE)
        name = f"photo contours ({src.name})"
    else:
        img = synthetic_photo(seed)
        name = "photo contours (synthetic photo)"
    h, w = img.shape
    scale = min(297.0 / w, 210.0 / h)
    img = cv2.GaussianBlur(img, (5, 5), 0)
    strokes = []
    for level in np.linspace(0, 255, levels + 2)[1:-1]:
        mask = (img > level).astype(np.uint8)
        contours, _ = cv2.findContours(mask, cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
        for c in contours:
            if len(c) < 8:
                continue
            c = cv2.approxPolyDP(c, 0.6, True)[:, 0, :].astype(float) * scale
            if len(c) >= 3:
                strokes.append(np.concatenate([c, c[:1]]))
    return Drawing(297, 210, strokes), name


def openmoji_scene(seed: int, count: int = 14) -> Drawing | None:
    files = sorted(glob.glob("/tmp/om/package/black/svg/*.svg"))
    if not files:
        return None
    import resvg_py
    from PIL import Image

    rng = np.random.default_rng(seed)
    canvas = Image.new("L", (1188, 840), 255)
    for f in rng.choice(files, size=count, replace=False):
        size = int(rng.integers(160, 300))
        png = resvg_py.svg_to_bytes(svg_path=str(f), width=size, height=size)
        im = Image.open(io.BytesIO(bytes(png))).convert("RGBA")
        x, y = int(rng.integers(0, 1188 - size)), int(rng.integers(0, 840 - size))
        canvas.paste(im.convert("L"), (x, y), im)
    return extract_drawing(np.array(canvas))


def shuffled(d: Drawing, seed: int) -> Drawing:
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(d.strokes))
    flips = rng.random(len(d.strokes)) < 0.5
    return Drawing(d.width_mm, d.height_mm, [d.strokes[i][::-1] if f else d.strokes[i] for i, f in
                                             zip(order, flips, strict=True)])


def mst_lower_bound(d: Drawing) -> float:
    pts, groups = [], []
    for k, s in enumerate(d.strokes):
        closed = len(s) > 2 and np.array_equal(s[0], s[-1])
        p = s[:-1] if closed else s[[0, -1]]
        pts.append(p)
        groups.append(np.full(len(p), k))
    tree = stroke_spanning_tree(np.concatenate(pts), np.concatenate(groups))
    return 0.0 if tree is None else float(tree.sum())


def stroke_spanning_tree(points: np.ndarray, group: np.ndarray) -> coo_matrix | None:
    """The minimum spanning tree (a sparse matrix of edge lengths) over ``points`` (N, 2) where the points of
    one ``group`` (a stroke) are joined at zero cost (1e-12: chains along each group), so its other edges join
    the strokes up by their distances; from the Delaunay edges (the Euclidean MST is among them). None below
    three distinct points."""
    pts_a, idx = np.unique(points + 0.0, axis=0, return_index=True)
    grp = group[idx]
    n = len(pts_a)
    if n < 3:
        return None
    jitter = pts_a + np.random.default_rng(0).normal(scale=1e-9, size=pts_a.shape)
    tri = Delaunay(jitter)
    e = np.concatenate([tri.simplices[:, [0, 1]], tri.simplices[:, [1, 2]], tri.simplices[:, [0, 2]]])
    e = np.unique(np.sort(e, axis=1), axis=0)
    e = e[grp[e[:, 0]] != grp[e[:, 1]]]
    w = np.hypot(*(pts_a[e[:, 0]] - pts_a[e[:, 1]]).T) + 1e-12
    # zero-cost edges chain the points of each stroke
    order = np.argsort(grp, kind="stable")
    same = grp[order][1:] == grp[order][:-1]
    z = np.stack([order[:-1][same], order[1:][same]], axis=1)
    rows = np.concatenate([e[:, 0], z[:, 0]])
    cols = np.concatenate([e[:, 1], z[:, 1]])
    ww = np.concatenate([w, np.full(len(z), 1e-12)])
    return minimum_spanning_tree(coo_matrix((ww, (rows, cols)), shape=(n, n))).tocoo()


def _odd_nodes(d: Drawing, params: PathParams | None = None) -> np.ndarray:
    """The odd-degree nodes of the line network ``plan_paths`` draws: every one ends exactly one stroke of the
    Euler decomposition (closed strokes have none)."""
    p = params or PathParams()
    strokes = [s for s in d.strokes if len(s) > 1]
    strokes = merge_strokes(node_crossings(strokes, p.join_tolerance_mm, p.max_crossings), p.join_tolerance_mm)
    ends = [s[[0, -1]] for s in strokes if not np.array_equal(s[0], s[-1])]
    return np.concatenate(ends) if ends else np.zeros((0, 2))


def matching_lower_bound(pts: np.ndarray, max_nodes: int = 8000) -> float | None:
    """Half the assignment relaxation of the min perfect matching over the odd nodes (see top): a proof."""
    if len(pts) == 0:  # closed loops only: no odd node, the bound says nothing
        return 0.0
    if len(pts) > max_nodes:
        return None
    m = len(pts)
    big = 1e9
    cost = np.zeros((m + 2, m + 2))  # two free partners: the plan's first and last point
    cost[:m, :m] = cdist(pts, pts)
    np.fill_diagonal(cost, big)
    cost[m:, m:] = big
    rows, cols = linear_sum_assignment(cost)
    return float(cost[rows, cols].sum() / 2)


def open_matching(pts: np.ndarray, k: int = 10) -> float | None:
    """The minimum perfect matching of the odd nodes with two of them left free (the pen path's ends), over
    each node's k nearest: the Lagrangian bound max_W [g(W) - 2W], g(W) the minimum matching when any node may
    instead pay W to stay unmatched (``pymatching``'s boundary). Equal to the open matching when some W leaves
    exactly two unmatched; a lower bound on every plan up to the k-nearest restriction (the bench prints k=10
    and k=30: equal values mean longer pairs never pay)."""
    import pymatching

    from app.motion.paths.matching import knn_edges

    if len(pts) < 4:
        return None
    edges = knn_edges(pts, k)
    length = np.hypot(*(pts[edges[:, 0]] - pts[edges[:, 1]]).T)
    nn = float(np.median(np.sort(length)[: len(pts)]))
    best = 0.0
    for w in nn * 2.0 ** np.arange(-2, 12, 0.25):
        graph = pymatching.Matching()
        for (u, v), x in zip(edges.tolist(), length.tolist(), strict=True):
            graph.add_edge(u, v, weight=max(x, 1e-9))
        for u in range(len(pts)):
            graph.add_boundary_edge(u, weight=float(w))
        pairs = graph.decode_to_matched_dets_array(np.ones(len(pts), np.uint8))
        real = (pairs >= 0).all(axis=1)
        g = np.hypot(*(pts[pairs[real, 0]] - pts[pairs[real, 1]]).T).sum() + w * int((~real).sum())
        best = max(best, float(g - 2 * w))
    return best


def run_vpype(svg_path: str, pipeline: str) -> tuple[float, int, float, float]:
    import vpype as vp
    import vpype_cli

    doc = vp.read_multilayer_svg(svg_path, quantization=0.05 / PX_MM)
    t = time.perf_counter()
    out = vpype_cli.execute(pipeline, doc)
    dt = time.perf_counter() - t
    up = sum(layer.pen_up_length()[0] for layer in out.layers.values())
    lifts = sum(len(layer) for layer in out.layers.values()) - 1
    return up * PX_MM, lifts, dt, out.length() * PX_MM


def bench_case(name: str, d: Drawing, rows: list[dict], long_s: float = 0.0) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = str(Path(tmp) / "in.svg")
        Path(path).write_text(drawing_to_svg(d))
        drawing = svg_to_drawing(Path(path).read_text())
        results = {}
        for label, pipe in (("vpype linemerge linesort", "linemerge linesort"),
                            ("vpype linemerge linesort --two-opt", "linemerge linesort --two-opt")):
            results[label] = run_vpype(path, pipe)
        t = time.perf_counter()
        ours = plan_paths(drawing)
        dt = time.perf_counter() - t
        results["sketchbot plan_paths"] = (ours.pen_up_length(), len(ours.strokes) - 1, dt, ours.pen_down_length())
        if long_s > 0:
            t = time.perf_counter()
            ref = plan_paths(drawing, PathParams(time_budget_s=long_s, tsp_max_nodes=8000))
            results[f"reference: plan_paths {long_s:g} s"] = (ref.pen_up_length(), len(ref.strokes) - 1,
                                                             time.perf_counter() - t, ref.pen_down_length())
        lb = mst_lower_bound(drawing)
        odd = _odd_nodes(drawing)
        lb_match = matching_lower_bound(odd)
        om10, om30 = (open_matching(odd, 10), open_matching(odd, 30)) if len(odd) <= 8000 else (None, None)
    best_label = min((k for k in results if k.startswith("vpype")), key=lambda k: results[k][0])
    best_up, _, best_t, _ = results[best_label]
    down_in = drawing.pen_down_length()
    print(f"\n## {name}: {len(drawing.strokes)} strokes, pen-down {down_in:.0f} mm, "
          f"input pen-up {drawing.pen_up_length():.0f} mm, MST lower bound {lb:.0f} mm "
          f"({lb / best_up:.3f} x vpype best), matching lower bound "
          + ("not computed (too big)" if lb_match is None else "0 (no odd node)" if lb_match == 0
             else f"{lb_match:.0f} mm ({lb_match / best_up:.3f} x)")
          + ("" if om10 is None else f", open min matching (k=10 / 30) {om10:.0f} / {om30:.0f} mm "
             f"({om10 / best_up:.3f} / {om30 / best_up:.3f} x)"))
    print(f"{'':36s} {'pen-up mm':>10s} {'lifts':>6s} {'time s':>8s} {'pen-down':>9s}")
    for label, (up, lifts, t, down) in results.items():
        print(f"{label:36s} {up:10.1f} {lifts:6d} {t:8.3f} {down / down_in:9.4f}")
    for label, (up, *_rest) in results.items():
        if label.startswith("reference"):
            print(f"{label}: pen-up {up / best_up:.3f} x vpype best")
    up, lifts, t, down = results["sketchbot plan_paths"]
    ratio_up, ratio_t = up / best_up, t / best_t
    tightest = max(lb, lb_match or 0, om30 or 0, 1e-9)
    print(f"ours / vpype best ({best_label[6:]}): pen-up {ratio_up:.3f}, time {ratio_t:.2f}, "
          f"lifts {lifts}/{results[best_label][1]}; ours / lower bound {up / tightest:.3f}")
    rows.append({"case": name, "up_ratio": ratio_up, "time_ratio": ratio_t, "down_ratio": down / down_in})


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=2000, help="random segments")
    ap.add_argument("--big", type=int, default=0, help="also a random-segments case of this many strokes")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--big-only", action="store_true", help="only the --big case")
    ap.add_argument("--long", type=float, default=0.0, help="also a long plan_paths run of this many seconds")
    ap.add_argument("--only", default="", help="only the cases whose name contains this")
    args = ap.parse_args()
    rows: list[dict] = []
    cases: list[tuple[str, Drawing]] = [
        (f"random segments, short ({args.n})", random_segments(args.n, args.seed)),
        (f"random segments, vpype random ({args.n})", random_lines(args.n, args.seed)),
    ]
    photo, pname = photo_contours(args.seed)
    cases.append((pname, photo))
    om = openmoji_scene(args.seed)
    if om is not None:
        cases.append(("OpenMoji line-art scene", om))
    if args.big_only:
        cases = []
    if args.big:
        cases.append((f"random segments, short ({args.big})", random_segments(args.big, args.seed + 1)))
    cases = [(name, d) for name, d in cases if args.only in name]
    for name, d in cases:
        bench_case(name, d, rows, args.long)
        if not args.quick:
            bench_case(name + ", shuffled", shuffled(d, args.seed + 7), rows, args.long)
    print("\n## summary (targets: pen-up <= 0.85 line art / photo, <= 0.90 random; time <= 3; pen-down 1 +- 0.005)")
    for r in rows:
        target = 0.90 if r["case"].startswith("random") else 0.85
        ok = r["up_ratio"] <= target and r["time_ratio"] <= 3.0 and abs(r["down_ratio"] - 1) <= 0.005
        print(f"{r['case']:48s} pen-up x{r['up_ratio']:.3f}  time x{r['time_ratio']:.2f}  "
              f"pen-down x{r['down_ratio']:.4f}  {'OK' if ok else 'MISS'}")


if __name__ == "__main__":
    main()
