"""Edits of a composed scene through the tuning supervisor (section 4.4.3, Table 4.1): one handler per edit kind.

- zoom_in / zoom_out: the picture scaled about its bottom centre, clamped to the canvas, + merge;
- move: by an offset (clamped to the canvas) or relative to another object (placed by the layout stage) + merge;
- change_img: the next candidate picture, verified through S1, + resize + merge;
- add: per object, add + retrieve_img + resize + merge;
- remove: remove + merge.

A handler fires the tuning events and changes the scene's objects; what the edit does to the description, the
DRM and the layout is :func:`app.layout.incremental.apply_edit`'s, which it is given the edit with its objects
resolved to the scene's ids (and, for zoom and an offset move, the scale or offset the picture took). Objects
the edit does not touch keep their picture and placement exactly.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from app.des import SupervisorRuntime
from app.des.models.scene import (
    ADD,
    CHANGE_IMG,
    MERGE,
    MOVE,
    READY,
    REMOVE,
    RESIZE,
    RETRIEVE_IMG,
    ZOOM_IN,
    ZOOM_OUT,
    tuning_supervisor,
)
from app.errors import SketchbotInputError
from app.language.model import Description, EditCommand, EditKind, Relation, RelationFrame
from app.layout import incremental
from app.layout.model import Layout, LayoutObject
from app.layout.predicates import holds, to_canvas
from app.scene.boxes import clamp_box, layout_box, scale_box, shift_box
from app.scene.holding import carried_along, held_pairs, kept_trial, relation_checks
from app.scene.model import Scene
from app.scene.render import content_aspect
from app.scene.supervision import Drawn, SupervisedRun, step
from app.scene.verified import VerifiedImage

if TYPE_CHECKING:
    from app.scene.generator import SceneGenerator

#: default zoom factors when an edit gives none ("make the dog bigger").
ZOOM_IN_FACTOR = 1.25
ZOOM_OUT_FACTOR = 0.8


@dataclass
class SceneEdit:
    """One ``apply_edit`` call: its run, the tuning supervisor, the edit, and the scene's objects as they change."""

    generator: SceneGenerator
    run: SupervisedRun
    rt: SupervisorRuntime
    layout: Layout
    description: Description
    command: EditCommand
    drawn: list[Drawn]
    seed: int

    def layout_after(self, resolved: EditCommand,
                     boxes: dict[str, tuple[float, float, float, float]] | None = None) -> Layout:
        """The layout after the edit, given as ``resolved``: its objects named by the scene's ids (``boxes``: those
        a redrawn object and what it carries took)."""
        return incremental.apply_edit(self.layout, self.description, resolved, seed=self.seed, boxes=boxes)[1]


@dataclass(frozen=True)
class _Target:
    """The object an edit changes: its index in the drawn objects, what is drawn, its layout object and adjectives."""

    index: int
    drawn: Drawn
    obj: LayoutObject
    properties: tuple[str, ...]


