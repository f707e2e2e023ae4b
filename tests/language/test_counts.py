"""Counts said by comparison: the numbers a person would draw for them."""

from __future__ import annotations

from collections import Counter

import pytest

from app.language import parse_description


def counts(text: str) -> dict[str, int]:
    return dict(Counter(e.label for e in parse_description(text).entities))


@pytest.mark.parametrize(("text", "want"), [
    ("There are two dogs and twice as many cats.", {"dog": 2, "cat": 4}),
    ("Two cats and three times as many birds.", {"cat": 2, "bird": 6}),
    ("There are one plate and twice as many bananas.", {"plate": 1, "banana": 2}),
    ("There are as many cups as plates.", {"cup": 2, "plate": 2}),
])
def test_as_many(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "more", "fewer"), [
    ("There are more cats than dogs.", "cat", "dog"),
    ("More birds than planes are in the sky.", "bird", "airplane"),
    ("Fewer apples than oranges are on the table.", "orange", "apple"),
    ("There are three cups and fewer bottles.", "cup", "bottle"),
    ("The number of cats is more than that of dogs.", "cat", "dog"),
    ("The number of cats is less than that of dogs.", "dog", "cat"),
])
def test_more_and_fewer_say_which_has_more(text, more, fewer):
    got = counts(text)
    assert got[more] > got[fewer] >= 1


def test_the_object_compared_with_is_the_one_already_named():
    assert counts("Three dogs and more cats than dogs.") == {"dog": 3, "cat": 4}


@pytest.mark.parametrize(("text", "want"), [
    ("A man with more than two dogs.", {"man": 1, "dog": 3}),
    ("A man with fewer than three dogs.", {"man": 1, "dog": 2}),
])
def test_more_than_a_number(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("The equal number of cups and bottles: three of each.", {"cup": 3, "bottle": 3}),
    ("The number of cats is equal to that of dogs.", {"cat": 2, "dog": 2}),
])
def test_equal_numbers(text, want):
    assert counts(text) == want


def test_counts_that_compare_nothing_stay_as_said():
    assert counts("two dogs and three birds") == {"dog": 2, "bird": 3}
    assert counts("Two cups are on the table.") == {"cup": 2, "table": 1}
