"""Object sizes on the canvas (section 4.4.2).

Ground objects keep the compressed ratios of their typical sizes in metres (learned clipart sizes, else the
size table; reshaped to the aspect their picture is drawn in) on one scene scale (:func:`scene_scale`): the
tallest takes at most :data:`MAX_GROUND_HEIGHT` of the canvas height, chains of objects beside or on top of
each other fit. The scene fills the picture as a photo of it would: NSR-1K's COCO boxes are 0.46 x 0.41 of
the picture on average (two objects together 0.79 x 0.61), about twice what a scale fitted to a whole room
gave (its objects took 0.23 x 0.27); a lone object becomes the picture's subject, a small one (a cup) still
drawn smaller than a large one (a dog). The compression adapts so that the smallest object stays
recognisable (:data:`MIN_VISIBLE_SIDE`): the large one shrinks instead. Sky objects (sun, cloud, bird,
airplane, kite...) use picture-relative sizes. Size adjectives scale an object
(:data:`app.layout.kinds.SIZE_WORDS`). Where these sizes leave a stated relation no room, placement
(:func:`app.layout.placement.plan_layout`) tries again with smaller objects.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Collection, Mapping, Sequence
from dataclasses import replace

import numpy as np

from app.language.lexicon import FOOD_CLASS_WORDS, YOUNG_ANIMAL_WORDS
from app.language.model import LYING, Entity, Relation
from app.layout.drm import Constraint
from app.layout.kinds import (
    FLAT_WHEN_STOOD_ON,
    OVERHEAD_CLEAR,
    PORTION_MAX_M,
    ROOM_BENEATH,
    SIZE_WORDS,
    SUPPORT_DEPTH,
    YOUNG_SIZE,
    hang_line,
    hangs_on_wall,
    label_group,
    overhead_rise,
)
from app.layout.priors import BOX_BACKOFF_WEIGHT, SpatialPriors, box_target
from app.layout.relation_groups import OVERLAPPING

MAX_GROUND_HEIGHT = 0.9
#: Hard floor of an object's shorter side (canvas heights), after size adjectives.
MIN_SIDE = 0.05
#: The size (geometric mean of the sides, canvas heights) below which a ground object is not recognisable.
MIN_VISIBLE_SIDE = 0.1
#: A lone ground object is drawn at most at the scale where an object this tall (metres) takes
#: MAX_GROUND_HEIGHT: "a dog" alone fills the picture, "a cup" alone is a close-up that still reads as small.
REFERENCE_HEIGHT_M = 0.3
#: Objects standing side by side take at most this share of the canvas width together (they may also step
#: forward or back inside the ground band).
ROW_FILL = 0.85
#: A chain of objects beside or on top of each other spans at most this share of the canvas.
CHAIN_FILL = 0.9
#: All ground objects together cover at most this share of the canvas.
AREA_FILL = 0.8
#: A thing above another and that other together take at most this share of the canvas height: the lower one stands
#: in the ground band, whose top is 0.72 - 0.76 of the height down (app.layout.kinds.GROUND_BANDS; a cup placed
#: first steps back to it, towards its learned box on a table), and "above" with the placement margin overlaps
#: them a little. At 0.8 "a mirror hangs above a cup" still had the cup beside the mirror at 2 seeds of 3.
ABOVE_FILL = 0.72
#: A holder with what it holds up over its head (a balloon, a kite, an umbrella's canopy) takes at most this share of
#: the canvas height: the holder stands on the ground line, 0.83 - 0.84 of the height down (0.96 on the sea shore),
#: and what it holds reaches up to near the canvas top. Two girls 0.9 of the height tall left their balloons no room
#: over their heads, and the balloons were drawn over their faces.
OVERHEAD_FILL = 0.76
#: With several objects, the widest takes at most this share of the canvas width.
WIDEST_FILL = 0.7
#: A support is drawn at least this share of the width of what rests on it.
SUPPORT_WIDTH_SHARE = 0.8
#: Lowest size compression tried to keep the smallest object visible.
MIN_SIZE_GAMMA = 0.3
#: Sizes in metres are compressed (each side times sqrt(w h) ** (SIZE_GAMMA - 1)) before scaling: ratios
#: shrink a little (a cup next to a table stays visible, as in a drawing), their order is kept.
SIZE_GAMMA = 0.8


#: The largest share of its container's width and height a thing in it is drawn at.
CONTAINED_SHARE = 0.7
#: Several things in one container are drawn in a row, each overlapping the one before by this share of its width
#: at most (fruit in a bowl lies against each other): the row's width is the widest one's plus this share of the
#: others' (:func:`packed_width`; several on one support: app.layout.placement.carry_loads).
PACKED_SHARE = 0.75


def packed_width(widths: Sequence[float]) -> float:
    """The width of a row of things lying against each other in one container: the widest whole, the others
    :data:`PACKED_SHARE` of theirs ("three oranges in a bowl" need a bowl wider than one orange). One thing: its
    own width."""
    return max(widths) + PACKED_SHARE * (sum(widths) - max(widths)) if widths else 0.0


def _loads(constraints: Sequence[Constraint], relation: Relation, ids: Collection[str],
           only: Collection[str] | None = None) -> dict[str, list[str]]:
    """Theme -> the agents ``relation`` it (each once, in the constraints' order), both among ``ids``; ``only``
    keeps the agents among it."""
    out: dict[str, list[str]] = {}
    for c in constraints:
        if (c.relation == relation and len(c.themes) == 1 and c.agent in ids and c.themes[0] in ids
                and (only is None or c.agent in only) and c.agent not in out.get(c.themes[0], [])):
            out.setdefault(c.themes[0], []).append(c.agent)
    return out


def size_factor(properties: Sequence[str], factors: Mapping[str, float] = SIZE_WORDS) -> float:
    """The product of the scale factors of the size adjectives among ``properties`` (others count 1)."""
    f = 1.0
    for p in properties:
        f *= factors.get(p.lower(), 1.0)
    return f


def as_food(entity: Entity) -> bool:
    """Is ``entity`` drawn for a class word of food ("seafood", "a meal", "fruits": its text is that word)?"""
    words = entity.text.lower().split()
    last = words[-1] if words else ""
    return last in FOOD_CLASS_WORDS or last.removesuffix("s") in FOOD_CLASS_WORDS


def entity_size_m(entity: Entity, priors: SpatialPriors, real: bool) -> tuple[float, float]:
    """(w, h) in metres of a ground object as drawn (its picture's aspect): its kind's typical size, and for a
    member drawn for a class word of food a portion at most :data:`~app.layout.kinds.PORTION_MAX_M` across (the
    octopus of "a tray of seafood" is food on the tray, not the 0.6 m animal); a young animal drawn with the adult's
    picture ("a puppy") at :data:`~app.layout.kinds.YOUNG_SIZE` of it."""
    w, h = priors.drawn_size(entity.label, priors.size_m(entity.label, real))
    if as_food(entity) and max(w, h) > PORTION_MAX_M:
        f = PORTION_MAX_M / max(w, h)
        w, h = w * f, h * f
    words = entity.text.lower().split()
    if words and words[-1] in YOUNG_ANIMAL_WORDS:
        w, h = w * YOUNG_SIZE, h * YOUNG_SIZE  # "a puppy" is drawn as a dog, a young one's size
    return w, h


def hang_room(entities: Sequence[Entity]) -> dict[str, float]:
    """id -> share of each object's height below the line a thing hanging from it hangs from (``hang_line``)."""
    return {e.id: 1.0 - hang_line(e.label) for e in entities}


def _chain(metres: dict[str, tuple[float, ...]], constraints: Sequence[Constraint], axis: int,
           forward: frozenset[Relation], backward: frozenset[Relation],
           support_depth: Mapping[str, float] | None = None, beneath: Mapping[str, float] | None = None,
           start: str | None = None) -> float:
    """Longest chain of extents along one axis through the ordering relations (e.g. a stack of ``on``); from
    ``start`` down when given (the holder and what carries it).

    A thing ``on`` a theme rests on its support line (``support_depth``: id -> share of its height from its top,
    a bed's mattress 0.4 down), so the part of the theme above that line is not added to the stack. A thing
    hanging from a theme (vertical axis) hangs from its hang line (``beneath``: id -> share of its height below
    that line, a tree's 0.6 under its crown), so that part of the theme is not added either."""
    nxt: dict[str, dict[str, float]] = {k: {} for k in metres}
    depth_of = support_depth or {}
    below_of = beneath or {}
    for c in constraints:
        a, b = c.agent, c.themes[0]
        if a not in metres or b not in metres:
            continue
        if c.relation in forward:
            shared = depth_of.get(b, 0.0) * metres[b][axis] if c.relation == Relation.ON else 0.0
            nxt[a][b] = max(nxt[a].get(b, 0.0), shared)
        elif c.relation in backward:
            nxt[b].setdefault(a, 0.0)
        elif c.relation == Relation.HANGING_FROM and axis == 1:  # the theme above, from its hang line down
            nxt[b][a] = max(nxt[b].get(a, 0.0), below_of.get(b, 0.0) * metres[b][axis])
    memo: dict[str, float] = {}

    def longest(k: str, depth: int = 0) -> float:
        if k in memo:
            return memo[k]
        if depth > len(metres):  # cannot happen for consistent frames
            return 0.0
        memo[k] = metres[k][axis] + max((longest(j, depth + 1) - shared for j, shared in nxt[k].items()),
                                        default=0.0)
        return memo[k]

    return longest(start) if start is not None and start in metres else max(longest(k) for k in metres)


def scene_scale(metres: dict[str, tuple[float, ...]], constraints: Sequence[Constraint], aspect: float,
                max_ground_height: float = MAX_GROUND_HEIGHT, support_depth: Mapping[str, float] | None = None,
                beneath: Mapping[str, float] | None = None, fill: float = 1.0) -> float:
    """Canvas units per metre of the ground objects.

    The largest scale at which the tallest object is at most ``max_ground_height``, the widest at most
    :data:`WIDEST_FILL` of the canvas width (when there are several), every chain of objects beside / on top
    of each other fits (:data:`CHAIN_FILL` of the canvas), side by
    side they take at most :data:`ROW_FILL` of its width, and all objects together cover at most
    :data:`AREA_FILL` of it.

    ``fill`` (the box prior's calibrated fill, :attr:`~app.layout.priors.BoxPrior.fill`) lets the widest out by
    that factor, to :data:`CHAIN_FILL` at most: a photo's sofa beside a cat takes more of the width than a third
    of the canvas. The other caps stay. Objects side by side must keep room to stand apart (letting the row cap
    out too made more relations of crowded COCO captions fail, 0.982 -> 0.976), and a stack must fit between its
    foot and the canvas top (letting the vertical chain out sank a boy standing on a horse into its back and a
    dog into the suitcase it lies on).
    """
    hmax = max(v[1] for v in metres.values())
    wmax = max(v[0] for v in metres.values())
    lateral = _chain(metres, constraints, 0, frozenset({Relation.LEFT_OF, Relation.NEXT_TO}),
                     frozenset({Relation.RIGHT_OF}))
    vertical = _chain(metres, constraints, 1, frozenset({Relation.ON, Relation.ABOVE}),
                      frozenset({Relation.BELOW, Relation.UNDER}), support_depth, beneath)
    for c in constraints:  # B, A and C side by side for "A between B and C"
        if c.relation == Relation.BETWEEN and all(t in metres for t in (c.agent, *c.themes)):
            lateral = max(lateral, sum(metres[t][0] for t in (c.agent, *c.themes)))
    area = sum(v[0] * v[1] for v in metres.values())
    # objects side by side on the ground (not on / in / in front of another one) share the canvas width
    stacked = {c.agent for c in constraints if c.relation in OVERLAPPING}
    # nor what is above another (a clock above a bed, a lamp over a table): it is over the row, not in it
    stacked |= {c.agent for c in constraints if c.relation == Relation.ABOVE}
    stacked |= {c.themes[0] for c in constraints if c.relation == Relation.BELOW}
    row = sum(v[0] for k, v in metres.items() if k not in stacked) or wmax
    s = min(max_ground_height / hmax, CHAIN_FILL * aspect / lateral, CHAIN_FILL / vertical,
            math.sqrt(AREA_FILL * aspect / area), ROW_FILL * aspect / row)
    if len(metres) > 1:
        s = min(s, min(fill * WIDEST_FILL, CHAIN_FILL) * aspect / wmax)
    return s


def _ground_sizes(metres_raw: dict[str, tuple[float, float]], factor: dict[str, float],
                  constraints: Sequence[Constraint], aspect: float, max_ground_height: float,
                  gamma: float, support_depth: Mapping[str, float] | None = None,
                  beneath: Mapping[str, float] | None = None) -> dict[str, tuple[float, float]]:
    """Canvas (w, h) of the ground objects, without their size adjectives, for one compression ``gamma``."""
    metres = {}
    for k, (w, h) in metres_raw.items():
        g = math.sqrt(w * h) ** (gamma - 1.0) * factor[k]  # keeps the aspect ratio
        metres[k] = (w * g, h * g)
    s = scene_scale(metres, constraints, aspect, max_ground_height, support_depth, beneath)
    # a lone small object is not blown up to the canvas: at most the scale of a REFERENCE_HEIGHT_M object
    s = min(s, max_ground_height / REFERENCE_HEIGHT_M ** gamma)
    # the scale comes from the adjusted sizes (so "a big dog" next to a cat stays bigger than it); the
    # adjective is applied again by the caller (so "a big dog" alone is drawn bigger than "a dog")
    return {k: (w / factor[k] * s, h / factor[k] * s) for k, (w, h) in metres.items()}


def object_sizes(entities: Sequence[Entity], constraints: Sequence[Constraint], priors: SpatialPriors,
                 aspect: float, max_ground_height: float = MAX_GROUND_HEIGHT,
                 gamma: float = SIZE_GAMMA, overhead: Collection[str] = ()) -> dict[str, tuple[float, float]]:
    """(w, h) in canvas units per entity id (see the module docstring; ``overhead``: things held up over their
    holder, which :func:`stack_fitted` leaves in the hand).

    Ground objects: typical sizes in metres, compressed by ``gamma`` (each side times sqrt(w h) ** (gamma - 1))
    and put on one scene scale. ``gamma`` starts at :data:`SIZE_GAMMA` (or the ``gamma`` given); when the
    smallest object would then be drawn smaller than :data:`MIN_VISIBLE_SIDE` (a dog beside a bus, a cup on a
    table, a castle beside a cup), ``gamma`` is lowered (bisection, down to :data:`MIN_SIZE_GAMMA`) until it is
    not: the ratios shrink, their order is kept, the large object gives up size rather than the small one
    becoming a speck.
    """
    factor = {e.id: size_factor(e.properties) for e in entities}
    entity_label = {e.id: e.label for e in entities}
    ground = [e for e in entities if not priors.is_sky(e.label)]
    real = not all(priors.learned_size(e.label) for e in ground)  # one scale of metres for all (see size_m)
    metres_raw = {e.id: entity_size_m(e, priors, real) for e in ground}
    stood_on = {c.themes[0] for c in constraints if c.relation == Relation.ON and len(c.themes) == 1}
    for e in ground:  # a board something stands on lies flat: its box wide, so its lying picture is drawn
        if e.id in stood_on and e.label.lower() in FLAT_WHEN_STOOD_ON and metres_raw[e.id][1] > metres_raw[e.id][0]:
            metres_raw[e.id] = metres_raw[e.id][::-1]
    # what is in a container is drawn inside it (at most CONTAINED_SHARE of it, below), so the scene scale is
    # set by its contained size: "a bus in a suitcase", "people in a frisbee" had the scale fitted to the bus
    # or the crowd standing apart, and the suitcase the bus was then shrunk into was drawn 0.1 of the canvas.
    # Not what is in several things: "a woman laying in a bunch of purses and shoes" lies among them
    # Several things in one container fit in it side by side (packed_width)
    containers = Counter(c.agent for c in constraints if c.relation == Relation.IN)
    single = {k for k, n in containers.items() if n == 1}
    for box, inside in _loads(constraints, Relation.IN, metres_raw, single).items():
        wb, hb = metres_raw[box]
        row = packed_width([metres_raw[k][0] for k in inside])
        for k in inside:
            w, h = metres_raw[k]
            f = min(1.0, CONTAINED_SHARE * wb / row, CONTAINED_SHARE * hb / h)
            metres_raw[k] = (w * f, h * f)
    sizes: dict[str, tuple[float, float]] = {}
    if metres_raw:
        def smallest(sz: dict[str, tuple[float, float]]) -> float:  # geometric mean: a bottle may be thin
            return min(math.sqrt(w * h) for w, h in sz.values())

        args = (metres_raw, factor, constraints, aspect, max_ground_height)
        depth = {e.id: SUPPORT_DEPTH.get(e.label.lower(), 0.0) for e in ground}  # where a load rests on it
        below = hang_room(ground)
        sizes = _ground_sizes(*args, gamma, depth, below)
        if smallest(sizes) < MIN_VISIBLE_SIDE and gamma > MIN_SIZE_GAMMA:
            lo_sizes = _ground_sizes(*args, MIN_SIZE_GAMMA, depth, below)
            if smallest(lo_sizes) < MIN_VISIBLE_SIDE:
                sizes = lo_sizes
            else:
                lo, hi = MIN_SIZE_GAMMA, gamma  # invariant: lo visible, hi not
                for _ in range(8):
                    mid = (lo + hi) / 2
                    if smallest(_ground_sizes(*args, mid, depth, below)) >= MIN_VISIBLE_SIDE:
                        lo = mid
                    else:
                        hi = mid
                sizes = _ground_sizes(*args, lo, depth, below)
    sizes = toward_picture_sizes(sizes, ground, constraints, priors, aspect, max_ground_height)
    for e in entities:
        w, h = sizes.get(e.id) or priors.drawn_size(e.label, priors.sky_size(e.label))
        w, h = w * factor[e.id], h * factor[e.id]
        # keep inside the canvas, and visible
        shrink = min(1.0, 0.95 * aspect / w, 0.95 / h)
        w, h = w * shrink, h * shrink
        grow = max(1.0, MIN_SIDE / max(min(w, h), 1e-9))
        grow = min(grow, 0.95 * aspect / w, 0.95 / h)
        sizes[e.id] = (w * grow, h * grow)
    # an odd support is drawn anyway, scaled up to carry what the sentence puts on it ("an elephant sitting on a
    # chair", "a cat on a hot dog"): at least SUPPORT_WIDTH_SHARE of its load's width
    for c in constraints:
        if c.relation != Relation.ON or c.themes[0] not in sizes:
            continue
        (w, h), (wb, hb) = sizes[c.agent], sizes[c.themes[0]]
        if priors.is_sky(entity_label[c.themes[0]]):  # a load on a flier ("a bottle on a bird") is at its scale
            f = min(1.0, wb / w, hb / h)
            sizes[c.agent] = (max(w * f, MIN_SIDE), max(h * f, MIN_SIDE))
        else:
            f = max(1.0, SUPPORT_WIDTH_SHARE * w / wb)
            f = min(f, 0.95 * aspect / wb, 0.6 / hb)
            if f > 1.0:
                sizes[c.themes[0]] = (wb * f, hb * f)
    # containment needs the sizes to agree: A in B smaller than B (several in B side by side in it), A around B
    # larger, A under a table small enough to fit beneath it
    rows = {box: packed_width([sizes[k][0] for k in inside])
            for box, inside in _loads(constraints, Relation.IN, sizes).items()}
    for c in constraints:
        beneath = ROOM_BENEATH.get(entity_label.get(c.themes[0], "").lower()) if c.themes else None
        if c.relation == Relation.UNDER and beneath is not None and c.themes[0] in sizes:
            (w, h), (wb, hb) = sizes[c.agent], sizes[c.themes[0]]
            f = min(1.0, 0.95 * beneath * hb / h, 0.9 * wb / w)
            sizes[c.agent] = (max(w * f, MIN_SIDE), max(h * f, MIN_SIDE))
        elif c.relation == Relation.IN and c.themes[0] in sizes:
            (w, h), (wb, hb) = sizes[c.agent], sizes[c.themes[0]]
            f = min(1.0, CONTAINED_SHARE * wb / max(rows.get(c.themes[0], w), w), CONTAINED_SHARE * hb / h)
            sizes[c.agent] = (w * f, h * f)
        elif c.relation == Relation.AROUND and c.themes[0] in sizes:
            (w, h), (wb, hb) = sizes[c.agent], sizes[c.themes[0]]
            f = max(1.0, 1.3 * wb / w, 1.3 * hb / h)
            f = min(f, 0.95 * aspect / w, 0.95 / h)
            sizes[c.agent] = (w * f, h * f)
    return lying_fitted(stack_fitted(sizes, ground, constraints, overhead,
                                     {k: overhead_rise(entity_label[k]) for k in overhead if k in entity_label}),
                        ground, aspect)


#: People lying on the ground, with the animals lying there, take at most this share of the canvas width together.
LYING_ROW_FILL = 0.75


def lying_fitted(sizes: dict[str, tuple[float, float]], ground: Sequence[Entity], aspect: float
                 ) -> dict[str, tuple[float, float]]:
    """``sizes`` with the ground objects scaled down together (proportions kept) until the people lying on the
    ground side by side fit :data:`LYING_ROW_FILL` of the canvas width: a person's box is sized standing and the
    scene stage lays the body down at that stature (app.scene.in_setting), so "four people lying on the beach" at
    their standing size had room to lay one, and three stood. A lying person takes its stature, a lying animal its
    own width; never below recognisable (:data:`MIN_VISIBLE_SIDE`)."""
    lying = [e for e in ground if e.state == LYING and e.id in sizes]
    people = [e.id for e in lying if label_group(e.label) == "person"]
    if len(people) < 2:
        return sizes  # one lies along the canvas, as tall as it stood
    row = sum(sizes[k][1] for k in people) + sum(sizes[e.id][0] for e in lying if e.id not in people)
    return _shrunk_together(sizes, [e.id for e in ground if e.id in sizes], LYING_ROW_FILL * aspect / row)


def _shrunk_together(sizes: dict[str, tuple[float, float]], ids: Sequence[str], f: float,
                     also: Collection[str] = ()) -> dict[str, tuple[float, float]]:
    """``sizes`` with those of ``ids`` (and ``also``) times ``f`` when it is below 1, but no further than where the
    smallest of ``ids`` stops being recognisable (:data:`MIN_VISIBLE_SIDE`); ``sizes`` itself when nothing shrinks."""
    if f >= 1.0:
        return sizes
    smallest = min(math.sqrt(sizes[k][0] * sizes[k][1]) for k in ids)
    f = max(f, min(1.0, MIN_VISIBLE_SIDE / smallest))
    if f >= 1.0:
        return sizes
    out = dict(sizes)
    for k in {*ids, *also}:
        out[k] = (sizes[k][0] * f, sizes[k][1] * f)
    return out


def stack_fitted(sizes: dict[str, tuple[float, float]], ground: Sequence[Entity],
                 constraints: Sequence[Constraint], overhead: Collection[str] = (),
                 rise: Mapping[str, float] | None = None) -> dict[str, tuple[float, float]]:
    """``sizes`` with the ground objects scaled down together (proportions kept) until every vertical chain of
    them (a load on its support, the support on its own...; :func:`_chain` as :func:`scene_scale` measures it)
    fits :data:`CHAIN_FILL` of the canvas height, the cap :func:`scene_scale` puts on it, never below the size
    where the smallest stops being recognisable (:data:`MIN_VISIBLE_SIDE`).

    Why: the scene scale fits the chains of the objects' own sizes, but an odd support is grown afterwards to
    carry its load (a banana under a dog, a keyboard under a bicycle, a toothbrush under a refrigerator: 3 to 5
    times its height) and a size adjective scales an object after it. The stack was then taller than the canvas
    (1.2 - 1.3 canvas heights), so the sampler put the load's foot down at the bottom of the support, which ``on``
    still accepts: the dog stood over the banana, the refrigerator hid the toothbrush. In 400 swapped COCO captions
    34 / 21 / 11 of 135 ``on`` relations to a support without a seat line sank the load more than 0.15 / 0.3 / 0.5
    of the support's height into it; with the stack fitted, 30 / 13 / 5. (The NSR-1K photos of "a cat laying on
    top of a keyboard" overlap the two boxes, so their IoU rewarded the sunk cat: 0.162 -> 0.155 of natural-prompt
    boxes over 0.5.)

    What a holder holds up over its head (``overhead``; ``rise``: id -> the share of its height over the head,
    :func:`~app.layout.kinds.overhead_rise`) counts on top of its holder's chain: the holder, what it stands or sits
    on and that part of the held thing together fit :data:`OVERHEAD_FILL`, the held thing shrinking with them (a
    balloon at its sky size beside girls shrunk alone to make room for it was a third of their height)."""
    ids = [e.id for e in ground if e.id in sizes]
    if not ids:
        return sizes
    depth = {e.id: SUPPORT_DEPTH.get(e.label.lower(), 0.0) for e in ground}
    ground_sizes = {k: sizes[k] for k in ids}
    up, down = frozenset({Relation.ON, Relation.ABOVE}), frozenset({Relation.BELOW, Relation.UNDER})
    vertical = _chain(ground_sizes, constraints, 1, up, down, depth, hang_room(ground))
    f = CHAIN_FILL / vertical if len(ids) > 1 else 1.0
    # one thing above another is drawn clear over it, and the lower one stands on the ground line, not on the canvas
    # bottom: their chain fits ABOVE_FILL ("a mirror hangs above a cup" at CHAIN_FILL reached the floor, and the
    # cup stood beside it); a flier above a ground object needs the room over it ("a kite above a tree")
    # (not what is held up over its holder: the umbrella's handle is in the hand, over the body)
    clear = [c for c in constraints if c.relation in (Relation.ABOVE, Relation.BELOW) and len(c.themes) == 1
             and (c.agent if c.relation == Relation.ABOVE else c.themes[0]) not in overhead]
    # under a thing on the wall is below it, clear of it ("a dog under a clock")
    on_wall = {e.id for e in ground if hangs_on_wall(e.label)}
    clear += [replace(c, relation=Relation.BELOW) for c in constraints
              if c.relation == Relation.UNDER and len(c.themes) == 1 and c.themes[0] in on_wall]
    if clear:
        stacked = _chain(ground_sizes, clear, 1, frozenset({Relation.ABOVE}), frozenset({Relation.BELOW}), depth)
        if stacked > max(h for _, h in ground_sizes.values()):  # an above chain of two or more ground objects
            f = min(f, ABOVE_FILL / stacked)
        for c in clear:
            flier, low = (c.agent, c.themes[0]) if c.relation == Relation.ABOVE else (c.themes[0], c.agent)
            if flier in sizes and flier not in ground_sizes and low in ground_sizes:
                f = min(f, max(ABOVE_FILL - sizes[flier][1], 0.0) / ground_sizes[low][1])
    held_up = [c for c in constraints if c.relation == Relation.ABOVE and len(c.themes) == 1 and c.agent in overhead
               and c.agent in sizes and c.themes[0] in ground_sizes]
    if held_up:  # the holder's chain: the holder on what carries it ("a girl on a motorcycle holding a balloon")
        carrying = [c for c in constraints if c.relation == Relation.ON]
        for c in held_up:
            up = (rise or {}).get(c.agent, OVERHEAD_CLEAR) * sizes[c.agent][1]
            below = {k: v for k, v in ground_sizes.items() if k != c.agent}
            chain = _chain(below, carrying, 1, frozenset({Relation.ON}), frozenset(), depth, start=c.themes[0])
            f = min(f, OVERHEAD_FILL / (chain + up))
    return _shrunk_together(sizes, ids, f, [c.agent for c in held_up])


def toward_picture_sizes(sizes: dict[str, tuple[float, float]], ground: Sequence[Entity],
                         constraints: Sequence[Constraint], priors: SpatialPriors, aspect: float,
                         max_ground_height: float = MAX_GROUND_HEIGHT) -> dict[str, tuple[float, float]]:
    """Ground sizes (canvas units) brought towards the learned picture sizes of :class:`~app.layout.priors.BoxPrior`.

    Per object with box data of its own category, ``r`` = the linear ratio of its learned box to its size here
    (its role in its relation and the other object chosen as the box prior backs off); each log ratio weighs
    ``n / (n + BOX_BACKOFF_WEIGHT)`` by the category's evidence. The whole scene is scaled by the weighted mean
    ratio (photos fill the picture: two objects in NSR-1K's COCO boxes take 0.79 x 0.61 of it), as far as the
    size caps of :func:`scene_scale` allow (a lone object is not enlarged: it keeps the close-up cap), and
    never below the size where the smallest object stops being recognisable. The proportions among the objects
    stay those of the size tables (a cat photographed close up still draws smaller than a sofa; moving each
    object towards its own learned size lowered the held-out IoU of ``bench/box_folds.py``), and each box
    keeps its shape (the drawn picture's aspect). The learned sizes and the caps are both taken times the prior's
    calibrated fill (:attr:`~app.layout.priors.BoxPrior.fill`): the size that overlaps a picture's box most often
    under the uncertainty of where it is, a little above the typical one."""
    if priors.boxes is None or not sizes:
        return sizes
    labels = {e.id: e.label for e in ground}
    logs: dict[str, float] = {}
    weights: dict[str, float] = {}
    for e in ground:
        t = box_target(priors, e.id, constraints, labels)
        if t is None or t.n == 0 or e.id not in sizes:
            continue
        w, h = sizes[e.id]
        logs[e.id] = 0.5 * math.log(t.w * aspect * t.h / (w * h))
        weights[e.id] = t.n / (t.n + BOX_BACKOFF_WEIGHT)
    if not logs:
        return sizes
    scene = sum(weights[k] * logs[k] for k in logs) / sum(weights.values())
    out = dict(sizes)
    depth = {e.id: SUPPORT_DEPTH.get(e.label.lower(), 0.0) for e in ground}
    fill = priors.boxes.fill
    # the caps, as a factor
    room = scene_scale(out, constraints, aspect, max_ground_height, depth, hang_room(ground), fill)
    f = min(fill * math.exp(scene), room, 1.0 if len(out) == 1 else math.inf)
    smallest = min(math.sqrt(w * h) for w, h in out.values())
    if f < 1.0:
        f = max(f, min(1.0, MIN_VISIBLE_SIDE / smallest))
    return {k: (w * f, h * f) for k, (w, h) in out.items()}


def size_beside(entity: Entity, theme_label: str, theme_box: tuple[float, float, float, float],
                priors: SpatialPriors, aspect: float) -> tuple[float, float]:
    """(w, h) in canvas units of an object added relative to a theme: on the scale of the theme (its canvas
    height per metre; a sky theme gives the scale of a person-sized ground object), kept inside the canvas,
    recognisable (:data:`MIN_VISIBLE_SIDE`) and at least :data:`MIN_SIDE`. Sky objects take their sky size.
    ``theme_box`` is in canvas units."""
    if priors.is_sky(entity.label):
        return priors.drawn_size(entity.label, priors.sky_size(entity.label))
    real = not (priors.learned_size(theme_label) and priors.learned_size(entity.label))
    tm = priors.drawn_size(theme_label, priors.size_m(theme_label, real))
    s = theme_box[3] / tm[1] if not priors.is_sky(theme_label) else MAX_GROUND_HEIGHT / 1.7
    em = entity_size_m(entity, priors, real)
    f = size_factor(entity.properties)
    w, h = em[0] * s * f, em[1] * s * f
    shrink = min(1.0, 0.95 * aspect / w, 0.95 / h)
    grow = max(1.0, MIN_VISIBLE_SIDE / math.sqrt(w * h * shrink * shrink))
    grow = min(grow, 0.95 * aspect / (w * shrink), 0.95 / (h * shrink))
    return max(w * shrink * grow, MIN_SIDE), max(h * shrink * grow, MIN_SIDE)


def size_among(entity: Entity, others: Sequence[Entity], heights: dict[str, float], priors: SpatialPriors,
               aspect: float, max_ground_height: float = MAX_GROUND_HEIGHT) -> tuple[float, float]:
    """(w, h) in canvas units of an object added with no relation to ``others`` (drawn ``heights`` in canvas
    units): the size :func:`object_sizes` gives it among them, brought to the scale the scene has now (the median
    ratio of the present heights of its ground objects to the recomputed ones: edits such as zoom_in may have
    changed it)."""
    sizes = object_sizes([*others, entity], [], priors, aspect, max_ground_height)
    ratios = [heights[o.id] / sizes[o.id][1] for o in others if not priors.is_sky(o.label)]
    w, h = sizes[entity.id]
    if not priors.is_sky(entity.label) and ratios:
        r = float(np.median(ratios))
        w, h = w * r, h * r
        shrink = min(1.0, 0.95 * aspect / w, max_ground_height / h)
        w, h = w * shrink, h * shrink
    return w, h
