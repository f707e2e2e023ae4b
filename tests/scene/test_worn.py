"""A worn thing is drawn on its wearer (app.scene.worn): a hat on the head, glasses across the eyes, a tie down the
chest, a backpack behind the back peeking out; sized to the wearer, not at its own size; for standing, seated,
riding and lying people and for animals; judged on the drawing in the record; kept right by an edit. The head is
measured on the silhouette of every person and animal picture, and checked here against the ink. Own sentences."""

from __future__ import annotations

import numpy as np
import pytest

from app.language import lexicon as lx
from app.language.worn import is_worn_frame
from app.pipeline import Pipeline
from app.scene.compose import fit_box
from app.scene.model import ObjectInstance
from app.scene.render import content_aspect
from app.scene.supervision import Drawn
from app.scene.worn import body_places
from tests.scene.drawn_checks import keep_pictures, sentence_stem

#: (sentence, the wearer's drawn pose: None standing, "seated", "lying").
SENTENCES = [
    ("A man wearing a tie waits at the corner.", None),
    ("A woman in a sun hat and sunglasses.", None),
    ("A schoolgirl wearing a backpack.", None),
    ("A skier wearing a helmet.", None),
    ("A boy in a baseball cap.", None),
    ("A king wearing a crown.", None),
    ("An old man in glasses sits on a bench.", "seated"),
    ("A woman wearing a hat sits on a chair.", "seated"),
    ("A man wearing a helmet rides a horse.", "seated"),
    ("A girl with a backpack on rides a bicycle.", "seated"),
    ("A woman in sunglasses lying on a bed.", "lying"),
    ("Two boys wearing caps play in the park.", None),
    ("A man in a suit and tie next to a car.", None),
]
#: Animals wearing: the thing on the top front of the head (profile) or the top (facing the viewer).
ANIMAL_SENTENCES = ["A dog wearing a party hat.", "A cat wearing a crown.", "A horse in a hat."]
TEXTS = [t for t, _ in SENTENCES] + ANIMAL_SENTENCES


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _ink(mask: np.ndarray) -> tuple[int, int, int, int]:
    ys, xs = np.nonzero(mask)
    return int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1


def _whole(pipeline: Pipeline, state, oid: str) -> np.ndarray:
    """The object's whole silhouette on the canvas (before occlusion)."""
    g = pipeline.generator
    d = next(x for x in g.drawn_of(state.scene) if x.instance.id == oid)
    out = np.zeros((g.height, g.width), bool)
    x, y, w, h = d.instance.box_px
    sil = g.silhouette(d)
    x0, y0 = max(0, x), max(0, y)
    out[y0:y + h, x0:x + w] = sil[y0 - y:min(h, g.height - y), x0 - x:min(w, g.width - x)]
    return out


@pytest.mark.parametrize(("text", "pose"), SENTENCES)
@pytest.mark.parametrize("seed", range(2))
def test_a_worn_thing_is_drawn_on_its_wearers_body_place(pipeline: Pipeline, text: str, pose: str | None,
                                                         seed: int) -> None:
    state = pipeline.create(text, seed)
    keep_pictures("worn", sentence_stem(TEXTS, text, seed), state.scene)
    worn = [(f.agent, f.themes[0]) for f in state.description.frames if is_worn_frame(f)]
    assert worn, state.description.frames
    g = pipeline.generator
    checks = {(c.agent, c.themes[0]): c for c in state.layout.relations if c.themes}
    for thing, wearer in worn:
        label = lx.canonical_label(state.scene.instance(thing).label)
        place = lx.WORN_PLACES[label]
        who = _whole(pipeline, state, wearer)
        x0, y0, x1, y1 = _ink(who)
        tall, wide = y1 - y0, x1 - x0
        asset = g.library_asset(next(d for d in g.drawn_of(state.scene) if d.instance.id == wearer))
        assert (asset.pose if asset is not None else None) == pose, text
        seen = state.scene.masks[thing]
        assert state.scene.visible_share(thing) >= 0.5, (text, thing, state.scene.visible_share(thing))
        tx0, ty0, tx1, ty1 = _ink(_whole(pipeline, state, thing))
        cx, cy = (tx0 + tx1) / 2, (ty0 + ty1) / 2
        if pose == "lying":
            # the head lies at one end: the thing is over that end's fifth of the body, at the body's height
            assert y0 - 0.5 * tall <= cy <= y1, (text, thing)
            assert min(abs(cx - x0), abs(cx - x1)) <= 0.2 * wide, (text, thing, cx, x0, x1)
            continue
        # over the body (a backpack: behind its edge, up to half of it out beside it)
        slack = 0.5 * (tx1 - tx0) if place == "back" else 0
        assert x0 - slack <= cx <= x1 + slack, (text, thing, cx, (x0, x1))
        if place in ("head", "eyes"):
            # on the head: the top of the figure (a head is a fifth of a standing person, a third of a seated one)
            assert y0 - 0.15 * tall <= cy <= y0 + 0.25 * tall, (text, thing, cy, (y0, y1))
            if place == "head":
                assert ty0 < y0 + 0.05 * tall, (text, thing)  # it sits on top, above the crown of the head
            else:
                assert ty0 > y0, (text, thing)  # across the face, below the top of the head
        elif place == "neck":
            assert y0 + 0.1 * tall <= cy <= y0 + 0.6 * tall, (text, thing, cy, (y0, y1))
        else:  # the back: drawn behind the body, which hides part of it, and peeking out beside it
            assert (who & _whole(pipeline, state, thing) & ~seen).any(), (text, thing)
            assert y0 + 0.1 * tall <= cy <= y0 + 0.7 * tall, (text, thing)
        # sized to the wearer, not at its own object size: a hat no wider than about the head
        assert (tx1 - tx0) <= (0.75 if place != "back" else 0.9) * wide, (text, thing, tx1 - tx0, wide)
        c = checks[(thing, wearer)]
        assert c.satisfied, (text, c)


