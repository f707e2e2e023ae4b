"""Readings of the tenth round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category): a rider or a holder who wears something, a
participle after the thing one is next to, what is fought over, what is held up to a part of the body, a plural
compound the tagger read as a verb, and words that name no second thing before a worn or a seen one. Own
sentences, each read wrongly before; parsed with the library's labels, as the pipeline parses them."""

from __future__ import annotations

from functools import partial

import pytest

from tests.language import readings
from tests.language.library_labels import PICTURED

counts = partial(readings.counts, pictured=PICTURED)
relations = partial(readings.relations, pictured=PICTURED)
not_drawn = partial(readings.not_drawn, pictured=PICTURED)
holding = partial(readings.held, pictured=PICTURED)


@pytest.mark.parametrize(("text", "want"), [
    # the verb after what one wears is the wearer's, however the parse hangs it: a second object of "wearing"
    ("A man wearing a helmet riding a motorcycle.", ("man", "on", "motorcycle")),
    ("A girl wearing a helmet riding a scooter.", ("girl", "on", "scooter")),
    # a worn thing after "and" tagged a verb, joined to "wearing" or to the wearer
    ("A man wearing a jacket and tie riding a bicycle.", ("man", "on", "bicycle")),
    ("A man in a suit and tie riding a horse.", ("man", "on", "horse")),
])
def test_a_rider_who_wears_something_still_rides(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    ("A boy wearing a helmet holding a skateboard.", ("skateboard", "next_to", "boy")),
    # the participle hung on the worn thing
    ("A man wearing a cap carrying a bag.", ("bag", "next_to", "man")),
    ("A man wearing a tie holding a phone.", ("cell phone", "next_to", "man")),
])
def test_a_holder_who_wears_something_still_holds(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want", "absent"), [
    # the participle after "next to" a thing is the one's next to it: the thing does not hold, eat or sleep
    ("A girl next to a tree holding a kite.", ("kite", "above", "girl"), ("kite", "above", "tree")),
    ("A boy next to a fence eating an apple.", ("apple", "next_to", "boy"), ("fence", "next_to", "apple")),
    ("A cat next to a sofa sleeping on a rug.", ("cat", "on", "rug"), ("sofa", "on", "rug")),
])
def test_a_participle_after_next_to_a_thing_is_the_ones_beside_it(text, want, absent):
    got = relations(text)
    assert want in got
    assert absent not in got


def test_a_participle_after_next_to_one_who_can_do_it_stays():
    # a person one is next to keeps the participle, and a surface still holds what is on it
    assert ("baby", "man") in holding("A woman sitting next to a man holding a baby.")
    assert ("cup", "on", "table") in relations("A man next to a table holding a cup.")


@pytest.mark.parametrize(("text", "want"), [
    # held up "to" or "against" a part of one's own is still held: in the hand
    ("A man holding a phone to his ear.", ("cell phone", "man")),
    ("A boy holding a kitten against his chest.", ("cat", "boy")),
    # an -ing form joined by "and" to the noun it says more of is that one's
    ("A woman on a bench and holding an umbrella.", ("umbrella", "woman")),
    ("A coach by the fence and holding a ball.", ("ball", "person")),
])
def test_held_up_to_a_part_or_after_and_is_still_held(text, want):
    assert want in holding(text)


def test_held_at_a_part_of_ones_own_is_still_placed_there():
    assert ("ball", "in", "dog") in relations("A dog holding a ball in its mouth.")
    assert ("bag", "on", "man") in relations("A man holding a bag on his back.")


@pytest.mark.parametrize(("text", "want"), [
    # what is fought or argued "over" is what they contend for: at it, not below them
    ("Two dogs fighting over a frisbee.", ("dog", "near", "frisbee")),
    ("Two birds squabbling over a piece of bread.", ("bird", "near", "bread")),
    ("Two cats wrestling over a ball of yarn.", ("cat", "near", "ball")),
])
def test_what_is_fought_over_is_near_not_below(text, want):
    got = relations(text)
    assert want in got
    assert (want[0], "above", want[2]) not in got


