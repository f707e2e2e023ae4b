"""The sampler of one object's box (section 4.4.2).

Candidate centroids are drawn from the learned relative-location priors of each theme (:mod:`app.layout.priors`)
and from the relation's own region (:mod:`app.layout.proposals`), and scored; the centroid is then sampled
(seeded) among the candidates that lie in the *intersection* of the regions of all its relations (every
predicate of :mod:`app.layout.predicates` holds with the placement margin), weighted by the prior likelihood,
the ground line and a penalty for covering unrelated objects. When the intersection is empty the candidate
closest to feasible (smallest total violation) is taken and the unmet relation is reported by the
satisfaction check.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from app.language.model import Relation
from app.layout.drm import Constraint
from app.layout.ground import GROUND_SD, ground_band, support_target
from app.layout.kinds import RIDEABLE, ROOM_BENEATH, SEATS, hang_line, hang_lowest, hangs_on_wall, overhead_rise
from app.layout.predicates import violation
from app.layout.priors import BOX_BACKOFF_WEIGHT, BoxTarget, SpatialPriors
from app.layout.proposals import (
    DIRECTIONS,
    EDGE_MARGIN,
    boxes_at,
    clip_centres,
    far_proposals,
    overlap_matrix,
    relation_proposals,
)
from app.layout.relation_groups import DEPTH, VERTICAL
from app.layout.sizing import MAX_GROUND_HEIGHT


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
    box_weight: float = 1.0  # the learned typical box (a tie-breaker among the places the relations allow)
    max_ground_height: float = MAX_GROUND_HEIGHT


@dataclass
class PlacedObject:
    """An object placed so far: its box in canvas units (x, y, w, h; x scaled by the aspect)."""

    id: str
    label: str
    box: np.ndarray
    sky: bool


@dataclass(frozen=True)
class PlacementRequest:
    """One object to place and what constrains it.

    ``constraints`` are the relations it must satisfy; ``soft`` relations (see
    :func:`app.layout.arrangement.sibling_constraints`) only weigh in the score. ``related``: the objects it
    may overlap. ``room``: the room (left, right, top, bottom) it must leave for its dependents
    (:func:`app.layout.arrangement.room_needed`). ``band`` is the ground band (:func:`ground_band`);
    ``standing`` the themes this object stands on (not rides); ``low_sky``: a sky object beside a ground
    object ("a dog to the left of a bird") flies low, just above the ground; ``clear`` = (box, gap): keep at
    least ``gap`` sideways from that box (room for an object between the two); ``lifted``: something goes
    below / under this object, so it leaves the ground line (its room below counts). ``held`` = (the holder's
    box, overhead): the object is held, its centre at the holder's hand (beside the body at hand height), or
    held up overhead with its lower end at the hand (an umbrella). ``carrier``: what it rests on, down a stack
    (:func:`app.layout.predicates.carriers`), where in front of / behind judge it. ``box``: its learned
    typical box in a picture (:class:`app.layout.priors.BoxPrior`), where it goes when nothing else decides.
    """

    label: str
    width: float
    height: float
    constraints: Sequence[Constraint] = ()
    related: frozenset[str] = frozenset()
    room: np.ndarray | None = None
    soft: Sequence[Constraint] = ()
    band: tuple[float, float, float] | None = None
    standing: frozenset[str] = frozenset()
    low_sky: bool = False
    clear: Sequence[tuple[np.ndarray, float]] = ()
    lifted: bool = False
    held: tuple[np.ndarray, bool] | None = None
    carrier: str | None = None
    box: BoxTarget | None = None


def _pos(v: np.ndarray) -> np.ndarray:
    return np.maximum(v, 0.0)


def _pos_sum(v: np.ndarray) -> np.ndarray:
    return np.maximum(v, 0.0).sum(axis=1)


#: The share of its box (or the other's, if smaller) an object may overlap an object it is not related to:
#: placement looks for a place clear of it beyond that, and a layout with such a pile is tried again.
MAX_OTHERS_OVERLAP = 0.25
#: Spread of an "on" agent's bottom around its theme's support line, as a share of the theme's height.
SUPPORT_SD = 0.04
#: Spread (canvas heights) of a held object's centre around the holder's hand.
HAND_SD = 0.02
#: Where the hand is, as a fraction of the holder's height from its top (a person's hand hangs at the hip).
HAND_DEPTH = 0.55


def _hand_targets(held: tuple[np.ndarray, bool], w: float, h: float, rise: float) -> np.ndarray:
    """Centres (x, y) of an object of size (w, h) held by the holder whose box is ``held[0]``: beside the body
    touching it at hand height, left or right; held overhead (an umbrella), its lower end at the hand and its
    top over the head by ``rise`` of its height (:func:`~app.layout.kinds.overhead_rise`)."""
    (bx, by, bw, bh), overhead = held
    hand_y = by + HAND_DEPTH * bh
    if overhead:
        cx = bx + bw / 2
        # its top over the head by ``rise`` of its height: an umbrella shorter than the reach from the hand to over
        # the head keeps its canopy over the head (not over the face), its handle towards the hand; a balloon floats
        # over the head, its string towards the hand
        cy = min(hand_y - h / 2, by - rise * h + h / 2)
        return np.array([[cx - 0.2 * bw, cy], [cx + 0.2 * bw, cy]])
    return np.array([[bx - w / 2, hand_y], [bx + bw + w / 2, hand_y]])


def place_one(request: PlacementRequest, placed: dict[str, PlacedObject], *, priors: SpatialPriors, aspect: float,
              rng: np.random.Generator, params: PlacementParams) -> np.ndarray:
    """The box (canvas units) of one object: sample from the intersection of its relation regions."""
    label, w, h, cons, soft = request.label, request.width, request.height, request.constraints, request.soft
    related, room, standing, clear, lifted = (request.related, request.room, request.standing, request.clear,
                                              request.lifted)
    sky = priors.is_sky(label)
    ground = not sky
    cy_mu, cy_sd, _, _ = priors.vertical(label)
    g_top, g_line, g_bottom = request.band or ground_band(None, label)
    if sky and request.low_sky:
        cy_mu, cy_sd = g_top - 0.15, 0.06
    box = request.box
    if box is not None:  # the learned box in canvas units; the foot line moves towards its foot (by evidence)
        box_c = np.array([box.cx * aspect, box.cy])
        box_sd = np.array([max(box.sd_cx * aspect, 0.05), max(box.sd_cy, 0.05)])
        learned_foot = min(max(box.cy + box.h / 2, g_top), g_bottom)
        g_line += box.n / (box.n + BOX_BACKOFF_WEIGHT) * (learned_foot - g_line)
    k = params.candidates
    held = request.held
    # (under a thing on the wall it stands on the floor below it: a dog under a clock)
    vertical_free = held is None and not lifted and not any(
        (c.relation in VERTICAL and not (c.relation == Relation.UNDER and hangs_on_wall(placed[c.themes[0]].label)))
        or (c.relation == Relation.BETWEEN and any(placed[t].sky for t in c.themes)) for c in cons)
    on_ground = ground and vertical_free
    depth_free = on_ground and any(c.relation in DEPTH for c in cons)
    # resting on something, it is in front of or behind things where what carries it is (as the check judges it)
    carrier = placed.get(request.carrier) if request.carrier is not None else None
    supports = [(support_target(label, placed[c.themes[0]].label, h, placed[c.themes[0]].box,
                                c.themes[0] in standing, priors), placed[c.themes[0]].box)
                for c in cons if c.relation == Relation.ON]
    # under something with room beneath (a table): on the floor between its legs, the foot on the theme's foot line
    floors = [(float(placed[c.themes[0]].box[1] + placed[c.themes[0]].box[3]), placed[c.themes[0]].box)
              for c in cons if c.relation == Relation.UNDER and placed[c.themes[0]].label.lower() in ROOM_BENEATH]
    # hanging from something: the top at its hang line (a branch's underside, a tree's crown), under its middle
    hangs = [(float(placed[c.themes[0]].box[1] + hang_line(placed[c.themes[0]].label) * placed[c.themes[0]].box[3]),
              placed[c.themes[0]].box) for c in cons if c.relation == Relation.HANGING_FROM]
    riders = [c.themes[0] not in standing and placed[c.themes[0]].label.lower() in RIDEABLE | SEATS
              and priors.group(label) == "person" for c in cons if c.relation == Relation.ON]
    parts = []
    theme_boxes = [[placed[t].box for t in c.themes] for c in cons]
    # hanging_from: how low the top may reach on each theme (its label's), looked up once, not per candidate batch
    theme_lowest = [hang_lowest(placed[c.themes[0]].label) for c in cons]
    soft_lowest = [hang_lowest(placed[c.themes[0]].label) for c in soft]
    offset_priors = []
    for c, tb in zip(cons, theme_boxes, strict=True):
        b = tb[0]
        g = ground and not placed[c.themes[0]].sky
        parts.append(relation_proposals(c.relation, w, h, tb, rng, k // 2, g))
        if c.relation in DIRECTIONS:
            parts.append(far_proposals(c.relation, w, h, b, rng, k // 4, aspect))
        if c.relation != Relation.BETWEEN:
            op = priors.offset_prior(label, placed[c.themes[0]].label)
            offset_priors.append((op, b))
            off = op.sample(rng, k // 2)
            parts.append(np.stack([b[0] + b[2] / 2 + off[:, 0] * (w + b[2]) / 2,
                                   b[1] + b[3] / 2 + off[:, 1] * (h + b[3]) / 2], 1))
    for c in soft:
        tb = [placed[c.themes[0]].box]
        parts.append(relation_proposals(c.relation, w, h, tb, rng, k // 4, ground and not placed[c.themes[0]].sky))
    hands = _hand_targets(held, w, h, overhead_rise(label)) if held is not None else None
    if hands is not None:  # held: at the holder's hand, either side
        pick = hands[rng.integers(0, len(hands), k // 2)]
        parts.append(pick + rng.normal(0.0, 0.015, (k // 2, 2)))
    for target, b in floors:
        parts.append(np.stack([b[0] + b[2] / 2 + rng.uniform(-0.35, 0.35, k // 4) * b[2],
                               np.full(k // 4, target - h / 2)], 1))
    for target, b in supports:  # on: the bottom at the theme's support line
        # anywhere along the support, not only its middle: two cats on one bed sit side by side
        parts.append(np.stack([b[0] + b[2] / 2 + rng.uniform(-0.4, 0.4, k // 4) * b[2],
                               target + rng.normal(0.0, 0.02, k // 4) * b[3] - h / 2], 1))
    for target, b in hangs:
        parts.append(np.stack([b[0] + b[2] / 2 + rng.uniform(-0.3, 0.3, k // 4) * b[2],
                               target + rng.normal(0.0, 0.01, k // 4) + h / 2], 1))
    if on_ground and parts:  # the relation proposals again with the foot on the ground band
        rel_c = np.concatenate(parts)
        pick = rel_c[rng.integers(0, len(rel_c), k // 2)]
        foot = rng.uniform(g_top, g_bottom, k // 2) if depth_free else rng.normal(g_line, GROUND_SD, k // 2)
        parts.append(np.stack([pick[:, 0], foot - h / 2], 1))
    if box is not None:  # around the learned box (the foot on the ground line when the height is free)
        near = box_c + rng.normal(0.0, 1.0, (k // 2, 2)) * box_sd
        if on_ground:
            near[:, 1] = rng.normal(g_line, GROUND_SD, k // 2) - h / 2
        parts.append(near)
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
        for c, tb, lowest in zip(cons, theme_boxes, theme_lowest, strict=True):
            grounded = not (sky or placed[c.themes[0]].sky)
            where = (np.broadcast_to(carrier.box, boxes.shape) if carrier is not None and c.relation in DEPTH
                     else boxes)
            v += violation(c.relation, where, tb, margin=margin, aspect=aspect, grounded=grounded,
                           hang_lowest=lowest, wall=hangs_on_wall(placed[c.themes[0]].label))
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
            sd = SUPPORT_SD * b[3] + 0.005
            score -= params.support_weight * 0.5 * ((centres[:, 1] + h / 2 - target) / sd) ** 2
            # astride: over the middle of the theme; else towards the middle, as far as the others on it allow
            spread = 0.12 if rider else 0.25
            score -= params.support_weight * 0.5 * ((centres[:, 0] - b[0] - b[2] / 2) / (spread * b[2])) ** 2
        for target, b in floors:  # on the floor beneath, towards the middle as far as the others allow
            score -= params.support_weight * 0.5 * ((centres[:, 1] + h / 2 - target) / GROUND_SD) ** 2
            score -= params.support_weight * 0.5 * ((centres[:, 0] - b[0] - b[2] / 2) / (0.25 * b[2])) ** 2
        for target, b in hangs:  # the top at the hang line, towards the middle as far as the others allow
            score -= params.support_weight * 0.5 * ((centres[:, 1] - h / 2 - target) / (SUPPORT_SD * b[3] + 0.005)) ** 2
            score -= params.support_weight * 0.5 * ((centres[:, 0] - b[0] - b[2] / 2) / (0.25 * b[2])) ** 2
        if hands is not None:  # in contact with the hand: the nearest hand target
            d2 = ((centres[:, None, :] - hands[None, :, :]) ** 2).sum(axis=2).min(axis=1)
            score -= params.support_weight * 0.5 * d2 / HAND_SD ** 2
        if box is not None:  # the learned centre (across only, when the foot line places it vertically)
            z2 = ((centres - box_c) / box_sd) ** 2
            score -= params.box_weight * 0.5 * (z2[:, 0] if on_ground else z2.sum(axis=1))
        if len(others):
            score -= params.overlap_weight * overlap_matrix(boxes, others).sum(axis=1)
            d2 = (centres[:, None, 0] - oc[None, :, 0]) ** 2 + (centres[:, None, 1] - oc[None, :, 1]) ** 2
            score -= params.crowd_weight * np.exp(-d2 * inv_2sig2).sum(axis=1)  # spread, do not pile up
        if not cons and not placed:
            score -= 6.0 * ((centres[:, 0] - aspect / 2) / aspect) ** 2  # the first object: a pull to the middle
        if room is not None and room.any():
            # the room below ends at the ground line, where what goes beneath stands, not at the canvas bottom
            avail = np.stack([boxes[:, 0], aspect - boxes[:, 0] - w, boxes[:, 1], g_line - boxes[:, 1] - h], 1)
            score -= params.room_weight * _pos_sum(room[None, :] - avail)
        for c, lowest in zip(soft, soft_lowest, strict=True):
            score -= params.soft_weight * violation(c.relation, boxes, [placed[c.themes[0]].box], aspect=aspect,
                                                    hang_lowest=lowest, wall=hangs_on_wall(placed[c.themes[0]].label))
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
    centres = clip_centres(np.concatenate(parts), w, h, aspect)
    boxes = boxes_at(centres, w, h)
    if not cons:
        ok = violations(boxes, 0.0) <= 1e-9  # the ground band
        if lifted and room is not None and room[3] > 0:  # raised for what goes below it: the room down to the
            # ground line where it fits, where what stands under it stands (a dog under a clock on the wall: a clock
            # with room only down to the canvas bottom left the dog standing below the floor), else down to the
            # band's bottom, else to the canvas bottom (the score's room ends at the ground line, which a tall
            # stack may pass)
            for floor in (g_line, g_bottom, 1.0 - EDGE_MARGIN):
                roomy = ok & (floor - boxes[:, 1] - h >= room[3])
                if roomy.any():
                    ok = roomy
                    break
        return sample(centres, boxes, ok if ok.any() else np.ones(len(boxes), dtype=bool))
    # the intersection of the relation regions (placement margin), else of the plain relations
    # a held thing touches its holder: the plain relation, not its clear-of-the-theme placement margin
    target = violations(boxes, 0.0 if held is not None else 1.0)
    check = violations(boxes, 0.0)
    # the clear cases of the relations (placement margin) first, the plain relations next; either only where the
    # object is settled when it can be: clear of the others (two cats on one bed side by side, though the clearest
    # "on" is the middle of the bed for each) and resting on its support line, not floating over it
    settled = (overlap_matrix(boxes, others).max(axis=1) <= MAX_OTHERS_OVERLAP if len(others)
               else np.ones(len(boxes), dtype=bool))
    for target_y, b in supports:
        settled &= np.abs(boxes[:, 1] + h - target_y) <= 3.0 * (SUPPORT_SD * b[3] + 0.005)
    for target_y, _ in floors:
        settled &= np.abs(boxes[:, 1] + h - target_y) <= 2.0 * GROUND_SD
    for target_y, b in hangs:
        settled &= np.abs(boxes[:, 1] - target_y) <= 3.0 * (SUPPORT_SD * b[3] + 0.005)
    for ok in (target <= 1e-9, check <= 1e-9):
        if (ok & settled).any():
            return sample(centres, boxes, ok & settled)
    for ok in (target <= 1e-9, check <= 1e-9):
        if ok.any():
            return sample(centres, boxes, ok)
    # empty so far: refine around the least violating candidates, then take the closest feasible one
    for step in (0.08, 0.03, 0.01):
        best = np.argsort(check, kind="stable")[:12]
        jitter = rng.normal(0.0, step, (len(best), 12, 2)).reshape(-1, 2)
        c2 = clip_centres(np.repeat(centres[best], 12, axis=0) + jitter, w, h, aspect)
        b2 = boxes_at(c2, w, h)
        centres, boxes = np.concatenate([centres, c2]), np.concatenate([boxes, b2])
        check = np.concatenate([check, violations(b2, 0.0)])
        if (ok := check <= 1e-9).any():
            return sample(centres, boxes, ok, 10.0 * np.minimum(violations(boxes, 1.0), 1.0))
    order = np.argsort(check, kind="stable")[:16]
    closest = order[np.round(check[order], 6) == np.round(check[order[0]], 6)]
    sc = scores(centres[closest], boxes[closest])
    return boxes[closest[int(np.argmax(sc))]]

