"""A person or an animal in a car, a bus or a truck is drawn seen through its window (issue 12, "interactions that
need contact").

The layout puts what is "in" a vehicle inside its box, and the picture then stood in front of the car: "a man
driving a car" was a man standing before its door, "a dog in a car" a dog on the road beside the wheels. A viewer
sees the occupant through the window: its head and shoulders in the glass, the rest hidden by the body of the
car. So the occupant's picture is drawn over the vehicle's, clipped to one of the windows of the vehicle's picture
(the library's ``windows`` of each vehicle picture, in its own units): the driver's window at the front (the side
the vehicle faces), the passengers' behind it, in the order the layout put them; the occupant looking where the
vehicle goes, towards the window's front, its top a little below the window's top, sized so that the glass shows its
head and shoulders, as a car's side window shows a passenger. The clip is part of the drawn object
(``ObjectInstance.clip_px``), so edits and exports draw it so.

The layout box of an occupant becomes what is seen of it (the window's part of its picture); the placement is kept
only where every other stated relation the layout satisfied still holds by the layout's predicate and nothing
more is hidden. A vehicle picture with no windows (a web photo, a boat) keeps the occupant as the layout put it.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import replace

from app.language.model import Description, Relation, RelationFrame
from app.layout.kinds import label_group
from app.layout.model import Layout
from app.scene.boxes import intersection, layout_box, picture_point
from app.scene.holding import kept_trial, relation_checks
from app.scene.library import Asset
from app.scene.supervision import Drawn

#: Who rides inside: people and animals.
OCCUPANT_GROUPS = frozenset({"person", "animal"})
#: The occupant's top below the window's top, as a share of the window's height (the head in the glass).
HEAD_ROOM = 0.12
#: The share of a person's picture, from its top, that a window shows: the head and the shoulders (the library's
#: figures have their shoulders a quarter down), as a car's side window shows a passenger; the picture is scaled to
#: it, within MAX_GROWTH of its size.
SEEN_SHARE = 0.32
#: Where along its window the one inside sits, from the front edge (the side the vehicle faces), as a share of the
#: window's width: the driver behind the windscreen, not in the middle of a long pane.
FRONT_SEAT = 0.35
#: An animal inside is drawn as tall as the window (its head and back in the glass).
ANIMAL_IN_WINDOW = 1.0
#: The most an occupant's picture grows or shrinks from its size in the layout to fit its window.
MAX_GROWTH = 2.0

Rect = tuple[int, int, int, int]


def occupant_pairs(layout: Layout, labels: dict[str, str], has_windows: Callable[[str], bool]
                   ) -> list[tuple[str, str]]:
    """(occupant, vehicle) of each "in" relation of the layout that puts a person or an animal in a drawn object
    whose picture has windows (``has_windows(id)``); an occupant's first such relation only."""
    out: list[tuple[str, str]] = []
    seen: set[str] = set()
    for r in layout.relations:
        if Relation(r.relation) != Relation.IN or len(r.themes) != 1:
            continue
        who, vehicle = r.agent, r.themes[0]
        if who in seen or who not in labels or vehicle not in labels or not has_windows(vehicle):
            continue
        if label_group(labels[who]) not in OCCUPANT_GROUPS:
            continue
        seen.add(who)
        out.append((who, vehicle))
    return out


def windows_px(vehicle: Drawn, asset: Asset) -> list[Rect]:
    """The vehicle picture's windows as drawn (canvas px, mirrored when the picture is), left to right."""
    assert asset.windows is not None
    box, flip = vehicle.instance.box_px, vehicle.instance.flip
    out = []
    for x, y, w, h in asset.windows:
        (ax, y0), (bx, y1) = (picture_point(box, flip, asset.box, px, py) for px, py in ((x, y), (x + w, y + h)))
        x0, x1, y0, y1 = round(min(ax, bx)), round(max(ax, bx)), round(y0), round(y1)
        if x1 > x0 and y1 > y0:
            out.append((x0, y0, x1 - x0, y1 - y0))
    return sorted(out)


def seat_order(windows: Sequence[Rect], facing: str | None) -> list[Rect]:
    """The windows from the driver's back: the front first (the side the vehicle faces), or the largest first for
    a vehicle facing the viewer."""
    if facing == "left":
        return list(windows)
    if facing == "right":
        return list(reversed(windows))
    return sorted(windows, key=lambda r: -r[2] * r[3])


