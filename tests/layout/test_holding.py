"""Held things are drawn at the holder's hand, in contact: beside the body at hand height, or overhead; a thing under
a table is between its legs."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.layout import plan_layout
from app.layout.sampler import HAND_DEPTH


def _layout(text: str, seed: int = 0):
    return plan_layout(parse_description(text), seed=seed)


def _by_label(lay, label: str):
    return next(o for o in lay.objects if o.label == label)


@pytest.mark.parametrize(("text", "holder", "thing"), [
    ("A woman is holding a cup.", "woman", "cup"),
    ("A boy carries a backpack in the park.", "boy", "backpack"),
    ("A man holding a cell phone stands in front of a house.", "man", "cell phone"),
])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_held_thing_touches_the_holder_at_hand_height(text, holder, thing, seed):
    lay = _layout(text, seed)
    h, t = _by_label(lay, holder), _by_label(lay, thing)
    hx, hy, hw, hh = h.box
    tx, ty, tw, th = t.box
    gap = max(tx - (hx + hw), hx - (tx + tw))  # negative: the boxes overlap sideways
    assert gap <= 0.02, (h.box, t.box)
    assert abs((ty + th / 2) - (hy + HAND_DEPTH * hh)) <= 0.12 * hh, (h.box, t.box)
    assert all(r.satisfied for r in lay.relations)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_an_umbrella_is_held_up_over_the_head(seed):
    lay = _layout("A man holds an umbrella next to a car.", seed)
    man, umbrella = _by_label(lay, "man"), _by_label(lay, "umbrella")
    mx, my, mw, mh = man.box
    ux, uy, uw, uh = umbrella.box
    assert uy < my + 0.05 * mh  # its canopy over the head
    assert my + 0.3 * mh <= uy + uh <= my + 0.75 * mh  # its handle in the hand
    assert ux < mx + mw and ux + uw > mx  # over the man, not beside him
    assert all(r.satisfied for r in lay.relations)


def test_holding_reads_as_a_relation_of_the_held_thing():
    d = parse_description("A girl holds an umbrella and a boy holds a ball.")
    got = {(f.agent, f.relation.value, f.themes) for f in d.frames}
    assert ("umbrella_1", "above", ("girl_1",)) in got
    assert ("ball_1", "next_to", ("boy_1",)) in got


@pytest.mark.parametrize("text", ["A dog sleeps under the table.", "A cat is lying under a bench in the park."])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_under_a_table_is_between_its_legs_on_the_floor(text, seed):
    """The table stays on the floor (it has room beneath) and the thing under it stands on the same floor
    line, inside its width, not in front of it or with the table lifted over it."""
    from app.layout.ground import GROUND_SD, ground_band

    lay = _layout(text, seed)
    thing, shelter = lay.objects[0], lay.objects[1]
    top, _, bottom = ground_band(lay.context, shelter.label)
    sx, sy, sw, sh = shelter.box
    tx, ty, tw, th = thing.box
    assert top - 1e-6 <= sy + sh <= bottom + 1e-6  # the table stands on the ground
    # the dog on the same floor line, as the sampler settles a thing on a floor beneath (2 GROUND_SD): the clear
    # case of "under" keeps the dog's centre a quarter of the table's height below the table's, so a dog as tall
    # as the room beneath stands a little forward (0.0825 of the table's height: 0.05 in a larger scene)
    assert abs((ty + th) - (sy + sh)) <= 2 * GROUND_SD
    assert sx <= tx + tw / 2 <= sx + sw and th <= sh  # between the legs, and smaller
    assert all(r.satisfied for r in lay.relations)
