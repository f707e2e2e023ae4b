"""A cart, a wagon, a wheelbarrow or a trolley "of" things holds them, as a basket of apples does
(lexicon.CONTAINER_NOUNS): "a woman pushing a cart of oranges" drew the oranges on the floor beside the cart (no
frame named them; visual audit round 6). Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description


@pytest.mark.parametrize(("text", "holder", "held"), [
    ("a woman pushing a cart of oranges", "cart", "orange"),
    ("a boy pulling a wagon of pumpkins", "wagon", "pumpkin"),
    ("a man pushing a wheelbarrow of apples", "wheelbarrow", "apple"),
    ("a trolley of suitcases at the airport", "trolley", "suitcase"),
])
def test_what_a_cart_is_of_is_in_it(text: str, holder: str, held: str) -> None:
    d = parse_description(text)
    label = {e.id: e.label for e in d.entities}
    things = [e.id for e in d.entities if e.label == held]
    assert things, d.entities
    for thing in things:
        assert any(f.agent == thing and f.relation.value == "in" and label[f.themes[0]] == holder for f in d.frames), \
            d.frames
    assert sum(1 for e in d.entities if e.label == holder) == 1


def test_a_cart_of_coffee_is_one_cart() -> None:
    # contents drawn with the container, as "a cup of coffee" is one cup
    d = parse_description("a cart of coffee next to a bench")
    assert sorted(e.label for e in d.entities) == ["bench", "cart"]
