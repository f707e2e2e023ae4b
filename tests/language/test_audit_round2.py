"""Readings of the second round of the issue-12 language audit: participles hung on the wrong noun, "on" of
working hands, slips inside relation phrases, a group's verb read as a compound, names of games. Own sentences,
each read wrongly before."""

from __future__ import annotations

from collections import Counter

import pytest

from app.language import parse_description
from tests.language.library_labels import PICTURED
from tests.language.readings import counts, not_drawn, relations


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # an active participle the tagger hangs on a thing is the person's or animal's the thing's phrase hangs from
    ("A dog on a rug sleeping next to a lamp.", ("dog", "next_to", "lamp"), ("rug", "next_to", "lamp")),
    ("Two girls sat at benches reading under a tree.", ("girl", "under", "tree"), ("bench", "under", "tree")),
    ("Some boys sitting by desks working on computers.", ("boy", "next_to", "computer"),
     ("desk", "next_to", "computer")),
])
def test_a_participle_is_the_actors_not_the_things(text, want, not_want):
    got = relations(text)
    assert want in got
    assert not_want not in got


@pytest.mark.parametrize(("text", "want"), [
    # ... but a passive one stays on the thing, and so does one after a container the actor is in
    ("A cat on a shelf covered with books.", ("cat", "on", "shelf")),
    ("A puppy curled up inside a basket sitting on a chair.", ("basket", "on", "chair")),
])
def test_a_participle_that_is_the_things_stays(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # working, typing, chewing "on" a thing is at it, not on top of it
    ("A boy typing on a keyboard.", ("boy", "next_to", "keyboard"), ("boy", "on", "keyboard")),
    ("A woman works on a laptop.", ("woman", "next_to", "laptop"), ("woman", "on", "laptop")),
])
def test_working_on_a_thing_is_beside_it(text, want, not_want):
    got = relations(text)
    assert want in got
    assert not_want not in got


def test_sitting_on_a_thing_stays_on_it():
    assert ("cat", "on", "laptop") in relations("A cat sitting on a laptop.")


@pytest.mark.parametrize(("text", "want"), [
    # one letter too few, too many, or two swapped in a word of a relation phrase of two words or more
    ("A lamp nex to a bed.", ("lamp", "next_to", "bed")),
    ("A bike in fornt of a house.", ("bicycle", "in_front_of", "house")),
    ("A dog in frotn of a door.", ("dog", "in_front_of", "door")),
])
def test_a_slip_in_a_relation_phrase_is_the_phrase(text, want):
    assert want in relations(text)


def test_a_phrase_slip_is_repaired_conservatively():
    # "net" after an article is the net, and "to the left of" is the phrase as written
    assert counts("A girl at a net to the left of a boy.") == Counter({"girl": 1, "net": 1, "boy": 1})
    assert ("girl", "left_of", "boy") in relations("A girl at a net to the left of a boy.")


def test_the_text_keeps_a_phrase_slip_as_written():
    assert parse_description("A lamp nex to a bed.").text == "A lamp nex to a bed."


@pytest.mark.parametrize(("text", "want"), [
    # after a group's "of", a plural then a singular word that names nothing is the subject and its verb
    ("A herd of cattle graze by a fence.", {"cow": 3, "fence": 1}),
    ("A herd of goats graze near a barn.", {"goat": 3, "barn": 1}),
])
def test_a_groups_verb_is_no_compound(text, want):
    got = counts(text)
    assert got == Counter(want), got


@pytest.mark.parametrize(("text", "drawn", "game"), [
    ("Three kids are playing basketball.", {"child": 3}, "basketball"),
    ("An old man on a sofa watches football.", {"man": 1, "sofa": 1}, "football"),
    ("A girl having a game of tennis.", {"girl": 1}, "tennis"),
])
def test_a_game_is_not_drawn_as_a_thing(text, drawn, game):
    got = counts(text)
    # (what the game is played with may be drawn with the players: "playing basketball" has a ball at hand)
    assert {k: v for k, v in got.items() if k != "ball"} == drawn
    assert game not in got
    assert not_drawn(text)[game] == "names a game, not a thing to draw"


@pytest.mark.parametrize(("text", "want"), [
    ("A boy plays with a basketball.", "ball"),
    ("A dog carrying a football.", "ball"),
])
def test_a_ball_named_after_its_game_is_still_drawn(text, want):
    assert counts(text)[want] == 1


