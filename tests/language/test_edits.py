"""Edit commands: the tuning events of Table 4.1 plus add, remove, undo."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import EditKind, Relation, parse_description, parse_edit
from app.language.edits import MOVE_LARGE, MOVE_SMALL, MOVE_STEP, ZOOM_LARGE, ZOOM_SMALL, ZOOM_STEP
from app.language.lexicon import MAX_COUNT


@pytest.fixture(scope="module")
def entities():
    d = parse_description(
        "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog. "
        "A cat is on a red box and a blue box."
    )
    return d.entities


@pytest.mark.parametrize(
    ("text", "kind", "target", "factor"),
    [
        ("make the dog bigger", EditKind.ZOOM_IN, "dog_1", ZOOM_STEP),
        ("make the dog a lot smaller", EditKind.ZOOM_OUT, "dog_1", 1 / ZOOM_LARGE),
        ("make the dog a bit bigger", EditKind.ZOOM_IN, "dog_1", ZOOM_SMALL),
        ("enlarge the sofa", EditKind.ZOOM_IN, "sofa_1", ZOOM_STEP),
        ("shrink the couch", EditKind.ZOOM_OUT, "sofa_1", 1 / ZOOM_STEP),
        ("make the puppy twice as big", EditKind.ZOOM_IN, "dog_1", 2.0),
    ],
)
def test_zoom(entities, text, kind, target, factor):
    e = parse_edit(text, entities)
    assert (e.kind, e.target) == (kind, target)
    assert e.factor == pytest.approx(factor, rel=1e-3)
    assert (e.factor < 1) == (kind is EditKind.ZOOM_OUT)


def test_degree_words_order_the_steps():
    """"a bit" is a smaller step than none, "a lot" a larger one (the table of the edits module)."""
    assert 1 < ZOOM_SMALL < ZOOM_STEP < ZOOM_LARGE < 2
    assert 0 < MOVE_SMALL < MOVE_STEP < MOVE_LARGE < 1


@pytest.mark.parametrize(
    ("text", "offset"),
    [
        ("move the chair to the left", (-MOVE_STEP, 0.0)),
        ("move the chair up a bit", (0.0, -MOVE_SMALL)),
        ("move the chair down", (0.0, MOVE_STEP)),
        ("shift the chair far to the right", (MOVE_LARGE, 0.0)),
    ],
)
def test_move_offset(entities, text, offset):
    e = parse_edit(text, entities)
    assert (e.kind, e.target, e.offset, e.relation) == (EditKind.MOVE, "chair_1", offset, None)


def test_move_relative(entities):
    e = parse_edit("move the chair closer to the sofa", entities)
    assert (e.kind, e.target, e.relation, e.theme) == (EditKind.MOVE, "chair_1", Relation.NEAR, "sofa_1")
    e = parse_edit("put the cat on the sofa", entities)
    assert (e.kind, e.target, e.relation, e.theme) == (EditKind.MOVE, "cat_1", Relation.ON, "sofa_1")
    e = parse_edit("put the cat on the blue box", entities)
    assert e.theme == "box_2"


@pytest.mark.parametrize(
    "text",
    ["swap the sofa", "change the sofa", "replace the couch", "use another picture of the sofa",
     "I want a different sofa", "try another couch", "swap the sofa for another one"],
)
def test_change_img(entities, text):
    e = parse_edit(text, entities)
    assert (e.kind, e.target) == (EditKind.CHANGE_IMG, "sofa_1")


@pytest.mark.parametrize("text", ["remove the chair", "delete the chair", "get rid of the chair"])
def test_remove(entities, text):
    e = parse_edit(text, entities)
    assert (e.kind, e.target) == (EditKind.REMOVE, "chair_1")


def test_add(entities):
    e = parse_edit("add a bird above the dog", entities)
    assert (e.kind, e.relation, e.theme) == (EditKind.ADD, Relation.ABOVE, "dog_1")
    assert e.new_entity is not None and e.new_entity.id == "bird_1" and e.target == "bird_1"
    e = parse_edit("add a small dog next to the chair", entities)
    assert e.new_entity.id == "dog_2" and e.new_entity.properties == ("small",)
    assert (e.relation, e.theme) == (Relation.NEXT_TO, "chair_1")


@pytest.mark.parametrize(("text", "ids"), [
    ("add two birds above the dog", ["bird_1", "bird_2"]),
    ("add 3 dogs", ["dog_2", "dog_3", "dog_4"]),
    ("add a couple of birds", ["bird_1", "bird_2"]),
    ("add birds", ["bird_1", "bird_2"]),
    ("add a bird", ["bird_1"]),
])
def test_add_several(entities, text, ids):
    e = parse_edit(text, entities)
    assert e.kind is EditKind.ADD and [n.id for n in e.new_entities] == ids and e.target == ids[0]
    assert e.to_dict()["new_entities"][-1]["id"] == ids[-1]


def test_add_too_many_is_an_input_error(entities):
    for text in ("add twenty birds", f"add {MAX_COUNT + 1} birds", "add a hundred birds"):
        with pytest.raises(SketchbotInputError, match=f"at most {MAX_COUNT}"):
            parse_edit(text, entities)


@pytest.mark.parametrize(("text", "target", "theme"), [
    ("make it bigger", "sofa_1", None),
    ("move it to the left", "sofa_1", None),
    ("put the chair next to it", "chair_1", "sofa_1"),
    ("add a bird above it", "bird_1", "sofa_1"),
])
def test_it_is_the_object_of_the_previous_edit(entities, text, target, theme):
    e = parse_edit(text, entities, previous="sofa_1")
    assert (e.target, e.theme) == (target, theme)


def test_it_without_a_previous_edit_or_plural_is_an_input_error(entities):
    with pytest.raises(SketchbotInputError, match="could be any of the objects"):
        parse_edit("make it bigger", entities)
    with pytest.raises(SketchbotInputError, match="could be any of the objects"):
        parse_edit("make them bigger", entities, previous="sofa_1")
    with pytest.raises(SketchbotInputError, match="could be any of the objects"):
        parse_edit("make it bigger", entities, previous="lion_1")  # no longer (or never) in the scene


def test_undo(entities):
    assert parse_edit("undo", entities).kind is EditKind.UNDO
    assert parse_edit("Undo that, please.", entities).kind is EditKind.UNDO


def test_target_colour_and_id(entities):
    assert parse_edit("remove the blue box", entities).target == "box_2"
    assert parse_edit("remove the red box", entities).target == "box_1"
    assert parse_edit("remove box_2", entities).target == "box_2"


def test_missing_object_error_says_what_was_understood(entities):
    with pytest.raises(SketchbotInputError) as err:
        parse_edit("make the cow bigger", entities)
    msg = err.value.detail
    assert "no cow" in msg and "zoom_in" in msg and "make the dog bigger" in msg and "dog_1" in msg


@pytest.mark.parametrize("text", ["", "   ", "sing a song", "move the dog", "bigger"])
def test_not_understood(entities, text):
    with pytest.raises(SketchbotInputError, match="Try for example"):
        parse_edit(text, entities)


def test_add_other_verbs_and_put_new_object(entities):
    e = parse_edit("put a lamp next to the chair", entities)
    assert (e.kind, e.target, e.relation, e.theme) == (EditKind.ADD, "lamp_1", Relation.NEXT_TO, "chair_1")
    e = parse_edit("draw a tree behind the sofa", entities)
    assert (e.kind, e.relation, e.theme) == (EditKind.ADD, Relation.BEHIND, "sofa_1")


def test_pronoun_target_needs_one_object(entities):
    with pytest.raises(SketchbotInputError, match="could be any"):
        parse_edit("delete it", entities)
    only = tuple(e for e in entities if e.id == "dog_1")
    assert parse_edit("delete it", only).target == "dog_1"


def test_a_general_word_in_an_edit_names_the_one_object_of_its_kind():
    entities = parse_description("A dog next to a chair.").entities
    assert parse_edit("remove the animal", entities, None).target == "dog_1"
    assert parse_edit("make the furniture bigger", entities, None).target == "chair_1"


def test_a_general_word_in_an_edit_that_fits_several_objects_asks_which():
    entities = parse_description("A dog next to a cat.").entities
    with pytest.raises(SketchbotInputError, match="could be any of dog_1, cat_1"):
        parse_edit("move the animal left", entities, None)
    with pytest.raises(SketchbotInputError, match="'food' is too general to draw: name the food"):
        parse_edit("add some food", entities, None)


#: A stand-in for the scene stage's library names (its labels and synonyms), as the pipeline passes them.
_LIBRARY_NAMES = {"bat": "baseball bat", "baseball bat": "baseball bat", "hydrant": "fire hydrant",
                  "fire hydrant": "fire hydrant", "sedan": "car", "car": "car", "patrol car": "police car",
                  "police car": "police car"}.get


@pytest.mark.parametrize(("description", "edit", "target"), [
    ("a boy holds a baseball bat next to a tree", "replace the bat", "baseball_bat_1"),
    ("a dog sniffs a fire hydrant", "make the hydrant a bit bigger", "fire_hydrant_1"),
    ("a red car parked by a tree", "replace the sedan", "car_1"),
    ("a police car behind a bus", "move the patrol car to the left", "police_car_1"),
])
def test_an_edit_names_an_object_by_the_librarys_synonym(description, edit, target):
    entities = parse_description(description).entities
    assert parse_edit(edit, entities, None, names=_LIBRARY_NAMES).target == target
    with pytest.raises(SketchbotInputError, match="there is no"):
        parse_edit(edit, entities, None)  # without the library's names the word names nothing of the scene


@pytest.mark.parametrize(("description", "edit", "target"), [
    ("a kitten sleeps on a couch", "move the kitten to the right", "cat_1"),
    ("a small puppy next to a settee", "swap the settee", "sofa_1"),
    ("a pony stands near a barn", "make the pony smaller", "horse_1"),
])
def test_an_edit_names_an_object_by_the_word_the_description_used(description, edit, target):
    assert parse_edit(edit, parse_description(description).entities, None).target == target


def test_a_word_inside_a_compound_names_no_object():
    entities = parse_description("a hot dog on a plate next to a cup").entities
    with pytest.raises(SketchbotInputError, match="there is no dog in the scene"):
        parse_edit("remove the dog", entities, None, names=_LIBRARY_NAMES)


def test_a_name_that_fits_objects_of_two_kinds_asks_which():
    entities = parse_description("a boy and a girl play with a ball").entities
    with pytest.raises(SketchbotInputError, match=r"'the person' could be boy_1 \(a boy\) or girl_1 \(a girl\)"):
        parse_edit("make the person bigger", entities, None)
    # one person: the person is that one; two of one kind: the first, as "the dog" of two dogs is
    assert parse_edit("remove the person", parse_description("a woman walks a dog").entities).target == "woman_1"
    assert parse_edit("remove the person", parse_description("two men and a dog").entities).target == "man_1"
