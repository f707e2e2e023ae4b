"""Readings of the fourth round of the issue-12 language audit: a subject the tagger calls an adjective before its
verb's -ing form, "it's" before a general word, sentences written in capitals, a thing placed by a fronted phrase
about "it", a bed of food. Own sentences, each read wrongly before."""

from __future__ import annotations

import pytest

from app.language import parse_description
from tests.language.readings import counts, not_drawn, relations


@pytest.mark.parametrize(("text", "want"), [
    # the tagger reads "puppy" / "kitten" as an adjective of "playing", tagged a noun: the animal was lost
    ("A puppy playing with a ball.", {"dog": 1, "ball": 1}),
    ("A kitten playing with a ball on a rug.", {"cat": 1, "ball": 1, "rug": 1}),
    ("A puppy playing with a shoe.", {"dog": 1, "shoe": 1}),
])
def test_a_subject_tagged_an_adjective_before_an_ing_form(text, want):
    got = counts(text)
    assert all(got[k] == v for k, v in want.items()), got


def test_a_place_before_an_ing_form_stays_a_place():
    assert counts("Two deer in a sanctuary standing near a wall.").get("sanctuary") is None


@pytest.mark.parametrize(("text", "want"), [
    # a sentence in capitals: the tagger read each capitalised word as a name ("AT" drawn as an object)
    ("A BOY IS SITTING LOOKING AT SOMETHING", {"boy": 1}),
    ("A GIRL STARING AT SOMETHING ON A TABLE", {"girl": 1, "table": 1}),
    ("TWO DOGS RUNNING AMONG THE TREES", {"dog": 2, "tree": 2}),
])
def test_a_sentence_written_in_capitals(text, want):
    assert counts(text) == want


def test_capitals_in_a_sentence_in_lower_case_stay_names():
    # (a guard: only a line in capitals is read in lower case)
    assert "honda" in {w.lower() for w in not_drawn("A man rides a Honda next to a dog.")}


@pytest.mark.parametrize("text", [
    # "with X on" at the end of a phrase: worn, though "with" hangs from the board, not the person
    # (a helmet is drawn on its wearer: tests/language/test_worn.py)
    "A boy on a bike with a red jacket on.",
    "A girl on a scooter with colorful shoes on.",
])
def test_with_clothing_on_is_worn(text):
    got = counts(text)
    assert not set(got) & {"jacket", "shoe", "sneaker"}, got


def test_the_woods_are_a_place_not_a_material():
    # the setting now (the field's backdrop), never "what a thing is made of"
    assert parse_description("A boy walks through the woods with a dog.").context == "rural field"
    assert "woods" not in not_drawn("A boy walks through the woods with a dog.")
    assert not_drawn("A table made of wood.")["wood"].startswith("names what a thing is made of")


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # a relation phrase put first in a clause after "and", about "it": the thing after the verb is where it says
    ("A vase stands on a shelf and next to it is a clock.", ("clock", "next_to", "vase"), ("vase", "next_to", "shelf")),
    ("A lamp is on the desk and near it are two books.", ("book", "near", "lamp"), ("lamp", "near", "desk")),
    ("A man sits on a bench and next to him is a dog.", ("dog", "next_to", "man"), ("man", "next_to", "bench")),
    ("A dog sleeps on a rug and beside it is a cat.", ("cat", "next_to", "dog"), ("dog", "next_to", "rug")),
])
def test_a_fronted_phrase_after_and_places_the_thing_after_the_verb(text, want, not_want):
    got = relations(text)
    assert want in got, got
    assert not_want not in got


def test_a_fronted_phrase_at_the_start_still_places_the_thing_after_the_verb():
    assert relations("Behind the house stands a tall tree.") == {("tree", "behind", "house")}
    assert relations("On the table are two cups.") == {("cup", "on", "table")}


@pytest.mark.parametrize(("text", "want", "rel"), [
    # "a bed of" a bare noun is a layer of it, not a bed to sleep in
    ("A steak on a bed of lettuce.", {"steak": 1, "lettuce": 1}, ("steak", "on", "lettuce")),
    ("Grilled fish served on a bed of rice on a plate.", {"fish": 1, "rice": 1, "plate": 1}, ("fish", "on", "rice")),
    ("A bed of red roses next to a bench.", {"rose": 2, "bench": 1}, ("rose", "next_to", "bench")),
])
def test_a_bed_of_a_bare_noun_is_a_layer(text, want, rel):
    assert counts(text) == want
    assert rel in relations(text)


def test_a_bed_with_an_article_after_of_stays_a_bed():
    assert counts("A cat sleeping on the bed of a child.")["bed"] == 1
    assert counts("A cat sleeps on a bed.") == {"cat": 1, "bed": 1}


