"""Executing a supervisor: the current state x, the control pattern ψ(x), shortest plans to Qm.

A :class:`SupervisorRuntime` is what a stage (the scene generator, later the manipulation
controller) steps through: it fires controllable events the runtime enables and feeds the
uncontrollable ones (detection results, exceptions) as they are observed. Planning follows
section 2.4.2: the shortest event path to a marker state, found by backward breadth-first search
from Qm (the distances are the Lyapunov function V(q) = ρ(q, Qm) of eq. 2.1–2.2), and replanned
from wherever an uncontrollable event moves the state.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

import numpy as np

from app.des._graph import backward_levels
from app.des.automaton import Automaton, DESError, EventRefused

__all__ = ["SupervisorRuntime", "disturbance_mask", "lyapunov", "shortest_path_to_marked"]


def lyapunov(g: Automaton) -> np.ndarray:
    """V(q) = ρ(q, Qm) = inf{n : ξ(s, q) ∈ Qm, |s| = n} for every state (eq. 2.1–2.2); -1 encodes ∞.

    Computed by one backward breadth-first search from Qm over the CSR-by-target arrays, O(|Q| + |δ|).
    """
    v = g._cache.get("lyapunov")
    if v is None:
        v = g._cache["lyapunov"] = backward_levels(g, np.flatnonzero(g.marked))
    return v


def disturbance_mask(g: Automaton, disturbances: Iterable[str] | None = None) -> np.ndarray:
    """Per event: True for the uncontrollable ``exception``-type events (default: names containing "exception")."""
    if disturbances is None:
        d = np.array(["exception" in e for e in g.events], dtype=bool)
    else:
        ds = set(disturbances)
        for e in ds:
            g.event_id(e)
        d = np.array([e in ds for e in g.events], dtype=bool)
    return d & ~g.controllable


def shortest_path_to_marked(
    g: Automaton,
    q: int,
    *,
    targets: np.ndarray | None = None,
    prefer_controllable: bool = True,
    avoid: np.ndarray | None = None,
) -> list[int] | None:
    """Event ids of a shortest string s with δ(q, s) ∈ Qm (section 2.4.2), or None if Qm is unreachable.

    ``targets`` (state ids) replaces Qm, e.g. to plan to the success marker only; ``avoid`` (bool per
    event) excludes events from plans, e.g. the exception disturbances nobody can schedule. Each step takes a
    transition that decreases V by one; ties go to controllable events (which the controller can
    actually take) and then to the lowest event id, so plans are deterministic.
    """
    tmask = None if avoid is None or not avoid.any() else ~avoid[g.ev]
    if targets is None and tmask is None:
        v = lyapunov(g)
    else:
        v = backward_levels(g, np.flatnonzero(g.marked) if targets is None else targets, tmask)
    if v[q] < 0:
        return None
    path: list[int] = []
    ptr = g.out_ptr
    while v[q] > 0:
        lo, hi = int(ptr[q]), int(ptr[q + 1])
        d = g.dst[lo:hi]
        ok = v[d] == v[q] - 1
        if tmask is not None:
            ok &= tmask[lo:hi]
        cand = np.flatnonzero(ok)
        if prefer_controllable:
            c = cand[g.controllable[g.ev[lo:hi][cand]]]
            if c.size:
                cand = c
        j = lo + int(cand[0])
        path.append(int(g.ev[j]))
        q = int(g.dst[j])
    return path


class SupervisorRuntime:
    """The supervisor 𝔎 = (S, ψ) in execution: holds the current state x of S.

    ``enabled()`` is the set of events S can follow at x (its active events; the control pattern
    ψ(x) of section 2.2 restricted to S's alphabet). ``fire(event)`` moves x or raises
    :class:`EventRefused` naming the state and what was enabled. ``plan()`` is a shortest event path
    to Qm from the current x (replanned on every call, so after an uncontrollable event it starts
    from the state that event led to).
    """

    def __init__(
        self,
        automaton: Automaton,
        *,
        disturbances: Iterable[str] | None = None,
        on_event: Callable[[str, dict], None] | None = None,
    ) -> None:
        if automaton.initial is None:
            raise DESError(f"supervisor {automaton.name!r} is empty: it has no initial state to run from")
        self.automaton = automaton
        self._avoid = disturbance_mask(automaton, disturbances)
        self._v: np.ndarray | None = None
        self._q = int(automaton.initial)
        self.history: list[str] = []
        self._on_event = on_event

    # -------------------------------------------------------------- state
    @property
    def state(self) -> str:
        """Name of the current supervisor state x."""
        return self.automaton.state_name(self._q)

    @property
    def state_id(self) -> int:
        return self._q

    def is_marked(self) -> bool:
        """True when x ∈ Xm (the task of this supervisor is complete)."""
        return bool(self.automaton.marked[self._q])

    def distance(self) -> int | None:
        """V(x): the number of nominal events (disturbances excluded) still needed to reach Xm (None: unreachable)."""
        g = self.automaton
        if self._v is None:
            tmask = ~self._avoid[g.ev] if self._avoid.any() else None
            self._v = backward_levels(g, np.flatnonzero(g.marked), tmask)
        v = int(self._v[self._q])
        return None if v < 0 else v

    def reset(self) -> None:
        self._q = int(self.automaton.initial)  # type: ignore[arg-type]
        self.history.clear()

    # -------------------------------------------------------------- control pattern
    def enabled(self) -> frozenset[str]:
        """The control pattern ψ(x): events with a transition at x."""
        g = self.automaton
        return frozenset(g.events[e] for e in g.active_events(self._q))

    def enabled_controllable(self) -> frozenset[str]:
        g = self.automaton
        return frozenset(g.events[e] for e in g.active_events(self._q) if g.controllable[e])

    def expected_uncontrollable(self) -> frozenset[str]:
        """Uncontrollable events that may occur at x (e.g. the affirmative/negative of a detection)."""
        g = self.automaton
        return frozenset(g.events[e] for e in g.active_events(self._q) if not g.controllable[e])

    def can_fire(self, event: str) -> bool:
        g = self.automaton
        return g.has_event(event) and g.delta(self._q, event) is not None

    def fire(self, event: str) -> None:
        """Take ``event`` at x; raise :class:`EventRefused` when ψ(x) does not contain it."""
        g = self.automaton
        if not g.has_event(event):
            raise EventRefused(
                f"supervisor {g.name!r}: event {event!r} is not in its alphabet (state {self.state!r})",
                event=event,
                state=self.state,
                enabled=self.enabled(),
            )
        nxt = g.delta(self._q, event)
        if nxt is None:
            en = ", ".join(sorted(self.enabled())) or "none"
            raise EventRefused(
                f"supervisor {g.name!r}: event {event!r} is disabled in state {self.state!r} (enabled: {en})",
                event=event,
                state=self.state,
                enabled=self.enabled(),
            )
        before = self.state
        self._q = nxt
        self.history.append(event)
        if self._on_event is not None:
            self._on_event(
                event,
                {
                    "supervisor": g.name,
                    "from": before,
                    "to": self.state,
                    "controllable": bool(g.controllable[g.event_id(event)]),
                    "marked": self.is_marked(),
                },
            )

    # -------------------------------------------------------------- planning
    def plan(self, to: Iterable[str] | None = None) -> list[str]:
        """Shortest event path from x to Xm (backward search, section 2.4.2); [] when x is already there.

        ``to`` names the target states instead of Xm (e.g. ``{"merged"}`` to plan for success rather
        than the give-up path). Raises :class:`DESError` when no target is reachable from x.
        """
        g = self.automaton
        targets = None if to is None else np.array([g.state_id(s) for s in to], dtype=np.int64)
        p = shortest_path_to_marked(g, self._q, targets=targets, avoid=self._avoid)
        if p is None:
            raise DESError(f"supervisor {g.name!r}: no target state is reachable from state {self.state!r}")
        return [g.events[e] for e in p]

    def next_controllable(self, to: Iterable[str] | None = None) -> str | None:
        """The first event of :meth:`plan` if it is controllable (what the controller should do now)."""
        p = self.plan(to)
        if not p:
            return None
        g = self.automaton
        return p[0] if g.controllable[g.event_id(p[0])] else None

    def __repr__(self) -> str:
        return f"SupervisorRuntime({self.automaton.name!r}, state={self.state!r}, marked={self.is_marked()})"
