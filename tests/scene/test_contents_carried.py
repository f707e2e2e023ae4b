"""What is in a container goes with it when the container is rested on its support (Generator.rest_on_supports):
"a bucket of fish on a boat" lowered the bucket from the top of the sail onto the deck and left the fish at the top
of the sail, "a bowl of oranges on a boat" the oranges (visual audit round 6). Sentences of our own."""

from __future__ import annotations

import pytest

from app.pipeline import Pipeline


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize("seed", range(2))
@pytest.mark.parametrize(("text", "container", "contents"), [
    ("a bucket of fish on a boat", "bucket_1", ("fish_1",)),
    ("a bowl of oranges on a boat", "bowl_1", ("orange_1", "orange_2")),
    ("a basket of apples on a boat", "basket_1", ("apple_1", "apple_2")),
])
def test_contents_stay_in_their_rested_container(pipeline: Pipeline, text: str, container: str,
                                                  contents: tuple[str, ...], seed: int) -> None:
    state = pipeline.create(text, seed)
    cx, cy, cw, ch = state.scene.instance(container).box_px
    for thing in contents:
        x, y, w, h = state.scene.instance(thing).box_px
        assert cx <= x + w / 2 <= cx + cw, (thing, (x, y, w, h), (cx, cy, cw, ch))
        # its middle in the container's picture, or over its rim: not up in the sail
        assert cy - h / 2 <= y + h / 2 <= cy + ch, (thing, (x, y, w, h), (cx, cy, cw, ch))
    assert all(r.satisfied for r in state.layout.relations), state.layout.relations


def test_a_container_on_a_table_keeps_its_contents_as_before(pipeline: Pipeline) -> None:
    # a support with no recorded deck: nothing moves that did not (the rim step places them)
    state = pipeline.create("three oranges in a bowl on a table", 0)
    assert all(state.scene.instance(f"orange_{k}").clip_px is not None for k in (1, 2, 3))
