"""``sketchbot des synth | check | dot``: thin commands over :mod:`app.des` (issue 3)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

from app.cli._app import cli, guarded
from app.des import (
    Automaton,
    DESError,
    check_nonblocking,
    check_stability,
    is_controllable,
    monolithic_supcon,
    parallel,
)
from app.des.io import PLANT, SPEC, load, save, to_dot

des = typer.Typer(help="Discrete-event supervisory control: synthesis, checks, Graphviz.", no_args_is_help=True)
cli.add_typer(des, name="des")


def _size(g: Automaton) -> str:
    return f"{g.n_states} states, {g.n_transitions} transitions, {g.n_events} events"


def _compose(auts: list[Automaton], what: str) -> Automaton:
    if not auts:
        raise DESError(f"no {what} given")
    return auts[0] if len(auts) == 1 else parallel(auts, name=what)


@des.command("synth")
@guarded
def synth(
    files: Annotated[
        list[Path] | None, typer.Argument(help="Supremica XML files (each automaton's type from the file)")
    ] = None,
    plant: Annotated[list[Path] | None, typer.Option("--plant", help="plant model file (.json, .gen, .xml)")] = None,
    spec: Annotated[list[Path] | None, typer.Option("--spec", help="specification model file")] = None,
    out: Annotated[Path, typer.Option("--out", help="supervisor output (.json or .gen)")] = ...,  # type: ignore[assignment]
) -> None:
    """Compose the plants, compose the specifications, synthesise SupCon (supremal controllable nonblocking)."""
    plants: list[Automaton] = []
    specs: list[Automaton] = []
    for f in files or []:
        if f.suffix.lower() != ".xml":
            raise DESError(f"{f}: a positional model file must be Supremica XML; pass .json/.gen with --plant/--spec")
        for g, kind in load(f):
            if kind == PLANT:
                plants.append(g)
            elif kind == SPEC:
                specs.append(g)
    plants += [g for f in plant or [] for g, _ in load(f)]
    specs += [g for f in spec or [] for g, _ in load(f)]
    if out.suffix.lower() not in (".json", ".gen"):
        raise DESError(f"{out}: --out must end in .json or .gen")
    g, k, s = monolithic_supcon(plants, specs, name=out.stem)
    typer.echo(f"plant: {_size(g)}")
    typer.echo(f"specification: {_size(k)}")
    typer.echo(
        f"supervisor: {_size(s)}" + ("  (empty: no controllable nonblocking behaviour)" if s.n_states == 0 else "")
    )
    save(s, out)
    typer.echo(f"wrote {out}")


@des.command("check")
@guarded
def check(
    plant: Annotated[list[Path], typer.Option("--plant", help="plant model file(s)")],
    sup: Annotated[Path, typer.Option("--sup", help="supervisor model file")],
) -> None:
    """Is the supervisor controllable w.r.t. the plant? Is the closed loop nonblocking? Stable (eq. 2.1-2.2)?"""
    g = _compose([a for f in plant for a, _ in load(f)], "plant")
    s = _compose([a for a, _ in load(sup)], "supervisor")
    c = is_controllable(g, s)
    if c:
        typer.echo("controllable: yes")
    else:
        trace = " ".join(c.trace) or "(empty string)"
        typer.echo(
            f"controllable: no (plant state {c.plant_state!r}, supervisor state {c.spec_state!r} disables "
            f"uncontrollable {c.event!r}; reached by {trace})"
        )
    loop = parallel([g, s], name="closed_loop")
    nb = check_nonblocking(loop, limit=5)
    if nb:
        typer.echo("nonblocking: yes")
    else:
        typer.echo(f"nonblocking: no (deadlocks: {nb.deadlocks or 'none'}; livelocks: {nb.livelocks or 'none'})")
    st = check_stability(loop, limit=5)
    if st:
        typer.echo("stable: yes (V finite on every reachable state; the V-decreasing policy converges to Qm)")
    else:
        parts = []
        if st.infinite_v:
            parts.append(f"V infinite at {st.infinite_v}")
        if st.stuck:
            parts.append(f"stuck at {st.stuck}")
        if st.cycle:
            parts.append(f"cycle outside Qm {st.cycle}")
        typer.echo(f"stable: no ({'; '.join(parts)})")
    typer.echo(f"closed loop: {_size(loop)}")


@des.command("dot")
@guarded
def dot(
    file: Annotated[Path, typer.Argument(help="model file (.json, .gen, .xml)")],
    out: Annotated[Path | None, typer.Option("--out", help="write here instead of stdout")] = None,
) -> None:
    """Graphviz DOT of every automaton in FILE."""
    text = "".join(to_dot(g) for g, _ in load(file))
    if out is None:
        sys.stdout.write(text)
    else:
        out.write_text(text, encoding="utf-8")
