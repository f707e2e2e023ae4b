"""Readings of the ninth round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category): a number before a unit of measure, a measure with
no body part in it, what is competed for or kept, a thing "with" another that the text says is in the air, talking
"on" a seat, and a one-word picture spelt as two words. Own sentences, each read wrongly before; parsed with the
library's labels, as the pipeline parses them."""

from __future__ import annotations

from collections import Counter
from functools import partial

import pytest

from app.language import parse_description
from tests.language import readings
from tests.language.library_labels import PICTURED

counts = partial(readings.counts, pictured=PICTURED)
relations = partial(readings.relations, pictured=PICTURED)
not_drawn = partial(readings.not_drawn, pictured=PICTURED)
holding = partial(readings.held, pictured=PICTURED)


@pytest.mark.parametrize(("text", "want"), [
    # a number before a unit of measure measures the one thing: it counts the units, not the things
    ("A six foot tall man next to a car.", {"man": 1, "car": 1}),
    ("A two gallon bucket on a table.", {"bucket": 1, "table": 1}),
    ("A three foot long snake on a rock.", {"snake": 1, "rock": 1}),
    ("A woman holding a 12 ounce bottle.", {"woman": 1, "bottle": 1}),
])
def test_a_number_before_a_unit_measures_one_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # the same numbers before a noun modifier that is no unit still count the things
    ("Two dog beds on a floor.", {"bed": 2}),
    ("Three tennis balls next to a racket.", {"tennis ball": 3, "tennis racket": 1}),
])
def test_a_number_before_a_modifier_that_is_no_unit_still_counts(text, want):
    assert +counts(text) & Counter(want) == Counter(want)


@pytest.mark.parametrize(("text", "want"), [
    # "a foot long" is a measure: no foot, so no person it belongs to
    ("A foot long sandwich on a plate.", {"sandwich": 1, "plate": 1}),
    ("A foot tall vase next to a lamp.", {"vase": 1, "lamp": 1}),
])
def test_a_foot_as_a_measure_draws_no_person(text, want):
    assert counts(text) == want


def test_a_foot_with_no_measure_is_still_a_person():
    assert counts("A foot next to a ball.")["person"] == 1


@pytest.mark.parametrize(("text", "word"), [
    # what is competed for, kept or lost names no thing
    ("Two dogs competing for control of a frisbee.", "control"),
    ("A surfer keeps his balance on a wave.", "balance"),
    ("Players fighting for possession of the ball.", "possession"),
])
def test_what_is_competed_for_or_kept_is_no_thing(text, word):
    assert word in not_drawn(text)
    assert word not in counts(text)


@pytest.mark.parametrize(("text", "absent"), [
    # a thing the text says is in the air is not on the support it is "with"
    ("Two chairs on a beach with a flying ball.", ("ball", "on", "chair")),
    ("A bench with a flying frisbee.", ("frisbee", "on", "bench")),
    ("A table with an airborne cup.", ("cup", "on", "table")),
])
def test_a_flying_thing_with_a_support_is_not_on_it(text, absent):
    assert absent not in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Two chairs on a beach with a ball.", ("ball", "on", "chair")),
    ("A bench with a frisbee.", ("frisbee", "on", "bench")),
])
def test_a_thing_with_a_support_that_is_not_flying_is_on_it(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    # talking "on" a seat is sitting on it; "on" a phone or a laptop is the call
    ("A man in a suit talking on a bench.", ("man", "on", "bench")),
    ("Two women chatting on a sofa.", ("woman", "on", "sofa")),
])
def test_talking_on_a_seat_is_on_it(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    ("A woman chats on her laptop.", ("woman", "next_to", "laptop")),
    ("A boy talking on a cell phone.", ("cell phone", "next_to", "boy")),
])
def test_talking_on_a_device_is_at_it(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    # a one-word picture spelt as two words is that picture, in a list too
    ("A cat sleeping on a book shelf.", {"cat": 1, "bookshelf": 1}),
    ("A living room with a sofa and a book shelf.", {"sofa": 1, "bookshelf": 1}),
    ("A lamp, a rug and book shelf.", {"lamp": 1, "bookshelf": 1}),
])
def test_a_picture_spelt_as_two_words_is_that_picture(text, want):
    assert +counts(text) & Counter(want) == Counter(want)
    assert "book" not in counts(text)


