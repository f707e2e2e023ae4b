"""Readings a careful reader of odd captions expects (the language audit of issue 12): containers of bare contents,
verbs after counted or misspelt subjects, likenesses, everyone, many things round one, pieces of a whole thing,
holders named by what they hold, mass nouns and word senses by context. Own sentences, each read wrongly before."""

from __future__ import annotations

from collections import Counter

import pytest

from app.language import parse_description
from tests.language.library_labels import PICTURED
from tests.language.readings import counts, not_drawn, relations


@pytest.mark.parametrize(("text", "want"), [
    # a container "of" a bare noun holds it: the container is drawn (before, it was read as the noun's part)
    ("A bowl of banana and ice cream sits on a bench.", {"bowl": 1, "banana": 1, "ice cream": 1, "bench": 1}),
    ("A bowl of carrot and cheese is on a table.", {"bowl": 1, "carrot": 1, "cheese": 1, "table": 1}),
])
def test_a_container_of_bare_contents_is_drawn(text, want):
    assert counts(text) == Counter(want)


def test_a_part_said_with_its_whole_is_still_the_whole():
    assert counts("The bowl of the toilet is white.") == Counter({"toilet": 1})


@pytest.mark.parametrize(("text", "want"), [
    # the verb after a group's "of" and an invariant noun, or after a plural typed with a slip, is no object
    ("A flock of sheep grazes on a hill.", {"sheep": 3, "hill": 1}),
    ("Three applesz lie on a plate.", {"apple": 3, "plate": 1}),
    ("A few cowss graze near a tree.", {"cow": 3, "tree": 1}),
    ("Somebody waves at a car.", {"person": 1, "car": 1}),
    ("Two pieces of luggage stand by a door.", {"suitcase": 2, "door": 1}),
])
def test_the_verb_after_its_subject_is_no_object(text, want):
    assert counts(text) == Counter(want)


@pytest.mark.parametrize(("text", "drawn", "likeness"), [
    ("A lamp similar to a giraffe stands next to a bed.", {"lamp": 1, "bed": 1}, "giraffe"),
    ("A cake in the form of a car sits on a plate.", {"cake": 1, "plate": 1}, "car"),
])
def test_a_likeness_is_no_second_thing(text, drawn, likeness):
    assert counts(text) == Counter(drawn)
    assert likeness in not_drawn(text)


def test_everyone_is_a_few_people():
    assert counts("Everyone is looking at a dog.") == Counter({"person": 3, "dog": 1})
    assert counts("Everybody claps next to a bus.") == Counter({"person": 3, "bus": 1})


def test_many_things_round_one_are_each_near_it():
    assert relations("Four chairs stand around a table.") == {("chair", "near", "table")}
    assert len(parse_description("Four chairs stand around a table.").frames) == 4
    assert relations("A fence around a horse.") == {("fence", "around", "horse")}  # one thing can enclose it


def test_pieces_count_whole_things_but_not_food():
    assert counts("A man carries three pieces of luggage.")["suitcase"] == 3
    assert counts("Two pieces of pie are on a plate.")["pie"] == 1


@pytest.mark.parametrize(("text", "want"), [
    ("A shoe shelf next to a bed.", {"shelf": 1, "bed": 1}),
    ("A cat sleeps on a bottle shelf.", {"cat": 1, "shelf": 1}),
    ("A refrigerator shelf holds a cup.", {"refrigerator": 1, "cup": 1}),  # a refrigerator's shelf is its part
])
def test_a_shelf_is_named_by_what_it_holds(text, want):
    assert counts(text) == Counter(want)


def test_spaghetti_is_a_mass():
    assert counts("Spaghetti and a fork lie on a table.") == Counter({"spaghetti": 1, "fork": 1, "table": 1})


def test_bat_and_glove_in_a_ball_game_are_the_game_s():
    assert counts("The pitcher throws a ball at a batter holding a bat.")["baseball bat"] == 1
    assert counts("A catcher with a glove crouches.")["baseball glove"] == 1
    assert counts("A bat hangs from a tree.")["bat"] == 1  # no game: the animal


