"""Edits of a laid-out scene: an object added, moved, resized or removed, every other object keeping its box."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from app.errors import SketchbotInputError
from app.language.model import Entity, Relation, RelationFrame
from app.layout.arrangement import to_norm
from app.layout.drm import CONTEXT_NODE, Constraint, close_drm, drm_order, initial_drm
from app.layout.ground import ground_band
from app.layout.model import Layout, LayoutObject, RelationCheck
from app.layout.predicates import check_relations
from app.layout.priors import SpatialPriors
from app.layout.relation_groups import DRAWN_OVER, OVERLAPPING
from app.layout.sampler import PlacedObject, PlacementParams, PlacementRequest, place_one
from app.layout.sizing import MAX_GROUND_HEIGHT, MIN_SIDE, MIN_VISIBLE_SIDE, object_sizes, size_factor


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
    placed = {o.id: PlacedObject(o.id, o.label, canvas[o.id], priors.is_sky(o.label)) for o in layout.objects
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
        f = size_factor(entity.properties)
        w, h = em[0] * s * f, em[1] * s * f
        shrink = min(1.0, 0.95 * aspect / w, 0.95 / h)
        grow = max(1.0, MIN_VISIBLE_SIDE / math.sqrt(w * h * shrink * shrink))
        grow = min(grow, 0.95 * aspect / (w * shrink), 0.95 / (h * shrink))
        w, h = max(w * shrink * grow, MIN_SIDE), max(h * shrink * grow, MIN_SIDE)
    con = Constraint(entity.id, relation, (theme_id,), -1)
    related = {theme_id} if relation in OVERLAPPING else set()
    rng = np.random.default_rng(seed)
    request = PlacementRequest(entity.label, float(w), float(h), [con], frozenset(related))
    box = place_one(request, placed, priors=priors, aspect=aspect, rng=rng, params=params)
    # relations: drop the moved object's old relation to this theme, add the new one
    old = [c for c in layout.relations if not (c.agent == entity.id and theme_id in c.themes)
           and not (entity.id in c.themes and c.agent == theme_id)]
    new_checks = [*old, RelationCheck(entity.id, relation.value, (theme_id,), False)]
    placed[entity.id] = PlacedObject(entity.id, entity.label, box, priors.is_sky(entity.label))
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
    moved = LayoutObject(id=entity.id, label=entity.label, box=to_norm(box, aspect), z=znew[entity.id],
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
    placed = {o.id: PlacedObject(o.id, o.label, np.array([o.box[0] * aspect, o.box[1], o.box[2] * aspect, o.box[3]]),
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
    request = PlacementRequest(entity.label, float(w), float(h), band=ground_band(layout.context, entity.label))
    box = place_one(request, placed, priors=priors, aspect=aspect, rng=rng, params=params)
    foot = float(box[1] + box[3])
    sky = priors.is_sky(entity.label)
    # z: over every object drawn before it in plan_layout's order (sky first, then by foot line)
    below = [o.z for o in layout.objects if (priors.is_sky(o.label) and not sky)
             or (priors.is_sky(o.label) == sky and o.box[1] + o.box[3] <= foot)]
    z_new = (max(below) + 0.5) if below else 0.5
    ranked = sorted([(float(o.z), o.id) for o in layout.objects] + [(z_new, entity.id)])
    znew = {i: k + 1 for k, (_, i) in enumerate(ranked)}
    obj = LayoutObject(id=entity.id, label=entity.label, box=to_norm(box, aspect), z=znew[entity.id],
                       properties=tuple(entity.properties))
    objects = [replace(o, z=znew[o.id]) for o in layout.objects] + [obj]
    return replace(layout, objects=objects, order=[*layout.order, entity.id])
