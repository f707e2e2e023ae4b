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
from app.language.model import Description, EditCommand, EditKind
from app.layout import incremental
from app.layout.model import Layout, LayoutObject
from app.scene.boxes import scale_box, shift_box
from app.scene.holding import held_pairs
from app.scene.model import Scene
from app.scene.supervision import Drawn, SupervisedRun, step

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

    def layout_after(self, resolved: EditCommand) -> Layout:
        """The layout after the edit, given as ``resolved``: its objects named by the scene's ids."""
        return incremental.apply_edit(self.layout, self.description, resolved, seed=self.seed)[1]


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
    new_layout = handler(SceneEdit(generator, run, rt, layout, description, command, drawn, seed))
    assert rt.state == READY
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
    t = _target(edit)
    g = edit.generator
    image = g.next_image(edit.run, t.obj, t.properties, t.drawn.image)
    if image is None:
        raise SketchbotInputError(f"there is no other picture of a {t.obj.label} to change to")
    edit.run.obj = t.obj.id
    step(edit.rt, CHANGE_IMG)
    box = g.fit(image, t.obj.box, t.properties)
    step(edit.rt, RESIZE)
    # the new picture may be drawn facing the other way: mirrored to the side the layout asks for
    flip = g.mirrored(t.obj, image)
    edit.drawn[t.index] = Drawn(replace(t.drawn.instance, box_px=box, asset=image.candidate.provenance,
                                        verified=image.verified, flip=flip, facing=g.drawn_facing(image, flip)),
                                image)
    step(edit.rt, MERGE)
    return edit.layout_after(replace(edit.command, target=t.obj.id))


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
