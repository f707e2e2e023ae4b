"""Readings of the third round of the issue-12 language audit: closed compounds split at a verb's -ing form, "into"
of verbs that do not go inside, what a hand works on resting on the support named after it, counts of pieces and
slices, a picture that hangs somewhere. Own sentences, each read wrongly before."""

from __future__ import annotations

from collections import Counter

import pytest

from app.language import parse_description
from tests.language.library_labels import PICTURED
from tests.language.readings import counts, not_drawn, relations


@pytest.mark.parametrize(("text", "want"), [
    # a verb's -ing form is no closed compound of an -ing noun ("par-king"); a parking spot is a place
    ("A van waits in a parking spot.", {"van": 1}),
    ("A motorcycle stands in the parking area near a tree.", {"motorcycle": 1, "tree": 1}),
    ("Two cars wait in the parking near a tree.", {"car": 2, "tree": 1}),
    ("A truck stands in the parking.", {"truck": 1}),
])
def test_an_ing_form_is_not_split_into_a_compound(text, want):
    got = counts(text)
    assert "man" not in got and "king" not in got and "ring" not in got and "parking" not in got
    assert all(got[k] == v for k, v in want.items())


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # "into" after a verb of the mouth, the voice or a blow is where it reaches: at the thing, not inside it
    ("A boy bites into an apple.", ("apple", "next_to", "boy"), ("boy", "in", "apple")),  # in his hand
    ("A girl sings into a hairbrush on a bed.", ("girl", "next_to", "hairbrush"), ("girl", "in", "hairbrush")),
    ("A woman is talking into her phone.", ("cell phone", "next_to", "woman"), ("woman", "in", "cell phone")),
    ("A van crashed into a tree.", ("van", "next_to", "tree"), ("van", "in", "tree")),
])
def test_into_of_a_verb_that_does_not_go_inside(text, want, not_want):
    got = relations(text)
    assert want in got
    assert not_want not in got


@pytest.mark.parametrize(("text", "want"), [
    # ... while what is put, poured or climbs into a thing is in it
    ("A man puts a cake into an oven.", ("cake", "in", "oven")),
    ("A cat climbs into a box.", ("cat", "in", "box")),
])
def test_into_that_goes_inside_stays(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # what the hands work on stands on the table, the counter or the stove named right after it; the one working
    # does not get on it
    ("A woman chopping carrots on a counter.", ("carrot", "on", "counter"), ("woman", "on", "counter")),
    ("A girl decorating cookies on a tray.", ("cookie", "on", "tray"), ("girl", "on", "tray")),
    ("The baker is cutting the bread on the desk.", ("bread", "on", "desk"), ("person", "on", "desk")),
    ("A man slicing a tomato on a plate.", ("tomato", "on", "plate"), ("man", "on", "plate")),
])
def test_what_is_worked_on_stands_on_the_work_surface(text, want, not_want):
    got = relations(text)
    assert want in got
    assert not_want not in got


@pytest.mark.parametrize(("text", "want"), [
    # ... a seat or a bed is the one's who works there, and a body part put somewhere is its owner's
    ("A man eats a donut on a bench.", ("man", "on", "bench")),
    ("A dog rests its head on a pillow.", ("dog", "on", "pillow")),
])
def test_the_one_working_stays_on_a_seat(text, want):
    assert want in relations(text)


def test_what_is_put_and_not_drawn_leaves_the_one_putting_it_off_the_thing():
    # "a man hangs a decoration on a fence": the decoration is on the fence, not the man
    assert ("man", "on", "fence") not in relations("A man is hanging a decoration on a fence.")


@pytest.mark.parametrize(("text", "want"), [
    # a bare noun joined by "and" to a thing of its kind is another one ("a big dog and small dog"), also where
    # the words for size or age do not conflict the way colours do, and for a young animal's name
    ("A big dog and small dog play on the grass.", {"dog": 2}),
    ("An old goat and young goat stand by a fence.", {"goat": 2, "fence": 1}),
    ("A mother duck and baby duck swim in a pond.", {"duck": 2}),
    ("A horse and foal graze in a meadow.", {"horse": 2}),
])
def test_a_bare_noun_joined_to_its_kind_is_another_one(text, want):
    got = counts(text)
    assert all(got[k] == v for k, v in want.items()), got


