"""Differential tests against libFAUDES (the field's reference implementation, ``faudes`` on PyPI)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.des import (
    Automaton,
    is_controllable,
    is_nonblocking,
    language_equal,
    parallel,
    product,
    supcon,
    trim,
)
from app.des.io import PLANT, SPEC, load
from app.des.reference import from_faudes, to_faudes
from tests.conftest import require_tool

faudes = require_tool("faudes")  # skipped on a developer's machine without it; under CI=true a failure


def random_automaton(
    rng: np.random.Generator, name: str, events: list[str], ctrl: list[bool], n: int, density: float, p_marked: float
) -> Automaton:
    src, ev, dst = [], [], []
    for q in range(n):
        for e in range(len(events)):
            if rng.random() < density:
                src.append(q)
                ev.append(e)
                dst.append(int(rng.integers(0, n)))
    marked = rng.random(n) < p_marked
    if not marked.any():
        marked[int(rng.integers(0, n))] = True
    return Automaton.from_arrays(
        name, events, ctrl, n, 0, marked, src, ev, dst, state_names=[f"{name}{i}" for i in range(n)]
    )


def random_pair(seed: int, n_plant: int, n_spec: int, n_events: int) -> tuple[Automaton, Automaton]:
    rng = np.random.default_rng(seed)
    events = [f"e{i}" for i in range(n_events)]
    ctrl = [bool(c) for c in rng.random(n_events) < 0.7]
    plant = random_automaton(rng, "p", events, ctrl, n_plant, 0.6, 0.5)
    keep = rng.random(n_events) < 0.75
    keep[int(rng.integers(0, n_events))] = True
    sev = [e for e, k in zip(events, keep, strict=True) if k]
    sctrl = [c for c, k in zip(ctrl, keep, strict=True) if k]
    spec = random_automaton(rng, "k", sev, sctrl, n_spec, 0.9, 0.6)
    return plant, spec


def faudes_spec(spec: Automaton, plant_f) -> object:  # noqa: ANN001
    k = to_faudes(spec)
    faudes.InvProject(k, plant_f.Alphabet())  # our alphabet convention: self-loop the missing events
    return k


pairs = st.tuples(st.integers(0, 2**32 - 1), st.integers(1, 10), st.integers(1, 5), st.integers(2, 5))


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(pairs)
def test_supcon_matches_libfaudes(args: tuple[int, int, int, int]) -> None:
    plant, spec = random_pair(*args)
    ours = supcon(plant, spec)
    pf = to_faudes(plant)
    ref = faudes.System()
    faudes.SupCon(pf, faudes_spec(spec, pf), ref)
    theirs = from_faudes(ref)
    assert language_equal(ours, theirs)
    assert ours.n_states == ref.Size() and ours.n_transitions == ref.TransRelSize()
    if ours.n_states:
        assert is_controllable(plant, ours).controllable and is_nonblocking(ours)


@settings(max_examples=200, deadline=None)
@given(pairs)
def test_parallel_product_controllability_trim_match_libfaudes(args: tuple[int, int, int, int]) -> None:
    plant, spec = random_pair(*args)
    pf, kf = to_faudes(plant), to_faudes(spec)
    par = faudes.Generator()
    faudes.Parallel(pf, kf, par)
    ours_par = parallel([plant, spec])
    assert language_equal(ours_par, from_faudes(par))
    assert ours_par.n_states == par.Size() and ours_par.n_transitions == par.TransRelSize()
    prod = faudes.Generator()
    faudes.Product(pf, kf, prod)
    assert language_equal(product([plant, spec]), from_faudes(prod))
    assert is_controllable(plant, spec).controllable == bool(faudes.IsControllable(pf, faudes_spec(spec, pf)))
    tr = faudes.Generator(pf)
    tr.Trim()
    assert language_equal(trim(plant), from_faudes(tr))
    assert is_nonblocking(plant) == bool(faudes.IsNonblocking(pf))
    assert language_equal(plant, spec) == bool(faudes.LanguageEquality(pf, kf) and _closed_equal(pf, kf))


def _closed_equal(a, b) -> bool:  # noqa: ANN001
    """L(A) = L(B) in libFAUDES: mark every state, then compare marked languages."""
    ca, cb = faudes.Generator(a), faudes.Generator(b)
    faudes.MarkAllStates(ca)
    faudes.MarkAllStates(cb)
    return bool(faudes.LanguageEquality(ca, cb))


def test_random_specs_are_dense_enough() -> None:
    """Most random problems must have a non-empty supervisor, or the differential test proves little."""
    rng = np.random.default_rng(7)
    sizes = [
        supcon(*random_pair(seed, int(rng.integers(1, 11)), int(rng.integers(1, 6)), int(rng.integers(2, 6)))).n_states
        for seed in range(300)
    ]
    assert sum(n > 0 for n in sizes) >= 180, sizes


INSTANCES = [f"{f}-{n}-{k}" for f in ("TL", "DP", "CM") for n in (1, 2, 3) for k in (1, 2, 3)]


def _reference_supcon(plants: list[Automaton], specs: list[Automaton]):  # noqa: ANN202
    def compose(xs):  # noqa: ANN001, ANN202
        acc = to_faudes(xs[0])
        for x in xs[1:]:
            r = faudes.System()
            faudes.Parallel(acc, to_faudes(x), r)
            acc = r
        return acc

    p, k = compose(plants), compose(specs)
    faudes.InvProject(k, p.Alphabet())
    s = faudes.System()
    faudes.SupCon(p, k, s)
    return p, s


@pytest.mark.parametrize("inst", [pytest.param(i, marks=pytest.mark.slow) if i == "CM-3-3" else i for i in INSTANCES])
def test_benchmark_instances_match_libfaudes(inst: str, des_data: Path) -> None:
    auts = load(des_data / "supremica" / f"{inst}.xml")
    plants = [g for g, k in auts if k == PLANT]
    specs = [g for g, k in auts if k == SPEC]
    plant, spec = parallel(plants), parallel(specs)
    ours = supcon(plant, spec)
    p_ref, s_ref = _reference_supcon(plants, specs)
    assert (plant.n_states, plant.n_transitions) == (p_ref.Size(), p_ref.TransRelSize())
    assert (ours.n_states, ours.n_transitions) == (s_ref.Size(), s_ref.TransRelSize())
    assert language_equal(ours, from_faudes(s_ref))


@pytest.mark.parametrize("i", [1, 2, 3])
def test_libfaudes_tutorial_instances(i: int, des_data: Path) -> None:
    plant = load(des_data / "libfaudes" / f"wplant{i}.gen")[0][0]
    spec = load(des_data / "libfaudes" / f"wspec{i}.gen")[0][0]
    pf = faudes.System()
    pf.Read(str(des_data / "libfaudes" / f"wplant{i}.gen"))
    kf = faudes.Generator()
    kf.Read(str(des_data / "libfaudes" / f"wspec{i}.gen"))
    faudes.InvProject(kf, pf.Alphabet())
    ref = faudes.System()
    faudes.SupCon(pf, kf, ref)
    ours = supcon(plant, spec)
    assert language_equal(ours, from_faudes(ref))
    assert ours.n_states == ref.Size()


def test_tl_3_3_sizes(des_data: Path) -> None:
    auts = load(des_data / "supremica" / "TL-3-3.xml")
    plant = parallel([g for g, k in auts if k == PLANT])
    assert (plant.n_states, plant.n_transitions) == (23996, 118782)


@pytest.mark.parametrize(("small_frontier", "mask_bits"), [(0, 62), (0, 0), (10**9, 62)])
def test_every_composition_path_matches_libfaudes(small_frontier: int, mask_bits: int, monkeypatch) -> None:  # noqa: ANN001
    """The BFS has a loop path (narrow levels), a bitmask path and a plain vectorised path: force each."""
    from app.des import ops

    monkeypatch.setattr(ops, "_SMALL_FRONTIER", small_frontier)
    monkeypatch.setattr(ops, "_MASK_BITS", mask_bits)
    for seed in range(60):
        plant, spec = random_pair(seed, 3 + seed % 8, 1 + seed % 5, 2 + seed % 4)
        pf = to_faudes(plant)
        ref = faudes.System()
        faudes.SupCon(pf, faudes_spec(spec, pf), ref)
        assert language_equal(supcon(plant, spec), from_faudes(ref)), seed
        par = faudes.Generator()
        faudes.Parallel(pf, to_faudes(spec), par)
        ours = parallel([plant, spec])
        assert ours.n_transitions == par.TransRelSize() and language_equal(ours, from_faudes(par)), seed


def test_deep_chain_composes() -> None:
    n = 5000
    src = np.arange(n - 1)
    chain = Automaton.from_arrays(
        "chain", ["a", "u"], [True, False], n, 0, np.r_[np.zeros(n - 1, bool), True], src, np.zeros(n - 1, int), src + 1
    )
    loop = Automaton.from_arrays("loop", ["a"], [True], 2, 0, [True, True], [0, 1], [0, 0], [1, 0])
    p = parallel([chain, loop])
    assert p.n_states == n and p.n_transitions == n - 1
    s = supcon(chain, loop)
    assert s.n_states == n and language_equal(s, p)
