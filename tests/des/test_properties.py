"""Property tests of V, planning and the stability check against direct (slow, obvious) implementations."""

from __future__ import annotations

from collections import deque

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from app.des import Automaton, check_stability, lyapunov, shortest_path_to_marked


def random_automaton(seed: int, n: int, n_events: int) -> Automaton:
    rng = np.random.default_rng(seed)
    events = [f"e{i}" for i in range(n_events - 1)] + ["exception"]
    ctrl = [bool(c) for c in rng.random(n_events) < 0.6]
    ctrl[-1] = False
    src, ev, dst = [], [], []
    for q in range(n):
        for e in range(n_events):
            if rng.random() < (0.15 if e == n_events - 1 else 0.45):
                src.append(q)
                ev.append(e)
                dst.append(int(rng.integers(0, n)))
    marked = rng.random(n) < 0.25
    return Automaton.from_arrays("G", events, ctrl, n, 0, marked, src, ev, dst)


def bfs_v(g: Automaton, skip: set[int] | None = None) -> list[float]:
    skip = skip or set()
    v = [float("inf")] * g.n_states
    dq = deque()
    for q in np.flatnonzero(g.marked).tolist():
        v[q] = 0
        dq.append(q)
    while dq:
        q = dq.popleft()
        for a, e, b in zip(g.src.tolist(), g.ev.tolist(), g.dst.tolist(), strict=True):
            if b == q and e not in skip and v[a] == float("inf"):
                v[a] = v[q] + 1
                dq.append(a)
    return v


cases = st.tuples(st.integers(0, 2**32 - 1), st.integers(1, 12), st.integers(2, 5))


@settings(max_examples=150, deadline=None)
@given(cases)
def test_v_and_plans(args: tuple[int, int, int]) -> None:
    g = random_automaton(*args)
    v = bfs_v(g)
    ours = lyapunov(g)
    assert [x if x != float("inf") else -1 for x in v] == ours.tolist()
    for q in range(g.n_states):
        p = shortest_path_to_marked(g, q)
        if v[q] == float("inf"):
            assert p is None
            continue
        assert p is not None and len(p) == v[q]
        cur = q
        for e in p:
            cur = g.delta(cur, e)
            assert cur is not None
        assert g.marked[cur]


def brute_stability(g: Automaton) -> bool:
    dist = {g.events.index("exception")}
    v = bfs_v(g, skip=dist)
    reach = {0}
    stack = [0]
    while stack:
        q = stack.pop()
        for e in g.active_events(q):
            b = g.delta(q, e)
            if b not in reach:
                reach.add(b)
                stack.append(b)
    moves: dict[int, list[int]] = {}
    for q in reach:
        if g.marked[q]:
            continue
        ms = []
        for e in g.active_events(q):
            b = g.delta(q, e)
            if g.controllable[e]:
                if v[b] < v[q]:
                    ms.append(b)
            elif e not in dist:
                ms.append(b)
        moves[q] = ms
    # converges iff no stuck state and no cycle among non-marked reachable states (DFS colouring)
    if any(not ms for ms in moves.values()):
        return False
    colour: dict[int, int] = {}

    def has_cycle(q: int) -> bool:
        colour[q] = 1
        for b in moves.get(q, []):
            if b not in moves:
                continue
            c = colour.get(b, 0)
            if c == 1 or (c == 0 and has_cycle(b)):
                return True
        colour[q] = 2
        return False

    return not any(colour.get(q, 0) == 0 and has_cycle(q) for q in moves)


@settings(max_examples=300, deadline=None)
@given(cases)
def test_stability_matches_brute_force(args: tuple[int, int, int]) -> None:
    g = random_automaton(*args)
    r = check_stability(g)
    assert r.converges == brute_stability(g)
    if not r.converges:
        assert r.stuck or len(r.cycle) >= 1
        for a, b in zip(r.cycle, r.cycle[1:] + r.cycle[:1], strict=True):
            qa, qb = g.state_id(a), g.state_id(b)
            assert qb in [g.delta(qa, e) for e in g.active_events(qa)]
