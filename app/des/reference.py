"""Bridge to libFAUDES (the ``faudes`` package, a dev dependency) for differential tests and benchmarks.

Only imported on demand; the production code never needs it.
"""

from __future__ import annotations

from typing import Any

from app.des.automaton import Automaton
from app.des.io import read_gen, write_gen


def _faudes() -> Any:
    import faudes  # noqa: PLC0415 - optional dependency

    return faudes


def to_faudes(g: Automaton) -> Any:
    """A ``faudes.System`` with the same alphabet (controllability), states, transitions and markings."""
    f = _faudes()
    s = f.System()
    s.FromString(write_gen(g))
    return s


def from_faudes(s: Any, *, name: str | None = None) -> Automaton:
    """Back from a ``faudes.System``/``Generator`` (through its generator text)."""
    g = read_gen(s.ToString(), source="<faudes>")
    return g.renamed(name) if name else g


def faudes_supcon(plants: list[Automaton], specs: list[Automaton]) -> tuple[Any, Any, Any]:
    """libFAUDES' monolithic synthesis: (plant = ∥ plants, spec = ∥ specs, SupCon(plant, spec))."""
    gp = [to_faudes(p) for p in plants]
    gs = [to_faudes(s) for s in specs]
    return faudes_supcon_systems(gp, gs)


def faudes_supcon_systems(gp: list[Any], gs: list[Any]) -> tuple[Any, Any, Any]:
    f = _faudes()

    def compose(xs: list[Any]) -> Any:
        acc = xs[0]
        for x in xs[1:]:
            r = f.System()
            f.Parallel(acc, x, r)
            acc = r
        return acc

    plant, spec = compose(gp), compose(gs)
    sup = f.System()
    f.SupCon(plant, spec, sup)
    return plant, spec, sup
