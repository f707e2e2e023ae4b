"""Spatial layout generator, dissertation section 4.4.2.

Objects are placed one at a time in DRM order (eq. 4.4: the context first, then each object after every
object it depends on). For an object with relation frames, candidate centroids are drawn from the learned
relative-location priors of each theme (:mod:`app.layout.priors`) and from the relation's own region, and
scored; the centroid is then sampled (seeded) among the candidates that lie in the *intersection* of the
regions of all its relations (every predicate of :mod:`app.layout.predicates` holds with the placement
margin), weighted by the prior likelihood, the ground line and a penalty for covering unrelated objects.
When the intersection is empty the candidate closest to feasible (smallest total violation) is taken and
the unmet relation is reported by the satisfaction check.

Sizes (:func:`object_sizes`): ground objects keep the compressed ratios of their typical sizes in metres
(learned clipart sizes, else the size table; reshaped to the aspect their picture is drawn in) on one scene
scale (:func:`scene_scale`): the tallest takes at most :data:`MAX_GROUND_HEIGHT` of the canvas height, chains of
objects beside or on top of each other fit, a lone object is not blown up. The compression adapts so that
the smallest object stays recognisable (:data:`MIN_VISIBLE_SIDE`): the large one shrinks instead. Sky
objects (sun, cloud, bird, airplane, kite...) use picture-relative sizes. Size adjectives scale an object
(:data:`app.layout.kinds.SIZE_WORDS`).

Ground (:func:`ground_band`): ground objects stand with their foot in the context's ground band (matching the
library backgrounds), near its ground line; in_front_of puts the agent lower in the band and over the
theme, behind higher and under; only sky objects and objects on / above / under something leave the band.
``on`` rests the agent on the theme's support line, riders sit astride (:func:`support_target`). z is a
topological order of the "drawn over" constraints (in_front_of, on, in, under, around: agent over theme;
behind: under), other objects ordered by their foot line (nearer = lower = over). Animate objects are mirrored
to face the object they relate to (learned facing statistics).
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from graphlib import CycleError, TopologicalSorter
from itertools import pairwise

import numpy as np

from app.errors import SketchbotInputError
from app.language.model import Description, Entity, Relation, RelationFrame
from app.layout.context import ContextPrior, infer_context
from app.layout.drm import CONTEXT_NODE, INVERSE, Constraint, close_drm, drm_order, initial_drm, scene_drm
from app.layout.kinds import (
    GROUND_BANDS,
    RIDEABLE,
    SEATS,
    SIZE_WORDS,
    SUPPORT_DEPTH,
    WATER_BAND,
    WATER_LABELS,
    label_group,
)
from app.layout.model import A4_LANDSCAPE_ASPECT, Layout, LayoutObject, RelationCheck
from app.layout.predicates import check_relations, violation
from app.layout.priors import SpatialPriors

MAX_GROUND_HEIGHT = 0.62
#: Hard floor of an object's shorter side (canvas heights), after size adjectives.
MIN_SIDE = 0.05
#: The size (geometric mean of the sides, canvas heights) below which a ground object is not recognisable.
MIN_VISIBLE_SIDE = 0.1
#: A lone ground object is drawn at most at the scale where an object this tall (metres) takes
#: MAX_GROUND_HEIGHT: "a dog" alone is dog-sized on the page, not a close-up.
REFERENCE_HEIGHT_M = 1.2
#: Objects standing side by side take at most this share of the canvas width together (they may also step
#: forward or back inside the ground band).
ROW_FILL = 0.8
#: Lowest size compression tried to keep the smallest object visible.
MIN_SIZE_GAMMA = 0.3
#: Sizes in metres are compressed (each side times sqrt(w h) ** (SIZE_GAMMA - 1)) before scaling: ratios
#: shrink a little (a cup next to a table stays visible, as in a drawing), their order is kept.
SIZE_GAMMA = 0.8
#: Relations whose agent is meant to overlap its theme (no overlap penalty between the two).
OVERLAPPING = frozenset({Relation.ON, Relation.UNDER, Relation.IN_FRONT_OF, Relation.BEHIND, Relation.IN,
                         Relation.AROUND})
#: Relations that fix the vertical position, so the ground-line prior does not apply (``between`` too when a
#: theme is a sky object; between ground objects the agent stands on the ground line between them).
VERTICAL = frozenset({Relation.ON, Relation.ABOVE, Relation.BELOW, Relation.UNDER, Relation.IN, Relation.AROUND})
#: Relations that move a ground object off the ground line, within the ground band (nearer / farther).
DEPTH = frozenset({Relation.IN_FRONT_OF, Relation.BEHIND})
#: Distance (canvas heights) kept from the canvas edges when the object fits.
EDGE_MARGIN = 0.02
#: Spread (canvas heights) of a foot around the ground line / of an "on" agent's bottom around its support.
GROUND_SD = 0.035
#: Relations after which the agent is drawn over (+1) or under (-1) its theme.
DRAWN_OVER = {Relation.IN_FRONT_OF: 1, Relation.ON: 1, Relation.IN: 1, Relation.UNDER: 1, Relation.AROUND: 1,
              Relation.BEHIND: -1}


@dataclass(frozen=True)
class PlacementParams:
    """Knobs of the sampler; defaults are what the bench and tests use."""

    candidates: int = 96  # per relation, plus half as many free candidates
    overlap_weight: float = 12.0
    ground_weight: float = 1.0
    prior_weight: float = 1.0
    crowd_weight: float = 1.0
    room_weight: float = 30.0
    soft_weight: float = 20.0
    support_weight: float = 3.0
    max_ground_height: float = MAX_GROUND_HEIGHT


@dataclass
class _Placed:
    id: str
    label: str
    box: np.ndarray  # canvas units (x, y, w, h)
    sky: bool


def _size_factor(properties: Sequence[str]) -> float:
    f = 1.0
    for p in properties:
        f *= SIZE_WORDS.get(p.lower(), 1.0)
    return f


def _chain(metres: dict[str, tuple[float, ...]], constraints: Sequence[Constraint], axis: int,
           forward: frozenset[Relation], backward: frozenset[Relation]) -> float:
    """Longest chain of extents along one axis through the ordering relations (e.g. a stack of ``on``)."""
    nxt: dict[str, set[str]] = {k: set() for k in metres}
    for c in constraints:
        a, b = c.agent, c.themes[0]
        if a not in metres or b not in metres:
            continue
        if c.relation in forward:
            nxt[a].add(b)
        elif c.relation in backward:
            nxt[b].add(a)
    memo: dict[str, float] = {}

    def longest(k: str, depth: int = 0) -> float:
        if k in memo:
            return memo[k]
        if depth > len(metres):  # cannot happen for consistent frames
            return 0.0
        memo[k] = metres[k][axis] + max((longest(j, depth + 1) for j in nxt[k]), default=0.0)
        return memo[k]

    return max(longest(k) for k in metres)


def scene_scale(metres: dict[str, tuple[float, ...]], constraints: Sequence[Constraint], aspect: float,
                max_ground_height: float = MAX_GROUND_HEIGHT) -> float:
    """Canvas units per metre of the ground objects.

    The largest scale at which the tallest object is at most ``max_ground_height``, the widest at most 45 %
    of the canvas width (when there are several), every chain of objects beside / on top of each other fits
    (90 % of the canvas), and all objects together cover at most 35 % of the canvas.
    """
    hmax = max(v[1] for v in metres.values())
    wmax = max(v[0] for v in metres.values())
    lateral = _chain(metres, constraints, 0, frozenset({Relation.LEFT_OF, Relation.NEXT_TO}),
                     frozenset({Relation.RIGHT_OF}))
    vertical = _chain(metres, constraints, 1, frozenset({Relation.ON, Relation.ABOVE}),
                      frozenset({Relation.BELOW, Relation.UNDER}))
    for c in constraints:  # B, A and C side by side for "A between B and C"
        if c.relation == Relation.BETWEEN and all(t in metres for t in (c.agent, *c.themes)):
            lateral = max(lateral, sum(metres[t][0] for t in (c.agent, *c.themes)))
    area = sum(v[0] * v[1] for v in metres.values())
    # objects side by side on the ground (not on / in / in front of another one) share the canvas width
    stacked = {c.agent for c in constraints if c.relation in OVERLAPPING}
    row = sum(v[0] for k, v in metres.items() if k not in stacked) or wmax
    s = min(max_ground_height / hmax, 0.9 * aspect / lateral, 0.9 / vertical, math.sqrt(0.35 * aspect / area),
            ROW_FILL * aspect / row)
    if len(metres) > 1:
        s = min(s, 0.45 * aspect / wmax)
    return s


def _ground_sizes(metres_raw: dict[str, tuple[float, float]], factor: dict[str, float],
                  constraints: Sequence[Constraint], aspect: float, max_ground_height: float,
                  gamma: float) -> dict[str, tuple[float, float]]:
    """Canvas (w, h) of the ground objects, without their size adjectives, for one compression ``gamma``."""
    metres = {}
    for k, (w, h) in metres_raw.items():
        g = math.sqrt(w * h) ** (gamma - 1.0) * factor[k]  # keeps the aspect ratio
        metres[k] = (w * g, h * g)
    s = scene_scale(metres, constraints, aspect, max_ground_height)
    # a lone small object is not blown up to the canvas: at most the scale of a REFERENCE_HEIGHT_M object
    s = min(s, max_ground_height / REFERENCE_HEIGHT_M ** gamma)
    # the scale comes from the adjusted sizes (so "a big dog" next to a cat stays bigger than it); the
    # adjective is applied again by the caller (so "a big dog" alone is drawn bigger than "a dog")
    return {k: (w / factor[k] * s, h / factor[k] * s) for k, (w, h) in metres.items()}


def object_sizes(entities: Sequence[Entity], constraints: Sequence[Constraint], priors: SpatialPriors,
                 aspect: float, max_ground_height: float = MAX_GROUND_HEIGHT) -> dict[str, tuple[float, float]]:
    """(w, h) in canvas units per entity id (see the module docstring).

    Ground objects: typical sizes in metres, compressed by ``gamma`` (each side times sqrt(w h) ** (gamma - 1))
    and put on one scene scale. ``gamma`` starts at :data:`SIZE_GAMMA`; when the smallest object would then be
    drawn smaller than :data:`MIN_VISIBLE_SIDE` (a dog beside a bus, a cup on a table, a castle beside a
    cup), ``gamma`` is lowered (bisection, down to :data:`MIN_SIZE_GAMMA`) until it is not: the ratios shrink,
    their order is kept, the large object gives up size rather than the small one becoming a speck.
    """
    factor = {e.id: _size_factor(e.properties) for e in entities}
    metres_raw = {e.id: priors.drawn_size(e.label, priors.size_m(e.label)) for e in entities
                  if not priors.is_sky(e.label)}
    sizes: dict[str, tuple[float, float]] = {}
    if metres_raw:
        def smallest(sz: dict[str, tuple[float, float]]) -> float:  # geometric mean: a bottle may be thin
            return min(math.sqrt(w * h) for w, h in sz.values())

        args = (metres_raw, factor, constraints, aspect, max_ground_height)
        sizes = _ground_sizes(*args, SIZE_GAMMA)
        if smallest(sizes) < MIN_VISIBLE_SIDE:
            lo_sizes = _ground_sizes(*args, MIN_SIZE_GAMMA)
            if smallest(lo_sizes) < MIN_VISIBLE_SIDE:
                sizes = lo_sizes
            else:
                lo, hi = MIN_SIZE_GAMMA, SIZE_GAMMA  # invariant: lo visible, hi not
                for _ in range(8):
                    mid = (lo + hi) / 2
                    if smallest(_ground_sizes(*args, mid)) >= MIN_VISIBLE_SIDE:
                        lo = mid
                    else:
                        hi = mid
                sizes = _ground_sizes(*args, lo)
    for e in entities:
        w, h = sizes.get(e.id) or priors.drawn_size(e.label, priors.sky_size(e.label))
        w, h = w * factor[e.id], h * factor[e.id]
        # keep inside the canvas, and visible
        shrink = min(1.0, 0.95 * aspect / w, 0.95 / h)
        w, h = w * shrink, h * shrink
        grow = max(1.0, MIN_SIDE / max(min(w, h), 1e-9))
        grow = min(grow, 0.95 * aspect / w, 0.95 / h)
        sizes[e.id] = (w * grow, h * grow)
    # containment needs the sizes to agree: A in B smaller than B, A around B larger
    for c in constraints:
        if c.relation == Relation.IN and c.themes[0] in sizes:
            (w, h), (wb, hb) = sizes[c.agent], sizes[c.themes[0]]
            f = min(1.0, 0.7 * wb / w, 0.7 * hb / h)
            sizes[c.agent] = (w * f, h * f)
        elif c.relation == Relation.AROUND and c.themes[0] in sizes:
            (w, h), (wb, hb) = sizes[c.agent], sizes[c.themes[0]]
            f = max(1.0, 1.3 * wb / w, 1.3 * hb / h)
            f = min(f, 0.95 * aspect / w, 0.95 / h)
            sizes[c.agent] = (w * f, h * f)
    return sizes


def _u(rng: np.random.Generator, lo: float, hi: float, k: int) -> np.ndarray:
    return rng.uniform(lo, hi, k)


def _proposals(rel: Relation, w: float, h: float, themes: Sequence[np.ndarray], rng: np.random.Generator,
               k: int, ground: bool) -> np.ndarray:
    """Centres inside the relation's region around the theme(s): the geometric part of the proposal."""
    bx, by, bw, bh = themes[0]
    cxb, cyb, foot_b = bx + bw / 2, by + bh / 2, by + bh
    hx, hy = (w + bw) / 2, (h + bh) / 2
    if rel in (Relation.LEFT_OF, Relation.RIGHT_OF, Relation.NEXT_TO):
        u = rng.random((3, k))
        side_y = (np.where(u[0] < 0.5, foot_b - h / 2 + (u[1] - 0.5) * 0.06, cyb + (u[2] - 0.5) * 0.4 * hy)
                  if ground else cyb + (u[2] - 0.5) * 0.5 * hy)
    if rel == Relation.LEFT_OF:
        return np.stack([cxb - hx * _u(rng, 0.9, 1.8, k), side_y], 1)
    if rel == Relation.RIGHT_OF:
        return np.stack([cxb + hx * _u(rng, 0.9, 1.8, k), side_y], 1)
    if rel == Relation.ABOVE:
        return np.stack([cxb + _u(rng, -0.25, 0.25, k) * bw, cyb - hy * _u(rng, 0.9, 1.8, k)], 1)
    if rel == Relation.BELOW:
        return np.stack([cxb + _u(rng, -0.25, 0.25, k) * bw, cyb + hy * _u(rng, 0.9, 1.8, k)], 1)
    if rel == Relation.ON:  # the bottom anywhere on the theme's upper nine tenths; the score picks the support
        return np.stack([bx + _u(rng, 0.25, 0.75, k) * bw, by + _u(rng, 0.0, 0.9, k) * bh - h / 2], 1)
    if rel == Relation.UNDER:
        return np.stack([bx + _u(rng, 0.3, 0.7, k) * bw, foot_b - h / 2 - _u(rng, 0.0, 0.1, k) * bh], 1)
    if rel == Relation.IN_FRONT_OF:
        return np.stack([cxb + _u(rng, -0.35, 0.35, k) * bw, foot_b + _u(rng, 0.04, 0.16, k) - h / 2], 1)
    if rel == Relation.BEHIND:
        return np.stack([cxb + _u(rng, -0.35, 0.35, k) * bw, foot_b - _u(rng, 0.04, 0.16, k) - h / 2], 1)
    if rel == Relation.NEXT_TO:
        sgn = np.where(rng.random(k) < 0.5, -1.0, 1.0)
        return np.stack([cxb + sgn * (hx + _u(rng, 0.0, 0.15, k) * max(w, bw)), side_y], 1)
    if rel == Relation.NEAR:
        ang = _u(rng, 0, 2 * math.pi, k)
        dist = _u(rng, 0.45, 0.9, k) * (max(w, h) + max(bw, bh))
        return np.stack([cxb + dist * np.cos(ang), cyb + dist * np.sin(ang)], 1)
    if rel == Relation.IN:
        return np.stack([bx + _u(rng, 0.3, 0.7, k) * bw, by + _u(rng, 0.3, 0.7, k) * bh], 1)
    if rel == Relation.AROUND:
        return np.stack([cxb + _u(rng, -0.1, 0.1, k) * w, cyb + _u(rng, -0.1, 0.1, k) * h], 1)
    if rel == Relation.BETWEEN:
        cx2, cy2 = themes[1][0] + themes[1][2] / 2, themes[1][1] + themes[1][3] / 2
        t = _u(rng, 0.35, 0.65, k)
        return np.stack([cxb + t * (cx2 - cxb), cyb + t * (cy2 - cyb) + _u(rng, -0.1, 0.1, k) * h], 1)
    raise ValueError(rel)  # pragma: no cover


