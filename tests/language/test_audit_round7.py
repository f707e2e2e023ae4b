"""Readings of the seventh round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category): a grip said "holding onto", a region named by its
use ("a seating area") and a playground, a noun that says a colour ("orange colored"), a count said one by one
without commas, a list of plurals without commas, and a floor's covering ending in -ing. Own sentences, each read
wrongly before; parsed with the library's labels, as the pipeline parses them."""

from __future__ import annotations

from functools import partial

import pytest

from app.language import parse_description
from tests.language import readings
from tests.language.library_labels import PICTURED

counts = partial(readings.counts, pictured=PICTURED)
relations = partial(readings.relations, pictured=PICTURED)
not_drawn = partial(readings.not_drawn, pictured=PICTURED)


@pytest.mark.parametrize(("text", "want"), [
    # gripping a thing is being at it, as "holding on to" is: not standing on top of it
    ("A cat holding onto a bench.", ("cat", "next_to", "bench")),
    ("A dog holds onto a kite near a car.", ("dog", "next_to", "kite")),
    ("A boy clinging onto a pole.", ("boy", "next_to", "pole")),
    ("Two toasters holding onto a spoon.", ("toaster", "next_to", "spoon")),
])
def test_holding_onto_a_thing_is_beside_it_not_on_it(text, want):
    got = relations(text)
    assert want in got and (want[0], "on", want[2]) not in got, got


def test_moving_onto_a_thing_is_still_on_it():
    assert ("boy", "on", "bench") in relations("A boy jumps onto a bench.")


@pytest.mark.parametrize(("text", "want"), [
    # a noun before "area" that names no thing names the region by its use: the two words are where, not what
    ("A dog near a seating area.", {"dog": 1}),
    ("A bench in a picnic area.", {"bench": 1}),
    ("A giraffe walks past a boarding area.", {"giraffe": 1}),
    # a playground is a setting, as a park is
    ("A zebra in the playground.", {"zebra": 1}),
    ("Two kites over a playground.", {"kite": 2}),
])
def test_a_region_named_by_its_use_is_no_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a thing before "area" is still drawn, and a room before it still names the room
    ("A toilet in a shower area.", {"toilet": 1, "shower": 1}),
    ("A bird in a giraffe area.", {"bird": 1, "giraffe": 1}),
    ("A girl on a slide at a playground.", {"girl": 1, "slide": 1}),
])
def test_a_thing_before_area_stays_a_thing(text, want):
    assert counts(text) == want


def test_a_room_before_area_keeps_its_context():
    assert parse_description("A bathroom area with a toilet.", pictured=PICTURED).context == "indoor"


@pytest.mark.parametrize(("text", "want", "relation"), [
    # "<noun> colored" says what colour a thing is: no orange, no airplane
    ("A cat on an orange colored sofa.", {"cat": 1, "sofa": 1}, ("cat", "on", "sofa")),
    ("A dog next to a pizza colored car.", {"dog": 1, "car": 1}, ("dog", "next_to", "car")),
    ("A vase that is banana coloured on a table.", {"vase": 1, "table": 1}, None),
    ("A bird on a cup that is airplane colored.", {"bird": 1, "cup": 1}, ("bird", "on", "cup")),
    ("A chocolate-colored dog on a bench.", {"dog": 1, "bench": 1}, ("dog", "on", "bench")),
])
def test_a_noun_before_colored_is_a_colour(text, want, relation):
    assert counts(text) == want
    if relation is not None:
        assert relation in relations(text)


def test_a_thing_coloured_with_a_colour_after_is_still_the_thing():
    assert counts("A cake coloured with pink icing next to a cup.") == {"cake": 1, "cup": 1}
    assert counts("A dog with a ball colored red.")["ball"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # "one is red one is blue": each "one" is one of those counted, the adjective what the one before is
    ("Three cups one is red one is blue and one is green.", {"cup": 3}),
    ("Two buses one is yellow one is white.", {"bus": 2}),
    ("Three kites one is pink one is big and one has stripes.", {"kite": 3}),
])
def test_counted_things_described_one_by_one_without_commas_are_the_count(text, want):
    assert counts(text) == want


def test_a_red_one_said_with_its_article_is_another():
    assert counts("There is a dog and a big one on a bench.")["dog"] == 2


