"""What a holder holds up over its head is drawn over the head, not over the face (visual audit, round 3: balloons
and kites keep their sky size and were not counted in the stack, so a girl 0.9 of the canvas tall left her balloon
no room, and it was drawn over her face)."""

from __future__ import annotations

import pytest

from app.layout.kinds import overhead_rise
from app.pipeline import Pipeline

HELD_UP = [
    ("a boy holding a balloon", "balloon_1", "boy_1"),
    ("a woman holds a kite", "kite_1", "woman_1"),
    ("two boys holding kites", "kite_1", "boy_1"),
    ("two boys holding kites", "kite_2", "boy_2"),
    ("a man on a bicycle holding a balloon", "balloon_1", "man_1"),
    ("a child holding a balloon next to a dog", "balloon_1", "child_1"),
    ("a woman riding a camel holding an umbrella", "umbrella_1", "woman_1"),
    ("an old man holding an umbrella", "umbrella_1", "man_1"),
]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(("text", "held", "holder"), HELD_UP)
@pytest.mark.parametrize("seed", range(3))
def test_a_thing_held_up_rises_over_the_head(pipeline: Pipeline, text: str, held: str, holder: str,
                                             seed: int) -> None:
    _, lay = pipeline.plan(text, seed)
    hx, hy, hw, hh = lay.object(held).box
    px, py, pw, ph = lay.object(holder).box
    label = lay.object(held).label
    # over the holder (its middle over the holder's box) ...
    assert px <= hx + hw / 2 <= px + pw, (text, seed, lay.object(held).box, lay.object(holder).box)
    # ... and risen over the head by its share (a balloon, a kite wholly; an umbrella its canopy), within a little
    risen = py - hy
    assert risen >= (overhead_rise(label) - 0.15) * hh, (text, seed, risen, hh)


def test_the_holder_leaves_room_for_what_it_holds_up(pipeline: Pipeline) -> None:
    # a balloon at its sky size (0.3 of the canvas) over a girl at the full height of the canvas cannot fit: the two
    # shrink together, the balloon stays smaller than its holder
    _, lay = pipeline.plan("a little girl holding a balloon", 0)
    balloon, girl = lay.object("balloon_1").box, lay.object("girl_1").box
    assert balloon[1] >= 0.0 and girl[1] - balloon[1] >= 0.9 * balloon[3]
    assert balloon[3] < 0.5 * girl[3]