def _clip_centres(c: np.ndarray, w: float, h: float, aspect: float) -> np.ndarray:
    """Centres moved so the box lies inside the canvas, :data:`EDGE_MARGIN` from its edges when it fits."""
    mx = min(EDGE_MARGIN, max(0.0, (aspect - w) / 2))
    my = min(EDGE_MARGIN, max(0.0, (1.0 - h) / 2))
    lo = np.array([min(w / 2 + mx, aspect / 2), min(h / 2 + my, 0.5)])
    hi = np.array([max(aspect - w / 2 - mx, aspect / 2), max(1 - h / 2 - my, 0.5)])
    return np.minimum(np.maximum(c, lo), hi)  # np.clip is slower on small arrays


def _overlap_matrix(boxes: np.ndarray, others: np.ndarray) -> np.ndarray:
    """(K, M) intersection area over the smaller box's area, ``boxes`` (K, 4) against ``others`` (M, 4)."""
    x0 = np.maximum(boxes[:, None, 0], others[None, :, 0])
    y0 = np.maximum(boxes[:, None, 1], others[None, :, 1])
    x1 = np.minimum(boxes[:, None, 0] + boxes[:, None, 2], others[None, :, 0] + others[None, :, 2])
    y1 = np.minimum(boxes[:, None, 1] + boxes[:, None, 3], others[None, :, 1] + others[None, :, 3])
    inter = np.maximum(x1 - x0, 0) * np.maximum(y1 - y0, 0)
    small = np.minimum(boxes[:, None, 2] * boxes[:, None, 3], others[None, :, 2] * others[None, :, 3])
    return inter / np.maximum(small, 1e-9)


