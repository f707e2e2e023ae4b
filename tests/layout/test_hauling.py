"""One who pulls something along faces away from it, and what it pulls faces it (app.language.facing's verbs of
hauling): "a horse pulling a wagon" was a horse turned to the wagon, the wagon's pole pointing away from the horse.
Sentences of our own."""

from __future__ import annotations

import pytest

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