def edit_scene(generator: SceneGenerator, scene: Scene, layout: Layout, description: Description,
               command: EditCommand, *, seed: int, run: SupervisedRun) -> tuple[Scene, Layout]:
    """One edit through the tuning supervisor; a new scene and layout (the inputs are not modified)."""
    drawn = generator.drawn_of(scene)
    rt = SupervisorRuntime(tuning_supervisor(), on_event=run.callback)
    handler = SCENE_EDITS.get(EditKind(command.kind))
    if handler is None:
        raise SketchbotInputError("undo restores the previous revision; it is not an edit of the scene")
    # a new picture or size of a holder (or of a held thing) is slid into contact again; after any edit the holding
    # relations are judged on the drawing, as generation judges them (app.scene.holding)
    movable: set[str] = set()
    target: str | None = None
    if command.target:
        try:
            target = drawn[generator.target_index(drawn, command.target, command.text)].instance.id
        except SketchbotInputError:
            target = None  # the handler reports it
    if EditKind(command.kind) in (EditKind.CHANGE_IMG, EditKind.ZOOM_IN, EditKind.ZOOM_OUT) and target is not None:
        movable = {target} | {a for a, h, _ in held_pairs(description.frames) if h == target}
    # a new picture re-places what the object carries (editing._change_img): rested, seated, held and put in windows
    # again below, as generation does
    carried = (set(carried_by(description, layout, target))
               if EditKind(command.kind) == EditKind.CHANGE_IMG and target is not None else set())
    new_layout = handler(SceneEdit(generator, run, rt, layout, description, command, drawn, seed))
    assert rt.state == READY
    if EditKind(command.kind) == EditKind.CHANGE_IMG and target is not None:
        drawn = generator.rest_on_supports(drawn, new_layout, movable=carried | {target}, settle=True)
        movable |= carried
    moved = {target} if target is not None and EditKind(command.kind) == EditKind.MOVE else set()
    # an occupant moved out of its vehicle is seen whole where it was put; one whose vehicle changed is placed in a
    # window again (app.scene.occupants)
    drawn = [Drawn(replace(d.instance, clip_px=None), d.image) if d.instance.id in moved else d for d in drawn]
    drawn, new_layout = generator.in_windows(drawn, new_layout, description, {target} - moved if target else set())
    # a swimmer or one lying on the ground whose picture or size the edit changed is drawn so again; one moved is
    # seen whole where it was put (app.scene.in_setting)
    drawn, new_layout = generator.in_setting(drawn, new_layout, description, seed,
                                             {target} - moved if target else set())
    # a seated person, or the seat or mount under one, that the edit changed is seated again (a bigger horse, a
    # horse moved: its rider goes along); one the edit moved, or the text no longer seats, stands up where it is
    # (app.scene.seating)
    drawn, new_layout = generator.stand_up(run, drawn, new_layout, description, seed, moved)
    drawn, new_layout = generator.seated(drawn, new_layout, description, seed, {target} if target else set())
    drawn, new_layout = generator.held_in_hands(drawn, new_layout, description, movable)
    # what is worn goes where its wearer's head, neck or back now is (a bigger man, a new picture of him, a woman
    # moved), but not a worn thing the edit itself moved or resized: the user put it there (app.scene.worn)
    fixed = {target} if target is not None and EditKind(command.kind) in (
        EditKind.MOVE, EditKind.ZOOM_IN, EditKind.ZOOM_OUT) else set()
    drawn, new_layout = generator.worn_on_wearers(drawn, new_layout, description, fixed)
    return generator.render(drawn, scene.context, scene.seed, run.trace, list(scene.missing)), new_layout


def _target(edit: SceneEdit) -> _Target:
    idx = edit.generator.target_index(edit.drawn, edit.command.target, edit.command.text)
    d = edit.drawn[idx]
    edit.run.obj = d.instance.id
    try:
        obj = edit.layout.object(d.instance.id)
    except KeyError:
        raise SketchbotInputError(f"the layout has no object {d.instance.id!r}: scene and layout differ") from None
    return _Target(idx, d, obj, edit.generator.properties(edit.description, obj))


def _zoom(edit: SceneEdit) -> Layout:
    t = _target(edit)
    zoom_in = EditKind(edit.command.kind) == EditKind.ZOOM_IN
    factor = edit.command.factor or (ZOOM_IN_FACTOR if zoom_in else ZOOM_OUT_FACTOR)
    if factor <= 0 or not np.isfinite(factor):
        raise SketchbotInputError(f"zoom factor must be a positive number, got {factor}")
    if (zoom_in and factor < 1) or (not zoom_in and factor > 1):
        factor = 1.0 / factor  # "zoom in by 0.8" means bigger all the same
    step(edit.rt, ZOOM_IN if zoom_in else ZOOM_OUT)
    g, px = edit.generator, t.drawn.instance.box_px
    box = scale_box(px, factor, g.width, g.height)
    edit.drawn[t.index] = Drawn(replace(t.drawn.instance, box_px=box), t.drawn.image)
    new_layout = edit.layout_after(replace(edit.command, target=t.obj.id, factor=box[2] / px[2]))  # as drawn
    step(edit.rt, MERGE)
    return new_layout


def _move(edit: SceneEdit) -> Layout:
    t = _target(edit)
    g, command = edit.generator, edit.command
    step(edit.rt, MOVE)
    if command.relation is not None and command.theme is not None:
        theme_id = edit.drawn[g.target_index(edit.drawn, command.theme, command.text)].instance.id
        new_layout = edit.layout_after(replace(command, target=t.obj.id, theme=theme_id))
        box = g.fit(t.drawn.image, new_layout.object(t.obj.id).box, t.properties)
    elif command.offset is not None:
        dx, dy = command.offset
        px = t.drawn.instance.box_px
        box = shift_box(px, dx * g.width, dy * g.height, g.width, g.height)
        # the offset the picture took, clamped to the canvas
        offset = ((box[0] - px[0]) / g.width, (box[1] - px[1]) / g.height)
        new_layout = edit.layout_after(replace(command, target=t.obj.id, offset=offset))
    else:
        raise SketchbotInputError(f"move of the {t.obj.label}: say where to (a direction or a relation)")
    # a move beside another object turns it to face that one (the new layout says which side)
    flip = g.mirrored(new_layout.object(t.obj.id), t.drawn.image)
    edit.drawn[t.index] = Drawn(replace(t.drawn.instance, box_px=box, flip=flip,
                                        facing=g.drawn_facing(t.drawn.image, flip)), t.drawn.image)
    step(edit.rt, MERGE)
    return new_layout


