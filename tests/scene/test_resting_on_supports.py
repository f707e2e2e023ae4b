"""What is "on" something rests on the support's picture, not on its box: the top of a mountain's or a bed's
picture is lower than its box's top away from its highest point. Sentences of our own."""

from __future__ import annotations

import pytest

from app.pipeline import Pipeline
from app.scene.compose import fit_box
from app.scene.generator import RESTING_SINK
from app.scene.render import content_aspect
from app.scene.seating import seat_of
from tests.scene.drawn_checks import surface_under


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(
    ("text", "thing", "support"),
    [
        ("A goat stands on a mountain.", "goat_1", "mountain_1"),
        ("Two sparrows sit on a big rock.", "bird_2", "rock_1"),
        ("A puppy naps on a bed.", "dog_1", "bed_1"),
    ],
)
@pytest.mark.parametrize("seed", range(3))
def test_a_thing_on_a_support_touches_its_picture(pipeline: Pipeline, text: str, thing: str, support: str,
                                                  seed: int) -> None:
    d, lay = pipeline.plan(text, seed)
    scene = pipeline.generator.generate(lay, d, seed=seed)
    x, y, w, h = scene.instance(thing).box_px
    gap = surface_under(pipeline, scene, thing, support) - (y + h)
    assert gap <= max(2, int(0.02 * h)), gap  # not floating above the support's picture


def test_a_thing_on_a_flat_top_keeps_its_place(pipeline: Pipeline) -> None:
    # the flat-topped table drawn for sketchbot (the seed picks among the table's pictures; the Abstract Scenes
    # table is seen from above, its top lower than its box's, and a thing on it sinks to that top)
    for seed in range(8):
        d, lay = pipeline.plan("A laptop sits on a desk.", seed)
        scene = pipeline.generator.generate(lay, d, seed=seed)
        if scene.instance("desk_1").asset.asset_id == "sketchbot-table":
            break
    assert scene.instance("desk_1").asset.asset_id == "sketchbot-table"
    laptop = scene.instance("laptop_1")
    image = scene.pictures["laptop_1"]
    x, y, w, h = lay.object("laptop_1").box
    g = pipeline.generator
    want = fit_box(content_aspect(image.fetched), (x * g.width, y * g.height, w * g.width, h * g.height))
    assert abs(laptop.box_px[1] - want[1]) <= max(2, int((0.02 + RESTING_SINK) * want[3]))


@pytest.mark.parametrize(
    ("text", "thing", "support"),
    [
        ("A terrier stands on a small boat.", "dog_1", "boat_1"),
        ("A sailor standing on his boat.", "person_1", "boat_1"),
    ],
)
@pytest.mark.parametrize("seed", range(4))
def test_a_thing_on_a_boat_stands_on_its_deck(pipeline: Pipeline, text: str, thing: str, support: str,
                                              seed: int) -> None:
    # the deck recorded with each boat's picture, not the top of a sail or a cabin above it
    d, lay = pipeline.plan(text, seed)
    scene = pipeline.generator.generate(lay, d, seed=seed)
    g = pipeline.generator
    drawn = {x.instance.id: x for x in g.drawn_of(scene)}
    asset = g.library_asset(drawn[support])
    assert asset is not None and asset.seat is not None
    deck = seat_of(drawn[support], asset)
    x, y, w, h = scene.instance(thing).box_px
    if deck.x0 <= x + w / 2 <= deck.x1:
        assert abs((y + h) - (deck.y + RESTING_SINK * h)) <= max(3, int(0.03 * h))
    # and never floating above the boat's picture
    assert surface_under(pipeline, scene, thing, support) - (y + h) <= max(2, int(0.02 * h))
