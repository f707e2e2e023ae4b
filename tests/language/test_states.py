"""What a verb says an object does in the setting, kept as the entity's state (app.language.states): swimming,
floating, wading in the water, lying on the ground; water named as a place is the sea shore; water that is a
thing's content or a verb's object is neither."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.language.model import ENTITY_STATES, FLOATING, LYING, SWIMMING, WADING


def _states(text: str) -> dict[str, str | None]:
    return {e.id: e.state for e in parse_description(text).entities}


@pytest.mark.parametrize(("text", "states", "context"), [
    ("Two ducks swimming in a pond", {"duck_1": SWIMMING, "duck_2": SWIMMING}, "sea shore"),
    ("A man swimming in the ocean", {"man_1": SWIMMING}, "sea shore"),
    ("A dog swimming in a river", {"dog_1": SWIMMING}, "sea shore"),  # "swimming" tagged a noun after "dog"
    ("A dog swims in the lake.", {"dog_1": SWIMMING}, "sea shore"),
    ("A swan floating on the water", {"bird_1": FLOATING}, "sea shore"),
    ("a boy wading in the sea", {"boy_1": WADING}, "sea shore"),
    ("A man and a dog are swimming in the lake.", {"man_1": SWIMMING, "dog_1": SWIMMING}, "sea shore"),
    ("a girl lying in the grass", {"girl_1": LYING}, "rural field"),
    ("a man laying on the ground", {"man_1": LYING}, None),
    ("a dog lying on the beach", {"dog_1": LYING}, "sea shore"),
    ("Two dogs are sleeping on the floor.", {"dog_1": LYING, "dog_2": LYING}, None),
    ("a puppy napping on the grass", {"dog_1": LYING}, "rural field"),  # "puppy" tagged an adjective of "napping"
])
def test_a_verb_whose_place_is_the_setting_gives_its_agent_a_state(text: str, states: dict[str, str],
                                                                    context: str | None) -> None:
    d = parse_description(text)
    assert {e.id: e.state for e in d.entities} == states
    assert d.context == context
    assert not d.frames  # no relation to the setting: the state is all that is kept
    assert set(states.values()) <= set(ENTITY_STATES)


@pytest.mark.parametrize("text", [
    "a man standing by a lake",  # standing on the shore
    "a man paddling a canoe in the water",  # paddles the canoe, sits in it
    "a man lying on a bed",  # an object's place: a relation frame, drawn by app.scene.seating
    "a woman sitting on the grass",
    "a boat on the water",  # a boat floats anyway: nothing said of it
])
def test_no_state_without_such_a_verb_and_such_a_place(text: str) -> None:
    assert set(_states(text).values()) == {None}


@pytest.mark.parametrize(("text", "states"), [
    # lying with nothing named to lie on or in is lying on the ground, beside or under what is named
    ("A puppy lying next to a lamp post.", {"dog_1": LYING, "street_light_1": None}),
    ("An old man sleeping under an oak tree.", {"man_1": LYING, "tree_1": None}),
    ("Two cats nap beside a radiator.", {"cat_1": LYING, "cat_2": LYING}),
    ("A dog lies down in front of the fireplace.", {"dog_1": LYING, "fireplace_1": None}),
    # every one of nouns joined by "and" lies, the participle after the last ("laying" hung on the goat alone)
    ("A sheep and a goat lying in the shade.", {"sheep_1": LYING, "goat_1": LYING}),
    ("A boy, a girl and a puppy sleeping by the fire.", {"boy_1": LYING, "girl_1": LYING, "dog_1": LYING}),
    # a verb of lying the tagger takes for a noun after subjects joined by "and"
    ("A kitten and a puppy sleep together.", {"cat_1": LYING, "dog_1": LYING}),
])
def test_lying_beside_or_under_a_thing_is_lying_on_the_ground(text: str, states: dict[str, str | None]) -> None:
    got = _states(text)
    assert {k: got.get(k) for k in states} == states, got


@pytest.mark.parametrize("text", [
    "A kitten sleeping on top of a laptop.",  # on a thing: the seating's, or kept on it (app.scene)
    "A dog lying on top of the hood of a car.",
    "A baby sleeping in a crib.",
    "A remote lying next to a cup.",  # not a person or an animal
])
def test_lying_on_or_in_a_thing_or_said_of_a_thing_gives_no_state(text: str) -> None:
    assert set(_states(text).values()) == {None}


@pytest.mark.parametrize(("text", "states"), [
    ("Three swans are swimming toward a woman.", {"bird_1": SWIMMING, "bird_2": SWIMMING, "bird_3": SWIMMING,
                                                  "woman_1": None}),
    ("a girl swimming next to a boat", {"girl_1": SWIMMING, "boat_1": None}),
    ("Two kids are wading.", {"child_1": WADING, "child_2": WADING}),
])
def test_swimming_with_no_place_named_is_in_the_water_at_the_shore(text: str, states: dict[str, str | None]) -> None:
    d = parse_description(text)
    assert {e.id: e.state for e in d.entities} == states
    assert d.context == "sea shore"


@pytest.mark.parametrize("text", ["a fish swimming in a bowl", "a frog swims in a bucket"])
def test_swimming_in_a_thing_stays_in_the_thing(text: str) -> None:
    d = parse_description(text)
    assert set(_states(text).values()) == {None}
    assert d.context is None
    assert [f.relation.value for f in d.frames] == ["in"]


@pytest.mark.parametrize("text", ["a balloon floating over a house", "a leaf drifting past a bench",
                                  "a dog swimming in a living room"])
def test_floating_or_a_named_setting_gives_no_shore(text: str) -> None:
    assert parse_description(text).context != "sea shore"


def test_an_objects_place_keeps_its_frame_and_gives_no_state() -> None:
    d = parse_description("a man lying on a bed")
    assert [(f.agent, f.relation.value, f.themes, f.verb) for f in d.frames] == [
        ("man_1", "on", ("bed_1",), "lying")]


@pytest.mark.parametrize("text", ["a boat on the water", "A dog jumping into the water.",
                                  "a swan floating on the water", "a kid splashing through the water"])
def test_water_as_a_place_is_the_sea_shore(text: str) -> None:
    assert parse_description(text).context == "sea shore"


@pytest.mark.parametrize("text", ["a glass of water on a table", "a woman drinking water",
                                  "a bottle of water next to a laptop", "a bowl of water on the floor"])
def test_water_as_a_thing_is_no_setting(text: str) -> None:
    assert parse_description(text).context is None


def test_a_named_setting_wins_over_the_water() -> None:
    assert parse_description("a dog splashing in the water on a farm").context == "rural field"


def test_the_state_is_in_the_record_and_round_trips() -> None:
    d = parse_description("A man swimming in the ocean")
    assert d.to_dict()["entities"][0]["state"] == SWIMMING
    assert parse_description("a glass of water on a table").to_dict()["entities"][0]["state"] is None
