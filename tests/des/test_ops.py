from __future__ import annotations

import pytest

from app.des import (
    Automaton,
    DESError,
    accessible,
    check_nonblocking,
    coaccessible,
    is_controllable,
    is_nonblocking,
    language_equal,
    language_included,
    parallel,
    product,
    supcon,
    trim,
)


def A(name, events, states, init, marked, trans) -> Automaton:  # noqa: N802, ANN001
    return Automaton.from_transitions(name, events, states, init, marked, trans)


def blocking_example() -> Automaton:
    # 0 -a-> 1 (marked); 0 -b-> 2 (deadlock); 0 -c-> 3 <-> 4 (livelock); 5 unreachable
    return A(
        "B",
        {"a": True, "b": True, "c": True, "d": True},
        ["0", "1", "2", "3", "4", "5"],
        "0",
        ["1", "5"],
        [("0", "a", "1"), ("0", "b", "2"), ("0", "c", "3"), ("3", "d", "4"), ("4", "d", "3"), ("5", "a", "0")],
    )


def test_accessible_coaccessible_trim() -> None:
    g = blocking_example()
    assert list(accessible(g).states) == ["0", "1", "2", "3", "4"]
    assert set(coaccessible(g).states) == {"0", "1", "5"}
    t = trim(g)
    assert list(t.states) == ["0", "1"] and t.n_transitions == 1
    assert is_nonblocking(t)


def test_nonblocking_classifies_deadlock_and_livelock() -> None:
    r = check_nonblocking(blocking_example())
    assert not r.nonblocking
    assert r.deadlocks == ["2"]
    assert r.livelocks == ["3", "4"]


def test_parallel_synchronises_shared_events_only() -> None:
    g1 = A("G1", {"a": True, "s": True}, ["0", "1"], "0", ["0"], [("0", "a", "1"), ("1", "s", "0")])
    g2 = A("G2", {"b": True, "s": True}, ["0", "1"], "0", ["1"], [("0", "b", "1"), ("1", "s", "0")])
    p = parallel([g1, g2])
    assert p.events == ("a", "s", "b")
    assert set(p.states) == {"0|0", "1|0", "0|1", "1|1"}
    # s only when both are in state 1
    assert p.delta(p.state_id("1|1"), "s") == p.state_id("0|0")
    assert p.delta(p.state_id("1|0"), "s") is None
    assert p.marked_states == ["0|1"]
    assert p.n_transitions == 5


def test_product_keeps_common_events() -> None:
    g1 = A("G1", {"a": True, "b": True}, ["0"], "0", ["0"], [("0", "a", "0"), ("0", "b", "0")])
    g2 = A("G2", {"a": True, "c": True}, ["0", "1"], "0", ["1"], [("0", "a", "1"), ("0", "c", "0")])
    p = product([g1, g2])
    assert p.events == ("a",)
    assert p.n_states == 2 and p.n_transitions == 1 and p.marked_states == ["0|1"]


def test_controllability_counterexample() -> None:
    plant = A(
        "P", {"c": True, "u": False}, ["0", "1", "2"], "0", ["2"], [("0", "c", "1"), ("1", "u", "2"), ("1", "c", "2")]
    )
    spec = A("K", {"c": True, "u": False}, ["s0", "s1", "s2"], "s0", ["s2"], [("s0", "c", "s1"), ("s1", "c", "s2")])
    r = is_controllable(plant, spec)
    assert not r.controllable
    assert (r.plant_state, r.spec_state, r.event, r.trace) == ("1", "s1", "u", ["c"])
    # SupCon must then refuse the first c: only the empty behaviour remains, and 0 is not marked
    s = supcon(plant, spec)
    assert s.n_states == 0 and s.initial is None
    ok = A("K2", {"c": True, "u": False}, ["s0", "s1", "s2"], "s0", ["s2"], [("s0", "c", "s1"), ("s1", "u", "s2")])
    assert is_controllable(plant, ok).controllable


def test_supcon_fixpoint_iterates() -> None:
    # removing a blocking state makes an earlier state uncontrollable, which removes more
    plant = A(
        "P",
        {"a": True, "b": True, "u": False},
        ["0", "1", "2", "3", "4"],
        "0",
        ["3"],
        [("0", "a", "1"), ("0", "b", "4"), ("1", "u", "2"), ("1", "b", "3"), ("2", "a", "2"), ("4", "a", "3")],
    )
    spec = A(
        "K", {"a": True, "b": True, "u": False}, ["k"], "k", ["k"], [("k", "a", "k"), ("k", "b", "k"), ("k", "u", "k")]
    )
    s = supcon(plant, spec)
    # 2 is a livelock -> removed; 1 reaches it by u -> removed; 0 keeps b -> 4 -a-> 3
    assert sorted(n.split("|")[0] for n in s.states) == ["0", "3", "4"]
    assert is_controllable(plant, s).controllable and is_nonblocking(s)


def test_spec_alphabet_convention() -> None:
    plant = A("P", {"a": True, "b": True}, ["0"], "0", ["0"], [("0", "a", "0"), ("0", "b", "0")])
    spec_sub = A("K", {"a": True}, ["0", "1"], "0", ["0"], [("0", "a", "1"), ("1", "a", "0")])
    s = supcon(plant, spec_sub)  # b is self-looped in K (inverse projection)
    assert s.n_states == 2 and s.delta(0, "b") == 0 and s.delta(1, "b") == 1
    extra = A("K", {"a": True, "z": True}, ["0"], "0", ["0"], [("0", "a", "0")])
    with pytest.raises(DESError, match="event 'z' of specification 'K' is not in the alphabet of plant 'P'"):
        supcon(plant, extra)
    conflict = A("K", {"a": False}, ["0"], "0", ["0"], [("0", "a", "0")])
    with pytest.raises(DESError, match="event 'a' is declared both controllable and uncontrollable"):
        supcon(plant, conflict)


def test_language_inclusion_and_equality() -> None:
    loop = A("L", {"a": True}, ["0"], "0", ["0"], [("0", "a", "0")])
    unrolled = A("U", {"a": True}, ["0", "1"], "0", ["0", "1"], [("0", "a", "1"), ("1", "a", "0")])
    half = A("H", {"a": True}, ["0", "1"], "0", ["0"], [("0", "a", "1"), ("1", "a", "0")])
    once = A("O", {"a": True}, ["0", "1"], "0", ["1"], [("0", "a", "1")])
    assert language_equal(loop, unrolled)
    assert language_included(half, loop) and not language_included(loop, half)
    assert language_equal(half, loop, marked=False)
    assert language_included(once, loop) and not language_included(loop, once)
    empty = Automaton.empty("E", ["a"], [True])
    assert language_included(empty, once) and not language_included(once, empty)
    assert language_equal(empty, Automaton.empty("E2"))
