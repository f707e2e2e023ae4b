"""Noding: strokes without repeated points, split where they cross or touch, so crossings become shared nodes
of one line network (the pen may turn there). No ink is added or removed."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def drop_repeated_points(strokes: list[np.ndarray]) -> list[np.ndarray]:
    """The strokes (non-empty (N, 2) float arrays, as a :class:`~app.motion.model.Drawing` holds them) without
    repeated consecutive points: the planner's geometry (crossings, nodes, seams) needs segments of non-zero
    length. Strokes with nothing to drop are returned as they are."""
    if not strokes:
        return []
    allp = np.concatenate(strokes)
    sizes = np.array([len(a) for a in strokes])
    starts = np.cumsum(sizes) - sizes
    keep = np.ones(len(allp), bool)
    keep[1:] = np.any(allp[1:] != allp[:-1], axis=1)
    keep[starts] = True
    if keep.all():
        return list(strokes)
    group = np.repeat(np.arange(len(strokes)), sizes)[keep]
    kept = allp[keep]
    cuts = np.flatnonzero(np.diff(group)) + 1
    return np.split(kept, cuts)


def _segment_crossings(strokes: list[np.ndarray], piece_mm: float = 4.0, tol: float = 0.0,
                       max_pairs: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Where strokes cross or touch (an end on another's interior, or within ``tol`` of it): (segment, t, point).

    Segments are indexed over the concatenated strokes. Candidate pairs come from a kd-tree over pieces of at
    most ``piece_mm`` of every segment (two pieces can only meet if their midpoints are that close), then the
    exact test is vectorised over the pairs. Returns, for every split, the global segment index, the parameter
    0 < t < 1 along it and the point; a crossing splits both segments at the same point. ``None`` when the
    candidate pairs (counted first, cheaply) exceed ``max_pairs``.
    """
    sizes = np.array([len(st) for st in strokes])
    allp = np.concatenate(strokes)
    starts = np.cumsum(sizes) - sizes
    valid = np.ones(len(allp), bool)
    valid[np.cumsum(sizes) - 1] = False  # a stroke's last point starts no segment
    seg_start = np.flatnonzero(valid)
    if seg_start.size < 2:
        return np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 2))
    p0, p1 = allp[seg_start], allp[seg_start + 1]
    stroke_of = np.repeat(np.arange(len(strokes)), np.maximum(sizes - 1, 0))
    first_seg = np.r_[True, stroke_of[1:] != stroke_of[:-1]]
    last_seg = np.r_[stroke_of[1:] != stroke_of[:-1], True]
    closed = np.array([len(st) > 2 and st[0][0] == st[-1][0] and st[0][1] == st[-1][1] for st in strokes])
    length = np.hypot(*(p1 - p0).T)
    pieces = np.maximum(1, np.ceil(length / piece_mm).astype(np.int64))
    seg_of_piece = np.repeat(np.arange(len(p0)), pieces)
    frac = (np.arange(len(seg_of_piece)) - np.repeat(np.cumsum(pieces) - pieces, pieces) + 0.5) / pieces[seg_of_piece]
    mid = p0[seg_of_piece] + (p1 - p0)[seg_of_piece] * frac[:, None]
    tree = cKDTree(mid)
    radius = piece_mm + 2 * tol + 1e-9
    if max_pairs is not None and (int(tree.count_neighbors(tree, radius)) - len(mid)) // 2 > max_pairs:
        return None
    pairs = tree.query_pairs(radius, output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 2))
    a, b = seg_of_piece[pairs[:, 0]], seg_of_piece[pairs[:, 1]]
    keep = a != b
    a, b = np.minimum(a[keep], b[keep]), np.maximum(a[keep], b[keep])
    nseg = np.int64(len(p0))
    ab = np.unique(a.astype(np.int64) * nseg + b)
    a, b = ab // nseg, ab % nseg
    # adjacent segments of one stroke meet at their shared vertex: not a crossing
    same = stroke_of[a] == stroke_of[b]
    adjacent = same & ((b - a == 1) | (closed[stroke_of[a]] & first_seg[a] & last_seg[b]))
    a, b = a[~adjacent], b[~adjacent]
    r, q = p1[a] - p0[a], p1[b] - p0[b]
    w = p0[b] - p0[a]
    den = r[:, 0] * q[:, 1] - r[:, 1] * q[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[:, 0] * q[:, 1] - w[:, 1] * q[:, 0]) / den
        u = (w[:, 0] * r[:, 1] - w[:, 1] * r[:, 0]) / den
    eps = 1e-9
    hit = (np.abs(den) > 1e-12) & (t >= -eps) & (t <= 1 + eps) & (u >= -eps) & (u <= 1 + eps)
    t, u = np.clip(t, 0.0, 1.0), np.clip(u, 0.0, 1.0)
    end_t = (t <= eps) | (t >= 1 - eps)
    end_u = (u <= eps) | (u >= 1 - eps)
    hit &= ~(end_t & end_u)  # vertex meets vertex: ordinary end joins handle that
    a, b, t, u = a[hit], b[hit], t[hit], u[hit]
    end_t, end_u = end_t[hit], end_u[hit]
    point = p0[a] + r[hit] * t[:, None]
    # a vertex of one segment on the other's interior: split only the other one
    seg = np.concatenate([a[~end_t], b[~end_u]])
    par = np.concatenate([t[~end_t], u[~end_u]])
    pts = np.concatenate([point[~end_t], point[~end_u]])
    if tol > 0:  # stroke ends within tol of another stroke's interior: split there (the gap is drawn through)
        ends_idx = np.concatenate([starts, starts + sizes - 1])
        e_pts = allp[ends_idx]
        near = tree.query_ball_point(e_pts, piece_mm / 2 + tol)
        ei = np.repeat(np.arange(len(e_pts)), [len(x) for x in near])
        si = seg_of_piece[np.concatenate([np.asarray(x, np.int64) for x in near])] if len(ei) else np.zeros(0, int)
        if len(ei):
            e_stroke = np.concatenate([np.arange(len(strokes)), np.arange(len(strokes))])[ei]
            d0, dd = p0[si], (p1 - p0)[si]
            tt = np.clip(((e_pts[ei] - d0) * dd).sum(axis=1) / np.maximum((dd**2).sum(axis=1), 1e-18), 0, 1)
            foot = d0 + dd * tt[:, None]
            dist = np.hypot(*(foot - e_pts[ei]).T)
            ok = (dist <= tol) & (tt > 1e-6) & (tt < 1 - 1e-6) & (stroke_of[si] != e_stroke)
            seg = np.concatenate([seg, si[ok]])
            par = np.concatenate([par, tt[ok]])
            pts = np.concatenate([pts, foot[ok]])
    return seg, par, pts


