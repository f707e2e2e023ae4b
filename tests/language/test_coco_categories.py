"""Objects of COCO's categories lost or drawn as something else in descriptions of the unexpected (the failures the
COCO-category proxy, ``bench/coco_category_proxy.py``, finds): a plural the lemmatiser keeps whole ("a group of
tvs"), a plural tagged a verb ("two basketballs on a table", "hot dogs laptops chairs"), a rider of a named thing
("two horse riders"), a class word drawn as its typical members ("a vehicle" is a car, "traffic" no boat), and a
caption's first noun tagged a command ("tie sitting down"). Own sentences, parsed with the library's labels."""

from __future__ import annotations

from collections import Counter
from functools import partial

import pytest

from app.language import lexicon as lx
from app.language import parse_description
from tests.language import readings
from tests.language.library_labels import PICTURED

counts = partial(readings.counts, pictured=PICTURED)
relations = partial(readings.relations, pictured=PICTURED)
not_drawn = partial(readings.not_drawn, pictured=PICTURED)

#: Labels whose plural needs no rule (one word for one or many), or names the setting, a place, a material, a part
#: or the picture: reported or drawn as the setting, never an object of their own.
_NOT_COUNTED = frozenset({"grapes", "skis", "scissors", "glasses", "sunglasses", "goggles", "flip flops",
                          "broccoli", "spaghetti"})
_IRREGULAR = {"person": "people", "man": "men", "woman": "women", "child": "children", "mouse": "mice",
              "knife": "knives", "sheep": "sheep", "fish": "fish", "deer": "deer", "goose": "geese",
              "shelf": "shelves", "leaf": "leaves", "wolf": "wolves", "cactus": "cacti", "foot": "feet",
              "bookshelf": "bookshelves", "baby": "babies"}


def plural(label: str) -> str:
    *first, last = label.split()
    if last in _IRREGULAR:
        many = _IRREGULAR[last]
    elif last.endswith(("s", "x", "z", "ch", "sh")):
        many = last + "es"
    elif last.endswith("y") and last[-2] not in "aeiou":
        many = last[:-1] + "ies"
    else:
        many = last + "s"
    return " ".join([*first, many])


# ------------------------------------------------------------------------------------------- plurals


@pytest.mark.parametrize("template", ["Two {} and a lamp.", "A group of {} cross the road to a lamp.",
                                      "Two {} on a rug."])
def test_every_pictured_labels_plural_resolves_to_it_or_is_reported(template):
    # every label the library pictures (all of COCO's 80 among them), said as a plural: drawn as that label, or the
    # word reported with its reason (a setting word, a place); never a label with no picture ("tvs"), never lost
    wrong = []
    for label in sorted(PICTURED - _NOT_COUNTED - {"lamp", "rug", "road"}):
        word = plural(label)
        text = template.format(word)
        d = parse_description(text, pictured=PICTURED)
        got = Counter(e.label for e in d.entities) - Counter({"lamp": 1, "rug": 1})
        said = {n.word for n in d.not_drawn}
        in_setting = label in lx.BACKDROP_NOUNS or label in lx.CONTEXT_NOUNS
        if any(lab not in PICTURED for lab in got) or not (
            got.get(label, 0) >= 2 or word.split()[-1] in said or (in_setting and not got)
        ):
            wrong.append((text, dict(got), sorted(said)))
    assert wrong == []


def test_every_coco_categorys_plural_is_its_label():
    # the words the audit's swap writes for COCO's 80 ("couches", "hair dryers", "pairs of skis", "tvs")
    from bench.language_audit import COCO_CATEGORIES

    wrong = []
    for label, _one, many in COCO_CATEGORIES.values():
        for text in (f"Two {many} and a lamp.", f"A group of {many} cross the road to a lamp.",
                     f"There are three {many} near a lamp."):
            got = [e.label for e in parse_description(text, pictured=PICTURED).entities if e.label != "lamp"]
            if got.count(label) < 2 or set(got) != {label}:
                wrong.append((text, got))
    assert wrong == []