@pytest.mark.parametrize(("text", "want"), [
    ("A bird flying over a boat.", ("bird", "above", "boat")),
    ("A lamp hanging over a table.", ("lamp", "above", "table")),
])
def test_over_after_other_verbs_is_still_above(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    # a multiword name first in its sentence, its first word tagged a name and its plural read as its verb, is
    # that thing, many ("bears" alone drew two bears; with a participle after it, one teddy bear)
    ("Teddy bears at a fair using cameras.", {"teddy bear": 2, "camera": 2}),
    ("Teddy bears in a shop window.", {"teddy bear": 2}),
    ("Teddy bears on a sofa.", {"teddy bear": 2, "sofa": 1}),
    # the name's first word hung on the plural as a compound
    ("teddy bears at a fair using kites to take pictures.", {"teddy bear": 2, "kite": 2}),
])
def test_a_multiword_plural_tagged_a_verb_is_many(text, want):
    got = counts(text)
    assert {k: got[k] for k in want} == want
    assert "bear" not in got


def test_a_multiword_singular_before_its_verb_is_one():
    assert counts("A teddy bear bears a sign.")["teddy bear"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # "a cloud of" a thing is that thing, as "a sea of" is: no cloud in the sky; a singular is one mass of it
    ("A truck driving through a cloud of steam.", {"truck": 1, "steam": 1}),
    ("A cloud of flies around a cow.", {"fly": 4, "cow": 1}),
    ("A mountain of rice on a plate.", {"rice": 1, "plate": 1}),
])
def test_a_cloud_of_things_is_those_things(text, want):
    assert counts(text) == want


def test_a_cloud_on_its_own_is_still_a_cloud():
    assert counts("A plane flying into a cloud.")["cloud"] == 1


@pytest.mark.parametrize(("text", "absent"), [
    # "in" a land form right after a place of the setting says where that place is, not the thing before it
    ("A bird flying over a town in the hills.", ("bird", "in", "hill")),
    ("A kite high above a village park in the mountains.", ("kite", "in", "mountain")),
])
def test_in_the_hills_after_a_place_is_that_places(text, absent):
    assert absent not in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    ("A man on a street in a car.", ("man", "in", "car")),
    ("A cat in a room in a box.", ("cat", "in", "box")),
])
def test_in_a_thing_after_a_place_is_still_the_things(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    # the -ing form hung on clothes that are not drawn is the wearer's: "with", "in" or "wearing" them
    ("A man in a red jacket pulling a sled.", ("man", "next_to", "sled")),
    ("A girl in a pink shirt eating a banana.", ("banana", "next_to", "girl")),
    ("A man wearing a jacket pulling a cart.", ("man", "next_to", "cart")),
    ("A man wearing sandals riding a bike.", ("man", "on", "bicycle")),
])
def test_a_participle_after_clothes_not_drawn_is_the_wearers(text, want):
    assert want in relations(text)


def test_a_thing_in_a_backpack_is_not_its_wearer():
    # "in" a pictured worn thing that holds things is no wearing: the cat rides, whatever the backpack does
    assert ("cat", "on", "bicycle") in relations("A cat in a backpack riding a bike.")


@pytest.mark.parametrize(("text", "want"), [
    # a pet before "toy" names whom the toy is for: the toys are drawn, no dog or cat for the word
    ("A puppy chewing on a dog toy.", {"dog": 1}),
    ("A basket of cat toys.", {"cat": 0}),
])
def test_a_pet_before_toy_is_whom_it_is_for(text, want):
    got = counts(text)
    assert {k: got[k] for k in want} == want
    assert got["ball"] >= 1


