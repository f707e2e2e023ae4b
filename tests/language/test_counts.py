"""Counts: the numbers a person would draw for what a description says, one test per construction
(app/language/counts.py)."""

from __future__ import annotations

from collections import Counter
from fractions import Fraction

import pytest

from app.language import parse_description
from app.language.counts import Constraint, Group, Reading, _search, normalise_numbers
from app.language.lexicon import MAX_COUNT


def counts(text: str) -> dict[str, int]:
    return dict(Counter(e.label for e in parse_description(text).entities))


# --- numbers ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("4 dogs and twelve cats.", {"dog": 4, "cat": 12}),
    ("There are 2 dogs and 10 cats.", {"dog": 2, "cat": 10}),
    ("I see two cats and one dog on the bed.", {"cat": 2, "dog": 1, "bed": 1}),
    ("There are two bananas, one apple and three oranges.", {"banana": 2, "apple": 1, "orange": 3}),
    ("Seven people are standing near four cars.", {"person": 7, "car": 4}),
])
def test_numbers_in_words_and_digits(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("words", "want"), [
    ("two hundred", ["#200"]), ("twenty - one", ["#21"]), ("a hundred and twenty", ["#120"]),
    ("a dozen", ["#12"]), ("half a dozen", ["#6"]), ("three dozen", ["#36"]), ("1,000", ["#1000"]),
    ("at least three", ["at", "least", "#3"]), ("two or three", ["#2", "or", "#3"]),
])
def test_number_expressions_are_one_number(words, want):
    assert normalise_numbers(words.split()) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A dozen apples are in a bowl.", {"apple": 12, "bowl": 1}),
    ("Half a dozen oranges lie next to a cake.", {"orange": 6, "cake": 1}),
    ("A pair of cats sleeps on a bed.", {"cat": 2, "bed": 1}),
    ("A pair of scissors is next to a book.", {"scissors": 1, "book": 1}),
    ("A couple of horses and a dozen sheep.", {"horse": 2, "sheep": 12}),
    ("Both dogs are sitting on the sofa.", {"dog": 2, "sofa": 1}),
])
def test_number_words_for_groups(text, want):
    assert counts(text) == want


# --- bounds and ranges --------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "label", "lo", "hi"), [
    ("There are at least three dogs in the park.", "dog", 3, MAX_COUNT),
    ("No less than four birds sit on a wire.", "bird", 4, MAX_COUNT),
    ("Three or more cats.", "cat", 3, MAX_COUNT),
    ("At most two cats sit on the couch.", "cat", 1, 2),
    ("There are no more than three cups on the table.", "cup", 1, 3),
    ("Up to five bicycles are parked near a bench.", "bicycle", 1, 5),
    ("There are more than two dogs.", "dog", 3, MAX_COUNT),
    ("Fewer than four cats are on the bed.", "cat", 1, 3),
    ("There are less than 3 cats on a sofa.", "cat", 1, 2),
    ("There are two or three dogs.", "dog", 2, 3),
    ("Between three and five horses graze.", "horse", 3, 5),
    ("Exactly four birds are on the bench.", "bird", 4, 4),
])
def test_bounds(text, label, lo, hi):
    assert lo <= counts(text)[label] <= hi


def test_a_bound_draws_its_number():
    assert counts("There are at least three dogs.") == {"dog": 3}
    assert counts("There are at most four cats.") == {"cat": 4}


# --- quantity words ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "label", "lo", "hi"), [
    ("There are a few dogs.", "dog", 2, 4),
    ("There are several cats on a bed.", "cat", 3, 6),
    ("Some apples are on a table.", "apple", 2, 5),
    ("Many birds sit on a tree.", "bird", 4, MAX_COUNT),
    ("There are a lot of birds in the sky.", "bird", 3, MAX_COUNT),
    ("Rows of parking meters.", "parking meter", 2, 6),
    ("A small herd of giraffe in an open field.", "giraffe", 2, 6),
    ("A rack of very many different colored ties.", "tie", 4, MAX_COUNT),
    ("An elephant with several other elephants.", "elephant", 4, 7),
    ("A group of elephants and two zebras.", "elephant", 2, 6),
    ("A number of cats are on the sofa.", "cat", 2, 6),
    ("Dogs play in the park.", "dog", 2, 2),
])
def test_quantity_words(text, label, lo, hi):
    assert lo <= counts(text)[label] <= hi


def test_a_mass_noun_with_some_is_one():
    assert counts("Some broccoli is next to a fork.") == {"broccoli": 1, "fork": 1}


