"""Relation phrasings people write that the table did not know, and two-word names that a verb only looks like.
Own sentences, each phrasing between two objects."""

from __future__ import annotations

import pytest

from app.language import parse_description


def relations(text: str) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames]


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


@pytest.mark.parametrize(
    ("phrase", "want"),
    [
        ("on the left-hand side of", "left_of"),  # the hyphen is a token of its own
        ("on the right-hand side of", "right_of"),
        ("left to", "left_of"),  # "the lamp is left to the bed"
        ("right to", "right_of"),
        ("further to the left than", "left_of"),
        ("farther right than", "right_of"),
        ("ahead of", "in_front_of"),
        ("in front", "in_front_of"),  # "of" left out: not "in" the other
        ("beyond", "behind"),
        ("at the foot of", "next_to"),
        ("among", "near"),
        ("in the shade of", "near"),  # not inside what casts the shade
    ],
)
def test_a_phrasing_names_its_relation(phrase, want):
    assert relations(f"a lamp {phrase} a bed") == [("lamp_1", want, ("bed_1",))]


def test_in_front_of_still_wins_over_in_front():
    assert relations("a goat stands in front of a barn door") == [("goat_1", "in_front_of", ("door_1",))]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A van parked near a lamp.", ["van", "lamp"]),  # "van parked" ... and "a car parked" is no "car park"
        ("A car parked beside a bench.", ["car", "bench"]),
        ("A bus stopped next to a tree.", ["bus", "tree"]),  # no "bus stop"
        ("Two teddy bears sit on a bed.", ["teddy bear", "teddy bear", "bed"]),  # a plural's lemma still joins
    ],
)
def test_a_verb_after_a_noun_does_not_make_a_two_word_name(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a bathtub full of rubber ducks", "in"),
        ("a suitcase stuffed with books", "in"),
        ("a van packed with boxes", "in"),
    ],
)
def test_full_of_puts_the_things_inside(text, want):
    frames = parse_description(text).frames
    assert frames and all(f.relation.value == want for f in frames)
    assert all(f.themes == (parse_description(text).entities[0].id,) for f in frames)


@pytest.mark.parametrize(
    ("text", "want", "likeness"),
    [
        ("a pillow shaped like a banana on a bed", ["pillow", "bed"], "banana"),
        ("a cloud that looks like a sheep above a house", ["cloud", "house"], "sheep"),
        ("a girl dressed as a cat beside a tree", ["girl", "tree"], "cat"),
        ("a rock resembling an elephant", ["rock"], "elephant"),
        ("a birthday cake shaped like a teddy bear", ["cake"], "teddy bear"),
    ],
)
def test_what_a_thing_looks_like_is_no_second_thing(text, want, likeness):
    desc = parse_description(text)
    assert [e.label for e in desc.entities] == want
    assert any(n.why == "what a thing looks like, not a second thing" for n in desc.not_drawn)


def test_like_alone_is_no_likeness():
    assert labels("a dog that likes a cat") == ["dog", "cat"]


def test_on_either_side_of_is_beside_not_on():
    assert relations("a goat and a sheep on either side of a bench") == [
        ("goat_1", "next_to", ("bench_1",)),
        ("sheep_1", "next_to", ("bench_1",)),
    ]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("an owl perched on the handlebars of a scooter", ["owl", "scooter"]),  # the part of a thing is the thing
        ("a frog on the headlight of a truck", ["frog", "truck"]),
        ("a parrot on a tree limb", ["bird", "tree"]),
    ],
)
def test_a_vehicle_or_tree_part_names_its_whole(text, want):
    assert labels(text) == want


def test_on_right_after_in_a_container_places_the_container():
    assert relations("a puppy in a basket on a sofa") == [
        ("dog_1", "in", ("basket_1",)),
        ("basket_1", "on", ("sofa_1",)),
    ]
    assert ("box_1", "on", ("shelf_1",)) in relations("a hamster inside a box on a shelf")


def test_in_something_that_holds_nothing_keeps_the_agent():
    # a bed is no container: the bear is in the bed (lying on it, as it is drawn) and under the blanket
    assert relations("a teddy bear in a bed under a quilt") == [
        ("teddy_bear_1", "on", ("bed_1",)),
        ("teddy_bear_1", "under", ("quilt_1",)),
    ]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # where he is (and the cake he eats is at hand, on the table: app.language.in_hand.used_at_table)
        ("a boy eating cake at a table", [("boy_1", "next_to", ("table_1",)), ("boy_1", "next_to", ("cake_1",)),
                                          ("cake_1", "on", ("table_1",))]),
        ("a woman standing at the sink", [("woman_1", "next_to", ("sink_1",))]),
        ("a puppy barking at a goat", []),  # where it barks, not where it is
        ("a child throws a ball at a dog", []),
    ],
)
def test_at_is_where_unless_aimed(text, want):
    assert relations(text) == want


def test_an_aimed_at_theme_keeps_its_own_relation():
    assert relations("a cat staring at a bird on a fence") == [("bird_1", "on", ("fence_1",))]
