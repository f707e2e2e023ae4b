"""The setting a person would draw from the weather and the places named, and no word lost without a reason (visual
audit: snow drawn as grass without a word, "in the rain" on a beach, "a beach resort" in a room, a man floating
over the hydrants he stood over, "home made" drawing a house). Sentences of our own."""

from __future__ import annotations

from functools import partial

import pytest

from app.language import lexicon as lx
from app.language import parse_description
from app.layout import plan_layout
from app.pipeline import Pipeline, fidelity_report
from tests.language import readings
from tests.language.library_labels import PICTURED

_relations = partial(readings.relations, pictured=PICTURED)
_not_drawn = partial(readings.not_drawn, pictured=PICTURED)


def _read(text: str):
    return parse_description(text, pictured=PICTURED)


def _labels(text: str) -> list[str]:
    return sorted(readings.counts(text, pictured=PICTURED).elements())


@pytest.mark.parametrize(
    ("text", "weather"),
    [
        ("A cat chases a ball through the snow.", "snow"),
        ("Three children walk home in the pouring rain.", "rain"),
        ("A lighthouse stands in thick fog.", "fog"),
        ("A boy rides a sled down a snowy hill.", "snow"),
        ("A snow globe sits on a desk.", None),  # a thing's name, not the weather
    ],
)
def test_the_weather_is_read(text, weather):
    assert _read(text).weather == weather


@pytest.mark.parametrize(
    "text",
    ["A man carrying an umbrella in the rain.", "Two people under umbrellas in the rain.",
     "A boy with a kite in the rain.", "A bird in the rain."],
)
def test_rain_keeps_an_umbrella_off_the_beach(text):
    lay = plan_layout(_read(text), seed=0)
    assert lay.context not in ("sea shore", "indoor")


def test_rain_leaves_a_boat_at_sea():
    assert plan_layout(_read("A small boat in the rain."), seed=0).context == "sea shore"


@pytest.mark.parametrize(
    "text", ["A cat chases a ball through the snow.", "A boy rides a sled down a snowy hill.",
             "Two horses stand in deep snow."])
def test_snow_no_backdrop_draws_is_reported(text):
    why = next(w for word, w in _not_drawn(text).items() if word.startswith("snow"))
    assert "snow" in why and "backdrop" in why


def test_a_clear_day_is_outdoors():
    assert _read("A woman walks her dog on a clear day.").outdoors


@pytest.mark.parametrize(
    ("text", "context"),
    [
        ("A beach resort with two chairs and an umbrella.", "sea shore"),
        ("Two bears asleep in a zoo enclosure.", "rural field"),
        ("Three trucks parked in a lot.", "road"),
        ("A boy eating a hot dog at a soccer game.", "rural field"),
        ("Two women looking at bags in a shop.", "indoor"),
        ("A crab walking on the sand.", "sea shore"),
        ("A bicycle chained by the curb.", "road"),
    ],
)
def test_the_place_named_gives_the_setting(text, context):
    assert _read(text).context == context


@pytest.mark.parametrize("text", ["A lot of cats on a sofa.", "A bucket of sand on a table."])
def test_a_word_of_quantity_or_contents_gives_no_setting(text):
    assert _read(text).context is None


@pytest.mark.parametrize(
    ("text", "agent", "theme"),
    [
        ("A cook standing over a stove.", "person", "oven"),
        ("A girl leaning over a table.", "girl", "table"),
        ("A woman bent over a sink.", "woman", "sink"),
    ],
)
def test_standing_over_a_thing_is_beside_it(text, agent, theme):
    rels = _relations(text)
    assert (agent, "next_to", theme) in rels and (agent, "above", theme) not in rels


@pytest.mark.parametrize("text", ["A dog jumping over a bench.", "A plane flying over a house."])
def test_going_over_a_thing_stays_above(text):
    assert any(r == "above" for _, r, _ in _relations(text))


@pytest.mark.parametrize(
    ("text", "word"),
    [("A big home made cake on a plate.", "home"), ("Fresh oven baked bread on a board.", "oven")],
)
def test_where_a_thing_was_made_is_no_thing(text, word):
    assert "house" not in _labels(text) and "oven" not in _labels(text)
    assert _not_drawn(text).get(word) == lx.NotDrawnKind.MANNER


@pytest.mark.parametrize(
    ("text", "part"),
    [("A bird sitting on the roof of a car.", "roof"), ("A cat asleep beside the wheel of a truck.", "wheel"),
     ("A boy holding the tail of a dog.", "tail")],
)
def test_a_part_of_a_thing_is_reported(text, part):
    assert part in _not_drawn(text)


@pytest.mark.parametrize(
    "text",
    ["A scooter leans against a shop.", "A horse, a cart and a store.", "A woman in front of a museum.",
     "The museum is closed and a bus waits."],
)
def test_a_building_seen_from_outside_is_drawn(text):
    assert "building" in _labels(text)


def test_the_place_one_is_in_stays_the_place():
    assert "building" not in _labels("A man reading in a library.")
    assert "library" in _not_drawn("A man reading in a library.")


def test_a_backdrop_the_setting_does_not_draw_is_reported():
    p = Pipeline()
    state = p.create("A cow grazing near an old stone wall in a meadow.", 0)
    report = fidelity_report(state.description, state.layout, state.scene)
    assert state.layout.context == "rural field"
    assert any(n.word == "wall" for n in report.not_drawn)
    state = p.create("A cat sleeping by the wall of a bedroom.", 0)
    report = fidelity_report(state.description, state.layout, state.scene)
    assert not any(n.word == "wall" for n in report.not_drawn)


@pytest.mark.parametrize(
    ("text", "talker", "relation", "place"),
    [
        ("A woman talking on a phone on a bench.", "woman", "on", "bench"),
        ("A man chatting on his cell phone on a sofa.", "man", "on", "sofa"),
    ],
)
def test_a_place_after_the_phone_talked_on_is_the_talkers(text, talker, relation, place):
    rels = _relations(text)
    assert (talker, relation, place) in rels and ("cell phone", relation, place) not in rels


def test_a_laptop_typed_on_stands_where_the_phrase_says():
    assert ("laptop", "on", "table") in _relations("A girl typing on a laptop on a table.")


@pytest.mark.parametrize(
    ("text", "actor", "relation", "theme"),
    [
        ("A boy in front of a house standing on a skateboard.", "boy", "on", "skateboard"),
        ("A girl at the side of a car sitting on a bench.", "girl", "on", "bench"),
    ],
)
def test_a_participle_after_a_phrase_with_of_is_its_holders(text, actor, relation, theme):
    rels = _relations(text)
    assert (actor, relation, theme) in rels and not any(a != actor and t == theme for a, _, t in rels)
