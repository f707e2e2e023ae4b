"""A person or an animal in a vehicle is drawn seen through its window (app.scene.occupants): what is seen of it is
inside one window of the vehicle's picture, over the vehicle, the driver at the front; the layout as drawn says so;
edits keep it so, and one moved out of the vehicle is seen whole."""

from __future__ import annotations

import numpy as np
import pytest

from app.language import parse_description
from app.layout import plan_layout
from app.pipeline import Pipeline
from app.scene import SceneGenerator
from app.scene.compose import clipped
from app.scene.occupants import windows_px
from app.scene.render import Cutout
from tests.scene.drawn_checks import keep_pictures, sentence_stem

SENTENCES = [
    "A man driving a car.",
    "A woman sits in a taxi.",
    "A dog in a red car.",
    "Two people on a bus.",
    "A driver in his truck on the road.",
    "A boy on a tram.",
    "A bus carrying two women.",  # carried by a vehicle: in it, not held in a hand
]


def _occupants(d) -> list[tuple[str, str]]:
    return [(f.agent, f.themes[0]) for f in d.frames if f.relation.value == "in"]


@pytest.mark.parametrize("text", SENTENCES)
@pytest.mark.parametrize("seed", range(3))
def test_an_occupant_is_seen_through_a_window(generator: SceneGenerator, text: str, seed: int) -> None:
    d = parse_description(text)
    pairs = _occupants(d)
    assert pairs, d.frames
    scene, lay = generator.generate_with_layout(plan_layout(d, seed=seed), d, seed=seed)
    keep_pictures("occupants", sentence_stem(SENTENCES, text, seed), scene)
    drawn = {x.instance.id: x for x in generator.drawn_of(scene)}
    for who, vehicle in pairs:
        windows = windows_px(drawn[vehicle], generator.library_asset(drawn[vehicle]))
        clip = scene.instance(who).clip_px
        assert clip is not None, (who, scene.instance(who))
        assert any(w[0] <= clip[0] and w[1] <= clip[1] and clip[0] + clip[2] <= w[0] + w[2]
                   and clip[1] + clip[3] <= w[1] + w[3] for w in windows), (clip, windows)
        ys, xs = np.nonzero(scene.masks[who])
        assert len(xs) > 0  # seen
        assert clip[0] <= xs.min() and xs.max() < clip[0] + clip[2] and clip[1] <= ys.min()
        assert ys.max() < clip[1] + clip[3]  # and only in the glass
        assert scene.instance(who).z > scene.instance(vehicle).z
        box = lay.object(who).box
        assert box[0] * generator.width == pytest.approx(clip[0], abs=1)  # the layout says what is seen
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]


@pytest.mark.parametrize("seed", range(3))
def test_the_driver_sits_at_the_front(generator: SceneGenerator, seed: int) -> None:
    d = parse_description("A man driving a bus.")
    scene = generator.generate(plan_layout(d, seed=seed), d, seed=seed)
    drawn = {x.instance.id: x for x in generator.drawn_of(scene)}
    bus = scene.instance("bus_1")
    windows = windows_px(drawn["bus_1"], generator.library_asset(drawn["bus_1"]))
    clip = scene.instance("man_1").clip_px
    if bus.facing == "left":
        assert clip[0] < windows[0][0] + windows[0][2]
    elif bus.facing == "right":
        assert clip[0] + clip[2] > windows[-1][0]
    assert scene.instance("man_1").facing in (bus.facing, None)


def test_a_clipped_cutout_keeps_only_the_clip() -> None:
    colour = np.full((10, 20, 4), 255, np.uint8)
    line = np.full((10, 20), 200, np.uint8)
    cut = Cutout(colour=colour, line=line)
    out = clipped(cut, (100, 50, 20, 10), False, (105, 52, 4, 3))
    assert out.colour[..., 3].sum() == 255 * 12 and out.colour[2:5, 5:9, 3].all()
    assert (out.line > 0).sum() == 12
    mirrored = clipped(cut, (100, 50, 20, 10), True, (105, 52, 4, 3))  # picture column 19 - j is drawn at 100 + j
    assert mirrored.colour[2:5, 11:15, 3].all() and mirrored.colour[..., 3].sum() == 255 * 12
    assert cut.colour[..., 3].all()  # the cached cut-out is not changed


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize("edit", ["make the car bigger", "move the car to the left", "replace the car"])
def test_after_an_edit_of_the_vehicle_the_occupant_is_in_its_window_again(pipeline: Pipeline, edit: str) -> None:
    state = pipeline.create("A woman driving a car.", seed=0)
    after = pipeline.edit(state, edit)
    g = pipeline.generator
    drawn = {x.instance.id: x for x in g.drawn_of(after.scene)}
    windows = windows_px(drawn["car_1"], g.library_asset(drawn["car_1"]))
    clip = after.scene.instance("woman_1").clip_px
    assert clip is not None and any(w[0] <= clip[0] and clip[0] + clip[2] <= w[0] + w[2] for w in windows)
    assert after.scene.masks["woman_1"].any()


def test_an_occupant_moved_out_is_seen_whole(pipeline: Pipeline) -> None:
    state = pipeline.create("A dog in a car.", seed=0)
    assert state.scene.instance("dog_1").clip_px is not None
    after = pipeline.edit(state, "move the dog to the right")
    assert after.scene.instance("dog_1").clip_px is None