@pytest.mark.parametrize(("text", "want"), [
    # the preposition belongs to the verb: eating from a thing or gripping it is being at it, not on top of it
    ("A goat munching on a carrot.", {("goat", "next_to", "carrot")}),
    ("A boy holding on to a pole.", {("boy", "next_to", "pole")}),
])
def test_on_of_a_verb_of_eating_or_gripping_is_beside(text, want):
    assert relations(text) == want


def test_full_of_a_class_word_for_named_things_places_nothing():
    assert relations("A sink and a shelf full of stuff.") == set()


def test_filled_right_after_a_noun_fills_that_noun():
    assert ("pen", "in", "box") in relations("A desk with a box full of pens.")
    assert ("pen", "in", "desk") not in relations("A desk with a box full of pens.")


def test_in_the_ground_and_things_joined_to_it_is_among_them():
    assert relations("A horse stands in the snow and some bushes.") == {("horse", "near", "bush")}
    assert relations("Bicycles parked on the sand and rocks.") == {("bicycle", "near", "rock")}
    assert relations("A cat on a bed and a chair.") == {("cat", "on", "bed"), ("cat", "on", "chair")}


def test_the_pitcher_of_a_ball_game_is_a_player():
    assert counts("The pitcher throws to the catcher near a batter.")["person"] == 3
    assert counts("A pitcher of lemonade stands on a table.")["pitcher"] == 1  # no game: the jug


@pytest.mark.parametrize(("text", "meat", "bird"), [
    # chicken cooked or served with other food is meat; a chicken that walks or eats is the bird
    ("Grilled chicken with potatoes on a tray.", 1, 0),
    ("A bowl of noodle soup with chicken.", 1, 0),
    ("A hen and a chicken pecking near a barn.", 0, 2),
    ("A chicken eating seeds next to a bowl.", 0, 1),
])
def test_chicken_with_food_is_meat(text, meat, bird):
    got = counts(text)
    assert (got["meat"], got["chicken"]) == (meat, bird), got


def test_a_different_role_is_a_different_person():
    assert counts("A surfer waves at the swimmer.")["person"] == 2  # "the swimmer" is not the surfer
    assert counts("A skier stands on a hill. The skier waves.")["person"] == 1


def test_an_infinitive_is_no_object():
    assert counts("Two boys wait on a dock ready to fish.")["fish"] == 0
    assert counts("A cat resting next to laptop.")["laptop"] == 1  # tagged an infinitive too, but a relation's


def test_waving_at_the_camera_shows_no_camera():
    assert counts("A girl waves at the camera next to a horse.") == Counter({"girl": 1, "horse": 1})
    assert "camera" in not_drawn("A girl waves at the camera next to a horse.")


def test_a_stop_light_is_a_traffic_light():
    assert counts("A stop light hangs over a taxi.")["traffic light"] == 1


def test_going_past_a_thing_is_near_it():
    assert ("person", "near", "bench") in relations("A jogger runs past a bench.")


def test_a_thing_hanging_on_a_post_is_on_it():
    assert relations("A clock hangs on a pole.") == {("clock", "on", "pole")}  # gripping needs "on to"


def test_a_class_word_with_examples_is_drawn_as_them():
    def pictured(text: str) -> Counter[str]:
        return Counter(e.label for e in parse_description(text, pictured=PICTURED).entities)

    assert pictured("A living room with furniture including a television.") == Counter({"tv": 1})
    assert "furniture" in {n.word for n in parse_description(
        "A living room with furniture including a television.", pictured=PICTURED).not_drawn}
    assert sum(pictured("A living room with furniture next to a television.").values()) > 1  # no examples: members


def test_glass_as_a_pane_or_a_material_is_no_drinking_glass():
    assert counts("A dog looks through the window glass.") == Counter({"dog": 1, "window": 1})
    assert counts("A goldfish swims in a glass bowl.")["wine glass"] == 0
    assert counts("A beer glass stands next to a plate.")["wine glass"] == 1  # a drinking glass by its kind


def test_a_soft_toy_is_a_teddy_bear():
    assert counts("A baby hugs a plush toy on a bed.") == Counter({"baby": 1, "teddy bear": 1, "bed": 1})
