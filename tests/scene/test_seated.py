"""A person sitting on a seat or riding a mount is drawn seated, the hip on the seat's picture (app.scene.seating):
a seated picture of the same label, at the person's standing size, facing where the mount goes; what the person
holds goes to the seated hands; a person who stands on something, or whom an edit moves off the seat, is drawn
standing; and the layout as drawn says so."""

from __future__ import annotations

import pytest
from scipy import ndimage

from app.errors import SketchbotInputError
from app.language import parse_description
from app.layout import plan_layout
from app.pipeline import Pipeline
from app.scene import SceneGenerator
from app.scene.holding import CONTACT_PX
from app.scene.seating import SEATED, on_seat, seat_of
from tests.scene.drawn_checks import keep_pictures, posed_on, sentence_stem

#: Our own sentences: seats and mounts, people of every seated picture, two on one seat.
SENTENCES = [
    "A woman sits on a park bench.",
    "An old man resting on a bench in the city.",
    "A girl sitting on a sofa.",
    "A boy sits on a kitchen chair.",
    "A man rides a brown horse.",
    "A woman riding a zebra.",
    "A child on a donkey.",
    "A person rides a camel in the desert.",
    "A girl riding an elephant.",
    "A boy riding his bicycle on the road.",
    "A man on a motorcycle.",
    "Two women sit on a bench.",
    "A man sitting on a toilet.",
]


def _seated(scene, generator: SceneGenerator, oid: str):
    inst = scene.instance(oid)
    return generator.library.assets.get(inst.asset.asset_id)


def _person_and_seat(d) -> list[tuple[str, str]]:
    labels = {e.id: e.label for e in d.entities}
    return [(f.agent, f.themes[0]) for f in d.frames if f.relation.value == "on"
            and labels[f.agent] in {"man", "woman", "girl", "boy", "child", "person"}]


@pytest.mark.parametrize("text", SENTENCES)
@pytest.mark.parametrize("seed", range(3))
def test_a_seated_person_is_drawn_seated_with_the_hip_on_the_seat(generator: SceneGenerator, text: str,
                                                                  seed: int) -> None:
    d = parse_description(text)
    pairs = _person_and_seat(d)
    assert pairs, d.frames
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    keep_pictures("seated", sentence_stem(SENTENCES, text, seed), scene)
    drawn = {d_.instance.id: d_ for d_ in generator.drawn_of(scene)}
    for person, seat in pairs:
        asset = _seated(scene, generator, person)
        assert asset is not None and asset.pose == SEATED, (person, scene.instance(person).asset.asset_id)
        seat_line = seat_of(drawn[seat], generator.library_asset(drawn[seat]))
        assert on_seat(drawn[person], asset, seat_line), (person, scene.instance(person).box_px, seat_line)
        assert scene.instance(person).z > scene.instance(seat).z  # drawn in front of the seat's back
        assert scene.visible_share(person) >= 0.5, scene.visible_share(person)
        mount_facing = scene.instance(seat).facing
        if mount_facing is not None:
            assert scene.instance(person).facing == mount_facing  # a rider looks where the horse goes
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("seed", range(3))
def test_a_seated_person_keeps_a_standing_persons_size(generator: SceneGenerator, seed: int) -> None:
    """Drawn at the stature of the layout's box: the seated picture's stature spans the box's height."""
    d = parse_description("A man sits on a bench.")
    lay = plan_layout(d, seed=seed)
    standing_h = lay.object("man_1").box[3] * generator.height
    scene, _ = generator.generate_with_layout(lay, d, seed=seed)
    asset = _seated(scene, generator, "man_1")
    drawn_h = scene.instance("man_1").box_px[3]
    assert drawn_h == pytest.approx(standing_h * asset.box[3] / asset.stature, abs=2)


@pytest.mark.parametrize(("text", "pose"), [("A boy standing on a chair.", None), ("A man lying on a bench.", "lying"),
                                           ("A girl jumping on a sofa.", None), ("A boy riding a scooter.", None),
                                           ("A man lying on a horse.", None)])
def test_standing_or_lying_on_it_is_not_sitting(generator: SceneGenerator, text: str, pose: str | None) -> None:
    """Standing or jumping on a seat is drawn standing; lying on a bench is drawn lying (tests/scene/test_lying.py),
    lying on what one does not lie at full length on (a horse) as it is."""
    d = parse_description(text)
    scene = generator.generate(plan_layout(d, seed=0), d, seed=0)
    person = next(e.id for e in d.entities if e.label in {"boy", "man", "girl"})
    assert _seated(scene, generator, person).pose == pose


