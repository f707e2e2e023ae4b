"""Parser fixes of the quality pass: between with a trailing relation, letter names, clause boundaries."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import Relation, parse_description
from app.layout import plan_layout


@pytest.mark.parametrize("text", [
    "A cat between a car and a bus on the road.",
    "A cat is between a car and a bus in the street.",
    "There is a cat between a car and a bus.",
    "A cat standing between the red car and a big bus.",
])
def test_between_gives_one_frame_with_two_themes(text: str) -> None:
    d = parse_description(text)
    frames = [f for f in d.frames if f.agent == "cat_1"]
    assert [(f.relation, f.themes) for f in frames] == [(Relation.BETWEEN, ("car_1", "bus_1"))]


def test_letter_names_keep_both_frames_and_the_layout_names_the_contradiction() -> None:
    d = parse_description("A is on B. B is on A.")
    assert [(f.agent, f.relation, f.themes, f.sentence) for f in d.frames] == [
        ("a_1", Relation.ON, ("b_1",), 0), ("b_1", Relation.ON, ("a_1",), 1)]
    assert d.sentences == ("A is on B.", "B is on A.")
    with pytest.raises(SketchbotInputError, match=r"sentence 1 .*sentence 2"):
        plan_layout(d, seed=0)


def test_an_article_is_not_a_letter_name() -> None:
    d = parse_description("A dog is on a sofa. Mr. B. Smith is near it.")
    assert [e.label for e in d.entities][:2] == ["dog", "sofa"]
    assert ("dog_1", Relation.ON, ("sofa_1",)) in [(f.agent, f.relation, f.themes) for f in d.frames]


def test_a_new_clause_subject_is_not_a_second_theme() -> None:
    d = parse_description("A bus is driving on the street and a person is standing next to the bus.")
    assert [(f.agent, f.relation, f.themes) for f in d.frames] == [("person_1", Relation.NEXT_TO, ("bus_1",))]


def test_racing_with_is_side_by_side() -> None:
    d = parse_description("A car is racing with a boat. The boat is on the road.")
    assert [(f.agent, f.relation, f.themes) for f in d.frames] == [("car_1", Relation.NEXT_TO, ("boat_1",))]
    assert d.context == "road"
