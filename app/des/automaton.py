"""The deterministic finite automaton G = (Q, Σ, δ, q0, Qm) of section 2.2, stored as arrays.

States and events are integer ids (``0..n-1``); names are kept beside them for I/O and messages.
The transition function δ is three parallel ``int32`` arrays ``src, ev, dst`` sorted by ``(src, ev)``,
with a CSR row pointer by source (:attr:`Automaton.out_ptr`) and, built on demand, a CSR by target
(:meth:`Automaton.in_csr`). Controllability is a property of the event: ``controllable[e]`` is
True for e ∈ Σ_c and False for e ∈ Σ_uc.

An automaton with no states (the empty supervisor) has ``n_states == 0`` and ``initial is None``;
its generated language L(G) is empty (not even ε).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from app.errors import SketchbotInputError

__all__ = ["Automaton", "DESError", "EventRefused"]


class DESError(SketchbotInputError):
    """An invalid discrete-event model: nondeterminism, an unknown state or event, a bad file."""

    title = "Invalid discrete-event model"


class EventRefused(DESError):
    """An event the supervisor does not enable at its current state (not in the control pattern ψ(x))."""

    title = "Event refused by the supervisor"

    def __init__(self, detail: str, *, event: str, state: str, enabled: frozenset[str]) -> None:
        super().__init__(detail)
        self.event = event
        self.state = state
        self.enabled = enabled


def _as_i32(a: Any) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(a, dtype=np.int32).reshape(-1))


@dataclass(eq=False)
class Automaton:
    """A deterministic finite automaton over integer ids (eq. of section 2.2: G = {Q, Σ, δ, Q0, Qm}).

    Build it with :meth:`from_transitions` (names) or :meth:`from_arrays` (ids); both validate
    determinism. Instances are treated as immutable: operations return new automata.
    """

    name: str
    events: tuple[str, ...]
    controllable: np.ndarray  # bool, one per event
    n_states: int
    initial: int | None
    marked: np.ndarray  # bool, one per state
    src: np.ndarray  # int32, sorted by (src, ev)
    ev: np.ndarray
    dst: np.ndarray
    _state_names: Sequence[str] | None = field(default=None, repr=False)
    _namer: Callable[[int], str] | None = field(default=None, repr=False)
    _cache: dict[str, Any] = field(default_factory=dict, repr=False)
    #: False for a plain libFAUDES ``Generator`` file without ``+C+`` flags: its events then take their
    #: controllability from the automata it is composed with (the plant).
    controllability_given: bool = field(default=True, repr=False)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_arrays(
        cls,
        name: str,
        events: Sequence[str],
        controllable: Sequence[bool] | np.ndarray,
        n_states: int,
        initial: int | None,
        marked: Sequence[bool] | np.ndarray,
        src: Any,
        ev: Any,
        dst: Any,
        *,
        state_names: Sequence[str] | None = None,
        namer: Callable[[int], str] | None = None,
        sorted_unique: bool = False,
    ) -> Automaton:
        """Build from id arrays. Rejects nondeterminism (two targets for one (state, event))."""
        events = tuple(events)
        n_ev = len(events)
        ctrl = np.asarray(controllable, dtype=bool).reshape(-1)
        if ctrl.shape[0] != n_ev:
            raise DESError(f"automaton {name!r}: {n_ev} events but {ctrl.shape[0]} controllability flags")
        mk = np.asarray(marked, dtype=bool).reshape(-1)
        if mk.shape[0] != n_states:
            raise DESError(f"automaton {name!r}: {n_states} states but {mk.shape[0]} marker flags")
        if n_states == 0:
            initial = None
        elif initial is not None and not 0 <= initial < n_states:
            raise DESError(f"automaton {name!r}: initial state id {initial} out of range")
        s, e, d = _as_i32(src), _as_i32(ev), _as_i32(dst)
        if not (s.shape == e.shape == d.shape):
            raise DESError(f"automaton {name!r}: transition arrays differ in length")
        if s.size:
            if s.min() < 0 or s.max() >= n_states or d.min() < 0 or d.max() >= n_states:
                raise DESError(f"automaton {name!r}: transition refers to a state id out of range")
            if e.min() < 0 or e.max() >= n_ev:
                raise DESError(f"automaton {name!r}: transition refers to an event id out of range")
        if not sorted_unique and s.size:
            key = s.astype(np.int64) * max(n_ev, 1) + e
            order = np.argsort(key, kind="stable")
            key, s, e, d = key[order], s[order], e[order], d[order]
            same = key[1:] == key[:-1]
            if same.any():
                dup_t = d[1:] != d[:-1]
                clash = np.flatnonzero(same & dup_t)
                if clash.size:
                    i = int(clash[0])
                    names = state_names
                    qn = names[int(s[i])] if names is not None else (namer(int(s[i])) if namer else str(int(s[i])))
                    raise DESError(
                        f"automaton {name!r} is nondeterministic: state {qn!r} has two transitions "
                        f"on event {events[int(e[i])]!r}"
                    )
                keep = np.concatenate(([True], ~same))
                s, e, d = s[keep], e[keep], d[keep]
        if state_names is not None and len(state_names) != n_states:
            raise DESError(f"automaton {name!r}: {n_states} states but {len(state_names)} state names")
        return cls(name, events, ctrl, int(n_states), initial, mk, s, e, d, state_names, namer)

    @classmethod
    def from_transitions(
        cls,
        name: str,
        events: Mapping[str, bool],
        states: Sequence[str],
        initial: str | None,
        marked: Iterable[str],
        transitions: Iterable[tuple[str, str, str] | Sequence[str]],
    ) -> Automaton:
        """Build from names: ``events`` maps each event name to ``True`` if controllable.

        Errors name the offending state or event (unknown, duplicate, nondeterministic).
        """
        ev_names = list(events)
        ev_id = {n: i for i, n in enumerate(ev_names)}
        st_names = [str(s) for s in states]
        st_id: dict[str, int] = {}
        for i, s in enumerate(st_names):
            if s in st_id:
                raise DESError(f"automaton {name!r}: state {s!r} is declared twice")
            st_id[s] = i

        def sid(s: object, where: str) -> int:
            try:
                return st_id[str(s)]
            except KeyError:
                raise DESError(f"automaton {name!r}: unknown state {s!r} in {where}") from None

        init = None if initial is None else sid(initial, "the initial state")
        mk = np.zeros(len(st_names), dtype=bool)
        for m in marked:
            mk[sid(m, "the marked states")] = True
        src: list[int] = []
        evs: list[int] = []
        dst: list[int] = []
        for t in transitions:
            if len(t) != 3:
                raise DESError(f"automaton {name!r}: transition {list(t)!r} is not [source, event, target]")
            a, e, b = t
            src.append(sid(a, f"transition {a!r} --{e}--> {b!r}"))
            try:
                evs.append(ev_id[str(e)])
            except KeyError:
                raise DESError(f"automaton {name!r}: unknown event {e!r} in transition {a!r} --{e}--> {b!r}") from None
            dst.append(sid(b, f"transition {a!r} --{e}--> {b!r}"))
        ctrl = [bool(events[n]) for n in ev_names]
        return cls.from_arrays(name, ev_names, ctrl, len(st_names), init, mk, src, evs, dst, state_names=st_names)

    @classmethod
    def empty(cls, name: str, events: Sequence[str] = (), controllable: Sequence[bool] | np.ndarray = ()) -> Automaton:
        """The automaton with no states (L = Lm = ∅) over the given alphabet."""
        z = np.zeros(0, dtype=np.int32)
        return cls(name, tuple(events), np.asarray(controllable, dtype=bool), 0, None, np.zeros(0, bool), z, z, z, ())

    # ------------------------------------------------------------------ JSON
    @classmethod
    def from_json(cls, data: Mapping[str, Any] | str) -> Automaton:
        """Read the DES JSON interchange format (DESIGN.md)."""
        if isinstance(data, str):
            try:
                data = json.loads(data)
            except json.JSONDecodeError as exc:
                raise DESError(f"malformed DES JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
        if not isinstance(data, Mapping):
            raise DESError("malformed DES JSON: the top level must be an object")
        name = str(data.get("name", "G"))
        for key in ("events", "states", "transitions"):
            if not isinstance(data.get(key, []), list):
                raise DESError(f"malformed DES JSON {name!r}: {key!r} must be a list")
        events: dict[str, bool] = {}
        for item in data.get("events", []):
            if isinstance(item, str):
                ename, c = item, True
            elif isinstance(item, Mapping) and "name" in item:
                ename, c = str(item["name"]), item.get("controllable", True)
                if not isinstance(c, bool):
                    raise DESError(f"malformed DES JSON {name!r}: event {ename!r} has a non-boolean 'controllable'")
            else:
                raise DESError(f"malformed DES JSON {name!r}: event entry {item!r} has no 'name'")
            if ename in events and events[ename] != c:
                raise DESError(f"automaton {name!r}: event {ename!r} is declared both controllable and uncontrollable")
            events[ename] = c
        states = data.get("states", [])
        if any(not isinstance(s, str | int) for s in states):
            raise DESError(f"malformed DES JSON {name!r}: state names must be strings")
        initial = data.get("initial")
        marked = data.get("marked", [])
        if not isinstance(marked, list):
            raise DESError(f"malformed DES JSON {name!r}: 'marked' must be a list")
        if initial is None and states:
            raise DESError(f"automaton {name!r}: 'initial' is null but the automaton has states")
        return cls.from_transitions(
            name, events, [str(s) for s in states], initial, marked, data.get("transitions", [])
        )

    def unique_state_names(self) -> Sequence[str]:
        """State names for writers: the names, with ``#id`` appended where two would coincide
        (possible when composed names of components that themselves contain ``|`` collide)."""
        names = self.states
        if len(set(names)) == len(names):
            return names
        seen: dict[str, int] = {}
        for n in names:
            seen[n] = seen.get(n, 0) + 1
        return [f"{n}#{i}" if seen[n] > 1 else n for i, n in enumerate(names)]

    def to_json(self) -> dict[str, Any]:
        """Write the DES JSON interchange format (plain dict, ready for ``json.dumps``)."""
        names = self.unique_state_names()
        return {
            "name": self.name,
            "events": [
                {"name": e, "controllable": bool(c)} for e, c in zip(self.events, self.controllable, strict=True)
            ],
            "states": list(names),
            "initial": None if self.initial is None else names[self.initial],
            "marked": [names[i] for i in np.flatnonzero(self.marked)],
            "transitions": [
                [names[a], self.events[e], names[b]]
                for a, e, b in zip(self.src.tolist(), self.ev.tolist(), self.dst.tolist(), strict=True)
            ],
        }

    def dumps(self) -> str:
        return json.dumps(self.to_json(), indent=1)

    # ------------------------------------------------------------------ names and ids
    @property
    def states(self) -> Sequence[str]:
        """State names, index = state id (generated on first use for composed automata)."""
        if self._state_names is None:
            namer = self._namer or (lambda i: f"q{i}")
            self._state_names = [namer(i) for i in range(self.n_states)]
        return self._state_names

    def state_name(self, q: int) -> str:
        if self._state_names is not None:
            return self._state_names[q]
        return self._namer(q) if self._namer else f"q{q}"

    def state_id(self, name: str) -> int:
        return self._name_id("state", self.states, name)

    def event_id(self, name: str) -> int:
        return self._name_id("event", self.events, name)

    def _name_id(self, kind: str, names: Sequence[str], name: str) -> int:
        """Id of a state or event name, through a name -> id map built once per automaton."""
        ids = self._cache.get(f"{kind}_ids")
        if ids is None:
            ids = self._cache[f"{kind}_ids"] = {n: i for i, n in enumerate(names)}
        try:
            return ids[name]
        except KeyError:
            raise DESError(f"automaton {self.name!r} has no {kind} {name!r}") from None

    def has_event(self, name: str) -> bool:
        try:
            self.event_id(name)
        except DESError:
            return False
        return True

    @property
    def n_events(self) -> int:
        return len(self.events)

    @property
    def n_transitions(self) -> int:
        return int(self.src.shape[0])

    @property
    def controllable_events(self) -> frozenset[str]:
        return frozenset(e for e, c in zip(self.events, self.controllable, strict=True) if c)

    @property
    def uncontrollable_events(self) -> frozenset[str]:
        return frozenset(e for e, c in zip(self.events, self.controllable, strict=True) if not c)

    @property
    def marked_states(self) -> list[str]:
        return [self.state_name(int(i)) for i in np.flatnonzero(self.marked)]

    # ------------------------------------------------------------------ transition structure
    @property
    def out_ptr(self) -> np.ndarray:
        """CSR row pointer by source: transitions of state q are ``out_ptr[q]:out_ptr[q+1]``."""
        p = self._cache.get("out_ptr")
        if p is None:
            p = np.zeros(self.n_states + 1, dtype=np.int64)
            if self.n_states:
                np.cumsum(np.bincount(self.src, minlength=self.n_states), out=p[1:])
            self._cache["out_ptr"] = p
        return p

    def in_csr(self) -> tuple[np.ndarray, np.ndarray]:
        """CSR by target: ``(ptr, order)``; transitions entering q are ``order[ptr[q]:ptr[q+1]]``."""
        c = self._cache.get("in_csr")
        if c is None:
            order = np.argsort(self.dst, kind="stable").astype(np.int64)
            ptr = np.zeros(self.n_states + 1, dtype=np.int64)
            if self.n_states:
                np.cumsum(np.bincount(self.dst, minlength=self.n_states), out=ptr[1:])
            c = self._cache["in_csr"] = (ptr, order)
        return c

    def keys(self) -> np.ndarray:
        """Sorted int64 keys ``src * |Σ| + ev`` of the transitions (for vectorised δ look-ups)."""
        k = self._cache.get("keys")
        if k is None:
            k = self._cache["keys"] = self.src.astype(np.int64) * max(self.n_events, 1) + self.ev
        return k

    def dense_table(self) -> np.ndarray:
        """δ as an ``(n_states, n_events)`` int32 table, -1 where undefined (for small automata)."""
        t = self._cache.get("dense")
        if t is None:
            t = np.full((self.n_states, self.n_events), -1, dtype=np.int32)
            t[self.src, self.ev] = self.dst
            self._cache["dense"] = t
        return t

    def delta_many(self, qs: np.ndarray, e: int | np.ndarray) -> np.ndarray:
        """Vectorised δ(q, e) for arrays of states (and events); -1 where undefined."""
        qs = np.asarray(qs, dtype=np.int64)
        if self.n_states * max(self.n_events, 1) <= 4_000_000:
            return self.dense_table()[qs, e].astype(np.int64)
        keys = self.keys()
        want = qs * max(self.n_events, 1) + e
        pos = np.searchsorted(keys, want)
        pos_c = np.minimum(pos, max(keys.shape[0] - 1, 0))
        hit = (keys.shape[0] > 0) & (keys[pos_c] == want) if keys.shape[0] else np.zeros(want.shape, bool)
        out = np.full(want.shape, -1, dtype=np.int64)
        out[hit] = self.dst[pos_c[hit]]
        return out

    def delta(self, q: int, event: str | int) -> int | None:
        """δ(q, σ), or None when undefined."""
        e = self.event_id(event) if isinstance(event, str) else int(event)
        lo, hi = self.out_ptr[q], self.out_ptr[q + 1]
        evs = self.ev[lo:hi]
        i = int(np.searchsorted(evs, e))
        if i < evs.shape[0] and evs[i] == e:
            return int(self.dst[lo + i])
        return None

    def active_events(self, q: int) -> list[int]:
        """Event ids defined at state q (Γ(q)), ascending."""
        return self.ev[self.out_ptr[q] : self.out_ptr[q + 1]].tolist()

    # ------------------------------------------------------------------ derived automata
    def subautomaton(self, keep: np.ndarray, *, name: str | None = None) -> Automaton:
        """Restriction to the states where ``keep`` is True (transitions among them only)."""
        keep = np.asarray(keep, dtype=bool)
        new_id = np.full(self.n_states, -1, dtype=np.int64)
        idx = np.flatnonzero(keep)
        new_id[idx] = np.arange(idx.shape[0])
        if self.initial is None or not keep[self.initial]:
            return Automaton.empty(name or self.name, self.events, self.controllable)
        t = keep[self.src] & keep[self.dst]
        names = None
        namer = None
        if self._state_names is not None:
            old = self._state_names
            names = [old[i] for i in idx.tolist()]
        elif self._namer is not None:
            old_namer = self._namer
            namer = lambda i: old_namer(int(idx[i]))  # noqa: E731
        return Automaton(
            name or self.name,
            self.events,
            self.controllable,
            int(idx.shape[0]),
            int(new_id[self.initial]),
            self.marked[idx],
            new_id[self.src[t]].astype(np.int32),
            self.ev[t],
            new_id[self.dst[t]].astype(np.int32),
            names,
            namer,
            controllability_given=self.controllability_given,
        )

    def with_state_names(self, names: Sequence[str]) -> Automaton:
        """The same automaton with new (unique) state names."""
        names = list(names)
        if len(names) != self.n_states or len(set(names)) != len(names):
            raise DESError(f"automaton {self.name!r}: need {self.n_states} unique state names")
        return replace(self, _state_names=names, _namer=None, _cache={})

    def renamed(self, name: str) -> Automaton:
        return replace(self, name=name, _cache={})

    def with_alphabet(self, events: Sequence[str], controllable: Sequence[bool] | np.ndarray) -> Automaton:
        """The same transition structure over a larger alphabet (event ids remapped; no self-loops added)."""
        events = tuple(events)
        pos = {e: i for i, e in enumerate(events)}
        ctrl = np.asarray(controllable, dtype=bool)
        remap = np.empty(self.n_events, dtype=np.int32)
        for i, e in enumerate(self.events):
            if e not in pos:
                raise DESError(f"automaton {self.name!r}: event {e!r} is missing from the new alphabet")
            j = pos[e]
            if bool(ctrl[j]) != bool(self.controllable[i]):
                raise DESError(f"event {e!r} is declared both controllable and uncontrollable")
            remap[i] = j
        return Automaton.from_arrays(
            self.name,
            events,
            ctrl,
            self.n_states,
            self.initial,
            self.marked,
            self.src,
            remap[self.ev] if self.n_events else self.ev,
            self.dst,
            state_names=self._state_names,
            namer=self._namer,
        )

    def __repr__(self) -> str:
        return (
            f"Automaton({self.name!r}, states={self.n_states}, events={self.n_events}, "
            f"transitions={self.n_transitions}, marked={int(self.marked.sum())})"
        )
