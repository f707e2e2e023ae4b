"""A control character (other than tab, line feed, carriage return) in a description or an edit is an input
error, not something the parser silently drops along with the word next to it."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import parse_description, parse_descriptions, parse_edit
from app.language.text import control_character

BAD = ["\x00", "\x01", "\x07", "\x1b", "\x7f", "\x85", "\x9f"]


@pytest.mark.parametrize("char", BAD)
def test_a_control_character_in_a_description_is_refused(char):
    with pytest.raises(SketchbotInputError) as info:
        parse_description(f"a dog{char} sits on a sofa")
    assert f"U+{ord(char):04X}" in info.value.detail and "position 5" in info.value.detail


def test_the_nul_that_dropped_the_dog():
    with pytest.raises(SketchbotInputError, match="control character"):
        parse_description("a dog\u0000 sits on a sofa")


def test_tab_newline_and_carriage_return_are_text():
    desc = parse_description("a dog\tsits on a sofa.\r\nA cat is on the sofa.\n")
    assert {e.label for e in desc.entities} == {"dog", "sofa", "cat"}


def test_a_batch_gives_the_error_in_its_place():
    out = parse_descriptions(["a dog", "a cat\x00", "a sofa"])
    assert isinstance(out[1], SketchbotInputError) and "control character" in out[1].detail
    assert [e.label for e in out[0].entities] == ["dog"] and [e.label for e in out[2].entities] == ["sofa"]


@pytest.mark.parametrize("char", BAD)
def test_a_control_character_in_an_edit_is_refused(char):
    dog = parse_description("a dog").entities
    with pytest.raises(SketchbotInputError, match="control character"):
        parse_edit(f"make the dog{char} bigger", dog)
    with pytest.raises(SketchbotInputError, match="control character"):
        parse_edit(f"undo{char}", dog)  # refused before the undo shortcut too


def test_control_character_finds_the_first():
    assert control_character("ok\ttext\r\n") is None
    assert control_character("a\x00b\x01") == (1, "\x00")
