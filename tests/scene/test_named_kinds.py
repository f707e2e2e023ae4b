"""An object the text names by a narrower kind than the label it is drawn as gets the library's picture of that
kind when there is one ("a canoe" is drawn with the canoe, not the sailboat, of the boat's pictures). Sentences of
our own."""

from __future__ import annotations

import pytest

from app.pipeline import Pipeline


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def picture_of(pipeline: Pipeline, text: str, object_id: str, seed: int) -> str:
    d, lay = pipeline.plan(text, seed)
    return pipeline.generator.generate(lay, d, seed=seed).instance(object_id).asset.asset_id


@pytest.mark.parametrize(
    ("text", "object_id", "asset_id"),
    [
        ("A fisherman paddles a canoe.", "boat_1", "openmoji-1F6F6"),
        ("A yellow sailboat at sea.", "boat_1", "openmoji-26F5"),
        ("A poodle sits on a rug.", "dog_1", "openmoji-1F429"),
        ("A guide dog waits at the door.", "dog_1", "openmoji-1F9AE"),
    ],
)
@pytest.mark.parametrize("seed", range(3))
def test_a_narrower_kind_named_is_drawn_as_that_kind(pipeline: Pipeline, text: str, object_id: str,
                                                     asset_id: str, seed: int) -> None:
    assert picture_of(pipeline, text, object_id, seed) == asset_id


@pytest.mark.parametrize(("text", "object_id"), [("A boat on the sea.", "boat_1"), ("Two boats.", "boat_2"),
                                                 ("A dog on a rug.", "dog_1")])
def test_the_label_itself_names_no_narrower_kind(pipeline: Pipeline, text: str, object_id: str) -> None:
    # the picture is then chosen as before, among all of the label's
    d, lay = pipeline.plan(text, 0)
    assert pipeline.generator.named_kind(d, lay.object(object_id)) == ()