@pytest.mark.parametrize(("text", "want"), [
    ("Two slices of pizza sitting on a plate next to a fork.", {"pizza": 1, "plate": 1, "fork": 1}),
    ("A couple of pieces of pizza.", {"pizza": 1}),
    ("Four different kinds of donuts on a plate.", {"donut": 4, "plate": 1}),
    ("Three cows sitting in piles of hay.", {"cow": 3, "hay": 3}),
])
def test_group_nouns_count_parts_or_kinds(text, want):
    # a slice is part of one pizza; four kinds of donuts are four donuts
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("There are three cats on the sofa and two more cats on the floor.", {"cat": 5, "sofa": 1}),
    ("Two black and white cows graze on green grass while many more cows and a silo are featured in the "
     "background.", {"cow": 6, "silo": 1}),
])
def test_more_of_the_same_object_is_more_besides(text, want):
    assert counts(text) == want


# --- zero --------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("There are no dogs, only two cats.", {"cat": 2}),
    ("A bed and a clock but no chairs.", {"bed": 1, "clock": 1}),
    ("A table without chairs.", {"table": 1}),
    ("Three dogs and no cats are on the grass.", {"dog": 3}),
    ("There are zero dogs and two cats.", {"cat": 2}),
    ("Not a single cat is on the sofa, but there are three dogs.", {"sofa": 1, "dog": 3}),
])
def test_no_and_without_draw_none(text, want):
    assert counts(text) == want


# --- caps --------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("text", ["There are 1000 birds in the sky.", "A picture of 1,000 birds.",
                                  "Hundreds of birds fly over a boat.", "Fifteen birds.", "Two hundred birds."])
def test_too_many_are_capped_and_the_record_says_so(text):
    d = parse_description(text)
    assert Counter(e.label for e in d.entities)["bird"] == MAX_COUNT
    bird = next(c for c in d.counts if c.label == "bird")
    assert bird.capped and bird.count == MAX_COUNT and len(bird.ids) == MAX_COUNT
    assert f"at most {MAX_COUNT}" in bird.how


def test_a_comparison_past_the_cap_is_weakened_and_said():
    d = parse_description("There are twelve dogs and twice as many cats.")
    assert counts("There are twelve dogs and twice as many cats.") == {"dog": 12, "cat": 12}
    cat = next(c for c in d.counts if c.label == "cat")
    assert "could not hold" in cat.how and "more than" in cat.how


# --- comparisons with a number -----------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("There are two dogs and twice as many cats.", {"dog": 2, "cat": 4}),
    ("Two cats and three times as many birds.", {"cat": 2, "bird": 6}),
    ("There are one plate and twice as many bananas.", {"plate": 1, "banana": 2}),
    ("There are four birds and half as many kites.", {"bird": 4, "kite": 2}),
    ("Two trains and half as many buses.", {"train": 2, "bus": 1}),
    ("Three elephants and as many giraffes.", {"elephant": 3, "giraffe": 3}),
    ("There are three cups and the same number of bowls.", {"cup": 3, "bowl": 3}),
    ("There are four cows and an equal number of horses.", {"cow": 4, "horse": 4}),
    ("Four dogs sit on a couch, and there are twice as many cats on the floor.", {"dog": 4, "sofa": 1, "cat": 8}),
])
def test_ratio_and_equality_with_the_object_before(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Five sheep and two fewer cows.", {"sheep": 5, "cow": 3}),
    ("There are two dogs and one more cat than dogs.", {"dog": 2, "cat": 3}),
    ("There are three more horses than cows; there is one cow.", {"horse": 4, "cow": 1}),
    ("There are four more dogs than cats, and three cats.", {"dog": 7, "cat": 3}),
    ("The number of clocks is one less than that of vases; there are three vases.", {"clock": 2, "vase": 3}),
    ("There are five sheep in a field. The number of dogs is two less than the number of sheep.",
     {"sheep": 5, "dog": 3}),
])
def test_differences(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("The number of cats is more than that of dogs; there are two dogs.", {"cat": 3, "dog": 2}),
    ("There are as many cups as bottles; there are three bottles.", {"cup": 3, "bottle": 3}),
    ("There are more cars than buses. There are two buses.", {"car": 3, "bus": 2}),
    ("There are two dogs. The number of cats is twice that of dogs.", {"dog": 2, "cat": 4}),
    ("The number of zebras is three times that of giraffes. There is one giraffe.", {"zebra": 3, "giraffe": 1}),
    ("There are twice as many bicycles as cars, and the number of cars is three.", {"bicycle": 6, "car": 3}),
    ("There are as many chairs as there are tables, and there are three tables.", {"chair": 3, "table": 3}),
])
def test_a_count_said_later_anchors_the_comparison(text, want):
    # the second clause counts the objects the comparison named: the same dogs, not two more
    assert counts(text) == want


def test_a_comparison_with_objects_counted_before_names_them():
    assert counts("Three dogs and more cats than dogs.") == {"dog": 3, "cat": 4}
    assert counts("There are three boats and fewer surfboards than boats.") == {"boat": 3, "surfboard": 2}