_DIRECTIONS = {Relation.LEFT_OF: (-1.0, 0.0), Relation.RIGHT_OF: (1.0, 0.0), Relation.ABOVE: (0.0, -1.0),
               Relation.BELOW: (0.0, 1.0)}


def _far_proposals(rel: Relation, w: float, h: float, b: np.ndarray, rng: np.random.Generator, k: int,
                   aspect: float) -> np.ndarray:
    """Centres anywhere in a directional relation's cone up to the canvas edge (room for many objects)."""
    ux, uy = _DIRECTIONS[rel]
    cxb, cyb = b[0] + b[2] / 2, b[1] + b[3] / 2
    hx, hy = (w + b[2]) / 2, (h + b[3]) / 2
    if ux:
        room = (aspect - w / 2 - cxb) if ux > 0 else (cxb - w / 2)
        dist = rng.uniform(0.8 * hx, max(room, 0.8 * hx + 1e-3), k)
        return np.stack([cxb + ux * dist, cyb + rng.uniform(-0.4, 0.4, k) * dist], 1)
    room = (1 - h / 2 - cyb) if uy > 0 else (cyb - h / 2)
    dist = rng.uniform(0.8 * hy, max(room, 0.8 * hy + 1e-3), k)
    return np.stack([cxb + rng.uniform(-0.4, 0.4, k) * dist, cyb + uy * dist], 1)