def _change_img(edit: SceneEdit) -> Layout:
    """The next picture, in a box of its own shape (:func:`_refitted`), and what the object carries (what rests on
    it, sits or lies on it, is in it or is held by it) re-placed on the new box; the scene then rests, seats, holds
    and puts in windows what it carries as a fresh scene does (:func:`edit_scene`)."""
    t = _target(edit)
    g = edit.generator
    image = g.next_image(edit.run, t.obj, t.properties, t.drawn.image)
    if image is None:
        raise SketchbotInputError(f"there is no other picture of a {t.obj.label} to change to")
    edit.run.obj = t.obj.id
    step(edit.rt, CHANGE_IMG)
    boxes = _refitted(edit, t, image)
    box = g.fit(image, boxes[t.obj.id], t.properties)
    step(edit.rt, RESIZE)
    # the new picture may be drawn facing the other way: mirrored to the side the layout asks for
    flip = g.mirrored(t.obj, image)
    edit.drawn[t.index] = Drawn(replace(t.drawn.instance, box_px=box, asset=image.candidate.provenance,
                                        verified=image.verified, flip=flip, facing=g.drawn_facing(image, flip)),
                                image)
    # what it carries drawn in its re-placed layout box, as a fresh scene draws it (rested on the picture after)
    asset = g.candidate_asset(image.candidate)
    windows = asset is not None and bool(asset.windows)
    for k, d in enumerate(edit.drawn):
        moved = boxes.get(d.instance.id)
        if moved is None or d.instance.id == t.obj.id:
            continue
        if d.instance.clip_px is not None:
            # seen through a window: its layout box is what is seen of it. Moved with it, the whole picture and the
            # clip; in a window of the new picture after (app.scene.occupants). A new picture with no windows (an
            # open racing car) shows it whole: clipped to its own box, so the next picture's window takes it again
            was = edit.layout.object(d.instance.id).box
            dx, dy = round((moved[0] - was[0]) * g.width), round((moved[1] - was[1]) * g.height)
            (bx, by, bw, bh), (cx, cy, cw, ch) = d.instance.box_px, d.instance.clip_px
            box_px = (bx + dx, by + dy, bw, bh)
            clip = (cx + dx, cy + dy, cw, ch) if windows else box_px
            if not windows:
                boxes[d.instance.id] = layout_box(box_px, g.width, g.height)
            edit.drawn[k] = Drawn(replace(d.instance, box_px=box_px, clip_px=clip), d.image)
            continue
        props = edit.generator.properties(edit.description, edit.layout.object(d.instance.id))
        edit.drawn[k] = Drawn(replace(d.instance, box_px=g.fit(d.image, moved, props)), d.image)
    step(edit.rt, MERGE)
    return edit.layout_after(replace(edit.command, target=t.obj.id), boxes)


def carried_by(description: Description, layout: Layout, thing: str) -> list[str]:
    """What rests on, sits or lies on, is in or is held by ``thing``, down the chain (a cup on a tray on the table):
    what goes with it when its box changes. And what the layout stacks between: "a cup on a book on a table" read
    as the cup on both, the book is on the table by the layout's own predicate (the stack rule of
    ``check_relations``), so it goes along too."""
    frames = [*description.frames, *(RelationFrame(r.agent, Relation(r.relation), tuple(r.themes))
                                     for r in layout.relations)]
    ids = {o.id for o in layout.objects}
    carried = carried_along(thing, frames, ids)
    base = to_canvas(layout.object(thing).box, layout.aspect)
    between = [fr.themes[0] for fr in frames
               if fr.agent in carried and Relation(fr.relation) in (Relation.ON, Relation.IN) and len(fr.themes) == 1
               and fr.themes[0] in ids and fr.themes[0] != thing and fr.themes[0] not in carried
               and holds(Relation.ON, to_canvas(layout.object(fr.themes[0]).box, layout.aspect)[None, :], [base],
                         aspect=layout.aspect)[0]]
    for middle in dict.fromkeys(between):
        carried += [middle, *(m for m in carried_along(middle, frames, ids) if m not in carried and m != thing)]
    return list(dict.fromkeys(carried))


