"""A description that names a setting and nothing the library can draw is read as that setting alone (no objects,
its context or out of doors); one that names not even a setting is refused, with why. Sentences of our own."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import EditKind, parse_description, parse_edit
from tests.language.library_labels import PICTURED


def read(text: str):
    return parse_description(text, pictured=PICTURED)


@pytest.mark.parametrize(("text", "context"), [
    ("An empty road late at night.", "road"),
    ("A view of a quiet town square.", "city plaza"),
    ("A calm grey ocean.", "sea shore"),
    ("There is nothing but sand.", "sea shore"),  # a backdrop noun only the shore's backdrop draws
    ("Nothing but wet sand and small waves.", "sea shore"),
    ("A bare white wall.", "indoor"),  # only a room's backdrop has a wall
    ("A dusty wooden floor.", "indoor"),
    ("An empty, dark room.", "indoor"),
    ("A wide green meadow in spring.", "rural field"),
    ("There is nothing but short grass.", "rural field"),
    ("The muddy bank of a slow river.", "sea shore"),
    ("An empty parking lot.", "road"),
    # a time of day names no thing, as "at night" does: not drawn, not reported missing
    ("A quiet beach at sunset.", "sea shore"),
    ("A city square at twilight.", "city plaza"),
    ("A green field at sunrise.", "rural field"),
    # a room said to be empty is its backdrop alone, not drawn with its usual objects (lexicon.SETTING_OBJECTS)
    ("An empty living room.", "indoor"),
    ("The kitchen is bare.", "indoor"),
    ("A vacant, quiet bedroom.", "indoor"),
])
def test_a_setting_alone_is_its_context_with_no_object(text, context):
    d = read(text)
    assert d.entities == ()
    assert d.context == context and d.names_setting


@pytest.mark.parametrize("text", [
    "A clear blue sky.",
    "A misty morning outdoors.",
    "A windy afternoon outside.",
    "A view of the open sky at dawn.",
])
def test_a_setting_out_of_doors_is_outdoors_with_no_object(text):
    d = read(text)
    assert d.entities == ()
    assert d.outdoors and d.names_setting


@pytest.mark.parametrize(("text", "says"), [
    ("An idea.", "'idea' names no thing to draw"),
    ("Pure darkness.", "'darkness' names no object and no setting a backdrop draws"),
    ("Something in the background.", "'background' names no object and no setting a backdrop draws"),
    ("asdf", "no drawable object found in 'asdf'"),
])
def test_nothing_drawable_and_no_setting_is_refused_with_why(text, says):
    with pytest.raises(SketchbotInputError, match="no drawable object found") as err:
        read(text)
    assert says in str(err.value)


def test_an_object_still_decides_the_setting_not_the_backdrop_words():
    # an object to draw: the setting is inferred as before (the backdrop word is no setting of its own here)
    d = read("A cat sleeps by a white wall.")
    assert [e.label for e in d.entities] == ["cat"] and d.context is None


@pytest.mark.parametrize("edit", ["make it a little bigger", "move it to the right"])
def test_it_in_an_edit_of_a_setting_alone_says_there_is_no_object_yet(edit):
    with pytest.raises(SketchbotInputError, match="the scene has no object yet for 'it' to name; add one first"):
        parse_edit(edit, read("A bare white wall.").entities)


def test_an_edit_of_a_setting_alone_adds_its_first_object():
    command = parse_edit("add a clock on the wall", read("A bare white wall.").entities)
    assert command.kind is EditKind.ADD and command.new_entity is not None and command.new_entity.label == "clock"


@pytest.mark.parametrize(("text", "labels"), [
    ("A living room.", {"sofa", "tv"}),  # a room named alone still gets its usual objects
    ("An empty kitchen with a cat in it.", {"cat"}),  # and what is said to be in an empty one is drawn
])
def test_a_room_not_said_empty_keeps_its_rule(text, labels):
    assert {e.label for e in read(text).entities} == labels
