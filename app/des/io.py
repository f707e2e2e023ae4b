"""Reading and writing automata: our DES JSON, Supremica Automata XML, libFAUDES ``.gen``, Graphviz DOT.

Readers validate up front and raise :class:`~app.des.automaton.DESError` with a one-line message that
names the file and the offending state or event. Writers produce text; :func:`save` picks the format
from the file extension (``.json``, ``.gen``, ``.dot``).

Supremica: each ``<Automaton>`` carries its ``type`` (``Plant``, ``Specification``, ``Supervisor``...),
events ``controllable="false"`` are uncontrollable (the default is controllable), states
``initial="true"`` / ``accepting="true"``. libFAUDES: events flagged ``+C+`` in ``<Alphabet>`` are
controllable, all others uncontrollable (the ``System`` convention); a plain ``Generator`` file with no
flags at all has no controllability of its own (``controllability_given`` is False) and takes it
from the plant it is composed with.
"""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from app.des.automaton import Automaton, DESError

__all__ = [
    "PLANT",
    "SPEC",
    "load",
    "read_gen",
    "read_json",
    "read_supremica",
    "save",
    "to_dot",
    "write_gen",
    "write_json",
]

PLANT = "plant"
SPEC = "specification"
_KINDS = {"plant": PLANT, "specification": SPEC, "spec": SPEC, "supervisor": "supervisor", "property": SPEC}


# ---------------------------------------------------------------------------------------------- JSON
def read_json(text: str, *, source: str = "<json>") -> Automaton:
    """Parse the DES JSON interchange format."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise DESError(f"{source}: malformed JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
    try:
        return Automaton.from_json(data)
    except DESError as exc:
        raise DESError(f"{source}: {exc.detail}") from None


def write_json(g: Automaton) -> str:
    return json.dumps(g.to_json(), indent=1) + "\n"


# ---------------------------------------------------------------------------------------------- Supremica
def read_supremica(text: str, *, source: str = "<xml>") -> list[tuple[Automaton, str]]:
    """All automata of a Supremica ``<Automata>`` file, each with its kind (``plant``, ``specification``...)."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        line, col = exc.position
        raise DESError(f"{source}: malformed XML at line {line} column {col}") from None
    autos = [root] if root.tag == "Automaton" else root.findall("Automaton")
    if root.tag not in ("Automata", "Automaton"):
        raise DESError(f"{source}: not a Supremica Automata file (root element <{root.tag}>)")
    if not autos:
        raise DESError(f"{source}: no <Automaton> element")
    out: list[tuple[Automaton, str]] = []
    for el in autos:
        name = el.get("name") or f"A{len(out)}"
        kind_raw = (el.get("type") or "Plant").strip().lower()
        kind = _KINDS.get(kind_raw)
        if kind is None:
            raise DESError(f"{source}: automaton {name!r} has unknown type {el.get('type')!r}")
        where = f"{source}: automaton {name!r}"
        ev_label: dict[str, str] = {}
        events: dict[str, bool] = {}
        for e in el.iterfind("Events/Event"):
            eid, label = e.get("id"), e.get("label") or e.get("id")
            if eid is None or label is None:
                raise DESError(f"{where}: an <Event> has no id")
            c = (e.get("controllable") or "true").strip().lower() != "false"
            if label in events and events[label] != c:
                raise DESError(f"{where}: event {label!r} is declared both controllable and uncontrollable")
            ev_label[eid] = label
            events[label] = c
        st_name: dict[str, str] = {}
        states: list[str] = []
        initial: str | None = None
        marked: list[str] = []
        for s in el.iterfind("States/State"):
            sid = s.get("id")
            if sid is None:
                raise DESError(f"{where}: a <State> has no id")
            sname = s.get("name") or sid
            if sid in st_name:
                raise DESError(f"{where}: state id {sid!r} is declared twice")
            st_name[sid] = sname
            states.append(sname)
            if (s.get("initial") or "").lower() == "true":
                if initial is not None:
                    raise DESError(f"{where}: two initial states {initial!r} and {sname!r} (nondeterministic)")
                initial = sname
            if (s.get("accepting") or "").lower() == "true":
                marked.append(sname)
        trans: list[tuple[str, str, str]] = []
        for t in el.iterfind("Transitions/Transition"):
            a, b, e = t.get("source"), t.get("dest"), t.get("event")
            if a not in st_name:
                raise DESError(f"{where}: transition from unknown state id {a!r}")
            if b not in st_name:
                raise DESError(f"{where}: transition to unknown state id {b!r}")
            if e not in ev_label:
                raise DESError(f"{where}: transition on unknown event id {e!r}")
            trans.append((st_name[a], ev_label[e], st_name[b]))
        if initial is None and states:
            raise DESError(f"{where}: no initial state")
        try:
            g = Automaton.from_transitions(name, events, states, initial, marked, trans)
        except DESError as exc:
            raise DESError(f"{source}: {exc.detail}") from None
        out.append((g, kind))
    return out