def _pos(v: np.ndarray) -> np.ndarray:
    return np.maximum(v, 0.0)


def _pos_sum(v: np.ndarray) -> np.ndarray:
    return np.maximum(v, 0.0).sum(axis=1)


def _boxes(centres: np.ndarray, w: float, h: float) -> np.ndarray:
    n = len(centres)
    return np.column_stack([centres[:, 0] - w / 2, centres[:, 1] - h / 2, np.full(n, w), np.full(n, h)])


#: Side of the theme a directional agent goes to: (index into (left, right, up, down)).
_ROOM_SIDE = {Relation.LEFT_OF: 0, Relation.RIGHT_OF: 1, Relation.ABOVE: 2, Relation.ON: 2, Relation.BELOW: 3}
#: Relations that put the agent's centre over the theme horizontally.
_CENTRED = frozenset({Relation.ON, Relation.UNDER, Relation.ABOVE, Relation.BELOW, Relation.IN_FRONT_OF,
                      Relation.BEHIND, Relation.IN, Relation.AROUND})


def room_needed(order: Sequence[str], constraints: Sequence[Constraint],
                sizes: dict[str, tuple[float, float]]) -> dict[str, np.ndarray]:
    """Room each object must leave on its (left, right, top, bottom) for the objects placed relative to it.

    Computed backwards over the DRM order: an agent left of its theme needs its own width plus the room it
    needs itself on that side. Placement penalises positions that leave less (it is greedy, so a theme
    placed against the canvas edge would leave no feasible place for its dependents).
    """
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
            if c.relation in _ROOM_SIDE:
                side = _ROOM_SIDE[c.relation]
                extent = (0.8 * w if side < 2 else 0.8 * h) if c.relation != Relation.ON else 0.7 * h
                need[t][side] = max(need[t][side], extent + need[node][side])
            if c.relation in _CENTRED:  # a wide agent centred on a narrow theme overhangs it on both sides
                over = max(0.0, (w - sizes[t][0]) / 2)
                need[t][0] = max(need[t][0], over + need[node][0])
                need[t][1] = max(need[t][1], over + need[node][1])
    return need


def ground_band(context: str | None, label: str) -> tuple[float, float, float]:
    """(top, line, bottom) of the band a ground object's foot stays in (:data:`app.layout.kinds.GROUND_BANDS`)."""
    if context == "sea shore" and label.lower() in WATER_LABELS:
        return WATER_BAND
    return GROUND_BANDS.get(context, GROUND_BANDS[None])


def support_target(agent_label: str, theme_label: str, agent_h: float, theme_box: np.ndarray,
                   standing: bool = False, priors: SpatialPriors | None = None) -> float:
    """Where the bottom edge of an object ``on`` a theme goes (canvas y): the theme's support line
    (:data:`app.layout.kinds.SUPPORT_DEPTH`: a table's top, a sofa's seat, a horse's back); a person riding a
    :data:`~app.layout.kinds.RIDEABLE` theme sits astride it, hips on the support, legs hanging (bottom half
    its height lower, at most nine tenths down the theme); a person on a :data:`~app.layout.kinds.SEATS` seat
    sits with the feet on the floor (the bottom at the seat's foot)."""
    _, by, _, bh = theme_box
    depth = SUPPORT_DEPTH.get(theme_label.lower(), 0.0)
    group = priors.group(agent_label) if priors is not None else label_group(agent_label)
    if not standing and group == "person" and theme_label.lower() in RIDEABLE:
        return float(by + min(0.9 * bh, depth * bh + 0.5 * agent_h))
    if not standing and group == "person" and theme_label.lower() in SEATS:
        return float(by + 0.97 * bh)  # seated: the feet on the floor, in front of the seat
    return float(by + depth * bh)


