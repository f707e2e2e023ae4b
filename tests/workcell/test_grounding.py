"""Reference resolution by inexact graph matching: dialogue graph -> vision graph, questions instead of guesses."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.workcell.commands import Command, DialogueGraph, Reference, read_command
from app.workcell.grounding import Grounding, Question, canonical, ground_command, node_similarity
from app.workcell.model import Fact
from tests.workcell.symbolic_scenes import CASTLE_SENTENCE, castle_scene, scene

# Scenario 1 of section 2.5.2.1: a big and a small brown block, an orange block, a bottle, the table.
BLOCKS = [
    ("B1", "block", "brown", "big"),
    ("B2", "block", "brown", "small"),
    ("B3", "block", "orange", "big"),
    ("BT", "bottle", "green", None),
]


def _ground(text: str, vision) -> Grounding | Question:
    return ground_command(read_command(text), vision)


def test_the_big_brown_block_on_the_table_finds_its_one_block() -> None:
    g = _ground("pick up the big brown block on the table", scene(BLOCKS))
    assert isinstance(g, Grounding)
    assert [str(f) for f in g.goal] == ["In(B1,gripper)", "At(B1,gripper)"]
    assert set(g.binding.values()) == {"B1", "table"}
    assert g.score == 3.0  # two nodes and one edge, all agreeing


def test_grasp_the_orange_block() -> None:
    g = _ground("grasp the orange block", scene(BLOCKS))
    assert isinstance(g, Grounding) and [str(f) for f in g.goal] == ["In(B3,gripper)", "At(B3,gripper)"]


def test_two_equally_good_candidates_give_a_question() -> None:
    q = _ground("pick up the brown block", scene(BLOCKS))
    assert isinstance(q, Question) and q.kind == "ambiguous"
    assert q.text == "which block: the big brown block or the small brown block?"
    assert set(q.candidates) == {"B1", "B2"}


def test_identical_candidates_are_told_apart_by_where_they_are() -> None:
    twins = [("B1", "block", "brown", None), ("B2", "block", "brown", None), ("B3", "block", "orange", None)]
    vision = scene(twins, ["On(B2,B3)"])
    q = _ground("pick up the brown block", vision)
    assert isinstance(q, Question)
    assert q.text == "which block: the brown block on the table or the brown block on the orange block?"
    # ... and a relation the words state picks one out (the edge similarity decides)
    g = _ground("pick up the brown block on the orange block", vision)
    assert isinstance(g, Grounding) and g.goal[0] == Fact("In", ("B2", "gripper"))
    g = _ground("pick up the brown block on the table", vision)
    assert isinstance(g, Grounding) and g.goal[0] == Fact("In", ("B1", "gripper"))


def test_an_unknown_object_gets_what_the_camera_sees() -> None:
    q = _ground("pick up the purple block", scene(BLOCKS))
    assert isinstance(q, Question) and q.kind == "unmatched"
    assert q.text.startswith("I see no purple block; I see: a big brown block")
    assert "a small brown block" in q.text and "a big orange block" in q.text and "bottle" not in q.text
    q = _ground("pick up the dog", scene(BLOCKS))
    assert isinstance(q, Question) and q.text.startswith("I see no dog; I see:") and "green bottle" in q.text


def test_a_relation_that_does_not_hold_is_asked_about_not_ignored() -> None:
    vision = scene(BLOCKS, ["On(B1,B3)"])  # the big brown block is on the orange one, not on the table
    q = _ground("pick up the big brown block on the table", vision)
    assert isinstance(q, Question) and q.kind == "unmatched"
    assert q.text.startswith("I see no big brown block on the table; I see:")
    assert "a big brown block on the big orange block" in q.text


def test_perceived_relations_match_in_either_form() -> None:
    # perception may say Under(B3,B1) for On(B1,B3); the dialogue may say "under"
    vision = scene(BLOCKS, ["Under(B3,B1)"])
    g = _ground("take the brown block that is on the orange block", vision)
    assert isinstance(g, Grounding) and g.goal[0].args[0] == "B1"
    g = _ground("take the block under the big brown block", vision)
    assert isinstance(g, Grounding) and g.goal[0].args[0] == "B3"
    assert canonical(Fact("Under", ("a", "b"))) == Fact("On", ("b", "a"))
    assert canonical(Fact("Adjacent", ("b", "a"))) == canonical(Fact("Adjacent", ("a", "b")))


def test_the_castle_grounds_to_w1_w5() -> None:
    g = ground_command(read_command(CASTLE_SENTENCE), castle_scene())
    assert isinstance(g, Grounding)
    assert {str(f) for f in g.goal} == {"On(W4,W1)", "On(W3,W5)", "On(W2,W5)", "On(W1,W3)", "On(W1,W2)"}


def test_destination_references_are_grounded_too() -> None:
    q = _ground("put the orange block on the brown one", scene(BLOCKS))
    assert isinstance(q, Question) and q.text == "which block: the big brown block or the small brown block?"
    g = _ground("put the orange block on the small brown one", scene(BLOCKS))
    assert isinstance(g, Grounding) and [str(f) for f in g.goal] == ["On(B3,B2)"]


def test_node_similarity_is_the_share_of_stated_attributes() -> None:
    vision = scene(BLOCKS)
    big_purple = Reference("r", "the big purple block", "workpiece", "block", "purple", "big")
    assert node_similarity(big_purple, vision.objects["B1"]) == pytest.approx(2 / 3)
    assert node_similarity(big_purple, vision.objects["BT"]) == 0.0  # another noun: never a candidate


def test_the_matching_is_one_to_one() -> None:
    # two references to blocks and one block in sight: no mapping may use the block twice
    refs = (Reference("a", "a block", "workpiece", "block"), Reference("b", "another block", "workpiece", "block"))
    command = Command("", (), (Fact("On", ("a", "b")),), DialogueGraph(refs), (Fact("On", ("a", "b")),))
    with pytest.raises(SketchbotInputError, match="more objects of one kind"):
        ground_command(command, scene([("B1", "block", "red", None)]))
    g = ground_command(command, scene([("B1", "block", "red", None), ("B2", "block", "blue", None)]))
    assert isinstance(g, Question) and g.kind == "ambiguous"
