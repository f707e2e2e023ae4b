"""The arrangement around the sampler (section 4.4.2): room left for dependents, soft relations from siblings,
the drawing order (z) and the facing of animate objects, and the final horizontal centring.

z is a topological order of the "drawn over" constraints (in_front_of, on, in, under, around: agent over
theme; behind: under), other objects ordered by their foot line (nearer = lower = over). Each object gets the
side it faces: the one the text says, else animate objects face the object they relate to (learned facing
statistics).
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from graphlib import CycleError, TopologicalSorter
from itertools import pairwise

import numpy as np

from app.language.model import Facing, Relation, RelationFrame
from app.layout.drm import INVERSE, Constraint
from app.layout.kinds import RIDEABLE, ROOM_BENEATH, hang_line, hangs_on_wall
from app.layout.priors import SpatialPriors
from app.layout.relation_groups import DRAWN_OVER, LATERAL
from app.layout.sampler import PlacedObject

#: Side of the theme a directional agent goes to: (index into (left, right, up, down)).
_ROOM_SIDE = {Relation.LEFT_OF: 0, Relation.RIGHT_OF: 1, Relation.ABOVE: 2, Relation.ON: 2, Relation.BELOW: 3}
#: Relations that put the agent's centre over the theme horizontally.
_CENTRED = frozenset({Relation.ON, Relation.UNDER, Relation.ABOVE, Relation.BELOW, Relation.IN_FRONT_OF,
                      Relation.BEHIND, Relation.IN, Relation.AROUND, Relation.HANGING_FROM})


def too_big_beneath(agent_h: float, theme_label: str, theme_h: float) -> bool:
    """Whether a thing of height ``agent_h`` "under" a theme cannot go beneath it and goes below it instead
    ("a dog under a cat": the cat on top; "a dog under a table" fits between the legs, sized to fit)."""
    return theme_label.lower() not in ROOM_BENEATH and agent_h > 0.6 * theme_h


#: How far a theme with something beneath it may sink onto that thing's top, as a share of its height (the
#: under predicate allows a quarter).
UNDER_OVERLAP = 0.15


def room_needed(order: Sequence[str], constraints: Sequence[Constraint],
                sizes: dict[str, tuple[float, float]], labels: dict[str, str] | None = None) -> dict[str, np.ndarray]:
    """Room each object must leave on its (left, right, top, bottom) for the objects placed relative to it.

    Computed backwards over the DRM order: an agent left of its theme needs its own width plus the room it
    needs itself on that side. Placement penalises positions that leave less (it is greedy, so a theme
    placed against the canvas edge would leave no feasible place for its dependents).
    """
    labels = labels or {}
    need = {i: np.zeros(4) for i in sizes}
    by_agent: dict[str, list[Constraint]] = {}
    for c in constraints:
        by_agent.setdefault(c.agent, []).append(c)
    for node in reversed(order):
        for c in by_agent.get(node, ()):
            if c.relation == Relation.BETWEEN:  # B .. A .. C: room for A and C right of B, for A and B left of C
                if len(c.themes) == 2 and all(t in need for t in c.themes):
                    b, cc = c.themes
                    wa = sizes[node][0]
                    need[b][1] = max(need[b][1], 1.3 * wa + 0.8 * sizes[cc][0])
                    need[cc][0] = max(need[cc][0], 1.3 * wa + 0.8 * sizes[b][0])
                continue
            if c.themes[0] not in need:
                continue
            t = c.themes[0]
            w, h = sizes[node]
            if c.relation == Relation.UNDER and hangs_on_wall(labels.get(t, "")):  # t hangs clear above it
                need[t][3] = max(need[t][3], h + need[node][3])
            elif c.relation == Relation.UNDER and too_big_beneath(h, labels.get(t, ""), sizes[t][1]):  # it goes below
                # it stands on the ground beneath t, its top below t's top quarter (predicates.UNDER): t rests
                # on it, overlapping its top by at most UNDER_OVERLAP of t's height
                need[t][3] = max(need[t][3], h - UNDER_OVERLAP * sizes[t][1] + need[node][3])
            if c.relation == Relation.HANGING_FROM:  # it hangs below t's hang line: what reaches below t's foot
                reach = h - (1.0 - hang_line(labels.get(t, ""))) * sizes[t][1]
                need[t][3] = max(need[t][3], reach + need[node][3])
            if c.relation in _ROOM_SIDE:
                side = _ROOM_SIDE[c.relation]
                extent = (0.8 * w if side < 2 else 0.8 * h) if c.relation != Relation.ON else 0.7 * h
                need[t][side] = max(need[t][side], extent + need[node][side])
            if c.relation in _CENTRED:  # a wide agent centred on a narrow theme overhangs it on both sides
                over = max(0.0, (w - sizes[t][0]) / 2)
                need[t][0] = max(need[t][0], over + need[node][0])
                need[t][1] = max(need[t][1], over + need[node][1])
    return need



#: Relations that keep the agent close to its theme.
CLOSE = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.ON, Relation.IN, Relation.UNDER, Relation.IN_FRONT_OF,
                   Relation.BEHIND})
#: X r node with r here means node shares X's support or side relations: beside it ("next to a bottle"), or
#: carrying it ("on a blanket [on a bed]").
CARRIES = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.ON, Relation.IN})
#: Side relations: what is under a thing is beside what the thing is beside.
SIDEWAYS = frozenset({Relation.LEFT_OF, Relation.RIGHT_OF, Relation.NEXT_TO, Relation.NEAR})
#: Relations an object beside X inherits from X: a shared support, side or depth ("on the table", "left of the
#: tree"; what X rides goes in front of the house with X).
INHERITED = frozenset({Relation.ON, Relation.IN, Relation.UNDER, Relation.LEFT_OF, Relation.RIGHT_OF, Relation.ABOVE,
                       Relation.BELOW, Relation.IN_FRONT_OF, Relation.BEHIND})


def sibling_constraints(node: str, constraints: Sequence[Constraint], placed: dict[str, PlacedObject],
                        node_label: str = "", node_size: tuple[float, float] | None = None) -> list[Constraint]:
    """Soft relations for ``node`` from the objects that will be placed relative to it and to another one.

    If an object X, still to be placed, is beside or carried by ``node`` ("X next to / near / on / in
    node") and has a support or side relation r to an object T already placed, X can only satisfy both when
    ``node`` is roughly r to T too ("a cat on a table next to a bottle": the bottle had better be on the
    table, if it fits there (``node_size``); "a cat on a blanket on a bed": the blanket on the bed); when X
    otherwise overlaps ``node`` ("X in front of / behind / under node") ``node`` should at least be near T
    ("a tree behind a boy and a girl": the children stand together). Symmetrically when X relates to
    ``node`` and is close to a placed T (inverse relation). The greedy order of eq. 4.4 would otherwise place
    two themes of one agent independently and leave the intersection of the agent's regions empty.
    """
    out: list[Constraint] = []
    mine = [c for c in constraints if c.agent not in placed and c.agent != node and len(c.themes) == 1]
    by_agent: dict[str, list[Constraint]] = {}
    for c in mine:
        by_agent.setdefault(c.agent, []).append(c)
    for cs in by_agent.values():
        for c2 in cs:
            if c2.themes[0] != node:
                continue
            for c1 in cs:
                t = c1.themes[0]
                if c1 is c2 or t == node or t not in placed:
                    continue
                if c2.relation in CLOSE:  # X is close to node: node goes where X goes relative to t
                    rel = c1.relation if c2.relation in CARRIES and c1.relation in INHERITED else Relation.NEAR
                    carried = rel in (Relation.ON, Relation.IN)
                    if carried and node_size is not None and not _fits_on(node_size, placed[t]):
                        rel = Relation.NEAR  # a floor lamp beside a cat on a sofa stands by the sofa, not on it
                    if (rel == Relation.UNDER and c2.relation in SIDEWAYS and node_size is not None
                            and not _fits_beneath(node_size, placed[t])):
                        rel = INVERSE[c2.relation]  # a table beside a cat under a chair stands beside the chair
                    if c2.relation == Relation.UNDER and c1.relation in SIDEWAYS:
                        rel = c1.relation  # X under node and beside t: node is beside t ("a cat under a chair next
                        # to a table": the chair next to the table, not over it)
                    if c1.relation == Relation.ON and placed[t].label.lower() in RIDEABLE and c2.relation in LATERAL:
                        rel = c2.relation  # X rides t and is beside node: node is beside t, not on it
                    if c1.relation == Relation.ON and c2.relation in (Relation.IN_FRONT_OF, Relation.BEHIND):
                        rel = INVERSE[c2.relation]  # X on t in front of node: node is behind t, X's carrier
                    if (c1.relation == c2.relation and c1.relation in (Relation.NEXT_TO, Relation.NEAR, Relation.ON)
                            and placed[t].label.lower() == node_label):
                        rel = Relation.NEXT_TO  # X beside / on node and t of one kind: they stand together, a group
                        # X is beside or on ("a horse next to three sheep": the sheep side by side; "on rocks")
                    if c2.relation == Relation.ON and node_label in RIDEABLE and c1.relation in LATERAL:
                        rel = c1.relation  # X rides / sits in node: node is beside t as X is ("a man riding a
                        # horse next to a tree": the horse is next to the tree)
                    out.append(Constraint(node, rel, (t,), -1))
                elif c1.relation in CLOSE and c2.relation in INVERSE:  # X close to t: t is where X is
                    rel = (INVERSE[c2.relation] if (c1.relation in CARRIES and c2.relation in INHERITED)
                           or (c1.relation == Relation.UNDER and c2.relation in SIDEWAYS) else Relation.NEAR)
                    out.append(Constraint(node, rel, (t,), -1))
    return out


def _fits_beneath(size: tuple[float, float], theme: PlacedObject) -> bool:
    """Whether an object of ``size`` (w, h) goes beneath ``theme`` (narrower, and lower than its room beneath)."""
    room = ROOM_BENEATH.get(theme.label.lower(), 0.6)
    return size[0] <= theme.box[2] and size[1] <= room * theme.box[3]


def _fits_on(size: tuple[float, float], support: PlacedObject) -> bool:
    """Whether an object of ``size`` (w, h) can be carried by ``support`` (narrower and not taller than it)."""
    return size[0] <= support.box[2] and size[1] <= 0.8 * support.box[3]


def z_order(placed: dict[str, PlacedObject], constraints: Sequence[Constraint],
            held: Sequence[tuple[str, str]] = ()) -> dict[str, int]:
    """Topological order of the drawn-over constraints (and of ``held`` = (thing, holder) pairs); ties by sky
    first, then foot line (lower = nearer).

    Among the objects whose drawn-under objects are all drawn, the one first by (sky first, foot line, order
    of ``placed``) is drawn next. The constraints can form a cycle although the frames are consistent (A behind
    B, A on C, C in front of B); the cycle is broken at its latest constraint, which then goes unmet.
    """
    ids = list(placed)
    drawn_before: dict[str, set[str]] = {i: set() for i in ids}
    source: dict[tuple[str, str], int] = {}  # (a, b) -> index of the first constraint drawing a over b
    for k, c in enumerate(constraints):
        sgn = DRAWN_OVER.get(c.relation)
        if sgn is None or c.agent not in placed or c.themes[0] not in placed:
            continue
        a, b = (c.agent, c.themes[0]) if sgn > 0 else (c.themes[0], c.agent)
        drawn_before[a].add(b)
        source.setdefault((a, b), k)
    for thing, holder in held:  # a held thing is drawn over the hand that holds it (and over what that is over)
        if thing in placed and holder in placed:
            drawn_before[thing].add(holder)
            source.setdefault((thing, holder), -1)
    rank = {i: (0 if p.sky else 1, float(p.box[1] + p.box[3]), k) for k, (i, p) in enumerate(placed.items())}
    while True:
        sorter = TopologicalSorter(drawn_before)
        try:
            sorter.prepare()
            break
        except CycleError as err:
            cycle: list[str] = err.args[1]  # [n1, ..., nk, n1], each drawn before the next
            over, under = max(((over, under) for under, over in pairwise(cycle)), key=source.__getitem__)
            drawn_before[over].discard(under)
    z: dict[str, int] = {}
    ready: list[tuple[tuple[int, float, int], str]] = []
    while sorter.is_active():
        for i in sorter.get_ready():
            heapq.heappush(ready, (rank[i], i))
        _, nxt = heapq.heappop(ready)
        z[nxt] = len(z) + 1
        sorter.done(nxt)
    return z





def facing_sides(placed: dict[str, PlacedObject], frames: Sequence[RelationFrame], facings: Sequence[Facing],
                 priors: SpatialPriors) -> dict[str, str | None]:
    """The side ("left" / "right") each object is drawn facing, or None where nothing asks for one.

    What the text says first (:class:`~app.language.model.Facing`: towards or away from another object, by where
    that object is placed, or to a side of the picture); else a kind that turns to what it relates to
    (:meth:`~app.layout.priors.SpatialPriors.turns_to_face`) faces the first object beside it that it relates to
    (as agent, else as theme). Only side-by-side relations count: an object in front of / on / in another has
    nothing to face. Riders side by side ride the same way (:func:`_riders_abreast`); a rider and what it rides
    share one side. The scene stage mirrors a picture drawn facing the other way.
    """
    partner: dict[str, str] = {}
    lateral = [fr for fr in frames if fr.relation in LATERAL]
    for fr in lateral:
        partner.setdefault(fr.agent, fr.themes[0])
    for fr in lateral:
        for t in fr.themes:
            partner.setdefault(t, fr.agent)
    said = {f.agent: f for f in facings}
    out: dict[str, str | None] = {}
    turned: set[str] = set()  # those facing their partner by default, not by the text
    for i, p in placed.items():
        f = said.get(i)
        if f is not None and f.side is not None:
            out[i] = f.side
            continue
        if f is not None and f.toward is not None and f.toward in placed:
            j, away = f.toward, f.away
        elif priors.turns_to_face(p.label) and partner.get(i) in placed:
            j, away = partner[i], False
            turned.add(i)
        else:
            out[i] = None
            continue
        dx = (placed[j].box[0] + placed[j].box[2] / 2) - (p.box[0] + p.box[2] / 2)
        if abs(dx) < 1e-9:
            out[i] = None  # straight in front or behind: neither side
            continue
        out[i] = "left" if (dx < 0) != away else "right"
    _riders_abreast(out, placed, frames, lateral, turned)
    # a rider faces the way its mount goes, and the mount the way its rider looks: one side for both (the mount's,
    # if it has one; "a cyclist at a traffic light" turned to the light on a bicycle drawn going away from it)
    for fr in frames:
        if fr.relation == Relation.ON and fr.agent in placed and fr.themes[0] in placed and (
                placed[fr.themes[0]].label.lower() in RIDEABLE):
            side = out.get(fr.themes[0]) or out.get(fr.agent)
            if side is not None:
                out[fr.agent] = out[fr.themes[0]] = side
    return out


def _riders_abreast(out: dict[str, str | None], placed: dict[str, PlacedObject], frames: Sequence[RelationFrame],
                    lateral: Sequence[RelationFrame], turned: set[str]) -> None:
    """Riders side by side face one way (in place): riders beside each other ride together ("two men riding horses
    next to each other"), and each turned to the other by default put the horses nose to nose, their heads
    overlapping. A rider the text turns ("facing each other") keeps its side; one turned by default takes the side
    of the rider beside it (the first one of the pair the text names that has a side)."""
    riders = {fr.agent for fr in frames if fr.relation == Relation.ON and fr.agent in placed and fr.themes
              and fr.themes[0] in placed and placed[fr.themes[0]].label.lower() in RIDEABLE}
    for fr in lateral:
        a, t = fr.agent, fr.themes[0]
        if a not in riders or t not in riders:
            continue
        if a in turned and out.get(t) is not None:
            out[a] = out[t]
            turned.discard(a)
        elif t in turned and out.get(a) is not None:
            out[t] = out[a]
            turned.discard(t)


def centre_horizontally(placed: dict[str, PlacedObject], aspect: float, absent: frozenset[str] = frozenset()) -> None:
    """Shift the whole layout sideways so the union of its drawn objects (not ``absent``) is centred on the
    canvas (in place).

    Every predicate depends on relative positions only, and the ground band on heights only, so the shift
    keeps every relation; the greedy placement otherwise leaves scenes leaning towards one edge."""
    drawn = [p for k, p in placed.items() if k not in absent] or list(placed.values())
    if not drawn:
        return
    x0 = min(float(p.box[0]) for p in drawn)
    x1 = max(float(p.box[0] + p.box[2]) for p in drawn)
    dx = (aspect - (x0 + x1)) / 2
    for p in placed.values():
        p.box = p.box + np.array([dx, 0.0, 0.0, 0.0])


def to_norm(box: np.ndarray, aspect: float) -> tuple[float, float, float, float]:
    x, y, w, h = (float(v) for v in box)
    return (x / aspect, y, w / aspect, h)

