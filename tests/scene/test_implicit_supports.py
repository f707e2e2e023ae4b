"""Things the layout set on a support without an "on" in the text rest on the support's picture, as what is said
to be on it does (visual audit, round 3: a laptop near a cat on a desk floated over the desk's top)."""

from __future__ import annotations

import pytest

from app.pipeline import Pipeline
from app.scene.generator import implicit_supports
from tests.scene.drawn_checks import keep_pictures, sentence_stem, surface_rows


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


BESIDE_A_LOAD = [
    ("a cat sits on a desk near a laptop", "laptop_1", "desk_1"),
    ("a vase stands on a desk near a remote", "remote_1", "desk_1"),
    ("a dog sleeps on a table next to a book", "book_1", "table_1"),
    ("a teddy bear sits on a desk near a cup", "cup_1", "desk_1"),
]


@pytest.mark.parametrize(("text", "thing", "support"), BESIDE_A_LOAD)
@pytest.mark.parametrize("seed", range(3))
def test_a_thing_beside_a_load_rests_on_the_load_s_support(pipeline: Pipeline, text: str, thing: str, support: str,
                                                           seed: int) -> None:
    d, lay = pipeline.plan(text, seed)
    if implicit_supports(lay).get(thing) != support:
        # the layout stood it on the floor beside the support: then it must stand in its ground band
        x, y, w, h = lay.object(thing).box
        assert y + h >= 0.7, (text, seed, lay.object(thing).box)
        return
    scene = pipeline.generator.generate(lay, d, seed=seed)
    keep_pictures("implicit_supports", sentence_stem([t for t, _, _ in BESIDE_A_LOAD], text, seed), scene)
    _, y, _, h = scene.instance(thing).box_px
    gap = int(surface_rows(pipeline, scene, thing, support).min()) - (y + h)
    assert gap <= max(2, int(0.02 * h)), (text, seed, gap)  # not floating over the table top


def test_things_on_the_ground_or_placed_by_a_relation_have_no_implicit_support(pipeline: Pipeline) -> None:
    for text in ("a lamp stands next to a table", "a clock hangs above a bed", "a cat sleeps under a desk",
                 "a dog on a sofa next to a cat"):
        _, lay = pipeline.plan(text, 0)
        found = implicit_supports(lay)
        for r in lay.relations:
            if r.relation in ("on", "above", "under"):
                assert r.agent not in found, (text, found)
        if text.startswith("a lamp"):
            assert "lamp_1" not in found
