"""An "on" phrase hung on the thing something hovers above: that thing stands on the support, the hovering one
on nothing ("balloons over a cake on a table"). Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description
from tests.language.library_labels import PICTURED


def relations(text: str) -> set[tuple[str, str, tuple[str, ...]]]:
    return {(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames}


@pytest.mark.parametrize(
    ("text", "on", "above"),
    [
        ("A paper lantern hangs above a vase on a shelf.", ("vase_1", "on", ("shelf_1",)),
         ("lantern_1", "above", ("vase_1",))),
        ("Two balloons float over a teapot on a table.", ("teapot_1", "on", ("table_1",)),
         ("balloon_1", "above", ("teapot_1",))),
    ],
)
def test_the_thing_below_stands_on_the_support(text, on, above):
    got = relations(text)
    assert on in got and above in got
    assert not any(a == above[0] and r == "on" for a, r, _ in got)  # what hovers is on nothing


def test_a_support_of_the_agent_itself_stays():
    got = relations("A cat on a sofa sits above a rug.")
    assert ("cat_1", "on", ("sofa_1",)) in got


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # beside a setting (not drawn) with something on it: beside that thing
        ("A dog sits next to a road with a parked van.", ("dog_1", "next_to", ("van_1",))),
        ("A fire hydrant beside a street with a taxi driving along it.", ("fire_hydrant_1", "next_to", ("taxi_1",))),
        ("A heron stands next to a pond with a rowing boat.", ("bird_1", "next_to", ("boat_1",))),
    ],
)
def test_beside_a_setting_is_beside_what_it_holds(text, want):
    assert want in relations(text)



@pytest.mark.parametrize(
    ("text", "want", "not_want"),
    [
        # a place right after what is seen says where that is, not where the one who sees is
        ("A dog watches a hamster in a cage.", ("hamster_1", "in", ("cage_1",)), ("dog_1", "in", ("cage_1",))),
        ("A girl photographs a duck on a rock.", ("duck_1", "on", ("rock_1",)), ("girl_1", "on", ("rock_1",))),
    ],
)
def test_a_place_after_what_is_seen_is_its_place(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got


@pytest.mark.parametrize(
    ("text", "labels"),
    [
        # the verb after a subject the library pictures, though the lexicon's fixed list lacks it
        ("A turtle and a crab crawl along the sand.", ["turtle", "crab"]),
        ("A donkey and a goat graze near a fence.", ["donkey", "goat", "fence"]),
    ],
)
def test_a_verb_after_a_pictured_subject_is_a_verb(text, labels):
    assert [e.label for e in parse_description(text, pictured=PICTURED).entities] == labels


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a two-word adjective between a noun and the noun it modifies: one thing ("upside down", "run down")
        ("A fork lies next to a dish holding an apple upside down cake.", ("fork_1", "next_to", ("cake_1",))),
        # beside a small holder is beside the one thing it holds
        ("A candle stands next to a vase with a tulip in it.", ("candle_1", "next_to", ("tulip_1",))),
    ],
)
def test_beside_a_holder_is_beside_what_it_holds(text, want):
    assert want in relations(text)


def test_an_upside_down_thing_is_one_thing():
    d = parse_description("A pear upside down tart sits on a plate.", pictured=PICTURED)
    assert [e.label for e in d.entities] == ["tart", "plate"]  # the pear names the tart's kind


@pytest.mark.parametrize(("text", "label"), [("A dog naps in the kitchen.", "dog"), ("A mare grazes.", "horse"),
                                             ("A cat watches a program on a tv.", "cat")])
def test_a_room_or_a_long_word_is_no_compound_of_an_animal_word(text, label):
    labels = [e.label for e in parse_description(text, pictured=PICTURED).entities]
    assert labels[0] == label and "chicken" not in labels and "sheep" not in labels
