"""Edits of a laid-out scene (the tuning of section 4.4.3, Table 4.1, plus add and remove): what each edit does
to the description, the DRM and the layout. The one owner of those changes: the scene stage and the pipeline
call :func:`apply_edit` and :func:`edited_description`, and patch none of them themselves.

The description owns the relation frames and the DRM is always the scene DRM of the description
(eq. 4.1-4.4). ``add`` and ``remove`` change the set of objects, so they change the description (the entity
and its frame, or the entity and every frame naming it) and the DRM and the placement order with it.
``move``, ``zoom_in`` / ``zoom_out`` and ``change_img`` are tuning events: they change where an object is or
how it is drawn, not what the description says, so the frames and the DRM stay. After every edit the
relations of the frames whose objects are all present are checked again. Every object an edit does not
touch keeps its box.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from app.errors import SketchbotInputError
from app.language.model import (
    Description,
    EditCommand,
    EditKind,
    Entity,
    Relation,
    RelationFrame,
    next_entity_id,
)
from app.layout.arrangement import to_norm
from app.layout.drm import CONTEXT_NODE, Constraint, scene_drm
from app.layout.ground import ground_band
from app.layout.model import Layout, LayoutObject
from app.layout.predicates import check_relations, to_canvas
from app.layout.priors import SpatialPriors
from app.layout.relation_groups import DRAWN_OVER, OVERLAPPING
from app.layout.sampler import PlacedObject, PlacementParams, PlacementRequest, place_one
from app.layout.sizing import size_among, size_beside


def _added_entities(description: Description, command: EditCommand) -> tuple[Entity, ...]:
    """The objects an add brings, each with an id the description does not have yet."""
    taken = [e.id for e in description.entities]
    entities = list(command.new_entities)
    if not entities:
        if not command.target:
            raise SketchbotInputError(f"add what? the edit {command.text!r} names no object")
        entities = [Entity(id=next_entity_id(command.target, taken), label=command.target, text=command.target)]
    out = []
    for entity in entities:
        if entity.id in taken:
            entity = replace(entity, id=next_entity_id(entity.label, taken))
        taken.append(entity.id)
        out.append(entity)
    return tuple(out)


def edited_description(description: Description, command: EditCommand) -> Description:
    """The description as the edit leaves it: an add appends its objects (and, placed relative to a theme, one
    frame each), a remove drops its object and every frame naming it; other edits keep it as it is.

    ``command`` names objects by id (``target``, ``theme``), as the language stage reads edits.
    """
    kind = EditKind(command.kind)
    if kind is EditKind.ADD:
        added = _added_entities(description, command)
        frames = description.frames
        if command.relation is not None and command.theme is not None:
            frames = (*frames, *(RelationFrame(e.id, command.relation, (command.theme,)) for e in added))
        return replace(description, entities=(*description.entities, *added), frames=frames)
    if kind is EditKind.REMOVE and command.target is not None:
        gone = command.target
        return replace(description, entities=tuple(e for e in description.entities if e.id != gone),
                       frames=tuple(f for f in description.frames if f.agent != gone and gone not in f.themes))
    return description


@dataclass(frozen=True)
class _Edit:
    """What a layout edit works on: the layout before, the description after, the command (ids resolved)."""

    layout: Layout
    description: Description
    command: EditCommand
    seed: int
    priors: SpatialPriors
    params: PlacementParams
    boxes: Mapping[str, tuple[float, float, float, float]]


def apply_edit(layout: Layout, description: Description, command: EditCommand, *, seed: int,
               priors: SpatialPriors | None = None, params: PlacementParams | None = None,
               boxes: Mapping[str, tuple[float, float, float, float]] | None = None,
               ) -> tuple[Description, Layout]:
    """The description and the layout after one edit (the inputs are not changed).

    ``command`` names objects by id: ``target`` the object moved, resized, redrawn or removed, ``theme`` the one
    an object is added or moved relative to. For ``zoom_in`` / ``zoom_out`` ``factor`` is the scale the object
    took (the scene stage passes what its picture became after clamping to the canvas, so the layout box follows
    the picture); for a ``move`` by ``offset`` likewise the offset taken (canvas fractions, y down). For
    ``change_img`` ``boxes`` are the layout boxes (by id) the new picture and what rests on, sits in or is held by
    it were given (the scene stage fits the box to the new picture's shape and re-places what it carries); for a
    move, a zoom and a remove those of what the object carries (moved or scaled with it, or come to rest where a
    removed one stood); the other objects keep theirs. A remove keeps the relations that named the removed object
    in ``Layout.removed``, unmet, with why.
    Raises :class:`SketchbotInputError` for an edit the layout cannot take (an unknown object, a zoom factor that
    is not a positive number, a move that says neither where to nor relative to what, ``undo``).
    """
    kind = EditKind(command.kind)
    handler = _LAYOUT_EDITS.get(kind)
    if handler is None:
        raise SketchbotInputError(f"{kind.value!r} is not an edit of the scene: it restores the previous revision")
    if kind is not EditKind.ADD:
        _object(layout, command.target)
    edited = edited_description(description, command)
    objects = handler(_Edit(layout, edited, command, seed, priors or SpatialPriors.default(),
                            params or PlacementParams(), dict(boxes or {})))
    ids = [o.id for o in objects]
    if ids == [o.id for o in layout.objects]:
        new_layout = replace(layout, objects=objects)
    else:  # the set of objects changed: the DRM and the placement order are those of the edited description
        new_layout = _with_drm_of(layout, objects, edited)
    present = set(ids)
    frames = [f for f in edited.frames if f.agent in present and all(t in present for t in f.themes)]
    removed = list(layout.removed)
    if kind is EditKind.REMOVE:
        # what the text said of the removed object is not shown now: reported so, with why, not dropped unseen
        gone = _object(layout, command.target)
        removed += [replace(r, satisfied=False, why=f"the {gone.label} was removed by the edit {command.text!r}")
                    for r in layout.relations if gone.id in (r.agent, *r.themes)]
    return edited, replace(new_layout, relations=check_relations(objects, frames, aspect=layout.aspect),
                           removed=removed)


def _with_drm_of(layout: Layout, objects: list[LayoutObject], description: Description) -> Layout:
    if [o.id for o in objects] != [e.id for e in description.entities]:
        raise ValueError(f"the layout's objects {[o.id for o in objects]} are not the description's entities "
                         f"{[e.id for e in description.entities]}: the DRM cannot be built")
    sd = scene_drm(description)
    present = {o.id for o in objects}
    return replace(layout, objects=objects, drm=sd.drm[1:, 1:].copy(), drm_nodes=list(sd.nodes[1:]),
                   context_drm=sd.drm, order=[n for n in sd.order if n != CONTEXT_NODE],
                   missing_assets=[m for m in layout.missing_assets if m in present])


def _object(layout: Layout, object_id: str | None) -> LayoutObject:
    try:
        return layout.object(object_id or "")
    except KeyError:
        raise SketchbotInputError(f"the layout has no object {object_id!r}") from None


def _entity(description: Description, obj: LayoutObject) -> Entity:
    try:
        return description.entity(obj.id)
    except KeyError:  # a layout made without this description: the object stands for its entity
        return Entity(id=obj.id, label=obj.label, text=obj.label, properties=obj.properties)


# --- the edits, one per kind ------------------------------------------------------------------------------------


def _add(edit: _Edit) -> list[LayoutObject]:
    """Each added object placed relative to the theme, or with no relation, in turn (each sees the ones before)."""
    command, objects = edit.command, list(edit.layout.objects)
    known = {o.id for o in objects}
    for entity in (e for e in edit.description.entities if e.id not in known):
        if command.relation is not None and command.theme is not None:
            objects = _place_relative(objects, entity, command.relation, command.theme, edit)
        else:
            objects = _place_free(objects, entity, edit)
    return objects


def _remove(edit: _Edit) -> list[LayoutObject]:
    """The object taken out; what it carried where it came to rest (``boxes``: on the floor where it stood)."""
    return _with_boxes([o for o in edit.layout.objects if o.id != edit.command.target], edit)


def _move(edit: _Edit) -> list[LayoutObject]:
    command, layout = edit.command, edit.layout
    obj = _object(layout, command.target)
    if command.relation is not None and command.theme is not None:
        return _with_boxes(_place_relative(layout.objects, _entity(edit.description, obj), command.relation,
                                           command.theme, edit), edit)
    if command.offset is not None:
        dx, dy = command.offset
        x, y, w, h = obj.box
        return _with_boxes(_with_box(layout.objects, obj.id, (x + dx, y + dy, w, h)), edit)
    raise SketchbotInputError(f"move of the {obj.label}: say where to (a direction or a relation)")


def _resize(edit: _Edit) -> list[LayoutObject]:
    """Scaled about the bottom centre (the object keeps standing where it stood), and shifted as its picture was
    when that was clamped to the canvas (``boxes``)."""
    factor = edit.command.factor
    if factor is None or factor <= 0 or not np.isfinite(factor):
        raise SketchbotInputError(f"zoom factor must be a positive number, got {factor}")
    obj = _object(edit.layout, edit.command.target)
    x, y, w, h = obj.box
    nw, nh = w * factor, h * factor
    # (shifted as its picture was, when the scene stage clamped it to the canvas: ``boxes`` has it then)
    box = edit.boxes.get(obj.id, (x + w / 2 - nw / 2, y + h - nh, nw, nh))
    return _with_boxes(_with_box(edit.layout.objects, obj.id, tuple(box)), edit)


def _redraw(edit: _Edit) -> list[LayoutObject]:
    """change_img: another picture, in the box it was given (``boxes``; the same box without it), and what it
    carries where it was re-placed."""
    known = {o.id for o in edit.layout.objects}
    unknown = sorted(set(edit.boxes) - known)
    if unknown:
        raise SketchbotInputError(f"the layout has no object {unknown[0]!r}")
    return [replace(o, box=tuple(edit.boxes[o.id])) if o.id in edit.boxes else o for o in edit.layout.objects]


_LAYOUT_EDITS: dict[EditKind, Callable[[_Edit], list[LayoutObject]]] = {
    EditKind.ADD: _add,
    EditKind.REMOVE: _remove,
    EditKind.MOVE: _move,
    EditKind.ZOOM_IN: _resize,
    EditKind.ZOOM_OUT: _resize,
    EditKind.CHANGE_IMG: _redraw,
}


def _with_box(objects: Sequence[LayoutObject], object_id: str, box: tuple[float, float, float, float],
              ) -> list[LayoutObject]:
    return [replace(o, box=box) if o.id == object_id else o for o in objects]


def _with_boxes(objects: Sequence[LayoutObject], edit: _Edit) -> list[LayoutObject]:
    """The objects with the boxes the scene stage gave what the edited object carries (``boxes``: moved, scaled
    or come to rest with it), but the edited object's own, which the edit sets."""
    unknown = sorted(set(edit.boxes) - {o.id for o in objects} - {edit.command.target})
    if unknown:
        raise SketchbotInputError(f"the layout has no object {unknown[0]!r}")
    return [replace(o, box=tuple(edit.boxes[o.id])) if o.id in edit.boxes and o.id != edit.command.target else o
            for o in objects]


# --- placement of one object among the others --------------------------------------------------------------------


def _place_relative(objects: Sequence[LayoutObject], entity: Entity, relation: Relation, theme_id: str,
                    edit: _Edit) -> list[LayoutObject]:
    """The objects with ``entity`` added (or moved, when it is one of them) to ``relation`` of ``theme_id``.

    The moved object keeps its size, a new one is sized on the scale of the theme (:func:`size_beside`); z is
    renumbered so the drawn-over order of the others is unchanged and the object is just over / under its
    theme. Edits such as "add a bird above the dog" or "put the cat on the sofa".
    """
    priors, aspect = edit.priors, edit.layout.aspect
    relation = Relation(relation)
    if relation == Relation.BETWEEN:
        raise SketchbotInputError("'between' needs two objects; name one object to place it relative to")
    ids = [o.id for o in objects]
    if theme_id not in ids:
        raise SketchbotInputError(f"there is no object {theme_id!r} to place {entity.label!r} relative to")
    if theme_id == entity.id:
        raise SketchbotInputError(f"cannot place {entity.label!r} relative to itself")
    canvas = {o.id: to_canvas(o.box, aspect) for o in objects}
    placed = {o.id: PlacedObject(o.id, o.label, canvas[o.id], priors.is_sky(o.label)) for o in objects
              if o.id != entity.id}
    existing = next((o for o in objects if o.id == entity.id), None)
    if existing is not None:
        w, h = canvas[entity.id][2], canvas[entity.id][3]
    else:
        w, h = size_beside(entity, next(o.label for o in objects if o.id == theme_id), canvas[theme_id], priors, aspect)
    related = frozenset({theme_id}) if relation in OVERLAPPING else frozenset()
    request = PlacementRequest(entity.label, float(w), float(h), [Constraint(entity.id, relation, (theme_id,), -1)],
                               related)
    box = place_one(request, placed, priors=priors, aspect=aspect, rng=np.random.default_rng(edit.seed),
                    params=edit.params)
    zs = {o.id: float(o.z) for o in objects if o.id != entity.id}
    sgn = DRAWN_OVER.get(relation)
    if sgn is None:
        zs[entity.id] = (max(zs.values()) + 1.0) if zs else 1.0
    else:
        zs[entity.id] = zs[theme_id] + 0.5 * sgn
    ranked = sorted(zs, key=lambda i: (zs[i], i != entity.id))
    znew = {i: k + 1 for k, i in enumerate(ranked)}
    on_left = canvas[theme_id][0] + canvas[theme_id][2] / 2 < box[0] + box[2] / 2
    moved = LayoutObject(id=entity.id, label=entity.label, box=to_norm(box, aspect), z=znew[entity.id],
                         facing=("left" if on_left else "right") if priors.turns_to_face(entity.label) else None,
                         properties=tuple(entity.properties) or (existing.properties if existing else ()))
    out = [moved if o.id == entity.id else replace(o, z=znew[o.id]) for o in objects]
    if existing is None:
        out.append(moved)
    return out


def _place_free(objects: Sequence[LayoutObject], entity: Entity, edit: _Edit) -> list[LayoutObject]:
    """The objects with ``entity`` added with no relation ("add a tree"): sized among the others
    (:func:`size_among`), placed like an unrelated object of :func:`app.layout.placement.plan_layout` (on the
    context's ground line, or at a sky height, away from the others), drawn over the objects whose foot is
    higher (farther)."""
    priors, aspect = edit.priors, edit.layout.aspect
    if any(o.id == entity.id for o in objects):
        raise SketchbotInputError(f"the layout already has an object {entity.id!r}")
    placed = {o.id: PlacedObject(o.id, o.label, to_canvas(o.box, aspect), priors.is_sky(o.label))
              for o in objects}
    others = [Entity(o.id, o.label, o.label, tuple(o.properties)) for o in objects]
    w, h = size_among(entity, others, {o.id: o.box[3] for o in objects}, priors, aspect,
                      edit.params.max_ground_height)
    request = PlacementRequest(entity.label, float(w), float(h),
                               band=ground_band(edit.layout.context, entity.label, entity.state))
    box = place_one(request, placed, priors=priors, aspect=aspect, rng=np.random.default_rng(edit.seed),
                    params=edit.params)
    foot = float(box[1] + box[3])
    sky = priors.is_sky(entity.label)
    # z: over every object drawn before it in plan_layout's order (sky first, then by foot line)
    below = [o.z for o in objects if (priors.is_sky(o.label) and not sky)
             or (priors.is_sky(o.label) == sky and o.box[1] + o.box[3] <= foot)]
    z_new = (max(below) + 0.5) if below else 0.5
    ranked = sorted([(float(o.z), o.id) for o in objects] + [(z_new, entity.id)])
    znew = {i: k + 1 for k, (_, i) in enumerate(ranked)}
    obj = LayoutObject(id=entity.id, label=entity.label, box=to_norm(box, aspect), z=znew[entity.id],
                       properties=tuple(entity.properties))
    return [replace(o, z=znew[o.id]) for o in objects] + [obj]
