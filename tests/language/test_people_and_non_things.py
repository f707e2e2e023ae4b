"""Words that name a person, words that name no thing to draw, and what a placement verb places."""

from __future__ import annotations

import pytest

from app.language import parse_description


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


def relations(text: str) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames]


@pytest.mark.parametrize(("text", "want"), [
    ("Someone is sitting on a bench.", ["person", "bench"]),
    ("Somebody rides a bicycle.", ["person", "bicycle"]),
])
def test_indefinite_pronouns_name_a_person(text, want):
    assert labels(text) == want


def test_someone_sitting_on_a_bench_is_on_it():
    assert relations("Someone is sitting on a bench.") == [("person_1", "on", ("bench_1",))]


@pytest.mark.parametrize(("text", "want"), [
    ("There are two buses in the photo.", ["bus", "bus"]),
    ("This image shows a cat next to a chair.", ["cat", "chair"]),
    ("A photograph of three horses.", ["horse", "horse", "horse"]),
    ("A cup on display.", ["cup"]),
    ("A snapshot of a boat.", ["boat"]),
])
def test_the_picture_itself_is_not_a_thing_in_it(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A bathroom where someone has placed a chair next to a toilet.", [("chair_1", "next_to", ("toilet_1",))]),
    ("A man puts a cup on the table.", [("cup_1", "on", ("table_1",))]),
    ("put the cat on the sofa", [("cat_1", "on", ("sofa_1",))]),
])
def test_a_placement_verb_places_its_object_not_its_subject(text, want):
    assert relations(text) == want


def test_a_subject_that_moves_itself_keeps_the_relation():
    assert relations("A man is standing next to a car.") == [("man_1", "next_to", ("car_1",))]


@pytest.mark.parametrize(("text", "want"), [
    ("A horse grazes.", ["horse"]),
    ("A brown dog sleeps on a sofa.", ["dog", "sofa"]),
    ("A man skis down a hill.", ["man", "hill"]),
])
def test_a_verb_the_tagger_read_as_a_plural_noun_leaves_the_subject(text, want):
    """"A horse grazes": a singular article, a known singular noun, then a plural is subject and verb."""
    assert labels(text) == want


def test_a_plural_after_a_plural_subject_is_left_to_the_parse():
    assert labels("Two cups are on the table.") == ["cup", "cup", "table"]


@pytest.mark.parametrize(("text", "want"), [
    ("A skier goes down a hill.", ["person", "hill", "skis"]),  # and the skis the role implies (instruments)
    ("A policeman stands next to a car.", ["man", "car"]),
    ("A waitress carries a cup.", ["woman", "cup"]),
])
def test_people_named_by_what_they_do_are_drawn_as_people(text, want):
    assert labels(text) == want


def test_plurals_of_sibilant_nouns_lose_es():
    assert labels("Three boxes and two benches.") == ["box", "box", "box", "bench", "bench"]
    assert labels("Prizes on a table") == ["prize", "prize", "table"]


@pytest.mark.parametrize(("text", "want"), [
    ("A cup of coffee sits on a desk.", {"cup": 1, "desk": 1}),
    ("A bowl of fruit salad is on the table.", {"bowl": 1, "table": 1}),
    ("Two glasses of wine are on a table.", {"wine glass": 2, "table": 1}),
    ("A basket of apples.", {"basket": 1, "apple": 2}),
    ("The bowl of a toilet.", {"toilet": 1}),
])
def test_a_container_of_contents_is_one_container(text, want):
    from collections import Counter

    assert dict(Counter(labels(text))) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A man wearing glasses reads a book.", ["man", "glasses", "book"]),
    ("A large white sheep stands in a field.", ["sheep"]),
    ("A pair of scissors is next to a book.", ["scissors", "book"]),
    ("Three sheep graze near a cow.", ["sheep", "sheep", "sheep", "cow"]),
    ("Two sheep dogs.", ["dog", "dog"]),
])
def test_nouns_that_name_one_thing_in_the_plural_form(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("There are two buss on the road.", ["bus", "bus"]),
    ("Three dogz run after a cat.", ["dog", "dog", "dog", "cat"]),
])
def test_a_misspelt_plural_is_read_as_the_obvious_word(text, want):
    description = parse_description(text)
    assert [e.label for e in description.entities] == want
    assert any(w in description.entities[0].text for w in ("buss", "dogz"))  # the words as written stay


@pytest.mark.parametrize("text", ["A kiss on a bench.", "A dress on a chair.", "A bass guitar."])
def test_words_that_only_end_like_a_plural_are_left_alone(text):
    assert "bus" not in labels(text) and "bas" not in labels(text)


@pytest.mark.parametrize(("text", "want"), [
    ("A man waits at the bus stop.", ["man", "bus stop"]),  # not a stop sign
    ("A pair of flip flops lies next to a surfboard.", ["flip flops", "surfboard"]),
    ("A broccoli is underneath an orange.", ["broccoli", "orange"]),
])
def test_word_senses_and_mass_nouns(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A man wearing a red shirt stands next to a bus.", ["man", "bus"]),
    ("A woman in a blue dress sits on a bench.", ["woman", "bench"]),
    ("A man in a suit and tie.", ["man", "tie"]),  # a tie is one of COCO's objects: it stays
])
def test_clothes_a_person_wears_are_drawn_with_the_person(text, want):
    assert labels(text) == want


def test_clothes_nobody_wears_are_things():
    assert labels("A shirt on a chair.") == ["shirt", "chair"]
    assert labels("A man in a car.") == ["man", "car"]
