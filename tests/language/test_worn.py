"""Worn things (app.language.worn): a worn thing the library draws (lexicon WORN_PLACES) is one frame, the thing
"on" its wearer with the verb "worn", whatever the phrasing ("wearing", "in", "with ... on", listed after a worn
clothing word); clothes are reported, not drawn; a thing only held, or lying somewhere, is not worn. Own
sentences."""

from __future__ import annotations

import pytest

from app.language import lexicon as lx
from app.language import parse_description
from app.language.worn import WEARING, is_worn_frame
from tests.language.library_labels import PICTURED


def _worn(text: str) -> list[tuple[str, str]]:
    d = parse_description(text, pictured=PICTURED)
    label = {e.id: e.label for e in d.entities}
    return sorted((label[f.agent], label[f.themes[0]]) for f in d.frames if is_worn_frame(f))


@pytest.mark.parametrize(("text", "worn"), [
    ("A man wearing a tie.", [("tie", "man")]),
    ("An old woman wearing a straw hat and sunglasses.", [("hat", "woman"), ("sunglasses", "woman")]),
    ("A schoolboy wearing a backpack waits for the bus.", [("backpack", "boy")]),
    ("A skier wearing a red helmet.", [("helmet", "person")]),
    ("A girl in glasses.", [("glasses", "girl")]),
    ("A cowboy with his hat on.", [("hat", "man")]),
    ("A boy on a bike with a red helmet on.", [("helmet", "boy")]),
    ("A train in a tiny hat.", [("hat", "train")]),
    ("A man in a suit and tie.", [("tie", "man")]),
    ("A little dog wearing a party hat.", [("hat", "dog")]),
    ("A boy in a baseball cap rides a bike.", [("cap", "boy")]),
    ("The queen is wearing a crown.", [("crown", "woman")]),
    ("She is wearing glasses.", [("glasses", "woman")]),
])
def test_a_drawn_worn_thing_is_on_its_wearer(text: str, worn: list[tuple[str, str]]) -> None:
    assert _worn(text) == worn


def test_each_of_several_wearers_wears_one() -> None:
    d = parse_description("A man and a woman wearing hats.", pictured=PICTURED)
    frames = [f for f in d.frames if is_worn_frame(f)]
    assert sorted(f.themes[0] for f in frames) == ["man_1", "woman_1"]
    assert len({f.agent for f in frames}) == 2


def test_a_worn_thing_has_no_other_place_and_does_not_act() -> None:
    """The worn frame is the worn thing's only one; an -ing form the parse hangs on it is its wearer's."""
    d = parse_description("A man wearing a tie riding a horse.", pictured=PICTURED)
    label = {e.id: e.label for e in d.entities}
    said = sorted((label[f.agent], f.relation.value, label[f.themes[0]]) for f in d.frames)
    assert said == [("man", "on", "horse"), ("tie", "on", "man")]


@pytest.mark.parametrize("text", [
    "A hat on a table next to a man.",
    "A man holding a hat.",
    "A backpack lies on the grass beside a girl.",
    "A woman sells sunglasses.",
])
def test_a_thing_not_worn_is_not_on_anyone(text: str) -> None:
    assert _worn(text) == []


@pytest.mark.parametrize(("text", "word"), [
    ("A man in a blue shirt and jeans.", "shirt"),
    ("A girl wearing a scarf.", "scarf"),
    ("A diver wearing goggles.", "goggles"),
])
def test_worn_clothes_are_reported_not_drawn(text: str, word: str) -> None:
    d = parse_description(text, pictured=PICTURED)
    assert any(n.word == word and n.why.startswith("worn by") for n in d.not_drawn), d.not_drawn
    assert not [e for e in d.entities if e.label == word]


def test_one_table_says_what_is_drawn_worn_and_every_drawn_one_has_a_picture() -> None:
    """WORN_PLACES is the rule: every label of it has a library picture and a place; no reported clothing word is
    in it."""
    assert set(lx.WORN_PLACES.values()) <= {"head", "eyes", "neck", "back"}
    assert not set(lx.WORN_PLACES) & lx.WORN_NOUNS
    for label in lx.WORN_PLACES:
        assert label in PICTURED or label == "cap", label  # (the library's hat is named "cap" too)
    assert WEARING == "worn"
