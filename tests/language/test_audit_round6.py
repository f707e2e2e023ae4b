"""Readings of the sixth round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category) and on errors known before it: counted pairs of
things that come two to a pair, bare plural drinking glasses of a drink, an abstract noun after "out of", a
pronoun or a possessive naming the thing already drawn, and whose wearing a worn thing's reason names. Own
sentences, each read wrongly before."""

from __future__ import annotations

import pytest

from tests.language.readings import counts


@pytest.mark.parametrize(("text", "want"), [
    # a pair of shoes is two shoes: every pair counted is two of them
    ("Three pairs of boots next to a toaster.", {"boot": 6, "toaster": 1}),
    ("Two pairs of socks on a sofa.", {"sock": 4, "sofa": 1}),
    ("A giraffe beside four pairs of gloves.", {"giraffe": 1, "glove": 8}),
    ("A pair of sneakers on a suitcase.", {"sneaker": 2, "suitcase": 1}),
])
def test_counted_pairs_of_things_two_to_a_pair_are_two_each(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a thing that is one pair ("skis", "scissors") stays one a pair
    ("Three pairs of skis on a bus.", {"skis": 3, "bus": 1}),
    ("A pair of scissors next to a laptop.", {"scissors": 1, "laptop": 1}),
])
def test_pairs_of_a_thing_that_is_one_stay_one_each(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # "glasses" said bare before a drink are drinking glasses, several; a number counts them, water included
    ("Glasses of beer on a skateboard.", {"wine glass": 2, "skateboard": 1}),
    ("Some glasses of white wine next to an elephant.", {"wine glass": 2, "elephant": 1}),
    ("Three glasses of water beside a keyboard.", {"wine glass": 3, "keyboard": 1}),
])
def test_plural_glasses_of_a_drink_are_one_glass_each(text, want):
    assert counts(text) == want