@pytest.mark.parametrize(("text", "want"), [
    # a plural the tagger took for a name, after a group's "of" or first: the singular is the label
    ("A group of tvs cross the street.", {"tv": 3}),
    ("The tvs are stacked in a corner.", {"tv": 2}),
    ("A pile of frogs near a pond.", {"frog": 3}),
    ("Trams cross a bridge.", {"tram": 2, "bridge": 1}),
    ("A group of teddy bears cross the road.", {"teddy bear": 3}),
    # a plural tagged a verb after a number: no number counts a verb
    ("Two basketballs on a table.", {"basketball": 2, "table": 1}),
    ("Three logs lie by a campfire.", {"log": 3, "campfire": 1}),
    ("Two bus stops on a street.", {"bus stop": 2}),
    ("Five cacti in a pot.", {"cactus": 5, "pot": 1}),
])
def test_a_plural_the_tagger_left_whole_is_its_singular_counted(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a list of plurals said without commas: each a thing, as a verb in -s agrees with no plural before it
    ("some hot dogs laptops chairs a white board", {"hot dog": 2, "laptop": 2, "chair": 2, "board": 1}),
    ("cups plates bowls on a table", {"cup": 2, "plate": 2, "bowl": 2, "table": 1}),
    ("apples oranges bananas in a bowl", {"apple": 2, "orange": 2, "banana": 2, "bowl": 1}),
    ("two teddy bears kites balls on a bed", {"teddy bear": 2, "kite": 2, "ball": 2, "bed": 1}),
    # a plural before or after a multiword name's plural, and a plural the lexicon does not know but the library draws
    ("a desk with books teddy bears and a lamp", {"desk": 1, "book": 2, "teddy bear": 2, "lamp": 1}),
    ("cups wine glasses plates on a table", {"cup": 2, "wine glass": 2, "plate": 2, "table": 1}),
    ("some tables laptops cell phones near a window", {"table": 2, "laptop": 2, "cell phone": 2, "window": 1}),
    ("hot dogs plates on a counter", {"hot dog": 2, "plate": 2, "counter": 1}),
])
def test_a_list_of_plurals_without_commas_keeps_every_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a verb in -s after a group's plural agrees with the group, and a singular subject's verb stays a verb
    ("A flock of birds flies over a tree.", {"bird": 3, "tree": 1}),
    ("A bus stops at a light.", {"bus": 1, "light": 1}),
    ("A man bowls on a lawn.", {"man": 1}),
])
def test_a_verb_in_s_stays_a_verb(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a number of more than one before a singular, then a plural verb: the verb is no thing (it had no picture, and
    # the whole description was refused)
    ("Numerous bird graze on a field.", {"bird": 4}),
    ("Two dog bark at a cat.", {"dog": 2, "cat": 1}),
    # a compound's head keeps its plural: a thing
    ("Two dog beds on a floor.", {"bed": 2}),
])
def test_a_plural_verb_after_a_counted_singular_is_no_thing(text, want):
    assert counts(text) == want


# ------------------------------------------------------------------------------------------- riders


@pytest.mark.parametrize(("text", "ridden", "people", "things"), [
    ("Two horse riders on a beach.", "horse", 2, 2),
    ("Motorcycle riders on a road.", "motorcycle", 2, 2),
    ("An elephant rider waves.", "elephant", 1, 1),
    ("Three skateboard riders in a park.", "skateboard", 3, 3),
    ("Two horseback riders cross a river.", "horse", 2, 2),
    ("A surfboard rider on a wave.", "surfboard", 1, 1),
    # a vehicle carries all its riders: one truck for the smiling truck riders
    ("Several smiling truck riders wave.", "truck", 3, 1),
])
def test_an_x_rider_rides_x(text, ridden, people, things):
    c = counts(text)
    assert c["person"] == people and c[ridden] == things
    assert c["bicycle"] == 0
    assert relations(text) == {("person", "on", ridden)}


@pytest.mark.parametrize("text", ["Two riders on a road.", "A rider on a beach.", "Bikers in a park.",
                                  "A happy rider waves."])
def test_a_bare_rider_keeps_the_bicycle(text):
    assert counts(text)["bicycle"] == counts(text)["person"] >= 1


def test_a_rider_of_a_thing_said_again_rides_that_one():
    assert counts("A horse rider rides a brown horse.") == {"person": 1, "horse": 1}


# ------------------------------------------------------------------------------------------- class words


@pytest.mark.parametrize("text", [
    "A white vehicle being towed by a truck.",
    "A van towing a vehicle.",
    "A vehicle is shown transporting a load of suitcases.",
    "A cat sleeps on a red vehicle's hood.",
])
def test_a_vehicle_is_drawn_as_a_car(text):
    c = counts(text)
    assert c["car"] == 1
    assert not {"bicycle", "boat", "airplane", "motorcycle"} & set(c)


