"""The weather puts a scene outside unless its objects belong in a room; outdoor-only things keep it outside.
Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.layout import plan_layout


@pytest.mark.parametrize(
    ("text", "outdoors"),
    [
        ("A boy with an umbrella walks in the rain.", True),
        ("A dog digs in the snow.", True),
        ("A snow globe stands on a shelf.", False),  # a thing, not the weather
        ("A cat looks outside from a window.", False),
    ],
)
def test_the_text_says_outdoors(text, outdoors):
    assert parse_description(text).outdoors is outdoors


@pytest.mark.parametrize(
    ("text", "indoor"),
    [
        ("A woman with an umbrella stands in the rain beside a dog.", False),
        ("A rabbit hops through the snow.", False),
        ("A cat naps on a bed while it snows.", True),  # a bed is in a room, whatever the weather outside
        ("A frog sits under a bridge.", False),
        ("A cup stands on a desk beside a snow globe.", True),
    ],
)
def test_weather_and_outdoor_things_choose_the_setting(text, indoor):
    lay = plan_layout(parse_description(text), seed=0)
    assert (lay.context == "indoor") is indoor
