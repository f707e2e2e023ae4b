"""A held or carried thing is drawn touching the hand that holds it (issue 12, "interactions that need contact").

The layout puts a held thing's centre beside its holder's *box* at hand height (``app.layout.sampler``); a picture
is narrower than its box where its body is (a walking figure's box is as wide as its stride, its hip half as wide),
so the cup floated beside the woman. Which picture a label gets is only known here, after the layout (seeded, by
shape, possibly a web photo or a user's folder), so the contact is made here, on the ink actually drawn: the
held thing slides sideways (at its hand height) until its silhouette overlaps the holder's by a grip, and what
rests on or is held by it slides with it. Per-picture data computed ahead (a width profile per library picture)
would cover the library's pictures only, and the layout would have to guess which one the scene takes.

The slide keeps every other stated relation the layout satisfied: the layout boxes move with the pictures and
all relations are checked again with the layout's own predicate (``check_relations``); a slide that would break
one, or hide an object, is not made. A holding relation is then judged on the drawing: it holds when the held
thing's silhouette touches its holder's (within :data:`CONTACT_PX`), and for "in its mouth" also inside its box as
the layout judges "in". So the fidelity report says what is drawn.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import replace

import numpy as np

from app.language.model import Description, Relation, RelationFrame
from app.language.relations import is_holding
from app.layout.kinds import label_group
from app.layout.model import Layout, RelationCheck
from app.layout.placement import hidden_objects
from app.layout.predicates import check_relations
from app.scene.supervision import Drawn

#: Silhouettes this close (px, along a row) touch: within 2 px, a viewer sees the hand on the thing.
CONTACT_PX = 2
#: How far a held thing overlaps its holder's silhouette once slid to it, as a share of its width (a hand grips
#: the handle; a bare touch of the outlines reads as "placed beside").
GRIP = 0.12
#: Relations of a holding frame judged by contact: held beside the body at hand height, or in the mouth (a dog
#: with a ball). Held overhead (an umbrella) is the layout's: its handle at the hand, its canopy over the head.
CONTACT_RELATIONS = frozenset({Relation.NEXT_TO, Relation.IN})

Silhouette = Callable[[Drawn], np.ndarray]


def held_pairs(frames: Sequence[RelationFrame]) -> list[tuple[str, str, Relation]]:
    """(held thing, holder, relation) of each holding frame judged by contact, in the frames' order."""
    return [(fr.agent, fr.themes[0], Relation(fr.relation)) for fr in frames
            if is_holding(fr.verb) and Relation(fr.relation) in CONTACT_RELATIONS and len(fr.themes) == 1]


def _window(thing: Drawn, holder: Drawn, sil: Silhouette) -> tuple[np.ndarray, np.ndarray, int] | None:
    """The two silhouettes on the rows both boxes cover, across the columns of both boxes: (thing, holder, x0)
    boolean arrays of one shape and the canvas column of their first column; None when no row is shared."""
    tx, ty, tw, th = thing.instance.box_px
    hx, hy, hw, hh = holder.instance.box_px
    y0, y1 = max(ty, hy), min(ty + th, hy + hh)
    if y1 <= y0:
        return None
    x0, x1 = min(tx, hx), max(tx + tw, hx + hw)
    t = np.zeros((y1 - y0, x1 - x0), bool)
    h = np.zeros_like(t)
    t[:, tx - x0:tx - x0 + tw] = sil(thing)[y0 - ty:y1 - ty]
    h[:, hx - x0:hx - x0 + hw] = sil(holder)[y0 - hy:y1 - hy]
    return t, h, x0


def _slide_to_touch(t: np.ndarray, h: np.ndarray, leftwards: bool) -> int | None:
    """How far (px) the thing ``t`` slides along its rows towards ``h`` until a pixel of it lands on one of ``h``
    (0: they overlap already); None when no row of the thing has a pixel of ``h`` on that side."""
    if not leftwards:
        t, h = t[:, ::-1], h[:, ::-1]
    cols = np.arange(t.shape[1])
    last = np.maximum.accumulate(np.where(h, cols[None, :], -1), axis=1)  # the nearest holder pixel at or left
    d = np.where(t & (last >= 0), cols[None, :] - last, np.iinfo(np.int64).max)
    best = int(d.min()) if d.size else np.iinfo(np.int64).max
    return None if best == np.iinfo(np.int64).max else best


def touching(thing: Drawn, holder: Drawn, sil: Silhouette) -> bool:
    """Whether the two silhouettes as drawn overlap or come within :data:`CONTACT_PX` of each other along a row."""
    win = _window(thing, holder, sil)
    if win is None:
        return False
    t, h, _ = win
    return any(s is not None and s <= CONTACT_PX for s in (_slide_to_touch(t, h, True), _slide_to_touch(t, h, False)))


