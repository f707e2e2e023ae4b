"""What the text says an object is doing in its setting, drawn: swimming in the sea, lying on the grass (issue 12,
"the drawing shows what the sentence says").

The language stage keeps the state a verb gives an object when the verb's place is the setting, not an object
(:attr:`app.language.model.Entity.state`), and the layout stands a swimmer's foot in the sea band of the sea shore
(:func:`app.layout.ground.ground_band`). The picture still stood there whole: "a man swimming in the ocean" was a
man standing on the water, "a girl lying in the grass" a girl standing in the field.

**In the water.** A person or a land animal swimming, floating or wading is drawn partly under water: its picture
lowered and clipped at the waterline, the layout's foot (the bottom of the box the layout stood in the sea band),
so that what shows above it is a swimmer's head and shoulders (a person: the share of the picture an occupant's
window shows, :data:`app.scene.occupants.SEEN_SHARE`), an animal's head and back (:data:`ANIMAL_SEEN`), a wader
down to the knees (:data:`WADING_SEEN`). The clip is the one an occupant seen through a vehicle's window has
(``ObjectInstance.clip_px``, :func:`app.scene.compose.clipped`): part of the drawn object, so edits and exports draw
it so, and the fidelity report's visible share is of what is drawn above the water. A bird on the water (a duck, a
swan: :data:`WATER_BIRDS`) floats on it and a boat is a boat: both are drawn whole.

**On the ground.** A person lying, sleeping or napping on the ground, the grass, the sand, the floor is drawn with
the library's lying picture of its label (``pose == "lying"``), as :mod:`app.scene.seating` lays a person on a bed:
at the person's standing stature, its hip on a line, here the ground line at the person's foot as the layout put
it (lowered, as far as the canvas allows, until the whole body is below the ground band's top: on the sea shore
the sand), the body centred where the person stood or beside it (:data:`LYING_PLACES`), facing the way the person
was drawn. A cat or a dog lies down the same way ("a puppy napping on the grass"), with its own lying picture at
the size it stands; an animal the library has no lying picture of keeps its picture.

**On a thing not drawn.** A person the text lays on a thing the library has no picture of ("a boy lying on a beach
towel", "a woman sleeping on a blanket", "a girl lying on a rug": an "on" or "in" frame with a lying verb,
:data:`app.scene.seating.LYING_VERBS`, every theme of which is missing from the drawing) is laid on the ground the
same way, where the thing would lie: standing there upright read as a person standing in the field. The relation to
the missing thing stays reported as not drawn, and is not one of those the change must keep (:func:`lying_on_undrawn`).

Either change is kept only where every other stated relation the layout satisfied still holds by the layout's own
predicate with the object's layout box made what is drawn of it, and nothing more is hidden (the rule of occupants
and seating); otherwise the object stays as drawn. A person who holds or carries something stays standing: the
lying picture has no hand to give it.
"""

from __future__ import annotations

from collections.abc import Callable, Collection
from dataclasses import replace

from app.language.model import IN_WATER_STATES, LYING, WADING, Description, Relation, RelationFrame
from app.layout.ground import ground_band
from app.layout.kinds import WATER_BAND, label_group
from app.layout.model import Layout
from app.scene.boxes import layout_box
from app.scene.holding import carried_along, kept_trial, relation_checks
from app.scene.library import Asset
from app.scene.occupants import SEEN_SHARE
from app.scene.seating import LYING_VERBS, PosedPicture, Seat, placed_seated
from app.scene.supervision import Drawn

#: Who is drawn partly under water: people and (land) animals.
SUBMERGED_GROUPS = frozenset({"person", "animal"})
#: Who is drawn lying on the ground: people, and the animals the library has a lying picture of (a cat, a dog).
LYING_GROUPS = frozenset({"person", "animal"})
#: Birds that sit on the water and are drawn whole on it, swimming or floating.
WATER_BIRDS = frozenset({"bird", "duck", "swan", "goose", "seagull", "gull", "pelican", "flamingo", "penguin"})
#: The share of a swimming animal's picture, from its top, above the water: the head and the back (the library's
#: animals in profile have the back about two fifths down and the legs below the middle).
ANIMAL_SEEN = 0.5
#: The share of a wading person's or animal's picture above the water: down to the knees.
WADING_SEEN = 0.7
#: Where a person lies down, in shares of the lying body's length from where it stood, tried in turn: where it
#: stood first, then aside, so that two people lying on the sand lie beside each other rather than one on the
#: other, and "a girl sleeping on the floor next to a dog" lies clear of the dog (the first that keeps the rest).
LYING_PLACES = (0.0, -0.5, 0.5, -1.0, 1.0)
#: The lengths a lying body is tried at, in shares of the person's standing stature: its own first; shorter only
#: where that finds no place (as :mod:`app.scene.seating` shortens a sleeper to a short bed's span): the layout
#: sizes a lone person to stand as tall as the canvas, and lying that tall leaves no room for another person or the
#: dog beside it.
LYING_LENGTHS = (1.0, 0.75, 0.5)
#: The foot lines a lying body is tried on, in shares of the standing stature below the foot: where it stood first;
#: a row nearer the viewer only where no place there keeps the relations and hides no one ("three boys lying on the
#: grass next to a tree": three standing boys side by side leave no room for three lying, and the third stood up).
LYING_ROWS = (0.0, 0.3)


