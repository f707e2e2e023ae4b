"""Noun phrases the parse splits or joins wrongly, and relations that name the wrong thing: possessors, quoted
words, two-word adjectives, materials, contents of containers, "with X on it", things held against a body."""

from __future__ import annotations

import pytest

from app.language import parse_description


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


def relations(text: str) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames]


@pytest.mark.parametrize(("text", "want"), [
    ("A cup stands on the woman's desk.", [("cup_1", "on", ("desk_1",))]),
    ("A kitten sleeps next to somebody's shoe box.", [("cat_1", "next_to", ("box_1",))]),
    ("A parrot sits on the boy's shoulder.", [("bird_1", "on", ("boy_1",))]),  # a body part: on the boy
])
def test_the_theme_is_the_thing_possessed_not_its_owner(text, want):
    assert relations(text) == want


@pytest.mark.parametrize(("text", "want", "written"), [
    ('A magazine, "Cats and Dogs Weekly", lies on a chair.', ["magazine", "chair"], "Cats and Dogs Weekly"),
    ('A sign saying "bus" stands by a tree.', ["sign", "tree"], "bus"),
    ("A road sign that reads Elm Street Park is next to a car.", ["sign", "car"], "Elm Street Park"),
])
def test_quoted_and_written_words_are_no_things(text, want, written):
    assert labels(text) == want
    assert {n.word: n.why for n in parse_description(text).not_drawn}[written] == (
        "words written or quoted, not a thing to draw")


def test_a_quoted_noun_after_an_article_is_still_the_thing():
    assert labels('A "cat" sleeps on a bed.') == ["cat", "bed"]


@pytest.mark.parametrize(("text", "want", "prop"), [
    ("A worn out sofa next to a beat up chair.", [("sofa_1", "next_to", ("chair_1",))], "worn out"),
    ("A burnt out car is parked behind a bus.", [("car_1", "behind", ("bus_1",))], "burnt out"),
])
def test_two_word_adjectives_modify_their_noun(text, want, prop):
    assert relations(text) == want
    assert prop in parse_description(text).entities[0].properties


@pytest.mark.parametrize(("text", "want"), [
    ("A cat naps beside a wooden box and a plastic bucket.", ["cat", "box", "bucket"]),
    ("A stone bench under a tree.", ["bench", "tree"]),
    ("A metal-legged table with a vase on it.", ["table", "vase"]),
])
def test_a_material_before_a_noun_is_its_property(text, want):
    assert labels(text) == want
    assert parse_description(text).not_drawn == ()


@pytest.mark.parametrize(("text", "want"), [
    ("A jar of honey next to a loaf of bread.", ["jar", "bread"]),
    ("A gallon of orange juice in a fridge.", ["bottle", "refrigerator"]),  # a gallon comes in a jug
    ("A bottle of lemonade and a box of crackers.", ["bottle", "box", "cracker", "cracker"]),  # plural: things
])
def test_a_container_of_an_unknown_mass_is_one_container(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A bench by a fence with a cat on it.", [("bench_1", "next_to", ("fence_1",)), ("cat_1", "on", ("fence_1",))]),
    ("A truck with a bicycle on top of it.", [("bicycle_1", "on", ("truck_1",))]),
])
def test_with_x_on_it_puts_x_on_the_thing_with_it(text, want):
    assert relations(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A dog holding a ball in its mouth.", [("ball_1", "in", ("dog_1",))]),
    ("A man carrying a boy on his back.", [("boy_1", "on", ("man_1",))]),
])
def test_a_thing_held_against_the_body_is_placed_on_the_holder(text, want):
    assert relations(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A sink with a sink faucet.", ["sink"]),  # the part of a thing said before is that thing
    ("A bathtub and a shower head.", ["bathtub", "shower"]),  # a part names its whole, known or not
    ("A laptop next to a Dell keyboard.", ["laptop", "keyboard"]),  # a thing of its own keeps its name
])
def test_a_part_names_its_whole(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Two girls ride two ponies.", [("girl_1", "on", ("horse_1",)), ("girl_2", "on", ("horse_2",))]),
    ("Three cats sleep in two baskets.",
     [("cat_1", "in", ("basket_1",)), ("cat_2", "in", ("basket_2",)), ("cat_3", "in", ("basket_1",))]),
])
def test_many_on_many_is_each_on_one(text, want):
    assert relations(text) == want


def test_many_next_to_many_pairs_each_with_one():
    # each dog beside a cat of its own: every dog beside every cat cannot be drawn in one row
    assert sorted(relations("Two dogs next to two cats.")) == [("dog_1", "next_to", ("cat_1",)),
                                                                 ("dog_2", "next_to", ("cat_2",))]


@pytest.mark.parametrize("text", ["A woman in sunglasses next to a car.", "A boy in a red hat next to a car."])
def test_in_a_worn_thing_is_wearing_it(text):
    assert [r for r in relations(text) if r[1] == "in"] == []


def test_a_multiword_setting_is_not_split():
    d = parse_description("A van waits in a parking lot next to a bus.")
    assert d.context == "road" and "parking" not in [e.label for e in d.entities]


def test_a_stray_bracket_does_not_hide_the_theme():
    assert relations("A cat sleeps on a [blanket.") == [("cat_1", "on", ("blanket_1",))]


@pytest.mark.parametrize(("text", "want"), [
    ("A cup tea next to a book.", ["cup", "book"]),  # "of" left out
    ("A glass water on a table.", ["wine glass", "table"]),
])
def test_a_container_before_its_contents_is_the_container(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Two goats in a grassy area near a fence.", ["goat", "goat", "fence"]),  # "grassy" is no noun
    ("A blurry photograph of a dog.", ["dog"]),
    ("A brass statue of a horse.", ["horse"]),
    ("A boy in a plaid shirt eating a cake.", ["boy", "cake"]),
    ("A cowboy from the old west stands near a horse.", ["man", "horse"]),
    ("A goat climbs a cliff near a tree.", ["goat", "tree"]),  # landforms are the backdrop
])
def test_words_that_describe_or_surround_a_thing_are_not_things(text, want):
    assert labels(text) == want


def test_a_compound_before_a_participle_stays_with_its_noun():
    assert labels("Three horse figurines standing on a shelf.") == ["horse", "horse", "horse", "shelf"]
