"""A person "on" a boat, a ship, a bus or a train is aboard it: drawn in it (on its deck, in its cabin), as "in a
boat" is; the sailboat's mast top and the bus roof are where "on" had put them. What is not a person, and what
is on a car, a truck or an animal, stays on top."""

from __future__ import annotations

import pytest

from tests.language.readings import relations


@pytest.mark.parametrize(("text", "want"), [
    ("A woman stands on a ship.", ("woman", "in", "ship")),
    ("Two men are on a train.", ("man", "in", "train")),
    ("A child sits on the bus next to his mother.", ("child", "in", "bus")),
    ("A fisherman on a small boat.", ("man", "in", "boat")),
])
def test_a_person_on_a_vessel_or_a_bus_is_aboard(text, want):
    got = relations(text)
    assert want in got
    assert (want[0], "on", want[2]) not in got


@pytest.mark.parametrize(("text", "want"), [
    ("A bird on a boat.", ("bird", "on", "boat")),
    ("A cat sleeps on a car.", ("cat", "on", "car")),
    ("A man on a horse.", ("man", "on", "horse")),
    ("Two boxes are on a truck.", ("box", "on", "truck")),
])
def test_what_is_on_top_stays_on_top(text, want):
    assert want in relations(text)
