"""Misspelt object names repaired conservatively: one slip of the keyboard away from exactly one known object, or a
real word that the sentence shows is another ("a plan parked near a terminal"). The entity keeps the text as
written, so the record shows the repair."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.language.mentions import repaired_spelling


@pytest.mark.parametrize(("text", "want", "written"), [
    ("An elephnat stands by a tree.", ["elephant", "tree"], "elephnat"),  # two letters swapped
    ("A bird under an umbrela.", ["bird", "umbrella"], "umbrela"),  # one letter missing
    ("A sandwhich on a plate.", ["sandwich", "plate"], "sandwhich"),  # one letter too many
])
def test_one_slip_from_one_known_object_is_that_object(text, want, written):
    d = parse_description(text)
    assert [e.label for e in d.entities] == want
    assert written in " ".join(e.text for e in d.entities)


@pytest.mark.parametrize("word", ["coaster", "planet", "hoarse", "kiss", "cattle", "mitten"])
def test_real_words_and_one_letter_for_another_are_left_alone(word):
    assert repaired_spelling(word) == word


@pytest.mark.parametrize(("text", "want"), [
    ("A plan lands on the runway.", ["airplane"]),
    ("A jet and a plan on the tarmac.", ["airplane", "airplane"]),
    ("A man reads a plan at a desk.", ["man", "plan", "desk"]),  # nothing says it flies
])
def test_a_real_word_is_repaired_only_where_the_sentence_says_so(text, want):
    d = parse_description(text)
    assert [e.label for e in d.entities] == want