@pytest.mark.parametrize("text", ["A lot of traffic.", "Heavy traffic on a bridge.", "Bikers in front of traffic."])
def test_traffic_is_road_vehicles_cars_first(text):
    d = parse_description(text, pictured=PICTURED)
    drawn = [e.label for e in d.entities if e.text.lower().endswith("traffic")]
    assert drawn and drawn[0] == "car"
    assert set(drawn) <= {"car", "bus", "truck", "taxi", "motorcycle", "scooter", "bicycle", "police car"}
    assert not {"boat", "airplane", "train", "ship"} & {e.label for e in d.entities}


def test_traffic_covers_no_vehicle_off_the_road():
    assert not {"boat", "ship", "airplane", "helicopter", "train"} & lx.GENERIC_NOUNS["traffic"]


# ------------------------------------------------------------------------------------------- first word


@pytest.mark.parametrize(("text", "want"), [
    ("tie sitting down next to a brown cow", {"tie": 1, "cow": 1}),
    ("Kite tangled in a tree.", {"kite": 1, "tree": 1}),
    ("Bench sitting under a tree.", {"bench": 1, "tree": 1}),
])
def test_a_first_word_tagged_a_command_before_a_participle_is_a_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Tie a rope to the post.", {"rope": 1, "post": 1}),
    ("Park the car near a tree.", {"car": 1, "tree": 1}),
    # a first word and a participle before a noun are one adjective of it: no pan
    ("pan fried eggs on a plate", {"egg": 2, "plate": 1}),
])
def test_a_command_stays_a_command(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # lower-case, before "with": a caption's first noun
    ("fish with a hat on a plate", {"fish": 1, "hat": 1, "plate": 1}),
    # a caption's first plural tagged a verb in -s
    ("vases riding bicycles near a house", {"vase": 2, "bicycle": 2, "house": 1}),
    ("benches lining a path", {"bench": 2}),
])
def test_a_first_word_naming_things_tagged_a_verb_is_the_thing(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "thing"), [
    # a thing's name the tagger read as a past form ("oven" as "woven"), though no verb has it
    ("A woman riding oven down a snowy slope.", "oven"),
    ("A small air oven on a counter.", "oven"),
])
def test_a_name_tagged_a_past_form_with_no_verb_is_the_thing(text, thing):
    assert counts(text)[thing] == 1


def test_riders_on_a_board_need_no_horse():
    # on a surfboard a jockey rides the board; on a beach a jockey still rides a horse
    assert counts("Two jockeys on surfboards near a pier.")["horse"] == 0
    assert counts("Two jockeys on a beach.")["horse"] == 2


@pytest.mark.parametrize("text", ["A kitchen full of appliances.", "Appliances for sale in a shop.",
                                  "A garage with old appliances."])
def test_appliances_are_the_kitchens_first(text):
    d = parse_description(text, pictured=PICTURED)
    drawn = [e.label for e in d.entities if "appliance" in e.text.lower()]
    assert drawn[:2] == ["refrigerator", "oven"]
    assert "tv" not in drawn


# ------------------------------------------------------------------------------------------- "he" of a thing


@pytest.mark.parametrize(("text", "want"), [
    # the thing that does what a person does is the one "he" / "she" is, its verb tagged a noun it modifies
    ("A toaster smiles as he turns around.", {"toaster": 1}),
    ("A smiling teapot waves at a dog as she sits on a table.", {"teapot": 1, "dog": 1, "table": 1}),
    # a possessive said again is the same thing's: no man for the second "his"
    ("a lamp with his hand on his head next to a chair", {"lamp": 1, "chair": 1}),
    # one dressed as a person owns what "his" says
    ("A banana in uniform with a cup up to his mouth.", {"banana": 1, "cup": 1}),
])
def test_a_pronoun_of_a_thing_acting_as_a_person_draws_no_person(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A man smiles as he turns around.", {"man": 1}),
    ("A lamp stands by a door. She waves.", {"lamp": 1, "door": 1, "woman": 1}),
])
def test_a_pronoun_with_no_thing_acting_is_a_person(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a cop is a person (the library's own text search finds its "cop car": a police car for a policeman)
    ("A motor cop writing a ticket.", {"person": 1, "ticket": 1}),
    ("Two cops on horses.", {"person": 2, "horse": 2}),
])
def test_a_cop_is_a_person(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # a plural of a thing before the colours said after it is the thing, not a word of an adjective ("sun dried")
    ("two bottles brown white and black and some tennis rackets", {"bottle": 2, "tennis racket": 2}),
    ("three cups red and blue next to a bowl", {"cup": 3, "bowl": 1}),
])
def test_a_plural_before_its_colours_is_the_thing(text, want):
    assert counts(text) == want
