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


DISH_SENTENCES = [
    ("A pear sits on a plate.", "pear_1", "plate_1"),
    ("A teapot on a tray.", "teapot_1", "tray_1"),
    ("A loaf of bread on a cutting board.", "bread_1", "cutting_board_1"),
    ("A truck on a bridge.", "truck_1", "bridge_1"),
]


def _rests_on_the_recorded_face(pipeline: Pipeline, scene, thing: str, support: str) -> None:
    g = pipeline.generator
    drawn = {x.instance.id: x for x in g.drawn_of(scene)}
    asset = g.library_asset(drawn[support])
    assert asset is not None and asset.seat is not None, asset
    face = seat_of(drawn[support], asset)
    x, y, w, h = scene.instance(thing).box_px
    assert face.x0 <= x + w / 2 <= face.x1  # the layout puts it over the middle of the dish, the deck
    # the foot on the face the picture shows, as a thing sits on a surface
    assert abs((y + h) - (face.y + RESTING_SINK * h)) <= max(3, int(0.03 * h)), (y + h, face.y)
    # so well below the back rim or the railing, the top of the picture under it: not standing on that edge
    assert (y + h) - surface_under(pipeline, scene, thing, support) >= 0.1 * scene.instance(support).box_px[3]


@pytest.mark.parametrize(("text", "thing", "support"), DISH_SENTENCES)
@pytest.mark.parametrize("seed", range(3))
def test_a_thing_on_a_dish_a_board_or_a_bridge_rests_on_its_face(pipeline: Pipeline, text: str, thing: str,
                                                                  support: str, seed: int) -> None:
    # the face recorded with each picture of a plate, a tray, a cutting board, the deck of a bridge's; before, the
    # pear stood on the plate's back rim, the truck on the top of the railing
    d, lay = pipeline.plan(text, seed)
    scene = pipeline.generator.generate(lay, d, seed=seed)
    _rests_on_the_recorded_face(pipeline, scene, thing, support)


@pytest.mark.parametrize(("text", "thing", "support"), DISH_SENTENCES)
def test_a_thing_stays_on_the_face_of_every_picture_of_its_dish(pipeline: Pipeline, text: str, thing: str,
                                                                 support: str) -> None:
    # "replace the plate" twice reaches the label's second and third pictures, each with its own face
    state = pipeline.create(text, seed=0)
    seen = set()
    for _ in range(3):
        seen.add(state.scene.instance(support).asset.asset_id)
        _rests_on_the_recorded_face(pipeline, state.scene, thing, support)
        state = pipeline.edit(state, f"replace the {support.rsplit('_', 1)[0].replace('_', ' ')}")
    assert len(seen) == 3


@pytest.mark.parametrize(("text", "loads", "support"), [
    ("Six strawberries on a white plate.", [f"strawberry_{k}" for k in range(1, 7)], "plate_1"),
    ("Four cookies on a tray.", [f"cookie_{k}" for k in range(1, 5)], "tray_1"),
    ("Five apples lie on a round cutting board.", [f"apple_{k}" for k in range(1, 6)], "cutting_board_1"),
])
@pytest.mark.parametrize("seed", range(2))
def test_several_things_on_a_recorded_surface_all_stand_on_it(pipeline: Pipeline, text: str, loads: list[str],
                                                             support: str, seed: int) -> None:
    # laid out across the support's box, the outer ones stood on the plate's back rim, floating over its edge
    d, lay = pipeline.plan(text, seed)
    scene = pipeline.generator.generate(lay, d, seed=seed)
    inst = scene.instance(support)
    asset = pipeline.generator.library.assets[inst.asset.asset_id]
    assert asset.seat is not None
    surface = seat_of(pipeline.generator.drawn_of(scene)[[i.id for i in scene.instances].index(support)], asset)
    for k in loads:
        x, y, w, h = scene.instance(k).box_px
        assert surface.x0 - 1 <= x + w / 2 <= surface.x1 + 1, (k, x + w / 2, surface)
        gap = surface_under(pipeline, scene, k, support) - (y + h)
        assert gap <= max(2, int(0.02 * h)), (k, gap)