@pytest.mark.parametrize(("text", "want"), [
    # ... while "the" after a comma still refers back, and plurals keep their count
    ("A dog lies on a cat, the cat is asleep.", {"dog": 1, "cat": 1}),
    ("There are more cups than plates and more plates than bowls; there is one bowl and two plates.",
     {"bowl": 1, "plate": 2}),
])
def test_a_definite_or_plural_conjunct_still_refers_back(text, want):
    got = counts(text)
    assert all(got[k] == v for k, v in want.items()), got


@pytest.mark.parametrize(("text", "want"), [
    # a picture another thing stands beside or under, or that hangs on a wall, is a thing in the scene
    ("A framed photo hangs above the fireplace.", {"picture": 1}),
    ("A lamp stands beside a large picture.", {"lamp": 1, "picture": 1}),
    ("Three pictures on the wall over a bed.", {"picture": 3, "bed": 1}),
])
def test_a_picture_that_hangs_in_the_scene_is_drawn(text, want):
    got = counts(text)
    assert all(got[k] == v for k, v in want.items()), got


@pytest.mark.parametrize(("text", "word"), [
    # ... the picture itself, or one taken, is not
    ("Two horses in a black and white photo.", "photo"),
    ("A girl smiles for a picture next to a car.", "picture"),
    ("A picture of a goat on a hill.", "picture"),
])
def test_the_picture_itself_is_not_drawn(text, word):
    assert "picture" not in counts(text)
    assert word in not_drawn(text)