@pytest.mark.parametrize(("text", "drawn", "word", "why"), [
    # the camera a thing stands before is the one taking the picture
    ("A goat posing in front of the camera.", {"goat": 1}, "camera",
     "the camera taking the picture, not a thing in it"),
    # "X shaped Y" is a Y in the shape of an X
    ("A star shaped cookie on a plate.", {"cookie": 1, "plate": 1}, "star",
     "what a thing looks like, not a second thing"),
    ("A dog head shaped cake on a table.", {"cake": 1, "table": 1}, "head",
     "what a thing looks like, not a second thing"),
    # a light verb's object aimed "at" a thing is an act
    ("A girl takes a swing at a piñata near a tree.", {"girl": 1, "tree": 1}, "swing",
     "names an act, not a thing to draw"),
])
def test_words_that_are_no_thing_here(text, drawn, word, why):
    got = counts(text)
    assert {k: v for k, v in got.items() if k in drawn} == drawn and word not in got, got
    assert not_drawn(text).get(word) == why


def test_in_the_sun_is_sunshine_not_the_sun():
    assert "sun" not in counts("A dog sleeping in the sun next to a bench.")
    assert counts("The sun above a small house.")["sun"] == 1


def test_the_way_a_driven_vehicle_goes_is_the_vehicles():
    got = relations("A bear drives a bus past a bench.")
    assert ("bus", "near", "bench") in got
    assert ("bear", "near", "bench") not in got


@pytest.mark.parametrize(("text", "member"), [
    # a class word tied to the member named by a verb or a preposition is another thing than that member
    ("An animal being chased by a dog.", "dog"),
    ("A bus overtaking a vehicle.", "bus"),
])
def test_a_class_word_tied_to_its_member_is_another_thing(text, member):
    d = parse_description(text, pictured=PICTURED)  # (with the library's labels a class word is drawn as members)
    assert len(d.entities) == 2
    assert Counter(e.label for e in d.entities)[member] == 1
    assert any(n.word in ("animal", "vehicle") and "none named: drawn as" in n.why for n in d.not_drawn)


@pytest.mark.parametrize(("text", "want"), [
    ("A bus and two other vehicles.", {"bus": 1}),
    ("A bus is a big vehicle.", {"bus": 1}),
])
def test_a_class_word_that_is_its_member_stays_the_member(text, want):
    assert Counter(e.label for e in parse_description(text, pictured=PICTURED).entities) == Counter(want)


@pytest.mark.parametrize(("text", "want"), [
    # a closed compound that is no kind of its last part, written as two words, is the compound
    ("A light house by the sea with a boat.", {"lighthouse": 1, "boat": 1}),
    ("A puppy sleeping in a dog house.", {"dog": 1, "doghouse": 1}),
    # ... but a hue before the noun is its colour
    ("A green house behind a fence.", {"house": 1, "fence": 1}),
])
def test_a_closed_compound_written_apart(text, want):
    assert counts(text) == Counter(want)


def test_a_noun_before_a_participle_says_how_a_thing_was_made():
    text = "A spray painted truck next to a bench."
    assert counts(text) == Counter({"truck": 1, "bench": 1})
    assert not_drawn(text)["spray"] == "says how a thing was made, not a thing of its own"
    # an object the lexicon knows before a verb in -ed is the subject of it
    assert counts("A truck carried boxes.")["truck"] == 1


@pytest.mark.parametrize("text", ["A small boy holding a huge tennis racquet.", "A tall man holding a giant racquet."])
def test_a_singular_tagged_plural_after_a_is_one(text):
    # the tagger calls "racquet" a plural here; "a" and no plural ending say one
    assert counts(text)["tennis racket"] == 1


def test_what_is_worked_on_stands_on_the_support_after_it():
    got = relations("A boy typing on a keyboard on a desk.")
    assert ("keyboard", "on", "desk") in got
    assert ("boy", "on", "desk") not in got


@pytest.mark.parametrize(("text", "inside"), [
    ("A cook in a kitchen full of cats.", ("cat", "in", "person")),
    ("A singer on stage in an arena full of people.", ("person", "in", "person")),
])
def test_what_fills_a_place_not_drawn_is_not_in_the_one_there(text, inside):
    assert inside not in relations(text)


def test_what_fills_a_thing_is_in_it():
    # (a table, like a plate or a tray, holds what fills it on its top: round 3)
    assert ("plate", "on", "table") in relations("A table full of plates.")
    assert ("apple", "in", "basket") in relations("A basket full of apples.")


@pytest.mark.parametrize(("text", "want", "not_want"), [
    ("A boy peeks into a fridge.", ("boy", "next_to", "refrigerator"), ("boy", "in", "refrigerator")),
    ("A cat looking in a bag.", ("cat", "next_to", "bag"), ("cat", "in", "bag")),
])
def test_looking_into_a_thing_is_beside_it(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got


def test_sitting_in_a_thing_stays_in_it():
    assert ("cat", "in", "bag") in relations("A cat sitting in a bag.")


def test_how_a_mark_was_made_is_no_thing():
    text = "A van with green spray painted graffiti."
    assert "spray" not in counts(text)
    assert not_drawn(text)["spray"] == "says how a thing was made, not a thing of its own"
