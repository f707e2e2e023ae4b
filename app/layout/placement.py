"""Spatial layout generator, dissertation section 4.4.2.

Objects are placed one at a time in DRM order (eq. 4.4: the context first, then each object after every
object it depends on), each by the sampler of :mod:`app.layout.sampler` in the intersection of the regions of
its relations. The stage's parts: sizes (:mod:`app.layout.sizing`), the ground band and support lines
(:mod:`app.layout.ground`), candidate centres (:mod:`app.layout.proposals`), the sampler, the arrangement
around it (room, soft relations, z order, facing: :mod:`app.layout.arrangement`) and the edits of a laid-out
scene (:mod:`app.layout.incremental`).

Ground objects stand with their foot in the context's ground band, near its ground line; in_front_of puts
the agent lower in the band and over the theme, behind higher and under; only sky objects and objects on /
above / under something leave the band.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections.abc import Callable, Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from app.errors import SketchbotInputError
from app.language.model import Description, Entity, Relation, RelationFrame
from app.language.relations import is_holding
from app.language.worn import is_worn_frame
from app.layout.arrangement import (
    centre_horizontally,
    facing_sides,
    room_needed,
    sibling_constraints,
    to_norm,
    too_big_beneath,
    z_order,
)
from app.layout.context import ContextPrior, infer_context
from app.layout.drm import CONTEXT_NODE, Constraint, scene_drm
from app.layout.ground import ground_band
from app.layout.kinds import GROUND_BANDS, RIDEABLE, SUPPORT_DEPTH, hang_line, hang_lowest, hangs_on_wall
from app.layout.model import A4_LANDSCAPE_ASPECT, Layout, LayoutObject, RelationCheck
from app.layout.predicates import (
    GROUPED,
    MAX_COVERED,
    carriers,
    check_relations,
    together,
    union_box,
    violation,
    visible_shares,
)
from app.layout.priors import BOX_BACKOFF_WEIGHT, BoxTarget, SpatialPriors, box_target
from app.layout.proposals import EDGE_MARGIN, overlap_matrix
from app.layout.relation_groups import DEPTH, LATERAL, OVERLAPPING, VERTICAL
from app.layout.sampler import MAX_OTHERS_OVERLAP, PlacedObject, PlacementParams, PlacementRequest, place_one
from app.layout.sizing import MIN_VISIBLE_SIDE, SIZE_GAMMA, object_sizes

# VERTICAL and ground_band are read from here by tests/test_gallery.py
__all__ = ["VERTICAL", "PlacementParams", "ground_band", "plan_layout"]


def plan_layout(description: Description, *, seed: int, aspect: float = A4_LANDSCAPE_ASPECT,
                has_asset: Callable[[str], bool] | None = None, priors: SpatialPriors | None = None,
                context_prior: ContextPrior | None = None, params: PlacementParams | None = None) -> Layout:
    """Lay out every entity of a description (section 4.4.2); deterministic for a given seed.

    Raises :class:`SketchbotInputError` for contradictory relations (naming the sentences) or a
    description without objects. ``has_asset`` marks labels the scene stage cannot draw
    (``Layout.missing_assets``): those objects are laid out all the same, but no drawn object is placed by a
    relation to one ("a dog on a lion" with no lion picture puts the dog on the ground, not in the air where
    the lion's back would be); the relation stays in ``Layout.relations``, checked as laid out.
    """
    if not description.entities and not description.names_setting:
        # (a setting named alone is laid out as its context with no object: "an empty road at night")
        raise SketchbotInputError("the description names no object and no setting to lay out")
    if not (0.2 <= aspect <= 5.0):
        raise SketchbotInputError(f"canvas aspect {aspect} is outside 0.2 .. 5")
    priors = priors or SpatialPriors.default()
    params = params or PlacementParams()
    sd = scene_drm(description)
    context, scores = infer_context([e.label for e in description.entities], description.context, context_prior,
                                    outdoors=description.outdoors, weather=description.weather)
    ents = {e.id: e for e in description.entities}
    missing = [e.id for e in description.entities if has_asset is not None and not has_asset(e.label)]
    absent = set(missing)
    constraints = [c for c in sd.constraints if c.agent not in absent and not absent.intersection(c.themes)]
    # what is worn takes no room of its own either: it is drawn on its wearer (app.scene.worn), so a hat stacked on
    # a man's box must not shrink the man
    worn = {f.agent for f in description.frames if is_worn_frame(f)}
    free = roomless(absent, description.frames) | worn
    overhead = held_overhead(description.frames)
    sized = [c for c in constraints if c.agent not in worn]
    sizes = _sizes(description.entities, sized, priors, aspect, params.max_ground_height, SIZE_GAMMA, free, overhead)
    stacked = stack_constraints(constraints, sizes, {k: e.label.lower() for k, e in ents.items()})
    if stacked:  # "a pizza on a plate on a table": the plate goes on the table, the pizza on the plate
        constraints = [*through_stacks(constraints, stacked), *stacked]
        sizes = _sizes(description.entities, [c for c in constraints if c.agent not in worn], priors, aspect,
                       params.max_ground_height, SIZE_GAMMA, free, overhead)
    after = support_first(constraints)
    order = dependency_order(sd.order, constraints, after) if stacked or after else list(sd.order)
    by_agent: dict[str, list[Constraint]] = {}
    related: dict[str, set[str]] = {e: set() for e in ents}
    for c in constraints:
        by_agent.setdefault(c.agent, []).append(c)
        if c.relation in OVERLAPPING:  # (an object between two others stands clear of both)
            for t in c.themes:
                related[c.agent].add(t)
                related[t].add(c.agent)
    # a flier beside, in front of, behind or carrying a ground object flies low, where it can be beside or over
    # it, or leave it room on top ("a toilet on top of an airplane")
    low_sky = {i for c in constraints if c.relation in LATERAL | DEPTH | {Relation.ON} and len(c.themes) == 1
               for i, j in ((c.agent, c.themes[0]), (c.themes[0], c.agent))
               if priors.is_sky(ents[i].label) and not priors.is_sky(ents[j].label)}
    # themes with something below them, or under them that does not fit beneath ("a dog under a cat"), rise
    # (and what hangs on a wall over the thing under it: a clock over a dog)
    lifted = {c.themes[0] for c in constraints if len(c.themes) == 1 and (
              c.relation == Relation.BELOW or (c.relation == Relation.UNDER and (hangs_on_wall(
                  ents[c.themes[0]].label) or too_big_beneath(sizes[c.agent][1], ents[c.themes[0]].label,
                                                             sizes[c.themes[0]][1]))))}
    lifted |= {c.agent for c in constraints if c.relation == Relation.ABOVE and len(c.themes) == 1}
    # what something hangs from rises when the hanging thing reaches below its foot (a swing from a branch; a monkey
    # from a tree's crown leaves the tree on the ground)
    lifted |= {c.themes[0] for c in constraints if c.relation == Relation.HANGING_FROM and sizes[c.agent][1] > (
               1.0 - hang_line(ents[c.themes[0]].label)) * sizes[c.themes[0]][1]}
    held: dict[str, tuple[str, bool]] = {}  # held object -> (holder, held overhead) ("a man holds an umbrella")
    for fr in description.frames:
        if is_holding(fr.verb) and fr.relation in (Relation.NEXT_TO, Relation.ABOVE) and fr.agent not in absent:
            held.setdefault(fr.agent, (fr.themes[0], fr.relation == Relation.ABOVE))
    standing: dict[str, set[str]] = {}  # agent -> themes it stands on ("a boy standing on a horse")
    for fr in description.frames:
        if fr.relation == Relation.ON and fr.verb and fr.verb.lower().startswith("stand"):
            standing.setdefault(fr.agent, set()).update(fr.themes)
    base = PlacementPlan(ents, constraints, sizes, by_agent, related, low_sky, lifted, standing, context,
                         frozenset(absent), order, held, carriers(ents, description.frames),
                         [c for c in sd.constraints if c not in constraints])
    objects, checks = _place_with_retries(base, description, priors, aspect, seed, params)
    return Layout(text=description.text, context=context, objects=objects, relations=checks, aspect=aspect,
                  drm=sd.drm[1:, 1:].copy(), order=[n for n in sd.order if n != CONTEXT_NODE], context_scores=scores,
                  seed=seed, drm_nodes=list(sd.nodes[1:]), context_drm=sd.drm, missing_assets=missing)


#: Relations that carry their agent: "X on / in T".
CARRYING = frozenset({Relation.ON, Relation.IN})


def stack_constraints(constraints: Sequence[Constraint], sizes: dict[str, tuple[float, float]],
                      labels: dict[str, str]) -> list[Constraint]:
    """The supports of a stack the language stage gives as one object's relations: "a pizza on a plate on a
    table" reads as pizza on plate and pizza on table, "a bottle in a bucket on a table" as bottle in bucket and
    bottle on table. Both hold only when the smaller carrier rests on (or is in) the larger, as the viewer sees
    it; placed apart, no position of the pizza is on both. So each of an object's carriers is put on the next
    larger one, by the relation the object has to that one (on the table: on; in the room: in), unless the two
    are related already or it would close a dependency cycle. Likewise what a carried object is beside goes on
    its support when it fits there. These constraints place; the check judges the frames only."""
    carriers_of: dict[str, list[tuple[str, Relation]]] = {}
    for c in constraints:
        if c.relation in CARRYING and len(c.themes) == 1 and c.themes[0] in sizes:
            carriers_of.setdefault(c.agent, []).append((c.themes[0], c.relation))
    depends: dict[str, set[str]] = {}
    linked: set[frozenset[str]] = set()
    for c in constraints:
        for t in c.themes:
            depends.setdefault(c.agent, set()).add(t)
            linked.add(frozenset((c.agent, t)))

    def reaches(a: str, b: str) -> bool:  # a depends (transitively) on b
        return _reaches(depends, a, b)

    out: list[Constraint] = []
    for _, carried_by in carriers_of.items():
        if len(carried_by) < 2:
            continue
        by_size = sorted(dict(carried_by).items(), key=lambda tr: sizes[tr[0]][0] * sizes[tr[0]][1])
        for (small, _), (large, rel) in itertools.pairwise(by_size):
            # carriers of one kind are a group side by side ("a bear on rocks"), not a stack
            if labels.get(small) == labels.get(large) or frozenset((small, large)) in linked or reaches(large, small):
                continue
            out.append(Constraint(small, rel, (large,), -1))
            depends.setdefault(small, set()).add(large)
            linked.add(frozenset((small, large)))
    # what a carried object is beside shares its support when it fits there and nothing else holds it up ("a
    # pizza on a table next to a glass": the glass on the table, not on the floor where the pizza cannot be
    # beside it; "a cat on a sofa next to a lamp": the floor lamp does not fit on the sofa and stands by it)
    vertical = {c.agent for c in [*constraints, *out] if c.relation in VERTICAL}
    for c in constraints:
        if c.relation not in (Relation.NEXT_TO, Relation.NEAR) or len(c.themes) != 1 or c.agent not in carriers_of:
            continue
        beside = c.themes[0]
        # the base of the stack ("a cat on a laptop on a desk next to a cup": the cup on the desk)
        base = max(carriers_of[c.agent], key=lambda tr: sizes[tr[0]][0] * sizes[tr[0]][1])
        for support, rel in (base,):
            if (beside in vertical or beside not in sizes or support == beside or labels.get(support, "") in RIDEABLE
                    or frozenset((beside, support)) in linked or reaches(support, beside)):
                continue
            (w, h), (ws, hs) = sizes[beside], sizes[support]
            if w <= ws and h <= 0.8 * hs:  # it fits on the support (arrangement's rule for the soft relation)
                out.append(Constraint(beside, rel, (support,), -1))
                depends.setdefault(beside, set()).add(support)
                linked.add(frozenset((beside, support)))
                vertical.add(beside)
    return out


def through_stacks(constraints: Sequence[Constraint], stacked: Sequence[Constraint]) -> list[Constraint]:
    """The constraints without "A on C" where A is on or in B and B is put on C (:func:`stack_constraints`): A is
    on C through B, as the check judges it (:func:`~app.layout.predicates.check_relations`), and placing it on
    both would pull it down to C's top through B ("a cat on a laptop on a desk")."""
    on_top = {(c.agent, c.themes[0]) for c in stacked if c.relation == Relation.ON}
    carried = {(c.agent, c.themes[0]) for c in constraints if c.relation in CARRYING and len(c.themes) == 1}
    return [c for c in constraints
            if not (c.relation == Relation.ON and len(c.themes) == 1
                    and any((c.agent, b) in carried and (b, c.themes[0]) in on_top for b, _ in on_top))]


def support_first(constraints: Sequence[Constraint]) -> list[tuple[str, str]]:
    """(y, c) pairs: y is placed after c. What an object carried by c is beside ("a pizza on a table next to a
    glass") is placed after c, so that it can join it there (the soft relations of
    :func:`~app.layout.arrangement.sibling_constraints` put the glass on the table when it fits; placed first, the
    glass stands on the floor and the table could only be under it)."""
    carried: dict[str, list[str]] = {}
    for c in constraints:
        if c.relation in CARRYING and len(c.themes) == 1:
            carried.setdefault(c.agent, []).append(c.themes[0])
    out = []
    for c in constraints:
        if c.relation in (Relation.NEXT_TO, Relation.NEAR) and len(c.themes) == 1:
            out += [(c.themes[0], carrier) for carrier in carried.get(c.agent, ()) if carrier != c.themes[0]]
    return out


def _reaches(edges: Mapping[str, Iterable[str]], a: str, b: str) -> bool:
    """Whether ``b`` is reachable from ``a`` along ``edges`` (node -> its successors; a missing node has none)."""
    todo, seen = [a], {a}
    while todo:
        for n in edges.get(todo.pop(), ()):
            if n == b:
                return True
            if n not in seen:
                seen.add(n)
                todo.append(n)
    return False


def dependency_order(order: Sequence[str], constraints: Sequence[Constraint],
                     after: Sequence[tuple[str, str]] = ()) -> list[str]:
    """``order`` changed as little as the constraints need: every agent after its themes, and each y of ``after``
    after its c where that closes no cycle; ties in ``order``'s order (the DRM order of eq. 4.4 already is such
    an order for the frames' constraints)."""
    rank = {n: k for k, n in enumerate(order)}
    needs: dict[str, set[str]] = {n: set() for n in order}
    for c in constraints:
        if c.agent in needs:
            needs[c.agent].update(t for t in c.themes if t in needs)

    def reaches(a: str, b: str) -> bool:  # a is placed after b already
        return _reaches(needs, a, b)

    for y, c in after:
        if y in needs and c in needs and y != c and not reaches(c, y):
            needs[y].add(c)
    out: list[str] = []
    ready = [(rank[n], n) for n, d in needs.items() if not d]
    heapq.heapify(ready)
    users: dict[str, list[str]] = {}
    for n, d in needs.items():
        for t in d:
            users.setdefault(t, []).append(n)
    while ready:
        _, n = heapq.heappop(ready)
        out.append(n)
        for u in users.get(n, ()):
            needs[u].discard(n)
            if not needs[u]:
                heapq.heappush(ready, (rank[u], u))
    return out if len(out) == len(order) else list(order)  # a cycle (cannot happen): the order as it was


#: What rests side by side on one support needs this share of the sum of its widths on the support's top: the
#: first load placed goes near the middle (the sampler's pull), and the others need room on either side of it.
LOAD_ROW_SHARE = 1.5
#: The stack of a support and its loads fits between the canvas top (less the edge margin) and the highest ground
#: line of the contexts.
STACK_HEIGHT = min(line for _, line, _ in GROUND_BANDS.values()) - EDGE_MARGIN


def roomless(absent: Collection[str], frames: Sequence[RelationFrame]) -> set[str]:
    """The objects without a picture that take no room of their own on the canvas: related to nothing, or only
    inside something drawn ("a dog with a bone in a kennel": the bone). It is fitted once the drawn objects are
    placed, its size free (:func:`fit_unseen`). One that something is in or on, that rests on top of another (a flag
    on a house adds to its height) or that stands beside another ("two goats in a pen beside a house") still needs
    its place."""
    out = set(absent)
    for fr in frames:
        if fr.agent in out and fr.relation != Relation.IN:
            out.discard(fr.agent)
        out.difference_update(fr.themes)
    return out


def held_overhead(frames: Sequence[RelationFrame]) -> frozenset[str]:
    """Things held up over their holder ("a woman holds an umbrella": the holding frame's ``above``)."""
    return frozenset(fr.agent for fr in frames if is_holding(fr.verb) and fr.relation == Relation.ABOVE)


def _sizes(entities: Sequence[Entity], constraints: Sequence[Constraint], priors: SpatialPriors, aspect: float,
           max_ground_height: float, gamma: float, absent: Collection[str] = (),
           overhead: Collection[str] = ()) -> dict[str, tuple[float, float]]:
    """:func:`object_sizes`, then every support made wide enough for all that rests on it (:func:`carry_loads`).

    ``absent``: objects without a picture that take no room on the canvas (:func:`roomless`); the scene is scaled
    to the others, so they do not shrink what is drawn, and their own sizes are put on that scale (the geometric
    mean ratio of the drawn objects' sizes with and without them). ``overhead``: things held up over their holder
    (:func:`held_overhead`), in the hand and not clear above it."""
    drawn = [e for e in entities if e.id not in absent]
    if not absent or not drawn:
        sizes = object_sizes(entities, constraints, priors, aspect, max_ground_height, gamma, overhead)
    else:
        sizes = object_sizes(drawn, constraints, priors, aspect, max_ground_height, gamma, overhead)
        every = object_sizes(entities, constraints, priors, aspect, max_ground_height, gamma, overhead)
        ratio = math.exp(float(np.mean([math.log(sizes[e.id][1] / every[e.id][1]) for e in drawn])))
        sizes.update({k: (w * ratio, h * ratio) for k, (w, h) in every.items() if k not in sizes})
    return carry_loads(sizes, constraints, {e.id: e.label for e in entities}, priors, aspect)


def carry_loads(sizes: dict[str, tuple[float, float]], constraints: Sequence[Constraint], labels: dict[str, str],
                priors: SpatialPriors, aspect: float) -> dict[str, tuple[float, float]]:
    """Sizes where a support carries all its loads side by side ("three horses next to each other on a shelf",
    "two men on a hill"): :func:`object_sizes` scales a support to each load on its own, so two loads wider
    together than their support have no place where both centres are over it and neither hides the other. The
    support grows (as an odd support does: its width within the canvas, its height at most 0.6 of it) and the
    loads shrink as little as they can so that the support with its loads on top still fits the canvas height,
    never below recognisable; what still does not fit is reported by the check."""
    loads: dict[str, list[str]] = {}
    for c in constraints:
        if c.relation == Relation.ON and len(c.themes) == 1 and c.agent in sizes and c.themes[0] in sizes:
            loads.setdefault(c.themes[0], [])
            if c.agent not in loads[c.themes[0]]:
                loads[c.themes[0]].append(c.agent)
    out = dict(sizes)
    for support, on in loads.items():
        if len(on) < 2 or priors.is_sky(labels.get(support, "")):
            continue
        wb, hb = out[support]
        need = LOAD_ROW_SHARE * sum(out[a][0] for a in on)
        if need <= wb:
            continue
        tallest = max(out[a][1] for a in on)
        # the largest load scale s at which a support grown f = need s / wb times carries them: the grown support
        # within the canvas (its width, 0.6 of its height) and the support with its loads on top no taller than
        # STACK_HEIGHT; a load is not shrunk below recognisable (MIN_VISIBLE_SIDE)
        s = min(1.0, STACK_HEIGHT / (hb * need / wb + tallest), min(0.95 * aspect, 0.6 * wb / hb) / need)
        smallest = min(math.sqrt(out[a][0] * out[a][1]) for a in on)
        s = max(min(1.0, MIN_VISIBLE_SIDE / smallest), s)
        f = min(max(1.0, need * s / wb), 0.95 * aspect / wb, max(1.0, 0.6 / hb))
        out[support] = (wb * f, hb * f)
        for a in on:
            out[a] = (out[a][0] * s, out[a][1] * s)
    return out


def _place_with_retries(base: PlacementPlan, description: Description, priors: SpatialPriors, aspect: float,
                        seed: int, params: PlacementParams) -> tuple[list[LayoutObject], list[RelationCheck]]:
    """The placement of the first of :data:`ATTEMPTS` that holds every relation and hides no object, else of the
    one that fails least (relations first, then objects hidden or off their ground band).

    Explicit relations are hard constraints, the size prior only breaks ties: the greedy placement (eq. 4.4)
    can paint itself into a corner (a big theme placed first leaves no room for what goes under or beside it),
    so a failed attempt is tried again with other samples, then with smaller objects and with sizes compressed
    towards each other. Attempt 0 uses the layout's seed as it is; attempt k the seed and k."""
    absent = base.absent
    best: tuple[tuple[int, int], list[LayoutObject], list[RelationCheck]] | None = None
    compressed: PlacementPlan | None = None
    for k, (scale, gamma) in enumerate(ATTEMPTS):
        rng = np.random.default_rng(seed if k == 0 else (seed, k))
        plan = base
        if gamma != SIZE_GAMMA:  # sizes closer together: a pair of flip flops beside a surfboard stands level
            if compressed is None:
                compressed = replace(base, sizes=_sizes(description.entities, base.constraints, priors, aspect,
                                                        params.max_ground_height, gamma,
                                                        roomless(absent, description.frames),
                                                        held_overhead(description.frames)))
            plan = compressed
        objects = plan.scaled(scale).place(description, priors, aspect, rng, params)
        checks = check_relations(objects, description.frames, aspect=aspect)
        failed = (sum(not c.satisfied for c in checks if c.agent not in absent and not absent.intersection(c.themes)),
                  len(hidden_objects(objects, description, absent)) + len(base.off_ground(objects, priors)))
        if best is None or failed < best[0][:2]:
            best = ((*failed, scale), objects, checks)
        if failed == (0, 0):
            break
    assert best is not None
    (*failed, scale), objects, checks = best
    if scale < 1.0:
        objects, checks = regrown(objects, checks, tuple(failed), 1.0 / scale, base, description, priors, aspect)
    return objects, checks


#: How many growth factors :func:`regrown` tries between the full size and none.
REGROW_STEPS = 6


def regrown(objects: list[LayoutObject], checks: list[RelationCheck], failed: tuple[int, ...], grow_max: float,
            plan: PlacementPlan, description: Description, priors: SpatialPriors, aspect: float
            ) -> tuple[list[LayoutObject], list[RelationCheck]]:
    """A placement a smaller attempt of :func:`_place_with_retries` found, grown back towards the prior's sizes
    as a whole (up to ``grow_max`` times) as far as it keeps every relation it holds, hides no more objects, keeps
    the ground objects' feet in their band and the drawn objects on the canvas.

    Why: one relation the greedy placement could not meet at full size shrank every object (to 0.7 or 0.55), and
    the scene was drawn small in a corner ("a potted plant typing on a laptop on a wooden table"). Growing the
    finished placement as a whole keeps its arrangement (the predicates judge relative positions and shares of
    boxes), so the relation that needed the room stays met; it grows about its horizontal middle, and vertically
    about the point nearest the ground line that keeps the feet in their band. The largest factor of
    :data:`REGROW_STEPS` that passes wins; none passing leaves the placement as it was."""
    absent = plan.absent
    if all(o.id in absent for o in objects):
        return objects, checks
    held = {(c.agent, c.relation, tuple(c.themes)) for c in checks if c.satisfied}
    boxes = np.array([o.box for o in objects], dtype=float)
    # what must stay on the canvas: the drawn objects, and the boxes of objects with no picture that were on it
    # (a pen drawn nowhere still says where the goats in it stand)
    on_canvas = (boxes[:, :2] >= -1e-9).all(axis=1) & (boxes[:, :2] + boxes[:, 2:] <= 1.0 + 1e-9).all(axis=1)
    mask = np.array([o.id not in absent for o in objects]) | on_canvas
    left, right = float(boxes[mask, 0].min()), float((boxes[mask, 0] + boxes[mask, 2]).max())
    top, bottom = float(boxes[mask, 1].min()), float((boxes[mask, 1] + boxes[mask, 3]).max())
    bound = plan.ground_bound(priors)
    feet = [(float(o.box[1] + o.box[3]), ground_band(plan.context, o.label)) for o in objects
            if o.id in bound and o.id not in absent]
    line = GROUND_BANDS.get(plan.context, GROUND_BANDS[None])[1]
    for f in np.linspace(grow_max, 1.0, REGROW_STEPS + 1)[:-1]:
        if (right - left) * f > 1.0:
            continue
        # y grows about an anchor a (y' = a + f (y - a)) that keeps every foot in its band and the drawing on
        # the canvas: each bound is linear in a; the anchor nearest the ground line keeps the feet near it
        lo, hi = (f * bottom - 1.0) / (f - 1.0), f * top / (f - 1.0)
        for foot, (band_top, _, band_bottom) in feet:
            lo, hi = max(lo, (f * foot - band_bottom) / (f - 1.0)), min(hi, (f * foot - band_top) / (f - 1.0))
        if lo > hi:
            continue
        anchor = min(max(line, lo), hi)
        cx = (left + right) / 2.0
        x0 = cx + f * (left - cx)
        dx = -x0 if x0 < 0.0 else min(0.0, 1.0 - (cx + f * (right - cx)))  # back onto the canvas
        grown = np.column_stack([cx + dx + f * (boxes[:, 0] - cx), anchor + f * (boxes[:, 1] - anchor),
                                 f * boxes[:, 2], f * boxes[:, 3]])
        candidate = [replace(o, box=tuple(float(v) for v in b)) for o, b in zip(objects, grown, strict=True)]
        new_checks = check_relations(candidate, description.frames, aspect=aspect)
        if not held <= {(c.agent, c.relation, tuple(c.themes)) for c in new_checks if c.satisfied}:
            continue
        if len(hidden_objects(candidate, description, absent)) + len(plan.off_ground(candidate, priors)) > failed[1]:
            continue
        return candidate, new_checks
    return objects, checks


def hidden_objects(objects: list[LayoutObject], description: Description, absent: frozenset[str]) -> list[str]:
    """Drawn objects more than :data:`~app.layout.predicates.MAX_COVERED` hidden under nearer ones, which the
    text does not put inside, around or under a load (a cat in a box may be hidden, a chair an elephant sits on
    too; a lamp next to a sofa may not), and objects piled on one the text does not relate them to. A missing
    picture hides nothing."""
    inside = {fr.agent for fr in description.frames if fr.relation == Relation.IN}
    inside |= {t for fr in description.frames if fr.relation == Relation.AROUND for t in fr.themes}
    # a theme under its load or over what is beneath it is seen around it (a chair an elephant sits on, a table
    # with a dog beneath)
    inside |= {t for fr in description.frames if fr.relation in (Relation.ON, Relation.UNDER) for t in fr.themes}
    drawn = [o for o in objects if o.id not in absent]
    shares = visible_shares(drawn)
    # what a holder holds up over its head hides no part of it that matters: an umbrella's box is mostly the air
    # round a thin handle, its canopy over the head ("a woman riding a bicycle holding an umbrella", seated lower)
    overhead: dict[str, set[str]] = {}
    for fr in description.frames:
        if fr.relation == Relation.ABOVE and is_holding(fr.verb) and fr.themes:
            overhead.setdefault(fr.themes[0], set()).add(fr.agent)
    for holder, held in overhead.items():
        if holder in shares:
            shares[holder] = visible_shares([o for o in drawn if o.id not in held])[holder]
    out = [o.id for o in drawn if o.id not in inside and shares[o.id] < 1.0 - MAX_COVERED]
    # objects the text does not relate stand apart: two cats on a bed piled on one spot read as one cat and a half.
    # What rests on or is held by something goes where its carrier goes (a phone in the hand of a man in front of a
    # house overlaps the house).
    related: dict[str, set[str]] = {o.id: set() for o in objects}
    carrier: dict[str, str] = {}
    for fr in description.frames:
        for t in fr.themes:
            if fr.agent in related and t in related:
                related[fr.agent].add(t)
                related[t].add(fr.agent)
        if fr.relation in (Relation.ON, Relation.IN) or is_holding(fr.verb):
            carrier.setdefault(fr.agent, fr.themes[0])
    for a, c in carrier.items():
        if a in related and c in related:
            related[a] |= related[c]
            for b in related[c]:
                related[b].add(a)
    boxes = np.array([o.box for o in drawn], dtype=float).reshape(-1, 4)
    overlap = overlap_matrix(boxes, boxes)  # the placement's own measure (a share of the smaller box)
    for k, a in enumerate(drawn):
        for m in range(k + 1, len(drawn)):
            if a.id not in out and drawn[m].id not in related[a.id] and overlap[k, m] > MAX_OTHERS_OVERLAP:
                out.append(a.id)
    return out


#: (size scale, size compression) of the placement attempts (see :func:`plan_layout`): the prior's sizes, the
#: same again with other samples, then smaller objects (more room to satisfy the relations), then sizes closer
#: to each other (room for relations between a large and a small object).
#: The size compression of the last placement attempts.
COMPRESSED_GAMMA = 0.5
ATTEMPTS = ((1.0, SIZE_GAMMA), (1.0, SIZE_GAMMA), (0.85, SIZE_GAMMA), (0.85, SIZE_GAMMA), (0.7, SIZE_GAMMA),
            (1.0, COMPRESSED_GAMMA), (0.7, COMPRESSED_GAMMA), (0.55, COMPRESSED_GAMMA))


@dataclass(frozen=True)
class PlacementPlan:
    """What placement needs besides the description: the objects' sizes and the relations sorted for the sampler."""

    entities: dict[str, Entity]
    constraints: list[Constraint]
    sizes: dict[str, tuple[float, float]]
    by_agent: dict[str, list[Constraint]]
    related: dict[str, set[str]]
    low_sky: set[str]
    lifted: set[str]
    standing: dict[str, set[str]]
    context: str
    absent: frozenset[str]
    order: list[str]
    held: dict[str, tuple[str, bool]]
    carriers: dict[str, str]
    unseen_constraints: list[Constraint]  # the constraints naming an object without a picture

    def scaled(self, factor: float) -> PlacementPlan:
        """The same plan with every object ``factor`` times its size (1 = as is)."""
        if factor == 1.0:
            return self
        return replace(self, sizes={k: (w * factor, h * factor) for k, (w, h) in self.sizes.items()})

    def ground_bound(self, priors: SpatialPriors) -> set[str]:
        """Ground objects free to stand on the ground (no relation lifts them): their foot stays in the band. What
        is under a thing on the wall stands on the floor below it (as the sampler stands it)."""
        return {k for k, e in self.entities.items()
                if not (priors.is_sky(e.label) or k in self.lifted or k in self.held
                        or any(c.relation in VERTICAL and not (c.relation == Relation.UNDER and hangs_on_wall(
                            self.entities[c.themes[0]].label)) for c in self.by_agent.get(k, [])))}

    def off_ground(self, objects: list[LayoutObject], priors: SpatialPriors) -> list[str]:
        """Ground objects free to stand on the ground (no relation lifts them) whose foot left the ground band."""
        out = []
        bound = self.ground_bound(priors)
        for o in objects:
            if o.id not in bound:
                continue
            top, _, bottom = ground_band(self.context, o.label, e.state if (e := self.entities.get(o.id)) else None)
            if not top - 1e-6 <= o.box[1] + o.box[3] <= bottom + 1e-6:
                out.append(o.id)
        return out

    def place(self, description: Description, priors: SpatialPriors, aspect: float, rng: np.random.Generator,
              params: PlacementParams) -> list[LayoutObject]:
        """Place every object in DRM order (eq. 4.4), then centre, order in depth and face the objects."""
        ents, constraints, sizes, by_agent, related = (self.entities, self.constraints, self.sizes, self.by_agent,
                                                      self.related)
        low_sky, lifted, standing, context, absent = (self.low_sky, self.lifted, self.standing, self.context,
                                                      self.absent)
        room = room_needed(self.order, constraints, sizes, {k: e.label for k, e in ents.items()})
        placed: dict[str, PlacedObject] = {}
        targets: dict[str, BoxTarget] = {}
        for node in self.order:
            if node == CONTEXT_NODE:
                continue
            e = ents[node]
            w, h = sizes[node]
            soft = sibling_constraints(node, constraints, placed, e.label.lower(), (w, h))
            rel = related[node] | {c.themes[0] for c in soft if c.relation in OVERLAPPING}
            # the second theme of "A between B and C" leaves room for A beside the first
            clear = [(placed[o].box, 1.3 * sizes[c.agent][0]) for c in constraints
                     if c.relation == Relation.BETWEEN and node in c.themes and c.agent not in placed
                     for o in c.themes if o != node and o in placed]
            # a drawn object makes room for drawn objects only (an absent one leaves no hole in the picture)
            others = placed if node in absent else {k: v for k, v in placed.items() if k not in absent}
            holder = None
            if node in self.held and self.held[node][0] in placed:
                holder = (placed[self.held[node][0]].box, self.held[node][1])
                rel = rel | {self.held[node][0]}  # a held thing overlaps its holder's hand
            # beside a group standing together: beside the group's box, as the check judges it
            cons, groups = group_constraints(by_agent.get(node, []), others, aspect)
            others, rel = {**others, **groups}, rel | set(groups)
            request = PlacementRequest(e.label, w, h, cons, frozenset(rel), room[node], soft,
                                       ground_band(context, e.label, e.state), frozenset(standing.get(node, ())),
                                       node in low_sky, clear, node in lifted, holder, self.carriers.get(node),
                                       box_target(priors, node, constraints, {k: v.label for k, v in ents.items()}))
            if node in absent:  # fitted to the drawn objects once they are all placed (below)
                continue
            if request.box is not None:
                targets[node] = request.box
            box = place_one(request, others, priors=priors, aspect=aspect, rng=rng, params=params)
            placed[node] = PlacedObject(node, e.label, box, priors.is_sky(e.label))
        for node in self.order:  # objects without a picture go where their relations put them, moving nothing
            if node in absent:
                e = ents[node]
                box = fit_unseen(node, e.label, sizes[node], description.frames, placed, aspect, rng, self.carriers)
                if box is None:  # related to nothing placed: where the sampler puts a free object
                    request = PlacementRequest(e.label, *sizes[node], band=ground_band(context, e.label, e.state))
                    box = place_one(request, placed, priors=priors, aspect=aspect, rng=rng, params=params)
                placed[node] = PlacedObject(node, e.label, box, priors.is_sky(e.label))
        centre_horizontally(placed, aspect, frozenset(absent))
        toward_learned_height(placed, targets, self.ground_bound(priors), context, frozenset(absent),
                              {k: e.state for k, e in self.entities.items()})
        # the drawn objects' drawing order first; an object without a picture slots in where its relations say
        z = z_order({k: placed[k] for k in self.order if k in placed}, [*constraints, *self.unseen_constraints],
                    [(thing, holder) for thing, (holder, _) in self.held.items()])
        sides = facing_sides(placed, description.frames, description.facings, priors)
        objects = [LayoutObject(id=e.id, label=e.label, box=to_norm(placed[e.id].box, aspect), z=z[e.id],
                                facing=sides[e.id], properties=tuple(e.properties)) for e in description.entities]
        return objects


def toward_learned_height(placed: dict[str, PlacedObject], targets: Mapping[str, BoxTarget],
                          ground_bound: Collection[str], context: str, absent: frozenset[str] = frozenset(),
                          states: Mapping[str, str | None] | None = None) -> float:
    """Shift the whole layout up or down (in place) towards the height the box prior gives its objects in a
    picture, as far as the ground band and the canvas allow; the shift (canvas heights) is returned.

    The shift wanted is the mean of ``target.cy - centre y`` over the drawn objects with a learned box
    (``targets``), each weighted by its category's evidence ``n / (n + BOX_BACKOFF_WEIGHT)`` as the sizes are
    (:func:`~app.layout.sizing.toward_picture_sizes`). It keeps every relation (the predicates judge relative
    positions only, like :func:`~app.layout.arrangement.centre_horizontally`), every foot of ``ground_bound``
    inside its ground band, a sky object above the band it was above, and every drawn object on the canvas. Why:
    the greedy placement stands a stack's base on the ground line and puts its load on top, where a photo of "a
    cat on top of a chair" has the pair in the middle of the picture (NSR-1K's COCO boxes): the pair's centre sat
    0.1 - 0.15 canvas heights above the pictures'."""
    num = den = 0.0
    for k, t in targets.items():
        if k in placed and k not in absent and t.n > 0:
            w = t.n / (t.n + BOX_BACKOFF_WEIGHT)
            b = placed[k].box
            num += w * (t.cy - float(b[1] + b[3] / 2))
            den += w
    if den == 0.0:
        return 0.0
    lo, hi = -math.inf, math.inf  # the shifts allowed
    for k, p in placed.items():
        if k in absent:
            continue
        y, h = float(p.box[1]), float(p.box[3])
        lo, hi = max(lo, -y), min(hi, 1.0 - (y + h))
        top, _, bottom = ground_band(context, p.label, (states or {}).get(k))
        if k in ground_bound:
            lo, hi = max(lo, top - (y + h)), min(hi, bottom - (y + h))
        elif p.sky and y + h <= top:
            hi = min(hi, top - (y + h))
    if lo > hi:  # already outside what is allowed (a relation won over the band): leave it as it is
        return 0.0
    dy = min(max(num / den, lo), hi)
    for p in placed.values():
        p.box = p.box + np.array([0.0, dy, 0.0, 0.0])
    return dy


def group_constraints(constraints: Sequence[Constraint], placed: dict[str, PlacedObject], aspect: float
                      ) -> tuple[list[Constraint], dict[str, PlacedObject]]:
    """An agent's next_to / near / on constraints to two or more placed objects of one kind that stand together,
    as one constraint to the group's box (:func:`~app.layout.predicates.theme_groups`, as the check judges them:
    "a horse next to three sheep" stands beside the flock), with the group boxes as placed objects to add."""
    by_kind: dict[tuple[Relation, str], list[Constraint]] = {}
    for c in constraints:
        if c.relation in GROUPED and len(c.themes) == 1 and c.themes[0] in placed:
            by_kind.setdefault((c.relation, placed[c.themes[0]].label), []).append(c)
    out, groups = list(constraints), {}
    for (rel, label), cs in by_kind.items():
        members = list(dict.fromkeys(c.themes[0] for c in cs))
        boxes = np.array([placed[m].box for m in members])
        if len(members) < 2 or not together(boxes, aspect):
            continue
        gid = "group of " + ", ".join(members)
        groups[gid] = PlacedObject(gid, label, union_box(boxes), placed[members[0]].sky)
        out = [c for c in out if c not in cs] + [Constraint(cs[0].agent, rel, (gid,), cs[0].frame)]
    return out, groups


#: Scales of an unseen object's own size tried by :func:`fit_unseen` (it is not drawn: only its relations count).
UNSEEN_SCALES = (0.15, 0.25, 0.4, 0.6, 0.8, 1.0, 1.3, 1.7, 2.2, 3.0)


def fit_unseen(node: str, label: str, size: tuple[float, float], frames: Sequence[RelationFrame],
               placed: dict[str, PlacedObject], aspect: float, rng: np.random.Generator,
               carried_by: dict[str, str] | None = None) -> np.ndarray | None:
    """The box (canvas units) of an object the library has no picture of, fitted to its relations with the
    objects placed so far, or None when it relates to none of them.

    Nothing drawn is moved for it (a dog "in a restroom" stands where the drawing needs it; the restroom's box
    goes around the dog), and since it is not drawn its size is free: it is scaled as far as its relations need
    (a restroom around two dogs, sprinkles small enough to lie on a donut), staying near its own size when it
    can. Its relations are judged by the same predicates as every other (:func:`violation`, margin 0, the
    placement margin preferred); one that no box satisfies is reported unsatisfied by the check. ``carried_by``:
    each object's carrier (:func:`carriers`): what rests on this one is in front of / behind things where it is."""
    carried_by = carried_by or {}
    terms: list[tuple[Relation, str, tuple[str, ...], bool]] = []  # (relation, other ids, node is the agent)
    for fr in frames:
        if fr.agent == node and all(t in placed for t in fr.themes):
            terms.append((fr.relation, fr.agent, fr.themes, True))
        elif (carried_by.get(fr.agent) == node and fr.relation in DEPTH and len(fr.themes) == 1
              and fr.themes[0] in placed):  # in front of / behind is judged where the carrier is (the check)
            terms.append((fr.relation, node, fr.themes, True))
        elif node in fr.themes and fr.agent in placed and fr.relation != Relation.BETWEEN:
            terms.append((fr.relation, fr.agent, fr.themes, False))
    if not terms:
        return None
    others = sorted({i for _, a, ts, _ in terms for i in (a, *ts) if i != node})
    rboxes = np.array([placed[i].box for i in others])
    lo, hi = rboxes[:, :2].min(axis=0), (rboxes[:, :2] + rboxes[:, 2:]).max(axis=0)
    w0, h0 = size
    # sizes: its own scaled, the related objects' own, and their union (a room around everything in it)
    sizes = [(w0 * s, h0 * s) for s in UNSEEN_SCALES]
    sizes += [(b[2] * s, b[3] * s) for b in rboxes for s in (0.3, 0.6, 1.3)]
    sizes += [((hi - lo)[0] * s, (hi - lo)[1] * s) for s in (1.05, 1.3)]
    sizes_a = np.minimum(np.array(sizes), [aspect, 1.0])
    n = 1200
    pick_size = sizes_a[rng.integers(0, len(sizes_a), n)]
    pick_other = rboxes[rng.integers(0, len(rboxes), n)]
    reach = (pick_other[:, 2:] + pick_size) * 0.75
    centres = pick_other[:, :2] + pick_other[:, 2:] / 2 + rng.uniform(-1.0, 1.0, (n, 2)) * reach
    centres = np.concatenate([centres, np.repeat(((lo + hi) / 2)[None, :], len(sizes_a), axis=0)])
    whs = np.concatenate([pick_size, sizes_a])

    def boxes_of(c: np.ndarray, wh: np.ndarray) -> np.ndarray:
        xy = np.minimum(np.maximum(c - wh / 2, 0.0), [aspect, 1.0] - wh)
        return np.concatenate([xy, wh], axis=1)

    def cost(boxes: np.ndarray, margin: float) -> np.ndarray:
        v = np.zeros(len(boxes))
        for rel, agent, themes, is_agent in terms:
            grounded = not any(placed[i].sky for i in (agent, *themes) if i != node)
            if is_agent:
                v += violation(rel, boxes, [placed[t].box for t in themes], margin=margin, aspect=aspect,
                               grounded=grounded, hang_lowest=hang_lowest(placed[themes[0]].label),
                               wall=hangs_on_wall(placed[themes[0]].label))
            else:
                agent_boxes = np.broadcast_to(placed[agent].box, boxes.shape)
                v += violation(rel, agent_boxes, [boxes], margin=margin, aspect=aspect, grounded=grounded,
                               hang_lowest=hang_lowest(label), wall=hangs_on_wall(label))
        return v

    boxes = boxes_of(centres, whs)
    check = cost(boxes, 0.0)
    for step in (0.08, 0.03, 0.01):  # refine around the least violating candidates, in place and size
        if (check <= 1e-9).sum() >= 8:
            break
        best = np.argsort(check, kind="stable")[:12]
        c2 = np.repeat(centres[best], 12, axis=0) + rng.normal(0.0, step, (len(best) * 12, 2))
        wh2 = np.repeat(whs[best], 12, axis=0) * np.exp(rng.normal(0.0, 3 * step, (len(best) * 12, 1)))
        wh2 = np.minimum(wh2, [aspect, 1.0])
        b2 = boxes_of(c2, wh2)
        centres, whs, boxes = np.concatenate([centres, c2]), np.concatenate([whs, wh2]), np.concatenate([boxes, b2])
        check = np.concatenate([check, cost(b2, 0.0)])
    ok = check <= 1e-9
    if not ok.any():
        return boxes[int(np.argmin(check))]
    idx = np.flatnonzero(ok)
    # the clear case of each relation first, then what rests on something on its support line, then its own size
    own = np.abs(np.log(whs[idx, 0] / w0)) + np.abs(np.log(whs[idx, 1] / h0))
    score = 10.0 * np.minimum(cost(boxes[idx], 1.0), 1.0) + 0.3 * own
    for rel, agent, themes, is_agent in terms:
        if rel == Relation.ON:
            b = boxes[idx]
            if is_agent:
                t = placed[themes[0]].box
                off = b[:, 1] + b[:, 3] - (t[1] + SUPPORT_DEPTH.get(placed[themes[0]].label.lower(), 0.0) * t[3])
            else:
                a = placed[agent].box
                off = a[1] + a[3] - (b[:, 1] + SUPPORT_DEPTH.get(label.lower(), 0.0) * b[:, 3])
            score = score + 20.0 * np.abs(off)
    return boxes[idx[int(np.argmin(score))]]
