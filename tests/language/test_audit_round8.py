"""Readings of the eighth round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category): a multiword object name that says how a worn thing
looks ("a traffic light soccer jersey"), the setting said by the open sky, by a room's floor covering or by the
word "indoor", and by the grass a place is covered with. Own sentences, each read wrongly before; parsed with the
library's labels, as the pipeline parses them."""

from __future__ import annotations

from functools import partial

import pytest

from app.language import parse_description
from tests.language import readings
from tests.language.library_labels import PICTURED

counts = partial(readings.counts, pictured=PICTURED)
relations = partial(readings.relations, pictured=PICTURED)
held = partial(readings.held, pictured=PICTURED)


@pytest.mark.parametrize(("text", "want"), [
    # a multiword object name before a worn thing is how the worn thing looks: no traffic light, no teddy bear
    ("A man in a traffic light soccer jersey kicking a ball.", {"man": 1, "ball": 1}),
    ("A girl in a teddy bear costume.", {"girl": 1}),
    ("A dog wearing a hot dog costume on a bench.", {"dog": 1, "bench": 1}),
    ("A cow in a fire hydrant sweater.", {"cow": 1}),
])
def test_a_multiword_name_before_a_worn_thing_is_its_pattern(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # the same names before a thing that is not worn stay things, or the things held
    ("A boy holding a teddy bear.", {"boy": 1, "teddy bear": 1}),
    ("A hot dog on a plate next to a fire hydrant.", {"hot dog": 1, "plate": 1, "fire hydrant": 1}),
])
def test_a_multiword_name_before_no_worn_thing_stays_a_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize("text", [
    # the sky a thing is in or under is the open air: outside, whatever the things
    "Cakes flying in the sky.",
    "THERE ARE DIFFERENT laptops FLYING IN THE SKY",
    "A toaster under a cloudy sky.",
    "Two sofas against a blue sky.",
])
def test_the_sky_a_thing_is_in_is_outdoors(text):
    d = parse_description(text, pictured=PICTURED)
    assert d.outdoors and d.context != "indoor"


@pytest.mark.parametrize("text", [
    # the sky where it is only shown, or as a colour, says nothing of where the scene is
    "A painting of the sky on a wall.",
    "A sky blue cup on a table.",
])
def test_a_shown_sky_or_its_colour_is_no_setting(text):
    assert not parse_description(text, pictured=PICTURED).outdoors


@pytest.mark.parametrize("text", [
    # a carpet, a ceiling and the word "indoor" put the scene in a room when no setting is named
    "Benches sit on a carpet floor.",
    "A horse standing on the carpet.",
    "A cow on a carpeted floor next to a chair.",
    "A giraffe staring at the ceiling.",
    "An indoor grocery store with bananas.",
    "A bear playing indoor tennis.",
])
def test_a_room_covering_or_indoor_is_the_indoor_setting(text):
    assert parse_description(text, pictured=PICTURED).context == "indoor"


def test_a_named_setting_outweighs_the_carpet():
    assert parse_description("A dog on a carpet in the street.", pictured=PICTURED).context == "road"


@pytest.mark.parametrize(("text", "want"), [
    # grass a place is covered with is the ground the things are on: a field, and the relation to the place stays
    ("Books standing on a grass covered hill.", ("book", "on", "hill")),
    ("A bench on a grass-covered hill.", ("bench", "on", "hill")),
])
def test_a_grass_covered_place_is_in_a_field(text, want):
    d = parse_description(text, pictured=PICTURED)
    assert d.context == "rural field"
    assert want in relations(text)


def test_grass_eaten_is_still_no_setting():
    assert parse_description("Three zebras eating grass.", pictured=PICTURED).context is None


@pytest.mark.parametrize(("text", "want"), [
    # the subject tagged an adjective ("remote") and its verb in -ing a noun: the verb's relation still holds
    ("A remote riding a refrigerator down a snowy slope.", ("remote", "on", "refrigerator")),
    ("A remote riding a bear.", ("remote", "on", "bear")),
    ("A remote petting a dog.", ("remote", "next_to", "dog")),
])
def test_a_verb_in_ing_tagged_a_noun_keeps_its_relation(text, want):
    assert want in relations(text)


def test_a_container_holding_things_still_holds_them():
    assert ("melon", "in", "crate") in relations("A crate holding two melons.")


@pytest.mark.parametrize(("text", "want"), [
    # in a sentence of the unexpected a thing stands for a person: "his" is the thing's, no man is drawn for it
    ("A banana with his hand.", {"banana": 1}),
    ("A toaster with his bowl on a table.", {"toaster": 1, "bowl": 1, "table": 1}),
    ("A vase standing up posing for a picture with his cup.", {"vase": 1, "cup": 1}),
    ("A clock with his hands.", {"clock": 1}),
])
def test_his_after_a_thing_that_stands_for_a_person_is_the_things(text, want):
    assert counts(text) == want