@pytest.mark.parametrize("text", ANIMAL_SENTENCES)
def test_an_animal_wears_it_on_its_head(pipeline: Pipeline, text: str) -> None:
    state = pipeline.create(text, 0)
    keep_pictures("worn", sentence_stem(TEXTS, text, 0), state.scene)
    (thing, wearer), = [(f.agent, f.themes[0]) for f in state.description.frames if is_worn_frame(f)]
    x0, y0, x1, y1 = _ink(_whole(pipeline, state, wearer))
    tx0, ty0, tx1, ty1 = _ink(_whole(pipeline, state, thing))
    cx, cy = (tx0 + tx1) / 2, (ty0 + ty1) / 2
    facing = state.scene.instance(wearer).facing
    front = x0 + 0.5 * (x1 - x0)
    if facing == "left":
        assert cx <= front, (text, cx, x0, x1)
    elif facing == "right":
        assert cx >= front, (text, cx, x0, x1)
    assert cy <= y0 + 0.4 * (y1 - y0), (text, cy, y0, y1)
    assert tx1 - tx0 <= 0.6 * (x1 - x0)
    assert next(c for c in state.layout.relations if c.agent == thing).satisfied


def test_an_edit_keeps_the_hat_on_the_head(pipeline: Pipeline) -> None:
    state = pipeline.create("A man wearing a hat.", 0)
    before = state.scene.instance("hat_1").box_px
    # (the man fills the canvas's height: a smaller man, a smaller hat)
    bigger = pipeline.edit(state, "make the man smaller")
    after = bigger.scene.instance("hat_1").box_px
    assert after[2] < 0.87 * before[2], (before, after)
    x0, y0, x1, y1 = _ink(_whole(pipeline, bigger, "man_1"))
    assert x0 <= after[0] + after[2] / 2 <= x1 and after[1] + after[3] / 2 <= y0 + 0.2 * (y1 - y0)
    assert next(c for c in bigger.layout.relations if c.agent == "hat_1").satisfied
    moved = pipeline.edit(bigger, "move the man to the left")
    m0 = moved.scene.instance("man_1").box_px
    h0 = moved.scene.instance("hat_1").box_px
    assert h0[0] - m0[0] == pytest.approx(after[0] - bigger.scene.instance("man_1").box_px[0], abs=3)
    removed = pipeline.edit(moved, "remove the hat")
    assert [o.id for o in removed.scene.instances] == ["man_1"]
    assert not [c for c in removed.layout.relations if c.agent == "hat_1"]


#: The labels of people and animals a worn thing goes on, and the poses of their pictures.
WEARERS = ["person", "man", "woman", "boy", "girl", "child", "dog", "cat", "horse", "bear"]


def _pictures(pipeline: Pipeline) -> list[tuple[str, Drawn]]:
    """Every library picture of the wearers, drawn 300 px tall, facing as drawn."""
    g = pipeline.generator
    out = []
    for label in WEARERS:
        seen: set[str] = set()
        for cand in g.library.search(label, limit=20):
            asset = g.library.assets.get(cand.provenance.asset_id)
            if asset is None or asset.id in seen or label not in asset.labels:
                continue
            seen.add(asset.id)
            for a in [asset, *g.library.posed(label, "seated"), *g.library.posed(label, "lying")]:
                image = g.library_image(a, label)
                box = fit_box(content_aspect(image.fetched), (100, 100, 400, 300))
                inst = ObjectInstance(id=a.id, label=label, box_px=box, z=0, flip=False,
                                      asset=image.candidate.provenance, verified=True, facing=a.facing)
                out.append((a.pose or "standing", Drawn(inst, image)))
    return out


def test_the_head_is_measured_on_the_ink_of_every_wearer_picture(pipeline: Pipeline) -> None:
    """The head box lies on the picture's ink: the top of the ink in its middle is its top (people and animals
    facing the viewer) or the top of the front of an animal in profile; it is mostly ink, a fifth to a half of the
    figure's height for people (a third of a seated one), narrower than the body; a lying person's is at the end
    its picture faces."""
    g = pipeline.generator
    pictures = _pictures(pipeline)
    assert len(pictures) >= 30
    for pose, d in pictures:
        sil = g.silhouette(d)
        x, y, _, _ = d.instance.box_px
        places = body_places(d, g.silhouette, lying=pose == "lying")
        assert places is not None, d.instance.id
        hx, hy, hw, hh = places.head
        ys, xs = np.nonzero(sil)
        tall, wide = ys.max() - ys.min() + 1, xs.max() - xs.min() + 1
        head = sil[hy - y:hy - y + hh, hx - x:hx - x + hw]
        assert head.mean() >= 0.3, (d.instance.id, head.mean())
        if pose == "lying":
            left = hx - x - xs.min() < 0.3 * wide
            assert left == (d.instance.facing == "left"), (d.instance.id, places.head)
            continue
        person = d.instance.label in lx.PERSON_LABELS
        if person or d.instance.facing is None:
            cols = sil[:, hx - x + hw // 3:hx - x + max(hw // 3 + 1, 2 * hw // 3)]  # its middle third
            assert abs(int(np.flatnonzero(cols.any(axis=1))[0]) - (hy - y)) <= 2, d.instance.id
        if person:
            assert 0.08 * tall <= hh <= 0.45 * tall, (d.instance.id, hh, tall)
            assert hw <= 0.8 * wide, (d.instance.id, hw, wide)
            assert places.neck > hy, d.instance.id
        else:
            assert hy - y <= ys.min() + 0.5 * tall, d.instance.id
