"""A cat or a dog the text lays down is drawn lying (app.scene.seating, app.scene.in_setting): the library's lying
picture of its label (``pose == "lying"``, kept out of ``search``), its underside below the haunch on the bed's,
the sofa's or the chair's line, or on the ground at its foot, at the size it stands; a standing or sitting animal,
or one the library has no lying picture of, keeps its picture; the pictures are closed line art over a solid
silhouette, head on the left as the standing ones."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.layout import plan_layout
from app.layout.kinds import GROUND_BANDS
from app.pipeline import Pipeline
from app.scene import EmbeddedLibrary, SceneGenerator
from app.scene.seating import LYING, hip_of, on_seat, pose_on, seat_of
from tests.scene.drawn_checks import keep_pictures, sentence_stem
from tests.scene.test_library_gaps import _cutout, _outlined_fraction

LYING_PICTURES = {"cat": "sketchbot-lying-cat", "dog": "sketchbot-lying-dog"}
#: Our own sentences of a pet lying on a thing with a picture: each lying verb, a sofa, a bed, a couch, a chair.
ON_THINGS = [
    "a dog sleeping on a sofa",
    "two cats lying on a bed",
    "a kitten sleeping on a chair",
    "a brown dog laying on the couch",
    "a cat curled up on a bed",
    "two dogs are napping on a sofa",
]
#: ... and on the ground.
ON_GROUND = ["a puppy napping on the grass", "a cat laying on the floor", "a black dog sleeping on the ground",
             # ... with nothing named to lie on, beside or under a thing (app.language.states)
             "a dog lying next to a fire hydrant", "a kitten sleeps under a wooden table"]
#: A pet standing or sitting, or on a thing with no verb: drawn standing.
STANDING = ["a dog standing on the grass", "a cat sitting on a sofa", "a dog on a bed", "a cat walking on a bench"]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _asset(generator: SceneGenerator, scene, oid: str):
    return generator.library.assets.get(scene.instance(oid).asset.asset_id)


@pytest.mark.parametrize(("verb", "seat", "pose"), [
    ("sleeping", "sofa", LYING), ("lying", "bed", LYING), ("napping", "chair", LYING), ("curled", "bed", LYING),
    ("resting", "couch", LYING), ("laying", "bench", LYING),
    ("sitting", "sofa", None), (None, "sofa", None), ("standing", "chair", None), ("lying", "horse", None),
    ("sleeping", "table", None),
])
def test_an_animal_is_only_ever_laid_down(verb: str | None, seat: str, pose: str | None) -> None:
    assert pose_on(verb, seat, animal=True) == pose


@pytest.mark.parametrize("label", sorted(LYING_PICTURES))
def test_the_lying_picture_is_posed_and_never_searched(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert LYING_PICTURES[label] not in keys and library.assets[keys[0]].pose is None
    posed = library.posed(label, LYING)
    assert [a.id for a in posed] == [LYING_PICTURES[label]]
    assert library.posed("kitten" if label == "cat" else "puppy", LYING) == posed
    standing = library.assets[keys[0]]
    lying = posed[0]
    assert lying.facing == standing.facing == "left"  # the head on the left, as it stands
    assert lying.stature == standing.box[3]  # drawn at the scale of the standing picture
    assert lying.box[2] > 1.4 * lying.box[3]  # long and low


@pytest.mark.parametrize("label", sorted(LYING_PICTURES))
def test_a_lying_pet_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    cut = _cutout(library, LYING_PICTURES[label])
    sil, ink = cut.colour[:, :, 3] > 128, cut.line > 128
    assert (ink & ~sil).sum() < 0.02 * ink.sum()  # the lines lie on the picture, not beside it
    assert sil.sum() > 2.0 * ink.sum()  # filled: it hides what is behind
    assert _outlined_fraction(cut) > 0.97  # every coloured part is outlined (the pen draws it)
    # the hip is on the underside: no ink below it, ink just above it
    asset = library.assets[LYING_PICTURES[label]]
    x0, y0, w, h = asset.box
    assert y0 + h - 1.5 <= asset.hip[1] <= y0 + h and x0 < asset.hip[0] < x0 + w


@pytest.mark.parametrize("text", ON_THINGS)
@pytest.mark.parametrize("seed", range(3))
def test_a_pet_lying_on_a_thing_is_drawn_lying_on_it(generator: SceneGenerator, text: str, seed: int) -> None:
    d = parse_description(text)
    labels = {e.id: e.label for e in d.entities}
    pairs = [(f.agent, f.themes[0]) for f in d.frames if f.relation.value == "on" and labels[f.agent] in
             LYING_PICTURES]
    assert pairs, d.frames
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    keep_pictures("animals_lying", sentence_stem(ON_THINGS, text, seed), scene)
    drawn = {x.instance.id: x for x in generator.drawn_of(scene)}
    rows = len(pairs)
    for pet, thing in pairs:
        asset = _asset(generator, scene, pet)
        assert asset is not None and asset.id == LYING_PICTURES[labels[pet]], scene.instance(pet).asset.asset_id
        line = seat_of(drawn[thing], generator.library_asset(drawn[thing]))
        assert on_seat(drawn[pet], asset, line, rows), (pet, scene.instance(pet).box_px, line)
        assert scene.instance(pet).z > scene.instance(thing).z  # drawn over the bed
        assert scene.visible_share(pet) >= 0.5, scene.visible_share(pet)
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("text", ON_GROUND)
@pytest.mark.parametrize("seed", range(3))
def test_a_pet_lying_on_the_ground_is_drawn_lying_on_it(pipeline: Pipeline, text: str, seed: int) -> None:
    state = pipeline.create(text, seed=seed)
    keep_pictures("animals_lying", sentence_stem(ON_GROUND, text, seed), state.scene)
    scene, lay = state.scene, state.layout
    pet = next(e for e in state.description.entities if e.state == "lying")
    asset = _asset(pipeline.generator, scene, pet.id)
    assert asset is not None and asset.id == LYING_PICTURES[pet.label], scene.instance(pet.id).asset.asset_id
    drawn = next(x for x in pipeline.generator.drawn_of(scene) if x.instance.id == pet.id)
    x, y, w, h = scene.instance(pet.id).box_px
    hip_y = hip_of(drawn, asset)[1]
    foot = (pipeline.plan(text, seed=seed)[1].object(pet.id).box[1] + pipeline.plan(text, seed=seed)[1].object(
        pet.id).box[3]) * scene.height
    assert hip_y >= foot - 2 - 8 * 8  # on the ground at its foot (raised only to fit on the canvas)
    assert y >= GROUND_BANDS[lay.context][0] * scene.height - 2 or y + h >= scene.height - 2  # on the ground
    assert scene.visible_share(pet.id) >= 0.5
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("text", STANDING)
@pytest.mark.parametrize("seed", range(2))
def test_a_standing_or_sitting_pet_keeps_its_standing_picture(pipeline: Pipeline, text: str, seed: int) -> None:
    state = pipeline.create(text, seed=seed)
    pet = next(e for e in state.description.entities if e.label in LYING_PICTURES)
    asset = _asset(pipeline.generator, state.scene, pet.id)
    assert asset.pose is None and pet.label in asset.labels


def test_replacing_a_standing_cat_never_gives_the_lying_one(pipeline: Pipeline) -> None:
    state = pipeline.create("a cat next to a chair", seed=0)
    seen = [state.scene.instance("cat_1").asset.asset_id]
    for _ in range(4):
        state = pipeline.edit(state, "replace the cat")
        seen.append(state.scene.instance("cat_1").asset.asset_id)
    assert LYING_PICTURES["cat"] not in seen and len(set(seen)) > 1, seen
