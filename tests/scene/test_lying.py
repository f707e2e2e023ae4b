"""A person lying, sleeping or napping on a bed, a sofa or a bench is drawn lying on it (app.scene.seating): the
lying picture of the same label, its underside at the hip on the bed's or the seat's line, the whole body on its
span, at the person's standing length unless the bed is shorter; people on one bed lie side by side; what else the
text says still holds, else the person stays standing; an animal with no lying picture (a sheep, a horse:
the cat and the dog are tests/scene/test_animals_lying.py's) keeps its picture; and edits of
the bed or the person lay the person on it again, or stand the person up where moved."""

from __future__ import annotations

import pytest
from scipy import ndimage

from app.errors import SketchbotInputError
from app.language import parse_description
from app.layout import plan_layout
from app.pipeline import Pipeline
from app.scene import SceneGenerator
from app.scene.holding import CONTACT_PX
from app.scene.seating import LYING, LYING_COVER, LYING_ROW, SEATED, on_seat, pose_on, seat_of
from tests.scene.drawn_checks import keep_pictures, posed_on, sentence_stem

#: Our own sentences: a bed, a couch, a sofa and a bench; each lying verb; every label with a lying picture.
SENTENCES = [
    "A man lying on a bed.",
    "A woman laying on a couch.",
    "A boy sleeping on a sofa.",
    "A girl napping on a bench.",
    "A child sleeping on a bed.",
    "A person lies on a bench in the park.",
    "A man sleeping on a park bench in the city.",
    "A man lying on a couch with a cat.",
]
PEOPLE = {"man", "woman", "girl", "boy", "child", "person"}


def _asset(scene, generator: SceneGenerator, oid: str):
    return generator.library.assets.get(scene.instance(oid).asset.asset_id)


def _person_and_bed(d) -> list[tuple[str, str]]:
    labels = {e.id: e.label for e in d.entities}
    return [(f.agent, f.themes[0]) for f in d.frames if f.relation.value == "on" and labels[f.agent] in PEOPLE]


@pytest.mark.parametrize(("verb", "seat", "pose"), [
    ("lying", "bed", LYING), ("laying", "couch", LYING), ("lies", "sofa", LYING), ("sleeping", "bench", LYING),
    ("napping", "Bed", LYING), ("dozing", "sofa", LYING),
    ("resting", "bench", SEATED), ("sitting", "sofa", SEATED), (None, "bench", SEATED), ("riding", "horse", SEATED),
    ("lying", "horse", None), ("sleeping", "chair", None), ("sitting", "bed", None), (None, "bed", None),
    ("standing", "bench", None),
])
def test_the_verb_and_the_seat_give_the_pose(verb: str | None, seat: str, pose: str | None) -> None:
    assert pose_on(verb, seat) == pose


@pytest.mark.parametrize("text", SENTENCES)
@pytest.mark.parametrize("seed", range(3))
def test_a_lying_person_is_drawn_lying_on_the_bed(generator: SceneGenerator, text: str, seed: int) -> None:
    d = parse_description(text)
    pairs = _person_and_bed(d)
    assert pairs, d.frames
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    keep_pictures("lying", sentence_stem(SENTENCES, text, seed), scene)
    drawn = {d_.instance.id: d_ for d_ in generator.drawn_of(scene)}
    for person, bed in pairs:
        asset = _asset(scene, generator, person)
        assert asset is not None and asset.pose == LYING, (person, scene.instance(person).asset.asset_id)
        assert scene.instance(person).label in asset.labels or scene.instance(person).label == "person"
        line = seat_of(drawn[bed], generator.library_asset(drawn[bed]))
        assert on_seat(drawn[person], asset, line), (person, scene.instance(person).box_px, line)
        x, _, w, h = scene.instance(person).box_px
        assert w > 2.5 * h  # drawn lying: long and low
        assert scene.instance(person).z > scene.instance(bed).z  # drawn over the bed
        assert scene.visible_share(person) >= 0.5, scene.visible_share(person)
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("seed", range(3))
def test_a_lying_person_is_as_long_as_standing_unless_the_bed_is_shorter(generator: SceneGenerator,
                                                                          seed: int) -> None:
    """Crown to heel is the person's standing stature (the layout box's height), or the bed's span when that is
    shorter: the whole body lies on the bed."""
    d = parse_description("A woman lying on a bed.")
    lay = plan_layout(d, seed=seed)
    standing_h = lay.object("woman_1").box[3] * generator.height
    scene, _ = generator.generate_with_layout(lay, d, seed=seed)
    asset = _asset(scene, generator, "woman_1")
    assert asset.pose == LYING
    bed = next(x for x in generator.drawn_of(scene) if x.instance.id == "bed_1")
    line = seat_of(bed, generator.library_asset(bed))
    length = scene.instance("woman_1").box_px[2]
    assert length == pytest.approx(min(standing_h * asset.box[2] / asset.stature, line.x1 - line.x0), abs=2)


