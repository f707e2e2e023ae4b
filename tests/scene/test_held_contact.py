"""A held or carried thing touches the hand that holds it as drawn, for every picture its holder may get
(app.scene.holding): its silhouette within 2 px of the holder's, or over it, and mostly visible; the layout as
drawn says so, and a slide that would break another stated relation is not made (then the report says the thing
is drawn apart)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy import ndimage

from app.language import parse_description
from app.language.model import Description, EditCommand, EditKind, Relation, RelationFrame
from app.language.relations import is_holding
from app.layout import check_relations, plan_layout
from app.layout.model import Layout
from app.scene import SceneGenerator
from app.scene.holding import CONTACT_PX
from app.scene.supervision import Drawn
from app.scene.verified import VerifiedImage
from tests.scene.drawn_checks import keep_pictures, sentence_stem
from tests.scene.scene_inputs import make_scene_input

#: Our own sentences: people, a baby, an animal, plural holders, a thing with something on it, a mouth, "with".
SENTENCES = [
    "A girl is holding a teddy bear.",
    "An old man carries a suitcase.",
    "A boy holds a ball in the park.",
    "Two women are carrying handbags.",
    "A man holding a book stands next to a car.",
    "A baby holds a teddy bear.",
    "A monkey holds a banana.",
    "A person carries a backpack.",
    "A woman holds a tray. A cup is on the tray.",
    "A dog carries a ball in its mouth.",
    "A cat holds a mouse in its mouth.",
    "A lady carries an apple in her hand.",
    # "with" a thing used in the hand is holding it (app.language.in_hand.WITH_HELD, WITH_IN_MOUTH)
    "A girl on a tennis court with a racket.",
    "An old man with a cell phone waits at a bus stop.",
    "A puppy with a frisbee.",
]
#: At least this share of a held thing's silhouette is seen (it is drawn over the hand, not hidden by it).
MOSTLY_VISIBLE = 0.75


def _held(description: Description) -> list[tuple[str, str]]:
    return [(f.agent, f.themes[0]) for f in description.frames
            if is_holding(f.verb) and f.relation in (Relation.NEXT_TO, Relation.IN)]


def _gap_px(scene, thing: str, holder: str) -> float:
    """Distance (px) from the thing's visible silhouette to the holder's (0 or 1: they touch)."""
    dist = ndimage.distance_transform_edt(~scene.masks[holder])
    return float(dist[scene.masks[thing]].min())


@pytest.mark.parametrize("text", SENTENCES)
@pytest.mark.parametrize("seed", range(5))
def test_a_held_thing_touches_its_holder_as_drawn(generator: SceneGenerator, text: str, seed: int) -> None:
    d = parse_description(text)
    pairs = _held(d)
    assert pairs, d.frames
    lay = plan_layout(d, seed=seed)
    scene = generator.generate(lay, d, seed=seed)
    keep_pictures("held", sentence_stem(SENTENCES, text, seed), scene, raster=True)
    for thing, holder in pairs:
        assert _gap_px(scene, thing, holder) <= CONTACT_PX, (thing, holder, scene.instance(holder).asset.asset_id)
        assert scene.visible_share(thing) >= MOSTLY_VISIBLE, (thing, scene.visible_share(thing))


@pytest.mark.parametrize("text", ["A girl is holding a teddy bear.", "A woman holds a tray. A cup is on the tray.",
                                  "A man holding a book stands next to a car."])
@pytest.mark.parametrize("seed", range(3))
def test_the_layout_as_drawn_moves_with_the_picture_and_reports_the_truth(generator: SceneGenerator, text: str,
                                                                           seed: int) -> None:
    d = parse_description(text)
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]
    for o in lay.objects:  # every picture sits where its layout box says (fitted inside it, bottom-centred)
        inst = scene.instance(o.id)
        fitted = generator.fit(scene.pictures[o.id], o.box, ())
        assert abs(fitted[0] - inst.box_px[0]) <= 1, (o.id, fitted, inst.box_px)


@pytest.mark.parametrize("text", ["A dog carries a ball in its mouth.", "A cat holds a mouse in its mouth."])
@pytest.mark.parametrize("seed", range(5))
def test_in_its_mouth_is_at_the_front_of_the_head(generator: SceneGenerator, text: str, seed: int) -> None:
    """The layout puts a thing "in" an animal in the middle of its box (over the belly): drawn, it is at the
    mouth, the upper front of the animal as its picture faces, hanging from it."""
    d = parse_description(text)
    (thing, holder), = _held(d)
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    tx, ty, tw, th = scene.instance(thing).box_px
    hx, hy, hw, hh = scene.instance(holder).box_px
    facing = scene.instance(holder).facing
    assert facing in ("left", "right")
    cx = tx + tw / 2
    assert ty <= hy + 0.5 * hh, (scene.instance(thing).box_px, scene.instance(holder).box_px)  # held up there
    assert (cx <= hx + 0.35 * hw) if facing == "left" else (cx >= hx + 0.65 * hw), (facing, cx, hx, hw)
    assert _gap_px(scene, thing, holder) <= CONTACT_PX
    assert all(r.satisfied for r in lay.relations)


@pytest.mark.parametrize("seed", range(5))
def test_in_her_hand_is_at_the_side_of_the_body(generator: SceneGenerator, seed: int) -> None:
    d = parse_description("A lady carries an apple in her hand.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    body = scene.masks["woman_1"]
    tx, ty, tw, th = scene.instance("apple_1").box_px
    row = body[ty + th // 2]
    cols = np.flatnonzero(row)
    cx = tx + tw / 2
    assert min(abs(cx - cols.min()), abs(cx - cols.max())) <= 0.6 * tw, (cx, cols.min(), cols.max())
    assert all(r.satisfied for r in lay.relations)


def _drawn_with(generator: SceneGenerator, lay: Layout, d: Description, pictures: dict[str, str]) -> list[Drawn]:
    """The drawn objects of a layout, each with the picture named in ``pictures`` (asset id) or its first."""
    out = []
    for o in lay.objects:
        cands = generator.candidates(o.label)
        cand = next(c for c in cands if c.key == pictures[o.id]) if o.id in pictures else cands[0]
        image = VerifiedImage(generator.canonical(o.label), cand, generator.library.fetch(cand))
        out.append(Drawn(generator.instance(o, image, generator.fit(image, o.box, ()), ()), image))
    return out


@pytest.mark.parametrize(("holder", "thing"), [("woman", "cup"), ("man", "cell phone"), ("girl", "handbag"),
                                               ("boy", "book"), ("child", "bottle"), ("baby", "apple"),
                                               ("person", "backpack"), ("dog", "frisbee")])
def test_every_picture_of_a_holder_touches_what_it_holds(generator: SceneGenerator, holder: str, thing: str) -> None:
    """First, second and third pictures (every one the library has for the label), either side of the holder."""
    pictures = [c.key for c in generator.candidates(holder)]
    assert len(pictures) >= 2, pictures
    verb = "holds" if holder != "dog" else "carries"
    d = parse_description(f"A {holder} {verb} a {thing}.")
    (held, who), = _held(d)
    for seed in range(2):  # the layout puts it on one side or the other
        lay = plan_layout(d, seed=seed)
        for key in pictures:
            drawn = _drawn_with(generator, lay, d, {who: key})
            drawn, drawn_lay = generator.held_in_hands(drawn, lay, d)
            scene = generator.render(drawn, lay.context, seed, [], [])
            assert _gap_px(scene, held, who) <= CONTACT_PX, (key, seed)
            assert scene.visible_share(held) >= MOSTLY_VISIBLE, (key, seed)
            assert all(r.satisfied for r in drawn_lay.relations), (key, [r.to_dict() for r in drawn_lay.relations])


def _cup_on_a_book_beside_a_woman() -> tuple[Layout, Description]:
    """A woman holding a cup (beside her box, on her right) that is also on a book whose left end is just under
    the cup's middle: sliding the cup onto her would take it off the book."""
    frames = (RelationFrame("cup_1", Relation.NEXT_TO, ("woman_1",), verb="holds"),
              RelationFrame("cup_1", Relation.ON, ("book_1",)))
    lay, d = make_scene_input([("woman_1", "woman", (0.3, 0.3, 0.16, 0.55), 0),
                               ("book_1", "book", (0.493, 0.53, 0.06, 0.03), 0),
                               ("cup_1", "cup", (0.47, 0.45, 0.05, 0.08), 1)], frames)
    return replace(lay, relations=check_relations(lay.objects, d.frames, aspect=lay.aspect)), d