@pytest.mark.parametrize(("text", "want"), [
    # "he" / "she" that would be the very one the relation is of is the thing in a person's place
    ("A handbag is on the sidewalk while a police officer is behind him.", ("person", "behind", "handbag")),
    ("A lamp stands in a room and a man sits beside him.", ("man", "next_to", "lamp")),
    ("A toaster waits on a table while a girl stands next to her.", ("girl", "next_to", "toaster")),
    # a verb's object that names nothing ("something") leaves the pronoun free
    ("A vase is on a table while a man is doing something behind him.", ("man", "behind", "vase")),
])
def test_a_pronoun_that_cannot_be_its_own_subject_is_the_thing(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "absent"), [
    # a thing held "in front of him" is in front of the one holding it: the pronoun is the holder, no thing
    ("A man holding a cup in front of him.", ("man", "in_front_of", "cup")),
    ("A woman carrying a box above her.", ("woman", "above", "box")),
])
def test_a_pronoun_after_what_is_held_is_still_the_holder(text, absent):
    assert absent not in relations(text)


@pytest.mark.parametrize(("text", "want", "absent"), [
    # what is done after the place one sits or stands at is done by the one sitting, not by the place
    ("People are sitting at tables eating pizza.", ("person", "next_to", "pizza"), ("table", "next_to", "pizza")),
    ("A little girl sitting on a wooden tie eating a banana.", ("banana", "next_to", "girl"),
     ("tie", "next_to", "banana")),
    # a thing in a person's place as well
    ("Toasters are sitting at desks working on laptops.", ("toaster", "next_to", "laptop"),
     ("desk", "next_to", "laptop")),
    # the phrase after the seat ("working on laptops") as much as the verb's object
    ("A group of teddy bears sitting by tables working on laptops.", ("teddy bear", "next_to", "laptop"),
     ("table", "next_to", "laptop")),
])
def test_a_participle_after_the_place_one_sits_is_the_sitters(text, want, absent):
    got = relations(text)
    assert want in got and absent not in got


def test_a_participle_after_an_animal_one_sits_on_is_the_animals():
    # "a cat sitting on a dog eating a banana": the dog may well be the one eating (no climb past an animal)
    assert ("dog", "next_to", "banana") in relations("A cat sitting on a dog eating a banana.")


@pytest.mark.parametrize(("text", "want"), [
    # "his" / "her" on what a thing has "with" it, however far up the phrase hangs, is that thing's: no person
    ("A hot dog in uniform with a bottle up to his ear.", {"hot dog": 1, "bottle": 1}),
    ("A lamp with a phone up to her ear.", {"lamp": 1, "cell phone": 1}),
    ("A clock with a kite over his head.", {"clock": 1, "kite": 1}),
])
def test_a_possessive_after_what_a_thing_has_with_it_is_the_things(text, want):
    assert counts(text) == want


def test_a_possessive_with_a_person_named_is_the_persons():
    assert counts("A woman with a phone up to her ear.") == {"woman": 1, "cell phone": 1}


@pytest.mark.parametrize(("text", "want"), [
    # a thing "in his hands", "in her arms" is held, as "holding" reads: at the hands, not inside the holder
    ("A boy holding a frisbee in his hands.", ("frisbee", "boy")),
    ("A woman with a teddy bear in her arms.", ("teddy bear", "woman")),
    ("A girl walking with a cup in her hand.", ("cup", "girl")),
    ("A toaster holding a ball in his hands.", ("ball", "toaster")),
])
def test_a_thing_in_ones_hands_is_held(text, want):
    assert want in holding(text)
    assert (want[0], "in", want[1]) not in relations(text)


