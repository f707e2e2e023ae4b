"""Owners, parts and words that only look like things: a possessive typed without its apostrophe, a part said with
its owner, a setting word before a part, the picture's own camera, a written letter, a word typed in two halves.
Each case: what is drawn, what is reported as not drawn, and where the relation goes."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.language.parser import repair_possessives
from tests.language.library_labels import PICTURED


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


def relations(text: str) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames]


def not_drawn(text: str) -> dict[str, str]:
    return {n.word: n.why for n in parse_description(text).not_drawn}


# --- a plural after "a" before another word is a possessive: one owner ------------------------------------------
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a dogs tail hanging over a sofa", ["dog", "sofa"]),
        ("an elephants trunk next to a tree", ["elephant", "tree"]),
        ("a horse beside a buses door", ["horse", "bus"]),
    ],
)
def test_a_plural_after_a_is_one_owner(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(
    ("text", "same"),
    [
        ("a few cats play", True),  # "few" is no plural of an object
        ("a scissors blade", True),  # an invariant plural names one thing as it is
        ("a glasses case", True),
        ("a cats and dogs show", True),  # "and": no owner
        ("a people carrier", True),  # only plurals in -s
        ("a canvas bag", True),  # "canvas" is no plural
        ("a cats tail", False),
        ("a knives handle", False),
    ],
)
def test_the_possessive_repair_is_conservative(text, same):
    assert (repair_possessives(text) == text) is same


def test_the_repair_keeps_the_description_text_as_written():
    desc = parse_description("a dogs tail on a sofa")
    assert desc.text == "a dogs tail on a sofa"
    assert relations("a dogs tail on a sofa") == [("dog_1", "on", ("sofa_1",))]


# --- a part said with its owner is drawn with the owner --------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "want", "part"),
    [
        ("A van with a dented roof parked by a tree.", ["van", "tree"], "roof"),
        ("a bed with a tall headboard", ["bed"], "headboard"),
        ("a mug with a chipped handle and a spoon", ["cup", "spoon"], "handle"),
        ("a bird on the truck's hood", ["bird", "truck"], "hood"),
        ("a goat next to a trucks side mirror", ["goat", "truck"], "mirror"),
    ],
)
def test_a_part_with_its_owner_is_not_a_second_object(text, want, part):
    assert labels(text) == want
    assert not_drawn(text)[part] == "a part of a thing, drawn with the whole"


def test_a_relation_said_of_the_part_is_the_owners():
    assert relations("A van with a dented roof near a tree.") == [("van_1", "near", ("tree_1",))]
    assert relations("a goat next to a trucks side mirror") == [("goat_1", "next_to", ("truck_1",))]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a dog with a branch", ["dog", "branch"]),  # a thing carried, not a part of the dog
        ("a cat next to the girl's mirror", ["cat", "girl", "mirror"]),  # a person's mirror is a mirror
        ("a dog next to the cat's bowl", ["dog", "cat", "bowl"]),  # a bowl is a thing of its own
    ],
)
def test_things_that_are_not_parts_of_their_owner_stay(text, want):
    assert labels(text) == want


# --- a setting word before a part says where the part is --------------------------------------------------------
def test_a_setting_word_before_a_part_is_no_object():
    assert labels("A bird sits on a kitchen counter.") == ["bird", "counter"]
    assert relations("A bird sits on a kitchen counter.") == [("bird_1", "on", ("counter_1",))]


# --- someone's thing ------------------------------------------------------------------------------------------
def test_someones_thing_draws_no_person():
    assert labels("a lamp beside somebody's desk") == ["lamp", "desk"]
    assert relations("a lamp beside somebody's desk") == [("lamp_1", "next_to", ("desk_1",))]
    assert "somebody" in not_drawn("a lamp beside somebody's desk")


def test_someones_lap_is_a_person():
    assert labels("a cat asleep on someone's lap") == ["cat", "person"]


# --- the picture's own camera, written letters, split words ----------------------------------------------------
@pytest.mark.parametrize(
    "text",
    [
        "a puppy looking at the camera near a chair",
        "a girl smiles for the camera next to a chair",
        "a horse staring into the camera by a chair",
    ],
)
def test_the_camera_taking_the_picture_is_not_drawn(text):
    assert "camera" not in labels(text)
    assert not_drawn(text)["camera"] == "the camera taking the picture, not a thing in it"


def test_a_camera_in_the_scene_is_drawn():
    assert "camera" in labels("a camera on a table next to a cup")


def test_a_written_letter_is_no_object():
    assert labels("a sofa next to the letter q") == ["sofa"]
    assert labels("A is on B.") == ["a", "b"]  # capital letters naming objects stay


def test_a_word_typed_in_two_halves_is_read_as_one():
    assert labels("a duck sleeping under neath a bench") == ["duck", "bench"]
    assert relations("a duck sleeping under neath a bench") == [("duck_1", "under", ("bench_1",))]


def test_eye_strain_is_no_thing():
    assert labels("a book about eye strain on a desk") == ["book", "desk"]


# --- a container or a surface holding something -----------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a crate holding two melons", "in"),  # a container holds its things in it
        ("a wooden bucket holding three fish", "in"),
        ("a tray holding a teapot", "on"),  # a surface holds them on it
        ("a plate holding a sandwich", "on"),
    ],
)
def test_a_container_or_surface_holds_things_in_or_on_it(text, want):
    frames = parse_description(text).frames
    assert frames and all(f.relation.value == want for f in frames)


def test_a_person_holding_a_thing_still_holds_it_at_hand():
    assert relations("a girl holding a cup") == [("cup_1", "next_to", ("girl_1",))]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a jar full of sugar on a shelf", ["jar", "shelf"]),  # as "a jar of sugar"
        ("a pot filled with soup next to a spoon", ["pot", "spoon"]),
        ("A green mug holds hot coffee beside a keyboard.", ["cup", "keyboard"]),
    ],
)
def test_a_container_said_to_be_filled_with_contents_is_one_object(text, want):
    assert labels(text) == want


def test_a_part_hung_on_the_verb_is_the_nearest_things():
    text = "A puppy resting on a sofa with a frayed armrest."
    assert labels(text) == ["dog", "sofa"]
    assert relations(text) == [("dog_1", "on", ("sofa_1",))]


# --- companions and packed things -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A boy with a puppy.", [("dog_1", "next_to", ("boy_1",))]),
        ("A cow resting in a meadow with a calf.", [("cow_2", "next_to", ("cow_1",))]),
    ],
)
def test_an_animal_or_person_with_another_is_beside_it(text, want):
    assert relations(text) == want


def test_a_companion_said_elsewhere_keeps_that_relation():
    assert relations("a girl with a cat on her lap") == [("cat_1", "on", ("girl_1",))]


def test_a_thing_with_an_animal_is_no_companion():
    assert all(f[1] != "next_to" for f in relations("a sofa with a cat"))


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a bottled juice next to a book", ["bottle", "book"]),
        ("a canned soup on a shelf", ["can", "shelf"]),
    ],
)
def test_a_packed_thing_is_its_container(text, want):
    assert labels(text) == want


def test_a_part_of_its_owner_said_with_a_pronoun_is_drawn_with_it():
    text = "a tractor with its hood raised beside a barn door"
    assert "hood" not in labels(text)
    assert not_drawn(text)["hood"] == "a part of a thing, drawn with the whole"
    assert labels("an elephant raises its trunk") == ["elephant"]


def test_a_verb_after_an_adverb_and_its_singular_subject_is_no_plural_noun():
    # "perches" tagged a plural noun after "a brightly coloured bird": the verb, not two perches
    assert labels("A vividly painted parrot perches on a fence.") == ["bird", "fence"]
    assert parse_description("A vividly painted parrot perches on a fence.").entities[0].text == (
        "A vividly painted parrot"
    )


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a crate of lemons", "in"),  # things after a container's "of" are in it
        ("a bucket of fish next to a boat", "in"),
        ("a tray of cupcakes", "on"),  # ... or on a plate or a tray
    ],
)
def test_things_of_a_container_are_in_or_on_it(text, want):
    desc = parse_description(text)
    holder = desc.entities[0].id
    held = [f for f in desc.frames if f.themes == (holder,)]
    assert held and all(f.relation.value == want for f in held)


def test_contents_drawn_with_their_container_make_no_relation():
    assert labels("a jar of honey") == ["jar"]
    assert relations("a jar of honey") == []


@pytest.mark.parametrize("text", ["a boy walking his dog", "a woman petting a horse", "a child feeding a goat"])
def test_walking_petting_feeding_are_beside(text):
    frames = parse_description(text).frames
    assert [f.relation.value for f in frames] == ["next_to"]


# --- apostrophe slips and an animal's young --------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("a dog scratching it's ear next to a bench", ["dog", "bench"]),  # "it's ear" is "its ear"
        ("it's a horse next to a barn", ["horse", "barn"]),  # "it's a" stays "it is a"
        ("the dog's are playing near a tree", ["dog", "dog", "tree"]),  # "dog's are": a plural
        ("a zebra and its baby near a pond", ["zebra", "zebra"]),  # an animal's baby is that animal
        ("an elephant with it's baby", ["elephant", "elephant"]),
        ("a man and his baby on a sofa", ["man", "baby", "sofa"]),  # a person's baby is a baby
    ],
)
def test_apostrophe_slips_and_young(text, want):
    assert labels(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # "it's" before a class word is "its": the animal's own food or toys, not members drawn for the class
    ("a horse eating it's food next to a barn", ["horse", "barn"]),
    ("a parrot guarding it's toys", ["parrot"]),
])
def test_its_typed_with_an_apostrophe_before_a_class_word(text, want):
    assert [e.label for e in parse_description(text, pictured=PICTURED).entities] == want


def test_a_repaired_apostrophe_keeps_the_text():
    assert parse_description("the dog's are playing near a tree").text == "the dog's are playing near a tree"