def node_crossings(strokes: list[np.ndarray], tol: float = 0.0, max_crossings: int = 50_000) -> list[np.ndarray]:
    """Split strokes where they cross or touch, so the crossings become shared nodes of one line network.

    No ink is added or removed: each split point lies on the segment it splits (pen-down length unchanged).
    Above ``max_crossings`` split points the strokes are returned unsplit.
    """
    dots = [st for st in strokes if len(st) < 2]
    if dots:  # single points have no segments: they pass through unchanged
        lines = [st for st in strokes if len(st) >= 2]
        return (node_crossings(lines, tol, max_crossings) if lines else []) + dots
    if len(strokes) < 2 and not any(len(st) > 3 for st in strokes):
        return list(strokes)
    found = _segment_crossings(strokes, tol=tol, max_pairs=20 * max_crossings)
    if found is None or found[0].size == 0 or found[0].size > max_crossings:
        return list(strokes)
    seg, par, pts = found
    sizes = np.array([len(st) for st in strokes])
    allp = np.concatenate(strokes)
    seg_start = np.flatnonzero(np.isin(np.arange(len(allp)), np.cumsum(sizes) - 1, invert=True))
    # position of every original point and every split point along the concatenation, then cut at splits
    key_orig = np.arange(len(allp), dtype=np.float64)
    key_new = seg_start[seg] + par
    keys = np.concatenate([key_orig, key_new])
    coords = np.concatenate([allp, pts])
    is_split = np.r_[np.zeros(len(allp), bool), np.ones(len(pts), bool)]
    order = np.lexsort((~is_split, keys))  # on equal keys the split point after the original vertex
    keys, coords, is_split = keys[order], coords[order], is_split[order]
    stroke_id = np.searchsorted(np.cumsum(sizes), np.floor(keys + 1e-12), side="right")
    out: list[np.ndarray] = []
    bounds = np.flatnonzero(np.r_[True, stroke_id[1:] != stroke_id[:-1], True])
    for lo, hi in zip(bounds[:-1], bounds[1:], strict=True):
        c, sp = coords[lo:hi], np.flatnonzero(is_split[lo:hi])
        prev = 0
        for k in sp:
            piece = c[prev:k + 1]
            if len(piece) > 1:
                out.append(piece)
            prev = k
        piece = c[prev:]
        if len(piece) > 1:
            out.append(piece)
    return drop_repeated_points(out)