@pytest.mark.parametrize(("text", "want"), [
    # plurals of things side by side are a list said without commas, not a compound ("chairs tables")
    ("A room with chairs tables and a lamp.", {"chair": 2, "table": 2, "lamp": 1}),
    ("A kitchen with cups plates and bowls.", {"cup": 2, "plate": 2, "bowl": 2}),
    ("A bus with forks knives and spoons on it.", {"bus": 1, "fork": 2, "knife": 2, "spoon": 2}),
])
def test_plurals_listed_without_commas_are_each_drawn(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a compound's first word stays a modifier where it is no plural of a thing
    ("Two race cars on a track.", {"car": 2}),
    ("A man with sports cars.", {"man": 1, "car": 2}),
    ("A rack of wine glasses.", {"rack": 1, "wine glass": 2}),
    ("Two teddy bears on a bed.", {"teddy bear": 2, "bed": 1}),
])
def test_a_compound_before_a_plural_stays_one_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # "flooring", "carpeting" are what covers a floor, no participle: the material before them is no object
    ("A toilet with tile flooring.", {"toilet": 1}),
    ("A microwave on the wood flooring next to a sofa.", {"microwave": 1, "sofa": 1}),
    ("A room with blue carpeting and a bed.", {"bed": 1}),
])
def test_a_floor_covering_ending_in_ing_is_a_backdrop(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "worn", "wearer"), [
    # "with ... on" closing a list of clothes, or followed by where the wearer is, says they are worn
    ("A cat with a jacket on in the snow.", "jacket", "cat"),
    ("A zebra with a scarf on by a bus.", "scarf", "zebra"),
    ("A bus with a sweater on near a tree.", "sweater", "bus"),
    ("A toaster with a jacket, a scarf and boots on in the kitchen.", "scarf", "toaster"),
])
def test_clothes_with_on_after_them_are_worn(text, worn, wearer):
    assert worn not in {lbl for lbl in counts(text)}, counts(text)
    assert not_drawn(text)[worn] == f"worn by the {wearer}, not drawn on its own"


def test_a_thing_with_clothes_on_a_place_is_beside_them():
    # "on" with its own object is where, not worn
    assert counts("A cat with a shirt on a bench.") == {"cat": 1, "shirt": 1, "bench": 1}


@pytest.mark.parametrize(("text", "want"), [
    # a rider on an animal rides it, whatever the animal: no bicycle of the role word besides
    ("A rider gallops on his bear in the grass.", {"person": 1, "bear": 1}),
    ("A cyclist on a giraffe near a tree.", {"person": 1, "giraffe": 1, "tree": 1}),
    ("A jockey on a cow.", {"person": 1, "cow": 1}),
])
def test_a_rider_on_an_animal_rides_it(text, want):
    assert counts(text) == want


def test_a_cyclist_on_a_thing_not_ridden_still_has_a_bicycle():
    assert counts("A cyclist on a bridge.") == {"person": 1, "bridge": 1, "bicycle": 1}


@pytest.mark.parametrize(("text", "want"), [
    # home plate is a mark of the ball field where the batter stands, not a plate
    ("A toaster standing at home plate with a cat.", {"toaster": 1, "cat": 1}),
    ("A catcher crouches behind home plate.", {"person": 1}),
])
def test_home_plate_is_the_field_not_a_plate(text, want):
    assert counts(text) == want


def test_a_plate_at_home_is_still_a_plate():
    assert counts("A dog on a plate at home.")["plate"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # a caption in capitals with a word in lower case (as a swapped word is) is still shouted: "AT" is no name
    ("A refrigerator IS STANDING LOOKING AT SOMETHING", {"refrigerator": 1}),
    ("A bench IS LOOKING AT A DOG", {"bench": 1, "dog": 1}),
    ("TWO refrigerators SITTING NEXT TO A BUS", {"refrigerator": 2, "bus": 1}),
])
def test_a_shouted_caption_with_a_word_in_lower_case_is_read_in_lower_case(text, want):
    assert counts(text) == want


def test_a_few_acronyms_in_a_caption_are_no_shouting():
    assert counts("The BBC TV van near a NYPD car.") == {"van": 1, "car": 1}


@pytest.mark.parametrize(("text", "want"), [
    # the things of a list said without commas share the relation the list is in, each of them
    ("A truck full of chairs benches and a bed.",
     {("chair", "in", "truck"), ("bench", "in", "truck"), ("bed", "in", "truck")}),
    ("A cat sitting next to chairs tables and a lamp.",
     {("cat", "next_to", "chair"), ("cat", "next_to", "table"), ("cat", "next_to", "lamp")}),
])
def test_a_list_without_commas_shares_its_relation(text, want):
    assert relations(text) >= want


def test_a_floor_covering_the_tagger_reads_as_a_verb_is_still_a_backdrop():
    # after "on", "flooring" is tagged a verb's -ing form: its compound was drawn as the thing
    assert counts("A microwave on tile flooring next to a sink.") == {"microwave": 1, "sink": 1}


def test_a_bare_act_in_ing_stays_no_thing():
    assert counts("A man is good at painting.") == {"man": 1}
