"""The young of an animal are drawn with the adult's picture, smaller than the adult, and "its foal" is a second
animal. Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.layout import plan_layout


def area(box: tuple[float, float, float, float]) -> float:
    return box[2] * box[3]


@pytest.mark.parametrize(
    ("text", "adult", "young"),
    [
        ("A cow and her calf stand in a meadow.", "cow_1", "cow_2"),
        ("A sheep watches a lamb near a fence.", "sheep_1", "sheep_2"),
        ("A dog sleeps next to a puppy.", "dog_1", "dog_2"),
        ("A hen walks with her chick.", "chicken_1", "chicken_2"),
    ],
)
@pytest.mark.parametrize("seed", range(2))
def test_the_young_are_smaller(text, adult, young, seed):
    lay = plan_layout(parse_description(text), seed=seed)
    assert area(lay.object(young).box) < 0.6 * area(lay.object(adult).box)


@pytest.mark.parametrize(("text", "label", "n"), [("A mare with her foal.", "horse", 2),
                                                  ("The cat and its kittens nap.", "cat", 3)])
def test_its_young_is_another_animal(text, label, n):
    assert [e.label for e in parse_description(text).entities].count(label) == n
