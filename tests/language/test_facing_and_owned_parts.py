"""Which way the text turns an object (towards, away from, to a side), a verb the tagger read as a plural noun
after a subject the lexicon does not know, and body parts: counted as their owners ("two hands" are one person's)
and, when owned, reported as drawn with the owner, never silently lost. Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description


def facings(text: str) -> set[tuple[str, str | None, bool, str | None]]:
    return {(f.agent, f.toward, f.away, f.side) for f in parse_description(text).facings}


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


def not_drawn(text: str) -> dict[str, str]:
    return {n.word: n.why for n in parse_description(text).not_drawn}


# --- facing ------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A goat faces an old tractor.", {("goat_1", "tractor_1", False, None)}),
        ("A woman watches a sailboat from the pier.", {("woman_1", "boat_1", False, None)}),
        ("a little girl gazing at a kite", {("girl_1", "kite_1", False, None)}),
        ("The boy who is staring at the pig holds a bucket.", {("boy_1", "pig_1", False, None)}),
        ("A cow walks towards a red barn door.", {("cow_1", "door_1", False, None)}),
        ("An armchair facing the television.", {("chair_1", "tv_1", False, None)}),
        ("A sheep stands turned away from the dog.", {("sheep_1", "dog_1", True, None)}),
        ("A man on a bench looks to the right.", {("man_1", None, False, "right")}),
        ("The truck faces left.", {("truck_1", None, False, "left")}),
        # every subject of the verb turns
        ("A horse and a donkey look at the farmer.",
         {("horse_1", "person_1", False, None), ("donkey_1", "person_1", False, None)}),
        # a verb aimed at its "at" object turns the agent to it
        ("A goose hisses at a jogger.", {("bird_1", "person_1", False, None)}),
        ("A boy throws a ball at a puppy.", {("boy_1", "dog_1", False, None)}),
        # each faces the other
        ("A goat and a cow stare at each other.", {("goat_1", "cow_1", False, None), ("cow_1", "goat_1", False, None)}),
        ("Two dogs sniff at each other.", {("dog_1", "dog_2", False, None), ("dog_2", "dog_1", False, None)}),
        # one who hauls faces away from what it pulls along, and what it pulls (its pole, its front) faces it
        ("A pony pulls a small cart.", {("horse_1", "cart_1", True, None), ("cart_1", "horse_1", False, None)}),
        ("A tow truck is towing a white van.", {("truck_1", "van_1", True, None), ("van_1", "truck_1", False, None)}),
        ("A boy drags his wagon up the hill.", {("boy_1", "wagon_1", True, None), ("wagon_1", "boy_1", False, None)}),
        # ... not what one pulls towards oneself
        ("A sailor pulls a rope.", set()),
        ("A girl pulls the door of the barn.", set()),
    ],
)
def test_facing_is_read(text, want):
    assert facings(text) == want


@pytest.mark.parametrize(
    "text",
    [
        "A cat sits to the left of a lamp.",  # a place, not a facing
        "A dog sits next to a ball.",
        "A man points a hose at nothing in particular.",  # no object to face
        "A bird flies over a lake.",
    ],
)
def test_no_facing_where_none_is_said(text):
    assert facings(text) == set()


def test_a_facing_is_no_relation_frame():
    d = parse_description("A rabbit stares at a carrot.")
    assert d.frames == ()  # the rabbit may be anywhere; only its turn is said
    assert [(f.agent, f.toward) for f in d.facings] == [("rabbit_1", "carrot_1")]
    assert d.to_dict()["facings"][0]["toward"] == "carrot_1"


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("A grandmother knits beside a fireplace.", "woman"),
        ("A grandfather sits on a sofa.", "man"),
        ("A waiter carries a tray.", "man"),
        ("An astronaut stands next to a rocket.", "person"),
    ],
)
def test_kin_and_role_words_are_people(text, label):
    assert labels(text)[0] == label


# --- a verb read as a plural noun after a subject the lexicon does not know ------------------------------------
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A fox sniffs at a sleeping rabbit.", ["fox", "rabbit"]),
        ("A woman with a green scarf waves at a bus.", ["woman", "scarf", "bus"]),
        ("A heron wades near a rowing boat.", ["bird", "boat"]),  # (a heron is drawn as a bird)
    ],
)
def test_verb_after_unknown_subject_is_a_verb(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(
    ("text", "count"),
    [
        ("A dozen eggs sit in a bowl.", 12),  # a measure word before a plural is its count, not a subject
        ("A pair of socks lie on a bed.", 2),
    ],
)
def test_quantity_before_a_plural_stays_a_quantity(text, count):
    first = labels(text)[0]
    assert labels(text).count(first) == count


# --- body parts ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "people"),
    [
        ("Two hands cradle a small sparrow.", 1),  # a pair of hands: one person, however many
        ("Two hands are holding a baby bird.", 1),  # the baby bird owns no hands
        ("Four hands reach for a birthday cake.", 2),
        ("A single hand holds a pencil.", 1),
        ("Three feet stick out from under a blanket.", 2),
    ],
)
def test_unowned_parts_are_counted_as_their_owners(text, people):
    d = parse_description(text)
    assert sum(e.label == "person" for e in d.entities) == people
    assert any(w in ("hand", "hands", "feet") for w in not_drawn(text))


@pytest.mark.parametrize(
    ("text", "word"),
    [
        ("She holds a lantern in her left hand.", "hand"),
        ("A boy carries a jar in one hand.", "hand"),
        ("He rests his feet on a stool.", "feet"),
        ("The giraffe's tongue reaches a leaf.", "tongue"),
        ("The lamp's shade is above a book.", "shade"),
        ("The bicycle's seat is next to a helmet.", "seat"),
    ],
)
def test_an_owned_part_is_reported_not_lost(text, word):
    assert word in not_drawn(text)
    assert "drawn with the whole" in not_drawn(text)[word]


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("The giraffe's tongue reaches a leaf.", "a part of a body"),
        ("A cat licks its paw on a rug.", "a part of a body"),
        ("The bicycle's seat is next to a helmet.", "a part of a thing"),
    ],
)
def test_a_part_is_said_to_be_of_a_body_or_of_a_thing(text, why):
    assert any(v.startswith(why) for v in not_drawn(text).values())


@pytest.mark.parametrize(
    "text",
    [
        "A ladder ten feet tall leans on a shed.",  # a measure
        "On the other hand, a dog naps on a rug.",  # an idiom
    ],
)
def test_measures_and_idioms_are_no_body_parts(text):
    assert "person" not in labels(text)
    assert not any(w in ("feet", "hand") for w in not_drawn(text))


# --- a "she" or "he" with no one to refer to is a person of its own -----------------------------------------------
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("She puts her feet up on a stool.", ["woman", "chair"]),  # (a stool is drawn as a chair)
        ("He leans against a lamp post.", ["man", "street light"]),
        ("A teapot sits on a tray. She pours from it.", ["teapot", "tray", "woman"]),
    ],
)
def test_a_pronoun_with_nobody_to_name_is_a_person(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(
    "text",
    [
        "A horse shakes his mane.",  # the horse's
        "A hen sits with her chicks.",
        "A boy runs. He is happy.",  # the boy
    ],
)
def test_a_pronoun_that_names_someone_adds_nobody(text):
    assert "man" not in labels(text) and "woman" not in labels(text)


def test_an_implied_person_turns():
    assert facings("She glances at a clock.") == {("woman_1", "clock_1", False, None)}


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A giraffe bends down to look at a small boy.", {("giraffe_1", "boy_1", False, None)}),
        ("Two cows stand face to face.", {("cow_1", "cow_2", False, None), ("cow_2", "cow_1", False, None)}),
    ],
)
def test_facing_through_another_verb_and_face_to_face(text, want):
    assert facings(text) == want
