"""Operations of supervisory control theory (section 2.2; Ramadge & Wonham; Cassandras & Lafortune ch. 2-3).

All functions take and return :class:`~app.des.automaton.Automaton` (or plain result records) and never
mutate their inputs. Composition is a breadth-first exploration over integer arrays (one vectorised
gather per event and BFS level, states encoded as mixed-radix int64 codes); fixpoints prune with
boolean masks and reachability over CSR arrays (scipy.sparse.csgraph, in C). docs/des.md has the details.

Alphabet convention (supcon, is_controllable): the specification's alphabet may be a subset of the
plant's; its missing events are self-looped at every specification state (inverse projection, so they
are neither restricted nor required). An event of the specification that the plant lacks is an error,
as is an event that one automaton declares controllable and another uncontrollable.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from app.des._graph import backward_closure, backward_levels, forward_levels, reach
from app.des.automaton import Automaton, DESError

__all__ = [
    "ControllabilityResult",
    "NonblockingResult",
    "StabilityResult",
    "accessible",
    "check_nonblocking",
    "check_stability",
    "coaccessible",
    "is_controllable",
    "is_nonblocking",
    "language_equal",
    "monolithic_supcon",
    "language_included",
    "parallel",
    "product",
    "supcon",
    "trim",
]

_DENSE_LIMIT = 40_000_000  # entries of a (|Σ|, |Q|) int32 transition table we are willing to build
_MASK_BITS = 62  # alphabets up to this size use per-state enabled-event bitmasks in the BFS
_SMALL_FRONTIER = 24  # BFS levels up to this many states are expanded by a plain loop
_SCALAR_TABLE_LIMIT = 4_000_000  # ... if every component's table is small enough to copy to lists


# ============================================================================ reachability
def accessible(g: Automaton) -> Automaton:
    """Ac(G): the part of G reachable from q0 (Cassandras & Lafortune, def. 2.3). L and Lm are unchanged."""
    if g.initial is None:
        return Automaton.empty(g.name, g.events, g.controllable)
    acc = reach(g, np.array([g.initial]))
    if acc.all():
        return g
    return g.subautomaton(acc)


def coaccessible(g: Automaton) -> Automaton:
    """CoAc(G): the states from which some marker state is reachable. L(CoAc G) = closure(Lm(G))."""
    co = reach(g, np.flatnonzero(g.marked), backward=True)
    if co.all():
        return g
    return g.subautomaton(co)


def trim(g: Automaton) -> Automaton:
    """Trim(G) = CoAc(Ac(G)): every state reachable and coreachable; a trim automaton is nonblocking."""
    return coaccessible(accessible(g))


@dataclass(frozen=True)
class NonblockingResult:
    """Outcome of the nonblocking check closure(Lm(G)) = L(G) (section 2.2).

    Blocking states are the reachable states that cannot reach Qm: a *deadlock* has no outgoing event,
    a *livelock* has events but every continuation stays out of Qm (trapped in a subset of states).
    """

    nonblocking: bool
    deadlocks: list[str] = field(default_factory=list)
    livelocks: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        return self.nonblocking


def check_nonblocking(g: Automaton, *, limit: int = 1000) -> NonblockingResult:
    """Nonblocking check with the blocking states classified (at most ``limit`` names of each kind)."""
    if g.initial is None:
        return NonblockingResult(True)
    acc = reach(g, np.array([g.initial]))
    co = reach(g, np.flatnonzero(g.marked), backward=True)
    blocking = acc & ~co
    if not blocking.any():
        return NonblockingResult(True)
    outdeg = np.diff(g.out_ptr)
    dead = np.flatnonzero(blocking & (outdeg == 0))[:limit]
    live = np.flatnonzero(blocking & (outdeg > 0))[:limit]
    return NonblockingResult(False, [g.state_name(int(q)) for q in dead], [g.state_name(int(q)) for q in live])


def is_nonblocking(g: Automaton) -> bool:
    """closure(Lm(G)) = L(G), i.e. every reachable state is coreachable."""
    return check_nonblocking(g, limit=0).nonblocking


# ============================================================================ composition kernel
def _merge_alphabets(auts: Sequence[Automaton]) -> tuple[tuple[str, ...], np.ndarray, list[np.ndarray]]:
    pos: dict[str, int] = {}
    ctrl: list[bool] = []
    owner: list[str] = []
    maps: list[np.ndarray] = []
    declared: dict[str, bool] = {}
    for a in auts:
        if a.controllability_given:
            for i, e in enumerate(a.events):
                declared.setdefault(e, bool(a.controllable[i]))
    for a in auts:
        m = np.empty(a.n_events, dtype=np.int64)
        for i, e in enumerate(a.events):
            c = bool(a.controllable[i]) if a.controllability_given else declared.get(e, bool(a.controllable[i]))
            j = pos.get(e)
            if j is None:
                j = pos[e] = len(ctrl)
                ctrl.append(c)
                owner.append(a.name)
            elif ctrl[j] != c:
                raise DESError(
                    f"event {e!r} is declared both controllable and uncontrollable "
                    f"(automata {owner[j]!r} and {a.name!r})"
                )
            m[i] = j
        maps.append(m)
    return tuple(pos), np.array(ctrl, dtype=bool), maps


class _Stepper:
    """Vectorised δ_i(q, e) of one component over the global event ids; -1 where undefined."""

    def __init__(self, a: Automaton, gmap: np.ndarray, n_global: int) -> None:
        self.a = a
        self.n = a.n_states
        gev = gmap[a.ev] if a.n_transitions else np.zeros(0, dtype=np.int64)
        self.events = set(np.unique(gev).tolist()) if gev.size else set()
        self.alphabet = set(gmap.tolist())
        self.table: np.ndarray | None = None
        if self.n * max(n_global, 1) <= _DENSE_LIMIT:
            t = np.full((max(n_global, 1), self.n), -1, dtype=np.int32)
            t[gev, a.src] = a.dst
            self.table = t
        else:
            order = np.lexsort((a.src, gev))
            self.key = gev[order] * self.n + a.src[order]
            self.val = a.dst[order].astype(np.int64)
        # enabled-event bitmask per state (global ids), when the alphabet fits in one int64 word
        self.en: np.ndarray | None = None
        if n_global <= _MASK_BITS:
            en = np.zeros(self.n, dtype=np.int64)
            if gev.size:
                bits = np.left_shift(np.int64(1), gev.astype(np.int64))
                ptr = a.out_ptr
                has = np.flatnonzero(np.diff(ptr) > 0)
                en[has] = np.add.reduceat(bits, ptr[has])  # (src, ev) pairs are unique: sum == or
            self.en = en

    def step(self, e: int, qs: np.ndarray) -> np.ndarray:
        if e not in self.events:
            return np.full(qs.shape, -1, dtype=np.int64)
        if self.table is not None:
            return self.table[e][qs]
        want = e * self.n + qs
        pos = np.searchsorted(self.key, want)
        pos = np.minimum(pos, self.key.shape[0] - 1)
        hit = self.key[pos] == want
        return np.where(hit, self.val[pos], -1)


@dataclass
class _Explored:
    n_states: int
    codes: np.ndarray  # int64 code of each state id (BFS order)
    strides: list[int]
    sizes: list[int]
    src: np.ndarray
    ev: np.ndarray
    dst: np.ndarray

    def component(self, i: int) -> np.ndarray:
        return (self.codes // self.strides[i]) % self.sizes[i]


def _explore(steppers: list[_Stepper], participants: list[list[int]], inits: list[int]) -> _Explored:
    """Breadth-first exploration of the synchronous composition from ``inits``.

    ``participants[e]`` lists the components that take part in global event e (others keep their state).
    States are mixed-radix int64 codes; a dict maps codes to ids (discovery order). Wide BFS levels are
    expanded with one vectorised gather per (event, participating component); narrow levels (deep,
    thin graphs) with a plain loop, which costs less than numpy's per-call overhead there.
    """
    sizes = [s.n for s in steppers]
    strides = [1]
    for n in sizes[:-1]:
        strides.append(strides[-1] * n)
    init_code = sum(q * st for q, st in zip(inits, strides, strict=True))
    index: dict[int, int] = {init_code: 0}
    frontier = np.array([init_code], dtype=np.int64)
    by_id = [frontier]
    first = 0
    n = 1
    out_s: list[np.ndarray] = []
    out_e: list[np.ndarray] = []
    out_d: list[np.ndarray] = []
    py_s: list[int] = []
    py_e: list[int] = []
    py_d: list[int] = []
    active = [(e, p) for e, p in enumerate(participants) if p]
    scalar_ok = all(s.table is not None and s.table.size <= _SCALAR_TABLE_LIMIT for s in steppers)
    pytab: list[list[list[int]]] = []
    use_masks = all(s.en is not None for s in steppers) and len(participants) <= _MASK_BITS
    if use_masks:
        active_mask = np.int64(sum(1 << e for e, _ in active))
        comp_masks = []
        for i in range(len(steppers)):
            alpha = sum(1 << e for e, p in active if i in p)
            if alpha:
                comp_masks.append((i, np.int64(~alpha)))
    while frontier.size:
        m = frontier.shape[0]
        if scalar_ok and m <= _SMALL_FRONTIER:
            if not pytab:
                pytab = [s.table.tolist() for s in steppers]  # type: ignore[union-attr]
            new_codes: list[int] = []
            for j, c in enumerate(frontier.tolist()):
                qs = [(c // st) % sz for st, sz in zip(strides, sizes, strict=True)]
                sid = first + j
                for e, parts in active:
                    acc = c
                    for i in parts:
                        nq = pytab[i][e][qs[i]]
                        if nq < 0:
                            break
                        acc += (nq - qs[i]) * strides[i]
                    else:
                        py_s.append(sid)
                        py_e.append(e)
                        py_d.append(acc)
                        if acc not in index:
                            index[acc] = n
                            n += 1
                            new_codes.append(acc)
            first += m
            if not new_codes:
                break
            frontier = np.array(new_codes, dtype=np.int64)
            by_id.append(frontier)
            continue
        comp: dict[int, np.ndarray] = {}
        level_d: list[np.ndarray] = []
        if use_masks:
            # events enabled at each frontier state: every participating component has them
            for i in range(len(steppers)):
                comp[i] = (frontier // strides[i]) % sizes[i] if sizes[i] > 1 else np.zeros(m, np.int64)
            allowed = np.full(m, active_mask, dtype=np.int64)
            for i, not_alpha in comp_masks:
                allowed &= steppers[i].en[comp[i]] | not_alpha  # type: ignore[index]
            present = int(np.bitwise_or.reduce(allowed))
            for e, parts in active:
                bit = 1 << e
                if not present & bit:
                    continue
                rows = np.flatnonzero(allowed & np.int64(bit))
                acc = frontier[rows]
                for i in parts:
                    qi = comp[i][rows]
                    acc = acc + (steppers[i].step(e, qi) - qi) * strides[i]
                out_s.append(rows + first)
                out_e.append(np.full(rows.shape[0], e, dtype=np.int32))
                out_d.append(acc)
                level_d.append(acc)
        for e, parts in [] if use_masks else active:
            rows: np.ndarray | None = None
            acc = frontier
            for i in parts:
                q = comp.get(i)
                if q is None:
                    q = comp[i] = (frontier // strides[i]) % sizes[i] if sizes[i] > 1 else np.zeros(m, np.int64)
                qi = q if rows is None else q[rows]
                nq = steppers[i].step(e, qi)
                ok = nq >= 0
                if rows is None:
                    rows = np.flatnonzero(ok)
                    if rows.size < m:
                        qi, nq, acc = qi[rows], nq[rows], acc[rows]
                elif not ok.all():
                    rows, qi, nq, acc = rows[ok], qi[ok], nq[ok], acc[ok]
                if rows.size == 0:
                    break
                acc = acc + (nq - qi) * strides[i]
            if rows is None or rows.size == 0:
                continue
            out_s.append(rows + first)
            out_e.append(np.full(rows.shape[0], e, dtype=np.int32))
            out_d.append(acc)
            level_d.append(acc)
        first += m
        if not level_d:
            break
        cand = np.unique(np.concatenate(level_d))
        get = index.get
        look = np.fromiter((get(c, -1) for c in cand.tolist()), dtype=np.int64, count=cand.shape[0])
        new = cand[look < 0]
        if new.size == 0:
            break
        index.update(zip(new.tolist(), range(n, n + new.shape[0]), strict=True))
        n += new.shape[0]
        by_id.append(new)
        frontier = new
    if py_s:
        out_s.append(np.array(py_s, dtype=np.int64))
        out_e.append(np.array(py_e, dtype=np.int32))
        out_d.append(np.array(py_d, dtype=np.int64))
    codes = np.concatenate(by_id)
    if out_s:
        src = np.concatenate(out_s)
        ev = np.concatenate(out_e)
        dcode = np.concatenate(out_d)
        order = np.argsort(codes)
        dst = order[np.searchsorted(codes[order], dcode)]
    else:
        src = np.zeros(0, np.int64)
        ev = np.zeros(0, np.int32)
        dst = np.zeros(0, np.int64)
    return _Explored(n, codes, strides, sizes, src, ev, dst)


def _compose(auts: Sequence[Automaton], name: str, *, mode: str) -> tuple[Automaton, _Explored | None]:
    events, ctrl, maps = _merge_alphabets(auts)
    if any(a.initial is None for a in auts):
        if mode == "product":
            keep = [i for i, e in enumerate(events) if all(a.has_event(e) for a in auts)]
            return Automaton.empty(name, [events[i] for i in keep], ctrl[keep]), None
        return Automaton.empty(name, events, ctrl), None
    ne = len(events)
    steppers = [_Stepper(a, m, ne) for a, m in zip(auts, maps, strict=True)]
    if mode == "parallel":
        participants = [[i for i, s in enumerate(steppers) if e in s.alphabet] for e in range(ne)]
        out_events, out_ctrl, remap = events, ctrl, None
    else:  # product: only the events every automaton has
        common = [e for e in range(ne) if all(e in s.alphabet for s in steppers)]
        participants = [list(range(len(auts))) if e in set(common) else [] for e in range(ne)]
        remap = np.full(ne, -1, dtype=np.int32)
        remap[common] = np.arange(len(common), dtype=np.int32)
        out_events, out_ctrl = tuple(events[e] for e in common), ctrl[common]
    ex = _explore(steppers, participants, [int(a.initial) for a in auts])  # type: ignore[arg-type]
    marked = np.ones(ex.n_states, dtype=bool)
    for i, a in enumerate(auts):
        marked &= a.marked[ex.component(i)]
    ev = ex.ev if remap is None else remap[ex.ev]
    order = np.argsort(ex.src.astype(np.int64) * max(len(out_events), 1) + ev, kind="stable")
    codes, strides, sizes = ex.codes, ex.strides, ex.sizes
    comps = list(auts)

    def namer(i: int) -> str:
        c = int(codes[i])
        return "|".join(a.state_name((c // st) % sz) for a, st, sz in zip(comps, strides, sizes, strict=True))

    g = Automaton.from_arrays(
        name,
        out_events,
        out_ctrl,
        ex.n_states,
        0,
        marked,
        ex.src[order],
        ev[order],
        ex.dst[order],
        namer=namer,
        sorted_unique=True,
    )
    g.controllability_given = any(a.controllability_given for a in auts)
    return g, ex


def _fits(auts: Sequence[Automaton]) -> bool:
    return math.prod(max(a.n_states, 1) for a in auts) < 2**62


def parallel(automata: Sequence[Automaton], *, name: str | None = None) -> Automaton:
    """Parallel composition G1 ∥ G2 ∥ ... ∥ Gn (synchronous on shared events, interleaving otherwise).

    Cassandras & Lafortune def. 2.14: δ((x1..xn), σ) is defined iff every Gi with σ ∈ Σi can take σ;
    those components move, the others stay. Σ = ∪ Σi, (x1..xn) ∈ Qm iff every xi ∈ Qm,i. Only the
    accessible part is built (breadth-first from (x0,1..x0,n)). State names are ``"x1|x2|...|xn"``.
    """
    return _compose_all(automata, name, "parallel")


def product(automata: Sequence[Automaton], *, name: str | None = None) -> Automaton:
    """Product G1 × ... × Gn: only events common to all alphabets, taken by all at once (def. 2.13).

    L(G1 × G2) = L(G1) ∩ L(G2) and Lm(G1 × G2) = Lm(G1) ∩ Lm(G2); Σ = ∩ Σi.
    """
    return _compose_all(automata, name, "product")


_COMPOSITION = {"parallel": ("parallel composition", "||"), "product": ("product", "x")}


def _compose_all(automata: Sequence[Automaton], name: str | None, mode: str) -> Automaton:
    """:func:`parallel` or :func:`product` (``mode``) of any number of automata, named by joining theirs."""
    what, joiner = _COMPOSITION[mode]
    auts = list(automata)
    if not auts:
        raise DESError(f"{what} needs at least one automaton")
    name = name or joiner.join(a.name for a in auts)
    if len(auts) == 1:
        return accessible(auts[0]).renamed(name)
    if not _fits(auts):  # the mixed-radix code would overflow: compose halves first
        h = len(auts) // 2
        return _compose_all([_compose_all(auts[:h], None, mode), _compose_all(auts[h:], None, mode)], name, mode)
    return _compose(auts, name, mode=mode)[0]


# ============================================================================ controllability, SupCon
def _check_spec_alphabet(plant: Automaton, spec: Automaton) -> None:
    missing = [e for e in spec.events if not plant.has_event(e)]
    if missing:
        raise DESError(
            f"event {missing[0]!r} of specification {spec.name!r} is not in the alphabet of plant {plant.name!r}"
        )
    if not spec.controllability_given or not plant.controllability_given:
        return
    for i, e in enumerate(spec.events):
        j = plant.event_id(e)
        if bool(plant.controllable[j]) != bool(spec.controllable[i]):
            raise DESError(
                f"event {e!r} is declared both controllable and uncontrollable "
                f"(plant {plant.name!r} and specification {spec.name!r})"
            )


def _closed_loop(plant: Automaton, spec: Automaton, name: str) -> tuple[Automaton, np.ndarray, np.ndarray, np.ndarray]:
    """H = G ∥ K with K's missing events self-looped; returns (H, plant and spec state of each H state, bad0).

    bad0 marks the H states where some uncontrollable event is possible in G but not in H (the
    specification would disable it: K̄Σuc ∩ L(G) ⊄ K̄ there).
    """
    h, ex = _compose([plant, spec], name, mode="parallel")
    if ex is None:
        return h, np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, bool)
    g_of = ex.component(0)
    uc_g = ~plant.controllable[plant.ev]
    cnt_g = np.bincount(plant.src[uc_g], minlength=plant.n_states)
    uc_h = ~h.controllable[h.ev]
    cnt_h = np.bincount(h.src[uc_h], minlength=h.n_states)
    bad0 = cnt_h < cnt_g[g_of]
    return h, g_of, ex.component(1), bad0


@dataclass(frozen=True)
class ControllabilityResult:
    """Whether K is controllable w.r.t. L(G) and Σuc: K̄Σuc ∩ L(G) ⊆ K̄ (section 2.2).

    On failure: the reachable pair (plant state, specification state), the uncontrollable event the
    plant can take there but the specification disables, and a shortest string leading to the pair.
    """

    controllable: bool
    plant_state: str | None = None
    spec_state: str | None = None
    event: str | None = None
    trace: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        return self.controllable


def is_controllable(plant: Automaton, spec: Automaton) -> ControllabilityResult:
    """Controllability of L(spec) w.r.t. L(plant) and Σuc (alphabet convention: see module doc)."""
    _check_spec_alphabet(plant, spec)
    if spec.initial is None or plant.initial is None:
        return ControllabilityResult(True)
    h, g_of, k_of, bad0 = _closed_loop(plant, spec, f"{plant.name}||{spec.name}")
    bad = np.flatnonzero(bad0)
    if bad.size == 0:
        return ControllabilityResult(True)
    dist = forward_levels(h, np.array([0]))
    q = int(bad[np.argmin(dist[bad])])
    gq = int(g_of[q])
    en_g = {plant.events[e] for e in plant.active_events(gq) if not plant.controllable[e]}
    en_h = {h.events[e] for e in h.active_events(q)}
    event = sorted(en_g - en_h)[0]
    trace: list[str] = []
    cur = q
    ptr, order = h.in_csr()
    while dist[cur] > 0:
        tr = order[ptr[cur] : ptr[cur + 1]]
        prev = tr[dist[h.src[tr]] == dist[cur] - 1][0]
        trace.append(h.events[int(h.ev[prev])])
        cur = int(h.src[prev])
    trace.reverse()
    return ControllabilityResult(False, plant.state_name(gq), spec.state_name(int(k_of[q])), event, trace)


def supcon(plant: Automaton, spec: Automaton, *, name: str | None = None) -> Automaton:
    """Supremal controllable nonblocking sublanguage: a trim generator of sup C(Lm(G) ∩ Lm(K)).

    Standard fixpoint (Wonham & Ramadge 1987; libFAUDES ``SupCon``): start from H = G ∥ K and remove
    (1) states where an uncontrollable event of G is disabled by K, (2) states with an uncontrollable
    transition into a removed state (closed backward along Σuc), (3) states that cannot reach a marker
    state within the remaining ones; repeat (2)-(3) until nothing changes, then keep the accessible
    part. The result is empty (no states, ``initial is None``) when the initial state is removed.
    """
    _check_spec_alphabet(plant, spec)
    name = name or f"supcon({plant.name},{spec.name})"
    if plant.initial is None or spec.initial is None:
        return Automaton.empty(name, plant.events, plant.controllable)
    h, _, _, bad0 = _closed_loop(plant, spec, name)
    alive = ~bad0
    uc_t = ~h.controllable[h.ev]
    seeds = np.flatnonzero(bad0)
    all_states = np.ones(h.n_states, dtype=bool)
    while True:
        if seeds.size:  # uncontrollable predecessors of removed states go too
            gone = backward_closure(h, seeds, uc_t, all_states)
            alive &= ~gone
        if not alive[0]:
            return Automaton.empty(name, h.events, h.controllable)
        t_alive = alive[h.src] & alive[h.dst]
        co = backward_closure(h, np.flatnonzero(h.marked & alive), t_alive, alive)
        newly = alive & ~co
        if not newly.any():
            break
        alive &= co
        seeds = np.flatnonzero(newly)
    if not alive[0]:
        return Automaton.empty(name, h.events, h.controllable)
    return accessible(h.subautomaton(alive, name=name))


def monolithic_supcon(
    plants: Sequence[Automaton], specs: Sequence[Automaton], *, name: str = "supervisor"
) -> tuple[Automaton, Automaton, Automaton]:
    """Monolithic synthesis: (G = ∥ plants, K = ∥ specs, SupCon(G, K)) — what ``sketchbot des synth`` runs."""
    if not plants:
        raise DESError("no plant given")
    if not specs:
        raise DESError("no specification given")
    g = parallel(plants, name="plant") if len(plants) > 1 else plants[0]
    k = parallel(specs, name="specification") if len(specs) > 1 else specs[0]
    return g, k, supcon(g, k, name=name)


# ============================================================================ languages
def _inclusion_product(a: Automaton, b: Automaton) -> tuple[Automaton, _Explored]:
    events = a.events
    pos = {e: i for i, e in enumerate(events)}
    ctrl_b = np.array([b.controllable[b.event_id(e)] if b.has_event(e) else a.controllable[pos[e]] for e in events])
    bmap = np.array([pos.get(e, len(events)) for e in b.events], dtype=np.int64)
    keep = bmap[b.ev] < len(events) if b.n_transitions else np.zeros(0, bool)
    b_ev = bmap[b.ev][keep] if b.n_transitions else np.zeros(0, np.int64)
    b2 = Automaton.from_arrays(b.name, events, ctrl_b, b.n_states, b.initial, b.marked, b.src[keep], b_ev, b.dst[keep])
    ne = len(events)
    ident = np.arange(ne, dtype=np.int64)
    steppers = [_Stepper(a, ident, ne), _Stepper(b2, ident, ne)]
    for s in steppers:
        s.alphabet = set(range(ne))
    ex = _explore(steppers, [[0, 1]] * ne, [int(a.initial), int(b2.initial)])  # type: ignore[arg-type]
    return b2, ex


def language_included(a: Automaton, b: Automaton, *, marked: bool = True) -> bool:
    """L(A) ⊆ L(B) and (if ``marked``) Lm(A) ⊆ Lm(B); events are compared by name."""
    if a.initial is None:
        return True
    if b.initial is None:
        return False
    b2, ex = _inclusion_product(a, b)
    qa, qb = ex.component(0), ex.component(1)
    outdeg_a = np.diff(a.out_ptr)
    outdeg_p = np.bincount(ex.src, minlength=ex.n_states)
    if (outdeg_p != outdeg_a[qa]).any():
        return False
    return not (marked and (a.marked[qa] & ~b2.marked[qb]).any())


def language_equal(a: Automaton, b: Automaton, *, marked: bool = True) -> bool:
    """L(A) = L(B) and (if ``marked``) Lm(A) = Lm(B)."""
    return language_included(a, b, marked=marked) and language_included(b, a, marked=marked)


# ============================================================================ stability (eq. 2.1-2.2)
@dataclass(frozen=True)
class StabilityResult:
    """Lyapunov stability of a closed loop in the sense of Passino et al., with V(q) = ρ(q, Qm) (eq. 2.1-2.2).

    ``infinite_v``: reachable states with V = ∞ (no string reaches Qm). ``converges``: under the policy
    that only takes controllable events decreasing V, while the non-disturbance uncontrollable events
    may occur whenever enabled, every trajectory from every reachable state reaches Qm in finitely many
    steps once the disturbance events stop. When it fails, ``stuck`` lists states with no admissible
    move and ``cycle`` is a witness cycle outside Qm that the policy cannot leave.
    """

    converges: bool
    infinite_v: list[str] = field(default_factory=list)
    stuck: list[str] = field(default_factory=list)
    cycle: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        return self.converges and not self.infinite_v


def check_stability(
    g: Automaton,
    *,
    disturbances: Sequence[str] | Callable[[str], bool] | None = None,
    limit: int = 1000,
) -> StabilityResult:
    """Stability check of the closed loop ``g`` (eq. 2.1-2.2); precise definition in :class:`StabilityResult`.

    ``disturbances`` names the uncontrollable ``exception``-type events (by default every uncontrollable
    event whose name contains "exception"). V is computed over the nominal events (the disturbances
    excluded: they are what stops occurring). The admissible-move graph has, at each reachable q ∉ Qm,
    the controllable transitions with V(δ(q,σ)) < V(q) and all non-disturbance uncontrollable
    transitions. Convergence holds iff that graph, restricted to states outside Qm, has no cycle and no
    state without moves; it is decided by peeling states whose every move leads to a converged state.
    """
    if g.initial is None:
        return StabilityResult(True)
    if disturbances is None:
        is_dist = np.array(["exception" in e for e in g.events], dtype=bool)
    elif callable(disturbances):
        is_dist = np.array([bool(disturbances(e)) for e in g.events], dtype=bool)
    else:
        for e in disturbances:
            g.event_id(e)  # unknown disturbance event: error naming it
        ds = set(disturbances)
        is_dist = np.array([e in ds for e in g.events], dtype=bool)
    is_dist &= ~g.controllable
    nominal = ~is_dist[g.ev]
    v = backward_levels(g, np.flatnonzero(g.marked), nominal).astype(np.float64)
    v[v < 0] = np.inf
    acc = reach(g, np.array([g.initial]))
    inf_v = np.flatnonzero(acc & np.isinf(v))
    c = g.controllable[g.ev]
    move = np.where(c, v[g.dst] < v[g.src], ~is_dist[g.ev])
    move &= acc[g.src] & ~g.marked[g.src]
    conv = g.marked.copy()
    todo = acc & ~conv
    ms, md = g.src[move], g.dst[move]
    nmoves = np.bincount(ms, minlength=g.n_states)
    while True:
        pending = np.bincount(ms[~conv[md]], minlength=g.n_states)
        newly = todo & (nmoves > 0) & (pending == 0)
        if not newly.any():
            break
        conv |= newly
        todo &= ~newly
    if not todo.any():
        return StabilityResult(True, [g.state_name(int(q)) for q in inf_v[:limit]])
    stuck = np.flatnonzero(todo & (nmoves == 0))
    # witness cycle: walk moves inside the non-converged set (every such state without being stuck has one)
    cycle: list[str] = []
    rest = todo & (nmoves > 0)
    while True:  # keep the states with a move to another kept state: the cycles and what leads into them
        k = rest[ms] & rest[md]
        drop = rest & (np.bincount(ms[k], minlength=g.n_states) == 0)
        if not drop.any():
            break
        rest &= ~drop
    start = np.flatnonzero(rest)
    if start.size:
        keep = rest[ms] & rest[md]
        nxt = np.full(g.n_states, -1, dtype=np.int64)
        nxt[ms[keep][::-1]] = md[keep][::-1]
        seen: dict[int, int] = {}
        q = int(start[0])
        path: list[int] = []
        while q >= 0 and q not in seen:
            seen[q] = len(path)
            path.append(q)
            q = int(nxt[q])
        if q >= 0:
            cycle = [g.state_name(s) for s in path[seen[q] :]]
    return StabilityResult(
        False, [g.state_name(int(q)) for q in inf_v[:limit]], [g.state_name(int(q)) for q in stuck[:limit]], cycle
    )
