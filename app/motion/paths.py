"""Pen-path planning: as few pen lifts and as little pen-up travel as possible, every stroke kept.

The objective is drawing time (:class:`TimeModel`): pen-down length / drawing speed + pen-up length / travel
speed + pen lifts x lift time. Stages of :func:`plan_paths`:

1. **Node, join and merge networks.** Strokes are split where they cross or where an end touches another
   stroke's interior (within the tolerance), so crossing strokes form one network. Stroke ends closer than
   ``join_tolerance_mm`` (gaps narrower than the pen) are one node; strokes are the edges of a multigraph. Each
   connected network is drawn with the fewest strokes an Euler decomposition allows: its odd-degree nodes are
   paired by virtual pen-up edges, an Euler circuit (Hierholzer) is cut at those edges. A network with no odd
   node becomes one closed loop. Two pairings are tried, each with half the budget, and the faster drawing
   wins:
   - **planned pen-up moves** (:func:`_pen_up_pairs`): the moves of the whole drawing at once. Any moves that
     pair up the odd nodes and leave networks + moves connected make one circuit, alternately pen-down trail
     and pen-up move, so their length is all the pen-up travel there is: a minimum-weight perfect matching of
     the odd nodes (sparse blossom, ``pymatching``), patched into one path (Karp) and improved by
     connectivity-keeping 2-exchanges. It decides where the pen turns at a crossing, which no fixed set of
     strokes can; the circuit is also the search's start;
   - **per-network greedy pairs** of nearby odd nodes, the order left to the search.
2. **Order, directions and seams together.** Greedy nearest neighbour over a kd-tree of every candidate entry
   point: both ends of an open stroke (its direction), every vertex of a closed loop (its seam).
3. **TSP solver** (optional, ``fast_tsp``, Lin-Kernighan style) on the equivalent symmetric TSP (two nodes per
   stroke joined by a free edge: the order and every direction at once): the whole tour when it has at most
   ``tsp_max_nodes`` nodes, else patch by patch (LKH-style sub-problems on a grid of the page, the rest of the
   tour kept as fixed stretches that the patch may re-connect; see :func:`_tsp_order`, :func:`_tsp_patch`).
4. **Local search** within a time budget that scales with the input: 2-opt moves (segment reversals, which also
   flip stroke directions) and Or-opt moves (a chain of 1-3 strokes moved elsewhere, optionally reversed), both
   on kd-tree neighbour lists with a work queue (don't-look bits); then the **seam** of each closed loop moves
   to the point of the loop (vertex or foot of a perpendicular) nearest to its neighbours in the order, and the
   search repeats; the rest of the budget goes to iterated local search (local double-bridge kicks).

Pen-up length is that of an open path, counted as vpype's ``pen_up_length`` and :meth:`Drawing.pen_up_length`
count it: from each stroke's end to the next stroke's start; the first stroke may start anywhere (the move from
the pen's home to it, and back, is not counted; the robot stage adds it).

Greedy NN + 2-opt is where vpype's ``linesort --two-opt`` stops; it chooses no seams, merges only end-to-end and
never turns at a crossing.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections import deque
from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.sparse import csgraph
from scipy.spatial import cKDTree

from app.errors import SketchbotInputError
from app.motion.model import Drawing


@dataclass(frozen=True)
class TimeModel:
    """Pen kinematics for the time estimate: speeds in mm/s, ``lift_s`` = one pen up + down."""

    draw_speed_mm_s: float = 100.0
    travel_speed_mm_s: float = 250.0
    lift_s: float = 0.3


@dataclass(frozen=True)
class PathParams:
    """Parameters of :func:`plan_paths`.

    - ``join_tolerance_mm``: stroke ends this close meet (the gap is drawn through); 0 disables joining.
    - ``merge_networks``: Euler-merge connected line networks (else only end-to-end chaining at degree-2 nodes).
    - ``plan_pen_up``: choose the pen-up moves of the whole drawing before ordering (a minimum perfect matching
      of the networks' odd nodes, patched into one pen path: :func:`_pen_up_pairs`, with at most
      ``pen_up_share`` of the budget), so networks pair their odd nodes the way the path needs; the order
      search then starts from that circuit or from greedy nearest neighbour, whichever is shorter. The
      per-network greedy pairing runs too, each with half the budget (or half the kicks), and the faster
      drawing wins.
    - ``split_crossings``: strokes that cross (or whose end touches another within the tolerance) are split
      there first, so crossings are nodes of the network and the pen can turn at them (skipped above
      ``max_crossings``: a dense hatch of long lines would become a huge graph).
    - ``reverse``: strokes may be drawn backwards; ``seams``: closed loops may start anywhere.
    - ``time_budget_s``: the search's budget; ``None`` scales with the input: ``budget_base_s`` +
      ``budget_per_stroke_s`` x strokes x (1 + strokes / ``budget_growth_strokes``), at most ``budget_max_s``
      (1.2 ms a stroke for small drawings, 2.4 ms at 20,000 strokes: vpype's 2-opt grows quadratically).
    - ``neighbours``: kd-tree neighbour list length of the local search.
    - ``deterministic``: the same output for the same input and ``seed`` on any machine: no clock-bound TSP
      solver, no deadline, ``kicks_per_stroke`` x strokes (at most ``max_kicks``) kicks of iterated local search.
    - ``tsp_solver``: start the local search from a ``fast_tsp`` tour (if installed), with ``tsp_share`` of the
      budget: the whole tour up to ``tsp_max_nodes`` nodes, else ``tsp_passes`` passes over patches of about
      ``tsp_patch_items`` strokes.
    - ``seed``: the iterated local search's random kicks (deterministic for a given seed and budget... up to the
      wall clock: a slower machine makes fewer kicks).
    """

    join_tolerance_mm: float = 0.1
    merge_networks: bool = True
    plan_pen_up: bool = True
    pen_up_share: float = 0.15
    split_crossings: bool = True
    max_crossings: int = 50_000
    reverse: bool = True
    seams: bool = True
    time_budget_s: float | None = None
    budget_base_s: float = 0.05
    budget_per_stroke_s: float = 1.2e-3
    budget_max_s: float = 60.0
    budget_growth_strokes: float = 20_000.0
    neighbours: int = 8
    seed: int = 0
    deterministic: bool = False
    kicks_per_stroke: int = 5
    max_kicks: int = 5000
    tsp_solver: bool = True
    tsp_share: float = 0.8
    tsp_max_nodes: int = 4000
    tsp_patch_items: int = 600
    tsp_passes: int = 2
    time_model: TimeModel = TimeModel()


# --------------------------------------------------------------------------------------------- statistics


def drawing_stats(drawing: Drawing, time_model: TimeModel | None = None) -> dict:
    """Strokes, pen-down / pen-up length (mm), pen lifts (pen-up moves between strokes) and estimated time (s)."""
    tm = time_model or TimeModel()
    down = drawing.pen_down_length()
    up = drawing.pen_up_length()
    n = len(drawing.strokes)
    lifts = max(0, n - 1)
    t_down = down / tm.draw_speed_mm_s
    t_up = up / tm.travel_speed_mm_s
    t_lift = lifts * tm.lift_s
    return {
        "strokes": n,
        "pen_down_mm": round(down, 3),
        "pen_up_mm": round(up, 3),
        "pen_lifts": lifts,
        "time_s": round(t_down + t_up + t_lift, 3),
        "time_parts_s": {"pen_down": round(t_down, 3), "pen_up": round(t_up, 3), "lifts": round(t_lift, 3)},
    }


# --------------------------------------------------------------------------------------------- merging


def _clean(strokes: list[np.ndarray]) -> list[np.ndarray]:
    """Validate strokes as (N, 2) finite arrays; drop empty strokes and repeated consecutive points."""
    arrays = []
    for i, st in enumerate(strokes):
        a = np.asarray(st, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] != 2:
            raise SketchbotInputError(f"stroke {i} must be an (N, 2) array of points, got shape {a.shape}")
        if len(a):
            arrays.append(a)
    if not arrays:
        return []
    allp = np.concatenate(arrays)
    if not np.isfinite(allp).all():
        bad = int(np.flatnonzero(~np.isfinite(allp).all(axis=1))[0])
        raise SketchbotInputError(f"a stroke has a non-finite coordinate (point {bad} of the drawing)")
    sizes = np.array([len(a) for a in arrays])
    starts = np.cumsum(sizes) - sizes
    keep = np.ones(len(allp), bool)
    keep[1:] = np.any(allp[1:] != allp[:-1], axis=1)
    keep[starts] = True
    if keep.all():
        return arrays
    group = np.repeat(np.arange(len(arrays)), sizes)[keep]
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
    return _clean(out)


def _stroke_ends(strokes: list[np.ndarray]) -> np.ndarray:
    """(2n, 2) array: start and end of every stroke, interleaved."""
    sizes = np.array([len(s) for s in strokes])
    allp = np.concatenate(strokes)
    last = np.cumsum(sizes) - 1
    out = np.empty((2 * len(strokes), 2))
    out[0::2] = allp[last - sizes + 1]
    out[1::2] = allp[last]
    return out


def _endpoint_nodes(strokes: list[np.ndarray], tol: float) -> np.ndarray:
    """Node id of each stroke end (2 per stroke): identical ends are one node, and ends within ``tol`` join,
    nearest pairs first, as long as the node's bounding box stays within ``tol`` (single linkage alone could
    chain many near ends into one node of any size, and a join draws the gap)."""
    ends = _stroke_ends(strokes)
    uniq, inv = np.unique(ends, axis=0, return_inverse=True)
    inv = inv.ravel()
    if tol <= 0 or len(uniq) < 2:
        return inv
    pairs = cKDTree(uniq).query_pairs(tol, output_type="ndarray")
    if len(pairs) == 0:
        return inv
    dist = np.hypot(*(uniq[pairs[:, 0]] - uniq[pairs[:, 1]]).T)
    parent = list(range(len(uniq)))
    box = {i: [float(uniq[i, 0]), float(uniq[i, 1]), float(uniq[i, 0]), float(uniq[i, 1])]
           for i in np.unique(pairs).tolist()}

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b in pairs[np.argsort(dist, kind="stable")].tolist():
        ra, rb = find(a), find(b)
        if ra == rb:
            continue
        ba, bb = box[ra], box[rb]
        merged = [min(ba[0], bb[0]), min(ba[1], bb[1]), max(ba[2], bb[2]), max(ba[3], bb[3])]
        if merged[2] - merged[0] > tol or merged[3] - merged[1] > tol:
            continue
        parent[rb] = ra
        box[ra] = merged
    roots = np.array([find(i) for i in range(len(uniq))])
    return roots[inv]


def _pair_odd_nodes(odd: np.ndarray, comp: np.ndarray, pos: np.ndarray) -> list[tuple[int, int]]:
    """Greedy nearest pairing of the odd nodes inside each network (virtual pen-up edges)."""
    pairs: list[tuple[int, int]] = []
    if odd.size == 0:
        return pairs
    k = min(8, odd.size)
    tree = cKDTree(pos[odd])
    dist, idx = tree.query(pos[odd], k=k)
    dist = np.atleast_2d(dist)
    idx = np.atleast_2d(idx)
    a = np.repeat(np.arange(odd.size), k)
    b = idx.ravel()
    d = dist.ravel()
    ok = (a < b) & (b < odd.size) & (comp[odd[a]] == comp[odd[np.minimum(b, odd.size - 1)]])
    a, b, d = a[ok], b[ok], d[ok]
    used = np.zeros(odd.size, bool)
    for i in np.argsort(d, kind="stable"):
        x, y = a[i], b[i]
        if not used[x] and not used[y]:
            used[x] = used[y] = True
            pairs.append((int(odd[x]), int(odd[y])))
    # leftovers (no close partner in the same network): pair in order within each network
    rest = np.flatnonzero(~used)
    if rest.size:
        rest = rest[np.argsort(comp[odd[rest]], kind="stable")]
        for x, y in zip(rest[0::2], rest[1::2], strict=False):
            pairs.append((int(odd[x]), int(odd[y])))
    return pairs


# --------------------------------------------------------------------------------------------- pen-up matching


def _nearest(pos: np.ndarray, k: int) -> np.ndarray:
    """(m, min(k, m - 1)) indices of every point's k nearest others (kd-tree; the point itself dropped)."""
    _, idx = cKDTree(pos).query(pos, k=min(k + 1, len(pos)))
    return np.atleast_2d(idx)[:, 1:]


