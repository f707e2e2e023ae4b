"""The frames of holding and carrying verbs (issue 12, "interactions that need contact"): every thing joined by
"and" to what is held is held, each clause's holder holds its own things, what a ridden animal or a vehicle
carries is on it (a person or an animal riding it, as "rides" reads), and a holding participle the tagger hangs
on a thing belongs to the person beside it. Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.language.relations import is_holding


def relations(text: str) -> set[tuple[str, str, tuple[str, ...]]]:
    return {(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames}


def held(text: str) -> set[tuple[str, str, str]]:
    """(thing, relation, holder) of each holding frame."""
    return {(f.agent, f.relation.value, f.themes[0]) for f in parse_description(text).frames if is_holding(f.verb)}


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A boy is holding a cup and a book.", {("cup_1", "next_to", "boy_1"), ("book_1", "next_to", "boy_1")}),
        ("An old woman carries a suitcase and an umbrella.",
         {("suitcase_1", "next_to", "woman_1"), ("umbrella_1", "above", "woman_1")}),
        ("A girl holding an apple and a banana smiles.",
         {("apple_1", "next_to", "girl_1"), ("banana_1", "next_to", "girl_1")}),
        ("The man carries a basket, a bag and a box.",
         {("basket_1", "next_to", "man_1"), ("bag_1", "next_to", "man_1"), ("box_1", "next_to", "man_1")}),
        ("A woman holds two cups and a plate.",
         {("cup_1", "next_to", "woman_1"), ("cup_2", "next_to", "woman_1"), ("plate_1", "next_to", "woman_1")}),
        ("A woman carries a bag and a baby.", {("bag_1", "next_to", "woman_1"), ("baby_1", "next_to", "woman_1")}),
        ("A monkey holds a banana and an orange.",
         {("banana_1", "next_to", "monkey_1"), ("orange_1", "next_to", "monkey_1")}),
        ("A tray holds a cup and a spoon.", {("cup_1", "on", "tray_1"), ("spoon_1", "on", "tray_1")}),
    ],
)
def test_every_thing_joined_to_what_is_held_is_held(text: str, want: set[tuple[str, str, str]]) -> None:
    assert held(text) == want


@pytest.mark.parametrize(
    ("text", "holder", "free"),
    [
        # a phrase that begins a clause of its own, or a grown person beside the holder, is not held
        ("A man holds a cup and a woman sits on a bench.", "man_1", "woman_1"),
        ("A woman holding a book and a man.", "woman_1", "man_1"),
        ("A girl carries a box and a boy sitting on a chair.", "girl_1", "boy_1"),
    ],
)
def test_a_joined_phrase_of_its_own_is_not_held(text: str, holder: str, free: str) -> None:
    got = held(text)
    assert got and all(h == holder for _, _, h in got), got
    assert all(t != free for t, _, _ in got), got


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # the tagger takes the second subject for a conjunct of the first object
        ("A boy carries a bag and a girl carries a box.",
         {("bag_1", "next_to", "boy_1"), ("box_1", "next_to", "girl_1")}),
        ("A man carries a bag and a boy carries a kite.",
         {("bag_1", "next_to", "man_1"), ("kite_1", "above", "boy_1")}),
        # (parsed right already: stays right)
        ("A boy holds an umbrella and a girl is holding a cup.",
         {("umbrella_1", "above", "boy_1"), ("cup_1", "next_to", "girl_1")}),
        ("A man holds a book and a woman holds a cup and a plate.",
         {("book_1", "next_to", "man_1"), ("cup_1", "next_to", "woman_1"), ("plate_1", "next_to", "woman_1")}),
    ],
)
def test_each_clause_s_holder_holds_its_own_things(text: str, want: set[tuple[str, str, str]]) -> None:
    assert held(text) == want


def test_each_clause_s_subject_for_other_verbs_too() -> None:
    got = relations("A woman walks a dog and a man walks a horse.")
    assert {("woman_1", "next_to", ("dog_1",)), ("man_1", "next_to", ("horse_1",))} <= got
    assert ("woman_1", "next_to", ("horse_1",)) not in got


@pytest.mark.parametrize(
    ("carried", "ridden"),
    [
        ("An elephant carries a girl.", "A girl rides an elephant."),
        ("A donkey is carrying an old man.", "An old man is riding a donkey."),
        ("Two camels carry two boys.", "Two boys ride two camels."),
        ("A motorcycle carrying a woman.", "A woman riding a motorcycle."),
        ("A horse carries a monkey.", "A monkey rides a horse."),
    ],
)
def test_a_ridden_animal_or_vehicle_carrying_someone_is_ridden(carried: str, ridden: str) -> None:
    assert relations(carried) == relations(ridden)
    assert not held(carried)  # no hand holds the rider


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A donkey carries two bags.", {("bag_1", "on", "donkey_1"), ("bag_2", "on", "donkey_1")}),
        ("A truck carrying three boxes.", {(f"box_{k}", "on", "truck_1") for k in (1, 2, 3)}),
    ],
)
def test_the_load_of_a_ridden_animal_or_vehicle_is_on_it(text: str, want: set[tuple[str, str, str]]) -> None:
    assert held(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A man carries a dog.", {("dog_1", "next_to", "man_1")}),
        ("A woman is carrying a little boy.", {("boy_1", "next_to", "woman_1")}),
        ("A girl holds a puppy and a kitten.", {("dog_1", "next_to", "girl_1"), ("cat_1", "next_to", "girl_1")}),
        # an animal that holds a thing holds it as a person does; only what it carries is on its back
        ("A horse holds a flower.", {("flower_1", "next_to", "horse_1")}),
    ],
)
def test_a_person_carrying_someone_still_holds_them(text: str, want: set[tuple[str, str, str]]) -> None:
    assert held(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # (lower case, no full stop: the tagger hangs the participle on the thing then)
        ("a man sitting in a truck holding a phone", ("cell_phone_1", "next_to", "man_1")),
        ("A woman sitting on a sofa holding a cup.", ("cup_1", "next_to", "woman_1")),
        ("A man standing in a boat holding a fishing rod.", ("rod_1", "next_to", "man_1")),
        ("a woman lying on a bed holding a book", ("book_1", "next_to", "woman_1")),
        ("a girl sitting in a chair holding a doll", ("doll_1", "next_to", "girl_1")),
    ],
)
def test_a_holding_participle_hung_on_a_thing_is_the_person_s(text: str, want: tuple[str, str, str]) -> None:
    assert held(text) == {want}


def test_a_container_beside_a_person_still_holds_its_contents() -> None:
    assert ("bottle_1", "in", "box_1") in held("A man next to a box holding a bottle.")
