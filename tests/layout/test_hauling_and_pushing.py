"""Who pulls something along faces away from it and what it pulls faces it; who pushes something faces it, and
what it pushes faces away from it, its handle towards the pusher (app.language.facing's verbs of hauling and
pushing); the passive ("a wagon pulled by a horse", "a child in a stroller pushed by a woman") turns them as the
active does. "A horse pulling a wagon" had the horse turned to the wagon and the wagon's pole away from it; the
visual audit round 6 saw the stroller's and the lawn mower's handles pointing away from the one pushing them.
Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.pipeline import Pipeline


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _middle(box: tuple[float, float, float, float]) -> float:
    return box[0] + box[2] / 2


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize(("text", "hauler", "hauled"), [
    ("A horse pulling a carriage down the road.", "horse_1", "carriage_1"),
    ("A tow truck is towing a white van.", "truck_1", "van_1"),
    ("A donkey drags a wooden wagon.", "donkey_1", "wagon_1"),
])
def test_the_hauler_leads_and_what_it_pulls_faces_it(pipeline: Pipeline, text: str, hauler: str, hauled: str,
                                                     seed: int) -> None:
    state = pipeline.create(text, seed)
    a, b = state.layout.object(hauler), state.layout.object(hauled)
    ahead = "right" if _middle(a.box) > _middle(b.box) else "left"
    assert a.facing == ahead, (a, b)  # away from what it pulls
    assert b.facing == ahead, (a, b)  # its front towards the one pulling it
    drawn = {i.id: i for i in state.scene.instances}
    assert drawn[hauler].facing in (None, ahead) and drawn[hauled].facing in (None, ahead)


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize(("text", "pusher", "pushed"), [
    ("a woman pushing a stroller", "woman_1", "stroller_1"),
    ("a child in a stroller pushed by a woman", "woman_1", "stroller_1"),
    ("a man pushing a lawn mower", "man_1", "lawn_mower_1"),
    ("a girl pushing a pram in the park", "girl_1", "pram_1"),
    ("a boy pushes a wheelbarrow", "boy_1", "wheelbarrow_1"),
])
def test_the_pusher_faces_what_it_pushes_ahead_of_it(pipeline: Pipeline, text: str, pusher: str, pushed: str,
                                                     seed: int) -> None:
    state = pipeline.create(text, seed)
    a, b = state.layout.object(pusher), state.layout.object(pushed)
    ahead = "right" if _middle(b.box) > _middle(a.box) else "left"
    assert a.facing == ahead, (a, b)  # towards what it pushes
    assert b.facing == ahead, (a, b)  # its front away from the pusher, its handle towards it
    drawn = {i.id: i for i in state.scene.instances}
    assert drawn[pusher].facing in (None, ahead) and drawn[pushed].facing in (None, ahead)


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize(("text", "hauler", "hauled"), [
    ("a wagon pulled by a horse", "horse_1", "wagon_1"),
    ("a carriage is pulled by a brown horse", "horse_1", "carriage_1"),
])
def test_the_hauler_in_the_passive_leads(pipeline: Pipeline, text: str, hauler: str, hauled: str, seed: int) -> None:
    state = pipeline.create(text, seed)
    a, b = state.layout.object(hauler), state.layout.object(hauled)
    ahead = "right" if _middle(a.box) > _middle(b.box) else "left"
    assert a.facing == ahead and b.facing == ahead, (a, b)


def test_what_is_pulled_towards_one_in_the_passive_is_not_turned() -> None:
    d = parse_description("a rope pulled by a dog")
    assert not d.facings, d.facings
