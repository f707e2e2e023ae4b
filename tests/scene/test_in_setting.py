"""What the text says an object does in its setting, drawn (app.scene.in_setting): a person or a land animal
swimming, floating or wading is drawn partly under water, its picture clipped at the waterline in the sea band; a
bird on the water and a boat are drawn whole on it; a person lying on the ground, the grass, the sand or the floor
is drawn with the lying picture on the ground; what else the text says still holds; the negatives stay as they
were drawn; edits keep it so."""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.layout.kinds import GROUND_BANDS, WATER_BAND
from app.pipeline import Pipeline
from app.scene.boxes import layout_box
from app.scene.in_setting import ANIMAL_SEEN, LYING_LENGTHS, LYING_RAISE_PX, WADING_SEEN, seen_share
from app.scene.occupants import SEEN_SHARE
from app.scene.seating import LYING, hip_of

SWIMMERS = [
    "A man swimming in the ocean",
    "A dog swimming in a river",
    "A woman floating in the sea.",
    "a boy wading in the sea",
    "A man and a dog are swimming in the lake.",
]
AFLOAT = ["Two ducks swimming in a pond", "A swan floating on the water", "a boat on the water"]
LYING_DOWN = ["a girl lying in the grass", "a man laying on the ground", "a woman lying on the beach",
              "A boy sleeping on the floor."]
ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts" / "in_setting"


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _save(state, text: str, seed: int) -> None:
    if os.environ.get("SKETCHBOT_TEST_ARTIFACTS") == "1":
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        stem = f"{re.sub(r'[^a-z]+', '-', text.lower()).strip('-')}_s{seed}"
        Image.fromarray(state.scene.preview).save(ARTIFACTS / f"{stem}_preview.png")


def _asset(pipeline: Pipeline, state, oid: str):
    return pipeline.generator.library.assets.get(state.scene.instance(oid).asset.asset_id)


def test_the_share_above_the_water() -> None:
    assert seen_share("man", "swimming") == SEEN_SHARE and seen_share("dog", "floating") == ANIMAL_SEEN
    assert seen_share("boy", "wading") == WADING_SEEN
    assert seen_share("duck", "swimming") is None and seen_share("boat", "floating") is None
    assert seen_share("man", "lying") is None and seen_share("man", None) is None


@pytest.mark.parametrize("text", SWIMMERS)
@pytest.mark.parametrize("seed", range(3))
def test_a_swimmer_is_drawn_clipped_at_the_waterline(pipeline: Pipeline, text: str, seed: int) -> None:
    state = pipeline.create(text, seed=seed)
    _save(state, text, seed)
    scene, lay, d = state.scene, state.layout, state.description
    assert lay.context == "sea shore"
    swimmers = [e for e in d.entities if e.state is not None]
    assert swimmers, d.entities
    for e in swimmers:
        inst = scene.instance(e.id)
        clip = inst.clip_px
        assert clip is not None, (e.id, inst)
        x, y, w, h = inst.box_px
        line = clip[1] + clip[3]
        # the waterline in the sea band, at most at its line; the picture's top share above it, the rest under
        assert WATER_BAND[0] * scene.height - 1 <= line <= WATER_BAND[1] * scene.height + 1, (line, clip)
        assert clip[1] == y and clip[0] == x and clip[2] == w
        assert clip[3] == max(1, round(seen_share(e.label, e.state) * h))
        ys, _ = np.nonzero(scene.masks[e.id])
        assert len(ys) and ys.min() >= clip[1] and ys.max() < line  # nothing drawn under the water
        # what is seen is what the layout's box says, and it is seen
        assert lay.object(e.id).box == pytest.approx(layout_box(clip, scene.width, scene.height))
        assert scene.visible_share(e.id) >= 0.5, scene.visible_share(e.id)
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("text", AFLOAT)
@pytest.mark.parametrize("seed", range(3))
def test_a_bird_or_a_boat_is_drawn_whole_on_the_water(pipeline: Pipeline, text: str, seed: int) -> None:
    state = pipeline.create(text, seed=seed)
    _save(state, text, seed)
    assert state.layout.context == "sea shore"
    for o in state.layout.objects:
        assert state.scene.instance(o.id).clip_px is None
        assert WATER_BAND[0] - 1e-6 <= o.box[1] + o.box[3] <= WATER_BAND[2] + 1e-6, (o.id, o.box)


