"""Things used in the hand are held (app.language.in_hand): the verb's "person next to thing" becomes the holding
frame, so the layout puts the thing at the hand and the scene draws it touching. Own sentences."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.language.in_hand import verb_lemma
from app.language.relations import is_holding
from tests.language.readings import relations


@pytest.mark.parametrize(("text", "held", "holder"), [
    ("An old man reads a magazine.", "magazine", "man"),
    ("A lady reading the menu in a cafe.", "menu", "woman"),
    ("A toddler eats an ice cream.", "ice cream", "child"),
    ("A kid biting into an apple.", "apple", "child"),
    ("A man talks on his phone in the street.", "cell phone", "man"),
    ("A teenage girl texting on a cell phone.", "cell phone", "girl"),
    ("A woman sipping a beer on a terrace.", "beer", "woman"),
    ("A boy is licking a lollipop.", "lollipop", "boy"),
    ("A man plays a guitar on a stool.", "guitar", "man"),
    ("A girl waving a flag.", "flag", "girl"),
])
def test_a_thing_used_in_the_hand_is_held(text: str, held: str, holder: str) -> None:
    d = parse_description(text)
    label = {e.id: e.label for e in d.entities}
    frames = [f for f in d.frames if label[f.agent] == held and label[f.themes[0]] == holder]
    assert frames and all(is_holding(f.verb) and f.relation.value == "next_to" for f in frames), d.frames
    assert not any(label[f.agent] == holder and label[f.themes[0]] == held for f in d.frames)


@pytest.mark.parametrize(("text", "kept"), [
    # used but not held: the person stays beside it (or the frame says where)
    ("A man reading a street sign.", ("man", "next_to", "sign")),
    ("A woman eating a big cake.", ("woman", "next_to", "cake")),
    ("A dog eating a banana.", ("dog", "next_to", "banana")),
])
def test_what_is_not_held_in_the_hand_keeps_its_frame(text: str, kept: tuple[str, str, str]) -> None:
    assert kept in relations(text)


@pytest.mark.parametrize(("verb", "lemma"), [("reads", "read"), ("reading", "read"), ("ate", None),
                                              ("eating", "eat"), ("waving", "wave"), ("swinging", "swing"),
                                              ("talked", "talk"), ("texting", "text"), ("sips", "sip"),
                                              ("sitting", None), (None, None)])
def test_verb_lemmas(verb: str | None, lemma: str | None) -> None:
    assert verb_lemma(verb) == lemma


@pytest.mark.parametrize(("text", "holder", "held", "seat"), [
    ("An old man reads a newspaper on a park bench.", "man", "newspaper", "bench"),
    ("A woman eating a donut on the sofa.", "woman", "donut", "sofa"),
    ("A teenager plays a guitar on his bed.", "person", "guitar", "bed"),
    ("A grandmother holding a teacup on an armchair.", "woman", "cup", "chair"),
])
def test_the_one_using_a_thing_on_a_seat_sits_on_it(text: str, holder: str, held: str, seat: str) -> None:
    # the parse hangs "on a park bench" on the newspaper: the paper is in his hands, and he is on the bench
    rels = relations(text)
    assert (holder, "on", seat) in rels, rels
    assert (held, "on", seat) not in rels, rels
