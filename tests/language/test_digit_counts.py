"""Counts written in digits are read as numbers, like counts in words: "1000000 dogs" is too many to draw all of,
as "a thousand dogs" is, so both draw the most of one object a description draws (capped, and the record says
so), not a plural's two."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import parse_description, parse_edit
from app.language.lexicon import MAX_COUNT
from app.language.text import read_digits


def _labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


@pytest.mark.parametrize("text", ["a thousand dogs", "1000 dogs", "1000000 dogs", "1,000,000 dogs", "31 dogs",
                                  f"{MAX_COUNT + 1} dogs", "1000000 dogs sit on a sofa", "a sofa and 9999999 dogs"])
def test_too_many_in_digits_is_capped_like_in_words(text):
    d = parse_description(text)
    assert [e.label for e in d.entities if e.label == "dog"] == ["dog"] * MAX_COUNT
    choice = next(c for c in d.counts if c.label == "dog")
    assert choice.capped and choice.count == MAX_COUNT and f"at most {MAX_COUNT}" in choice.how


def test_the_record_names_the_number_written():
    choice = parse_description("1000000 dogs").counts[0]
    assert "1000000" in choice.how and choice.capped


def test_a_number_of_any_length_is_capped_briefly():
    choice = parse_description("9" * 1500 + " dogs").counts[0]
    assert choice.count == MAX_COUNT and len(choice.how) < 300


@pytest.mark.parametrize(
    ("text", "n"), [("3 dogs", 3), (f"{MAX_COUNT} dogs", MAX_COUNT), ("007 dogs", 7), ("one dog", 1)]
)
def test_small_counts_in_digits_still_draw(text, n):
    assert _labels(text) == ["dog"] * n


def test_mixed_counts_in_one_description():
    assert _labels("2 dogs and three cats") == ["dog", "dog", "cat", "cat", "cat"]


def test_an_edit_adding_too_many_in_digits_is_refused():
    dog = parse_description("a dog").entities
    with pytest.raises(SketchbotInputError, match=f"at most {MAX_COUNT}"):
        parse_edit("add 1000000 cats", dog)
    assert len(parse_edit("add 3 cats", dog).new_entities) == 3


def test_a_superscript_digit_in_an_edit_is_not_a_crash():
    dogs = parse_description("two dogs").entities
    # str.isdigit() is true for "²" but int("²") fails: this was a ValueError (a 500 at the API)
    command = parse_edit("make the dog ² bigger", dogs)
    assert command.target in {"dog_1", "dog_2"}
    assert parse_edit("make dog 2 bigger", dogs).target == "dog_2"


def test_read_digits():
    assert read_digits("42") == 42 and read_digits("1,000") == 1000 and read_digits("٣") == 3
    for text in ("²", "1.5", "12a", "1,00", "", "-3"):
        assert read_digits(text) is None, text
    assert read_digits("9" * 5000) == 10**18  # no ValueError from int()'s digit limit
