"""Random text never makes the parser raise anything but its own documented error."""

from __future__ import annotations

import contextlib

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.errors import SketchbotInputError
from app.language import MAX_TEXT_CHARS, Description, parse_description, parse_edit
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
    assert isinstance(d, Description) and d.entities
    ids = {e.id for e in d.entities}
    for f in d.frames:
        assert f.agent in ids and set(f.themes) <= ids and f.agent not in f.themes


@settings(max_examples=60, deadline=None)
@given(texts)
def test_edits_only_documented_errors(text):
    ents = (Entity("dog_1", "dog", "a dog"), Entity("sofa_1", "sofa", "a sofa"))
    with contextlib.suppress(SketchbotInputError):
        parse_edit(text, ents)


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