@pytest.mark.parametrize("text", LYING_DOWN)
@pytest.mark.parametrize("seed", range(3))
def test_a_person_lying_on_the_ground_is_drawn_lying_on_it(pipeline: Pipeline, text: str, seed: int) -> None:
    state = pipeline.create(text, seed=seed)
    _save(state, text, seed)
    scene, lay = state.scene, state.layout
    person = next(e for e in state.description.entities if e.state == "lying")
    planned = pipeline.plan(text, seed=seed)[1].object(person.id)
    asset = _asset(pipeline, state, person.id)
    assert asset is not None and asset.pose == LYING, scene.instance(person.id).asset.asset_id
    x, y, w, h = scene.instance(person.id).box_px
    assert w > 2.5 * h  # long and low
    drawn = next(x for x in pipeline.generator.drawn_of(scene) if x.instance.id == person.id)
    # the hip on the ground line at the standing foot, lowered only as far as the ground band's top needs
    hip_y = hip_of(drawn, asset)[1]
    foot = (planned.box[1] + planned.box[3]) * scene.height
    # (raised only where the body would not fit on the canvas below the foot: then it lies at the canvas bottom)
    assert hip_y >= foot - 2 or y + h >= scene.height - 2 - LYING_RAISE_PX
    top = GROUND_BANDS[lay.context][0] * scene.height
    assert y >= top - 2 or y + h >= scene.height - 2 or hip_y == pytest.approx(foot, abs=2)
    assert scene.visible_share(person.id) >= 0.5
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("seed", range(3))
def test_two_lying_on_the_sand_lie_beside_each_other_and_both_are_seen(pipeline: Pipeline, seed: int) -> None:
    """Each as long as it stood where there is room, shorter where there is not (LYING_LENGTHS), never one on the
    other."""
    state = pipeline.create("two people lying on the sand", seed=seed)
    people = [e.id for e in state.description.entities]
    assert len(people) == 2 and all(state.description.entity(p).state == "lying" for p in people)
    for p in people:
        assert _asset(pipeline, state, p).pose == LYING
        assert state.scene.visible_share(p) >= 0.5, (p, state.scene.visible_share(p))
        x, y, w, h = state.scene.instance(p).box_px
        stood = pipeline.plan("two people lying on the sand", seed=seed)[1].object(p).box[3] * state.scene.height
        asset = _asset(pipeline, state, p)
        assert min(LYING_LENGTHS) * stood * asset.box[2] / asset.stature - 2 <= w <= stood * asset.box[2] / (
            asset.stature) + 2


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("text", ["Three boys lying on the grass.", "Three girls lying in a meadow.",
                                  "Four people lying on the beach."])
def test_three_lying_side_by_side_all_lie_one_nearer_where_the_row_is_full(pipeline: Pipeline, text: str,
                                                                         seed: int) -> None:
    # standing side by side they left no room for three lying bodies, and the third stood up (LYING_ROWS)
    state = pipeline.create(text, seed=seed)
    lying = [e.id for e in state.description.entities if e.state == "lying"]
    assert len(lying) >= 3
    for p in lying:
        assert _asset(pipeline, state, p).pose == LYING, (p, state.scene.instance(p).asset.asset_id)
        assert state.scene.visible_share(p) >= 0.5, (p, state.scene.visible_share(p))
    assert all(r.satisfied for r in state.layout.relations), [r.to_dict() for r in state.layout.relations]


@pytest.mark.parametrize("seed", range(3))
def test_lying_is_left_when_it_would_break_what_else_is_said(pipeline: Pipeline, seed: int) -> None:
    state = pipeline.create("A girl sleeping on the floor next to a dog.", seed=seed)
    assert _asset(pipeline, state, "girl_1").pose in (None, LYING)
    assert all(r.satisfied for r in state.layout.relations), [r.to_dict() for r in state.layout.relations]
    assert state.scene.visible_share("dog_1") >= 0.5


def test_an_animal_with_no_lying_picture_lying_on_the_ground_keeps_its_picture(pipeline: Pipeline) -> None:
    # (the cat and the dog lie down: tests/scene/test_animals_lying.py)
    state = pipeline.create("a cow lying on the beach", seed=0)
    assert state.description.entity("cow_1").state == "lying"
    assert _asset(pipeline, state, "cow_1").pose is None


@pytest.mark.parametrize("seed", range(3))
def test_a_man_standing_by_a_lake_stands_on_the_shore(pipeline: Pipeline, seed: int) -> None:
    state = pipeline.create("a man standing by a lake", seed=seed)
    man = state.layout.object("man_1")
    assert state.scene.instance("man_1").clip_px is None and _asset(pipeline, state, "man_1").pose is None
    assert GROUND_BANDS["sea shore"][0] - 1e-6 <= man.box[1] + man.box[3]  # on the sand


def test_a_glass_of_water_stays_indoors_as_before(pipeline: Pipeline) -> None:
    state = pipeline.create("a glass of water on a table", seed=0)
    assert state.description.context is None and state.layout.context == "indoor"
    assert all(o.clip_px is None for o in state.scene.instances)
    assert all(e.state is None for e in state.description.entities)


@pytest.mark.parametrize("edit", ["make the man bigger", "replace the man"])
def test_after_an_edit_of_the_swimmer_it_is_in_the_water_again(pipeline: Pipeline, edit: str) -> None:
    state = pipeline.create("A man swimming in the ocean", seed=0)
    before = state.scene.instance("man_1").clip_px
    after = pipeline.edit(state, edit)
    clip = after.scene.instance("man_1").clip_px
    assert clip is not None and clip[1] + clip[3] == before[1] + before[3]  # the same waterline
    x, y, w, h = after.scene.instance("man_1").box_px
    assert clip[3] == max(1, round(SEEN_SHARE * h))
    assert after.scene.masks["man_1"].any()


def test_a_swimmer_moved_is_seen_whole(pipeline: Pipeline) -> None:
    state = pipeline.create("A man swimming in the ocean", seed=0)
    after = pipeline.edit(state, "move the man to the left")
    assert after.scene.instance("man_1").clip_px is None


def test_one_lying_on_the_grass_still_lies_after_another_object_is_edited(pipeline: Pipeline) -> None:
    state = pipeline.create("A girl lying in the grass. A tree.", seed=0)
    assert _asset(pipeline, state, "girl_1").pose == LYING
    after = pipeline.edit(state, "make the tree bigger")
    assert _asset(pipeline, after, "girl_1").pose == LYING
    moved = pipeline.edit(state, "move the girl to the left")
    # pushed sideways, she lies where she is put, as one pushed along a bed does (app.scene.editing)
    assert _asset(pipeline, moved, "girl_1").pose == LYING
    assert moved.scene.instance("girl_1").box_px[0] < state.scene.instance("girl_1").box_px[0]