@pytest.mark.parametrize(("text", "want"), [
    ("The number of cats is three and the number of dogs is two.", {"cat": 3, "dog": 2}),
    ("The number of oranges is half the number of apples, which is six.", {"orange": 3, "apple": 6}),
    ("There are four pizzas and the quantity of cakes is the same.", {"pizza": 4, "cake": 4}),
    ("There are four bananas and an equal number of apples and oranges.", {"banana": 4, "apple": 4, "orange": 4}),
])
def test_the_number_of_said_as_a_number(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("The number of cats is equal to that of dogs.", {"cat": 2, "dog": 2}),
    ("The number of horses is equal to that of cows; there are two cows.", {"horse": 2, "cow": 2}),
    ("The number of chairs equals the number of tables; there are two tables.", {"chair": 2, "table": 2}),
    ("There are the same number of cats as dogs, and there are five dogs.", {"cat": 5, "dog": 5}),
    ("The same number of cups and plates.", {"cup": 2, "plate": 2}),
    ("An equal number of cats and dogs; there are four dogs.", {"cat": 4, "dog": 4}),
    ("The cats and dogs are equal in number; there are three cats.", {"cat": 3, "dog": 3}),
    ("The number of cats and dogs is the same; there are three dogs.", {"cat": 3, "dog": 3}),
])
def test_the_same_number(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("The equal number of cups and bottles: three of each.", {"cup": 3, "bottle": 3}),
    ("Apples and oranges, four of each.", {"apple": 4, "orange": 4}),
    ("The same number of apples and oranges are in a bowl: three of each.", {"apple": 3, "orange": 3, "bowl": 1}),
    ("Cups and plates. Two of each.", {"cup": 2, "plate": 2}),
])
def test_n_of_each(text, want):
    assert counts(text) == want


# --- comparisons without a number: small counts that satisfy them --------------------------------------------------
@pytest.mark.parametrize(("text", "more", "fewer"), [
    ("There are more cats than dogs.", "cat", "dog"),
    ("More birds than planes are in the sky.", "bird", "airplane"),
    ("Fewer apples than oranges are on the table.", "orange", "apple"),
    ("There are three cups and fewer bottles.", "cup", "bottle"),
    ("The number of cats is more than that of dogs.", "cat", "dog"),
    ("The number of cats is less than that of dogs.", "dog", "cat"),
    ("Cats outnumber dogs.", "cat", "dog"),
    ("Bottles outnumber cups.", "bottle", "cup"),
    ("The dogs are outnumbered by the cats.", "cat", "dog"),
    ("Cats are more numerous than dogs.", "cat", "dog"),
    ("There are many more cats than dogs.", "cat", "dog"),
])
def test_more_and_fewer_say_which_has_more(text, more, fewer):
    got = counts(text)
    assert got[more] > got[fewer] >= 1
    assert got[more] <= 4  # small sensible numbers


def test_without_a_number_the_other_object_is_a_plural_and_the_compared_one_a_step_from_it():
    assert counts("There are more cats than dogs.") == {"cat": 3, "dog": 2}
    assert counts("There are fewer dogs than cats.") == {"dog": 2, "cat": 3}
    assert counts("There are twice as many dogs as cats.") == {"dog": 4, "cat": 2}
    assert counts("There are as many cups as plates.") == {"cup": 2, "plate": 2}
    assert counts("There is one more cat than dogs.") == {"cat": 3, "dog": 2}


@pytest.mark.parametrize(("text", "want"), [
    ("A man with more than two dogs.", {"man": 1, "dog": 3}),
    ("A man with fewer than three dogs.", {"man": 1, "dog": 2}),
    ("A cat sits on more than one pillow.", {"cat": 1, "pillow": 2}),
])
def test_more_than_a_number(text, want):
    assert counts(text) == want


def test_at_least_as_many():
    got = counts("There are at least as many chairs as tables; there are two tables.")
    assert got["table"] == 2 and got["chair"] >= 2


# --- several comparisons at once -----------------------------------------------------------------------------------
@pytest.mark.parametrize("text", [
    "There are more cats than dogs, and more dogs than birds.",
    "There are five cars, but fewer buses than cars, and more trucks than buses.",
    "There are more birds than trees and more trees than houses; there is one house and there are two trees.",
    "The number of vases is larger than that of clocks, and the number of clocks is larger than that of books.",
])
def test_chains_of_comparisons_all_hold(text):
    got = counts(text)
    values = list(got.values())
    if "car" in got:
        assert got["car"] == 5 and got["bus"] < 5 and got["truck"] > got["bus"]
    else:
        assert values == sorted(values, reverse=True) and len(set(values)) == len(values)


