"""A person lying or sleeping on a thing the library has no picture of (a towel, a blanket, a rug, a mat) is drawn
lying on the ground where that thing would be (app.scene.in_setting; visual audit, round 4: "a boy lying on a beach
towel near the water" stood upright in the field); the "on" relation stays reported as not drawn; a person lying on
a thing that is drawn, or standing on an undrawn one, is left to the other rules."""

from __future__ import annotations

import pytest

from app.language.model import Relation
from app.pipeline import Pipeline
from app.scene.seating import LYING
from tests.scene.drawn_checks import keep_pictures, sentence_stem

#: Our own sentences: each lying verb, things the library has no picture of, with and without company.
ON_UNDRAWN = [
    "a man lying on a towel",
    "a woman sleeping on a blanket",
    "a girl lying on a rug",
    "a boy napping on a mat",
    "a man sleeping on a blanket next to a tree",
    "a woman lies on a towel near an umbrella",
]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _pose(pipeline: Pipeline, state, oid: str) -> str | None:
    asset = pipeline.generator.library.assets.get(state.scene.instance(oid).asset.asset_id)
    return None if asset is None else asset.pose


@pytest.mark.parametrize("text", ON_UNDRAWN)
@pytest.mark.parametrize("seed", range(3))
def test_a_person_lying_on_an_undrawn_thing_is_drawn_lying(pipeline: Pipeline, text: str, seed: int) -> None:
    state = pipeline.create(text, seed=seed)
    keep_pictures("lying_on_undrawn", sentence_stem(ON_UNDRAWN, text, seed), state.scene)
    frame = next(f for f in state.description.frames if Relation(f.relation) == Relation.ON)
    person, thing = frame.agent, frame.themes[0]
    assert thing not in {i.id for i in state.scene.instances}  # (no picture: the premise of the test)
    assert _pose(pipeline, state, person) == LYING, (text, seed)
    x, y, w, h = state.scene.instance(person).box_px
    assert w > 2.5 * h and y + h > 0.6 * state.scene.height  # long and low, on the ground
    assert state.scene.visible_share(person) >= 0.5
    for r in state.layout.relations:  # the rest of what is said still holds; "on" the towel is not drawn
        if r.agent == person and thing in r.themes:
            continue
        assert r.satisfied, r.to_dict()


#: ... and pets, which the library has lying pictures of (app.scene.in_setting.LYING_GROUPS).
PETS_ON_UNDRAWN = ["a dog lying on a blanket", "a cat sleeping on a towel", "a black puppy napping on a mat"]


@pytest.mark.parametrize("text", PETS_ON_UNDRAWN)
@pytest.mark.parametrize("seed", range(2))
def test_a_pet_lying_on_an_undrawn_thing_is_drawn_lying_on_the_ground(pipeline: Pipeline, text: str,
                                                                      seed: int) -> None:
    state = pipeline.create(text, seed=seed)
    keep_pictures("lying_on_undrawn", sentence_stem(PETS_ON_UNDRAWN, text, seed), state.scene)
    frame = next(f for f in state.description.frames if Relation(f.relation) == Relation.ON)
    pet, thing = frame.agent, frame.themes[0]
    assert thing not in {i.id for i in state.scene.instances}
    assert _pose(pipeline, state, pet) == LYING, (text, seed)
    x, y, w, h = state.scene.instance(pet).box_px
    assert w > 1.3 * h and y + h > 0.6 * state.scene.height  # longer than high, low on the ground
    assert state.scene.visible_share(pet) >= 0.5


@pytest.mark.parametrize("text", ["a man standing on a towel", "a horse lying on a blanket",
                                  "a man lying on a bed", "a girl lying on a bench"])
def test_others_are_left_to_their_rules(pipeline: Pipeline, text: str) -> None:
    """Standing on an undrawn thing stays standing; an animal the library has no lying picture of keeps its
    picture; a bed or a bench is lain on (app.scene.seating), not beside."""
    state = pipeline.create(text, seed=0)
    frame = next(f for f in state.description.frames if Relation(f.relation) == Relation.ON)
    pose = _pose(pipeline, state, frame.agent)
    drawn = {i.id for i in state.scene.instances}
    if frame.themes[0] in drawn:
        assert pose == LYING and text.endswith(("bed", "bench"))
        assert next(r for r in state.layout.relations if r.agent == frame.agent).satisfied
    else:
        assert pose is None