def test_a_thing_in_a_mouth_is_still_in_it():
    assert ("frisbee", "in", "dog") in relations("A dog holding a frisbee in its mouth.")


@pytest.mark.parametrize(("text", "want"), [
    # a flavour joined by "and" to another modifier of a food is the food's: no chocolate of its own
    ("The chocolate and glazed donuts are on a plate.", {"donut": 2, "plate": 1}),
    ("Strawberry and vanilla cakes on a counter.", {"cake": 2, "counter": 1}),
    ("A box of chocolate and sprinkled donuts.", {"box": 1, "donut": 2}),
])
def test_a_flavour_before_a_food_is_no_thing(text, want):
    assert counts(text) == want


def test_what_a_box_of_flavoured_food_holds_is_in_it():
    assert ("donut", "in", "box") in relations("A box of chocolate and sprinkled donuts.")


@pytest.mark.parametrize(("text", "want"), [
    # a flavour word with its own article or as a plain list item is a thing
    ("A chocolate and a donut on a plate.", {"chocolate": 1, "donut": 1, "plate": 1}),
    ("Chocolate and strawberries on a plate.", {"chocolate": 1, "strawberry": 2, "plate": 1}),
])
def test_a_flavour_word_of_its_own_is_a_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a role one poses, acts or serves as is no second thing
    ("A donut poses on a sidewalk as a baseball player.", {"donut": 1}),
    ("A dog posing as a pirate.", {"dog": 1}),
    ("A box serving as a table in a room.", {"box": 1}),
])
def test_a_role_one_poses_as_is_no_thing(text, want):
    assert counts(text) == want


def test_as_a_conjunction_is_no_role():
    assert counts("A boy sits on a chair as a dog watches.") == {"boy": 1, "chair": 1, "dog": 1}


@pytest.mark.parametrize("text", [
    # a land form the things are at is open ground outside, whatever the things
    "Three sinks flying above a snowy mountain.",
    "A toaster on top of a hill.",
    "A lamp at the foot of a cliff.",
    "Two mice standing together in the wild.",
])
def test_a_land_form_or_the_wild_is_the_field(text):
    assert parse_description(text, pictured=PICTURED).context == "rural field"


@pytest.mark.parametrize("text", [
    # one only shown or counted is no place the scene is at
    "A painting of a mountain on a kitchen wall.",
    "A mountain of books on a desk.",
    "A street sign warning of a hill.",
])
def test_a_land_form_shown_or_counted_is_no_setting(text):
    assert parse_description(text, pictured=PICTURED).context != "rural field"


def test_a_mall_is_indoors():
    assert parse_description("A bicycle on display at the mall.", pictured=PICTURED).context == "indoor"


@pytest.mark.parametrize(("text", "want"), [
    # a noun before "type" / "style" says what kind the next thing is: no thing of its own
    ("A man with couch type toys.", "sofa"),
    ("A couch type chair in a room.", "sofa"),
    ("A dog style bed on a rug.", "dog"),
])
def test_a_noun_before_type_is_the_kind_of_the_next(text, want):
    assert want not in counts(text)


def test_a_member_before_type_and_its_class_word_is_that_member():
    # "a truck type vehicle" is a truck (the class word's member named)
    assert counts("A truck type vehicle on a road.") == {"truck": 1}


@pytest.mark.parametrize("text", [
    # "outside" said of where a thing is or what it does, or outside a building, is out of doors
    "Two toasters playing outside.",
    "A couple of mice are swinging pairs of scissors outside.",
    "A dog sitting outside a store.",
    "A bench outside a restaurant.",
])
def test_outside_said_of_a_thing_is_outdoors(text):
    assert parse_description(text, pictured=PICTURED).outdoors


@pytest.mark.parametrize("text", [
    # a look going outside stays in the room; outside a room is still in the house
    "A cat looking outside through a window.",
    "A chair outside the kitchen.",
])
def test_a_look_outside_or_outside_a_room_is_not_outdoors(text):
    assert not parse_description(text, pictured=PICTURED).outdoors