# ---------------------------------------------------------------------------------------------- libFAUDES .gen
_TOKEN = re.compile(r'<[^>]*>|"[^"]*"|\+[A-Za-z]*\+|[^\s<>"]+')
_NAME_INDEX = re.compile(r"^(.+)#(\d+)$")


def _unquote(tok: str) -> str:
    return tok[1:-1] if tok.startswith('"') else tok


def read_gen(text: str, *, source: str = "<gen>") -> Automaton:
    """Parse a libFAUDES generator file (``<Generator>`` with Alphabet, States, TransRel, InitStates, MarkedStates).

    States may be given by name or by index (``<Consecutive> a b </Consecutive>`` ranges included).
    """
    text = re.sub(r"%[^\n]*", "", text)  # comments
    toks = _TOKEN.findall(text)
    if not toks or not toks[0].startswith("<Generator") and not toks[0].startswith("<System"):
        raise DESError(f"{source}: not a libFAUDES generator file (expected <Generator>)")
    head = toks[0]
    m = re.search(r'name="([^"]*)"', head)
    i = 1
    if m:
        name = m.group(1)
    elif i < len(toks) and not toks[i].startswith("<"):
        name = _unquote(toks[i])
        i += 1
    else:
        name = "Generator"
    sections: dict[str, list[str]] = {}
    while i < len(toks):
        t = toks[i]
        if t.startswith("</Generator") or t.startswith("</System"):
            break
        if t.startswith("<") and t.endswith("/>"):  # empty section, e.g. <States/>
            i += 1
            continue
        if t.startswith("<") and not t.startswith("</"):
            tag = re.match(r"<\s*([A-Za-z]+)", t)
            if tag is None:
                raise DESError(f"{source}: malformed tag {t!r}")
            sec = tag.group(1)
            body: list[str] = []
            i += 1
            depth = 0
            while i < len(toks) and not (depth == 0 and toks[i].startswith(f"</{sec}")):
                if toks[i].startswith("<Consecutive"):
                    depth += 1
                    body.append("<Consecutive>")
                elif toks[i].startswith("</Consecutive"):
                    depth -= 1
                    body.append("</Consecutive>")
                else:
                    body.append(toks[i])
                i += 1
            if i >= len(toks):
                raise DESError(f"{source}: section <{sec}> is not closed")
            sections[sec] = body
        i += 1
    alpha = sections.get("Alphabet", [])
    events: dict[str, bool] = {}
    flagged = 'ftype="System"' in head or any(t.startswith("+") for t in alpha)
    j = 0
    while j < len(alpha):
        e = _unquote(alpha[j])
        j += 1
        ctrl = False
        while j < len(alpha) and alpha[j].startswith("+"):
            ctrl = ctrl or "C" in alpha[j]
            j += 1
        if e in events and events[e] != ctrl:
            raise DESError(f"{source}: event {e!r} is declared both controllable and uncontrollable")
        events[e] = ctrl
    states: list[str] = []
    by_index: dict[str, str] = {}

    def expand(body: list[str], *, declare: bool = False) -> list[str]:
        out: list[str] = []
        k = 0
        while k < len(body):
            tok = body[k]
            if tok == "<Consecutive>":
                try:
                    a, b = int(body[k + 1]), int(body[k + 2])
                except (IndexError, ValueError):
                    raise DESError(f"{source}: malformed <Consecutive> range") from None
                out += [str(x) for x in range(a, b + 1)]
                k += 4
                continue
            if tok == "</Consecutive>":
                k += 1
                continue
            if declare and not tok.startswith('"') and (m := _NAME_INDEX.match(tok)):
                by_index[m.group(2)] = m.group(1)  # libFAUDES writes "name#index" when ids are not 1..n
                out.append(m.group(1))
                k += 1
                continue
            if declare and not tok.startswith('"') and k + 1 < len(body) and body[k + 1].startswith('"'):
                by_index[tok] = _unquote(body[k + 1])  # "index name" pair
                out.append(_unquote(body[k + 1]))
                k += 2
                continue
            out.append(by_index.get(tok, _unquote(tok)) if not tok.startswith('"') else _unquote(tok))
            k += 1
        return out

    states = expand(sections.get("States", []), declare=True)
    if len(set(states)) != len(states):
        dup = next(s for s in states if states.count(s) > 1)
        raise DESError(f"{source}: state {dup!r} is declared twice")
    tr_body = expand(sections.get("TransRel", []))
    if len(tr_body) % 3:
        raise DESError(f"{source}: <TransRel> entries must be triples (source event target)")
    trans = [(tr_body[k], tr_body[k + 1], tr_body[k + 2]) for k in range(0, len(tr_body), 3)]
    inits = expand(sections.get("InitStates", []))
    if len(inits) > 1:
        raise DESError(f"{source}: generator {name!r} has {len(inits)} initial states (nondeterministic)")
    initial = inits[0] if inits else None
    if initial is None and states:
        raise DESError(f"{source}: generator {name!r} has no initial state")
    marked = expand(sections.get("MarkedStates", []))
    try:
        g = Automaton.from_transitions(name, events, states, initial, marked, trans)
    except DESError as exc:
        raise DESError(f"{source}: {exc.detail}") from None
    g.controllability_given = flagged
    return g


