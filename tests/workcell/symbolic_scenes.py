"""Vision graphs built by hand for the symbolic half of the workcell (commands, grounding, planner tests).

Perception's output without a physics engine: objects with attributes and the Table 2.2 facts among them. The
castle's W1..W5 are the seed's (section 2.5.2.2): W1 green, W2 grey, W3 yellow, W4 blue, W5 red.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from app.workcell.model import Attributes, Fact, ObjectNode, VisionGraph

CASTLE_COLOURS = ("green", "grey", "yellow", "blue", "red")
CASTLE_SENTENCE = (
    "A blue workpiece is on top of the green one. The grey and yellow parts are on the red workpiece. "
    "The green workpiece is above the grey and yellow parts."
)


def facts(*texts: str) -> frozenset[Fact]:
    return frozenset(Fact.parse(t) for t in texts)


def scene(objects: Sequence[tuple[str, str, str | None, str | None]], states: Iterable[str] = ()) -> VisionGraph:
    """A vision graph: ``objects`` as (id, shape, colour, size), in the vision system's index order, plus a table
    (id ``table``); every object no state puts elsewhere stands on the table."""
    nodes = {
        oid: ObjectNode(oid, Attributes(shape, colour, size), (0.1 * k, 0.0, 0.02), (0.02, 0.02, 0.02))
        for k, (oid, shape, colour, size) in enumerate(objects)
    }
    nodes["table"] = ObjectNode("table", Attributes("table", "white"), (0.0, 0.0, -0.01), (0.5, 0.5, 0.01))
    given = {Fact.parse(s) for s in states}
    placed = {f.args[0] for f in given if f.predicate in ("On", "In")}
    placed |= {f.args[1] for f in given if f.predicate in ("Under", "Around")}
    on_table = {Fact("On", (oid, "table")) for oid, *_ in objects if oid not in placed}
    holding = any(f.predicate == "In" and f.args[1] == "gripper" for f in given)
    return VisionGraph(nodes, frozenset(given | on_table | (set() if holding else {Fact("Idle")})))


def castle_scene(states: Iterable[str] = ()) -> VisionGraph:
    return scene([(f"W{k + 1}", "block", c, None) for k, c in enumerate(CASTLE_COLOURS)], states)