@pytest.mark.parametrize(("text", "label"), [
    # a food's name before "display" shows many of it, as "a display of donuts" does
    ("A donut display in a bakery.", "donut"),
    ("An apple display at a market.", "apple"),
    ("A cake display next to a window.", "cake"),
])
def test_a_food_display_shows_several(text, label):
    assert counts(text)[label] >= 2


def test_a_screen_display_stays_one():
    assert counts("A tv display on a wall.")["tv"] == 1


@pytest.mark.parametrize(("text", "holder", "held"), [
    # "side by side" with nothing after it relates the things to one another, not to what they come with
    ("A shelf with cups standing side by side.", "shelf", "cup"),
    ("A tray topped with cookies lying side by side.", "tray", "cookie"),
])
def test_side_by_side_does_not_put_things_beside_their_holder(text, holder, held):
    got = relations(text)
    assert (held, "next_to", holder) not in got, got
    assert (held, "on", holder) in got


def test_side_by_side_with_a_thing_is_beside_it():
    assert ("man", "next_to", "woman") in relations("A man side by side with a woman.")


@pytest.mark.parametrize(("text", "other"), [
    # a meter by a car or a street, or one taking coins, is a parking meter (it was a measure, or a coin)
    ("A cow near a coin meter.", "cow"),
    ("A truck parked next to a meter.", "truck"),
    ("A woman standing by a meter on the street.", "woman"),
])
def test_a_meter_by_the_road_is_a_parking_meter(text, other):
    assert counts(text) == {other: 1, "parking meter": 1}


def test_a_meter_as_a_measure_stays_no_thing():
    assert "parking meter" not in counts("A snake one meter long on a rock near a car.")


@pytest.mark.parametrize(("text", "person", "thing"), [
    # a noun between a person and an activity's -ing word is the activity's, not a compound that swallows the person
    ("A man kite surfing near a boat.", "man", "kite"),
    ("A girl horse riding on a beach.", "girl", "horse"),
    ("A woman wind surfing near a pier.", "woman", None),
])
def test_the_one_doing_a_compound_activity_is_kept(text, person, thing):
    got = counts(text)
    assert got[person] == 1, got
    if thing is not None:
        assert got[thing] == 1
    assert "wind" not in got


def test_an_unknown_word_of_an_activity_is_not_drawn():
    assert counts("A man para sailing over the sea.") == {"man": 1}


@pytest.mark.parametrize("text", [
    # an animal's name before a body part a person has is how the hair looks, no animal to draw
    "A woman with a pony tail next to a car.",
    "A girl with pig tails on a bench.",
])
def test_a_persons_pony_tail_is_no_pony(text):
    got = counts(text)
    assert not set(got) & {"horse", "pig"}, got


def test_an_animals_tail_still_names_the_animal():
    assert counts("A cat's tail on a rug.") == {"cat": 1, "rug": 1}


@pytest.mark.parametrize(("text", "want"), [
    # an unknown word before hair an animal or a person has "with" says how it looks: no thing of its own
    ("A goat with halo hair in a pen.", {"goat": 1, "pen": 1}),
    ("A horse with mohawk hair next to a fence.", {"horse": 1, "fence": 1}),
])
def test_a_word_before_hair_had_with_is_how_it_looks(text, want):
    assert counts(text) == want


def test_a_part_named_after_its_thing_still_draws_the_thing():
    assert counts("A shower head above a bathtub.") == {"shower": 1, "bathtub": 1}


@pytest.mark.parametrize(("text", "not_want"), [
    # the phrase right after a picture or an abstract thing looked or pointed at says where that is
    ("A boy looking at the price on a sign.", ("boy", "on", "sign")),
    ("A girl points to a photo on a shelf.", ("girl", "on", "shelf")),
])
def test_where_a_thing_looked_at_is_not_where_the_looker_is(text, not_want):
    assert not_want not in relations(text)


def test_a_photo_taken_on_a_bench_is_taken_there():
    assert ("man", "on", "bench") in relations("A man taking a photo on a bench.")


@pytest.mark.parametrize(("text", "want"), [
    # the things of its kind joined by "and" after a container's "of" are all in it (the second was beside it)
    ("A bowl of apples and oranges next to a cup.", {("apple", "in", "bowl"), ("orange", "in", "bowl")}),
    ("A basket of pears and bananas on a table.", {("pear", "in", "basket"), ("banana", "in", "basket")}),
])
def test_joined_contents_of_a_container_are_all_in_it(text, want):
    assert want <= relations(text)


@pytest.mark.parametrize(("text", "not_want"), [
    ("A bowl of apples and a dog.", ("dog", "in", "bowl")),
    ("A plate of donuts and a cup of coffee.", ("cup", "on", "plate")),
])
def test_a_thing_with_its_article_after_the_contents_is_not_in_the_container(text, not_want):
    assert not_want not in relations(text)