def _slide(thing: Drawn, holder: Drawn, sil: Silhouette, width: int) -> list[int]:
    """The sideways shifts (px, best first) that bring the thing onto its holder's silhouette from where it is
    drawn: overlapping it by a grip, else just touching; [] when it touches already or cannot (no shared row)."""
    win = _window(thing, holder, sil)
    if win is None:
        return []
    t, h, _ = win
    tx, _, tw, _ = thing.instance.box_px
    hx, _, hw, _ = holder.instance.box_px
    leftwards = tx + tw / 2 >= hx + hw / 2  # on the holder's right: towards it is leftwards
    s = _slide_to_touch(t, h, leftwards)
    if s is None or s <= CONTACT_PX:
        return []
    sign = -1 if leftwards else 1
    out = []
    for dx in (sign * (s + max(CONTACT_PX, int(round(GRIP * tw)))), sign * s):
        dx = int(np.clip(tx + dx, 0, max(0, width - tw)) - tx)  # on the canvas
        if dx != 0 and dx not in out:
            out.append(dx)
    return out


#: How far inside the snout tip (or the hand) the centre of a thing held in the mouth (in the hand) goes, as shares
#: of its width, best first: it sits in the mouth, partly in front of it, its centre inside the holder's box.
INSET = (0.1, 0.25, 0.5)
#: How far below the mouth the centre of what an animal carries in it hangs, as a share of the thing's height.
HANG = 0.25


