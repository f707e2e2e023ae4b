"""Reference resolution: the dialogue graph of a command matched to the vision graph (section 2.4.1, [58]-[59]).

"By comparing the dialogue graph and the vision graph, the reference resolution becomes a graph matching problem to
find a one-to-one mapping between the nodes in the two graphs ... An inexact graph matching algorithm is employed to
find the best match." Here:

- **Node similarity** ``s(d, v)``: the share of the attributes the words state (shape, and colour and size when
  said) that the perceived object has. The noun must agree (a "block" is never a bottle), so only objects of the
  same shape are candidates.
- **Edge similarity**: 1 when the perceived facts hold the relation a dialogue edge states between the two
  candidates ("the block *on the table*": ``On(v, table)``), else 0. ``Under(a,b)`` is ``On(b,a)``,
  ``Around(a,b)`` is ``In(b,a)`` and ``Adjacent`` is symmetric, whichever form perception reports.
- **Assignment**: the one-to-one mapping of dialogue nodes to objects maximising the sum of node and edge
  similarities, found by an exact depth-first search with a bound, which keeps *every* optimal mapping. Not
  :func:`scipy.optimize.linear_sum_assignment`: the edge terms make the problem a quadratic assignment, which a
  linear assignment cannot score, and it returns one optimum, hiding the ties that make a reference ambiguous. A
  command names a handful of objects and the table holds tens, and the search visits only shape-compatible
  candidates, so the exact search is small (bounded by :data:`MAX_VISITS` all the same).

The result is a :class:`Grounding` only when the best mapping agrees with everything said and is the only one to.
Otherwise a :class:`Question` goes back to the user, never a guess: "which block: the big brown block or the small
brown block?" when two objects fit equally well, "I see no purple block; I see: ..." when nothing fits.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from app.errors import SketchbotInputError
from app.workcell.commands import STATE_WORDS, Command, DialogueGraph, Reference
from app.workcell.model import GRIPPER, Fact, ObjectNode, VisionGraph

#: Most search nodes the assignment search visits before it says the command is too vague to resolve.
MAX_VISITS = 200_000
#: Most optimal mappings kept (enough to name every candidate of an ambiguous reference on a tabletop).
MAX_OPTIMA = 512


def canonical(fact: Fact) -> Fact:
    """The one form of a relation: ``Under(a,b)`` -> ``On(b,a)``, ``Around(a,b)`` -> ``In(b,a)``, ``Adjacent``
    with its arguments sorted; other facts as they are."""
    if fact.predicate == "Under":
        return Fact("On", (fact.args[1], fact.args[0]))
    if fact.predicate == "Around":
        return Fact("In", (fact.args[1], fact.args[0]))
    if fact.predicate == "Adjacent":
        return Fact("Adjacent", tuple(sorted(fact.args)))
    return fact


@dataclass(frozen=True)
class Grounding:
    """A command whose references each found their one object: ``binding`` maps reference ids to object ids and
    ``goal`` is the command's goal over the world's objects."""

    command: Command
    binding: dict[str, str]
    goal: tuple[Fact, ...]
    score: float

    def ground(self, fact: Fact) -> Fact:
        return Fact(fact.predicate, tuple(self.binding.get(a, a) for a in fact.args))


@dataclass(frozen=True)
class Question:
    """What to ask the user instead of guessing. ``kind`` is ``"ambiguous"`` (``candidates`` fit equally well) or
    ``"unmatched"`` (nothing fits; ``candidates`` are what the camera sees instead)."""

    kind: str
    reference: str
    text: str
    candidates: tuple[str, ...]


def node_similarity(ref: Reference, obj: ObjectNode) -> float:
    """Share of the stated attributes (shape, colour, size) the object has; 0 when the shape differs."""
    a = obj.attributes
    if ref.shape is None or ref.shape != a.shape:
        return 0.0
    stated = [ref.colour, ref.size]
    agree = 1 + (ref.colour is not None and ref.colour == a.colour) + (ref.size is not None and ref.size == a.size)
    return agree / (1 + sum(s is not None for s in stated))


def ground_command(command: Command, vision: VisionGraph) -> Grounding | Question:
    """Match ``command``'s dialogue graph to ``vision`` (module docstring). Raises SketchbotInputError when the
    command is too vague to search (more than :data:`MAX_VISITS` partial mappings)."""
    graph = command.graph
    objects = list(vision.objects.values())
    refs = list(graph.nodes)
    sim = np.array([[node_similarity(r, o) for o in objects] for r in refs], dtype=float).reshape(
        len(refs), len(objects)
    )
    facts = {canonical(f) for f in vision.facts}
    for k, r in enumerate(refs):
        if not (sim[k] > 0).any():
            return _unmatched(r, graph, vision, facts)
    index = {r.id: k for k, r in enumerate(refs)}
    ids = [o.id for o in objects]
    edges = [Edge(index[e.source], e.state, index[e.target]) for e in graph.edges]
    best, optima = _search(sim, edges, ids, facts)
    if best < len(refs) + len(edges) - 1e-9:
        # something said does not hold for the best mapping: name the first reference it fails
        mapping = optima[0]
        for k, r in enumerate(refs):
            if sim[k, mapping[k]] < 1 or any(not e.holds(mapping, ids, facts) for e in edges if e.source == k):
                return _unmatched(r, graph, vision, facts)
    for k, r in enumerate(refs):
        images = list(dict.fromkeys(m[k] for m in optima))
        if len(images) > 1:
            return _ambiguous(r, [objects[i] for i in images], vision, facts)
    mapping = optima[0]
    binding = {r.id: ids[mapping[k]] for k, r in enumerate(refs)}
    goal = tuple(Fact(f.predicate, tuple(binding.get(a, a) for a in f.args)) for f in command.goal)
    return Grounding(command, binding, goal, best)


@dataclass(frozen=True)
class Edge:
    """A dialogue edge by reference index: reference ``source`` is ``state`` of reference ``target``."""

    source: int
    state: str
    target: int

    def holds(self, mapping: Sequence[int], ids: Sequence[str], facts: set[Fact]) -> bool:
        """Whether the perceived (canonical) facts hold this edge between the candidates ``mapping`` names."""
        return canonical(Fact(self.state, (ids[mapping[self.source]], ids[mapping[self.target]]))) in facts


def _search(
    sim: np.ndarray, edges: Sequence[Edge], ids: Sequence[str], facts: set[Fact]
) -> tuple[float, list[list[int]]]:
    """All one-to-one mappings of maximal total similarity: depth first, the references with the fewest
    candidates first, a branch pruned when even perfect remaining terms cannot reach the best score found."""
    n = sim.shape[0]
    order = sorted(range(n), key=lambda k: int((sim[k] > 0).sum()))
    position = {k: p for p, k in enumerate(order)}
    candidates = {k: [int(i) for i in np.argsort(-sim[k], kind="stable") if sim[k, i] > 0] for k in range(n)}
    scored_at: dict[int, list[Edge]] = {k: [] for k in range(n)}  # an edge is scored when both ends are mapped
    for e in edges:
        scored_at[max(e.source, e.target, key=position.__getitem__)].append(e)
    still = [n - p + sum(len(scored_at[order[q]]) for q in range(p, n)) for p in range(n + 1)]
    best = -1.0
    optima: list[list[int]] = []
    mapping = [-1] * n
    used: set[int] = set()
    visits = 0

    def visit(p: int, score: float) -> None:
        nonlocal best, optima, visits
        visits += 1
        if visits > MAX_VISITS:
            raise SketchbotInputError("the command is too vague to resolve: name the objects by colour and size")
        if score + still[p] < best - 1e-9:
            return
        if p == n:
            if score > best + 1e-9:
                best, optima = score, [mapping.copy()]
            elif len(optima) < MAX_OPTIMA:
                optima.append(mapping.copy())
            return
        k = order[p]
        for i in candidates[k]:
            if i in used:
                continue
            mapping[k] = i
            used.add(i)
            gained = float(sim[k, i]) + sum(e.holds(mapping, ids, facts) for e in scored_at[k])
            visit(p + 1, score + gained)
            used.discard(i)
            mapping[k] = -1

    visit(0, 0.0)
    if not optima:
        raise SketchbotInputError("the command names more objects of one kind than the camera sees")
    return best, optima


# ------------------------------------------------------------------------------------------------ questions


def _word(obj: ObjectNode) -> str:
    """An object in words; the table is just "the table" (it is the only one)."""
    return "table" if obj.attributes.shape == "table" else obj.attributes.describe()


def _where(obj: ObjectNode, vision: VisionGraph, facts: set[Fact]) -> str:
    """Where an object is, in words: "on the red block", "in the gripper", "" when nothing is said."""
    for f in sorted(facts, key=str):
        if f.args and f.args[0] == obj.id and len(f.args) == 2:
            other = f.args[1]
            if other == GRIPPER and f.predicate == "In":
                return "in the gripper"
            if other in vision.objects and f.predicate in ("On", "In"):
                return f"{STATE_WORDS[f.predicate]} the {_word(vision.objects[other])}"
    return ""


def _names(objs: Sequence[ObjectNode], vision: VisionGraph, facts: set[Fact], article: str) -> list[str]:
    """Words for each object, with where it is when the attributes alone do not tell them apart."""
    words = [o.attributes.describe() for o in objs]
    out = []
    for o, w in zip(objs, words, strict=True):
        where = _where(o, vision, facts)
        same = words.count(w) > 1
        out.append(f"{article} {w}" + (f" {where}" if where and (same or article == "a") else ""))
    return out


def _ambiguous(ref: Reference, objs: Sequence[ObjectNode], vision: VisionGraph, facts: set[Fact]) -> Question:
    names = _names(objs, vision, facts, "the")
    listed = ", ".join(names[:-1]) + f" or {names[-1]}"
    noun = ref.shape.replace("_", " ") if ref.shape else ref.label
    return Question("ambiguous", ref.id, f"which {noun}: {listed}?", tuple(o.id for o in objs))


def _unmatched(ref: Reference, graph: DialogueGraph, vision: VisionGraph, facts: set[Fact]) -> Question:
    same_shape = [o for o in vision.objects.values() if ref.shape is not None and o.attributes.shape == ref.shape]
    seen = same_shape or [o for o in vision.objects.values() if o.attributes.shape != "table"]
    listing = "; ".join(_names(seen, vision, facts, "a")) if seen else "nothing"
    return Question(
        "unmatched", ref.id, f"I see no {graph.phrase(ref.id)}; I see: {listing}.", tuple(o.id for o in seen)
    )