def _q(s: str) -> str:
    if '"' in s:
        raise DESError(f"state or event name {s!r} contains a double quote and cannot be written as .gen")
    return f'"{s}"'


def write_gen(g: Automaton) -> str:
    """libFAUDES generator text (System convention: ``+C+`` marks controllable events)."""
    names = g.unique_state_names()
    lines = ["<Generator>", _q(g.name), "", "<Alphabet>"]
    lines += [_q(e) + (" +C+" if c else "") for e, c in zip(g.events, g.controllable, strict=True)]
    lines += ["</Alphabet>", "", "<States>"]
    lines += [_q(s) for s in names]
    lines += ["</States>", "", "<TransRel>"]
    lines += [
        f"{_q(names[a])} {_q(g.events[e])} {_q(names[b])}"
        for a, e, b in zip(g.src.tolist(), g.ev.tolist(), g.dst.tolist(), strict=True)
    ]
    lines += ["</TransRel>", "", "<InitStates>"]
    if g.initial is not None:
        lines.append(_q(names[g.initial]))
    lines += ["</InitStates>", "", "<MarkedStates>"]
    lines += [_q(names[int(q)]) for q in np.flatnonzero(g.marked)]
    lines += ["</MarkedStates>", "", "</Generator>", ""]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------- DOT
def _dq(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_dot(g: Automaton) -> str:
    """Graphviz DOT: marker states double-circled, an entry arrow to q0, uncontrollable events dashed."""
    names = g.unique_state_names()
    out = [f"digraph {_dq(g.name)} {{", "  rankdir=LR;", '  node [shape=circle, fontname="Helvetica"];']
    if g.initial is not None:
        out.append('  "__init" [shape=point, label=""];')
        out.append(f'  "__init" -> {_dq(names[g.initial])};')
    for q in range(g.n_states):
        shape = "doublecircle" if g.marked[q] else "circle"
        out.append(f"  {_dq(names[q])} [shape={shape}];")
    edges: dict[tuple[int, int, bool], list[str]] = {}
    for a, e, b in zip(g.src.tolist(), g.ev.tolist(), g.dst.tolist(), strict=True):
        edges.setdefault((a, b, bool(g.controllable[e])), []).append(g.events[e])
    for (a, b, c), evs in edges.items():
        style = "" if c else ", style=dashed"
        out.append(f"  {_dq(names[a])} -> {_dq(names[b])} [label={_dq(', '.join(evs))}{style}];")
    out.append("}")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------------------------------------- by file
def load(path: str | Path, *, default_kind: str = PLANT) -> list[tuple[Automaton, str]]:
    """Read a model file by extension: ``.json`` (one automaton), ``.gen``, ``.xml`` (Supremica, many)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        raise DESError(f"{p}: no such file") from None
    except IsADirectoryError:
        raise DESError(f"{p}: is a directory, not a model file") from None
    ext = p.suffix.lower()
    if ext == ".json":
        return [(read_json(text, source=str(p)), default_kind)]
    if ext == ".gen":
        return [(read_gen(text, source=str(p)), default_kind)]
    if ext == ".xml":
        return read_supremica(text, source=str(p))
    raise DESError(f"{p}: unknown model format {ext or '(no extension)'!r} (use .json, .gen or .xml)")


def load_automata(paths: Sequence[str | Path]) -> list[Automaton]:
    return [g for p in paths for g, _ in load(p)]


def save(g: Automaton, path: str | Path) -> None:
    """Write ``g`` in the format of the extension: ``.json`` (DES JSON), ``.gen`` or ``.dot``."""
    p = Path(path)
    ext = p.suffix.lower()
    if ext == ".json":
        text = write_json(g)
    elif ext == ".gen":
        text = write_gen(g)
    elif ext == ".dot":
        text = to_dot(g)
    else:
        raise DESError(f"{p}: unknown output format {ext or '(no extension)'!r} (use .json, .gen or .dot)")
    p.write_text(text, encoding="utf-8")