@pytest.mark.parametrize(("text", "want"), [
    ("There are five cups, and the number of bowls is less than that of cups by two.", {"cup": 5, "bowl": 3}),
    ("The number of books equals that of vases plus one; there are two vases.", {"book": 3, "vase": 2}),
])
def test_differences_said_after_the_object(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # the dogs of two phrases together
    ("There are two black dogs and three white dogs, and more cats than dogs.", {"dog": 5, "cat": 6}),
    ("Two dogs sit on a sofa and a dog lies on the floor; there are as many cats as dogs.",
     {"dog": 3, "sofa": 1, "cat": 3}),
    # apples of two colours are two groups
    ("There are twice as many red apples as green apples; there are two green apples.", {"apple": 6}),
    # one entity per colour named, and the comparison counts them
    ("The grey and yellow parts are on a table, and there are twice as many cups as parts.",
     {"workpiece": 2, "table": 1, "cup": 4}),
])
def test_comparisons_over_objects_named_in_several_phrases(text, want):
    assert counts(text) == want


def test_two_differences_chained():
    assert counts("There are two more cups than bowls and one more bowl than plates; there are two plates.") == {
        "cup": 5, "bowl": 3, "plate": 2}


# --- distribution ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Each of the three boys holds a kite.", {"boy": 3, "kite": 3}),
    ("There are three bowls, each with an orange.", {"bowl": 3, "orange": 3}),
    ("Two tables with a vase on each.", {"table": 2, "vase": 2}),
    ("Two plates with three apples each.", {"plate": 2, "apple": 6}),
    ("There are three apples on each plate, and two plates.", {"apple": 6, "plate": 2}),
    ("Each cat sits on a chair.", {"cat": 2, "chair": 2}),
])
def test_each(text, want):
    assert counts(text) == want


def test_each_of_a_noun_that_is_no_object_distributes_nothing():
    assert counts("Two bookshelves stand on each side of a doorway.") == {"bookshelf": 2, "doorway": 1}


# --- not counts --------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("text", [
    "A dog bigger than a horse.", "A cat is more beautiful than a dog.", "The man has more hair than the dog.",
    "A tree is taller than a house and a car is smaller than a bus.", "The dog is as big as the horse.",
    "A horse runs faster than a car.",
])
def test_sizes_and_qualities_compared_are_not_counts(text):
    assert set(counts(text).values()) == {1}


def test_counts_that_compare_nothing_stay_as_said():
    assert counts("two dogs and three birds") == {"dog": 2, "bird": 3}
    assert counts("Two cups are on the table.") == {"cup": 2, "table": 1}
    assert counts("A dog is on a sofa. The dog is lovely. A dog is under the sofa.") == {"dog": 2, "sofa": 1}


# --- the record ----------------------------------------------------------------------------------------------------
def test_every_count_is_recorded_with_how_it_was_chosen():
    d = parse_description("The number of cats is more than that of dogs; there are two dogs.")
    by_label = {c.label: c for c in d.counts}
    assert set(by_label) == {"cat", "dog"}
    assert by_label["dog"].count == 2 and "2 as written" in by_label["dog"].how
    assert by_label["cat"].count == 3 and "more than" in by_label["cat"].how
    assert by_label["cat"].ids == tuple(e.id for e in d.entities if e.label == "cat")
    assert d.to_dict()["counts"][0]["label"] == "cat"


def test_counts_are_deterministic():
    text = "There are more cats than dogs and fewer birds than cats."
    assert len({tuple(sorted(counts(text).items())) for _ in range(3)}) == 1


# --- the solver ----------------------------------------------------------------------------------------------------
def _group(i: int, reading: Reading) -> Group:
    return Group(i, f"x{i}", [], reading)


def test_the_search_satisfies_every_constraint_with_the_least_change():
    free = Reading(1, MAX_COUNT, None, 2, MAX_COUNT)
    plural = Reading(1, MAX_COUNT, 2, 2, MAX_COUNT)
    groups = [_group(0, free), _group(1, plural), _group(2, Reading.exact(1, "one"))]
    cons = [Constraint((0,), ">", (1,)), Constraint((1,), ">", (2,))]
    assert _search(groups, cons) == {0: 3, 1: 2, 2: 1}
    assert _search(groups, [Constraint((0,), "=", (1,), Fraction(3), 1)]) == {0: 7, 1: 2, 2: 1}


def test_the_search_says_when_nothing_fits():
    groups = [_group(0, Reading.exact(2, "two")), _group(1, Reading.exact(3, "three"))]
    assert _search(groups, [Constraint((0,), ">", (1,))]) is None


def test_a_weakened_constraint_keeps_its_direction():
    c = Constraint((0,), "=", (1,), Fraction(2))
    assert c.weakened().op == ">" and c.weakened().weakened().op == ">=" and c.weakened().weakened().weakened() is None
    assert Constraint((0,), "=", (1,), diff=-2).weakened().op == "<"
