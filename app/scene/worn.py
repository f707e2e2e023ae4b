"""A worn thing is drawn on its wearer (issue 12): a hat, a helmet or a crown on the head, glasses across the eyes,
a tie down the chest from the neck, a backpack behind the back, peeking out; sized to the wearer's head and body,
not at its own object size (a hat as big as a dog beside the man read as a hat on the ground).

What is worn, and where, is the language stage's (:data:`app.language.lexicon.WORN_PLACES`, the frames of
:mod:`app.language.worn`). Where the head and the neck are is measured here, on the silhouette of the wearer's
picture as drawn, not ahead in the library index: which picture a wearer gets is known only after the layout (by
shape, seeded, possibly a web photo or a user's own picture), seated, riding and lying people get another picture
after that (:mod:`app.scene.seating`), and a flipped picture mirrors its places; a silhouette measure covers every
one of them the same way, as the contact of a held thing does (:mod:`app.scene.holding`).

The measure (:func:`body_places`): a figure drawn upright (a person standing, seated or riding; an animal facing
the viewer) has its head at the top: the rows from the top down to the neck, the narrowest row between the head's
widest row and the shoulders (or the first empty row: a head drawn apart from the body), across the run of ink
the top of the head is in (a raised arm beside the head is not the head). A lying figure is measured turned
upright, the end with the clearer neck being the head. An animal in profile has its head at the front top: the
top of its front share, a fixed share of its height deep.

The worn relation is judged on the drawing: the thing's centre on its body place (the head box for what goes on
the head or the eyes, the chest below the neck for a tie, the body for a backpack) and its silhouette touching
the wearer's, so the fidelity report says what a viewer sees. After an edit every worn thing is put on its wearer
again (a bigger man gets a bigger hat; a removed hat takes its frame with it), but not one the edit itself moved.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage

from app.language import lexicon as lx
from app.language.model import LYING, Description, RelationFrame
from app.language.worn import is_worn_frame
from app.layout.kinds import label_group
from app.layout.model import Layout, RelationCheck
from app.scene.boxes import layout_box
from app.scene.compose import fit_box
from app.scene.holding import Silhouette, touching
from app.scene.supervision import Drawn

Box = tuple[int, int, int, int]

#: How wide a thing worn on the head is, as a share of the head's width (a hat's brim overhangs it, a helmet
#: fits round it, a crown sits on top, narrower), and how far its bottom edge comes down the head, as a share of
#: the head's height (a helmet covers the crown and the ears, a hat the crown, a crown only sits on it).
HEAD_SPAN: dict[str, tuple[float, float]] = {"hat": (1.3, 0.4), "cap": (1.15, 0.45), "helmet": (1.2, 0.6),
                                             "crown": (0.85, 0.15)}
#: Glasses: as wide as the head, their centre this far down it (the eyes are just above the middle of a head
#: drawn with its hair).
EYES = (1.0, 0.5)
#: A tie: in a box as wide as this share of the chest and this many head heights long, from the neck down.
NECK = (0.8, 2.0)
#: A backpack: this many head heights tall, its middle this share of its width beyond the body's edge on the
#: back's side (less than none: inside it), so that more than half of it peeks out behind (the body drawn over it).
BACK = (2.0, 0.05)
#: An animal in profile: its head is the front share of its width, this share of its height deep from its top.
PROFILE_HEAD = (0.4, 0.4)
#: The top share of an upright figure its head's middle is in (a person's head is a sixth to a third of it; a bear
#: with its paws up has them above it).
HEAD_BAND = 0.25
#: A piece of ink in that share is thick enough to be the head when its deepest point is this share of the deepest.
THICK = 0.6
#: How far from its middle a head reaches, as a multiple of its depth there (a round head: 1; hair, ears: more).
HEAD_REACH = 1.35
#: A head is at least this many times its depth (the distance from its middle to its outline) tall.
MIN_HEAD = 1.8
#: How far a worn thing's centre may be outside its body place, as a share of the place's size, and still be on it.
TOLERANCE = 0.25


@dataclass(frozen=True)
class BodyPlaces:
    """Where a wearer's head and neck are as drawn (canvas px): the head's box and the neck's row; the chest's
    width just below the neck; and the side the back is on (-1 left, 1 right, 0 none: seen from the front)."""

    head: Box
    neck: int
    chest: tuple[int, int]
    back: int
    body: Box
    #: the outermost ink (canvas columns: first, end) of the torso's rows, arms included: what a backpack peeks out
    #: from behind
    sides: tuple[int, int] | None = None


def _run(row: np.ndarray, c: int) -> tuple[int, int] | None:
    """The run of ink of ``row`` containing column ``c`` (or the nearest within a few columns): (first, end)."""
    on = np.flatnonzero(row)
    if not len(on):
        return None
    k = int(on[np.argmin(np.abs(on - c))])
    if abs(k - c) > max(3, len(row) // 20):
        return None
    lo = k
    while lo > 0 and row[lo - 1]:
        lo -= 1
    hi = k
    while hi + 1 < len(row) and row[hi + 1]:
        hi += 1
    return lo, hi + 1


def _upright_head(s: np.ndarray) -> tuple[Box, int, float] | None:
    """The head of an upright silhouette ``s`` (its own px): its box, the neck row and how clear the neck is (its
    width over the head's: lower is clearer); None when the silhouette is empty."""
    rows = np.flatnonzero(s.any(axis=1))
    if not len(rows):
        return None
    tall = int(rows[-1] - rows[0] + 1)
    # the head is the thickest ink near the top: the deepest point (farthest from the outline) of the top share of
    # the figure, so that hands raised above the head ("a bear waving"), a ponytail or a hat's brim, all thin, are
    # not taken for it; the torso below is as thick, but its ink in that share is near its top edge
    # (a head drawn apart from the body is its own piece of that share: the topmost piece of ink as thick as a head)
    depth = ndimage.distance_transform_edt(s)
    y0 = int(rows[0])
    band = depth[y0:y0 + max(1, int(HEAD_BAND * tall))]
    pieces, n = ndimage.label(band > 0)
    deepest = ndimage.maximum(band, pieces, range(1, n + 1)) if n else []
    thick = [k + 1 for k in range(n) if deepest[k] >= THICK * max(deepest)]
    k = min(thick, key=lambda k: int(np.flatnonzero((pieces == k).any(axis=1))[0]))
    r, c = np.unravel_index(int(np.argmax(np.where(pieces == k, band, -1))), band.shape)
    top, c = int(rows[0]) + int(r), int(c)
    # no wider than a head this thick can be (a raised arm or a ponytail touching it is not the head)
    thickness = float(band[r, c])
    reach = int(np.ceil(HEAD_REACH * thickness)) + 1
    centre = c
    # up to the top of the ink the deepest point is under
    while top > 0 and (run := _run(s[top], c)) is not None and s[top - 1, run[0]:run[1]].any():
        top -= 1
        c = run[0] + int(np.flatnonzero(s[top, run[0]:run[1]]).mean())
    spans: list[tuple[int, int]] = []  # the head's run of each row, clipped to its reach
    widths: list[int] = []  # the whole run's width of each row (the shoulders widen it)
    neck, clear = top + max(1, int(0.22 * tall)), 1.0
    widest = 0
    for r in range(top, top + max(2, int(0.45 * tall))):
        raw = _run(s[r], c)
        if raw is None:
            if spans:
                neck, clear = r, 0.0  # the head drawn apart from the body: the gap is the neck
                break
            continue
        run = (max(raw[0], centre - reach), min(raw[1], centre + reach))
        w = raw[1] - raw[0]
        if spans and w > 1.4 * max(widths[: widest + 1]) and r - top > 0.08 * tall:
            # the shoulders: the neck is the narrowest row since the head's widest one
            k = widest + int(np.argmin(widths[widest:]))
            neck, clear = top + k, widths[k] / max(widths)
            break
        spans.append(run)
        widths.append(w)
        c = (run[0] + run[1]) // 2
        if w >= widths[widest]:
            widest = len(widths) - 1
    # a head is about as tall as it is thick: arms raised beside it (a bear waving) widen the ink at its cheeks,
    # which is no neck yet
    low = top + int(MIN_HEAD * thickness)
    if neck < low and low - top <= len(spans):
        neck = low
    spans = spans[: max(1, neck - top)]
    x0, x1 = min(x[0] for x in spans), max(x[1] for x in spans)
    return (x0, top, x1 - x0, max(1, neck - top)), neck, clear


def body_places(d: Drawn, sil: Silhouette, lying: bool = False) -> BodyPlaces | None:
    """Where the wearer ``d``'s head, neck, chest and back are as drawn (see the module docstring); None when its
    silhouette is empty."""
    s = sil(d)
    x, y, w, h = d.instance.box_px
    rows, cols = np.flatnonzero(s.any(axis=1)), np.flatnonzero(s.any(axis=0))
    if not len(rows):
        return None
    body = (x + int(cols[0]), y + int(rows[0]), int(cols[-1] - cols[0] + 1), int(rows[-1] - rows[0] + 1))
    facing = d.instance.facing
    back = 1 if facing == "left" else -1 if facing == "right" else 0
    if lying:
        # turned upright, the head at the top: the lying pictures face the way their head lies (the library's
        # are drawn head on the left, facing left); one of no facing, both ways, the end with the clearer neck
        ways = (3,) if facing == "left" else (1,) if facing == "right" else (1, 3)
        turned = [(k, _upright_head(np.rot90(s, k))) for k in ways]
        k, got = min(((k, g) for k, g in turned if g is not None), key=lambda t: t[1][2], default=(0, None))
        if got is None:
            return None
        (hx, hy, hw, hh), neck, _ = got
        if k == 1:  # rot90 once (counter-clockwise): the picture's column c is the turned row w - 1 - c
            head = (w - hy - hh, hx, hh, hw)
            neck_col = w - neck
        else:  # three times (clockwise): column c is the turned row c
            head = (hy, h - hx - hw, hh, hw)
            neck_col = neck
        head = (x + head[0], y + head[1], head[2], head[3])
        return BodyPlaces(head=head, neck=head[1] + head[3], chest=(x + neck_col, head[3]), back=0, body=body)
    if label_group(d.instance.label) != "person" and facing in ("left", "right"):
        fw, fh = PROFILE_HEAD
        span = max(1, int(fw * body[2]))
        c0 = cols[-1] + 1 - span if facing == "right" else cols[0]
        strip = s[:, c0:c0 + span]
        srows = np.flatnonzero(strip.any(axis=1))
        top = int(srows[0])
        deep = max(1, int(fh * body[3]))
        # as wide as its upper half is (below it the neck and the chest widen the strip's ink)
        scols = np.flatnonzero(strip[top:top + max(1, deep // 2)].any(axis=0))
        head = (x + c0 + int(scols[0]), y + top, int(scols[-1] - scols[0] + 1), deep)
        return BodyPlaces(head=head, neck=head[1] + deep, chest=(head[0], head[2]), back=back, body=body)
    got = _upright_head(s)
    if got is None:
        return None
    (hx, hy, hw, hh), neck, _ = got
    below = min(h - 1, neck + max(1, int(0.6 * hh)))
    run = _run(s[below], hx + hw // 2) or (hx, hx + hw)
    band = np.flatnonzero(s[neck + hh // 2:neck + 2 * hh].any(axis=0))  # (below hair falling to the neck)
    sides = (x + int(band[0]), x + int(band[-1]) + 1) if len(band) else None
    return BodyPlaces(head=(x + hx, y + hy, hw, hh), neck=y + neck, chest=(x + run[0], run[1] - run[0]), back=back,
                      body=body, sides=sides)


def place_box(label: str, aspect: float, places: BodyPlaces) -> Box:
    """The box (canvas px) a worn thing of ``label`` (its picture's width/height ``aspect``) is drawn in on a wearer
    with these body places."""
    hx, hy, hw, hh = places.head
    cx = hx + hw / 2
    where = lx.WORN_PLACES.get(label, "head")
    if where == "eyes":
        span, down = EYES
        w = span * hw
        ht = w / aspect
        return _box(cx - w / 2, hy + down * hh - ht / 2, w, ht)
    if where == "neck":
        share, long = NECK
        chest_x, chest_w = places.chest
        bw, bh = max(share * chest_w, 0.6 * hw), long * hh
        fx, fy, fw, fh = fit_box(aspect, (0.0, 0.0, bw, bh))
        centre = chest_x + chest_w / 2 if chest_w else cx
        return _box(centre - fw / 2, places.neck - 0.1 * hh, fw, fh)
    if where == "back":
        tall, out = BACK
        bx, by, bw, bh = places.body
        ht = min(tall * hh, 0.6 * bh)
        w = ht * aspect
        side = places.back or 1
        # its middle by the body's outermost ink on the back's side (the torso's rows, arms included): more than
        # half of it peeks out
        lo, hi = places.sides or (bx, bx + bw)
        centre = (hi if side > 0 else lo) + side * out * w
        return _box(centre - w / 2, places.neck + 0.2 * hh, w, ht)
    span, down = HEAD_SPAN.get(label, HEAD_SPAN["hat"])
    w = span * hw
    ht = w / aspect
    return _box(cx - w / 2, hy + down * hh - ht, w, ht)


def _box(x: float, y: float, w: float, h: float) -> Box:
    return int(round(x)), int(round(y)), max(1, int(round(w))), max(1, int(round(h)))


def place_of(label: str, places: BodyPlaces) -> Box:
    """The body place a worn thing of ``label`` is judged on: the head for what goes on the head or the eyes, the
    chest below the neck for a tie, the body for a backpack."""
    hx, hy, hw, hh = places.head
    where = lx.WORN_PLACES.get(label, "head")
    if where == "neck":
        cx, cw = places.chest
        return (min(cx, hx), places.neck - hh // 2, max(cw, hw), 2 * hh)
    if where == "back":
        return places.body
    if where == "head":
        return (hx, hy - hh, hw, 2 * hh)  # the head and what sits on it
    return places.head


def worn_pairs(frames: Sequence[RelationFrame]) -> list[tuple[str, str]]:
    """(worn thing, wearer) of each worn frame, in the frames' order."""
    return [(f.agent, f.themes[0]) for f in frames if is_worn_frame(f)]


def _lying(description: Description, wearer: str, asset_pose: str | None) -> bool:
    """Is the wearer drawn lying: its picture's pose, or (a picture of no pose) the text lays it down?"""
    if asset_pose is not None:
        return asset_pose == LYING
    try:
        return description.entity(wearer).state == LYING
    except KeyError:
        return False


def wear(drawn: list[Drawn], layout: Layout, description: Description, sil: Silhouette,
         aspect_of: dict[str, float], pose_of: dict[str, str | None], size: tuple[int, int],
         fixed: Collection[str] = ()) -> tuple[list[Drawn], Layout]:
    """Each worn thing (but those of ``fixed``: an edit put them where they are) drawn on its wearer's body place,
    in front of the wearer (a backpack behind), its layout box made the drawn one; then every worn relation judged
    on the drawing. ``aspect_of``: each drawn thing's picture width/height; ``pose_of``: each wearer's picture
    pose (None: standing or not a library picture). The inputs are not modified."""
    pairs = worn_pairs(description.frames)
    if not pairs:
        return drawn, layout
    width, height = size
    out = list(drawn)
    boxes: dict[str, tuple[float, float, float, float]] = {}
    for thing, wearer in pairs:
        at = {d.instance.id: k for k, d in enumerate(out)}
        if thing not in at or wearer not in at or thing in fixed:
            continue
        who = out[at[wearer]]
        places = body_places(who, sil, _lying(description, wearer, pose_of.get(wearer)))
        if places is None:
            continue
        d = out[at[thing]]
        label = lx.canonical_label(d.instance.label)
        bx, by, bw, bh = place_box(label, aspect_of.get(thing, 1.0), places)
        bx, by = int(np.clip(bx, 0, max(0, width - bw))), int(np.clip(by, 0, max(0, height - bh)))
        behind = lx.WORN_PLACES.get(label) == "back"
        moved = Drawn(replace(d.instance, box_px=(bx, by, bw, bh), z=who.instance.z, clip_px=who.instance.clip_px),
                      d.image)
        # drawn just after its wearer (a tie over the chest), or just before (a backpack behind the back): the
        # composition draws equal depths in list order
        del out[at[thing]]
        k = next(i for i, x in enumerate(out) if x.instance.id == wearer)
        out.insert(k if behind else k + 1, moved)
        boxes[thing] = layout_box((bx, by, bw, bh), width, height)
    if boxes:
        layout = replace(layout, objects=[replace(o, box=boxes[o.id]) if o.id in boxes else o
                                          for o in layout.objects])
    return out, replace(layout, relations=judged_worn(layout.relations, out, pairs, sil, description, pose_of))


def judged_worn(checks: Sequence[RelationCheck], drawn: Sequence[Drawn], pairs: Sequence[tuple[str, str]],
                sil: Silhouette, description: Description, pose_of: dict[str, str | None]) -> list[RelationCheck]:
    """The checks with each worn relation judged on the drawing: the thing's centre on its body place (within
    :data:`TOLERANCE`) and its silhouette touching the wearer's."""
    at = {d.instance.id: d for d in drawn}
    worn = set(pairs)
    out = []
    for c in checks:
        key = (c.agent, c.themes[0] if c.themes else "")
        if key in worn and c.relation == "on" and key[0] in at and key[1] in at:
            thing, who = at[key[0]], at[key[1]]
            c = replace(c, **_judged(thing, who, sil, _lying(description, who.instance.id, pose_of.get(key[1]))))
        out.append(c)
    return out


def _judged(thing: Drawn, who: Drawn, sil: Silhouette, lying: bool) -> dict[str, object]:
    label = lx.canonical_label(thing.instance.label)
    places = body_places(who, sil, lying)
    if places is None:
        return {"satisfied": False, "why": f"the {who.instance.label} is not drawn"}
    px, py, pw, ph = place_of(label, places)
    tx, ty, tw, th = thing.instance.box_px
    cx, cy = tx + tw / 2, ty + th / 2
    on_place = (px - TOLERANCE * pw <= cx <= px + (1 + TOLERANCE) * pw
                and py - TOLERANCE * ph <= cy <= py + (1 + TOLERANCE) * ph)
    if on_place and touching(thing, who, sil):
        return {"satisfied": True, "why": None}
    return {"satisfied": False, "why": f"drawn off the {who.instance.label}'s {lx.WORN_PLACES.get(label, 'head')}"}