def test_a_slide_that_would_break_another_relation_is_not_made(generator: SceneGenerator) -> None:
    lay, d = _cup_on_a_book_beside_a_woman()
    assert all(r.satisfied for r in lay.relations)  # by the boxes: on the book, beside the woman
    drawn = _drawn_with(generator, lay, d, {})
    out, out_lay = generator.held_in_hands(drawn, lay, d)
    assert [x.instance for x in out] == [x.instance for x in drawn]  # nothing moved
    assert out_lay.objects == lay.objects
    scene = generator.render(out, lay.context, 0, [], [])
    assert _gap_px(scene, "cup_1", "woman_1") > CONTACT_PX
    on, held = (next(r for r in out_lay.relations if r.relation == rel) for rel in ("on", "next_to"))
    assert on.satisfied
    assert not held.satisfied and "does not touch" in (held.why or "")  # the report says what is drawn
    # without the book the same cup slides onto her hand
    lay2, d2 = make_scene_input([(o.id, o.label, o.box, o.z) for o in lay.objects if o.id != "book_1"], d.frames[:1])
    lay2 = replace(lay2, relations=check_relations(lay2.objects, d2.frames, aspect=lay2.aspect))
    out2, lay2 = generator.held_in_hands(_drawn_with(generator, lay2, d2, {}), lay2, d2)
    assert _gap_px(generator.render(out2, lay2.context, 0, [], []), "cup_1", "woman_1") <= CONTACT_PX
    assert [r.satisfied for r in lay2.relations] == [True]


