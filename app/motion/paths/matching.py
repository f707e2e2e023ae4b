"""Planned pen-up moves: a minimum-weight perfect matching of the networks' odd nodes (sparse blossom,
``pymatching``, tiled), patched into one pen path (Karp) and improved by 2-exchanges that keep it one path."""

from __future__ import annotations

import time

import numpy as np
from scipy import sparse
from scipy.sparse import csgraph
from scipy.spatial import cKDTree

from app.motion.paths.disjoint_set import DisjointSet


def _nearest(pos: np.ndarray, k: int) -> np.ndarray:
    """(m, min(k, m - 1)) indices of every point's k nearest others (kd-tree; the point itself dropped)."""
    _, idx = cKDTree(pos).query(pos, k=min(k + 1, len(pos)))
    return np.atleast_2d(idx)[:, 1:]


def knn_edges(pos: np.ndarray, k: int) -> np.ndarray:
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


def min_matching(pos: np.ndarray, comp: np.ndarray, same_comp_penalty: float, k: int = 10,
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
        edges = knn_edges(sub, k)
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
    (a, d) + (b, c), and the four points (lengths with the penalty of :func:`min_matching` when ``comp`` is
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
    2-exchange between two groups always merges them: Karp's patching). Every label 0..n_comp-1 occurs in
    ``comp``."""
    groups = DisjointSet(n_comp)
    mate_l = mate.tolist()
    comp_l = comp.tolist()
    for i, j in enumerate(mate_l):
        groups.union(comp_l[i], comp_l[j])
    k = 8
    nb = _nearest(pos, k)
    while groups.sets > 1:
        group = groups.roots()[comp]
        merged = 0
        for x, y, u, v, cross in _ranked_exchanges(pos, np.asarray(mate_l), nb, between=group, improving=False):
            if mate_l[x] != y or mate_l[u] != v:
                continue
            if not groups.union(comp_l[x], comp_l[u]):
                continue
            _apply_exchange(mate_l, x, y, u, v, cross)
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


def pen_up_pairs(odd: np.ndarray, comp: np.ndarray, pos: np.ndarray, loop_nodes: np.ndarray,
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
        # pairs inside one network cost a quarter of a typical neighbour distance more (see min_matching)
        nn = cKDTree(port_pos[:n_odd]).query(port_pos[:n_odd], k=2)[0][:, 1] if n_odd > 2 else np.ones(1)
        mate[:n_odd] = min_matching(port_pos[:n_odd], port_comp[:n_odd], 0.25 * float(np.median(nn)))
    loops = n_odd + np.arange(2 * len(loop_nodes))
    mate[loops] = loops ^ 1  # n_odd is even (handshake): pairs (n, n+1), (n+2, n+3), ...
    mate = _patch(port_pos, mate, port_comp, n_comp)
    mate = _exchange_search(port_pos, mate, port_comp, n_comp, deadline)
    return [(int(port_node[i]), int(port_node[mate[i]])) for i in range(len(mate)) if i < mate[i]]