def _pictured_counts(text: str) -> Counter[str]:
    return Counter(e.label for e in parse_description(text, pictured=PICTURED).entities)


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # a noun compound after colours joined by "and" is one thing: the "and" joins the colours, not two things
    # whose second word would be their verb; and a compound's last noun the library draws is no activity
    ("A green and yellow shower curtain in a bathroom.", "curtain", "shower"),
    ("A bathroom with a striped shower curtain hanging.", "curtain", "shower"),
    ("A brown and white dog bed.", "bed", "dog"),
    ("A pink and white bath towel on a rack.", "towel", "bath"),
])
def test_a_compound_after_joined_colours_is_one_thing(text, want, not_want):
    got = _pictured_counts(text)
    assert got[want] == 1 and not_want not in got, got


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # a participle of holding the tagger hangs on a vehicle or a room's thing is the one's who is in it
    ("A boy in a truck holding a puppy.", ("dog", "next_to", "boy"), ("dog", "next_to", "truck")),
    ("A woman in a car holding a phone.", ("cell phone", "next_to", "woman"), ("cell phone", "next_to", "car")),
    ("A boy sitting in a car holding a dog.", ("dog", "next_to", "boy"), ("dog", "next_to", "car")),
])
def test_what_is_held_is_at_the_one_in_the_vehicle(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got, got


@pytest.mark.parametrize(("text", "want"), [
    # ... a container or a surface still holds what it holds
    ("A basket holding four eggs.", ("egg", "in", "basket")),
    ("A tray holding two cups.", ("cup", "on", "tray")),
])
def test_a_container_holding_things_still_holds_them(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(("text", "thing", "n"), [
    # an activity implies the thing it is done on, as the role word does ("a skier"): skiing on skis
    ("A woman skiing down a steep hill.", "skis", 1),
    ("Two boys who are skateboarding in a park.", "skateboard", 2),
    ("A girl laughs while snowboarding.", "snowboard", 1),
])
def test_an_activity_implies_its_thing(text, thing, n):
    got = _pictured_counts(text)
    assert got[thing] == n, got


@pytest.mark.parametrize(("text", "thing"), [
    # ... not a second one when the text names it
    ("A man skiing on red skis.", "skis"),
    ("A kid surfing on a surfboard.", "surfboard"),
])
def test_a_named_thing_is_not_doubled(text, thing):
    assert _pictured_counts(text)[thing] == 1


@pytest.mark.parametrize(("text", "thing"), [
    # ... nor a board for body surfing, nor one for an activity no one in the picture does
    ("A boy body surfing near the shore.", "surfboard"),
    ("A sign prohibiting skateboarding next to a bench.", "skateboard"),
])
def test_no_thing_without_one_doing_the_activity(text, thing):
    assert thing not in _pictured_counts(text)


@pytest.mark.parametrize(("text", "thing"), [
    # a word the library draws after "a", capitalised as a caption's first noun, is that thing, not a name
    ("A Pole with two signs on a street.", "pole"),
    ("A Broom next to a door.", "broom"),
])
def test_a_capitalised_thing_after_an_article_is_no_name(text, thing):
    assert _pictured_counts(text)[thing] == 1
    assert thing not in {n.word for n in parse_description(text, pictured=PICTURED).not_drawn}


def test_a_name_stays_a_name():
    d = parse_description("A man drives a Honda past a giraffe in Africa.", pictured=PICTURED)
    assert {n.word for n in d.not_drawn} >= {"honda", "africa"}


@pytest.mark.parametrize(("text", "gathered", "group"), [
    # a heap, a batch, a load, a fleet, a litter of things is the things (several), not one more thing to draw
    ("A heap of oranges lies on a table.", "orange", "heap"),
    ("A batch of cookies on a tray.", "cookie", "batch"),
    ("A fleet of buses in a depot.", "bus", "fleet"),
    ("A litter of kittens on a blanket.", "cat", "litter"),
    ("A truck with a load of watermelons.", "watermelon", "load"),
])
def test_a_group_noun_is_the_things_it_gathers(text, gathered, group):
    got = counts(text)
    assert group not in got and got[gathered] >= 3, got


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # what a vehicle carries is in it (people, animals) or on it (cargo); a person a motorcycle or a camel carries
    # sits on it; not beside it, as a held thing is beside the person holding it
    ("A van carrying three sheep.", ("sheep", "in", "van"), ("sheep", "next_to", "van")),
    ("A small boat carries two fishermen.", ("man", "in", "boat"), ("man", "next_to", "boat")),
    ("A truck carrying boxes down a road.", ("box", "on", "truck"), ("box", "next_to", "truck")),
    ("A camel carrying a woman across the sand.", ("woman", "on", "camel"), ("woman", "next_to", "camel")),
])
def test_what_a_vehicle_carries_is_in_or_on_it(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got, got


def test_what_a_person_or_an_animal_carries_is_at_hand():
    assert ("bag", "next_to", "dog") in relations("A dog carrying a bag.")


@pytest.mark.parametrize(("text", "label"), [
    # a label of two or three words the library has a picture of is that thing, not its last word
    ("A fire extinguisher hangs next to a door.", "fire extinguisher"),
    ("Three traffic cones in front of a truck.", "traffic cone"),
    ("A boy eats french fries at a table.", "french fries"),
    ("An old clock tower behind a bridge.", "clock tower"),
    ("A palm tree next to a hut.", "palm tree"),
    ("A dog chases a tennis ball across the grass.", "tennis ball"),
])
def test_a_pictured_compound_is_one_thing(text, label):
    got = _pictured_counts(text)
    assert got[label] >= 1, got
    assert not {"fire", "extinguisher", "cone", "fry", "tower"} & set(got), got


@pytest.mark.parametrize(("text", "label"), [
    # ... and so is a one-word kind the library has a picture of, not the general class a synonym folds it into
    ("Two swans glide across a lake.", "swan"),
    ("A parrot sits on a branch.", "parrot"),
])
def test_a_pictured_kind_keeps_its_own_picture(text, label):
    got = _pictured_counts(text)
    assert got[label] >= 1 and "bird" not in got, got


def test_a_verbs_object_joined_to_a_word_not_drawn_is_still_its_object():
    # "carries a pile of stuff and two goats": the goats are what the truck carries, in it
    got = relations("A truck carries a pile of stuff and two goats.")
    assert ("goat", "in", "truck") in got, got


@pytest.mark.parametrize("text", [
    # "a no parking sign" is one sign that says so, not no sign
    "A no parking sign stands next to a car.",
    "The no entry sign is on a pole.",
])
def test_a_no_x_sign_is_one_sign(text):
    assert counts(text)["sign"] == 1


def test_no_still_means_none():
    assert "dog" not in counts("There is no dog on the sofa.")


@pytest.mark.parametrize(("text", "who"), [
    # what is seen "in" a mirror is its reflection: the one reflected stands in front of the mirror, not inside it
    ("A girl brushing her hair in a mirror.", "girl"),
    ("A man shaving in the bathroom mirror.", "man"),
])
def test_in_a_mirror_is_in_front_of_it(text, who):
    got = relations(text)
    assert (who, "in", "mirror") not in got and (who, "in_front_of", "mirror") in got, got


def test_a_recliner_is_a_chair():
    assert counts("A cat naps on a recliner next to a lamp.")["chair"] == 1


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # a relative clause right after a noun says more of that noun, where the parse hangs it further back
    ("A girl hugging her dog that is lying on a rug.", ("dog", "on", "rug"), ("girl", "on", "rug")),
    ("A man feeding his horse that is standing in a barn.", ("horse", "in", "barn"), ("man", "in", "barn")),
])
def test_a_relative_clause_is_the_nearest_nouns(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got, got


@pytest.mark.parametrize(("text", "want", "not_want"), [
    # what fills a plate, a tray or a table lies on it; what fills a bowl is in it
    ("A plate full of cookies next to a cup.", ("cookie", "on", "plate"), ("cookie", "in", "plate")),
    ("A tray filled with glasses of juice.", ("wine glass", "on", "tray"), ("wine glass", "in", "tray")),
])
def test_what_fills_a_surface_lies_on_it(text, want, not_want):
    got = relations(text)
    assert want in got and not_want not in got, got


def test_what_fills_a_bowl_is_in_it():
    assert ("apple", "in", "bowl") in relations("A bowl full of apples.")


def test_about_to_is_an_infinitive():
    # "about to swing a racket": the swing is what the person does, not a playground swing
    assert "swing" not in _pictured_counts("A girl about to swing a bat at a ball.")


def test_desserts_are_drawn_as_sweet_food():
    got = _pictured_counts("A tray of desserts on a counter.")
    assert not {"pizza", "hot dog", "orange", "fish", "crab"} & set(got), got
    assert {"cake", "donut", "pie", "cookie", "ice cream", "chocolate", "pancake"} & set(got), got


@pytest.mark.parametrize("text", [
    # what an animal eats is no dish of the library's food: not drawn, with its reason
    "A dog eating food from a bowl.",
    "Two horses munching their food near a barn.",
])
def test_an_animals_food_is_not_a_dish(text):
    got = _pictured_counts(text)
    assert not {"pizza", "hot dog", "orange"} & set(got), got
    assert "food" in {n.word for n in parse_description(text, pictured=PICTURED).not_drawn}


def test_a_persons_food_is_still_drawn_as_food():
    assert {"pizza", "hot dog", "orange"} & set(_pictured_counts("A man eating food at a table."))


@pytest.mark.parametrize(("text", "label", "n"), [
    # a number or a quantity word before colours joined by "and" counts the things, each of both colours
    ("Four black and white cows graze on a hill.", "cow", 4),
    ("Three brown and white dogs on a porch.", "dog", 3),
    ("Several red and yellow kites over a beach.", "kite", 3),
])
def test_a_count_before_joined_colours_is_the_things_count(text, label, n):
    assert counts(text)[label] == n


def test_joined_colours_alone_are_one_thing_of_each():
    assert counts("Black and white cats on a sofa.")["cat"] == 2


@pytest.mark.parametrize(("text", "who"), [
    # talking or chatting "on" a phone holds it at the ear, not standing on it
    ("A girl talking on a phone next to a tree.", "girl"),
    ("A man chats on his cell phone.", "man"),
])
def test_talking_on_a_phone_is_at_it(text, who):
    got = relations(text)
    # held in the hand (app.language.in_hand): the phone next to the one talking, as "holding" places it
    assert (who, "on", "cell phone") not in got and ("cell phone", "next_to", who) in got, got


def test_a_groups_count_over_various_kinds():
    # "a pile of various types of pens": the pile's several pens (the kinds and "various" count nothing)
    assert counts("A pile of various types of scissors on a desk.")["scissors"] >= 3
