"""Causes of descriptions drawn as nothing or with a wrong relation, found on public captions (issue 12), each
tested with sentences of our own:

- a hand or a pair of feet with no owner named is a person (the rest of the person is out of the picture);
- a part of a place or a setting that is not drawn ("the door of the barn yard") is drawn itself;
- an animal or a person "with" another is beside it even when the parse hangs "with" on a thing in between;
- "it" after "a street with ..." is the street: no frame to the thing before it.
"""

from __future__ import annotations

import pytest

from app.language import lexicon as lx
from app.language import parse_description
from tests.language.library_labels import PICTURED


def read(text: str):
    return parse_description(text, pictured=PICTURED)


def labels(text: str) -> list[str]:
    return [e.label for e in read(text).entities]


def frames(text: str) -> set[tuple[str, str, tuple[str, ...]]]:
    return {(f.agent, f.relation.value, f.themes) for f in read(text).frames}


# --- a body part with no owner named: a person -------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "others"),
    [
        ("A hand reaching for a cup of tea.", ["cup"]),
        ("Fingers hold a pencil over a notebook.", ["pencil", "book"]),
        ("A pair of legs sticking out of a tent.", ["tent"]),
        ("Hands clapping near a birthday cake.", ["cake"]),
    ],
)
def test_a_body_part_with_no_owner_is_one_person(text, others):
    got = labels(text)
    assert got.count("person") == 1  # however many hands or legs: one person, not one per part
    assert sorted(x for x in got if x != "person") == sorted(others)
    word = next(n for n in read(text).not_drawn if n.why == lx.NotDrawnKind.BODY_PART_OWNER)
    assert word.word in text.lower()


def test_the_person_a_part_stands_for_takes_the_parts_relations():
    d = read("A hand rests on a laptop.")
    person = next(e.id for e in d.entities if e.label == "person")
    laptop = next(e.id for e in d.entities if e.label == "laptop")
    assert (person, "on", (laptop,)) in {(f.agent, f.relation.value, f.themes) for f in d.frames}


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A woman holds a mug in one hand.", ["woman", "cup"]),  # her hand
        ("A boy waves his hand at a bus.", ["boy", "bus"]),  # his
        ("A hand reaches for a donut. The girl is hungry.", ["donut", "girl"]),  # the owner said later
        ("A dog lifts a paw next to a ball.", ["dog", "ball"]),  # an animal's part
        ("The wall is ten feet tall behind a chair.", ["chair"]),  # a measure
    ],
)
def test_a_body_part_whose_owner_is_named_or_which_is_a_measure_adds_no_person(text, want):
    assert labels(text) == want


@pytest.mark.parametrize("text", ["Clock hands show noon on a tower.", "Table legs are next to a dog.",
                                  "The statue arms point to a tree."])
def test_a_part_a_noun_before_it_owns_adds_no_person(text):
    # a clock's hands, a table's legs: the compound names the owner
    assert "person" not in labels(text)


# --- a part of a place that is not drawn: the part ---------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "part"),
    [
        ("Looking through the windows of the museum.", "window"),
        ("The door of the hotel is open.", "door"),
    ],
)
def test_a_part_of_a_place_not_drawn_is_drawn_itself(text, part):
    assert part in labels(text)


def test_a_part_of_a_thing_is_still_drawn_as_the_thing():
    assert labels("The window of a truck is dirty.") == ["truck"]


def test_a_part_of_a_place_with_no_picture_stays_not_drawn():
    # the library has a picture of windows, not of chimneys: the chimney of the station draws nothing
    assert "chimney" not in PICTURED
    with pytest.raises(Exception, match="no drawable object"):
        read("The chimney of the station.")


# --- "with" a companion, over a thing in between -----------------------------------------------------------------
def test_an_animal_with_its_young_past_a_thing_in_between():
    d = read("A horse trotting past bushes with a foal.")
    horse, foal = (e.id for e in d.entities if e.label == "horse")
    # the foal is beside the horse, not beside the bushes
    assert (foal, "next_to", (horse,)) in {(f.agent, f.relation.value, f.themes) for f in d.frames}


@pytest.mark.parametrize("text", ["A man walking next to a fence with a dog.",
                                  "A woman jogging along a fence with a dog."])
def test_a_person_with_an_animal_past_a_thing_in_between(text):
    d = read(text)
    person = d.entities[0].id
    dog = next(e.id for e in d.entities if e.label == "dog")
    assert (dog, "next_to", (person,)) in {(f.agent, f.relation.value, f.themes) for f in d.frames}


def test_a_thing_with_an_animal_is_still_no_companion():
    d = read("A sofa next to a lamp with a cat.")
    ids = {e.label: e.id for e in d.entities}
    assert not any(f.agent == ids["cat"] and f.relation.value == "next_to" for f in d.frames)


# --- "it" after an outdoor setting's "with" ----------------------------------------------------------------------
def test_it_after_a_setting_with_is_the_setting():
    # the bus drives on the road, not on the mailbox
    d = read("A mailbox next to a road with a bus driving on it.")
    ids = {e.label: e.id for e in d.entities}
    assert not any(f.agent == ids["bus"] and ids["mailbox"] in f.themes for f in d.frames)


def test_it_after_a_room_with_is_the_thing():
    # nothing is on a kitchen: the cat is on the counter
    d = read("A counter in a kitchen with a cat on it.")
    ids = {e.label: e.id for e in d.entities}
    assert (ids["cat"], "on", (ids["counter"],)) in {(f.agent, f.relation.value, f.themes) for f in d.frames}


def test_a_relation_a_setting_cannot_hold_keeps_the_thing():
    # nothing is under a park: the cat is under the bench
    d = read("A bench in a park with a cat under it.")
    ids = {e.label: e.id for e in d.entities}
    assert (ids["cat"], "under", (ids["bench"],)) in {(f.agent, f.relation.value, f.themes) for f in d.frames}


# --- a side relation of a thing in or on a small holder is the holder's too, and the other way round -------------
def _ids(d):
    return {e.label: e.id for e in d.entities}


@pytest.mark.parametrize(
    ("text", "holder", "held", "relation", "other"),
    [
        ("A candle in a jar stands next to a clock.", "jar", "candle", "next_to", "clock"),  # held -> holder
        ("A sandwich on a plate to the left of a cup.", "plate", "sandwich", "left_of", "cup"),
        ("A basket holding a kitten is near a lamp.", "basket", "cat", "near", "lamp"),  # holder -> the one held
    ],
)
def test_a_side_relation_of_a_held_thing_is_its_holders_too(text, holder, held, relation, other):
    d = read(text)
    ids = _ids(d)
    got = {(f.agent, f.relation.value, f.themes) for f in d.frames}
    assert (ids[holder], relation, (ids[other],)) in got
    assert (ids[held], relation, (ids[other],)) in got


def test_a_large_support_does_not_pass_its_side_relations_on():
    # the dog is next to the lamp; the bed it lies on need not be
    d = read("A dog lies on a bed next to a lamp.")
    ids = _ids(d)
    assert not any(f.agent == ids["bed"] and ids["lamp"] in f.themes for f in d.frames)


def test_several_things_in_a_holder_do_not_each_take_the_holders_side_relation():
    d = read("A box holding three apples next to a sofa.")
    ids = {e.id for e in d.entities if e.label == "apple"}
    assert len(ids) == 3
    sofa = _ids(d)["sofa"]
    assert not any(f.agent in ids and f.themes == (sofa,) for f in d.frames)
