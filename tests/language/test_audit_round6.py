"""Readings of the sixth round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category) and on errors known before it: counted pairs of
things that come two to a pair, bare plural drinking glasses of a drink, an abstract noun after "out of", a
pronoun or a possessive naming the thing already drawn, and whose wearing a worn thing's reason names. Own
sentences, each read wrongly before."""

from __future__ import annotations

import pytest

from tests.language.readings import counts, not_drawn, relations


@pytest.mark.parametrize(("text", "want"), [
    # a pair of shoes is two shoes: every pair counted is two of them
    ("Three pairs of boots next to a toaster.", {"boot": 6, "toaster": 1}),
    ("Two pairs of socks on a sofa.", {"sock": 4, "sofa": 1}),
    ("A giraffe beside four pairs of gloves.", {"giraffe": 1, "glove": 8}),
    ("A pair of sneakers on a suitcase.", {"sneaker": 2, "suitcase": 1}),
])
def test_counted_pairs_of_things_two_to_a_pair_are_two_each(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a thing that is one pair ("skis", "scissors") stays one a pair
    ("Three pairs of skis on a bus.", {"skis": 3, "bus": 1}),
    ("A pair of scissors next to a laptop.", {"scissors": 1, "laptop": 1}),
])
def test_pairs_of_a_thing_that_is_one_stay_one_each(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # "glasses" said bare before a drink are drinking glasses, several; a number counts them, water included
    ("Glasses of beer on a skateboard.", {"wine glass": 2, "skateboard": 1}),
    ("Some glasses of white wine next to an elephant.", {"wine glass": 2, "elephant": 1}),
    ("Three glasses of water beside a keyboard.", {"wine glass": 3, "keyboard": 1}),
])
def test_plural_glasses_of_a_drink_are_one_glass_each(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "word", "want"), [
    # a bare noun after "out of" that names nothing drawable is how a thing is, not a thing it is out of
    ("A blurry shot of a zebra on a bench, out of focus.", "focus", {"zebra": 1, "bench": 1}),
    ("A microwave out of order next to a sink.", "order", {"microwave": 1, "sink": 1}),
    ("A cake just out of reach of a dog.", "reach", {"cake": 1, "dog": 1}),
])
def test_a_bare_state_after_out_of_is_no_thing(text, word, want):
    assert counts(text) == want
    assert not_drawn(text)[word] == "names no thing to draw"


@pytest.mark.parametrize(("text", "want"), [
    # a thing said with its article, or a drawable thing, is still what one is out of
    ("A pizza falling out of a toaster.", {"pizza": 1, "toaster": 1}),
    ("A kite rising out of a bowl.", {"kite": 1, "bowl": 1}),
])
def test_a_thing_after_out_of_stays_a_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want", "relation"), [
    # "her" / "his" of a body part in a phrase hanging from the verb's object: the subject's, no person of its own
    ("A fire hydrant carries a backpack over her shoulder.", {"fire hydrant": 1, "backpack": 1},
     ("backpack", "above", "fire hydrant")),
    ("A microwave holds an umbrella over his head.", {"microwave": 1, "umbrella": 1},
     ("umbrella", "above", "microwave")),
])
def test_a_possessive_in_a_phrase_on_the_object_is_the_subjects(text, want, relation):
    assert counts(text) == want
    assert relation in relations(text)


def test_a_possessive_of_a_person_stays_the_persons():
    assert ("umbrella", "above", "woman") in relations("A woman holds an umbrella over her head.")


@pytest.mark.parametrize(("text", "want", "relation"), [
    # a thing dressed as a person ("in" clothes or a hat) is who "her" / "him" is, with no verb in the sentence
    ("A toaster in a red hat with a clock behind her.", {"toaster": 1, "hat": 1, "clock": 1},
     ("clock", "behind", "toaster")),
    ("A bottle in a yellow raincoat and a bench behind him.", {"bottle": 1, "bench": 1},
     ("bench", "behind", "bottle")),
])
def test_a_pronoun_after_a_dressed_thing_is_that_thing(text, want, relation):
    assert counts(text) == want
    assert relation in relations(text)


def test_a_pronoun_after_an_undressed_thing_still_names_a_person():
    assert counts("A bench with a clock behind her.")["woman"] == 1


