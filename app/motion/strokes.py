"""Feature extraction, second half (section 4.4.4): from the combined feature map to pen strokes in millimetres.

Thin ink (lines narrower than ``region_factor`` pen widths, as in line art) is reduced to its centreline with
Zhang-Suen thinning, vectorised over the ink pixels; the 1-pixel skeleton becomes a graph (4-neighbour edges,
diagonal edges only where no 4-path exists, so staircases are not junctions) that is cut at junction pixels
into chains, each chain ordered by one depth-first traversal. Chains ending at a junction are extended to the
junction's centre so that line networks stay connected for the path planner. Thick ink (regions) is drawn as
its outline and, optionally, hatched. Pixel chains and outlines are smoothed (binomial passes, :func:`smooth_chain`:
a chain of pixel centres is a staircase that the arm would follow corner by corner), then every stroke is
simplified with Douglas-Peucker (tolerance in mm) and strokes shorter than the pen width are dropped.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
from scipy import sparse
from scipy.sparse import csgraph

from app.motion.binarize import ExtractParams, binarize, to_grey
from app.motion.model import A4_LANDSCAPE_MM, Drawing

# Neighbour order P2..P9 of Zhang & Suen (1984): N, NE, E, SE, S, SW, W, NW, as (dy, dx).
_NEIGHBOURS = ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1))


def _zhang_suen_luts() -> tuple[np.ndarray, np.ndarray]:
    codes = np.arange(256)
    bits = (codes[:, None] >> np.arange(8)[None, :]) & 1  # bits[:, k] = P(k+2)
    b = bits.sum(axis=1)
    transitions = ((bits == 0) & (np.roll(bits, -1, axis=1) == 1)).sum(axis=1)
    p2, p4, p6, p8 = bits[:, 0], bits[:, 2], bits[:, 4], bits[:, 6]
    base = (b >= 2) & (b <= 6) & (transitions == 1)
    first = base & (p2 * p4 * p6 == 0) & (p4 * p6 * p8 == 0)
    second = base & (p2 * p4 * p8 == 0) & (p2 * p6 * p8 == 0)
    return first, second


_ZS_FIRST, _ZS_SECOND = _zhang_suen_luts()


def thin(mask: np.ndarray) -> np.ndarray:
    """Zhang-Suen thinning of a boolean mask to a 1-pixel skeleton (Zhang & Suen, CACM 27(3), 1984).

    Vectorised: each sub-iteration computes the 8-neighbour code of every remaining ink pixel at once and deletes
    the pixels the sub-iteration's lookup table marks, until nothing changes. (Restricting the evaluation to
    border pixels was measured slower: the bookkeeping costs more than the gathers it saves.)
    """
    h, w = mask.shape
    pad = np.zeros((h + 2, w + 2), np.uint8)
    pad[1:-1, 1:-1] = mask
    flat = pad.ravel()
    stride = w + 2
    offsets = np.array([dy * stride + dx for dy, dx in _NEIGHBOURS])
    weights = (1 << np.arange(8)).astype(np.int32)
    active = np.flatnonzero(flat)
    while active.size:
        changed = False
        for lut in (_ZS_FIRST, _ZS_SECOND):
            codes = flat[active[:, None] + offsets[None, :]].astype(np.int32) @ weights
            delete = lut[codes]
            if delete.any():
                flat[active[delete]] = 0
                active = active[~delete]
                changed = True
        if not changed:
            break
    return pad[1:-1, 1:-1].astype(bool)


def _skeleton_chains(skel: np.ndarray) -> list[np.ndarray]:
    """Cut a 1-pixel skeleton into ordered pixel chains (arrays of (x, y) pixel coordinates, float)."""
    h, w = skel.shape
    ys, xs = np.nonzero(skel)
    n = ys.size
    if n == 0:
        return []
    node = np.full((h + 2, w + 2), -1, np.int64)
    node[ys + 1, xs + 1] = np.arange(n)
    py, px = ys + 1, xs + 1

    def at(dy: int, dx: int) -> np.ndarray:
        return node[py + dy, px + dx]

    east, south, se, sw, west = at(0, 1), at(1, 0), at(1, 1), at(1, -1), at(0, -1)
    src, dst = [], []
    for nb, ok in ((east, east >= 0), (south, south >= 0),
                   (se, (se >= 0) & (east < 0) & (south < 0)),
                   (sw, (sw >= 0) & (west < 0) & (south < 0))):
        src.append(np.flatnonzero(ok))
        dst.append(nb[ok])
    src_a = np.concatenate(src)
    dst_a = np.concatenate(dst)
    degree = np.bincount(src_a, minlength=n) + np.bincount(dst_a, minlength=n)
    junction = degree >= 3

    # junction clusters and, for every chain pixel, up to two adjacent junction clusters
    jj = junction[src_a] & junction[dst_a]
    jgraph = sparse.coo_matrix((np.ones(int(jj.sum())), (src_a[jj], dst_a[jj])), shape=(n, n))
    _, jlabel = csgraph.connected_components(jgraph, directed=False)
    jnodes = np.flatnonzero(junction)
    cx = np.bincount(jlabel[jnodes], weights=xs[jnodes], minlength=n)
    cy = np.bincount(jlabel[jnodes], weights=ys[jnodes], minlength=n)
    cnt = np.bincount(jlabel[jnodes], minlength=n)
    with np.errstate(invalid="ignore", divide="ignore"):
        centre = np.stack([cx / cnt, cy / cnt], axis=1)
    touch1 = np.full(n, -1, np.int64)
    touch2 = np.full(n, -1, np.int64)
    mixed_a = np.concatenate([src_a, dst_a])
    mixed_b = np.concatenate([dst_a, src_a])
    m = ~junction[mixed_a] & junction[mixed_b]
    ca, cb = mixed_a[m], jlabel[mixed_b[m]]
    touch1[ca] = cb  # last write wins: some cluster
    other = cb != touch1[ca]
    touch2[ca[other]] = cb[other]

    # chains: components of the graph without junction pixels, ordered by a depth-first traversal
    cc = ~junction[src_a] & ~junction[dst_a]
    s, d = src_a[cc], dst_a[cc]
    sub_degree = np.bincount(s, minlength=n) + np.bincount(d, minlength=n)
    chain_graph = sparse.coo_matrix((np.ones(s.size), (s, d)), shape=(n, n)).tocsr()
    _, label = csgraph.connected_components(chain_graph, directed=False)
    chain_nodes = np.flatnonzero(~junction)
    if chain_nodes.size == 0:
        return []
    # start of each chain: a pixel of sub-degree <= 1 if there is one (a path), else any pixel (a cycle)
    key = np.where(sub_degree[chain_nodes] <= 1, 0, 1)
    order_idx = np.lexsort((key, label[chain_nodes]))
    sorted_nodes = chain_nodes[order_idx]
    first_of_label = np.r_[True, label[sorted_nodes][1:] != label[sorted_nodes][:-1]]
    starts = sorted_nodes[first_of_label]
    root = n
    rs = np.concatenate([s, d, np.full(starts.size, root)])
    rd = np.concatenate([d, s, starts])
    full = sparse.coo_matrix((np.ones(rs.size), (rs, rd)), shape=(n + 1, n + 1)).tocsr()
    order = csgraph.depth_first_order(full, root, directed=True, return_predecessors=False)[1:]
    lab = label[order]
    cuts = np.flatnonzero(lab[1:] != lab[:-1]) + 1
    pts = np.stack([xs, ys], axis=1).astype(np.float64)
    chains: list[np.ndarray] = []
    for seg in np.split(order, cuts):
        first, last = seg[0], seg[-1]
        parts = []
        head = touch1[first]
        tail = touch1[last] if seg.size > 1 else touch2[last]
        if head >= 0:
            parts.append(centre[head][None, :])
        parts.append(pts[seg])
        if tail >= 0:
            parts.append(centre[tail][None, :])
        chain = np.concatenate(parts) if len(parts) > 1 else parts[0]
        if head < 0 and tail < 0 and seg.size > 2 and sub_degree[first] == 2:
            chain = np.concatenate([chain, chain[:1]])  # a cycle: close it
        chains.append(chain)
    return chains


def _region_outlines(region: np.ndarray) -> list[np.ndarray]:
    contours, _ = cv2.findContours(region.astype(np.uint8), cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
    out = []
    for c in contours:
        p = c[:, 0, :].astype(np.float64)
        if len(p) >= 3:
            out.append(np.concatenate([p, p[:1]]))
    return out


def hatch_region(region: np.ndarray, angle_deg: float, spacing_px: float) -> list[np.ndarray]:
    """Hatching of a boolean region: parallel lines at ``angle_deg``, ``spacing_px`` apart, clipped to the region.

    Vectorised: all hatch lines are sampled at once (half-pixel steps) and cut into runs inside the region.
    """
    ys, xs = np.nonzero(region)
    if ys.size == 0:
        return []
    t = math.radians(angle_deg)
    u = np.array([math.cos(t), math.sin(t)])  # along the hatch lines
    v = np.array([-math.sin(t), math.cos(t)])  # across
    corners = np.array([[xs.min(), ys.min()], [xs.max() + 1, ys.min()], [xs.min(), ys.max() + 1],
                        [xs.max() + 1, ys.max() + 1]], float)
    cu, cv_ = corners @ u, corners @ v
    offsets = np.arange(cv_.min() + spacing_px / 2, cv_.max(), spacing_px)
    along = np.arange(cu.min(), cu.max() + 0.5, 0.5)
    if offsets.size == 0 or along.size < 2:
        return []
    px = along[None, :] * u[0] + offsets[:, None] * v[0]
    py = along[None, :] * u[1] + offsets[:, None] * v[1]
    ix = np.clip(np.floor(px).astype(np.int64), 0, region.shape[1] - 1)
    iy = np.clip(np.floor(py).astype(np.int64), 0, region.shape[0] - 1)
    inside = region[iy, ix] & (px >= 0) & (py >= 0) & (px < region.shape[1]) & (py < region.shape[0])
    padded = np.pad(inside, ((0, 0), (1, 1)))
    d = np.diff(padded.astype(np.int8), axis=1)
    rows_s, cols_s = np.nonzero(d == 1)
    rows_e, cols_e = np.nonzero(d == -1)
    segs = []
    for r, a, b in zip(rows_s, cols_s, cols_e - 1, strict=True):
        if b > a:
            segs.append(np.array([[px[r, a], py[r, a]], [px[r, b], py[r, b]]]))
    return segs


def smooth_chain(chain: np.ndarray, passes: int) -> np.ndarray:
    """``passes`` binomial [1, 2, 1] / 4 passes over a pixel chain: it takes out the staircase of pixel centres
    (a turn of 45 or 90 degrees every pixel, which makes a robot slow down or stop at each step) and moves a
    point by at most half a pixel per pass on a straight run, less on a curve. The ends of an open chain stay
    where they are (free ends and junction centres, so line networks stay connected); a closed chain (first ==
    last) is smoothed around."""
    if passes <= 0 or len(chain) < 3:
        return chain
    q = np.array(chain, dtype=np.float64)
    if np.array_equal(q[0], q[-1]):
        v = q[:-1]
        for _ in range(passes):
            v = 0.25 * np.roll(v, 1, axis=0) + 0.5 * v + 0.25 * np.roll(v, -1, axis=0)
        return np.concatenate([v, v[:1]])
    for _ in range(passes):
        q[1:-1] = 0.25 * q[:-2] + 0.5 * q[1:-1] + 0.25 * q[2:]
    return q


def simplify(stroke: np.ndarray, tolerance: float) -> np.ndarray:
    """Douglas-Peucker simplification (Douglas & Peucker 1973) of a polyline, keeping its end points."""
    if tolerance <= 0 or len(stroke) <= 2:
        return stroke
    approx = cv2.approxPolyDP(stroke.astype(np.float32).reshape(-1, 1, 2), float(tolerance), False)
    out = approx[:, 0, :].astype(np.float64)
    out[0], out[-1] = stroke[0], stroke[-1]  # exact end points (float32 round trip)
    return out


def stroke_length(stroke: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(stroke, axis=0), axis=1).sum()) if len(stroke) > 1 else 0.0


def stroke_lengths(strokes: list[np.ndarray]) -> np.ndarray:
    """Lengths of many strokes at once (one concatenation, one reduceat)."""
    if not strokes:
        return np.zeros(0)
    sizes = np.array([len(s) for s in strokes])
    allp = np.concatenate(strokes)
    seg = np.hypot(*np.diff(allp, axis=0).T)
    seg = np.append(seg, 0.0)
    ends = np.cumsum(sizes)
    seg[ends - 1] = 0.0  # no segment from one stroke's end to the next stroke's start
    starts = ends - sizes
    return np.add.reduceat(seg, starts) * (sizes > 1)


def _drop_junction_cores(core: np.ndarray, pen_px: float) -> np.ndarray:
    """The region cores (ink farther than the region radius from the paper) without those spanning no more than
    two pen widths. Where lines meet (a T, a cross, a corner), the ink around the meeting point reaches past the
    radius over a few pixels although every line is thin: such a core became a tiny region whose outline the pen
    drew as a small circle at the junction (9 in the reference scene, each ~1.5 mm; their cores spanned 1-3 px,
    the pen 2 px). A region worth its outline is thick over more than two pen widths; a smaller blob is drawn
    along its centreline."""
    n, labels, stats, _ = cv2.connectedComponentsWithStats(core.astype(np.uint8), connectivity=8)
    if n <= 1:
        return core
    extent = np.maximum(stats[:, cv2.CC_STAT_WIDTH], stats[:, cv2.CC_STAT_HEIGHT])
    keep = extent > max(1.0, 2.0 * pen_px)
    keep[0] = False
    return keep[labels]


def extract_drawing(raster: np.ndarray, *, page_mm: tuple[float, float] = A4_LANDSCAPE_MM,
                    params: ExtractParams | None = None) -> Drawing:
    """Strokes in millimetres from a scene raster (white paper, dark ink), section 4.4.4.

    ``raster`` covers the whole page of ``page_mm`` (width, height). Pipeline: greyscale -> (resample to
    ``work_px_per_mm``) -> local OR global binarization, specks removed -> thin ink to centrelines, thick ink
    to outlines (+ hatching) -> smoothing -> Douglas-Peucker -> drop strokes shorter than the pen width.
    """
    params = params or ExtractParams()
    params.validate()
    page = Drawing(float(page_mm[0]), float(page_mm[1]))  # the page is checked before any work
    width_mm, height_mm = page.width_mm, page.height_mm
    grey = to_grey(raster)
    h, w = grey.shape
    density = w / width_mm
    if params.work_px_per_mm and density > params.work_px_per_mm * 1.05:
        scale = params.work_px_per_mm / density
        grey = cv2.resize(grey, (max(2, round(w * scale)), max(2, round(h * scale))), interpolation=cv2.INTER_AREA)
        h, w = grey.shape
    sx, sy = w / width_mm, h / height_mm
    px_per_mm = 0.5 * (sx + sy)
    ink = binarize(grey, px_per_mm, params)

    region_px = params.region_factor * params.pen_width_mm * px_per_mm
    core_radius = region_px / 2.0
    region = np.zeros_like(ink)
    if core_radius >= 1.0 and ink.any():
        dist = cv2.distanceTransform(ink.astype(np.uint8), cv2.DIST_L2, 3)
        core = _drop_junction_cores(dist > core_radius, params.pen_width_mm * px_per_mm)
        if core.any():
            k = int(math.ceil(core_radius)) * 2 + 1
            kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))
            region = cv2.dilate(core.astype(np.uint8), kernel).astype(bool) & ink
    thin_ink = ink & ~region

    pixel_strokes: list[np.ndarray] = []
    if thin_ink.any():
        chains = _skeleton_chains(thin(thin_ink))
        pixel_strokes.extend(smooth_chain(c + 0.5, params.smooth_passes) for c in chains if len(c) > 1)
    if region.any():
        if params.outline_regions:
            pixel_strokes.extend(smooth_chain(c, params.smooth_passes) for c in _region_outlines(region))
        if params.hatch:
            pixel_strokes.extend(hatch_region(region, params.hatch_angle_deg, params.hatch_spacing_mm * px_per_mm))

    scale = np.array([1.0 / sx, 1.0 / sy])
    simplified = [simplify(p * scale, params.simplify_mm) for p in pixel_strokes]
    keep = stroke_lengths(simplified) >= params.pen_width_mm
    strokes = [s for s, k in zip(simplified, keep, strict=True) if k]
    return Drawing(width_mm, height_mm, strokes)
