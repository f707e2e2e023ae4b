"""What is in an open container is drawn in it, over its rim, its lower part hidden inside (app.scene.containers):
the layout had put the things anywhere in the container's box, one over the bowl, one hanging under its foot, a cat
standing on the front of a basket. Sentences of our own."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from app.pipeline import Pipeline
from app.scene.containers import SUNK, rim_of, spread_middles

SENTENCES = [
    ("Two tennis balls in a bowl.", "bowl_1"),
    ("An apple in a bucket.", "bucket_1"),
    ("A kitten in a wicker basket.", "basket_1"),
    ("Three pears in the sink.", "sink_1"),
    ("Four eggs lie in a wheelbarrow.", "wheelbarrow_1"),
]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize("seed", range(2))
@pytest.mark.parametrize(("text", "container"), SENTENCES)
def test_things_in_an_open_container_show_over_its_rim(pipeline: Pipeline, text: str, container: str,
                                                       seed: int) -> None:
    state = pipeline.create(text, seed)
    scene, g = state.scene, pipeline.generator
    drawn = {d.instance.id: d for d in g.drawn_of(scene)}
    rim = rim_of(drawn[container], g.silhouette(drawn[container]))
    assert rim is not None
    row, x0, x1 = rim
    inside = [r.agent for r in state.layout.relations if r.relation == "in" and r.themes == (container,)]
    assert inside
    middles = []
    for thing in inside:
        inst = scene.instance(thing)
        x, y, w, h = inst.box_px
        assert inst.clip_px == (x, y, w, row - y), (thing, inst.clip_px, row)  # cut off at the rim
        assert abs((y + h - row) - SUNK * h) <= 1  # its lower part inside
        assert x0 <= x + w / 2 <= x1
        assert scene.visible_share(thing) >= 0.5, (thing, scene.visible_share(thing))  # and recognisable
        middles.append(x + w / 2)
    assert len(set(np.round(middles))) == len(middles)  # side by side, not one over another
    assert all(r.satisfied for r in state.layout.relations), state.layout.relations


def test_a_thing_moved_out_of_its_container_is_seen_whole(pipeline: Pipeline) -> None:
    state = pipeline.create("An apple in a bucket.", 0)
    assert state.scene.instance("apple_1").clip_px is not None
    moved = pipeline.edit(state, "move the apple to the left")
    assert moved.scene.instance("apple_1").clip_px is None


def test_things_stay_in_a_container_that_is_moved(pipeline: Pipeline) -> None:
    state = pipeline.create("Two tennis balls in a bowl.", 0)
    moved = pipeline.edit(state, "move the bowl to the right")
    g = pipeline.generator
    bowl = next(d for d in g.drawn_of(moved.scene) if d.instance.id == "bowl_1")
    row, x0, x1 = rim_of(bowl, g.silhouette(bowl))
    for thing in ("tennis_ball_1", "tennis_ball_2"):
        inst = moved.scene.instance(thing)
        x, y, w, h = inst.box_px
        assert inst.clip_px is not None and inst.clip_px[1] + inst.clip_px[3] == row
        assert x0 <= x + w / 2 <= x1


def test_the_rim_is_the_body_s_not_a_spoon_laid_over_it() -> None:
    sil = np.zeros((100, 80), dtype=bool)
    sil[10:14, 5:75] = True  # a spoon's handle across, apart from the bowl
    sil[40:90, 10:70] = True  # the bowl's body
    sil[20:40, 36:44] = True  # a handle joined to it (a basket's): narrower, not the rim either
    bowl = SimpleNamespace(instance=SimpleNamespace(box_px=(100, 200, 80, 100)))  # drawn at (100, 200)
    assert rim_of(bowl, sil) == (240, 110, 170)  # type: ignore[arg-type]


def test_spread_middles_keeps_the_order_inside_the_span() -> None:
    mids = spread_middles(0.0, 100.0, [20.0, 20.0, 20.0])
    assert mids == sorted(mids) and mids[0] >= 10.0 and mids[-1] <= 90.0
    assert spread_middles(0.0, 10.0, [40.0]) == [5.0]  # wider than the span: at its middle
