"""Readings of the fifth round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category: "a cat on a hot dog"): a compound's plural read as
one pair, a counted plural the tagger calls a verb, a verb after a multiword name, clothes worn by an animal or a
thing, an -ing form hung on a worn thing, a possessive of a thing doing what a person does. Own sentences, each
read wrongly before."""

from __future__ import annotations

from collections import Counter

import pytest

from app.language import parse_description
from tests.language.library_labels import PICTURED
from tests.language.readings import counts, not_drawn, relations


@pytest.mark.parametrize(("text", "want"), [
    # "glasses" alone are one pair of spectacles, but "wine glasses" are several drinking glasses
    ("Three wine glasses stand next to a toaster.", {"wine glass": 3, "toaster": 1}),
    ("Wine glasses on a bench.", {"wine glass": 2, "bench": 1}),
    ("A cat sleeping between two wine glasses.", {"cat": 1, "wine glass": 2}),
])
def test_a_compound_with_glasses_last_is_several_of_the_compound(text, want):
    assert counts(text) == want


def test_glasses_alone_stay_one_pair():
    assert counts("A boy in glasses next to a toaster.") == {"boy": 1, "glasses": 1, "toaster": 1}


@pytest.mark.parametrize(("text", "want"), [
    # a number, a singular noun, then a plural the tagger read as a verb ("it microwaves"): refused before
    ("Three race microwaves near a fence.", {"microwave": 3, "fence": 1}),
    ("Two race microwaves on a street.", {"microwave": 2}),
])
def test_a_counted_plural_tagged_a_verb_is_the_thing_counted(text, want):
    got = counts(text)
    assert all(got[k] == v for k, v in want.items()), got


def test_a_plural_verb_after_its_subject_stays_a_verb():
    assert counts("The man microwaves a pizza.") == {"man": 1, "pizza": 1}


@pytest.mark.parametrize("text", [
    # the verb after a two-word name was read as a plural noun: "sit" x2 drawn
    "A baseball glove lies displayed in a store.",
    "A hair dryer stands displayed in a window.",
])
def test_a_verb_after_a_multiword_name_is_no_thing(text):
    got = counts(text)
    assert not {"lie", "stand"} & set(got), got


@pytest.mark.parametrize(("text", "wearer", "worn"), [
    # clothes an animal or a thing is "in" are worn, as a person's are: not an object with the wearer in it
    ("A cat in a yellow coat sitting on a bench.", "cat", "coat"),
    ("A toaster in a tiny suit on a counter.", "toaster", "suit"),
    ("A horse in a striped sweater next to a car.", "horse", "sweater"),
    # a multiword name or a pair of a thing wears them as much
    ("A tennis racket in a blue shirt next to a bench.", "tennis racket", "shirt"),
    ("A pair of skis in a wetsuit on a beach.", "skis", "wetsuit"),
])
def test_clothes_an_animal_or_a_thing_is_in_are_worn(text, wearer, worn):
    d = parse_description(text)
    labels = {e.label for e in d.entities}
    assert worn not in labels and wearer in labels, labels
    assert not_drawn(text)[worn].startswith("worn")


def test_a_thing_in_a_box_is_still_in_it():
    assert relations("A shirt in a box on a table.") >= {("shirt", "in", "box")}


def test_the_one_in_clothes_does_the_activity():
    # the -ing form hangs from the worn thing, which is no mention: the activity's board is still the wearer's
    assert relations("A cat in a pink jacket skateboarding near a bench.") >= {("cat", "on", "skateboard")}


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # an -ing form hung on a worn thing belongs to the one wearing it: a hat does not type or sit
    ("A cat wearing a hat typing on a keyboard.", ("cat", "next_to", "keyboard"), ("hat", "on", "keyboard")),
    ("A bear wearing a tie sitting on a suitcase.", ("bear", "on", "suitcase"), ("tie", "on", "suitcase")),
    ("A dog with a crown skateboarding down a road.", ("dog", "on", "skateboard"), ("crown", "on", "skateboard")),
])
def test_an_ing_form_after_a_worn_thing_is_the_wearers(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got, got


def test_a_hat_on_its_own_stays_where_it_lies():
    assert relations("A hat lying on a suitcase.") == {("hat", "on", "suitcase")}


@pytest.mark.parametrize("text", [
    # a thing doing what a person does owns the possessive: no woman or man is drawn for "her" / "his"
    "A toaster brushing her teeth at a sink.",
    "A vase combing his hair next to a clock.",
    "The umbrella is washing her face.",
])
def test_a_possessive_of_a_thing_acting_names_no_person(text):
    got = counts(text)
    assert not {"woman", "man", "person"} & set(got), got


def test_a_possessive_with_nobody_acting_still_names_a_person():
    # (a guard: "she" with no one to refer to is still a woman of her own)
    assert counts("She sits on a bench.")["woman"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # pairs of a thing that is one ("skis", "scissors") counted by a number: as many as the pairs
    ("Three pairs of skis leaning on a fence.", {"skis": 3}),
    ("Five pairs of scissors in a drawer.", {"scissors": 5}),
])
def test_counted_pairs_of_a_thing_that_is_one(text, want):
    got = counts(text)
    assert all(got[k] == v for k, v in want.items()), got


