"""Random text never makes the parser raise anything but its own documented error."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.errors import SketchbotInputError
from app.language import MAX_TEXT_CHARS, Description, EditCommand, EditKind, parse_description, parse_edit
from app.language.model import Entity

words = st.sampled_from(
    ["a", "the", "dog", "cat", "sofa", "two", "and", "on", "top", "of", "left", "next", "to", "it", "they",
     "each", "other", "between", "in", "room", "1000000", "3", ",", ".", "!", "teddy", "bear", "grey", "one"]
)
texts = st.one_of(
    st.text(max_size=300),
    st.text(alphabet=st.characters(codec="utf-8"), min_size=1, max_size=120),
    st.lists(words, max_size=40).map(" ".join),
    st.lists(st.one_of(words, st.text(min_size=30, max_size=80)), max_size=8).map(" ".join),
    st.integers().map(str),
)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(texts)
def test_only_documented_errors(text):
    try:
        d = parse_description(text)
    except SketchbotInputError:
        return
    # a text that names a setting and no object is that setting's backdrop alone ("ROOM"); any other names one
    assert isinstance(d, Description) and (d.entities or d.names_setting)
    ids = {e.id for e in d.entities}
    for f in d.frames:
        assert f.agent in ids and set(f.themes) <= ids and f.agent not in f.themes


edit_words = st.one_of(words, st.sampled_from(
    ["make", "bigger", "smaller", "a", "bit", "move", "up", "right", "add", "remove", "put", "undo", "swap",
     "another", "twice", "birds", "dog_1", "sofa_1", "them", "please"]
))
edit_texts = st.one_of(texts, st.lists(edit_words, min_size=1, max_size=12).map(" ".join))


@settings(max_examples=80, deadline=None)
@given(edit_texts)
def test_edits_only_documented_errors(text):
    ents = (Entity("dog_1", "dog", "a dog"), Entity("sofa_1", "sofa", "a sofa"))
    ids = {e.id for e in ents}
    try:
        command = parse_edit(text, ents)
    except SketchbotInputError:
        return
    # a command that is read refers only to objects of the scene, or to the objects it adds
    assert isinstance(command, EditCommand) and command.text == text
    assert command.theme is None or command.theme in ids
    assert (command.relation is None) == (command.theme is None)
    new_ids = [e.id for e in command.new_entities]
    if command.kind is EditKind.ADD:
        assert new_ids and command.target == new_ids[0] and not set(new_ids) & ids
        assert len(set(new_ids)) == len(new_ids)
    elif command.kind is EditKind.UNDO:
        assert command.target is None and not new_ids
    else:
        assert command.target in ids and not new_ids
    if command.kind in (EditKind.ZOOM_IN, EditKind.ZOOM_OUT):
        assert command.factor is not None and (command.factor > 1) == (command.kind is EditKind.ZOOM_IN)
    if command.kind is EditKind.MOVE:
        assert (command.offset is None) != (command.theme is None)


@pytest.mark.parametrize("filler", ["a dog on a sofa. ", "ø∑ 😀 ", "x"])
def test_limit_exactly(filler):
    text = (filler * MAX_TEXT_CHARS)[:MAX_TEXT_CHARS]
    try:
        parse_description(text)
    except SketchbotInputError as exc:
        assert "limit" not in exc.detail
    with pytest.raises(SketchbotInputError, match="limit"):
        parse_description(text + "a")


long_texts = st.one_of(
    st.text(min_size=1950, max_size=2050),
    st.lists(words, min_size=600, max_size=700).map(" ".join),
    st.text(alphabet="abcdefghij", min_size=500, max_size=2000),  # one very long word
)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.large_base_example])
@given(long_texts)
def test_long_texts(text):
    try:
        parse_description(text)
    except SketchbotInputError as exc:
        if len(text) > MAX_TEXT_CHARS:
            assert "limit" in exc.detail
        return
    assert len(text) <= MAX_TEXT_CHARS