def seen_share(label: str, state: str | None) -> float | None:
    """The share of the picture, from its top, drawn above the water for an object of ``label`` in ``state``;
    None when it is drawn whole (not in the water, a bird, a boat, a thing)."""
    if state not in IN_WATER_STATES or label.lower() in WATER_BIRDS:
        return None
    group = label_group(label)
    if group not in SUBMERGED_GROUPS:
        return None
    if state == WADING:
        return WADING_SEEN
    return SEEN_SHARE if group == "person" else ANIMAL_SEEN


def submerged(d: Drawn, share: float, height: int) -> Drawn:
    """``d`` lowered and clipped at its waterline, ``share`` of its picture above it. The waterline is the bottom of
    what is drawn of it (of its clip when it has one, so that drawing it again gives the same), raised to the sea
    band's line (:data:`~app.layout.kinds.WATER_BAND`, ``height``: the canvas's) when it is lower: a swimmer's
    shoulders cut off at the edge of the sand read as a man behind the beach, not in the sea."""
    x, y, w, h = d.instance.box_px
    clip = d.instance.clip_px
    line = min(clip[1] + clip[3] if clip is not None else y + h, round(WATER_BAND[1] * height))
    seen = max(1, round(share * h))
    top = line - seen
    return Drawn(replace(d.instance, box_px=(x, top, w, h), clip_px=(x, top, w, seen)), d.image)


#: A lying picture that does not fit below its standing foot is tried this many times, its hip raised by
#: LYING_RAISE_PX each time (the standing foot may be at the canvas bottom, where a body lying on it would not fit).
LYING_RAISE_STEPS = 8
LYING_RAISE_PX = 8.0


def lying_on_ground(d: Drawn, posed: PosedPicture, current: Asset | None, stature_px: float, ground_top: float,
                    size: tuple[int, int], along: float = 0.0, nearer: float = 0.0) -> Drawn | None:
    """``d`` drawn with its label's lying picture, the hip on the ground line at its foot, the body centred where
    it stood (or ``along`` its length to the side: :data:`LYING_PLACES`), at its standing stature ``stature_px``
    (its layout box's height), facing as drawn; lowered so that the whole body lies below ``ground_top`` (px, the
    top of the context's ground band: on the sea shore the sand begins there, and a body drawn across the horizon
    would lie in the sea), as far as the canvas allows; raised a little when it does not fit below the foot; None
    when the library has no lying picture for it or it does not fit on the canvas. ``current``: its picture's asset.
    ``nearer``: px its foot line is moved down, nearer the viewer (:data:`LYING_ROWS`)."""
    pick = posed(d, LYING)
    if pick is None:
        return None
    asset, image = pick
    x, y, w, h = d.instance.box_px
    facing = d.instance.facing or asset.facing
    line = Seat(0.0, float(size[0]), float(min(y + h + nearer, size[1])))
    assert asset.stature is not None
    column = x + w / 2 + along * stature_px * asset.box[2] / asset.stature
    new = placed_seated(d, asset, image, line, column, facing, size, current, stature_px)
    for _ in range(LYING_RAISE_STEPS):  # a foot at the canvas bottom (a tall woman on the beach): the hip raised
        if new is not None:            # until the body fits on the canvas
            break
        line = replace(line, y=line.y - LYING_RAISE_PX)
        new = placed_seated(d, asset, image, line, column, facing, size, current, stature_px)
    if new is not None and new.instance.box_px[1] < ground_top:
        _, top, _, tall = new.instance.box_px
        line = replace(line, y=line.y + min(ground_top - top, size[1] - top - tall))  # (as far as the canvas allows)
        new = placed_seated(d, asset, image, line, column, facing, size, current, stature_px) or new
    return new