@pytest.mark.parametrize("seed", range(3))
def test_what_a_seated_person_holds_is_at_the_hand(generator: SceneGenerator, seed: int) -> None:
    d = parse_description("A woman on a sofa holding a cup.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    assert _seated(scene, generator, "woman_1").pose == SEATED
    dist = ndimage.distance_transform_edt(~scene.masks["woman_1"])
    assert float(dist[scene.masks["cup_1"]].min()) <= CONTACT_PX
    # at the hands, in front of the body (the side she faces), not behind her back
    wx, _, ww, _ = scene.instance("woman_1").box_px
    cx = scene.instance("cup_1").box_px[0] + scene.instance("cup_1").box_px[2] / 2
    front = scene.instance("woman_1").facing
    assert (cx < wx + ww / 2) if front == "left" else (cx > wx + ww / 2)
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("seed", range(3))
def test_two_on_one_seat_sit_apart_and_both_are_seen(generator: SceneGenerator, seed: int) -> None:
    d = parse_description("A couple riding a motorcycle.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    people = [e.id for e in d.entities if e.label == "person"]
    assert len(people) == 2
    for p in people:
        assert _seated(scene, generator, p).pose == SEATED
        assert scene.visible_share(p) >= 0.5
    assert scene.instance(people[0]).box_px[0] != scene.instance(people[1]).box_px[0]


@pytest.mark.parametrize("seed", range(3))
def test_a_sitter_moves_along_the_bench_away_from_what_is_beside_it(generator: SceneGenerator, seed: int) -> None:
    """Seated where the standing figure stood, the thighs would cover the dog "next to" the man: he sits at the
    other end of the bench, or facing away, and the dog stays beside him."""
    d = parse_description("A man on a bench next to a dog.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    assert _seated(scene, generator, "man_1").pose == SEATED
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize("edit", ["make the horse bigger", "make the man bigger", "make the horse smaller",
                                  "replace the horse", "move the horse to the left"])
def test_after_an_edit_of_the_rider_or_the_mount_the_rider_is_on_it_again(pipeline: Pipeline, edit: str) -> None:
    state = pipeline.create("A man rides a horse.", seed=1)
    assert posed_on(pipeline, state, "man_1", "horse_1", SEATED)
    after = pipeline.edit(state, edit)
    assert posed_on(pipeline, after, "man_1", "horse_1", SEATED), after.scene.instance("man_1").box_px
    assert all(r.satisfied for r in after.layout.relations), [r.to_dict() for r in after.layout.relations]


def test_an_edit_of_something_else_leaves_the_seated_person_as_drawn(pipeline: Pipeline) -> None:
    state = pipeline.create("A woman sits on a bench next to a tree.", seed=0)
    before = state.scene.instance("woman_1")
    after = pipeline.edit(state, "make the tree bigger")
    assert after.scene.instance("woman_1") == before


def test_a_person_moved_off_the_seat_stands_up(pipeline: Pipeline) -> None:
    state = pipeline.create("A man sits on a bench.", seed=0)
    assert posed_on(pipeline, state, "man_1", "bench_1", SEATED)
    after = pipeline.edit(state, "move the man to the right of the bench")
    g = pipeline.generator
    asset = g.library.assets[after.scene.instance("man_1").asset.asset_id]
    assert asset.pose is None, asset.id
    # standing as tall as he would: his seated picture's stature
    seated = g.library.assets[state.scene.instance("man_1").asset.asset_id]
    tall = state.scene.instance("man_1").box_px[3] * seated.stature / seated.box[3]
    assert after.scene.instance("man_1").box_px[3] == pytest.approx(tall, rel=0.05)


def test_replacing_a_seated_person_walks_the_seated_pictures(pipeline: Pipeline) -> None:
    """'replace the boy' on a seated child: the library's other seated child picture, still seated; a label with
    one seated picture says there is no other one."""
    state = pipeline.create("A child sits on a chair.", seed=0)
    first = state.scene.instance("child_1").asset.asset_id
    after = pipeline.edit(state, "replace the child")
    second = after.scene.instance("child_1").asset.asset_id
    assert second != first and pipeline.generator.library.assets[second].pose == SEATED
    assert posed_on(pipeline, after, "child_1", "chair_1", SEATED)
    state = pipeline.create("A woman sits on a chair.", seed=0)
    with pytest.raises(SketchbotInputError, match="no other picture"):
        pipeline.edit(state, "replace the woman")