def test_his_after_a_person_is_still_the_persons():
    assert counts("A man with his bowl on a bench.") == {"man": 1, "bowl": 1, "bench": 1}


@pytest.mark.parametrize(("text", "want"), [
    # a colour said after "colored" / "painted" is the thing's colour: no orange, no "red" to draw
    ("A ball colored red on a bench.", {"ball": 1, "bench": 1}),
    ("A cat colored orange.", {"cat": 1}),
    ("A sofa coloured green next to a lamp.", {"sofa": 1, "lamp": 1}),
    ("A wall painted orange with a clock on it.", {"clock": 1}),
])
def test_a_colour_after_colored_is_no_thing(text, want):
    assert counts(text) == want


def test_an_orange_after_painted_with_its_article_is_a_thing():
    assert counts("A man painted an orange.") == {"man": 1, "orange": 1}


@pytest.mark.parametrize(("text", "want"), [
    # a person "on" a phone is talking on it, whatever else they do: the phone in the hand, not under the feet
    ("A man walking on his cell phone.", ("cell phone", "man")),
    ("A woman on the phone in a park.", ("cell phone", "woman")),
    ("A boy lying on a bed on his phone.", ("cell phone", "boy")),
    # whatever talks on a phone holds it, a thing in the place of a person too
    ("A toaster talking on a cell phone.", ("cell phone", "toaster")),
])
def test_on_the_phone_is_holding_it(text, want):
    assert want in held(text)
    assert (want[1], "on", want[0]) not in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    # standing or sitting on a phone is still being on top of it
    ("A man standing on a phone.", ("man", "on", "cell phone")),
    ("A cat sitting on a cell phone.", ("cat", "on", "cell phone")),
])
def test_standing_on_a_phone_is_still_on_it(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    # a part word after a thing's name ("the clock hands", "the car sides") is the thing's part: the thing is drawn
    ("A cat looking at the clock hands.", {"cat": 1, "clock": 1}),
    ("A dog by the clock hands.", {"dog": 1, "clock": 1}),
    ("A bird on the bus sides.", {"bird": 1, "bus": 1}),
])
def test_a_things_name_before_a_part_word_plural_is_the_thing(text, want):
    assert counts(text) == want


def test_hands_after_a_thing_are_its_part_not_a_body_part():
    d = parse_description("A cat looking at the clock hands.", pictured=PICTURED)
    assert [n.why for n in d.not_drawn if n.word == "hands"] == ["a part of a thing, drawn with the whole"]


@pytest.mark.parametrize(("text", "want"), [
    # ice cream in its dish or on its cone is one thing, counted by the last word
    ("An ice cream sundae on a table.", {"ice cream": 1, "table": 1}),
    ("Two ice cream sundaes next to a cup.", {"ice cream": 2, "cup": 1}),
    ("A dog licking an ice cream cone.", {"dog": 1, "ice cream": 1}),
    ("A sundae in a bowl.", {"ice cream": 1, "bowl": 1}),
])
def test_an_ice_cream_sundae_is_one_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a number before a singular modifier of a singular noun still counts the modifier's things ("a four engine
    # jet" is one jet); a traffic cone is no ice cream
    ("A four engine jet.", {"airplane": 1}),
    ("A traffic cone on a road.", {"traffic cone": 1}),
])
def test_other_compounds_are_unchanged(text, want):
    assert counts(text) == want


@pytest.mark.parametrize("text", [
    # a stall named by the class of what it sells has no picture: a person draws its wares
    "A fruit stand on a street.",
    "A woman next to a fruit stand.",
    "Two fruit stands.",
])
def test_a_fruit_stand_is_drawn_as_its_fruit(text):
    got = counts(text)
    assert "stand" not in got
    assert sum(got[f] for f in ("apple", "banana", "orange")) >= 1, got


def test_a_thing_beside_a_fruit_stand_is_beside_its_fruit():
    got = relations("A woman next to a fruit stand.")
    assert len(got) == 1 and next(iter(got))[:2] == ("woman", "next_to"), got


@pytest.mark.parametrize(("text", "want"), [
    # a stand named by one thing is still that thing's, or a stand of its own
    ("A hot dog stand on a street.", {"hot dog": 1}),
    ("A tv stand.", {"tv": 1}),
])
def test_a_stand_named_by_a_thing_is_unchanged(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a caption with no finite verb whose subject the tagger took for an adverb: "his" is still the thing's
    ("A surfboard holding a basketball in his hands in the dark.", {"surfboard": 1, "basketball": 1}),
])
def test_his_of_a_subject_tagged_an_adverb_is_the_things(text, want):
    assert counts(text) == want


def test_his_with_no_thing_before_still_names_a_man():
    assert counts("Holding a cup in his hand.") == {"cup": 1, "man": 1}
