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
from app.layout.kinds import label_group
from app.layout.model import Layout, LayoutObject
from app.layout.predicates import holds, to_canvas
from app.scene.boxes import clamp_box, layout_box, scale_box, shift_box
from app.scene.holding import carried_along, held_pairs, kept_trial, relation_checks
from app.scene.model import Scene
from app.scene.render import content_aspect
from app.scene.seating import LYING, LYING_ON, SEATED_ON, drawn_posed, posed_pairs, seat_of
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
    kind = EditKind(command.kind)
    if kind in (EditKind.CHANGE_IMG, EditKind.ZOOM_IN, EditKind.ZOOM_OUT, EditKind.MOVE) and target is not None:
        # (a held thing the user moved stays where they put it: not slid back into the hand)
        movable = ({target} if kind != EditKind.MOVE else set()) | {
            a for a, h, _ in held_pairs(description.frames) if h == target}
    # a new picture, a new size or a new place re-places what the object carries (editing._carried_with): rested,
    # seated, held and put in windows again below, as generation does
    carried = (set(carried_by(description, layout, target))
               if kind in (EditKind.CHANGE_IMG, EditKind.ZOOM_IN, EditKind.ZOOM_OUT, EditKind.MOVE)
               and target is not None else set())
    new_layout = handler(SceneEdit(generator, run, rt, layout, description, command, drawn, seed))
    assert rt.state == READY
    if kind in (EditKind.CHANGE_IMG, EditKind.ZOOM_IN, EditKind.ZOOM_OUT) and target is not None:
        drawn = generator.rest_on_supports(drawn, new_layout, movable=carried | {target}, settle=True)
        movable |= carried
    elif kind == EditKind.MOVE and target is not None:
        # what it carries went with it (editing._carried_with); the moved thing itself was rested by _move
        drawn = generator.rest_on_supports(drawn, new_layout, movable=carried, settle=True)
        movable |= carried
    moved = {target} if target is not None and kind == EditKind.MOVE else set()
    # one drawn lying on a seat or a bed and pushed sideways ("move the cat to the left", the cat asleep on a sofa)
    # was slid along it by _move, or let down beside it: it lies on where it now is, neither stood up nor laid back
    # in the middle of the seat
    slid_lying = {t for t in moved if command.offset is not None and command.offset[1] == 0
                  and drawn_posed(next(d for d in drawn if d.instance.id == t), generator.library_asset, LYING)}
    moved -= slid_lying
    # an occupant moved out of its vehicle is seen whole where it was put; one whose vehicle changed is placed in a
    # window again (app.scene.occupants)
    drawn = [Drawn(replace(d.instance, clip_px=None), d.image) if d.instance.id in moved else d for d in drawn]
    # (and those a moved vehicle carries: in a window of it where it now is)
    drawn, new_layout = generator.in_windows(drawn, new_layout, description,
                                             ({target} - moved) | (carried if moved else set()) if target else set())
    # a thing in a bowl or a basket, or the container, that the edit changed is put in over the rim again; one moved
    # is seen whole where it was put (app.scene.containers)
    drawn, new_layout = generator.in_containers(drawn, new_layout, description,
                                                ({target} - moved) | (carried if moved else set()) if target else set())
    # a swimmer or one lying on the ground whose picture or size the edit changed is drawn so again; one moved is
    # seen whole where it was put (app.scene.in_setting)
    drawn, new_layout = generator.in_setting(drawn, new_layout, description, seed,
                                             {target} - moved if target else set())
    # a seated person, or the seat or mount under one, that the edit changed is seated again (a bigger horse, a
    # horse moved: its rider goes along); one the edit moved, or the text no longer seats, stands up where it is
    # (app.scene.seating)
    drawn, new_layout = generator.stand_up(run, drawn, new_layout, description, seed, moved)
    drawn, new_layout = generator.seated(drawn, new_layout, description, seed,
                                         {target} - slid_lying if target else set())
    drawn, new_layout = generator.held_in_hands(drawn, new_layout, description, movable)
    # what is worn goes where its wearer's head, neck or back now is (a bigger man, a new picture of him, a woman
    # moved), but not a worn thing the edit itself moved or resized: the user put it there (app.scene.worn)
    fixed = {target} if target is not None and kind in (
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
    """The picture scaled about its bottom centre, and what it carries re-placed on it (:func:`_carried_with`: a cup
    keeps its size on a bigger table, a cat on a smaller bed shrinks only to fit on it; :func:`edit_scene` rests them
    on the scaled picture). A carried thing zoomed itself ("make the cat bigger", the cat on the sofa) grows or
    shrinks about its foot, which stays where it rested: it is rested on its support again after, never left
    floating or sunk by the new size."""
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
    boxes = _carried_with(edit, t, px, box, flipped=False)
    # its layout box scaled about its bottom centre, and shifted as the picture was where the canvas clamped it (a
    # table at the left edge grows rightwards): what it carries is placed on the picture, and judged on this box
    x, y, w, h = t.obj.box
    f = box[2] / px[2]
    shift_x = (box[0] + box[2] / 2 - (px[0] + px[2] / 2)) / g.width
    shift_y = (box[1] + box[3] - (px[1] + px[3])) / g.height
    boxes[t.obj.id] = (x + w / 2 - w * f / 2 + shift_x, y + h - h * f + shift_y, w * f, h * f)
    new_layout = edit.layout_after(replace(edit.command, target=t.obj.id, factor=box[2] / px[2]), boxes)  # as drawn
    step(edit.rt, MERGE)
    return new_layout


def _move(edit: SceneEdit) -> Layout:
    """The picture moved by an offset or beside another object, and what it carries with it (:func:`_carried_with`:
    the cup with the table, the rider with the horse, the bottle with the tray, the man in the bus's window).

    A thing that rests on another, moved sideways ("move the cat to the left", the cat on a sofa), is slid along its
    support: a user who pushes a cup along a table means the cup on the table further left, not hanging in the air
    where the table top was. Still over its support, it rests on the support's picture where it now is (a lower
    or higher part of it; on a picture that records its surface, a seat or a deck, on that surface, at its end when
    pushed past it); moved off the support's box, it lands where the support stands (its foot on the
    support's foot line: the floor beside the sofa, the table top beside a tray), and the text's "on" is reported
    unmet. Moved up or down, it is where the user put it: "move the cup up" lifts it on purpose. A person seated
    on a seat is the seating's: moved, they stand up where they are put (:func:`edit_scene`); one lying on a seat
    or a bed, pushed sideways, slides along it lying (:func:`_slid_along_support`)."""
    t = _target(edit)
    g, command = edit.generator, edit.command
    step(edit.rt, MOVE)
    px = t.drawn.instance.box_px
    if command.relation is not None and command.theme is not None:
        theme_id = edit.drawn[g.target_index(edit.drawn, command.theme, command.text)].instance.id
        placed = replace(command, target=t.obj.id, theme=theme_id)
        new_layout = edit.layout_after(placed)
        box = g.fit(t.drawn.image, new_layout.object(t.obj.id).box, t.properties)
    elif command.offset is not None:
        dx, dy = command.offset
        box = shift_box(px, dx * g.width, dy * g.height, g.width, g.height)
        if dy == 0:
            box = _slid_along_support(edit, t, box)
        # the offset the picture took, clamped to the canvas
        offset = ((box[0] - px[0]) / g.width, (box[1] - px[1]) / g.height)
        placed = replace(command, target=t.obj.id, offset=offset)
        new_layout = edit.layout_after(placed)
    else:
        raise SketchbotInputError(f"move of the {t.obj.label}: say where to (a direction or a relation)")
    # a move beside another object turns it to face that one (the new layout says which side)
    flip = g.mirrored(new_layout.object(t.obj.id), t.drawn.image)
    edit.drawn[t.index] = Drawn(replace(t.drawn.instance, box_px=box, flip=flip,
                                        facing=g.drawn_facing(t.drawn.image, flip)), t.drawn.image)
    boxes = _carried_with(edit, t, px, box, flipped=flip != t.drawn.instance.flip)
    if boxes:
        new_layout = edit.layout_after(placed, boxes)
    step(edit.rt, MERGE)
    return new_layout


def _slid_along_support(edit: SceneEdit, t: _Target, box: tuple[int, int, int, int]) -> tuple[int, int, int, int]:
    """The box of a thing that rests on a support, moved sideways to ``box`` (:func:`_move`): rested on the support's
    picture where its middle still is over it, else lowered to the support's foot line; ``box`` itself for a thing
    on nothing, or a person seated on a seat (the seating's). One drawn lying on a seat or a bed slides along the
    seat's line, its hip kept on it."""
    g = edit.generator
    at = {d.instance.id: k for k, d in enumerate(edit.drawn)}
    carried = set(carried_by(edit.description, edit.layout, t.obj.id))
    supports = [fr.themes[0] for fr in edit.description.frames
                if fr.agent == t.obj.id and Relation(fr.relation) == Relation.ON and len(fr.themes) == 1
                and fr.themes[0] in at and fr.themes[0] not in carried]
    from app.scene.generator import implicit_supports  # (the generator imports this module)

    supports += [s for a, s in implicit_supports(edit.layout).items()
                 if a == t.obj.id and s in at and s not in supports and s not in carried]
    lying = drawn_posed(t.drawn, g.library_asset, LYING)
    if not supports or (label_group(t.obj.label) == "person" and not lying and any(
            edit.drawn[at[s]].instance.label.lower() in SEATED_ON | LYING_ON for s in supports)):
        return box
    x, y, w, h = box
    middle = x + w / 2
    seat_id = next((s for p, s, pose in posed_pairs(edit.layout, edit.description,
                                                    {d.instance.id: d.instance.label for d in edit.drawn})
                    if p == t.obj.id and pose == LYING and s in supports), None) if lying else None
    if seat_id is not None:
        # lying on a seat or a bed: its hip stays on the seat's line, which is level, the body kept on the seat's
        # span as far as it fits (pushed past the end, it lies at the end); its middle off the seat's box, it is
        # let down beside it, as a thing is
        seat = seat_of(edit.drawn[at[seat_id]], g.library_asset(edit.drawn[at[seat_id]]))
        sx, _, sw, _ = edit.drawn[at[seat_id]].instance.box_px
        if sx <= middle <= sx + sw:
            x = round(seat.x0 if w >= seat.x1 - seat.x0 else min(max(x, seat.x0), seat.x1 - w))
            return clamp_box(x, y, w, h, g.width, g.height)
        supports = [seat_id]
    under = [s for s in supports if (sb := edit.drawn[at[s]].instance.box_px)[0] <= middle <= sb[0] + sb[2]]
    if seat_id is None and under:
        moved = Drawn(replace(t.drawn.instance, box_px=box), t.drawn.image)
        rested = g.rest_on_supports([*(edit.drawn[at[s]] for s in under), moved], edit.layout,
                                    movable={t.obj.id}, settle=True)[-1]
        return rested.instance.box_px
    # off its support: on the line its support stands on (the lowest, when said on two)
    foot = max(edit.drawn[at[s]].instance.box_px[1] + edit.drawn[at[s]].instance.box_px[3] for s in supports)
    return clamp_box(x, max(y, foot - h), w, h, g.width, g.height)


#: The share of its support's width a carried thing may take on a support made smaller (or its share before, when
#: larger): a cat on a shrunken bed shrinks with it only as far as it must to stay on it.
CARRIED_FIT = 0.9


def _carried_with(edit: SceneEdit, t: _Target, before: tuple[int, int, int, int],
                  after: tuple[int, int, int, int], *, flipped: bool) -> dict[str, tuple[float, float, float, float]]:
    """What the target carries (:func:`carried_by`: what rests, sits, lies or rides on it, is in it, is held or
    worn by it), re-placed from the target's drawn box ``before`` to ``after`` (moved, scaled, mirrored when
    ``flipped``): each keeps its bottom centre's place in the box (on the seat, on the table's top, in the basket)
    and its size, but on a support made narrower than it was, where it shrinks to :data:`CARRIED_FIT` of the
    support's width (or its share before). Changes the drawn objects; the layout boxes they took, by id. The scene
    then rests, seats, holds, wears and puts in windows what it carries (:func:`edit_scene`)."""
    g = edit.generator
    at = {d.instance.id: k for k, d in enumerate(edit.drawn)}
    bx, by, bw, bh = before
    nx, ny, nw, nh = after
    boxes: dict[str, tuple[float, float, float, float]] = {}
    for m in carried_by(edit.description, edit.layout, t.obj.id):
        if m not in at or m == t.obj.id:
            continue
        d = edit.drawn[at[m]]
        mx, my, mw, mh = d.instance.box_px
        fx, fy = (mx + mw / 2 - bx) / bw, (my + mh - by) / bh  # its bottom centre, in the target's box
        if flipped:
            fx = 1.0 - fx
        s = min(1.0, max(mw / bw, CARRIED_FIT) * nw / mw) if nw < bw else 1.0
        w, h = mw * s, mh * s
        cx, bottom = nx + fx * nw, ny + fy * nh
        box = clamp_box(cx - w / 2, bottom - h, w, h, g.width, g.height)
        clip = d.instance.clip_px
        if clip is not None:  # seen through a window: what is seen of it goes with it (in a window again after)
            cx0, cy0, cw, ch = clip
            clip = (round(box[0] + (cx0 - mx) * s), round(box[1] + (cy0 - my) * s), max(1, round(cw * s)),
                    max(1, round(ch * s)))
        edit.drawn[at[m]] = Drawn(replace(d.instance, box_px=box, clip_px=clip), d.image)
        # an occupant's layout box is what is seen of it (app.scene.occupants)
        boxes[m] = layout_box(clip if clip is not None else box, g.width, g.height)
    return boxes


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
    """What rests on, sits or lies on, is in or is held by ``thing``, down the chain (a cup on a tray on the table),
    and what the layout stood on it (:func:`~app.scene.generator.implicit_supports`): what goes with it when its box
    changes. And what the layout stacks between: "a cup on a book on a table" read
    as the cup on both, the book is on the table by the layout's own predicate (the stack rule of
    ``check_relations``), so it goes along too."""
    from app.scene.generator import implicit_supports  # (the generator imports this module)

    frames = [*description.frames, *(RelationFrame(r.agent, Relation(r.relation), tuple(r.themes))
                                     for r in layout.relations)]
    ids = {o.id for o in layout.objects}
    carried = carried_along(thing, frames, ids)
    # and what the layout stood on it with no "on" in the text ("a cat on a desk near a laptop": the laptop)
    for agent in (a for a, s in implicit_supports(layout).items() if s == thing and a not in carried):
        carried += [agent, *(m for m in carried_along(agent, frames, ids) if m not in carried and m != thing)]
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
    """The object taken out, and what it carried (:func:`carried_by`) come to rest where it stood: what was on it,
    in it, seated on it or held by it (a cup on a removed table, a man in a removed car) has its foot on the removed
    thing's foot line (the floor under the table; the table top under a removed tray), seen whole, and what rests
    on that goes down with it (the bottle on the tray). A sky thing it held (a kite, a balloon) stays in the air.
    The text's relations that named the removed thing are reported unmet, with why (app.layout.incremental)."""
    t = _target(edit)
    g = edit.generator
    step(edit.rt, REMOVE)
    carried = [m for m in carried_by(edit.description, edit.layout, t.obj.id) if m != t.obj.id]
    at = {d.instance.id: k for k, d in enumerate(edit.drawn)}
    foot = t.drawn.instance.box_px[1] + t.drawn.instance.box_px[3]
    frames = [*edit.description.frames, *(RelationFrame(r.agent, Relation(r.relation), tuple(r.themes))
                                          for r in edit.layout.relations)]
    # those that rest on nothing else that stays (the cup of "a cup on a book on a table" rests on the book)
    carriers = {m: {fr.themes[0] for fr in frames if fr.agent == m and len(fr.themes) == 1 and fr.themes[0] in at
                    and fr.themes[0] != t.obj.id and fr.themes[0] in carried} for m in carried}
    shift: dict[str, int] = {}
    for root in (m for m in carried if not carriers[m] and m in at):
        _, y, _, h = edit.drawn[at[root]].instance.box_px
        if label_group(edit.drawn[at[root]].instance.label) == "sky":
            continue
        dy = foot - (y + h)
        for m in [root, *carried_along(root, frames, at)]:
            shift.setdefault(m, dy)
    boxes: dict[str, tuple[float, float, float, float]] = {}
    for m, dy in shift.items():
        d = edit.drawn[at[m]]
        x, y, w, h = d.instance.box_px
        box = clamp_box(x, y + dy, w, h, g.width, g.height)
        edit.drawn[at[m]] = Drawn(replace(d.instance, box_px=box, clip_px=None), d.image)  # seen whole
        boxes[m] = layout_box(box, g.width, g.height)
    del edit.drawn[t.index]
    new_layout = edit.layout_after(replace(edit.command, target=t.obj.id), boxes)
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
