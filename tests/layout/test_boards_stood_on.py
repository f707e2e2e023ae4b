"""A board something stands on lies flat under it; carried, it stands upright. Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.layout import plan_layout
from app.layout.model import A4_LANDSCAPE_ASPECT


def shape(box: tuple[float, float, float, float]) -> float:
    """Width / height of a layout box on the A4 canvas (x is in canvas widths, y in canvas heights)."""
    return box[2] * A4_LANDSCAPE_ASPECT / box[3]


@pytest.mark.parametrize(
    ("text", "board"),
    [
        ("A surfer stands on his surfboard in the waves.", "surfboard_1"),
        ("A puppy riding a surfboard.", "surfboard_1"),
        ("A girl on a snowboard.", "snowboard_1"),
    ],
)
@pytest.mark.parametrize("seed", range(2))
def test_a_board_stood_on_lies_flat(text: str, board: str, seed: int) -> None:
    lay = plan_layout(parse_description(text), seed=seed)
    assert shape(lay.object(board).box) > 1.5
    assert all(c.satisfied for c in lay.relations)


def test_a_board_carried_stands_upright() -> None:
    lay = plan_layout(parse_description("A surfer carries a surfboard along the beach."), seed=0)
    assert shape(lay.object("surfboard_1").box) < 1.0