def lying_on_undrawn(description: Description, drawn_ids: Collection[str]) -> dict[str, tuple[str, ...]]:
    """The people and animals of ``drawn_ids`` the text lays on a thing that is not drawn (an "on" or "in" frame
    with a lying verb none of whose themes is among ``drawn_ids``: "a man lying on a towel" and no towel picture,
    "a cat sleeping on a couch" after "remove the couch"), each with the themes of that frame; one the text puts in
    a state of its own ("lying on the sand") is not among them. (An animal the library has no lying picture of
    keeps its picture: :func:`in_setting`.)"""
    stated = {e.id for e in description.entities if e.state is not None}
    labels = {e.id: e.label for e in description.entities}
    out: dict[str, tuple[str, ...]] = {}
    for fr in description.frames:
        if (Relation(fr.relation) in (Relation.ON, Relation.IN) and fr.themes and fr.agent in drawn_ids
                and fr.agent not in stated and label_group(labels.get(fr.agent, "")) in LYING_GROUPS
                and (fr.verb or "").lower().startswith(LYING_VERBS)
                and not any(t in drawn_ids for t in fr.themes)):
            out.setdefault(fr.agent, tuple(fr.themes))
    return out


def in_setting(drawn: list[Drawn], layout: Layout, description: Description, *, posed_picture: PosedPicture,
               asset_of: Callable[[Drawn], Asset | None], size: tuple[int, int], movable: Collection[str] | None = None
               ) -> tuple[list[Drawn], Layout]:
    """Each object of ``movable`` (all, when None) in the water drawn partly submerged, each person lying on the
    ground drawn lying (see the module docstring), where that keeps every other relation the layout satisfies and
    hides nothing more. Returns the drawn objects and the layout with their boxes made what is drawn of them; the
    inputs are not modified."""
    ids = {d.instance.id for d in drawn}
    undrawn = lying_on_undrawn(description, ids)
    states = {e.id: e.state for e in description.entities if e.state is not None} | dict.fromkeys(undrawn, LYING)
    if not states:
        return drawn, layout
    frames = [RelationFrame(r.agent, Relation(r.relation), tuple(r.themes)) for r in layout.relations]
    checks, hidden = relation_checks(layout, frames, description)
    by_id = {o.id: o for o in layout.objects}
    out = list(drawn)
    changed = False
    for k, d in enumerate(drawn):
        oid, label = d.instance.id, d.instance.label
        if oid not in states or (movable is not None and oid not in movable):
            continue
        tries: list[Drawn | None] = []
        share = seen_share(label, states[oid]) if layout.context == "sea shore" else None
        if share is not None:
            tries = [submerged(d, share, size[1])]
        elif states[oid] == LYING and label_group(label) in LYING_GROUPS and not carried_along(
                oid, description.frames, ids):
            current = asset_of(d)
            if current is not None and current.pose is None and oid in by_id:  # (one lying already stays so)
                # (on the sea shore the sand begins where the sea band ends, above the land band's top, which
                # keeps a standing foot clear of the waterline)
                sand = WATER_BAND[2] if layout.context == "sea shore" else ground_band(layout.context, label)[0]
                top = sand * size[1]
                stature = by_id[oid].box[3] * size[1]
                tries = [lying_on_ground(d, posed_picture, current, length * stature, top, size, f, row * stature)
                         for row in LYING_ROWS for length in LYING_LENGTHS for f in LYING_PLACES]
        for new in tries:
            if new is None:
                continue
            seen = new.instance.clip_px or new.instance.box_px
            # (the relation to a thing not drawn is reported so whatever is drawn: the change need not keep it)
            kept = kept_trial(layout, {oid: layout_box(seen, *size)}, frames, description, checks, hidden,
                              exempt=lambda c, oid=oid: c.agent == oid and set(c.themes) <= set(undrawn.get(oid, ())))
            if kept is not None:
                out[k] = new
                layout, checks, hidden = kept
                changed = True
                break
    # (unchanged, the layout keeps its relations as judged before, on the drawing where that was done)
    return (out, replace(layout, relations=checks)) if changed else (drawn, layout)


__all__ = ["ANIMAL_SEEN", "WADING_SEEN", "WATER_BIRDS", "in_setting", "lying_on_undrawn", "seen_share", "submerged"]