def _place_one(oid: str, label: str, w: float, h: float, cons: Sequence[Constraint], placed: dict[str, _Placed],
               related: set[str], priors: SpatialPriors, aspect: float, rng: np.random.Generator,
               params: PlacementParams, room: np.ndarray | None = None,
               soft: Sequence[Constraint] = (), band: tuple[float, float, float] | None = None,
               standing: frozenset[str] = frozenset(), low_sky: bool = False,
               clear: Sequence[tuple[np.ndarray, float]] = (), lifted: bool = False) -> np.ndarray:
    """The box (canvas units) of one object: sample from the intersection of its relation regions.

    ``soft`` relations (see :func:`sibling_constraints`) only weigh in the score. ``band`` is the ground
    band (:func:`ground_band`); ``standing`` the themes this object stands on (not rides); ``low_sky``: a sky
    object beside a ground object ("a dog to the left of a bird") flies low, just above the ground; ``clear``
    = (box, gap): keep at least ``gap`` sideways from that box (room for an object between the two);
    ``lifted``: something goes below / under this object, so it leaves the ground line (its room below counts)."""
    sky = priors.is_sky(label)
    ground = not sky
    cy_mu, cy_sd, _, _ = priors.vertical(label)
    g_top, g_line, g_bottom = band or ground_band(None, label)
    if sky and low_sky:
        cy_mu, cy_sd = g_top - 0.15, 0.06
    k = params.candidates
    vertical_free = not lifted and not any(c.relation in VERTICAL or (c.relation == Relation.BETWEEN
                                                       and any(placed[t].sky for t in c.themes)) for c in cons)
    on_ground = ground and vertical_free
    depth_free = on_ground and any(c.relation in DEPTH for c in cons)
    supports = [(support_target(label, placed[c.themes[0]].label, h, placed[c.themes[0]].box,
                                c.themes[0] in standing, priors), placed[c.themes[0]].box)
                for c in cons if c.relation == Relation.ON]
    riders = [c.themes[0] not in standing and placed[c.themes[0]].label.lower() in RIDEABLE | SEATS
              and priors.group(label) == "person" for c in cons if c.relation == Relation.ON]
    parts = []
    theme_boxes = [[placed[t].box for t in c.themes] for c in cons]
    offset_priors = []
    for c, tb in zip(cons, theme_boxes, strict=True):
        b = tb[0]
        g = ground and not placed[c.themes[0]].sky
        parts.append(_proposals(c.relation, w, h, tb, rng, k // 2, g))
        if c.relation in _DIRECTIONS:
            parts.append(_far_proposals(c.relation, w, h, b, rng, k // 4, aspect))
        if c.relation != Relation.BETWEEN:
            op = priors.offset_prior(label, placed[c.themes[0]].label)
            offset_priors.append((op, b))
            off = op.sample(rng, k // 2)
            parts.append(np.stack([b[0] + b[2] / 2 + off[:, 0] * (w + b[2]) / 2,
                                   b[1] + b[3] / 2 + off[:, 1] * (h + b[3]) / 2], 1))
    for c in soft:
        tb = [placed[c.themes[0]].box]
        parts.append(_proposals(c.relation, w, h, tb, rng, k // 4, ground and not placed[c.themes[0]].sky))
    for target, b in supports:  # on: the bottom at the theme's support line
        parts.append(np.stack([b[0] + b[2] / 2 + rng.normal(0.0, 0.12, k // 4) * b[2],
                               target + rng.normal(0.0, 0.02, k // 4) * b[3] - h / 2], 1))
    if on_ground and parts:  # the relation proposals again with the foot on the ground band
        rel_c = np.concatenate(parts)
        pick = rel_c[rng.integers(0, len(rel_c), k // 2)]
        foot = rng.uniform(g_top, g_bottom, k // 2) if depth_free else rng.normal(g_line, GROUND_SD, k // 2)
        parts.append(np.stack([pick[:, 0], foot - h / 2], 1))
    # free candidates: anywhere on the canvas at a plausible height
    kf = max(k // 2, 32)
    fy = (rng.normal(cy_mu, max(cy_sd, 0.03), kf) if sky
          else rng.uniform(h / 2, 1.0 - h / 2, kf) if lifted
          else rng.normal(g_line, GROUND_SD if cons or not placed else 2.0 * GROUND_SD, kf) - h / 2)
    mx = min(w / 2 + EDGE_MARGIN, aspect / 2)
    parts.append(np.stack([rng.uniform(mx, aspect - mx, kf), fy], 1))
    others = np.array([p.box for pid, p in placed.items() if pid not in related]).reshape(-1, 4)

    def violations(boxes: np.ndarray, margin: float) -> np.ndarray:
        v = np.zeros(len(boxes))
        if on_ground:  # the foot inside the ground band is a hard constraint like the relations
            foot = boxes[:, 1] + boxes[:, 3]
            v += _pos(g_top - foot) + _pos(foot - g_bottom)
        for c, tb in zip(cons, theme_boxes, strict=True):
            v += violation(c.relation, boxes, tb, margin=margin, aspect=aspect)
        return v

    def scores(centres: np.ndarray, boxes: np.ndarray) -> np.ndarray:
        score = np.zeros(len(boxes))
        for op, b in offset_priors:
            dx = (centres[:, 0] - (b[0] + b[2] / 2)) / ((w + b[2]) / 2)
            dy = (centres[:, 1] - (b[1] + b[3] / 2)) / ((h + b[3]) / 2)
            score += params.prior_weight * op.log_density(dx, dy)
        if vertical_free:
            if sky:  # sky objects: the learned height, and above the ground
                score -= params.ground_weight * 0.5 * ((centres[:, 1] - cy_mu) / max(cy_sd, 0.05)) ** 2
                score -= params.ground_weight * 50.0 * _pos(centres[:, 1] + h / 2 - g_top)
            else:  # ground objects: the foot on the ground line (anywhere in the band with a depth relation)
                foot = centres[:, 1] + h / 2
                if not depth_free:  # an unrelated object may step forward / back to stand clear of others
                    sd = GROUND_SD if cons or not placed else 2.0 * GROUND_SD
                    score -= params.ground_weight * 0.5 * ((foot - g_line) / sd) ** 2
                score -= params.ground_weight * 100.0 * (_pos(g_top - foot) + _pos(foot - g_bottom))
        for (target, b), rider in zip(supports, riders, strict=True):
            sd = 0.04 * b[3] + 0.005
            score -= params.support_weight * 0.5 * ((centres[:, 1] + h / 2 - target) / sd) ** 2
            if rider:  # astride: over the middle of the theme
                score -= params.support_weight * 0.5 * ((centres[:, 0] - b[0] - b[2] / 2) / (0.12 * b[2])) ** 2
        if len(others):
            score -= params.overlap_weight * _overlap_matrix(boxes, others).sum(axis=1)
            d2 = (centres[:, None, 0] - oc[None, :, 0]) ** 2 + (centres[:, None, 1] - oc[None, :, 1]) ** 2
            score -= params.crowd_weight * np.exp(-d2 * inv_2sig2).sum(axis=1)  # spread, do not pile up
        if not cons and not placed:
            score -= 6.0 * ((centres[:, 0] - aspect / 2) / aspect) ** 2  # the first object: a pull to the middle
        if room is not None and room.any():
            avail = np.stack([boxes[:, 0], aspect - boxes[:, 0] - w, boxes[:, 1], 1.0 - boxes[:, 1] - h], 1)
            score -= params.room_weight * _pos_sum(room[None, :] - avail)
        for c in soft:
            score -= params.soft_weight * violation(c.relation, boxes, [placed[c.themes[0]].box], aspect=aspect)
        for b, gap in clear:
            side_gap = np.maximum(b[0] - (boxes[:, 0] + w), boxes[:, 0] - (b[0] + b[2]))
            score -= 4.0 * params.room_weight * _pos(gap - side_gap)
        return score

    def sample(centres: np.ndarray, boxes: np.ndarray, ok: np.ndarray, penalty: np.ndarray | None = None):
        idx = np.flatnonzero(ok)
        sc = scores(centres[idx], boxes[idx])
        if penalty is not None:
            sc = sc - penalty[idx]
        p = np.exp(sc - sc.max())
        return boxes[idx[int(rng.choice(len(idx), p=p / p.sum()))]]

    if len(others):
        oc = others[:, :2] + others[:, 2:] / 2
        inv_2sig2 = 1.0 / (2 * (0.5 * (max(w, h) + np.maximum(others[:, 2], others[:, 3])))[None, :] ** 2)
    centres = _clip_centres(np.concatenate(parts), w, h, aspect)
    boxes = _boxes(centres, w, h)
    if not cons:
        ok = violations(boxes, 0.0) <= 1e-9  # the ground band
        return sample(centres, boxes, ok if ok.any() else np.ones(len(boxes), dtype=bool))
    # the intersection of the relation regions (placement margin), else of the plain relations
    target = violations(boxes, 1.0)
    if (ok := target <= 1e-9).any():
        return sample(centres, boxes, ok)
    check = violations(boxes, 0.0)
    if (ok := check <= 1e-9).any():
        return sample(centres, boxes, ok)
    # empty so far: refine around the least violating candidates, then take the closest feasible one
    for step in (0.08, 0.03, 0.01):
        best = np.argsort(check, kind="stable")[:12]
        jitter = rng.normal(0.0, step, (len(best), 12, 2)).reshape(-1, 2)
        c2 = _clip_centres(np.repeat(centres[best], 12, axis=0) + jitter, w, h, aspect)
        b2 = _boxes(c2, w, h)
        centres, boxes = np.concatenate([centres, c2]), np.concatenate([boxes, b2])
        check = np.concatenate([check, violations(b2, 0.0)])
        if (ok := check <= 1e-9).any():
            return sample(centres, boxes, ok, 10.0 * np.minimum(violations(boxes, 1.0), 1.0))
    order = np.argsort(check, kind="stable")[:16]
    closest = order[np.round(check[order], 6) == np.round(check[order[0]], 6)]
    sc = scores(centres[closest], boxes[closest])
    return boxes[closest[int(np.argmax(sc))]]


#: Relations that keep the agent close to its theme.
CLOSE = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.ON, Relation.IN, Relation.UNDER, Relation.IN_FRONT_OF,
                   Relation.BEHIND})
#: X r node with r here means node shares X's support or side relations: beside it ("next to a bottle"), or
#: carrying it ("on a blanket [on a bed]").
CARRIES = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.ON, Relation.IN})
#: Relations an object beside X inherits from X: a shared support or side ("on the table", "left of the tree").
INHERITED = frozenset({Relation.ON, Relation.IN, Relation.UNDER, Relation.LEFT_OF, Relation.RIGHT_OF, Relation.ABOVE,
                       Relation.BELOW})


def sibling_constraints(node: str, constraints: Sequence[Constraint], placed: dict[str, _Placed],
                        node_label: str = "") -> list[Constraint]:
    """Soft relations for ``node`` from the objects that will be placed relative to it and to another one.

    If an object X, still to be placed, is beside or carried by ``node`` ("X next to / near / on / in
    node") and has a support or side relation r to an object T already placed, X can only satisfy both when
    ``node`` is roughly r to T too ("a cat on a table next to a bottle": the bottle had better be on the
    table; "a cat on a blanket on a bed": the blanket on the bed); when X otherwise overlaps ``node`` ("X in
    front of / behind / under node") ``node`` should at least be near T ("a tree behind a boy and a girl":
    the children stand together). Symmetrically when X relates to ``node`` and is close to a placed
    T (inverse relation). The greedy order of eq. 4.4 would otherwise place two themes of one agent
    independently and leave the intersection of the agent's regions empty.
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
                    if c1.relation == Relation.ON and placed[t].label.lower() in RIDEABLE and c2.relation in LATERAL:
                        rel = c2.relation  # X rides t and is beside node: node is beside t, not on it
                    if c2.relation == Relation.ON and node_label in RIDEABLE and c1.relation in LATERAL:
                        rel = c1.relation  # X rides / sits in node: node is beside t as X is ("a man riding a
                        # horse next to a tree": the horse is next to the tree)
                    out.append(Constraint(node, rel, (t,), -1))
                elif c1.relation in CLOSE and c2.relation in INVERSE:  # X close to t: t is where X is
                    rel = (INVERSE[c2.relation] if c1.relation in CARRIES and c2.relation in INHERITED
                           else Relation.NEAR)
                    out.append(Constraint(node, rel, (t,), -1))
    return out


def _z_order(placed: dict[str, _Placed], constraints: Sequence[Constraint]) -> dict[str, int]:
    """Topological order of the drawn-over constraints; ties by sky first, then foot line (lower = nearer).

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


#: Relations between objects side by side, after which they face each other.
LATERAL = frozenset({Relation.LEFT_OF, Relation.RIGHT_OF, Relation.NEXT_TO, Relation.NEAR, Relation.BETWEEN})


def _flips(placed: dict[str, _Placed], frames: Sequence[RelationFrame], priors: SpatialPriors) -> dict[str, bool]:
    """Mirror an object to face the first object beside it that it relates to (as agent, else as theme).

    Only side-by-side relations count: an object in front of / on / in another has nothing to face.
    """
    partner: dict[str, str] = {}
    lateral = [fr for fr in frames if fr.relation in LATERAL]
    for fr in lateral:
        partner.setdefault(fr.agent, fr.themes[0])
    for fr in lateral:
        for t in fr.themes:
            partner.setdefault(t, fr.agent)
    out = {}
    for i, p in placed.items():
        j = partner.get(i)
        if j is None or j not in placed:
            out[i] = False
            continue
        on_left = bool(placed[j].box[0] + placed[j].box[2] / 2 < p.box[0] + p.box[2] / 2)
        out[i] = priors.flips_to_face(p.label, on_left)
    return out


def _centre_horizontally(placed: dict[str, _Placed], aspect: float, absent: frozenset[str] = frozenset()) -> None:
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


def _to_norm(box: np.ndarray, aspect: float) -> tuple[float, float, float, float]:
    x, y, w, h = (float(v) for v in box)
    return (x / aspect, y, w / aspect, h)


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
    if not description.entities:
        raise SketchbotInputError("the description names no object to lay out")
    if not (0.2 <= aspect <= 5.0):
        raise SketchbotInputError(f"canvas aspect {aspect} is outside 0.2 .. 5")
    priors = priors or SpatialPriors.default()
    params = params or PlacementParams()
    sd = scene_drm(description)
    context, scores = infer_context([e.label for e in description.entities], description.context, context_prior)
    ents = {e.id: e for e in description.entities}
    missing = [e.id for e in description.entities if has_asset is not None and not has_asset(e.label)]
    absent = set(missing)
    constraints = [c for c in sd.constraints if c.agent not in absent and not absent.intersection(c.themes)]
    sizes = object_sizes(description.entities, constraints, priors, aspect, params.max_ground_height)
    by_agent: dict[str, list[Constraint]] = {}
    related: dict[str, set[str]] = {e: set() for e in ents}
    for c in constraints:
        by_agent.setdefault(c.agent, []).append(c)
        if c.relation in OVERLAPPING:  # (an object between two others stands clear of both)
            for t in c.themes:
                related[c.agent].add(t)
                related[t].add(c.agent)
    low_sky = {i for c in constraints if c.relation in LATERAL and len(c.themes) == 1
               for i, j in ((c.agent, c.themes[0]), (c.themes[0], c.agent))
               if priors.is_sky(ents[i].label) and not priors.is_sky(ents[j].label)}
    # themes with something below them, or under them that does not fit beneath ("a dog under a cat"), rise
    lifted = {c.themes[0] for c in constraints if len(c.themes) == 1 and (
              c.relation == Relation.BELOW or (c.relation == Relation.UNDER
                                               and sizes[c.agent][1] > 0.6 * sizes[c.themes[0]][1]))}
    lifted |= {c.agent for c in constraints if c.relation == Relation.ABOVE and len(c.themes) == 1}
    standing: dict[str, set[str]] = {}  # agent -> themes it stands on ("a boy standing on a horse")
    for fr in description.frames:
        if fr.relation == Relation.ON and fr.verb and fr.verb.lower().startswith("stand"):
            standing.setdefault(fr.agent, set()).update(fr.themes)
    rng = np.random.default_rng(seed)
    room = room_needed(sd.order, constraints, sizes)
    placed: dict[str, _Placed] = {}
    for node in sd.order:
        if node == CONTEXT_NODE:
            continue
        e = ents[node]
        w, h = sizes[node]
        soft = sibling_constraints(node, constraints, placed, e.label.lower())
        rel = related[node] | {c.themes[0] for c in soft if c.relation in OVERLAPPING}
        # the second theme of "A between B and C" leaves room for A beside the first
        clear = [(placed[o].box, 1.3 * sizes[c.agent][0]) for c in constraints
                 if c.relation == Relation.BETWEEN and node in c.themes and c.agent not in placed
                 for o in c.themes if o != node and o in placed]
        # a drawn object makes room for drawn objects only (an absent one leaves no hole in the picture)
        others = placed if node in absent else {k: v for k, v in placed.items() if k not in absent}
        box = _place_one(node, e.label, w, h, by_agent.get(node, []), others, rel, priors, aspect, rng,
                         params, room[node], soft, ground_band(context, e.label),
                         frozenset(standing.get(node, ())), node in low_sky, clear, node in lifted)
        placed[node] = _Placed(node, e.label, box, priors.is_sky(e.label))
    _centre_horizontally(placed, aspect, frozenset(absent))
    z = _z_order(placed, constraints)
    flips = _flips(placed, description.frames, priors)
    objects = [LayoutObject(id=e.id, label=e.label, box=_to_norm(placed[e.id].box, aspect), z=z[e.id],
                            flip=flips[e.id], properties=tuple(e.properties)) for e in description.entities]
    checks = check_relations(objects, description.frames, aspect=aspect)
    return Layout(text=description.text, context=context, objects=objects, relations=checks, aspect=aspect,
                  drm=sd.drm[1:, 1:].copy(), order=[n for n in sd.order if n != CONTEXT_NODE], context_scores=scores,
                  seed=seed, drm_nodes=list(sd.nodes[1:]), context_drm=sd.drm, missing_assets=missing)


def _frames_from_checks(checks: Sequence[RelationCheck]) -> list[RelationFrame]:
    return [RelationFrame(agent=c.agent, relation=Relation(c.relation), themes=tuple(c.themes)) for c in checks]


def _drm_from_checks(ids: Sequence[str], checks: Sequence[RelationCheck]) -> tuple[np.ndarray, list[str]]:
    """Scene DRM (context node first) rebuilt from the relations a layout reports."""
    nodes = [CONTEXT_NODE, *ids]
    index = {n: k for k, n in enumerate(nodes)}
    d = initial_drm(len(nodes))
    d[1:, 0] = 2
    for c in checks:
        if c.agent in index and all(t in index for t in c.themes):
            for t in c.themes:
                a, b = index[c.agent], index[t]
                if d[b, a] != 2:
                    d[a, b] = 2
    try:
        closed = close_drm(d)
    except ValueError:
        closed = d
    return closed, [nodes[i] for i in drm_order(closed) if nodes[i] != CONTEXT_NODE]


def place_relative(layout: Layout, entity: Entity, relation: Relation, theme_id: str, *, seed: int,
                   priors: SpatialPriors | None = None, params: PlacementParams | None = None) -> Layout:
    """Add ``entity`` (or move it, when the layout has it already) to ``relation`` of object ``theme_id``.

    Every other object keeps its box; the moved object keeps its size, a new one gets a size on the scale of
    the theme (the theme's canvas height per metre). Relations of the moved object to others stay reported
    (re-checked); z is renumbered so the drawn-over order of the others is unchanged. Used by edits such as
    "add a bird above the dog" or "put the cat on the sofa".
    """
    priors = priors or SpatialPriors.default()
    params = params or PlacementParams()
    relation = Relation(relation)
    if relation == Relation.BETWEEN:
        raise SketchbotInputError("'between' needs two objects; name one object to place it relative to")
    ids = [o.id for o in layout.objects]
    if theme_id not in ids:
        raise SketchbotInputError(f"there is no object {theme_id!r} to place {entity.label!r} relative to")
    if theme_id == entity.id:
        raise SketchbotInputError(f"cannot place {entity.label!r} relative to itself")
    aspect = layout.aspect
    canvas = {o.id: np.array([o.box[0] * aspect, o.box[1], o.box[2] * aspect, o.box[3]]) for o in layout.objects}
    placed = {o.id: _Placed(o.id, o.label, canvas[o.id], priors.is_sky(o.label)) for o in layout.objects
              if o.id != entity.id}
    theme = layout.object(theme_id)
    existing = next((o for o in layout.objects if o.id == entity.id), None)
    if existing is not None:
        w, h = canvas[entity.id][2], canvas[entity.id][3]
    elif priors.is_sky(entity.label):
        w, h = priors.drawn_size(entity.label, priors.sky_size(entity.label))
    else:
        tm = priors.drawn_size(theme.label, priors.size_m(theme.label))
        s = canvas[theme_id][3] / tm[1] if not priors.is_sky(theme.label) else MAX_GROUND_HEIGHT / 1.7
        em = priors.drawn_size(entity.label, priors.size_m(entity.label))
        f = _size_factor(entity.properties)
        w, h = em[0] * s * f, em[1] * s * f
        shrink = min(1.0, 0.95 * aspect / w, 0.95 / h)
        grow = max(1.0, MIN_VISIBLE_SIDE / math.sqrt(w * h * shrink * shrink))
        grow = min(grow, 0.95 * aspect / (w * shrink), 0.95 / (h * shrink))
        w, h = max(w * shrink * grow, MIN_SIDE), max(h * shrink * grow, MIN_SIDE)
    con = Constraint(entity.id, relation, (theme_id,), -1)
    related = {theme_id} if relation in OVERLAPPING else set()
    rng = np.random.default_rng(seed)
    box = _place_one(entity.id, entity.label, float(w), float(h), [con], placed, related, priors, aspect, rng, params)
    # relations: drop the moved object's old relation to this theme, add the new one
    old = [c for c in layout.relations if not (c.agent == entity.id and theme_id in c.themes)
           and not (entity.id in c.themes and c.agent == theme_id)]
    new_checks = [*old, RelationCheck(entity.id, relation.value, (theme_id,), False)]
    placed[entity.id] = _Placed(entity.id, entity.label, box, priors.is_sky(entity.label))
    # z: keep the others' order, put the new object just over / under its theme
    zs = {o.id: float(o.z) for o in layout.objects if o.id != entity.id}
    sgn = DRAWN_OVER.get(relation)
    if sgn is None:
        zs[entity.id] = (max(zs.values()) + 1.0) if zs else 1.0
    else:
        zs[entity.id] = zs[theme_id] + 0.5 * sgn
    ranked = sorted(zs, key=lambda i: (zs[i], i != entity.id))
    znew = {i: k + 1 for k, i in enumerate(ranked)}
    props = tuple(entity.properties)
    on_left = canvas[theme_id][0] + canvas[theme_id][2] / 2 < box[0] + box[2] / 2
    moved = LayoutObject(id=entity.id, label=entity.label, box=_to_norm(box, aspect), z=znew[entity.id],
                         flip=priors.flips_to_face(entity.label, bool(on_left)),
                         properties=props or (existing.properties if existing else ()))
    objects = [moved if o.id == entity.id else replace(o, z=znew[o.id]) for o in layout.objects]
    if existing is None:
        objects.append(moved)
    checks = check_relations(objects, _frames_from_checks(new_checks), aspect=aspect)
    drm, order = _drm_from_checks([o.id for o in objects], checks)
    missing = [m for m in layout.missing_assets if m != entity.id]
    return Layout(text=layout.text, context=layout.context, objects=objects, relations=checks, aspect=aspect,
                  drm=drm[1:, 1:].copy(), order=order, context_scores=dict(layout.context_scores), seed=seed,
                  drm_nodes=[o.id for o in objects], context_drm=drm, missing_assets=missing)


def place_free(layout: Layout, entity: Entity, *, seed: int, priors: SpatialPriors | None = None,
               params: PlacementParams | None = None) -> Layout:
    """Add ``entity`` with no relation ("add a tree"): sized on the layout's scale (the metres-per-canvas-height
    of its ground objects, as :func:`place_relative` does), placed like an unrelated object of
    :func:`plan_layout` (on the context's ground line, or at a sky height, away from the others). Every other
    object keeps its box; the new one is drawn over the objects whose foot is higher (farther)."""
    priors = priors or SpatialPriors.default()
    params = params or PlacementParams()
    if any(o.id == entity.id for o in layout.objects):
        raise SketchbotInputError(f"the layout already has an object {entity.id!r}")
    aspect = layout.aspect
    placed = {o.id: _Placed(o.id, o.label, np.array([o.box[0] * aspect, o.box[1], o.box[2] * aspect, o.box[3]]),
                            priors.is_sky(o.label)) for o in layout.objects}
    # the sizes plan_layout would give the scene with the new object, brought to the scale the layout has now
    # (the ratio of the present boxes to the recomputed ones: edits such as zoom_in may have changed it)
    ents = [Entity(o.id, o.label, o.label, tuple(o.properties)) for o in layout.objects] + [entity]
    sizes = object_sizes(ents, [], priors, aspect, params.max_ground_height)
    ratios = [placed[o.id].box[3] / sizes[o.id][1] for o in layout.objects if not placed[o.id].sky]
    w, h = sizes[entity.id]
    if not priors.is_sky(entity.label) and ratios:
        r = float(np.median(ratios))
        w, h = w * r, h * r
        shrink = min(1.0, 0.95 * aspect / w, params.max_ground_height / h)
        w, h = w * shrink, h * shrink
    rng = np.random.default_rng(seed)
    box = _place_one(entity.id, entity.label, float(w), float(h), [], placed, set(), priors, aspect, rng, params,
                     band=ground_band(layout.context, entity.label))
    foot = float(box[1] + box[3])
    sky = priors.is_sky(entity.label)
    # z: over every object drawn before it in plan_layout's order (sky first, then by foot line)
    below = [o.z for o in layout.objects if (priors.is_sky(o.label) and not sky)
             or (priors.is_sky(o.label) == sky and o.box[1] + o.box[3] <= foot)]
    z_new = (max(below) + 0.5) if below else 0.5
    ranked = sorted([(float(o.z), o.id) for o in layout.objects] + [(z_new, entity.id)])
    znew = {i: k + 1 for k, (_, i) in enumerate(ranked)}
    obj = LayoutObject(id=entity.id, label=entity.label, box=_to_norm(box, aspect), z=znew[entity.id],
                       properties=tuple(entity.properties))
    objects = [replace(o, z=znew[o.id]) for o in layout.objects] + [obj]
    return replace(layout, objects=objects, order=[*layout.order, entity.id])
