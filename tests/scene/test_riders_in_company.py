"""Riders, holders and sleepers among other things (issue 12, "interactions that need contact"): a rider's relations
to others are the rider-on-mount group's, so a rider beside a thing is drawn riding; riders side by side each ride
their own mount; several holders of a plural each hold one, an umbrella's canopy over the head; a sleeper holds
what it reads or hugs. Sentences of our own, three seeds each."""

from __future__ import annotations

import pytest

from app.language.model import Relation
from app.pipeline import Pipeline
from app.scene.seating import LYING, SEATED
from tests.scene.drawn_checks import keep_pictures, posed_on, sentence_stem

#: A rider beside, in front of or to a side of a third thing: (text, rider, mount).
BESIDE = [
    ("A girl on a bicycle next to a tree.", "girl_1", "bicycle_1"),
    ("A man riding a bike beside a dog.", "man_1", "bicycle_1"),
    ("A woman on a horse next to a fence.", "woman_1", "horse_1"),
    ("A boy riding a motorcycle to the left of a car.", "boy_1", "motorcycle_1"),
    ("A cat sits beside a boy on a bicycle.", "boy_1", "bicycle_1"),
]
#: Riders side by side: (text, [(rider, mount)]).
SIDE_BY_SIDE = [
    ("A woman on a bike next to a man on a bike.", [("woman_1", "bicycle_1"), ("man_1", "bicycle_2")]),
    ("A boy riding a horse beside a girl riding a horse.", [("boy_1", "horse_1"), ("girl_1", "horse_2")]),
]
ALL = [t for t, _, _ in BESIDE] + [t for t, _ in SIDE_BY_SIDE]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _relations(state) -> dict[tuple[str, str, str], bool]:
    return {(c.agent, c.relation, c.themes[0]): c.satisfied for c in state.layout.relations}


@pytest.mark.parametrize(("text", "rider", "mount"), BESIDE)
@pytest.mark.parametrize("seed", range(3))
def test_a_rider_beside_a_thing_is_drawn_riding(pipeline: Pipeline, text: str, rider: str, mount: str,
                                                seed: int) -> None:
    state = pipeline.create(text, seed)
    keep_pictures("riders", sentence_stem(ALL, text, seed), state.scene)
    assert posed_on(pipeline, state, rider, mount, SEATED)
    # and what the text says of the rider and the third thing holds, as the report says
    assert all(_relations(state).values()), state.layout.relations


@pytest.mark.parametrize(("text", "pairs"), SIDE_BY_SIDE)
@pytest.mark.parametrize("seed", range(3))
def test_riders_side_by_side_each_ride_their_own_mount(pipeline: Pipeline, text: str,
                                                       pairs: list[tuple[str, str]], seed: int) -> None:
    state = pipeline.create(text, seed)
    keep_pictures("riders", sentence_stem(ALL, text, seed), state.scene)
    for rider, mount in pairs:
        assert posed_on(pipeline, state, rider, mount, SEATED), (rider, mount)
    assert all(_relations(state).values()), state.layout.relations


HOLDERS = [
    ("Two girls with umbrellas.", ["girl_1", "girl_2"], "umbrella"),
    ("A woman and a man holding umbrellas.", ["woman_1", "man_1"], "umbrella"),
    ("Three men holding cups.", ["man_1", "man_2", "man_3"], "cup"),
    ("Two children holding books.", ["child_1", "child_2"], "book"),
]


@pytest.mark.parametrize(("text", "holders", "thing"), HOLDERS)
@pytest.mark.parametrize("seed", range(3))
def test_several_holders_each_hold_one(pipeline: Pipeline, text: str, holders: list[str], thing: str,
                                       seed: int) -> None:
    state = pipeline.create(text, seed)
    keep_pictures("holders", sentence_stem([t for t, _, _ in HOLDERS], text, seed), state.scene)
    held = [c for c in state.layout.relations if c.agent.startswith(thing)]
    assert sorted(c.themes[0] for c in held) == sorted(holders), held
    assert all(c.satisfied for c in held), held  # in the hand (touching, judged on the drawing), or held up
    for c in held:
        if Relation(c.relation) == Relation.ABOVE:
            # held up: the canopy over the head, clear of the face, and no picture of an umbrella on the ground
            tx, ty, tw, th = state.scene.instance(c.agent).box_px
            hx, hy, hw, hh = state.scene.instance(c.themes[0]).box_px
            assert ty + 0.3 * th <= hy, (c.agent, (tx, ty, tw, th), (hx, hy, hw, hh))
            assert "ground" not in pipeline.generator.library.assets[
                state.scene.instance(c.agent).asset.asset_id].tags


SLEEPERS = [
    ("A woman lying on a sofa reading a book.", "woman_1", "sofa_1", "book_1"),
    ("A boy sleeping on a bed with a teddy bear.", "boy_1", "bed_1", "teddy_bear_1"),
    ("A man lying on a bed holding a cup.", "man_1", "bed_1", "cup_1"),
]


@pytest.mark.parametrize(("text", "person", "bed", "thing"), SLEEPERS)
@pytest.mark.parametrize("seed", range(3))
def test_a_sleeper_holds_what_it_reads_or_hugs(pipeline: Pipeline, text: str, person: str, bed: str, thing: str,
                                              seed: int) -> None:
    state = pipeline.create(text, seed)
    keep_pictures("holders", sentence_stem([t for t, *_ in SLEEPERS], text, seed, "lying_"), state.scene)
    assert posed_on(pipeline, state, person, bed, LYING)
    held = [c for c in state.layout.relations if c.agent == thing]
    assert [(c.relation, c.themes[0]) for c in held] == [("next_to", person)], held
    assert held[0].satisfied, held  # touching the sleeper as drawn


#: Riders and sitters holding an umbrella up: seated lower than they stand, under the canopy.
UNDER_UMBRELLAS = [
    ("A girl riding a bicycle holding an umbrella.", "girl_1", "bicycle_1"),
    ("A woman on a horse with an umbrella.", "woman_1", "horse_1"),
    ("A boy sitting on a bench holding an umbrella.", "boy_1", "bench_1"),
]


@pytest.mark.parametrize(("text", "rider", "mount"), UNDER_UMBRELLAS)
@pytest.mark.parametrize("seed", range(3))
def test_a_rider_holding_an_umbrella_up_is_drawn_riding(pipeline: Pipeline, text: str, rider: str, mount: str,
                                                        seed: int) -> None:
    state = pipeline.create(text, seed)
    keep_pictures("riders", sentence_stem([t for t, *_ in UNDER_UMBRELLAS], text, seed, "umbrella_"), state.scene)
    assert posed_on(pipeline, state, rider, mount, SEATED)
    assert all(_relations(state).values()), state.layout.relations
