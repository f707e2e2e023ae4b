"""Vectorised graph primitives over an automaton's CSR arrays (no per-state Python objects).

Reachability runs in C through ``scipy.sparse.csgraph.breadth_first_order`` on a CSR matrix built
directly from the automaton's arrays (plus one super-source row for multi-source searches), so its
cost is O(|Q| + |δ|) whatever the depth of the graph. Distances come from the BFS predecessor tree by
pointer jumping (O(|Q| log depth), vectorised).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph

from app.des.automaton import Automaton


def csr_positions(ptr: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """Concatenated CSR positions ``ptr[n]:ptr[n+1]`` for every node in ``nodes``."""
    starts = ptr[nodes]
    lens = ptr[nodes + 1] - starts
    total = int(lens.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    ends = np.cumsum(lens)
    return np.repeat(starts - (ends - lens), lens) + np.arange(total, dtype=np.int64)


def _bfs(n: int, heads: np.ndarray, tails: np.ndarray, sources: np.ndarray, *, preds: bool):
    """BFS over the edges ``heads[i] -> tails[i]`` (sorted by head) from ``sources`` (via a super-source ``n``)."""
    sources = np.unique(np.asarray(sources, dtype=np.int64))
    ptr = np.zeros(n + 2, dtype=np.int64)
    if heads.size:
        np.cumsum(np.bincount(heads, minlength=n), out=ptr[1 : n + 1])
    ptr[n + 1] = ptr[n] + sources.shape[0]
    idx = np.concatenate([tails, sources]).astype(np.int32)
    m = sp.csr_matrix((np.ones(idx.shape[0], dtype=np.int8), idx, ptr), shape=(n + 1, n + 1))
    return csgraph.breadth_first_order(m, n, directed=True, return_predecessors=preds)


def _edges(g: Automaton, tmask: np.ndarray | None, *, backward: bool) -> tuple[np.ndarray, np.ndarray]:
    """Edges sorted by head: transitions are stored sorted by source; backward uses the cached CSR by target."""
    if not backward:
        if tmask is None:
            return g.src, g.dst
        return g.src[tmask], g.dst[tmask]
    _, order = g.in_csr()
    if tmask is not None:
        order = order[tmask[order]]
    return g.dst[order], g.src[order]


def reach(g: Automaton, sources: np.ndarray, tmask: np.ndarray | None = None, *, backward: bool = False) -> np.ndarray:
    """States reachable from ``sources`` (or, ``backward``, that reach them), along ``tmask`` transitions."""
    out = np.zeros(g.n_states, dtype=bool)
    sources = np.asarray(sources, dtype=np.int64)
    if sources.size == 0 or g.n_states == 0:
        return out
    heads, tails = _edges(g, tmask, backward=backward)
    order = _bfs(g.n_states, heads, tails, sources, preds=False)
    out[order[order < g.n_states]] = True
    return out


def _levels(g: Automaton, sources: np.ndarray, tmask: np.ndarray | None, *, backward: bool) -> np.ndarray:
    n = g.n_states
    dist = np.full(n, -1, dtype=np.int64)
    sources = np.asarray(sources, dtype=np.int64)
    if sources.size == 0 or n == 0:
        return dist
    heads, tails = _edges(g, tmask, backward=backward)
    order, pred = _bfs(n, heads, tails, sources, preds=True)
    # pointer jumping on the BFS tree: d = number of tree edges up to the super-source
    a = np.where(pred >= 0, pred, -1).astype(np.int64)
    d = (a >= 0).astype(np.int64)
    valid = a >= 0
    while valid.any():
        av = a[valid]
        d[valid] += d[av]
        a[valid] = a[av]
        valid = a >= 0
    reached = order[order < n]
    dist[reached] = d[reached] - 1
    return dist


def forward_levels(g: Automaton, sources: np.ndarray, tmask: np.ndarray | None = None) -> np.ndarray:
    """BFS distance (in events) from ``sources`` along transitions (restricted to ``tmask``); -1 = unreachable."""
    return _levels(g, sources, tmask, backward=False)


def backward_levels(g: Automaton, targets: np.ndarray, tmask: np.ndarray | None = None) -> np.ndarray:
    """BFS distance to ``targets`` against the transitions (restricted to ``tmask``); -1 = cannot reach.

    With ``targets = Qm`` this is V(q) = ρ(q, Qm) of eq. 2.1–2.2 (-1 standing for ∞).
    """
    return _levels(g, targets, tmask, backward=True)


def backward_closure(g: Automaton, seeds: np.ndarray, tmask: np.ndarray, alive: np.ndarray) -> np.ndarray:
    """Seeds plus the states of ``alive`` that reach a seed along ``tmask`` transitions through ``alive`` states."""
    return reach(g, seeds, tmask & alive[g.src], backward=True)
