"""Readings of the fourth round of the issue-12 language audit: a subject the tagger calls an adjective before its
verb's -ing form, "it's" before a general word, sentences written in capitals, a thing placed by a fronted phrase
about "it", a bed of food. Own sentences, each read wrongly before."""

from __future__ import annotations

import pytest

from tests.language.readings import counts


@pytest.mark.parametrize(("text", "want"), [
    # the tagger reads "puppy" / "kitten" as an adjective of "playing", tagged a noun: the animal was lost
    ("A puppy playing with a ball.", {"dog": 1, "ball": 1}),
    ("A kitten playing with a ball on a rug.", {"cat": 1, "ball": 1, "rug": 1}),
    ("A puppy playing with a shoe.", {"dog": 1, "shoe": 1}),
])
def test_a_subject_tagged_an_adjective_before_an_ing_form(text, want):
    got = counts(text)
    assert all(got[k] == v for k, v in want.items()), got


def test_a_place_before_an_ing_form_stays_a_place():
    assert counts("Two deer in a sanctuary standing near a wall.").get("sanctuary") is None