def _knn_edges(pos: np.ndarray, k: int) -> np.ndarray:
    """Undirected edges (i < j) from every point to its ``k`` nearest, plus a chain through the points in x
    order, so the graph is connected whatever the clusters (a perfect matching then exists on it)."""
    m = len(pos)
    nb = _nearest(pos, k)
    a = np.repeat(np.arange(m), nb.shape[1])
    b = nb.ravel()
    chain = np.argsort(pos[:, 0], kind="stable")
    a = np.concatenate([a, chain[:-1]])
    b = np.concatenate([b, chain[1:]])
    e = np.stack([np.minimum(a, b), np.maximum(a, b)], axis=1)
    e = e[e[:, 0] != e[:, 1]]
    return np.unique(e, axis=0)


def _tiles(pos: np.ndarray, ids: np.ndarray, tile: int, longer_first: bool) -> list[np.ndarray]:
    """Recursive halving of ``ids`` at even counts until at most ``tile`` points each; the first cut along the
    longer side of the points' box (or the shorter one), then alternating."""
    out: list[np.ndarray] = []
    stack = [(ids, longer_first)]
    while stack:
        part, longer = stack.pop()
        if len(part) <= tile:
            out.append(part)
            continue
        p = pos[part]
        axis = int((np.ptp(p[:, 1]) > np.ptp(p[:, 0])) == longer)
        order = part[np.argsort(p[:, axis], kind="stable")]
        half = (len(part) // 4) * 2  # even, so both halves can be matched within
        stack += [(order[:half], not longer), (order[half:], not longer)]
    return out


def load_solvers() -> None:
    """Import the compiled matching solver now (its import pulls in matplotlib: ~0.5 s) rather than on the
    first drawing."""
    import pymatching  # noqa: F401


def _min_matching(pos: np.ndarray, comp: np.ndarray, same_comp_penalty: float, k: int = 10,
                  tile: int = 4000) -> np.ndarray:
    """A near-minimum-weight perfect matching of the points (an even number of them); returns every point's
    partner. Pairs inside one network count ``same_comp_penalty`` longer (pen-up moves between networks are
    what joins the drawing into one pen path).

    Exact (sparse blossom, ``pymatching``) on the k-nearest-neighbour graph of each tile of at most ``tile``
    points: the solver's time grows faster than linearly when every point is a defect. A second pass re-solves
    the points of other tiles (cut along the other side first) whose partners lie in the same tile, which
    mends the first pass's borders; then 2-exchanges.
    """
    import pymatching  # a compiled dependency used only here

    def solve(ids: np.ndarray) -> np.ndarray:
        sub = pos[ids]
        edges = _knn_edges(sub, k)
        length = np.hypot(*(sub[edges[:, 0]] - sub[edges[:, 1]]).T)
        weight = length + same_comp_penalty * (comp[ids][edges[:, 0]] == comp[ids][edges[:, 1]])
        graph = pymatching.Matching()
        for (u, v), w in zip(edges.tolist(), weight.tolist(), strict=True):
            graph.add_edge(u, v, weight=max(w, 1e-9))
        return ids[graph.decode_to_matched_dets_array(np.ones(len(ids), np.uint8))]

    mate = np.full(len(pos), -1, np.int64)
    everything = np.arange(len(pos))
    for longer_first in (True, False):
        for ids in _tiles(pos, everything, tile, longer_first):
            if longer_first:
                free = ids
            else:  # only pairs that lie wholly inside this tile can be re-chosen here
                inside = np.zeros(len(pos), bool)
                inside[ids] = True
                free = ids[inside[mate[ids]]]
            if len(free) < 2:
                continue
            pairs = solve(free)
            mate[pairs[:, 0]] = pairs[:, 1]
            mate[pairs[:, 1]] = pairs[:, 0]
        if len(pos) <= tile:
            break
    if len(pos) > tile:
        mate = _two_exchange(pos, mate, comp, same_comp_penalty, k)
    return mate


def _two_exchange(pos: np.ndarray, mate: np.ndarray, comp: np.ndarray, same_comp_penalty: float, k: int,
                  max_rounds: int = 20) -> np.ndarray:
    """Plain 2-exchange local search on a perfect matching (no connectivity kept), best gains first."""
    nb = _nearest(pos, k)
    for _ in range(max_rounds):
        mate_l = mate.tolist()
        moved = 0
        for x, y, u, v, cross in _ranked_exchanges(pos, mate, nb, comp, same_comp_penalty):
            if mate_l[x] == y and mate_l[u] == v and len({x, y, u, v}) == 4:
                _apply_exchange(mate_l, x, y, u, v, cross)
                moved += 1
        mate = np.asarray(mate_l)
        if moved == 0:
            break
    return mate


def _super_components(mate: np.ndarray, comp: np.ndarray, n_comp: int) -> np.ndarray:
    """The networks joined by the pen-up moves: component label per network."""
    g = sparse.coo_matrix((np.ones(len(mate)), (comp, comp[mate])), shape=(n_comp, n_comp))
    return csgraph.connected_components(g, directed=False)[1]


def _exchange_candidates(pos: np.ndarray, mate: np.ndarray, nb: np.ndarray, comp: np.ndarray | None = None,
                         same_comp_penalty: float = 0.0) -> tuple[np.ndarray, ...]:
    """Every 2-exchange of pen-up moves (a, b), (c, d) with c among a's nearest (``nb``, :func:`_nearest`:
    the points never move, so callers find them once): the gains of the two reconnections (a, c) + (b, d) and
    (a, d) + (b, c), and the four points (lengths with the penalty of :func:`_min_matching` when ``comp`` is
    given)."""
    a = np.repeat(np.arange(len(pos)), nb.shape[1])
    c = nb.ravel()
    b, d = mate[a], mate[c]
    keep = (c != b) & (a != c)
    a, b, c, d = a[keep], b[keep], c[keep], d[keep]

    def dist(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        length = np.hypot(*(pos[x] - pos[y]).T)
        return length if comp is None else length + same_comp_penalty * (comp[x] == comp[y])

    base = dist(a, b) + dist(c, d)
    return base - dist(a, c) - dist(b, d), base - dist(a, d) - dist(b, c), a, b, c, d


def _ranked_exchanges(pos: np.ndarray, mate: np.ndarray, nb: np.ndarray, comp: np.ndarray | None = None,
                      same_comp_penalty: float = 0.0, between: np.ndarray | None = None,
                      improving: bool = True) -> list[tuple[int, int, int, int, bool]]:
    """The 2-exchanges of :func:`_exchange_candidates` as (a, b, c, d, cross), best gain first: only those that
    shorten the moves (``improving``), or only those between different ``between`` groups of points."""
    g_par, g_cross, a, b, c, d = _exchange_candidates(pos, mate, nb, comp, same_comp_penalty)
    if between is not None:
        other = between[a] != between[c]
        g_par, g_cross, a, b, c, d = g_par[other], g_cross[other], a[other], b[other], c[other], d[other]
    gain = np.concatenate([g_par, g_cross])
    quad = np.tile(np.stack([a, b, c, d], axis=1), (2, 1))
    cross = np.r_[np.zeros(len(a), bool), np.ones(len(a), bool)]
    pick = np.flatnonzero(gain > 1e-9) if improving else np.arange(len(gain))
    pick = pick[np.argsort(-gain[pick], kind="stable")]
    return [(x, y, u, v, f) for (x, y, u, v), f in zip(quad[pick].tolist(), cross[pick].tolist(), strict=True)]


def _apply_exchange(mate: list[int], a: int, b: int, c: int, d: int, cross: bool) -> None:
    if cross:  # (a, d) + (b, c)
        mate[a], mate[d], mate[b], mate[c] = d, a, c, b
    else:  # (a, c) + (b, d)
        mate[a], mate[c], mate[b], mate[d] = c, a, d, b


def _patch(pos: np.ndarray, mate: np.ndarray, comp: np.ndarray, n_comp: int) -> np.ndarray:
    """Join the networks into one pen path: cheapest 2-exchanges between moves of different groups first (a
    2-exchange between two groups always merges them: Karp's patching)."""
    parent = list(range(n_comp))

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    mate_l = mate.tolist()
    comp_l = comp.tolist()
    for i, j in enumerate(mate_l):
        ri, rj = find(comp_l[i]), find(comp_l[j])
        if ri != rj:
            parent[rj] = ri
    k = 8
    nb = _nearest(pos, k)
    while len({find(c) for c in set(comp_l)}) > 1:
        group = np.array([find(c) for c in comp_l])
        merged = 0
        for x, y, u, v, cross in _ranked_exchanges(pos, np.asarray(mate_l), nb, between=group, improving=False):
            if mate_l[x] != y or mate_l[u] != v:
                continue
            rx, ru = find(comp_l[x]), find(comp_l[u])
            if rx == ru:
                continue
            _apply_exchange(mate_l, x, y, u, v, cross)
            parent[ru] = rx
            merged += 1
        if merged == 0:
            if k >= len(pos) - 1:
                break
            k = min(4 * k, len(pos) - 1)
            nb = _nearest(pos, k)
    return np.asarray(mate_l)


def _exchange_search(pos: np.ndarray, mate: np.ndarray, comp: np.ndarray, n_comp: int, deadline: float,
                     k: int = 10, max_rounds: int = 20, max_checks: int = 2000) -> np.ndarray:
    """2-exchange local search on the pen-up moves that keeps the drawing one pen path. Unlike 2-opt on a
    fixed set of strokes, a move may change how a network's odd nodes pair up, i.e. where the pen turns.

    A move that removes only moves inside one network, or between two networks still joined by another move,
    keeps the path connected; any other move is checked (at most ``max_checks`` checks: a count, not the
    clock, bounds the deterministic mode).
    """
    def key_of(x: int, y: int) -> tuple[int, int]:
        cx, cy = int(comp[x]), int(comp[y])
        return (cx, cy) if cx <= cy else (cy, cx)

    mate = mate.copy()
    joins: dict[tuple[int, int], int] = {}
    for i, j in enumerate(mate.tolist()):
        if i < j:
            joins[key_of(i, j)] = joins.get(key_of(i, j), 0) + 1
    checks = 0
    nb = _nearest(pos, k)
    for _ in range(max_rounds):
        mate_l = mate.tolist()
        moved = 0
        for x, y, u, v, cross in _ranked_exchanges(pos, mate, nb):
            if time.perf_counter() >= deadline:
                break
            if mate_l[x] != y or mate_l[u] != v or len({x, y, u, v}) < 4:
                continue
            removed = [key_of(x, y), key_of(u, v)]
            added = [key_of(x, v), key_of(y, u)] if cross else [key_of(x, u), key_of(y, v)]
            for key in removed:
                joins[key] -= 1
            for key in added:
                joins[key] = joins.get(key, 0) + 1
            _apply_exchange(mate_l, x, y, u, v, cross)
            safe = all(key[0] == key[1] or joins[key] > 0 for key in removed)
            if not safe and checks < max_checks:
                checks += 1
                safe = _super_components(np.asarray(mate_l), comp, n_comp).max() == 0
            if safe:
                moved += 1
                continue
            mate_l[x], mate_l[y], mate_l[u], mate_l[v] = y, x, v, u  # undo
            for key in added:
                joins[key] -= 1
            for key in removed:
                joins[key] += 1
        mate = np.asarray(mate_l)
        if moved == 0 or time.perf_counter() >= deadline:
            break
    return mate


def _pen_up_pairs(odd: np.ndarray, comp: np.ndarray, pos: np.ndarray, loop_nodes: np.ndarray,
                  deadline: float) -> list[tuple[int, int]]:
    """The pen-up moves as node pairs, chosen for the whole drawing at once.

    Any set of pen-up moves that pairs up the odd nodes and leaves networks + moves connected is drawable:
    Hierholzer's circuit through networks and moves alternates pen-down trails and pen-up moves, and cost is
    the moves' length only. So: a minimum-weight perfect matching of the odd nodes (inside-network pairs made
    slightly dearer), Karp patching until it is connected, then a connectivity-keeping 2-exchange search. A
    closed network (no odd node) takes part through a pair of points at one of its nodes, matched to each
    other at no cost until patching opens it. The circuit is closed: the path leaves out its longest move.
    """
    port_node = np.concatenate([odd, np.repeat(loop_nodes, 2)]).astype(np.int64)
    if port_node.size < 2:
        return []
    _, port_comp = np.unique(comp[port_node], return_inverse=True)
    port_comp = port_comp.ravel()
    n_comp = int(port_comp.max()) + 1
    port_pos = pos[port_node]
    n_odd = len(odd)
    mate = np.empty(len(port_node), np.int64)
    if n_odd:
        # pairs inside one network cost a quarter of a typical neighbour distance more (see _min_matching)
        nn = cKDTree(port_pos[:n_odd]).query(port_pos[:n_odd], k=2)[0][:, 1] if n_odd > 2 else np.ones(1)
        mate[:n_odd] = _min_matching(port_pos[:n_odd], port_comp[:n_odd], 0.25 * float(np.median(nn)))
    loops = n_odd + np.arange(2 * len(loop_nodes))
    mate[loops] = loops ^ 1  # n_odd is even (handshake): pairs (n, n+1), (n+2, n+3), ...
    mate = _patch(port_pos, mate, port_comp, n_comp)
    mate = _exchange_search(port_pos, mate, port_comp, n_comp, deadline)
    return [(int(port_node[i]), int(port_node[mate[i]])) for i in range(len(mate)) if i < mate[i]]


def merge_strokes(strokes: list[np.ndarray], tol: float, networks: bool = True, plan_pen_up: bool = False,
                  deadline: float = math.inf) -> list[np.ndarray]:
    """Join strokes whose ends meet into as few strokes as the networks allow (Euler decomposition).

    Every input point is kept; a join adds only the gap (< ``tol``) between the two ends it connects.
    ``strokes`` must be clean (see :func:`_clean`). With ``plan_pen_up`` the pen-up moves are chosen for the
    whole drawing (:func:`_pen_up_pairs`, its search stopping at ``deadline``) and the strokes come back in
    drawing order: one Euler circuit, pen-up moves between consecutive strokes; else each network's odd nodes
    pair up greedily and the order is arbitrary.
    """
    if len(strokes) < 2:
        return list(strokes)
    n = len(strokes)
    node = _endpoint_nodes(strokes, tol)
    a_node, b_node = node[0::2], node[1::2]
    n_nodes = int(node.max()) + 1
    ends = _stroke_ends(strokes)
    node_pos = np.zeros((n_nodes, 2))
    node_pos[node] = ends
    degree = np.bincount(a_node, minlength=n_nodes) + np.bincount(b_node, minlength=n_nodes)
    g = sparse.coo_matrix((np.ones(n), (a_node, b_node)), shape=(n_nodes, n_nodes))
    _, comp = csgraph.connected_components(g, directed=False)

    if not networks:  # chain only through nodes of degree 2: every other node is split per stroke end
        split = degree[node] != 2
        node = node.copy()
        node[split] = n_nodes + np.arange(int(split.sum()))
        n_nodes += int(split.sum())
        a_node, b_node = node[0::2], node[1::2]
        node_pos = np.zeros((n_nodes, 2))
        node_pos[node] = ends
        degree = np.bincount(a_node, minlength=n_nodes) + np.bincount(b_node, minlength=n_nodes)
        g = sparse.coo_matrix((np.ones(n), (a_node, b_node)), shape=(n_nodes, n_nodes))
        _, comp = csgraph.connected_components(g, directed=False)
    edge_a = list(a_node.tolist())
    edge_b = list(b_node.tolist())
    n_real = n
    odd = np.flatnonzero(degree % 2 == 1)
    if networks and plan_pen_up:
        used = np.unique(comp[a_node])
        has_odd = np.zeros(int(comp.max()) + 1, bool)
        has_odd[comp[odd]] = True
        loop_comps = used[~has_odd[used]] if len(used) > 1 else np.zeros(0, np.int64)
        first_edge = np.full(int(comp.max()) + 1, -1)
        first_edge[comp[a_node][::-1]] = np.arange(n)[::-1]
        pairs = _pen_up_pairs(odd, comp, node_pos, a_node[first_edge[loop_comps]], deadline)
    else:
        pairs = _pair_odd_nodes(odd, comp, node_pos)
    for u, v in pairs:
        edge_a.append(u)
        edge_b.append(v)
    m = len(edge_a)
    adj: list[list[int]] = [[] for _ in range(n_nodes)]
    for e in range(m):
        adj[edge_a[e]].append(e)
        adj[edge_b[e]].append(e)
    used = bytearray(m)
    ptr = [0] * n_nodes
    trails: list[list[tuple[int, bool]]] = []

    def circuit(start: int) -> list[tuple[int, bool]]:
        # iterative Hierholzer; returns the circuit as (edge, traversed a->b?) in order
        stack: list[tuple[int, int, bool]] = [(start, -1, True)]
        out: list[tuple[int, bool]] = []
        while stack:
            v, e_in, fwd = stack[-1]
            lst = adj[v]
            p = ptr[v]
            while p < len(lst) and used[lst[p]]:
                p += 1
            ptr[v] = p
            if p == len(lst):
                stack.pop()
                if e_in >= 0:
                    out.append((e_in, fwd))
            else:
                e = lst[p]
                used[e] = 1
                w = edge_b[e] if edge_a[e] == v else edge_a[e]
                stack.append((w, e, edge_a[e] == v))
        out.reverse()
        return out

    # start circuits at nodes with a virtual edge first, so cutting yields clean trails
    starts = [edge_a[e] for e in range(n_real, m)] + list(range(n_nodes))
    for s in starts:
        if ptr[s] < len(adj[s]) and any(not used[e] for e in adj[s][ptr[s]:]):
            c = circuit(s)
            # rotate so that the circuit begins right after a virtual edge, then cut at virtual edges
            virt = [i for i, (e, _) in enumerate(c) if e >= n_real]
            if virt:
                c = c[virt[0] + 1:] + c[:virt[0] + 1]
            cur: list[tuple[int, bool]] = []
            for e, fwd in c:
                if e >= n_real:
                    if cur:
                        trails.append(cur)
                    cur = []
                else:
                    cur.append((e, fwd))
            if cur:
                trails.append(cur)
    merged = []
    for t in trails:
        parts = []
        last = None
        for e, fwd in t:
            s = strokes[e] if fwd else strokes[e][::-1]
            if last is not None and s[0][0] == last[0] and s[0][1] == last[1]:
                s = s[1:]
            if len(s):
                parts.append(s)
                last = s[-1]
        if not parts:
            parts = [strokes[t[0][0]]]
        merged.append(np.concatenate(parts) if len(parts) > 1 else np.array(parts[0]))
    return merged


# --------------------------------------------------------------------------------------------- ordering


class _Tour:
    """An open tour over items; item ``k`` at position ``i`` is entered at E[i] and left at X[i]."""

    def __init__(self, strokes: list[np.ndarray], closed: np.ndarray, reverse: bool):
        self.strokes = strokes
        self.closed = closed
        self.reverse = reverse
        self.n = len(strokes)
        self.order: list[int] = []
        self.flip: list[bool] = []  # per item
        self.seam: list[np.ndarray | None] = [None] * self.n  # closed loops: the seam point

    # ---------------------------------------------------------------- greedy nearest neighbour
    def greedy(self, start_point: np.ndarray) -> None:
        """Greedy nearest neighbour over every candidate entry point (stroke ends, loop vertices).

        One batch k-NN query gives each candidate point its neighbour list; the walk takes the nearest live
        candidate from it and falls back to a query on a kd-tree of the live points (rebuilt when half dead).
        """
        pts, owner, other = [], [], []
        base = 0
        for k, st in enumerate(self.strokes):
            if self.closed[k]:
                v = st[:-1] if len(st) > 1 else st
                m = len(v)
                pts.append(v)
                owner.append(np.full(m, k))
                other.append(base + np.arange(m))  # a loop is left where it was entered
            elif self.reverse and len(st) > 1:
                pts.append(st[[0, -1]])
                owner.append(np.full(2, k))
                other.append(base + np.array([1, 0]))
                m = 2
            else:
                pts.append(st[[0]])
                owner.append(np.full(1, k))
                other.append(np.array([-1]))  # exit is the stroke's last point, not a candidate
                m = 1
            base += m
        pts_a = np.concatenate(pts)
        owner_a = np.concatenate(owner)
        other_a = np.concatenate(other)
        first_of = np.zeros(self.n, np.int64)
        first_of[owner_a[::-1]] = np.arange(len(owner_a))[::-1]
        kq = min(12, len(pts_a))
        tree = cKDTree(pts_a)
        _, nb = tree.query(pts_a, k=kq)
        nb_l = np.atleast_2d(nb).tolist()
        owner_l = owner_a.tolist()
        other_l = other_a.tolist()
        first_l = first_of.tolist()
        alive = bytearray([1]) * self.n
        live = np.ones(len(pts_a), bool)
        live_tree, live_idx, stale = tree, np.arange(len(pts_a)), 0
        order, flip, seam, strokes, closed = self.order, [False] * self.n, self.seam, self.strokes, self.closed
        _, first_pt = tree.query(np.asarray(start_point, float), k=1)
        cand = int(first_pt)
        remaining = self.n
        while True:
            k = owner_l[cand]
            alive[k] = 0
            remaining -= 1
            order.append(k)
            st = strokes[k]
            if closed[k]:
                seam[k] = pts_a[cand].copy()
                exit_pt = cand
                dead = len(st) - 1
            else:
                flip[k] = cand != first_l[k]
                exit_pt = other_l[cand]
                dead = 2 if self.reverse and len(st) > 1 else 1
            stale += dead
            if not remaining:
                break
            cand = -1
            if exit_pt >= 0:
                for c in nb_l[exit_pt]:
                    if alive[owner_l[c]]:
                        cand = c
                        break
            if cand < 0:
                live[np.flatnonzero(np.isin(owner_a, np.asarray(order[-1:])))] = False
                if stale > 0.5 * len(live_idx):
                    live = live & np.frombuffer(bytes(alive), np.uint8).astype(bool)[owner_a]
                    live_idx = np.flatnonzero(live)
                    live_tree = cKDTree(pts_a[live_idx])
                    stale = 0
                q = pts_a[exit_pt] if exit_pt >= 0 else (st[0] if flip[k] else st[-1])
                kk = 8
                while cand < 0:
                    kk = min(kk, len(live_idx))
                    _, idx = live_tree.query(q, k=kk)
                    for c in np.atleast_1d(idx).tolist():
                        if c < len(live_idx) and alive[owner_l[int(live_idx[c])]]:
                            cand = int(live_idx[c])
                            break
                    if cand < 0 and kk >= len(live_idx):
                        cand = int(first_of[int(np.flatnonzero(np.frombuffer(bytes(alive), np.uint8))[0])])
                    kk *= 4
        self.flip = flip

    def follow(self) -> None:
        """The items in their given order and direction, cut where the pen-up move is longest (the items came
        from one circuit: see :func:`merge_strokes`)."""
        n = self.n
        starts = np.array([s[0] for s in self.strokes])
        ends = np.array([s[-1] for s in self.strokes])
        gaps = np.hypot(*(starts[np.r_[1:n, 0]] - ends).T)
        cut = int(np.argmax(gaps)) + 1
        self.order = [(cut + i) % n for i in range(n)]
        self.flip = [False] * n

    # ---------------------------------------------------------------- geometry per item
    def entry_exit(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        s = self.strokes[k]
        if self.closed[k]:
            p = self.seam[k] if self.seam[k] is not None else s[0]
            return p, p
        return (s[-1], s[0]) if self.flip[k] else (s[0], s[-1])

    def cost(self) -> float:
        total = 0.0
        prev = None
        for k in self.order:
            e, x = self.entry_exit(k)
            if prev is not None:
                total += math.hypot(e[0] - prev[0], e[1] - prev[1])
            prev = x
        return total

    # ---------------------------------------------------------------- local search
    def improve(self, deadline: float, neighbours: int, seed: int = 0, kicks: bool = True,
                max_kicks: int | None = None) -> None:
        """2-opt + Or-opt local search to a local optimum, then iterated local search until ``deadline``
        (or ``max_kicks`` kicks)."""
        n = len(self.order)
        if n < 3:
            if n == 2 and self.reverse:
                self._best_pair()
            return
        ls = _LocalSearch(self, neighbours)
        ls.run(deadline)
        if kicks:
            ls.iterate(deadline, np.random.default_rng(seed), max_kicks)
        ls.write_back(self)

    def _best_pair(self) -> None:
        best = None
        a, b = self.order
        for fa in (False, True):
            for fb in (False, True):
                if self.closed[a] and fa or self.closed[b] and fb:
                    continue
                self.flip[a], self.flip[b] = fa, fb
                c = self.cost()
                if best is None or c < best[0]:
                    best = (c, fa, fb)
        assert best is not None
        self.flip[a], self.flip[b] = best[1], best[2]

    # ---------------------------------------------------------------- seams
    def optimise_seams(self) -> int:
        changed = 0
        order = self.order
        for p, k in enumerate(order):
            if not self.closed[k]:
                continue
            s = self.strokes[k]
            if len(s) < 3:
                continue
            anchors = []
            if p > 0:
                anchors.append(self.entry_exit(order[p - 1])[1])
            if p + 1 < len(order):
                anchors.append(self.entry_exit(order[p + 1])[0])
            if not anchors:
                continue
            a0, b0 = s[:-1], s[1:]
            seg = b0 - a0
            seg_len2 = np.maximum((seg**2).sum(axis=1), 1e-18)
            cands = [a0]
            for q in anchors:
                t = np.clip(((q - a0) * seg).sum(axis=1) / seg_len2, 0.0, 1.0)
                cands.append(a0 + t[:, None] * seg)
            pts = np.concatenate(cands)
            cost = sum(np.hypot(*(pts - q).T) for q in anchors)
            best = pts[int(np.argmin(cost))]
            cur = self.entry_exit(k)[0]
            cur_cost = sum(math.hypot(*(cur - q)) for q in anchors)
            if float(cost.min()) < cur_cost - 1e-9:
                self.seam[k] = best.copy()
                changed += 1
        return changed

    def result(self) -> list[np.ndarray]:
        out = []
        for k in self.order:
            s = self.strokes[k]
            if self.closed[k]:
                out.append(_rotate_loop(s, self.seam[k]) if self.seam[k] is not None else s)
            else:
                out.append(s[::-1].copy() if self.flip[k] else s)
        return out


class _LocalSearch:
    """Array tour (lists for speed) with 2-opt and Or-opt moves on kd-tree neighbour lists.

    Position ``i`` is entered at ``(ex[i], ey[i])`` and left at ``(xx[i], xy[i])``; pen-up cost is the sum of
    distances from each exit to the next entry (an open path: nothing before the first or after the last).
    """

    def __init__(self, tour: _Tour, neighbours: int):
        self.closed = tour.closed
        self.rev_ok = tour.reverse
        order = self.order = list(tour.order)
        n = self.n = len(order)
        ex, ey, xx, xy = [], [], [], []
        for k in order:
            e, x = tour.entry_exit(k)
            ex.append(float(e[0]))
            ey.append(float(e[1]))
            xx.append(float(x[0]))
            xy.append(float(x[1]))
        self.ex, self.ey, self.xx, self.xy = ex, ey, xx, xy
        pos_arr = np.empty(tour.n, np.int64)
        pos_arr[np.asarray(order)] = np.arange(n)
        ends = np.empty((2 * n, 2))
        item_of = np.repeat(np.asarray(order), 2)
        ends[0::2, 0], ends[0::2, 1] = ex, ey
        ends[1::2, 0], ends[1::2, 1] = xx, xy
        kq = min(neighbours + 1, 2 * n)
        _, nb = cKDTree(ends).query(ends, k=kq)
        nb_items = item_of[nb]
        # per item: neighbour items of either of its two end points
        self.cand: list[list[int]] = [[] for _ in range(tour.n)]
        both = np.concatenate([nb_items[0::2], nb_items[1::2]], axis=1).tolist()
        for p, k in enumerate(order):
            self.cand[k] = list(dict.fromkeys(both[p]))
        self.pos = pos_arr.tolist()
        self.queued = [False] * tour.n
        self.queue: deque[int] = deque()
        self.delta = 0.0
        self.span = (n, -1)  # positions changed since the last reset (for undo)
        self.window = 30

    # ---------------------------------------------------------------- primitives
    def cost(self) -> float:
        ex, ey, xx, xy = self.ex, self.ey, self.xx, self.xy
        return sum(math.hypot(xx[i] - ex[i + 1], xy[i] - ey[i + 1]) for i in range(self.n - 1))

    def d_xe(self, i: int, j: int) -> float:
        if i < 0 or j >= self.n:
            return 0.0
        return math.hypot(self.xx[i] - self.ex[j], self.xy[i] - self.ey[j])

    def touch(self, *positions: int) -> None:
        order, queued, queue, n = self.order, self.queued, self.queue, self.n
        for q in positions:
            if 0 <= q < n:
                it = order[q]
                if not queued[it]:
                    queued[it] = True
                    queue.append(it)

    def reverse(self, i: int, j: int) -> None:
        """Reverse positions i..j inclusive (the items' directions flip: entry and exit swap)."""
        order, ex, ey, xx, xy, pos = self.order, self.ex, self.ey, self.xx, self.xy, self.pos
        self.span = (min(self.span[0], i), max(self.span[1], j))
        order[i:j + 1] = order[i:j + 1][::-1]
        a_x, a_y = xx[i:j + 1][::-1], xy[i:j + 1][::-1]
        b_x, b_y = ex[i:j + 1][::-1], ey[i:j + 1][::-1]
        ex[i:j + 1], ey[i:j + 1], xx[i:j + 1], xy[i:j + 1] = a_x, a_y, b_x, b_y
        for p in range(i, j + 1):
            pos[order[p]] = p

    def move(self, s: int, e: int, p: int, rev: bool) -> None:
        """Move block s..e to just after position p (p outside s-1..e), reversed if ``rev``."""
        order, ex, ey, xx, xy, pos = self.order, self.ex, self.ey, self.xx, self.xy, self.pos
        blk = order[s:e + 1]
        bex, bey, bxx, bxy = ex[s:e + 1], ey[s:e + 1], xx[s:e + 1], xy[s:e + 1]
        if rev:
            blk = blk[::-1]
            bex, bey, bxx, bxy = bxx[::-1], bxy[::-1], bex[::-1], bey[::-1]
        q = p + 1 if p < s else p - (e - s)
        for lst, b in ((order, blk), (ex, bex), (ey, bey), (xx, bxx), (xy, bxy)):
            del lst[s:e + 1]
            lst[q:q] = b
        lo, hi = min(s, p + 1), max(e, p)
        self.span = (min(self.span[0], lo), max(self.span[1], min(hi, self.n - 1)))
        for t in range(lo, min(hi + 1, self.n)):
            pos[order[t]] = t

    # ---------------------------------------------------------------- local search
    def run(self, deadline: float, items: list[int] | None = None) -> None:
        for it in self.order if items is None else items:
            if not self.queued[it]:
                self.queued[it] = True
                self.queue.append(it)
        queue, queued, pos = self.queue, self.queued, self.pos
        steps = 0
        while queue:
            steps += 1
            if steps % 64 == 0 and time.perf_counter() > deadline:
                break
            k_cur = queue.popleft()
            queued[k_cur] = False
            i = pos[k_cur]
            if self._two_opt(i) or self._or_opt(i):
                self.touch(pos[k_cur])
        for it in queue:
            queued[it] = False
        queue.clear()

    def _gain_2opt(self, lo: int, hi: int) -> float:
        """Gain of removing edges (lo, lo+1) and (hi, hi+1) and reversing lo+1..hi (-1 and n-1: open ends)."""
        n, ex, ey, xx, xy, hyp = self.n, self.ex, self.ey, self.xx, self.xy, math.hypot
        old = new = 0.0
        if lo >= 0:
            old += hyp(xx[lo] - ex[lo + 1], xy[lo] - ey[lo + 1])
        if hi + 1 < n:
            old += hyp(xx[hi] - ex[hi + 1], xy[hi] - ey[hi + 1])
        if lo >= 0:
            new += hyp(xx[lo] - xx[hi], xy[lo] - xy[hi])
        if hi + 1 < n:
            new += hyp(ex[lo + 1] - ex[hi + 1], ey[lo + 1] - ey[hi + 1])
        return old - new

    def _two_opt(self, i: int) -> bool:
        """Best 2-opt move that gives an end of the item at ``i`` a new neighbour from its candidate list."""
        n, order, pos, closed, rev_ok = self.n, self.order, self.pos, self.closed, self.rev_ok
        best_gain, best = 1e-9, None
        edges_here = (i - 1, i)
        cands = self.cand[order[i]]
        for c in cands:
            j = pos[c]
            for e1 in edges_here:
                for e2 in (j - 1, j):
                    if e1 == e2 or e1 < -1 or e2 < -1 or e1 >= n or e2 >= n:
                        continue
                    lo, hi = (e1, e2) if e1 < e2 else (e2, e1)
                    if hi >= n - 1 and lo < 0:
                        continue  # reversing everything changes nothing
                    if hi == n - 1 and lo == n - 1:
                        continue
                    g = self._gain_2opt(lo, hi)
                    if g > best_gain:
                        if not rev_ok and any(not closed[order[t]] for t in range(lo + 1, hi + 1)):
                            continue
                        best_gain, best = g, (lo, hi)
        if best is None:
            return False
        lo, hi = best
        self.reverse(lo + 1, hi)
        self.delta -= best_gain
        self.touch(lo, lo + 1, hi, hi + 1)
        return True

    def _or_opt(self, i: int) -> bool:
        n, order, pos, rev_ok = self.n, self.order, self.pos, self.rev_ok
        ex, ey, xx, xy, hyp, d_xe = self.ex, self.ey, self.xx, self.xy, math.hypot, self.d_xe
        for length in (1, 2, 3):
            s, e = i, i + length - 1
            if e >= n:
                return False
            remove_gain = d_xe(s - 1, s) + d_xe(e, e + 1) - (
                hyp(xx[s - 1] - ex[e + 1], xy[s - 1] - ey[e + 1]) if s > 0 and e + 1 < n else 0.0)
            if remove_gain <= 1e-9:
                continue
            sx_, sy_, tx_, ty_ = ex[s], ey[s], xx[e], xy[e]
            best = None
            cands = self.cand[order[s]] if length == 1 else self.cand[order[s]] + self.cand[order[e]]
            for c in cands:
                j = pos[c]
                if s <= j <= e:
                    continue
                for p in (j - 1, j):  # insert between p and p+1
                    if s - 1 <= p <= e or p < -1 or p >= n:
                        continue
                    has_l, has_r = p >= 0, p + 1 < n
                    lx, ly = (xx[p], xy[p]) if has_l else (0.0, 0.0)
                    rx, ry = (ex[p + 1], ey[p + 1]) if has_r else (0.0, 0.0)
                    base = hyp(lx - rx, ly - ry) if has_l and has_r else 0.0
                    add = ((hyp(lx - sx_, ly - sy_) if has_l else 0.0)
                           + (hyp(tx_ - rx, ty_ - ry) if has_r else 0.0) - base)
                    if add < remove_gain - 1e-9 and (best is None or add < best[0]):
                        best = (add, p, False)
                    if rev_ok:
                        add_r = ((hyp(lx - tx_, ly - ty_) if has_l else 0.0)
                                 + (hyp(sx_ - rx, sy_ - ry) if has_r else 0.0) - base)
                        if add_r < remove_gain - 1e-9 and (best is None or add_r < best[0]):
                            best = (add_r, p, True)
            if best is not None:
                blk = order[s:e + 1]
                around = [order[s - 1] if s > 0 else -1, order[e + 1] if e + 1 < n else -1,
                          order[best[1]] if best[1] >= 0 else -1, order[best[1] + 1] if best[1] + 1 < n else -1]
                self.move(s, e, best[1], best[2])
                self.delta += best[0] - remove_gain
                self.touch(*(pos[it] for it in (*blk, *around) if it >= 0))
                return True
        return False

    # ---------------------------------------------------------------- iterated local search
    def iterate(self, deadline: float, rng: np.random.Generator, max_kicks: int | None = None) -> None:
        """Iterated local search: a local double bridge, local search around it, keep if shorter.

        The kick cuts the tour at three random positions a < b < c within ``window`` positions and swaps the
        blocks a+1..b and b+1..c (the double bridge of Martin, Otto & Felten, localised); the items of a..c are
        queued for the local search; a kick that does not pay is undone from a copy of the best tour (only the
        range of positions the moves touched is copied either way).
        """
        n = self.n
        if n < 8:
            return
        order, pos = self.order, self.pos
        best = (order[:], self.ex[:], self.ey[:], self.xx[:], self.xy[:])
        window = min(n - 1, self.window)
        done = 0
        while time.perf_counter() < deadline and (max_kicks is None or done < max_kicks):
            done += 1
            a = int(rng.integers(0, n - 3))
            hi_w = min(n - 1, a + window)
            if hi_w - a < 3:
                continue
            b, c = sorted(rng.choice(np.arange(a + 1, hi_w + 1), size=2, replace=False).tolist())
            self.span = (a, c)
            before = self.d_xe(a, a + 1) + self.d_xe(b, b + 1) + self.d_xe(c, c + 1)
            self._swap_blocks(a + 1, b, c)
            m = a + c - b
            after = self.d_xe(a, a + 1) + self.d_xe(m, m + 1) + self.d_xe(c, c + 1)
            self.delta = after - before
            touched = [order[q] for q in range(max(0, a - 1), min(n, c + 2))]
            self.run(deadline, touched)
            lo, hi = self.span
            lists = (self.order, self.ex, self.ey, self.xx, self.xy)
            if self.delta < -1e-9:  # keep: the best copy catches up on the changed range
                for cur, bst in zip(lists, best, strict=True):
                    bst[lo:hi + 1] = cur[lo:hi + 1]
            else:  # undo from the best copy
                for cur, bst in zip(lists, best, strict=True):
                    cur[lo:hi + 1] = bst[lo:hi + 1]
                for q in range(lo, hi + 1):
                    pos[order[q]] = q
            self.delta = 0.0
        self.delta = 0.0

    def _swap_blocks(self, s: int, m: int, e: int) -> None:
        """Blocks s..m and m+1..e trade places (no reversal)."""
        for lst in (self.order, self.ex, self.ey, self.xx, self.xy):
            lst[s:e + 1] = lst[m + 1:e + 1] + lst[s:m + 1]
        for p in range(s, e + 1):
            self.pos[self.order[p]] = p

    def write_back(self, tour: _Tour) -> None:
        tour.order = self.order
        for p, k in enumerate(self.order):
            if not self.closed[k]:
                st = tour.strokes[k]
                tour.flip[k] = not (self.ex[p] == st[0][0] and self.ey[p] == st[0][1])


def _tsp_path(ends_a: np.ndarray, ends_b: np.ndarray, start: np.ndarray | None, end: np.ndarray | None,
              seconds: float, *, converge: bool = True) -> list[tuple[int, bool]] | None:
    """Shortest open path through units with two ends each, by a symmetric TSP (``fast_tsp``, MIT, optional).

    Unit ``u`` is entered at ``ends_a[u]`` and left at ``ends_b[u]``, or the other way round (``True`` in the
    answer); a unit whose two ends coincide (a closed loop at its seam) is one node. The path starts at
    ``start`` and ends at ``end`` when given (fixed anchors), else anywhere. The TSP: two nodes per unit joined
    by a free edge; the path's two ends a free pair too (two anchors, or an anchor and a dummy node at M from
    everything; with no anchor, one dummy node where the cycle is cut); every other edge costs its length + M,
    with M above every free pair's length, so an optimal tour takes all free edges and the triangle inequality
    holds between real nodes (not through the dummy, which the solver does not need). A tour through all free
    edges costs the path length + (units + 1) M. Distances are quantised to uint16 (the solver's type);
    callers check the answer's true length. Returns ``[(unit, reversed), ...]`` in path order, or ``None``.
    ``converge``: stop early once the solver converges (else use all of ``seconds``).
    """
    try:
        import fast_tsp
    except ImportError:
        return None
    from scipy.spatial.distance import cdist

    nu = len(ends_a)
    single = np.all(ends_a == ends_b, axis=1)
    size = np.where(single, 1, 2)
    first = np.concatenate([[0], np.cumsum(size)[:-1]])
    m = int(size.sum())
    pts = np.empty((m, 2))
    pts[first] = ends_a
    two = first[~single]
    pts[two + 1] = ends_b[~single]
    node_unit = np.repeat(np.arange(nu), size)
    node_end = np.zeros(m, np.int64)
    node_end[two + 1] = 1
    node_end[first[single]] = -1
    extra = [q for q in (start, end) if q is not None]
    p = np.concatenate([pts, np.asarray(extra, float).reshape(-1, 2)])
    d = cdist(p, p)
    span = float(np.hypot(*(np.asarray(start) - np.asarray(end)))) if start is not None and end is not None else 0.0
    chord = float(np.hypot(*(ends_a - ends_b).T).max()) if nu else 0.0
    big = max(chord, span, 1.0) * 1.0001
    scale = 60000.0 / (float(d.max()) + big)
    n_nodes = m + max(1, len(extra))
    q = np.empty((n_nodes, n_nodes), np.uint16)
    q[:len(p), :len(p)] = np.round((d + big) * scale).astype(np.uint16)
    q[len(p):, :] = round(big * scale)  # a dummy node for free path ends
    q[:, len(p):] = round(big * scale)
    q[two, two + 1] = q[two + 1, two] = 0
    if n_nodes == m + 2:  # anchor + anchor, or anchor + dummy: the free pair that closes the path
        q[m, m + 1] = q[m + 1, m] = 0
    np.fill_diagonal(q, 0)
    try:
        nodes = fast_tsp.find_tour(q, duration_seconds=max(0.05, seconds), max_threads=1,
                                   stop_when_converged=converge)
    except Exception:
        return None
    pos_m = nodes.index(m)
    if n_nodes == m + 1:  # no anchor: cut the cycle at the dummy
        seq = nodes[pos_m + 1:] + nodes[:pos_m]
    else:  # rotate the cycle so it starts right after the free pair; orient it to leave from the start anchor
        pos_n = nodes.index(m + 1)
        if (pos_m + 1) % len(nodes) == pos_n:  # ... m, m+1, units ..., m: the path runs from m+1's side to m
            seq = nodes[pos_n + 1:] + nodes[:pos_m]
            from_m = False
        elif (pos_n + 1) % len(nodes) == pos_m:
            seq = nodes[pos_m + 1:] + nodes[:pos_n]
            from_m = True
        else:
            return None
        # node m is the start anchor when there is a start; with only an end anchor, node m is that end
        if (start is not None) != from_m:
            seq = seq[::-1]
    out: list[tuple[int, bool]] = []
    i = 0
    while i < len(seq):
        a = seq[i]
        if a >= m:
            return None
        u = int(node_unit[a])
        if node_end[a] < 0:
            out.append((u, False))
            i += 1
            continue
        if i + 1 >= len(seq) or seq[i + 1] >= m or node_unit[seq[i + 1]] != u:
            return None
        out.append((u, bool(node_end[a] == 1)))
        i += 2
    if len(out) != nu:
        return None
    return out


def _units_cost(ends_a: np.ndarray, ends_b: np.ndarray, path: list[tuple[int, bool]] | None = None,
                start: np.ndarray | None = None, end: np.ndarray | None = None) -> float:
    """Pen-up length of a path through units (see :func:`_tsp_path`); ``None`` = the units as given."""
    if path is None:
        ent, ext = ends_a, ends_b
    else:
        idx = np.array([u for u, _ in path], np.int64)
        rev = np.array([r for _, r in path], bool)
        ent = np.where(rev[:, None], ends_b[idx], ends_a[idx])
        ext = np.where(rev[:, None], ends_a[idx], ends_b[idx])
    total = float(np.hypot(*(ent[1:] - ext[:-1]).T).sum())
    if start is not None and len(ent):
        total += math.hypot(*(ent[0] - start))
    if end is not None and len(ext):
        total += math.hypot(*(ext[-1] - end))
    return total


def _tsp_segment(tour: _Tour, lo: int, hi: int, seconds: float, max_nodes: int) -> bool:
    """Re-solve positions lo..hi-1 of the tour with :func:`_tsp_path` (one unit per stroke; a closed loop is one
    node at its current seam), anchored at the exit of position lo-1 and the entry of position hi when they
    exist. Returns False (tour unchanged) when the solver is missing, the piece too large or small, or the
    answer not shorter.
    """
    items = tour.order[lo:hi]
    n_all = len(tour.order)
    nodes = sum(1 if tour.closed[k] else 2 for k in items)
    if nodes + 2 > max_nodes or nodes < 4 or not tour.reverse:
        return False
    ee = [tour.entry_exit(k) for k in items]
    for j, k in enumerate(items):
        if not tour.closed[k]:
            ee[j] = (tour.strokes[k][0], tour.strokes[k][-1])
    start = tour.entry_exit(tour.order[lo - 1])[1] if lo > 0 else None
    end = tour.entry_exit(tour.order[hi])[0] if hi < n_all else None
    ends_a, ends_b = np.array([a for a, _ in ee]), np.array([b for _, b in ee])
    path = _tsp_path(ends_a, ends_b, start, end, seconds)
    if path is None:
        return False
    current = [(u, bool(tour.flip[k]) and not tour.closed[k]) for u, k in enumerate(items)]
    if _units_cost(ends_a, ends_b, path, start, end) > _units_cost(ends_a, ends_b, current, start, end) - 1e-9:
        return False
    order = [items[u] for u, _ in path]
    for u, rev in path:
        if not tour.closed[items[u]]:
            tour.flip[items[u]] = rev
    tour.order = tour.order[:lo] + order + tour.order[hi:]
    return True


def _tsp_patch(tour: _Tour, members: np.ndarray, seconds: float, max_nodes: int) -> bool:
    """Re-solve the part of the tour inside a patch of the page (LKH's sub-problem, on the open path).

    ``members`` flags the items of the patch. The tour visits the patch in runs; each stretch of the tour
    between two runs (and before the first, after the last) is kept as it is but becomes one unit of the
    sub-problem, entered at its first item's entry and left at its last item's exit (or backwards: the whole
    stretch reversed). :func:`_tsp_path` orders the patch's strokes and these stretches together, so the patch
    is re-routed while it stays connected to the rest of the page wherever that pays. Returns False (tour
    unchanged) when the sub-problem does not fit in ``max_nodes``, the solver is missing or nothing improved.
    """
    order = np.asarray(tour.order)
    inside = members[order]
    n = len(order)
    if inside.sum() < 3 or not tour.reverse:
        return False
    # units: single inside items, and maximal outside stretches [s, e] of positions
    change = np.flatnonzero(np.r_[True, inside[1:] != inside[:-1]])
    run_end = np.r_[change[1:], n] - 1
    units: list[tuple[int, int]] = []
    for s0, e0 in zip(change.tolist(), run_end.tolist(), strict=True):
        if inside[s0]:
            units += [(p, p) for p in range(s0, e0 + 1)]
        else:
            units.append((s0, e0))
    nodes = sum(1 if (s0 == e0 and tour.closed[order[s0]]) else 2 for s0, e0 in units)
    if nodes + 2 > max_nodes:
        return False
    ends_a = np.empty((len(units), 2))
    ends_b = np.empty((len(units), 2))
    for u, (s0, e0) in enumerate(units):
        ends_a[u] = tour.entry_exit(int(order[s0]))[0]
        ends_b[u] = tour.entry_exit(int(order[e0]))[1]
    path = _tsp_path(ends_a, ends_b, None, None, seconds)
    if path is None or _units_cost(ends_a, ends_b, path) > _units_cost(ends_a, ends_b) - 1e-9:
        return False
    new_order: list[int] = []
    flip = tour.flip
    for u, rev in path:
        s0, e0 = units[u]
        block = tour.order[s0:e0 + 1]
        if rev:
            block = block[::-1]
            for k in block:
                if not tour.closed[k]:
                    flip[k] = not flip[k]
        new_order += block
    tour.order = new_order
    return True


def _patch_cells(mid: np.ndarray, cells: int, shift: bool) -> np.ndarray:
    """Cell id per point: columns of equal counts, each cut into rows of equal counts (about ``cells`` cells of
    about the same count, roughly square on the page); ``shift`` moves every cut by half a cell, so the cells
    of a shifted pass straddle the cuts of an unshifted one."""
    span = np.ptp(mid, axis=0) + 1e-9
    cols = max(1, round(math.sqrt(cells * span[0] / span[1])))
    rows = max(1, round(cells / cols))

    def cut(v: np.ndarray, parts: int) -> np.ndarray:
        at = (np.arange(parts) + 0.5) / parts if shift else np.arange(1, parts) / parts
        return np.searchsorted(np.quantile(v, at), v, side="right")

    col = cut(mid[:, 0], cols)
    cell = np.zeros(len(mid), np.int64)
    for c in np.unique(col):
        sel = col == c
        cell[sel] = c * (rows + 1) + cut(mid[sel, 1], rows)
    return cell


def _tsp_order(tour: _Tour, seconds: float, max_nodes: int, patch_items: int = 600, passes: int = 2) -> bool:
    """Improve the tour with the TSP solver: the whole tour when it fits in ``max_nodes`` (the solver's
    distance matrix is dense), else patch by patch.

    Patches (LKH's sub-problems on a grid of the page): cells of about ``patch_items`` items each (equal counts
    along x, then along y within each column) are re-solved one after the other by :func:`_tsp_patch`, which
    keeps each cell connected to the rest of the tour; a second pass uses cells shifted by half a cell, which
    straddle the first pass's cuts. Each patch gets time in proportion to its items. Returns True if the tour
    changed.
    """
    n = len(tour.order)
    if n < 3 or not tour.reverse:
        return False
    weight = np.array([1 if tour.closed[k] else 2 for k in range(tour.n)])
    if int(weight[tour.order].sum()) + 2 <= max_nodes:
        return _tsp_segment(tour, 0, n, seconds, max_nodes)
    t_end = time.perf_counter() + seconds
    changed = False
    cells = max(2, round(n / patch_items))
    for p in range(passes):
        mid = np.array([(tour.entry_exit(k)[0] + tour.entry_exit(k)[1]) / 2 for k in range(tour.n)])
        cell = _patch_cells(mid[tour.order], cells, shift=p % 2 == 1)
        ids = np.unique(cell)
        counts = np.array([(cell == c).sum() for c in ids])
        pass_end = time.perf_counter() + (t_end - time.perf_counter()) / (passes - p)
        items = np.asarray(tour.order)
        for j, c in enumerate(ids):
            left = pass_end - time.perf_counter()
            if left <= 0:
                break
            members = np.zeros(tour.n, bool)
            members[items[cell == c]] = True
            changed |= _tsp_patch(tour, members, left * counts[j] / counts[j:].sum(), max_nodes)
    return changed


def _rotate_loop(loop: np.ndarray, seam: np.ndarray) -> np.ndarray:
    """The closed polyline ``loop`` (first == last) restarted at ``seam`` (a point on it); same length."""
    v = loop[:-1]
    if len(v) < 2:
        return loop
    a, b = loop[:-1], loop[1:]
    seg = b - a
    l2 = np.maximum((seg**2).sum(axis=1), 1e-18)
    t = np.clip(((seam - a) * seg).sum(axis=1) / l2, 0.0, 1.0)
    foot = a + t[:, None] * seg
    i = int(np.argmin(np.hypot(*(foot - seam).T)))
    p = foot[i]
    # loop: v0 .. vi [p] v(i+1) .. v(n-1) v0
    tail = v[i + 1:]
    head = v[: i + 1]
    pieces = [p[None, :], tail, head, p[None, :]]
    out = np.concatenate(pieces)
    keep = np.r_[True, np.any(np.diff(out, axis=0) != 0, axis=1)]
    return out[keep]


def _budget(params: PathParams, n_strokes: int) -> float:
    """The search's time budget in seconds (see :class:`PathParams`)."""
    if params.time_budget_s is not None:
        return params.time_budget_s
    return min(params.budget_max_s, params.budget_base_s
               + params.budget_per_stroke_s * n_strokes * (1 + n_strokes / params.budget_growth_strokes))


def plan_paths(drawing: Drawing, params: PathParams | None = None) -> Drawing:
    """Reorder, reverse, merge and re-seam the strokes of ``drawing`` to minimise drawing time.

    Every input point is drawn: pen-down length changes only by the gaps (< ``join_tolerance_mm``) that joins
    draw through. See the module docstring for the stages.
    """
    params = params or PathParams()
    t0 = time.perf_counter()
    if params.join_tolerance_mm < 0 or params.neighbours < 1:
        raise SketchbotInputError("join_tolerance_mm must be >= 0 and neighbours >= 1")
    strokes = _clean(drawing.strokes)
    if params.split_crossings and params.merge_networks and strokes:
        strokes = node_crossings(strokes, params.join_tolerance_mm, params.max_crossings)
    tol = params.join_tolerance_mm
    merging = tol > 0 or params.merge_networks
    planned = params.plan_pen_up and params.merge_networks and params.reverse and len(strokes) > 1
    greedy_pairs = merge_strokes(strokes, tol, params.merge_networks) if merging else strokes
    # only closed loops (no odd node): nothing to pair, the planned moves would only be a slower start
    planned = planned and any(not np.array_equal(st[0], st[-1]) for st in greedy_pairs)
    if not planned:
        deadline = math.inf if params.deterministic else t0 + _budget(params, len(greedy_pairs))
        best = _order(greedy_pairs, params, deadline)
    else:
        # both pairings of the networks' odd nodes, half the budget (or, deterministic, half the kicks) each;
        # the faster drawing wins. The planned moves are far ahead on many small networks (scattered or
        # crossing strokes); the per-network greedy pairing can end ahead on large connected line art
        budget = _budget(params, len(greedy_pairs))
        half = dataclasses.replace(params, kicks_per_stroke=max(1, params.kicks_per_stroke // 2),
                                   max_kicks=max(1, params.max_kicks // 2))
        search_end = math.inf if params.deterministic else t0 + params.pen_up_share * budget / 2
        merged = merge_strokes(strokes, tol, True, True, search_end)
        first = _order(merged, half, t0 + budget / 2, follow=True)
        second = _order(greedy_pairs, half, t0 + budget)
        best = min((first, second), key=lambda st: _drawing_seconds(st, params.time_model))
    return Drawing(drawing.width_mm, drawing.height_mm, best)


def _drawing_seconds(strokes: list[np.ndarray], tm: TimeModel) -> float:
    """The pen-up part of :class:`TimeModel`'s estimate (pen-down is the same for every order)."""
    up = Drawing(0, 0, strokes).pen_up_length()
    return up / tm.travel_speed_mm_s + max(0, len(strokes) - 1) * tm.lift_s


def _order(strokes: list[np.ndarray], params: PathParams, deadline: float, follow: bool = False
           ) -> list[np.ndarray]:
    """Order, directions and seams of ``strokes`` (stages 2-4 of the module docstring) until ``deadline``.
    ``follow``: the strokes came in drawing order (an Euler circuit); the search starts from that order or
    from greedy nearest neighbour, whichever is shorter."""
    if len(strokes) < 2:
        return [s.copy() for s in strokes]
    closed = np.array([len(s) > 2 and s[0][0] == s[-1][0] and s[0][1] == s[-1][1] for s in strokes])
    if not params.seams:
        closed[:] = False
    tour = _Tour(strokes, closed, params.reverse)
    tour.greedy(np.zeros(2))
    if follow:
        circuit = _Tour(strokes, closed, params.reverse)
        circuit.follow()
        if circuit.cost() < tour.cost():
            tour = circuit
    use_seams = params.seams and bool(closed.any())
    max_kicks = None
    if params.deterministic:
        deadline = math.inf
        max_kicks = min(params.max_kicks, params.kicks_per_stroke * len(strokes))
    elif params.tsp_solver:
        remaining = deadline - time.perf_counter()
        _tsp_order(tour, params.tsp_share * remaining, params.tsp_max_nodes, params.tsp_patch_items,
                   params.tsp_passes)
    # local search to a local optimum, then seams, and again while seams move
    for _ in range(3):
        tour.improve(deadline, params.neighbours, kicks=False)
        if not use_seams or tour.optimise_seams() == 0 or time.perf_counter() >= deadline:
            break
    # the rest of the budget: iterated local search, then the seams once more
    tour.improve(deadline, params.neighbours, seed=params.seed, kicks=True, max_kicks=max_kicks)
    if use_seams:
        tour.optimise_seams()
    return tour.result()
