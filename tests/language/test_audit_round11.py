"""Readings of the eleventh round of the issue-12 language audit (COCO captions, swapped-category captions, NSR-1K
natural prompts and unusual sentences of our own): own sentences, each read wrongly before; parsed with the
library's labels, as the pipeline parses them."""

from __future__ import annotations

from functools import partial

import pytest

from app.language import parse_description
from tests.language import readings
from tests.language.library_labels import PICTURED

counts = partial(readings.counts, pictured=PICTURED)
relations = partial(readings.relations, pictured=PICTURED)
not_drawn = partial(readings.not_drawn, pictured=PICTURED)
holding = partial(readings.held, pictured=PICTURED)


@pytest.mark.parametrize(("text", "riders", "mounts"), [
    # a plural thing one rides, with no number of its own, is one for each rider: "on" it or ridden
    ("Three women on horses crossing a stream.", ("woman", 3), ("horse", 3)),
    ("Four kids riding ponies along a beach.", ("child", 4), ("horse", 4)),
    ("Three boys sitting on motorcycles.", ("boy", 3), ("motorcycle", 3)),
    ("Five girls riding on bicycles.", ("girl", 5), ("bicycle", 5)),
])
def test_things_ridden_are_one_for_each_rider(text, riders, mounts):
    got = counts(text)
    assert (riders[0], got[riders[0]]) == riders
    assert (mounts[0], got[mounts[0]]) == mounts


def test_each_rider_sits_on_a_mount_of_its_own():
    d = parse_description("Three women on horses crossing a stream.", pictured=PICTURED)
    seats = [f.themes for f in d.frames if f.relation.value == "on"]
    assert len(seats) == 3 and len(set(seats)) == 3


def test_a_ridden_thing_with_its_own_number_keeps_it():
    # the number written wins; a thing one is "on" that is no mount (a bench) is not counted by the sitters
    assert counts("Three men riding two camels.")["camel"] == 2
    assert counts("Four girls on benches.")["bench"] == 2


@pytest.mark.parametrize(("text", "want"), [
    # "swinging" was read as a form of "swinge": the bat swung is in the hand, and a baseball bat, not the animal
    ("A girl swinging a bat in a park.", ("baseball bat", "next_to", "girl")),
    ("A boy swinging a racket at a tennis ball.", ("tennis racket", "next_to", "boy")),
    ("A woman singing into a microphone on a stage.", ("woman", "next_to", "microphone")),
])
def test_verbs_the_lemmatiser_took_for_rare_ones(text, want):
    assert want in relations(text)


def test_swinging_from_a_branch_still_hangs():
    assert ("monkey", "hanging_from", "branch") in relations("A monkey swinging from a branch.")


@pytest.mark.parametrize("text", ["A dirt bike parked by a truck.", "Two boys riding dirt bikes on a trail.",
                                  "A dirtbike next to a tree."])
def test_a_dirt_bike_is_a_motorcycle(text):
    got = counts(text)
    assert got["motorcycle"] >= 1 and got["bicycle"] == 0


def test_a_bike_on_a_dirt_road_is_still_a_bicycle():
    assert counts("A bike on a dirt road.")["bicycle"] == 1


@pytest.mark.parametrize(("text", "word"), [
    # the noun of stopping after "to a" on a verb of coming to one is the act, not a bus stop
    ("A taxi coming to a stop next to a truck.", "stop"),
    ("The bus came to a halt by a fence.", "halt"),
    ("Traffic grinding to a standstill on a bridge.", "standstill"),
])
def test_coming_to_a_stop_draws_no_stop(text, word):
    assert "bus stop" not in counts(text) and "stop" not in counts(text)
    assert not_drawn(text)[word] == "names an act, not a thing to draw"


@pytest.mark.parametrize("text", ["A bus comes to the stop by a bench.", "A woman waits at a stop with a dog."])
def test_a_stop_one_waits_at_is_still_drawn(text):
    got = counts(text)
    assert got["stop"] + got["bus stop"] == 1


@pytest.mark.parametrize(("text", "word"), [
    # what a thing is made of, after a making verb's participle, is no second thing to draw
    ("A girl in a crown made out of oranges.", "oranges"),
    ("A hat made of newspaper on a chair.", "newspaper"),
    ("A teddy bear made from old socks.", "socks"),
    ("A house built of bricks and stone.", "bricks"),
])
def test_what_a_thing_is_made_of_is_not_drawn(text, word):
    assert not_drawn(text)[word] == "names what a thing is made of, not an object"
    assert counts(text)["orange"] == 0 and counts(text)["newspaper"] == 0


def test_making_a_thing_out_of_another_draws_both():
    assert counts("A woman making a sandwich out of bread.")["bread"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # a material the library draws, counted or "a sheet of" it, is a thing ("papers", "a piece of paper")
    ("A pen on a sheet of paper.", ("pen", "on", "paper")),
    ("A cup of coffee on a piece of paper.", ("cup", "on", "paper")),
])
def test_a_piece_of_paper_is_a_thing(text, want):
    assert want in relations(text)


def test_papers_signed_are_drawn_and_paper_as_material_is_not():
    assert counts("A man signing papers at a table.")["paper"] == 2
    assert counts("A paper plate with a donut.")["paper"] == 0
    assert "paper" in not_drawn("A box wrapped in paper.")


@pytest.mark.parametrize("text", [
    # the paper one reads, fetches or carries, or a morning's, is the newspaper (seen by the thirds helpers)
    "A man reading the paper at breakfast.",
    "An old woman reads the morning paper on a bench.",
    "A dog fetching the paper.",
    "A girl is reading a paper at the table.",
])
def test_the_paper_one_reads_is_a_newspaper(text):
    assert counts(text)["newspaper"] == 1 and counts(text)["paper"] == 0


def test_paper_made_into_things_or_folded_is_still_the_material():
    assert "paper" in not_drawn("A boy folding paper into a boat.")
    assert counts("A hat made of paper.")["newspaper"] == 0


@pytest.mark.parametrize(("text", "n"), [
    # a body part the library has a picture of, with no owner, is that thing (seen by the thirds helpers: "a
    # feather on a table" drew the table alone)
    ("A feather on a table.", 1),
    ("Two feathers next to a cup.", 2),
    ("A hat with a feather.", 1),
])
def test_a_loose_feather_is_drawn(text, n):
    assert counts(text)["feather"] == n


@pytest.mark.parametrize("text", [
    "A peacock with beautiful feathers.", "A bird ruffling its feathers.", "The feathers of a swan.",
])
def test_a_birds_own_feathers_are_drawn_with_it(text):
    assert counts(text)["feather"] == 0 and "feathers" in not_drawn(text)
