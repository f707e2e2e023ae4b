"""A person sitting on a seat or riding a mount is drawn seated, the hips on the seat (issue 12, "interactions
that need contact: riding, sitting on").

The layout places a seated person's *standing* box against the seat (``app.layout.ground.support_target``: the
feet on the floor in front of a bench, the legs hanging down a horse's flank), because the box is all it knows;
drawn with a standing picture, "a woman sitting on a bench" stood in front of it and "a man riding a horse" stood
in the middle of the horse. Which picture each object gets is only known here, after the layout, so the seating
is done here, on the pictures drawn: the person's picture is swapped for a seated one of the same label (the
library's ``pose == "seated"`` pictures, never offered for a standing person), drawn at the size of the person's
standing picture (the seated picture's ``stature`` is the height that figure would stand), facing the way its
mount or chair faces, with its ``hip`` on the seat line of the seat's picture (the library's ``seat`` of each
picture of a seat or mount; a picture from elsewhere has the label's :data:`~app.layout.kinds.SUPPORT_DEPTH`
across the middle of its box). The people on one seat share its span evenly, in the order the layout put them
from left to right (one rider in the middle of the horse's back, two men side by side on a bench). What the
person holds or carries moves along.

The swap is kept only if every other stated relation the layout satisfied still holds by the layout's own
predicate (``check_relations``) with the person's layout box made its drawn box, and nothing more is hidden;
otherwise the person stays standing, as before. The seated relation is then judged on the drawing: the hip
on the seat as drawn.

A person lying, sleeping or napping on a bed, a sofa or a bench ("a man lying on a bed", "a boy sleeping on a
sofa") is drawn the same way in the other pose the library has, ``pose == "lying"``: the lying picture of the
label, its length the person's standing stature (shortened to the span when the bed is shorter: the whole body
lies on it), its underside at the hip on the seat line and the body centred on the span, the head first at the
end the picture draws it (the library's beds have their pillow at that end). People lying on one bed lie side
by side, the one further back on a line a little higher (:data:`LYING_ROW`), as a bed seen from the side shows
them. What a lying person holds is at its hands over the body (a book read in bed); nothing else may be drawn
across the body (:data:`LYING_COVER`: a pillow on the bed over the sleeper's chest). The same tries, keep-or-leave
rule and judgement on the drawing apply; a person lying on a chair or a horse stays as drawn.

A cat or a dog (an animal the library has a lying picture of) the text lays on a bed, a sofa, a bench or a chair
("a dog sleeping on the sofa", "a cat curled up on a chair": :data:`ANIMAL_LYING_VERBS`) is drawn lying on it the
same way, at the size it stands (its stature: the standing picture's height), facing as the layout turns it; an
animal is never seated, and one on a seat with no verb of lying, or sitting or standing on it, keeps its picture.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, replace

import numpy as np

from app.language.model import Description, Relation, RelationFrame
from app.layout.kinds import RIDEABLE, SEATS, SUPPORT_DEPTH, label_group
from app.layout.model import Layout, RelationCheck
from app.scene.boxes import layout_box, picture_point
from app.scene.holding import GRIP, Silhouette, carried_along, held_pairs, kept_trial, relation_checks
from app.scene.library import Asset
from app.scene.supervision import Drawn
from app.scene.verified import VerifiedImage

SEATED = "seated"
LYING = "lying"
#: What a person sits on or rides astride: the layout's seats and mounts, and a toilet. Not the library's scooter:
#: it is a kick scooter, ridden standing on its deck.
SEATED_ON: frozenset[str] = (SEATS | RIDEABLE | {"toilet"}) - {"scooter"}
#: Verbs of an "on" frame that are not sitting on it: one stands on a chair or lies on a bench ("a boy standing on a
#: horse", "a man sleeping on a bench" stay drawn as they are).
NOT_SEATED_VERBS = ("stand", "lie", "lay", "lying", "sleep", "nap", "jump", "walk", "run", "climb", "dance")
#: What a person lies on at full length: a bed, a sofa or a bench (the layout's "couch" is drawn as a sofa).
LYING_ON: frozenset[str] = frozenset({"bed", "sofa", "couch", "bench"})
#: Verbs of an "on" frame that lay the person down on it ("lying", "laying", "lies", "sleeping", "napping",
#: "dozing"). Not "resting" nor "relaxing": "an old man resting on a bench" sits on it.
LYING_VERBS = ("lie", "lay", "lying", "sleep", "asleep", "nap", "doze", "dozing", "snooz", "sprawl", "reclin")
#: What a pet (an animal the library has a lying picture of: a cat, a dog) lies on: a person's beds and seats to lie
#: on, and a chair, which a cat or a dog curls up on whole ("a cat sleeping on a chair").
ANIMAL_LYING_ON: frozenset[str] = LYING_ON | {"chair", "armchair"}
#: Verbs that lay an animal down on a thing, besides LYING_VERBS: a dog resting on a sofa, a cat curled up on a bed
#: lie on it (an animal does not sit on a seat as a person does).
ANIMAL_LYING_VERBS = (*LYING_VERBS, "rest", "curl", "relax", "snuggl", "cuddl")
#: The share of a lying picture's drawn height by which each person further back on one bed lies higher: the
#: people on it are side by side, and each one behind is seen above the one in front of it, more than half of it
#: in sight (the layout's measure of a hidden object, ``app.layout.predicates.MAX_COVERED``, on its box).
LYING_ROW = 0.55
#: The share of a lying body's drawn box another object drawn over it (not one it carries, nor a person lying beside
#: it, nor another seat in front or who is on it) may cover: a pillow on the bed drawn across the sleeper's chest
#: reads as a pillow on top of the person, so the person lies elsewhere on the bed, or stays as drawn. The next bed
#: in front is depth, not a thing on the body ("two men lying on two beds" had the second man stand on his bed, its
#: corner over his feet); the layout's hidden-object check still keeps him in sight.
LYING_COVER = 0.1
#: How far (px) the drawn hip may be from the seat line and its span and still be on it.
ON_SEAT_PX = 2
#: The share of a seat's box a picture from elsewhere (no seat line of its own) offers along its seat line.
DEFAULT_SPAN = 0.6

#: The picture a seated or lying person gets (a library asset of the pose, "seated" or "lying", for the object,
#: chosen by the generator's seeded rng), or None when the library has none for its label or the person's picture
#: is not the library's.
PosedPicture = Callable[[Drawn, str], "tuple[Asset, VerifiedImage] | None"]


@dataclass(frozen=True)
class Seat:
    """The top of the surface one sits on, as drawn: px from ``x0`` to ``x1`` at row ``y``."""

    x0: float
    x1: float
    y: float


def pose_on(verb: str | None, seat_label: str, animal: bool = False) -> str | None:
    """The pose of a person "on" a thing of ``seat_label`` by the frame's verb: lying on a bed, a sofa or a bench
    with a lying verb, seated on a seat or a mount unless the verb is another (standing, lying, jumping on it);
    None: drawn as it is. An ``animal`` is only ever laid down: with a verb of ANIMAL_LYING_VERBS on a thing of
    ANIMAL_LYING_ON (a dog on a sofa with no verb, or sitting on it, keeps its standing picture)."""
    verb, seat_label = (verb or "").lower(), seat_label.lower()
    if animal:
        return LYING if verb.startswith(ANIMAL_LYING_VERBS) and seat_label in ANIMAL_LYING_ON else None
    if verb.startswith(LYING_VERBS):
        return LYING if seat_label in LYING_ON else None
    if seat_label in SEATED_ON and not verb.startswith(NOT_SEATED_VERBS):
        return SEATED
    return None


def posed_pairs(layout: Layout, description: Description, labels: dict[str, str]) -> list[tuple[str, str, str]]:
    """(person, seat, pose) of each "on" relation of the layout that sits a person on a seat or a mount ("a woman
    sitting on a bench", "a man riding a horse", "a girl on a sofa": pose "seated") or lays one on a bed, a sofa or
    a bench ("a man lying on a bed": "lying"), the person's first such relation only, in the layout's order (after
    an edit, the layout's relations are the edited text's); an animal the text lays on a bed, a seat or a chair ("a
    dog sleeping on a sofa": "lying", :func:`pose_on`). ``labels``: the drawn objects' labels by id; the verbs are
    the description's frames'."""
    verbs = {(fr.agent, fr.themes[0]): fr.verb for fr in description.frames
             if Relation(fr.relation) == Relation.ON and fr.themes}
    out: list[tuple[str, str, str]] = []
    seen: set[str] = set()
    for r in layout.relations:
        if Relation(r.relation) != Relation.ON or len(r.themes) != 1:
            continue
        person, seat = r.agent, r.themes[0]
        if person in seen or person not in labels or seat not in labels:
            continue
        group = label_group(labels[person])
        if group not in ("person", "animal"):
            continue
        pose = pose_on(verbs.get((person, seat)), labels[seat], animal=group == "animal")
        if pose is None:
            continue
        seen.add(person)
        out.append((person, seat, pose))
    return out


def _point(drawn: Drawn, box: tuple[float, float, float, float], x: float, y: float) -> tuple[float, float]:
    """A point given in a picture's own units (``box`` its content box) as drawn, in canvas px."""
    return picture_point(drawn.instance.box_px, drawn.instance.flip, box, x, y)


def seat_of(seat: Drawn, asset: Asset | None) -> Seat:
    """The seat line of a seat's or a mount's picture as drawn: the library's for its own pictures, else the
    label's support depth across the middle of the box."""
    if asset is not None and asset.seat is not None:
        x0, x1, y = asset.seat
        (a, sy), (b, _) = _point(seat, asset.box, x0, y), _point(seat, asset.box, x1, y)
        return Seat(min(a, b), max(a, b), sy)
    bx, by, bw, bh = seat.instance.box_px
    depth = SUPPORT_DEPTH.get(seat.instance.label.lower(), 0.4)
    return Seat(bx + (1 - DEFAULT_SPAN) / 2 * bw, bx + (1 + DEFAULT_SPAN) / 2 * bw, by + depth * bh)


def hip_of(person: Drawn, asset: Asset) -> tuple[float, float]:
    """The seated picture's hip as drawn (canvas px)."""
    assert asset.hip is not None
    return _point(person, asset.box, *asset.hip)


def on_seat(person: Drawn, asset: Asset | None, seat: Seat, rows: int = 1) -> bool:
    """Whether the person is drawn seated with the hip on the seat line, within its span; or drawn lying with the
    hip on it and the whole body within the span, on the line or, one of ``rows`` people lying on it side by
    side, on a row behind (:data:`LYING_ROW`)."""
    if asset is None or asset.pose not in (SEATED, LYING) or asset.hip is None:
        return False
    hx, hy = hip_of(person, asset)
    if not seat.x0 - ON_SEAT_PX <= hx <= seat.x1 + ON_SEAT_PX:
        return False
    if asset.pose == SEATED:
        return abs(hy - seat.y) <= ON_SEAT_PX
    x, _, w, h = person.instance.box_px
    behind = LYING_ROW * h * (max(rows, 1) - 1)
    return (seat.x0 - ON_SEAT_PX <= x and x + w <= seat.x1 + ON_SEAT_PX
            and seat.y - behind - ON_SEAT_PX <= hy <= seat.y + ON_SEAT_PX)


def facing_for(seat: Drawn, person: Drawn, wanted: str | None) -> str | None:
    """The side a seated person faces: the way the mount or chair faces as drawn (a rider looks where the horse
    goes, a sitter where the chair's seat opens), else the side the layout turns the person to, else as drawn."""
    return seat.instance.facing or wanted or person.instance.facing


def seated_scale(person: Drawn, posed: Asset, current: Asset | None, stature_px: float,
                 seat: Seat | None = None) -> float:
    """Canvas px per unit of the seated (or lying) picture ``posed`` drawn for ``person``: the person's stature in
    px (its layout box's height: a standing picture may be drawn smaller in it, narrower than its box) over the
    picture's, or the size of its picture in that pose when it is drawn so already. A lying picture is shortened
    to the span of ``seat`` when it is longer: the whole body lies on the bed."""
    assert posed.stature is not None
    if current is not None and current.pose == posed.pose:
        scale = person.instance.box_px[3] / current.box[3]
    else:
        scale = stature_px / posed.stature
    if posed.pose == LYING and seat is not None:
        scale = min(scale, (seat.x1 - seat.x0) / posed.box[2])
    return scale


def placed_seated(person: Drawn, posed: Asset, image: VerifiedImage, seat: Seat, tx: float,
                  facing: str | None, size: tuple[int, int], current: Asset | None, stature_px: float,
                  span: Seat | None = None) -> Drawn | None:
    """The seated picture ``image`` (of the library asset ``posed``) drawn in place of ``person``
    (:func:`seated_scale`), the hip on the seat line at column ``tx``, facing ``facing``; a lying picture with
    the hip on the line and the body's middle at column ``tx``. None when it does not fit on the canvas.
    ``current``: the person's picture's library asset; ``span``: the seat's own line when ``seat`` is a row
    behind it (a lying picture is shortened to its span)."""
    assert posed.hip is not None
    scale = seated_scale(person, posed, current, stature_px, span or seat)
    w, h = max(1, round(posed.box[2] * scale)), max(1, round(posed.box[3] * scale))
    flip = facing is not None and posed.facing is not None and facing != posed.facing
    fx = (posed.hip[0] - posed.box[0]) / posed.box[2]
    fx = 0.5 if posed.pose == LYING else 1.0 - fx if flip else fx
    fy = (posed.hip[1] - posed.box[1]) / posed.box[3]
    x, y = round(tx - fx * w), round(seat.y - fy * h)
    width, height = size
    if x < 0 or y < 0 or x + w > width or y + h > height:
        return None
    drawn_facing = posed.facing if not flip or posed.facing is None else {"left": "right", "right": "left"}[
        posed.facing]
    inst = replace(person.instance, box_px=(x, y, w, h), flip=flip, facing=drawn_facing,
                   asset=image.candidate.provenance, verified=image.verified)
    return Drawn(inst, image)


#: People on one seat sit at least this share of a seated picture's width apart: the one behind on a motorcycle,
#: or beside another on a sofa, stays recognisable (more than half of it is seen).
SPACING = 0.6


def hip_columns(pairs: Sequence[tuple[str, str]], drawn: Sequence[Drawn], at: dict[str, int],
                seats: dict[str, Seat], widths: dict[str, float]) -> dict[str, float]:
    """The column (px) of each seated person's hip: the people drawn seated on one seat (those of ``widths``, their
    seated pictures' widths in px) spread evenly along its span, in the order they are drawn from left to right,
    at least :data:`SPACING` of a picture's width apart (a pillion rider close behind the rider), around its
    middle (one rider in the middle of the horse's back), never off the span (a third man on a motorcycle may
    find no room and stay standing)."""
    out: dict[str, float] = {}
    for seat_id in dict.fromkeys(s for _, s in pairs):
        on = sorted((p for p, s in pairs if s == seat_id and p in widths), key=lambda p: _centre_x(drawn[at[p]]))
        if not on:
            continue
        seat = seats[seat_id]
        gap = max((seat.x1 - seat.x0) / len(on), SPACING * max(widths[p] for p in on))
        middle = (seat.x0 + seat.x1) / 2
        out.update({p: min(max(middle + (i - (len(on) - 1) / 2) * gap, seat.x0), seat.x1)
                    for i, p in enumerate(on)})
    return out


def _centre_x(d: Drawn) -> float:
    x, _, w, _ = d.instance.box_px
    return x + w / 2


def hand_of(person: Drawn, asset: Asset, sil: Silhouette) -> tuple[float, float] | None:
    """The hand of a seated picture as drawn (canvas px): its frontmost ink between the shoulders and the lap (the
    arms reach forward over the thighs), on the side it faces; None when it faces no side or shows no ink there.
    A lying picture's hands lie on the body at the hip: the top of its ink in the hip's column (a book read in bed
    is held over the body, towards the head)."""
    facing = person.instance.facing
    if facing not in ("left", "right") or asset.hip is None:
        return None
    x, y, _, h = person.instance.box_px
    s = sil(person)
    if asset.pose == LYING:
        hx = hip_of(person, asset)[0]
        col = s[:, min(max(int(hx) - x, 0), s.shape[1] - 1)]
        ink = np.flatnonzero(col)
        return (hx, y + float(ink[0])) if len(ink) else None
    hip_row = int(hip_of(person, asset)[1]) - y
    band = s[int(0.25 * h):max(int(0.25 * h) + 1, hip_row - int(0.06 * h))]
    rows = np.flatnonzero(band.any(axis=1))
    if not len(rows):
        return None
    cols = band[rows].argmax(axis=1) if facing == "left" else band.shape[1] - 1 - band[rows][:, ::-1].argmax(axis=1)
    k = int(np.argmin(cols)) if facing == "left" else int(np.argmax(cols))
    tips = rows[cols == cols[k]]
    return x + float(cols[k]), y + int(0.25 * h) + float(tips.mean())


def _at_hand(thing: Drawn, person: Drawn, hand: tuple[float, float], size: tuple[int, int]) -> Drawn:
    """``thing`` held out at the hand: its centre beyond the hand by half its width less a grip, at hand height."""
    tx, ty, tw, th = thing.instance.box_px
    out = -1.0 if person.instance.facing == "left" else 1.0
    cx = hand[0] + out * (0.5 - GRIP) * tw
    x = min(max(round(cx - tw / 2), 0), max(0, size[0] - tw))
    y = min(max(round(hand[1] - th / 2), 0), max(0, size[1] - th))
    return Drawn(replace(thing.instance, box_px=(x, y, tw, th)), thing.image)


def _kept_relative(thing: Drawn, before: Drawn, after: Drawn, size: tuple[int, int]) -> Drawn:
    """``thing`` moved so that its centre keeps its place relative to the person's box from ``before`` to
    ``after`` (mirrored across the box when the person is drawn turned the other way)."""
    tx, ty, tw, th = thing.instance.box_px
    bx, by, bw, bh = before.instance.box_px
    ax, ay, aw, ah = after.instance.box_px
    u, v = (tx + tw / 2 - bx) / bw, (ty + th / 2 - by) / bh
    if before.instance.facing and after.instance.facing and before.instance.facing != after.instance.facing:
        u = 1.0 - u
    x = min(max(round(ax + u * aw - tw / 2), 0), max(0, size[0] - tw))
    y = min(max(round(ay + v * ah - th / 2), 0), max(0, size[1] - th))
    return Drawn(replace(thing.instance, box_px=(x, y, tw, th)), thing.image)


#: Where else along its seat a person is tried when the first place breaks another relation (shares of the span):
#: "a man on a bench next to a dog" sits at the end away from the dog, facing away from it.
OTHER_PLACES = (0.15, 0.85, 0.3, 0.7, 0.5)


def _tries(seat: Seat, column: float, facing: str | None, seat_facing: str | None, length: float | None = None
           ) -> list[tuple[float, str | None]]:
    """(hip column, facing) to try in order: the spread place facing as preferred; then, on a seat that faces no
    side (a bench, a sofa seen from the front), facing the other way; then the other places along the span. A
    rider faces where the mount goes, a sitter where the chair opens, whatever else holds. A lying body
    (``length``: its drawn length, px) is placed by its middle: the other places are those where all of it stays
    on the span (a child on a long bed), none when it fills it."""
    sides: list[str | None] = [facing]
    if seat_facing is None and facing in ("left", "right"):
        sides.append({"left": "right", "right": "left"}[facing])
    if length is None:
        columns = [column, *(seat.x0 + f * (seat.x1 - seat.x0) for f in OTHER_PLACES)]
    else:
        room = max(0.0, seat.x1 - seat.x0 - length)
        columns = list(dict.fromkeys([column, *(round(seat.x0 + length / 2 + f * room, 1) for f in OTHER_PLACES
                                                if room >= 1)]))
    return [(c, side) for c in columns for side in sides]


def pet_span(seat: Seat, pairs: Sequence[tuple[str, str, str]], who: str, labels: dict[str, str]) -> Seat:
    """The stretch of ``seat``'s span an animal ``who`` lying on it gets: the span cut into as many equal parts as
    animals lie on that seat, in their order, so that pets lying on one sofa lie side by side along it, each whole
    (fitted to its part when longer; :func:`lying_rows`); the whole span for a person or a lone animal."""
    seat_id = next((s for p, s, pose in pairs if p == who and pose == LYING), None)
    if seat_id is None or label_group(labels.get(who, "")) == "person":
        return seat
    pets = [p for p, s, pose in pairs if s == seat_id and pose == LYING and label_group(labels.get(p, "")) != "person"]
    part = (seat.x1 - seat.x0) / len(pets)
    k = pets.index(who)
    return replace(seat, x0=seat.x0 + k * part, x1=seat.x0 + (k + 1) * part)


def lying_rows(pairs: Sequence[tuple[str, str, str]], z: dict[str, int], labels: dict[str, str]
               ) -> dict[str, tuple[int, int]]:
    """(row, rows) of each person lying on a seat: the people lying on one bed side by side, the nearest (the
    highest ``z``, drawn over the others) on its line (row 0), each farther one a row further back. An animal
    (``labels``: by id) lies on the line, beside the others along it: a cat is short and stands high for its length,
    so that a row behind (a share of its height) would hold it in the air above the bed."""
    pairs = [(p, s, pose) for p, s, pose in pairs if label_group(labels.get(p, "")) == "person"]
    out: dict[str, tuple[int, int]] = {}
    for seat_id in dict.fromkeys(s for _, s, pose in pairs if pose == LYING):
        on = sorted((p for p, s, pose in pairs if s == seat_id and pose == LYING and p in z), key=lambda p: -z[p])
        out.update({p: (i, len(on)) for i, p in enumerate(on)})
    return out


def seat_people(drawn: list[Drawn], layout: Layout, description: Description, *,
                asset_of: Callable[[Drawn], Asset | None], posed_picture: PosedPicture, sil: Silhouette,
                size: tuple[int, int], movable: Collection[str] | None = None, reseat_only: bool = False
                ) -> tuple[list[Drawn], Layout]:
    """Each seated or lying person of ``movable`` (all, when None) drawn seated on its seat or lying on it (see
    the module docstring), where that keeps every other relation the layout satisfies and hides nothing more; then
    every seated and lying relation judged on the drawing. ``asset_of``: a drawn object's library asset (None for
    a picture from elsewhere); ``posed_picture``: the picture in a pose for a person; ``reseat_only``: only people
    drawn in a pose already are posed again (after an edit: one an edit stood up stays standing where it was
    moved). Returns the drawn objects and the layout with the posed people's boxes made their drawn boxes and the
    checks redone; the inputs are not modified."""
    at = {d.instance.id: k for k, d in enumerate(drawn)}
    posed_on = posed_pairs(layout, description, {d.instance.id: d.instance.label for d in drawn})
    if not posed_on:
        return drawn, layout
    out = list(drawn)
    frames = [RelationFrame(r.agent, Relation(r.relation), tuple(r.themes)) for r in layout.relations]
    posed_frames = {(p, s) for p, s, _ in posed_on}
    checks, hidden = relation_checks(layout, frames, description)
    by_id = {o.id: o for o in layout.objects}
    todo = [(p, s, pose) for p, s, pose in posed_on if (movable is None or p in movable or s in movable)
            and not (reseat_only and not drawn_posed(out[at[p]], asset_of))]
    picks = {p: pick for p, _, pose in todo if (pick := posed_picture(out[at[p]], pose)) is not None}
    seats = {s: seat_of(out[at[s]], asset_of(out[at[s]])) for _, s, _ in posed_on}
    stature = {p: (by_id[p].box[3] * size[1] if p in by_id else out[at[p]].instance.box_px[3]) for p in picks}
    spans = {p: pet_span(seats[s], posed_on, p, {d.instance.id: d.instance.label for d in out}) for p, s, _ in posed_on}
    scales = {p: seated_scale(out[at[p]], picks[p][0], asset_of(out[at[p]]), stature[p], spans[p])
              for p, s, _ in posed_on if p in picks}
    widths = {p: picks[p][0].box[2] * scales[p] for p in picks}
    seated_on = [(p, s) for p, s, pose in posed_on if pose == SEATED]
    columns = hip_columns(seated_on, out, at, seats, {p: widths[p] for p, _ in seated_on if p in widths})
    rows = lying_rows(posed_on, {d.instance.id: d.instance.z for d in out},
                      {d.instance.id: d.instance.label for d in out})
    held = {a: h for a, h, rel in held_pairs(description.frames) if rel == Relation.NEXT_TO}
    for person, seat_id, pose in todo:
        if person not in picks:
            continue
        posed, image = picks[person]
        current = asset_of(out[at[person]])
        wanted = by_id[person].facing if person in by_id else None
        seat = seats[seat_id]
        if pose == LYING:
            # the head at the end the picture draws it, the pillow end of the library's beds; on a sofa or a bench
            # as the layout turns the person; the body's middle in the middle of the span, each person behind
            # another on a row a little higher
            # (an animal faces as it stands, the way the layout turns it: it has no pillow to lay its head on)
            animal = label_group(out[at[person]].instance.label) != "person"
            facing = posed.facing if out[at[seat_id]].instance.label.lower() == "bed" and not animal else (
                facing_for(out[at[seat_id]], out[at[person]], wanted))
            row, _ = rows.get(person, (0, 1))
            line = replace(seat, y=seat.y - row * LYING_ROW * posed.box[3] * scales[person])
            # (a pet in the middle of its own part of the span, when several lie on the seat)
            middle = (spans[person].x0 + spans[person].x1) / 2
            tries = _tries(seat, middle, facing, out[at[seat_id]].instance.facing, widths[person])
        else:
            facing = facing_for(out[at[seat_id]], out[at[person]], wanted)
            line = seat
            tries = _tries(seat, columns[person], facing, out[at[seat_id]].instance.facing)
        for column, side in tries:
            new = placed_seated(out[at[person]], posed, image, line, column, side, size, current, stature[person],
                                spans[person])
            if new is None:
                continue
            # what the person holds beside the body goes to the seated picture's hand; what else it carries keeps
            # its place relative to the person's box (a flag held up), mirrored when the person turns round
            along = [m for m in carried_along(person, description.frames, at) if m != seat_id]
            # the people lying beside it on the bed are meant to overlap it, a row in front; the other seats, and who
            # lies on them, may stand in front of it
            beside = [*(q for q, b, pz in posed_on if (b == seat_id and pz == LYING) or b != seat_id),
                      *(b for _, b, _ in posed_on if b != seat_id)]
            if pose == LYING and _covered(new, out, [*along, *beside]):
                continue
            hand = hand_of(new, posed, sil)
            moved = {m: (_at_hand(out[at[m]], new, hand, size) if held.get(m) == person and hand is not None
                         else _kept_relative(out[at[m]], out[at[person]], new, size)) for m in along}
            boxes = {m: layout_box(d.instance.box_px, *size) for m, d in {person: new, **moved}.items()}
            # the seated relation is judged on the drawing below, and so is a held thing's "next to" its holder, by
            # touch (app.scene.holding): boxes overlapping more than beside boxes do is how a hand holds a cup
            kept = kept_trial(layout, boxes, frames, description, checks, hidden, lambda o: (
                (o.agent, o.themes[0]) in posed_frames
                or (held.get(o.agent) == o.themes[0] and Relation(o.relation) == Relation.NEXT_TO)))
            if kept is not None:
                out[at[person]] = new
                for m, d in moved.items():
                    out[at[m]] = d
                layout, checks, hidden = kept
                break
    return out, replace(layout, relations=judged_seated(checks, out, posed_on, asset_of))


def _covered(person: Drawn, drawn: Sequence[Drawn], own: Collection[str]) -> bool:
    """Whether objects drawn over ``person`` (a higher z), other than those of ``own``, cover more than
    :data:`LYING_COVER` of its drawn box (each one's box: the layout's measure, on the pictures as drawn)."""
    x, y, w, h = person.instance.box_px
    for d in drawn:
        if d.instance.id in own or d.instance.id == person.instance.id or d.instance.z <= person.instance.z:
            continue
        ox, oy, ow, oh = d.instance.box_px
        iw, ih = min(x + w, ox + ow) - max(x, ox), min(y + h, oy + oh) - max(y, oy)
        if iw > 0 and ih > 0 and iw * ih > LYING_COVER * w * h:
            return True
    return False


def drawn_posed(d: Drawn, asset_of: Callable[[Drawn], Asset | None], pose: str | None = None) -> bool:
    """Whether ``d`` is drawn with a posed picture (of ``pose``; any pose when None)."""
    asset = asset_of(d)
    return asset is not None and asset.pose is not None and (pose is None or asset.pose == pose)


def judged_seated(checks: Sequence[RelationCheck], drawn: Sequence[Drawn], posed_on: Sequence[tuple[str, str, str]],
                  asset_of: Callable[[Drawn], Asset | None]) -> list[RelationCheck]:
    """The checks with each seated (lying) relation of a person drawn seated (lying) judged on the drawing: the hip
    on the seat, a lying body all on it. A person still drawn standing (no picture in the pose, or the pose would
    break another relation) keeps the layout's judgement."""
    at = {d.instance.id: d for d in drawn}
    poses = {(p, s): pose for p, s, pose in posed_on}
    rows = lying_rows(posed_on, {d.instance.id: d.instance.z for d in drawn},
                      {d.instance.id: d.instance.label for d in drawn})
    out = []
    for c in checks:
        pose = poses.get((c.agent, c.themes[0])) if c.themes else None
        if Relation(c.relation) == Relation.ON and pose is not None and c.agent in at and c.themes[0] in at:
            person, seat = at[c.agent], at[c.themes[0]]
            if drawn_posed(person, asset_of, pose):
                ok = on_seat(person, asset_of(person), seat_of(seat, asset_of(seat)), rows.get(c.agent, (0, 1))[1])
                c = replace(c, satisfied=ok, why=None if ok else (
                    f"drawn {pose} off the {seat.instance.label}: the hip is not on its "
                    f"{'seat' if pose == SEATED else 'top, or the body is off it'}"))
        out.append(c)
    return out


def standing_box(person: Drawn, asset: Asset) -> tuple[int, int, int, int]:
    """Where a person drawn seated with ``asset`` stands up: a box as tall as its stature at this size, on the
    seated picture's bottom centre (the standing picture is fitted into it)."""
    assert asset.stature is not None
    x, y, w, h = person.instance.box_px
    tall = max(1, round(h * asset.stature / asset.box[3]))
    return (round(x + w / 2 - tall / 2), max(0, y + h - tall), tall, min(tall, y + h))


__all__ = ["LYING", "SEATED", "Seat", "drawn_posed", "hip_of", "on_seat", "pose_on", "posed_pairs", "seat_of",
           "seat_people", "standing_box"]
