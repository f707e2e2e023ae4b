"""What is in an open container is drawn in it, peeking out over its rim (issue 12, "the drawing shows what the
sentence says").

The layout puts what is "in" a container with its box's middle inside the container's box, which knows nothing of
the picture: "three oranges in a bowl" had one in the air over the bowl (its box is as tall as the spoon drawn above
it) and one hanging below its foot; "a cat in a basket" was a cat standing on the front of the basket. A person
drawing it puts the things in a row along the container's rim, their lower part hidden inside: the cat's head and
back over the basket's edge, the fruit heaped over the bowl's.

So the rim is read off the container's picture: the highest row from which the silhouette is at least
:data:`RIM_WIDTH` of its widest row for a few rows running (a handle or a lid's knob above it is narrower),
in the body of the picture (the rows joined to its widest one: a spoon drawn over a bowl is apart from it).
The things inside are spread along it in their left-to-right order (:func:`spread_middles`), lowered so that
:data:`SUNK` of their height is below the rim, and clipped at the rim (``ObjectInstance.clip_px``, as a swimmer at
the waterline, :mod:`app.scene.in_setting`): what is below it is inside, hidden. The layout box of each is the
whole of it, in the container, as a viewer takes it; the change is kept only where every other stated relation
the layout satisfied still holds and nothing more is hidden (:func:`app.scene.holding.kept_trial`).

Only containers one looks into from the side and above (:data:`OPEN_CONTAINERS`), and only things and animals: a
cage or a tank shows what is in it through its bars or glass, a vehicle through its windows
(:mod:`app.scene.occupants`), a boat or an armchair carries on its recorded surface (``Asset.seat``), and people
in a thing are seated or laid down (:mod:`app.scene.seating`).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import replace

import numpy as np

from app.language.model import Description, Relation, RelationFrame
from app.layout.kinds import label_group
from app.layout.model import Layout
from app.scene.boxes import layout_box
from app.scene.holding import kept_trial, relation_checks
from app.scene.library import Asset
from app.scene.supervision import Drawn

#: Containers whose contents show over the rim, seen from the side (or from the side and a little above).
OPEN_CONTAINERS = frozenset({
    "bowl", "basket", "bucket", "box", "pot", "pan", "crate", "bin", "shopping cart", "wheelbarrow", "sink",
    "bathtub", "cup", "mug", "jar", "bag", "handbag", "suitcase", "wagon", "sandbox", "flower pot",
})
#: The share of a thing's height below the rim, inside the container (so more than half of it is seen).
SUNK = 0.4
#: The rim is the highest row where the silhouette is this share of its widest row, for RIM_ROWS running.
RIM_WIDTH = 0.6
#: ... for this share of the container's height (at least two rows): a spoon's or a handle's thin line is not it.
RIM_ROWS = 0.06

#: The least a thing is scaled to show over the rim below the canvas top.
MIN_SCALE = 0.6

Silhouette = Callable[[Drawn], np.ndarray]


def spread_middles(x0: float, x1: float, widths: Sequence[float]) -> list[float]:
    """The middles of things of ``widths`` spread along ``x0`` - ``x1`` in that order, each at the middle of its
    equal share of the span kept clear of its ends by half its width (or all at the middle when the span is
    narrower than a thing): fruit along a bowl's rim, apples across a plate's face."""
    span = x1 - x0
    out = []
    for i, w in enumerate(widths):
        inset = min(w / 2, span / 2)
        out.append(x0 + inset + (span - 2 * inset) * (i + 0.5) / len(widths))
    return out


def rim_of(container: Drawn, sil: np.ndarray) -> tuple[int, int, int] | None:
    """(row, x0, x1) in canvas px: the rim of the container's picture as drawn (see the module docstring), or None
    when its silhouette is empty."""
    counts = sil.sum(axis=1)
    if sil.size == 0 or counts.max() == 0:
        return None
    run = max(2, int(round(RIM_ROWS * sil.shape[0])))
    # the body: the rows joined to the widest one (a spoon laid over a bowl, with air between, is not its rim)
    widest = int(np.argmax(counts))
    empty = np.flatnonzero(counts[:widest] == 0)
    body_top = int(empty[-1]) + 1 if empty.size else 0
    wide = counts >= RIM_WIDTH * counts.max()
    for r in range(body_top, sil.shape[0] - run + 1):
        if wide[r:r + run].all():
            cols = np.flatnonzero(sil[r + run // 2])
            x, y = container.instance.box_px[:2]
            return y + r, x + int(cols[0]), x + int(cols[-1]) + 1
    return None


def container_pairs(layout: Layout, drawn: Sequence[Drawn], asset_of: Callable[[Drawn], Asset | None]
                    ) -> dict[str, list[str]]:
    """Open container -> the things and animals "in" it (each thing's first container only), for containers whose
    picture records no surface and no windows."""
    by_id = {d.instance.id: d for d in drawn}
    out: dict[str, list[str]] = {}
    seen: set[str] = set()
    for r in layout.relations:
        if Relation(r.relation) != Relation.IN or len(r.themes) != 1:
            continue
        thing, container = r.agent, r.themes[0]
        if thing in seen or thing not in by_id or container not in by_id:
            continue
        seen.add(thing)
        asset = asset_of(by_id[container])
        if (by_id[container].instance.label.lower() not in OPEN_CONTAINERS or label_group(
                by_id[thing].instance.label) == "person" or (asset is not None and (asset.seat or asset.windows))):
            continue
        out.setdefault(container, []).append(thing)
    return out


def in_containers(drawn: list[Drawn], layout: Layout, description: Description, *,
                  asset_of: Callable[[Drawn], Asset | None], sil: Silhouette, size: tuple[int, int],
                  movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
    """Each thing in an open container drawn in it over its rim (see the module docstring): all, when ``movable``
    is None; after an edit those in a container of it or with one of it among them. Returns the drawn objects and
    the layout with their boxes where they are now drawn (the whole of each, in its container); the inputs are not
    modified."""
    pairs = container_pairs(layout, drawn, asset_of)
    if not pairs:
        return drawn, layout
    at = {d.instance.id: k for k, d in enumerate(drawn)}
    out = list(drawn)
    frames = [RelationFrame(r.agent, Relation(r.relation), tuple(r.themes)) for r in layout.relations]
    checks, hidden = relation_checks(layout, frames, description)
    changed = False
    for container, things in pairs.items():
        if movable is not None and container not in movable and not set(things) & set(movable):
            continue
        rim = rim_of(out[at[container]], sil(out[at[container]]))
        if rim is None:
            continue
        row, x0, x1 = rim
        things = sorted(things, key=lambda t: (out[at[t]].instance.box_px[0] + out[at[t]].instance.box_px[2] / 2, t))
        middles = spread_middles(x0, x1, [out[at[t]].instance.box_px[2] for t in things])
        for t, middle in zip(things, middles, strict=True):
            d = out[at[t]]
            _, _, w, h = d.instance.box_px
            # one too tall to show over the rim below the canvas top is drawn smaller (a puppy in a tall box)
            f = min(1.0, row / max((1.0 - SUNK) * h, 1e-9))
            if f < MIN_SCALE:
                continue
            w, h = max(1, int(round(w * f))), max(1, int(round(h * f)))
            x, top = int(round(middle - w / 2)), row + int(round(SUNK * h)) - h
            seen = row - top
            if top < 0 or seen <= 0 or x < 0 or x + w > size[0]:
                continue
            new = Drawn(replace(d.instance, box_px=(x, top, w, h), clip_px=(x, top, w, seen)), d.image)
            # (its layout box is the whole of it, in the container: a viewer sees an orange in a bowl whose front
            # hides its lower part, though what shows of it is over the bowl's top)
            kept = kept_trial(layout, {t: layout_box((x, top, w, h), *size)}, frames, description, checks, hidden)
            if kept is not None:
                out[at[t]] = new
                layout, checks, hidden = kept
                changed = True
    return (out, replace(layout, relations=checks)) if changed else (drawn, layout)


__all__ = ["OPEN_CONTAINERS", "container_pairs", "in_containers", "rim_of", "spread_middles"]