@pytest.mark.parametrize(("text", "word", "why"), [
    # a worn thing's reason says who wears it: a person, an animal or a thing of the unexpected
    ("A girl in a green raincoat next to a bus.", "raincoat", "worn by the girl, not drawn on its own"),
    ("A horse wearing a sweater beside a fence.", "sweater", "worn by the horse, not drawn on its own"),
    ("A laptop in a tiny tuxedo on a desk.", "tuxedo", "worn by the laptop, not drawn on its own"),
    ("Two bananas dressed in jackets.", "jackets", "worn by the bananas, not drawn on its own"),
    ("A pair of skis in a cardigan.", "cardigan", "worn by the skis, not drawn on its own"),
    ("He is wearing a coat.", "coat", "worn by him, not drawn on its own"),
    # the parse hangs "wearing" on the tie, which wears nothing: the one the sentence is about wears the dress
    ("A woman tying a neck tie wearing a dress.", "dress", "worn by the woman, not drawn on its own"),
])
def test_a_worn_things_reason_names_its_wearer(text, word, why):
    assert not_drawn(text)[word] == why


@pytest.mark.parametrize(("text", "game", "want"), [
    # an adjective before a game played or watched says what kind of game it is: still no ball to draw
    ("A toaster playing indoor tennis.", "tennis", {"toaster": 1}),
    ("Two giraffes watching professional baseball on a tv.", "baseball", {"giraffe": 2, "tv": 1}),
])
def test_a_game_with_an_adjective_is_still_a_game(text, game, want):
    assert counts(text) == want
    assert not_drawn(text)[game] == "names a game, not a thing to draw"


def test_a_ball_played_with_its_article_is_drawn():
    assert counts("A horse playing with a red football.")["ball"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # a verb after a multiword name whose last word the tagger read as an adjective is no plural noun
    ("A lonely fire hydrant begs for a sandwich.", {"fire hydrant": 1, "sandwich": 1}),
    ("A fire hydrant sings beside a zebra.", {"fire hydrant": 1, "zebra": 1}),
])
def test_a_verb_after_a_name_tagged_an_adjective_is_no_thing(text, want):
    assert counts(text) == want


def test_an_animals_possessive_in_a_phrase_on_the_object_is_the_animals():
    # with an animal in the description the possessive was left unresolved: no relation at all
    assert ("kite", "above", "zebra") in relations("A zebra lifts a kite over his head.")


def test_a_pronoun_after_a_thing_in_a_hat_is_the_thing_not_the_hat():
    # (the hat is worn by the train: on it, app.language.worn)
    assert relations("A train in a tiny hat with a bird above him.") == {("bird", "above", "train"),
                                                                         ("hat", "on", "train")}


def test_a_game_the_parse_reads_as_described_by_its_verb_is_still_a_game():
    # the tagger hangs "playing" on the game as an adjective, and the article with it
    text = "A refrigerator playing outdoor volleyball near a boat."
    assert counts(text) == {"refrigerator": 1, "boat": 1}


def test_a_possessive_in_a_phrase_of_a_phrase_is_the_acting_things():
    # "her hand" hangs from the phone, the phone from "with", "with" from the -ing verb of the vase
    assert counts("A vase strolling down a road with a cell phone in her hand.") == {"vase": 1, "cell phone": 1}


def test_a_pronoun_after_a_thing_with_glasses_is_that_thing():
    text = "A kite with sunglasses with a bench behind her."
    assert counts(text) == {"kite": 1, "glasses": 1, "bench": 1}
    assert ("bench", "behind", "kite") in relations(text)


@pytest.mark.parametrize(("text", "container"), [
    # contents the lexicon calls a backdrop ("water", "sand") are a container's contents all the same: the
    # container then shares the place of what "and" joins it to, as "a cup of coffee and a spoon" does
    ("Two glasses of water and a fork on a suitcase.", "wine glass"),
    ("A bottle of water and a banana on a chair.", "bottle"),
    ("A bucket of sand and a frisbee under a bench.", "bucket"),
])
def test_a_container_of_a_backdrop_word_shares_the_place_of_what_it_is_joined_to(text, container):
    place = {"suitcase", "chair", "bench"}
    assert any(a == container and t in place for a, _, t in relations(text)), relations(text)