def test_one_pair_of_a_thing_that_is_one_stays_one():
    assert counts("A pair of skis on a car.")["skis"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # "out of" said no relation: what looks, grows or peeks out of a thing is partly in it
    ("A giraffe peeking out of a refrigerator.", ("giraffe", "in", "refrigerator")),
    ("A banana sticking out of a boot.", ("banana", "in", "boot")),
    ("A flower growing out of a teapot.", ("flower", "in", "teapot")),
])
def test_out_of_puts_the_thing_partly_in_the_other(text, want):
    assert want in relations(text), relations(text)


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # (guards) what is eaten or drunk out of is beside the one eating; what a thing is made out of is no place
    ("A horse drinking out of a bucket.", ("horse", "next_to", "bucket"), ("horse", "in", "bucket")),
    ("A chair made out of apples.", None, ("chair", "in", "apple")),
])
def test_out_of_after_eating_or_making(text, want, not_want):
    got = relations(text)
    assert want is None or want in got, got
    assert not_want not in got


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # what is cut lies on the thing the phrase names, even one no kitchen has; the one cutting is not on it
    ("A woman slicing a banana on a skateboard.", ("banana", "on", "skateboard"), ("woman", "on", "skateboard")),
    ("A bear chopping carrots on a suitcase.", ("carrot", "on", "suitcase"), ("bear", "on", "suitcase")),
    ("A boy cutting a sandwich on a laptop.", ("sandwich", "on", "laptop"), ("boy", "on", "laptop")),
])
def test_what_is_cut_lies_on_the_thing_named(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got, got


def test_the_one_cutting_keeps_the_seat_said_before():
    assert relations("A man sitting on a bench cutting a pizza.") == {("man", "on", "bench")}


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # what is ridden is on the surface the phrase after it names, the rider on what is ridden
    ("A cat riding a toaster on a bench.", ("toaster", "on", "bench"), ("cat", "on", "bench")),
    ("A girl riding a scooter on a bridge.", ("scooter", "on", "bridge"), ("girl", "on", "bridge")),
])
def test_what_is_ridden_is_on_the_surface(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got, got


@pytest.mark.parametrize(("text", "want"), [
    # a look adjective first in the sentence, tagged a name, is no thing ("Blurry" was drawn)
    ("Blurry photo of a toaster on a bed.", {"toaster": 1, "bed": 1}),
    ("Blurry image of two giraffes.", {"giraffe": 2}),
])
def test_a_look_word_first_is_no_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # an activity's -ing form tagged a noun, the thing before it its compound: that thing does it
    ("A toaster skiing and a lamp snowboarding down a hill.", {("toaster", "on", "skis"), ("lamp", "on", "snowboard")}),
    ("A pizza skateboarding and a donut skiing.", {("pizza", "on", "skateboard"), ("donut", "on", "skis")}),
])
def test_a_thing_before_an_activity_tagged_a_noun_does_it(text, want):
    assert relations(text) >= want, relations(text)


@pytest.mark.parametrize("text", [
    # "him" / "her" after a thing that acts as a person does is that thing, not a man or a woman of their own
    "A toaster throwing a frisbee at a dog bowl behind him.",
    "A lamp holding an umbrella over a cat bed next to her.",
])
def test_a_pronoun_after_an_acting_thing_is_that_thing(text):
    got = counts(text)
    assert not {"man", "woman"} & set(got), got


def test_he_with_nothing_acting_is_still_a_man():
    # (a guard: a thing that only stands somewhere does not act)
    assert counts("A cup on a table. He drinks from it.")["man"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # a mass word first, with no article, then a plural parsed as a noun: the plural is the verb ("cooks" drew two
    # people in the pot)
    ("Pasta cooks in a pot on a grill.", ("pasta", "in", "pot")),
    ("Soup cooks in a pot next to a toaster.", ("soup", "in", "pot")),
])
def test_a_bare_mass_word_then_a_plural_is_a_subject_and_its_verb(text, want):
    assert "person" not in counts(text)
    assert want in relations(text)


def test_a_kind_before_a_plural_stays_a_compound():
    # (a guard: a game before a plural is its kind, the plural no verb)
    assert counts("Tennis players on a court.") == {"person": 2}


@pytest.mark.parametrize(("text", "want"), [
    # a bare first word, then a plural of a pictured thing the tagger read as a verb ("signs"), in a sentence with
    # no other verb: the plural is the head of the compound (the signs were lost)
    ("Street signs next to a toaster.", {"sign": 2, "toaster": 1}),
    ("Road signs near a bus.", {"sign": 2, "bus": 1}),
])
def test_a_bare_word_then_a_plural_tagged_a_verb_is_a_compound(text, want):
    got = Counter(e.label for e in parse_description(text, pictured=PICTURED).entities)
    assert got == want, got


def test_what_is_ridden_before_a_verb_read_as_a_noun_is_ridden():
    # "zebra travels" parsed as one noun, the object of "riding": the zebra is still ridden
    assert ("bear", "on", "zebra") in relations("A bear riding a zebra travels through a field.")