def test_replacing_the_holder_keeps_the_thing_in_hand(generator: SceneGenerator) -> None:
    d = parse_description("A girl is holding a teddy bear.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=1), d, seed=1)
    for _ in range(2):  # the second picture, then the first again
        edit = EditCommand(EditKind.CHANGE_IMG, "replace the girl", target="girl")
        scene, lay = generator.apply_edit(scene, lay, d, edit, seed=1)
        assert _gap_px(scene, "teddy_bear_1", "girl_1") <= CONTACT_PX, scene.instance("girl_1").asset.asset_id
        assert all(r.satisfied for r in lay.relations)


def test_moving_the_held_thing_away_is_reported_not_undone(generator: SceneGenerator) -> None:
    d = parse_description("A girl is holding a teddy bear.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=0), d, seed=0)
    x = scene.instance("teddy_bear_1").box_px[0]
    side = -1.0 if x < scene.instance("girl_1").box_px[0] else 1.0  # away from her
    edit = EditCommand(EditKind.MOVE, "move the teddy bear away", target="teddy bear", offset=(0.2 * side, 0.0))
    new, new_lay = generator.apply_edit(scene, lay, d, edit, seed=0)
    assert (new.instance("teddy_bear_1").box_px[0] - x) * side > 0  # where the edit put it: not slid back
    assert _gap_px(new, "teddy_bear_1", "girl_1") > CONTACT_PX
    held = next(r for r in new_lay.relations if r.agent == "teddy_bear_1")
    assert not held.satisfied and "does not touch" in (held.why or "")


#: Two things held by one holder (one in each hand), or each clause's holder holding its own: as the parser reads
#: them (app.language.frames), every held thing with a holding frame of its own.
TWO_HELD = {
    "A woman holds a cup and a cell phone.": {"cup_1": "woman_1", "cell_phone_1": "woman_1"},
    "A boy carries a book and a bottle.": {"book_1": "boy_1", "bottle_1": "boy_1"},
    "A man carries a bag and a boy carries a book.": {"bag_1": "man_1", "book_1": "boy_1"},
}


@pytest.mark.parametrize("text", list(TWO_HELD))
@pytest.mark.parametrize("seed", range(5))
def test_two_things_held_by_one_holder_both_touch(generator: SceneGenerator, text: str, seed: int) -> None:
    """One in each hand; two holders, each with its own. The frames are the parser's ("a child holds a bottle and
    a banana" gave the banana none; "... and a boy holds a ball" gave the ball to the girl)."""
    d = parse_description(text)
    assert dict(_held(d)) == TWO_HELD[text], d.frames
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    keep_pictures("held", sentence_stem([], text, seed, prefix="two_"), scene, raster=True, preview=False)
    for thing, holder in TWO_HELD[text].items():
        assert _gap_px(scene, thing, holder) <= CONTACT_PX, (thing, holder)
        assert scene.visible_share(thing) >= MOSTLY_VISIBLE, thing
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]