def _refitted(edit: SceneEdit, t: _Target, image: VerifiedImage) -> dict[str, tuple[float, float, float, float]]:
    """The layout boxes of a redrawn object and of what it carries (:func:`carried_by`). The object's box takes the
    new picture's shape, with the area and the bottom centre of the picture drawn before (a bunk bed is taller than
    the bed it replaces, a chesterfield lower than the sofa), clamped to the canvas; what it carries keeps its size
    and its place relative to the box (on the seat, in the basket: the scene rests it on the picture after). Kept
    only if every relation the layout satisfied still holds and nothing more is hidden (the keep-or-leave rule of
    app.scene.holding); else the old box, the picture fitted inside it as a fresh scene fits one."""
    g, layout = edit.generator, edit.layout
    carried = carried_by(edit.description, layout, t.obj.id)
    old = t.obj.box
    x, y, w, h = t.drawn.instance.box_px
    aspect = content_aspect(image.fetched)
    # a picture drawn at a share of its box (a head alone): the box is the whole thing's
    before = g.candidate_asset(t.drawn.image.candidate)
    area = w * h / (before.scale if before is not None else 1.0) ** 2
    side_w, side_h = np.sqrt(area * aspect), np.sqrt(area / aspect)
    # standing where it stood: too tall for the canvas above its foot, it is shrunk about its bottom centre (not
    # shifted down off its ground line)
    fits = min(1.0, (y + h) / side_h, g.width / side_w)
    side_w, side_h = side_w * fits, side_h * fits
    shaped = layout_box(clamp_box(x + w / 2 - side_w / 2, y + h - side_h, side_w, side_h, g.width, g.height),
                        g.width, g.height)

    def carried_to(new: tuple[float, float, float, float]) -> dict[str, tuple[float, float, float, float]]:
        out = {t.obj.id: new}
        for m in carried:
            mx, my, mw, mh = layout.object(m).box
            fx, fy = (mx + mw / 2 - old[0]) / old[2], (my + mh - old[1]) / old[3]  # its bottom centre, in the box
            cx, bottom = new[0] + fx * new[2], new[1] + fy * new[3]
            out[m] = layout_box(clamp_box((cx - mw / 2) * g.width, (bottom - mh) * g.height, mw * g.width,
                                          mh * g.height, g.width, g.height), g.width, g.height)
        return out

    frames = [RelationFrame(r.agent, Relation(r.relation), tuple(r.themes)) for r in layout.relations]
    checks, hidden = relation_checks(layout, frames, edit.description)
    boxes = carried_to(shaped)
    if kept_trial(layout, boxes, frames, edit.description, checks, hidden) is not None:
        return boxes
    return carried_to(old)


def _remove(edit: SceneEdit) -> Layout:
    t = _target(edit)
    step(edit.rt, REMOVE)
    del edit.drawn[t.index]
    new_layout = edit.layout_after(replace(edit.command, target=t.obj.id))
    step(edit.rt, MERGE)
    return new_layout


def _add(edit: SceneEdit) -> Layout:
    """One tuning run (add, retrieve_img, resize, merge) per object: "add two birds" places two."""
    g, command = edit.generator, edit.command
    if command.relation is not None and command.theme is not None:
        theme_id = edit.drawn[g.target_index(edit.drawn, command.theme, command.text)].instance.id
        command = replace(command, theme=theme_id)
    description, new_layout = incremental.apply_edit(edit.layout, edit.description, command, seed=edit.seed)
    for entity in description.entities[len(edit.description.entities):]:
        edit.run.obj = entity.id
        obj = new_layout.object(entity.id)
        image = g.obtain(edit.run, entity.label, entity.properties, g.object_rng(edit.seed, entity.id, "add"),
                         g.box_aspect(obj.box))
        if image is None:
            raise SketchbotInputError(f"no picture of a {entity.label} was found to add")
        edit.run.obj = entity.id
        step(edit.rt, ADD)
        step(edit.rt, RETRIEVE_IMG)
        box = g.fit(image, obj.box, entity.properties)
        step(edit.rt, RESIZE)
        edit.drawn.append(Drawn(g.instance(obj, image, box, entity.properties), image))
        step(edit.rt, MERGE)
        assert edit.rt.state == READY
    return new_layout


SCENE_EDITS: dict[EditKind, Callable[[SceneEdit], Layout]] = {
    EditKind.ZOOM_IN: _zoom,
    EditKind.ZOOM_OUT: _zoom,
    EditKind.MOVE: _move,
    EditKind.CHANGE_IMG: _change_img,
    EditKind.REMOVE: _remove,
    EditKind.ADD: _add,
}