@pytest.mark.parametrize("seed", range(3))
def test_two_on_one_bed_lie_side_by_side_and_both_are_seen(generator: SceneGenerator, seed: int) -> None:
    d = parse_description("Two people lying on a bed.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    people = [e.id for e in d.entities if e.label == "person"]
    assert len(people) == 2
    for p in people:
        assert _asset(scene, generator, p).pose == LYING
        assert scene.visible_share(p) >= 0.5, (p, scene.visible_share(p))
    near, far = sorted(people, key=lambda p: -scene.instance(p).z)
    # the farther one a row behind: higher by LYING_ROW of its height, over the same stretch of the bed
    (nx, ny, nw, _), (fx, fy, fw, fh) = scene.instance(near).box_px, scene.instance(far).box_px
    assert ny - fy == pytest.approx(LYING_ROW * fh, abs=2)
    assert abs((nx + nw / 2) - (fx + fw / 2)) <= 2
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("text", ["A sheep lying on a bed.", "A horse sleeping on a sofa."])
def test_an_animal_with_no_lying_picture_lying_on_a_bed_keeps_its_picture(generator: SceneGenerator, text: str) -> None:
    d = parse_description(text)
    scene = generator.generate(plan_layout(d, seed=0), d, seed=0)
    animal = d.entities[0]
    asset = _asset(scene, generator, animal.id)
    assert asset.pose is None and animal.label in asset.labels


@pytest.mark.parametrize("seed", range(3))
def test_lying_is_left_when_it_would_break_what_else_is_said(generator: SceneGenerator, seed: int) -> None:
    """The dog the layout put on the bench beside the woman would be under a woman lying along the bench: she
    lies where that keeps the dog beside her and seen, else stays as drawn; every relation holds either way."""
    d = parse_description("A woman sleeping on a bench next to a dog.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    assert _asset(scene, generator, "woman_1").pose in (None, LYING)
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]
    assert scene.visible_share("dog_1") >= 0.5


@pytest.mark.parametrize("seed", range(3))
def test_nothing_else_lies_across_the_sleeper(generator: SceneGenerator, seed: int) -> None:
    """The pillow on the bed is not drawn over a woman lying on it (it would read as a pillow on top of her): she
    lies where it does not cover her, else stays as drawn."""
    d = parse_description("A woman lies on a bed with a pillow.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    if _asset(scene, generator, "woman_1").pose == LYING:
        woman, pillow = scene.instance("woman_1"), scene.instance("pillow_1")
        if pillow.z > woman.z:
            x, y, w, h = woman.box_px
            px, py, pw, ph = pillow.box_px
            overlap = max(0, min(x + w, px + pw) - max(x, px)) * max(0, min(y + h, py + ph) - max(y, py))
            assert overlap <= LYING_COVER * w * h
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("seed", range(3))
def test_what_a_lying_person_holds_is_at_the_hands_over_the_body(generator: SceneGenerator, seed: int) -> None:
    d = parse_description("A person reading a book while lying in a bed.")
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    assert _asset(scene, generator, "person_1").pose == LYING
    dist = ndimage.distance_transform_edt(~scene.masks["person_1"])
    assert float(dist[scene.masks["book_1"]].min()) <= CONTACT_PX
    x, y, w, h = scene.instance("person_1").box_px
    bx, by, bw, bh = scene.instance("book_1").box_px
    assert x <= bx + bw / 2 <= x + w and by < y + h / 2  # over the body, not beside the bed
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize("edit", ["make the bed bigger", "make the man bigger", "make the bed smaller",
                                  "replace the bed", "move the bed to the left"])
def test_after_an_edit_of_the_sleeper_or_the_bed_the_sleeper_lies_on_it_again(pipeline: Pipeline,
                                                                              edit: str) -> None:
    state = pipeline.create("A man lying on a bed.", seed=1)
    assert posed_on(pipeline, state, "man_1", "bed_1", LYING)
    after = pipeline.edit(state, edit)
    assert posed_on(pipeline, after, "man_1", "bed_1", LYING), after.scene.instance("man_1").box_px
    assert all(r.satisfied for r in after.layout.relations), [r.to_dict() for r in after.layout.relations]


def test_a_person_moved_off_the_bed_stands_up(pipeline: Pipeline) -> None:
    state = pipeline.create("A man lying on a bed.", seed=0)
    assert posed_on(pipeline, state, "man_1", "bed_1", LYING)
    after = pipeline.edit(state, "move the man to the right of the bed")
    g = pipeline.generator
    assert g.library.assets[after.scene.instance("man_1").asset.asset_id].pose is None
    # standing as tall as he lay long: his lying picture's stature at the size he was drawn
    lying = g.library.assets[state.scene.instance("man_1").asset.asset_id]
    tall = state.scene.instance("man_1").box_px[3] * lying.stature / lying.box[3]
    assert after.scene.instance("man_1").box_px[3] == pytest.approx(tall, rel=0.05)


def test_replacing_a_lying_person_walks_the_lying_pictures(pipeline: Pipeline) -> None:
    """'replace the child' on a sleeping child: the library's other lying child, still lying on the sofa; a label
    with one lying picture says there is no other one."""
    state = pipeline.create("A child sleeping on a sofa.", seed=1)
    first = state.scene.instance("child_1").asset.asset_id
    after = pipeline.edit(state, "replace the child")
    second = after.scene.instance("child_1").asset.asset_id
    assert second != first and pipeline.generator.library.assets[second].pose == LYING
    assert posed_on(pipeline, after, "child_1", "sofa_1", LYING)
    state = pipeline.create("A man lying on a bed.", seed=0)
    with pytest.raises(SketchbotInputError, match="no other picture"):
        pipeline.edit(state, "replace the man")


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("text", ["Two men lying on two beds.", "Two women sleeping on two sofas.",
                                  "Two girls napping on two benches in a park."])
def test_each_lies_on_their_own_seat_when_the_seats_overlap(text: str, seed: int) -> None:
    """The second bed in front of the first (the layout sets them side by side, a little overlapping, as depth),
    and who lies on it, are no thing across the sleeper on the first: everyone lies on their own seat where the
    seats overlap by less than half a seat (more, and the one behind would be hidden: drawn as the layout has it)."""
    pipeline = Pipeline()
    state = pipeline.create(text, seed)
    labels = {e.id: e.label for e in state.description.entities}
    pairs = [(f.agent, f.themes[0]) for f in state.description.frames if f.relation.value == "on"]
    assert len(pairs) == 2 and len({s for _, s in pairs}) == 2, pairs
    (ax, _, aw, _), (bx, _, bw, _) = (state.scene.instance(s).box_px for _, s in pairs)
    if min(ax + aw, bx + bw) - max(ax, bx) < min(aw, bw) / 2:
        for person, seat in pairs:
            assert posed_on(pipeline, state, person, seat, LYING), (labels[person], seed)
    assert all(state.scene.visible_share(p) >= 0.5 for p, _ in pairs)
    assert all(r.satisfied for r in state.layout.relations), [r.to_dict() for r in state.layout.relations]