@pytest.mark.parametrize(("text", "want"), [
    # another animal before "toy" says what the toy is: a toy rabbit; "a toy dog" is a dog all the same
    ("A stuffed bunny rabbit toy on a bed.", {"rabbit": 1, "bed": 1}),
    ("A toy dog on a shelf.", {"dog": 1, "shelf": 1}),
])
def test_another_animal_before_toy_is_the_toys_kind(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # worn things drawn on their wearers, in the plural with no number, follow the wearers' count: one each
    ("Three men in hats standing by a car.", {"man": 3, "hat": 3}),
    ("Four boys wearing helmets on bikes.", {"boy": 4, "helmet": 4}),
    ("Five girls with hats on a bench.", {"girl": 5, "hat": 5}),
])
def test_worn_things_in_the_plural_follow_their_wearers(text, want):
    got = counts(text)
    assert {k: got[k] for k in want} == want


def test_a_worn_thing_with_its_own_number_keeps_it():
    assert counts("Three men wearing a hat.")["hat"] == 1


@pytest.mark.parametrize(("text", "want"), [
    # before a counted plural the parse hangs the first thing on the number's determiner: still held
    ("A table carries a vase and two cups.", {("vase", "on", "table"), ("cup", "on", "table")}),
    ("A shelf holding a clock and three books.", {("clock", "on", "shelf"), ("book", "on", "shelf")}),
    ("A girl holding a kite and two balloons.", {("kite", "above", "girl"), ("balloon", "above", "girl")}),
])
def test_every_thing_joined_before_a_counted_object_is_held(text, want):
    assert want <= relations(text)


@pytest.mark.parametrize(("text", "verb"), [
    # no verb but "be" relates the sleeper and the bed: the adjective or participle is the frame's verb, which lays
    # a person down in the scene (app.scene.seating.pose_on)
    ("A boy asleep in his bed.", "asleep"),
    ("The woman is asleep on the couch.", "asleep"),
    ("An old man fast asleep on a bench.", "asleep"),
    ("A sleeping girl on a sofa.", "sleeping"),
    # the participle tagged the noun the sleeper's name modifies, the "on" hung on it
    ("A kitten napping on a bench.", "napping"),
    ("A puppy dozing on the bed.", "dozing"),
    ("A tabby cat naps on the sofa.", "naps"),
])
def test_a_sleeper_with_no_verb_of_its_own_has_the_lying_word_as_its_verb(text, verb):
    from app.language import parse_description

    d = parse_description(text, pictured=PICTURED)
    assert [f.verb for f in d.frames] == [verb]


@pytest.mark.parametrize(("text", "want", "absent"), [
    # "with" hangs on what the thing does: the other is beside the one doing it, not inside or on it
    ("Two mugs playing with a kitten.", ("cat", "next_to", "cup"), ("cat", "in", "cup")),
    ("Two buckets dancing with a dog.", ("dog", "next_to", "bucket"), ("dog", "in", "bucket")),
    ("A cat on a bed playing with a ball.", ("ball", "next_to", "cat"), ("ball", "on", "bed")),
])
def test_with_on_an_activity_is_beside_the_doer(text, want, absent):
    got = relations(text)
    assert want in got and absent not in got


@pytest.mark.parametrize(("text", "want"), [
    ("A basket filled with apples.", ("apple", "in", "basket")),
    ("A bucket sitting on the floor with a mop.", ("mop", "in", "bucket")),
])
def test_with_on_filling_or_standing_still_says_what_is_kept(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want"), [
    # spectacles are counted in pairs: glasses counted bare are drinking glasses
    ("Two glasses sit on a tray.", {"wine glass": 2, "tray": 1}),
    ("Three glasses on a kitchen counter.", {"wine glass": 3, "counter": 1}),
    # worn, or counted in pairs: spectacles
    ("A woman wearing glasses.", {"woman": 1, "glasses": 1}),
    ("Two pairs of glasses on a desk.", {"glasses": 2, "desk": 1}),
])
def test_glasses_counted_bare_are_drinking_glasses(text, want):
    assert counts(text) == want