def _in_mouth_or_hand(thing: Drawn, holder: Drawn, sil: Silhouette, width: int, height: int) -> list[tuple[int, int]]:
    """The shifts (dx, dy px, best first) that put a thing held *in* its holder ("a dog carries a ball in its
    mouth", "a woman carries an apple in her hand"; the layout put it in the middle of the holder's box, over the
    belly) at the mouth of an animal drawn facing a side: the frontmost point of the upper half of its silhouette;
    or at a person's hand: the outermost point of the silhouette on the thing's side, at the thing's height. []
    when neither is known (an animal facing the viewer)."""
    tx, ty, tw, th = thing.instance.box_px
    hx, hy, hw, hh = holder.instance.box_px
    h = sil(holder)
    rows = np.flatnonzero(h.any(axis=1))
    if not len(rows):
        return []
    facing = holder.instance.facing
    if label_group(holder.instance.label) == "person":
        r0, r1 = max(ty - hy, 0), min(ty + th - hy, hh)
        band = h[r0:r1]
        if r1 <= r0 or not band.any():
            return []
        right = tx + tw / 2 >= hx + hw / 2 if facing is None else facing == "right"
        cols = np.flatnonzero(band.any(axis=0))
        edge_x, edge_y = hx + (cols.max() if right else cols.min()), ty + th / 2
        inward = -1.0 if right else 1.0
    elif facing in ("left", "right"):
        top = h[rows[0]:rows[0] + max(1, (rows[-1] - rows[0]) // 2)]
        filled = np.flatnonzero(top.any(axis=1))
        front = (np.where(top.any(axis=1), top.argmax(axis=1), h.shape[1]) if facing == "left"
                 else np.where(top.any(axis=1), h.shape[1] - 1 - top[:, ::-1].argmax(axis=1), -1))
        k = filled[np.argmin(front[filled])] if facing == "left" else filled[np.argmax(front[filled])]
        tips = filled[front[filled] == front[k]]
        # the lowest row at the tip is the mouth; what it carries hangs from it (its upper part in the mouth), so a
        # ball as big as the head is held below the snout rather than drawn over the head
        edge_x, edge_y = hx + int(front[k]), hy + rows[0] + int(tips.max()) + HANG * th
        inward = 1.0 if facing == "left" else -1.0
    else:
        return []
    out = []
    for inset in INSET:
        cx, cy = edge_x + inward * inset * tw, edge_y
        dx = int(np.clip(round(cx - tw / 2), 0, max(0, width - tw)) - tx)
        dy = int(np.clip(round(cy - th / 2), 0, max(0, height - th)) - ty)
        if (dx, dy) != (0, 0) and (dx, dy) not in out:
            out.append((dx, dy))
    return out


def carried_along(thing: str, frames: Sequence[RelationFrame], ids: Collection[str]) -> list[str]:
    """What rests on, is in or is held by the thing, down the chain (a cup on a tray the woman holds): it moves
    with the thing."""
    out: list[str] = []
    todo = [thing]
    while todo:
        cur = todo.pop()
        for fr in frames:
            if (fr.themes and fr.themes[0] == cur and fr.agent in ids and fr.agent != thing and fr.agent not in out
                    and (Relation(fr.relation) in (Relation.ON, Relation.IN) or is_holding(fr.verb))):
                out.append(fr.agent)
                todo.append(fr.agent)
    return out


def relation_checks(layout: Layout, frames: Sequence[RelationFrame], description: Description) -> tuple[
        list[RelationCheck], set[str]]:
    """The layout's relation checks (its own predicate) and the objects it hides: what a change made on the drawing
    (a held thing slid, a person seated, an occupant in a window) is kept only if it breaks none and hides none."""
    return (check_relations(layout.objects, frames, aspect=layout.aspect),
            set(hidden_objects(layout.objects, description, frozenset(layout.missing_assets))))


def kept_trial(layout: Layout, boxes: Mapping[str, tuple[float, float, float, float]],
               frames: Sequence[RelationFrame], description: Description, checks: Sequence[RelationCheck],
               hidden: set[str], exempt: Callable[[RelationCheck], bool] = lambda c: False
               ) -> tuple[Layout, list[RelationCheck], set[str]] | None:
    """The keep-or-leave rule of every change made on the drawing (a held thing slid, a person seated or laid
    down, an occupant in a window, a swimmer in the water): ``layout`` with the ``boxes`` (layout boxes by id) made
    what is drawn, with its checks and hidden objects (:func:`relation_checks`), when no relation ``checks`` held
    breaks (bar those ``exempt`` says are judged on the drawing instead) and nothing beyond ``hidden`` is hidden;
    None when the change is to be left."""
    trial = replace(layout, objects=[replace(o, box=boxes[o.id]) if o.id in boxes else o for o in layout.objects])
    new_checks, new_hidden = relation_checks(trial, frames, description)
    if new_hidden <= hidden and all(n.satisfied or not o.satisfied or exempt(o)
                                    for o, n in zip(checks, new_checks, strict=True)):
        return trial, new_checks, new_hidden
    return None


def hold_in_hands(drawn: list[Drawn], layout: Layout, description: Description, sil: Silhouette,
                  size: tuple[int, int], movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
    """Slide each held thing of ``movable`` (all, when None) that its holder's picture does not touch onto it,
    with what rides on it, where that keeps every other relation the layout satisfies and hides nothing more;
    then judge every holding relation on the drawing (see the module docstring). Returns the drawn objects and the
    layout with the boxes moved and the checks redone; the inputs are not modified."""
    pairs = held_pairs(description.frames)
    if not pairs:
        return drawn, layout
    width, height = size
    frames = [RelationFrame(r.agent, Relation(r.relation), tuple(r.themes)) for r in layout.relations]
    out = list(drawn)
    at = {d.instance.id: k for k, d in enumerate(out)}
    # the held thing's own "next to" its holder is judged on the drawing below (boxes overlapping more than beside
    # boxes do is how a hand holds a cup); "in its mouth" must stay inside the box as the layout judges it
    held_frames = {(a, h, rel) for a, h, rel in pairs if rel == Relation.NEXT_TO}
    checks, hidden = relation_checks(layout, frames, description)
    for thing, holder, rel in pairs:
        if thing not in at or holder not in at or (movable is not None and thing not in movable):
            continue
        if out[at[thing]].instance.clip_px is not None:
            continue  # seen through a window of what carries it ("a truck carrying people"): it is in it, not held
        moving = [thing, *carried_along(thing, frames, at)]
        if holder in moving:
            continue
        shifts = (_in_mouth_or_hand(out[at[thing]], out[at[holder]], sil, width, height) if rel == Relation.IN
                  else [(dx, 0) for dx in _slide(out[at[thing]], out[at[holder]], sil, width)])
        for dx, dy in shifts:
            boxes = {o.id: (o.box[0] + dx / width, o.box[1] + dy / height, *o.box[2:]) for o in layout.objects
                     if o.id in moving}
            kept = kept_trial(layout, boxes, frames, description, checks, hidden,
                              lambda o: (o.agent, o.themes[0], Relation(o.relation)) in held_frames)
            if kept is not None:
                for m in moving:
                    if m in at:
                        x, y, w, h = out[at[m]].instance.box_px
                        out[at[m]] = Drawn(replace(out[at[m]].instance, box_px=(x + dx, y + dy, w, h)),
                                           out[at[m]].image)
                layout, checks, hidden = kept
                break
    return out, replace(layout, relations=judged_on_drawing(checks, out, pairs, sil))


def judged_on_drawing(checks: Sequence[RelationCheck], drawn: Sequence[Drawn],
                      pairs: Sequence[tuple[str, str, Relation]], sil: Silhouette) -> list[RelationCheck]:
    """The checks with each holding relation judged on the drawing: the thing touches its holder as drawn (for
    "in", also inside its box by the layout's check)."""
    at = {d.instance.id: d for d in drawn}
    by_pair = {(a, h, rel) for a, h, rel in pairs}
    out = []
    for c in checks:
        key = (c.agent, c.themes[0] if c.themes else "", Relation(c.relation))
        if key in by_pair and c.agent in at and c.themes[0] in at and at[c.agent].instance.clip_px is None:
            ok = touching(at[c.agent], at[c.themes[0]], sil) and (key[2] != Relation.IN or c.satisfied)
            why = None if ok else (c.why or f"drawn apart from the {at[c.themes[0]].instance.label}: the "
                                   f"{at[c.agent].instance.label} does not touch it")
            c = replace(c, satisfied=ok, why=why)
        out.append(c)
    return out