def in_window(occupant: Drawn, window: Rect, facing: str | None, person: bool, size: tuple[int, int]
              ) -> Drawn | None:
    """The occupant's picture placed in the window: its top :data:`HEAD_ROOM` below the window's
    top, towards its front (:data:`FRONT_SEAT`), looking ``facing``, sized so that the glass shows a person's head
    and shoulders (:data:`SEEN_SHARE`; an animal :data:`ANIMAL_IN_WINDOW`), clipped to the window; None when the
    window is off the canvas."""
    wx, wy, ww, wh = window
    if wx < 0 or wy < 0 or wx + ww > size[0] or wy + wh > size[1]:
        return None
    x, y, w, h = occupant.instance.box_px
    seen = (1.0 - HEAD_ROOM) * wh
    scale = seen / max(SEEN_SHARE * h, 1e-9) if person else ANIMAL_IN_WINDOW * wh / max(h, 1)
    scale = min(max(scale, 1.0 / MAX_GROWTH), MAX_GROWTH)
    w, h = max(1, round(w * scale)), max(1, round(h * scale))
    centre = {"left": wx + FRONT_SEAT * ww, "right": wx + ww - FRONT_SEAT * ww}.get(facing or "", wx + ww / 2)
    x, y = round(centre - w / 2), round(wy + HEAD_ROOM * wh)
    flip = occupant.instance.flip
    drawn_facing = occupant.instance.facing
    if facing is not None and drawn_facing is not None and drawn_facing != facing:
        flip, drawn_facing = not flip, facing
    inst = replace(occupant.instance, box_px=(x, y, w, h), flip=flip, facing=drawn_facing,
                   clip_px=intersection((x, y, w, h), window))
    return Drawn(inst, occupant.image)


def seat_occupants(drawn: list[Drawn], layout: Layout, description: Description, *,
                   asset_of: Callable[[Drawn], Asset | None], size: tuple[int, int],
                   movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
    """Each occupant of ``movable`` (all, when None; after an edit only those drawn in a window already, and those
    in a vehicle of ``movable``) drawn in a window of its vehicle (see the module docstring), where that keeps every
    other relation the layout satisfies and hides nothing more. Returns the drawn objects and the layout with the
    occupants' boxes made what is seen of them; the inputs are not modified."""
    at = {d.instance.id: k for k, d in enumerate(drawn)}

    def has_windows(oid: str) -> bool:
        asset = asset_of(drawn[at[oid]]) if oid in at else None
        return asset is not None and bool(asset.windows)

    pairs = occupant_pairs(layout, {d.instance.id: d.instance.label for d in drawn}, has_windows)
    if not pairs:
        return drawn, layout
    out = list(drawn)
    frames = [RelationFrame(r.agent, Relation(r.relation), tuple(r.themes)) for r in layout.relations]
    checks, hidden = relation_checks(layout, frames, description)
    for vehicle in dict.fromkeys(v for _, v in pairs):
        riders = sorted((w for w, v in pairs if v == vehicle), key=lambda w: out[at[w]].instance.box_px[0])
        asset = asset_of(out[at[vehicle]])
        assert asset is not None
        facing = out[at[vehicle]].instance.facing
        free = seat_order(windows_px(out[at[vehicle]], asset), facing)
        if facing == "right":
            riders.reverse()  # the frontmost rider takes the front window
        todo = [w for w in riders if movable is None or (
            out[at[w]].instance.clip_px is not None and (w in movable or vehicle in movable))]
        for who in riders:  # the windows of those left as they are stay theirs
            if who not in todo:
                free = [w for w in free if w != _window_of(out[at[who]], free)]
        for who in todo:
            person = label_group(out[at[who]].instance.label) == "person"
            for window in list(free):
                new = in_window(out[at[who]], window, facing, person, size)
                if new is None or new.instance.clip_px is None:
                    continue
                kept = kept_trial(layout, {who: layout_box(new.instance.clip_px, *size)}, frames, description,
                                  checks, hidden)
                if kept is not None:
                    out[at[who]] = new
                    free.remove(window)
                    layout, checks, hidden = kept
                    break
    return out, replace(layout, relations=checks)


def _window_of(d: Drawn, windows: Sequence[Rect]) -> Rect | None:
    """The window an occupant is drawn in already (its clip), if it is one of ``windows``."""
    clip = d.instance.clip_px
    if clip is None:
        return None
    return next((w for w in windows if intersection(w, clip) == clip), None)


__all__ = ["occupant_pairs", "seat_occupants", "windows_px"]
