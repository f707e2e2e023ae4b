"""Words read but not drawn, each with its reason: general words, abstract nouns, places, parts, the picture itself;
and what a description that names no object at all is told."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import parse_description
from tests.language.library_labels import PICTURED


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


def not_drawn(text: str) -> dict[str, str]:
    return {n.word: n.why for n in parse_description(text).not_drawn}


def relations(text: str) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames]


@pytest.mark.parametrize(("text", "word", "want", "why"), [
    ("A truck and other vehicles are parked by a tree.", "vehicles", ["truck", "tree"],
     "a class of things, drawn as the truck named"),
    ("A chair and some furniture in a corner.", "furniture", ["chair"], "a class of things, drawn as the chair named"),
    ("Several items sit on a bench.", "items", ["bench"], "too general to draw: name the items"),
    ("A dog lies down near some stuff.", "stuff", ["dog"], "too general to draw: name the stuff"),
])
def test_a_general_word_with_its_kind_named_or_no_kinds_is_not_drawn_and_says_why(text, word, want, why):
    assert labels(text) == want
    assert not_drawn(text)[word] == why


def test_a_general_word_is_never_the_theme_of_a_relation_when_its_kind_is_named():
    assert relations("A cat and other animals sleep next to the stuff.") == []
    assert relations("A boy rides a horse. Some animals are asleep.") == [("boy_1", "on", ("horse_1",))]


@pytest.mark.parametrize(("text", "want"), [
    ("A truck is parked on a hill. The vehicle is blue.", ["truck", "hill"]),  # the vehicle is the truck
    ("A cat naps on a sofa. The animal is asleep.", ["cat", "sofa"]),
    ("A cheese pizza dessert on a plate.", ["pizza", "plate"]),  # the compound names the kind
    ("Two horse statues in front of a house.", ["horse", "horse", "house"]),  # a representation shows its thing
    ("A statue of a dog beside a tree.", ["dog", "tree"]),
])
def test_where_the_text_names_the_kind_the_kind_wins(text, want):
    assert labels(text) == want
    assert not [w for w, why in not_drawn(text).items() if why.startswith("too general")]


def test_a_definite_general_word_names_the_thing_said_before_in_relations_too():
    assert relations("A bus stands still. A dog sleeps under the vehicle.") == [("dog_1", "under", ("bus_1",))]


@pytest.mark.parametrize(("text", "word"), [
    ("A poster about technology hangs above a desk.", "technology"),
    ("A road sign in three languages stands next to a car.", "languages"),
    ("A lamp adds brightness to a desk.", "brightness"),  # a quality, by its form
])
def test_abstract_nouns_name_no_thing(text, word):
    assert not_drawn(text)[word] == "names no thing to draw"
    assert word.rstrip("s") not in labels(text)


def test_an_abstract_noun_takes_no_relation():
    assert relations("A road sign in three languages.") == []


@pytest.mark.parametrize(("text", "word", "why"), [
    ("A giraffe walks around in the museum.", "museum", "names a place, not an object: name what is in it"),
    ("A bicycle stands inside a shop.", "shop", "names a place, not an object: name what is in it"),
    ("A dog waits at the entrance.", "entrance", "a part of a building, not drawn on its own"),
    ("A blue vase with white dots.", "dots", "a mark or pattern on a thing, not drawn on its own"),
    ("A bird with a long neck.", "neck", "a part of a body, drawn with the whole"),
    ("A pile of wood next to a dog.", "wood", "names what a thing is made of, not an object"),
    ("There are three cats in the snapshot.", "snapshot", "the picture itself, not a thing in it"),
    ("A boy in a blue jacket.", "jacket", "worn by the boy, not drawn on its own"),
])
def test_each_kind_of_word_left_out_has_its_reason(text, word, why):
    assert not_drawn(text)[word] == why


def test_places_take_no_relation():
    assert relations("A giraffe walks around in the zoo.") == []


def test_words_left_out_are_in_the_description_record():
    record = parse_description("A dog sniffs at some stuff.").to_dict()
    assert record["not_drawn"] == [{"word": "stuff", "why": "too general to draw: name the stuff", "sentence": 0}]


@pytest.mark.parametrize(("text", "says"), [
    # (a setting a backdrop draws is drawn alone: "the sand of the beach", tests/language/test_setting_alone.py)
    ("Nothing but darkness.", "'darkness' names no object and no setting a backdrop draws"),
    ("Far in the background.", "'background' names no object and no setting a backdrop draws"),
    ("Some stuff and a few items.", "'stuff': too general to draw: name the stuff"),
    ("A photo of a nice area.", "'photo': the picture itself"),
])
def test_a_description_without_objects_is_told_why(text, says):
    with pytest.raises(SketchbotInputError, match="no drawable object found") as err:
        parse_description(text)
    assert says in str(err.value)


@pytest.mark.parametrize(("text", "word"), [
    ("A cat is taking a nap on a rug.", "nap"),  # the object of a light verb
    ("A skater does a jump over a bench.", "jump"),
    ("A boy performs a stunt on a bicycle.", "stunt"),
    ("A dog waits for the throw next to a man.", "throw"),
])
def test_a_noun_that_names_an_act_is_no_thing(text, word):
    assert not_drawn(text)[word] == "names an act, not a thing to draw"
    assert word not in labels(text)


def test_a_light_verb_keeps_a_thing_it_takes():
    assert labels("A girl takes an apple from a bowl.") == ["girl", "apple", "bowl"]


def test_the_noun_of_a_verb_with_of_is_an_act():
    assert not_drawn("A man watches the cleaning of a bus.")["cleaning"] == "names an act, not a thing to draw"


@pytest.mark.parametrize(("text", "word"), [
    ("A zebra stands apart from the herd.", "herd"),
    ("Bananas hang in bunches above a bowl.", "bunches"),
])
def test_a_collective_noun_alone_names_a_group_not_its_members(text, word):
    assert not_drawn(text)[word] == "names a group, not the things in it"


def test_a_name_in_a_sentence_is_no_kind_of_thing():
    assert labels("A boat sails on the Danube past a tree.") == ["boat", "tree"]
    assert not_drawn("A boat sails on the Danube past a tree.")["danube"] == "a name, not a kind of thing to draw"
    assert labels("A is on B.") == ["a", "b"]  # letters naming objects stay


def test_a_number_word_as_a_noun_is_no_thing():
    assert labels("Two players give each other high fives.") == ["person", "person"]


@pytest.mark.parametrize(("text", "want"), [
    ("The kitchen was tidied and is ready.", ["refrigerator", "oven", "sink"]),
    ("A cosy bedroom.", ["bed", "lamp"]),
])
def test_a_room_named_with_nothing_in_it_is_drawn_as_its_usual_objects(text, want):
    d = parse_description(text)
    assert [e.label for e in d.entities] == want
    [note] = d.not_drawn
    assert note.why == f"names the room and nothing in it: drawn as its usual objects ({', '.join(want)})"


def test_a_room_with_an_object_named_in_it_gets_only_that_object():
    assert labels("A bathroom with a mirror on the wall.") == ["mirror"]


def test_a_room_whose_objects_have_no_picture_gets_its_usual_objects_too():
    # the towel has no picture in the library: it stays (reported missing), and the bathroom is drawn around it
    text = "A bathroom with a towel on the floor."
    assert [e.label for e in parse_description(text, pictured=PICTURED).entities] == ["towel", "toilet", "sink"]
    # which pictures there are is the scene stage's to say: told none, the language stage takes the towel as drawable
    assert labels(text) == ["towel"]
