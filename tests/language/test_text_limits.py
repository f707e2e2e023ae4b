"""The length limit is the caller's (``max_chars``), and descriptions and edits pass one text check."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import MAX_TEXT_CHARS, parse_description, parse_descriptions, parse_edit
from app.language.text import TextFault, text_problem


@pytest.fixture(scope="module")
def dog():
    return parse_description("a dog").entities


def test_the_limit_is_a_parameter(dog):
    text = "a dog on a sofa"
    limit = len(text) - 1
    with pytest.raises(SketchbotInputError, match=f"the limit is {limit}"):
        parse_description(text, max_chars=limit)
    assert isinstance(parse_descriptions([text], max_chars=limit)[0], SketchbotInputError)
    with pytest.raises(SketchbotInputError, match=f"at most {limit} characters"):
        parse_edit("make the dog bigger", dog, max_chars=limit)
    assert parse_description(text, max_chars=len(text)).entities


def test_a_larger_limit_reads_a_longer_text(dog):
    long_text = "a dog on a sofa. " * (MAX_TEXT_CHARS // 17 + 1)
    assert len(long_text) > MAX_TEXT_CHARS
    with pytest.raises(SketchbotInputError, match="limit"):
        parse_description(long_text)
    assert parse_description(long_text, max_chars=len(long_text)).entities
    edit = "make the dog bigger" + " " * MAX_TEXT_CHARS
    assert parse_edit(edit, dog, max_chars=len(edit)).target == "dog_1"


def test_one_check_in_one_order():
    assert text_problem("a dog", "description", max_chars=10) is None
    assert text_problem(" " * 11, "edit", max_chars=10)[0] is TextFault.TOO_LONG  # before blank, unscanned
    assert text_problem("\x85 ", "edit", max_chars=10)[0] is TextFault.CONTROL_CHARACTER  # before blank
    assert text_problem(" \n\t", "edit", max_chars=10) == (TextFault.BLANK, "edit is empty")


@pytest.mark.parametrize("text", [" " * (MAX_TEXT_CHARS + 1), "\x1c", "\x85 "])
def test_descriptions_and_edits_refuse_the_same_texts_for_the_same_reason(dog, text):
    fault = text_problem(text, "edit", max_chars=MAX_TEXT_CHARS)[0]
    words = {TextFault.TOO_LONG: ("limit", "at most"), TextFault.CONTROL_CHARACTER: ("control character",) * 2}
    in_description, in_edit = words[fault]
    with pytest.raises(SketchbotInputError, match=in_description):
        parse_description(text)
    with pytest.raises(SketchbotInputError, match=in_edit):
        parse_edit(text, dog)
