"""Verbs the tagger reads as nouns leave their subject an object; people named by a role or a group are people."""

from __future__ import annotations

import pytest

from app.language import parse_description
from tests.language.library_labels import PICTURED


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


@pytest.mark.parametrize(("text", "want"), [
    ("Three zebras wander across a field.", ["zebra", "zebra", "zebra"]),
    ("Two elephants bathe in a river.", ["elephant", "elephant"]),
    ("Many geese fly over a boat.", ["bird", "bird", "bird", "bird", "boat"]),  # a goose is drawn as a bird
    ("Numerous cows graze and rest near a tree.", ["cow", "cow", "cow", "cow", "tree"]),
    ("The couple strolls along the beach.", ["person", "person"]),  # the subject the parse gives "strolls"
])
def test_a_verb_read_as_a_noun_after_its_plural_subject(text, want):
    assert labels(text) == want


def test_a_compound_after_a_plural_stays_a_thing():
    assert labels("Two sports cars.") == ["car", "car"]


@pytest.mark.parametrize(("text", "want"), [
    ("A smiling couple on a bench.", ["person", "person", "bench"]),
    ("Two couples dance next to a table.", ["person"] * 4 + ["table"]),
    ("A crowd watches a kite.", ["person"] * 4 + ["kite"]),
    ("A couple of dogs on a sofa.", ["dog", "dog", "sofa"]),  # with "of", the group counts what follows
])
def test_a_group_of_people_named_without_of_is_that_many_people(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Jockeys ride their horses.", ["person", "person", "horse", "horse"]),  # a capitalised plural, first
    ("A knight stands next to a horse.", ["person", "horse"]),
    ("City dwellers wait for a bus.", ["person", "person", "bus"]),
    ("An employee carries a box.", ["person", "box"]),
    ("The bride and groom cut a cake.", ["woman", "man", "cake"]),
])
def test_people_named_by_a_role_are_drawn_as_people(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A camera lens on a table.", ["camera", "table"]),  # "lens" is not the plural of "len"
    ("A glass with a cactus.", ["wine glass", "cactus"]),
])
def test_singulars_that_end_in_s_stay_whole(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A woman water skiing behind a boat.", ["woman", "boat"]),  # "water skiing" is what she does
    ("A boy body surfing near a girl.", ["boy", "girl"]),
])
def test_a_noun_before_an_activity_names_the_activity_not_the_doer(text, want):
    assert labels(text) == want


def test_a_second_verb_read_as_a_noun_after_and():
    assert labels("A small boy jumps and laughs.") == ["boy"]


def test_a_noun_the_tagger_calls_an_adjective_heads_its_phrase():
    assert labels("A white urinal attached to a wall.") == ["urinal"]


@pytest.mark.parametrize("text", ["A urinal next to a sink.", "A white urinal next to a bathtub."])
def test_a_noun_tagged_an_adjective_of_next_is_still_the_thing(text):
    # the parse makes "next" the phrase's head, its determiner and the thing (tagged an adjective) hang on it
    d = parse_description(text, pictured=PICTURED)  # (the urinal is a pictured label, not one of the lexicon's)
    assert [e.label for e in d.entities][0] == "urinal" and len(d.entities) == 2
    assert [(f.agent, f.relation.value) for f in d.frames] == [("urinal_1", "next_to")]


@pytest.mark.parametrize(("text", "want"), [
    ("A canoe and a yacht.", ["boat", "boat"]),
    ("An iPhone on a desk.", ["cell phone", "desk"]),
    ("A male rides a horse.", ["man", "horse"]),
    ("A bouquet in a vase.", ["flower", "vase"]),
])
def test_kinds_the_library_draws_under_another_name(text, want):
    assert labels(text) == want


def test_a_captions_first_noun_tagged_a_command_is_a_noun():
    assert labels("Clock with a red face on a tower.")[0] == "clock"


def test_a_setting_spelt_as_two_words_is_the_setting():
    d = parse_description("A boy stands on a side walk next to a bench.")
    assert [e.label for e in d.entities] == ["boy", "bench"] and d.context == "road"


@pytest.mark.parametrize(("text", "want"), [
    ("A cat and a dog sleep on the sofa.", ["cat", "dog", "sofa"]),
    ("A horse and a cow graze in a field.", ["horse", "cow"]),
])
def test_a_verb_after_two_things_joined_by_and_is_their_verb(text, want):
    # spaCy reads these without a verb ("dog sleep" a compound joined to "cat"): the second thing is kept
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("An oven next to a chair.", ["oven", "chair"]),  # spaCy: "oven" an adjective, "next" the phrase's head
    ("A white urinal mounted to a bathroom wall.", ["urinal"]),
])
def test_a_relation_word_tagged_an_adjective_is_no_object(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a pictured animal the tagger calls an adjective, its verb in -s read as the plural head of "a ... waits": the
    # singular's "a" does not agree with a plural, so the -s word is the verb
    ("A grasshopper waits near a bench.", ["grasshopper", "bench"]),
    ("A grasshopper rests near a log.", ["grasshopper", "log"]),
])
def test_a_singular_before_a_verb_in_s_read_as_a_plural_noun(text, want):
    d = parse_description(text, pictured=PICTURED)
    assert [e.label for e in d.entities] == want
