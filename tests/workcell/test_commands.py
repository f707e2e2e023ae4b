"""Commands and goal descriptions -> action frames, dialogue graph and goal states (section 2.4.1)."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.workcell.commands import Command, read_command
from app.workcell.model import Fact
from tests.workcell.symbolic_scenes import CASTLE_SENTENCE


def _by_words(command: Command) -> dict[str, str]:
    """reference id -> its description ("big brown block"): tests name references by their words."""
    return {n.id: n.describe() for n in command.graph.nodes}


def _goal_in_words(command: Command) -> set[str]:
    words = _by_words(command)
    return {f"{f.predicate}({','.join(words.get(a, a) for a in f.args)})" for f in command.goal}


def test_pick_up_the_big_brown_block_on_the_table() -> None:
    c = read_command("pick up the big brown block on the table")
    assert c.kind == "action"
    [frame] = c.frames
    assert frame.verb == "pick" and frame.word == "pick" and frame.destination is None
    theme = c.graph.node(frame.theme)
    assert (theme.shape, theme.colour, theme.size) == ("block", "brown", "big")
    # "on the table" picks the block out: a dialogue edge, not a destination
    [edge] = c.graph.edges
    assert edge.source == theme.id and edge.state == "On" and c.graph.node(edge.target).shape == "table"
    assert _goal_in_words(c) == {"In(big brown block,gripper)", "At(big brown block,gripper)"}
    assert c.graph.phrase(theme.id) == "big brown block on the table"


def test_grasp_the_orange_block() -> None:
    c = read_command("grasp the orange block")
    assert [f.verb for f in c.frames] == ["pick"]
    assert _goal_in_words(c) == {"In(orange block,gripper)", "At(orange block,gripper)"}
    assert c.graph.edges == ()


def test_put_the_red_block_on_the_blue_one() -> None:
    c = read_command("put the red block on the blue one")
    [frame] = c.frames
    assert frame.verb == "place"
    assert _goal_in_words(c) == {"On(red block,blue block)"}
    assert c.graph.edges == ()  # the destination is no part of a referring expression


def test_place_the_small_green_block_next_to_the_bottle() -> None:
    c = read_command("place the small green block next to the bottle")
    assert _goal_in_words(c) == {"Adjacent(small green block,bottle)"}


def test_the_castle_description_gives_the_seeds_partial_goal() -> None:
    c = read_command(CASTLE_SENTENCE)
    assert c.kind == "description" and c.frames == ()
    assert [n.describe() for n in c.graph.nodes] == [
        "blue block",
        "green block",
        "grey block",
        "yellow block",
        "red block",
    ]
    # section 2.5.2.2: On(W4,W1) ∧ On(W3,W5) ∧ On(W2,W5) ∧ On(W1,W3) ∧ On(W1,W2); "above" read as On, "the grey
    # and yellow parts" a conjunction of two objects, "the green one" / "the green workpiece" one object
    assert _goal_in_words(c) == {
        "On(blue block,green block)",
        "On(grey block,red block)",
        "On(yellow block,red block)",
        "On(green block,grey block)",
        "On(green block,yellow block)",
    }


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        ("Stack the red block on top of the blue block.", {"On(red block,blue block)"}),
        ("Put the yellow block into the tray.", {"In(yellow block,tray)"}),
        ("Put the blue block under the red one.", {"Under(blue block,red block)"}),
        ("Grab the small red cube.", {"In(small red block,gripper)", "At(small red block,gripper)"}),
        # the later action replaces the goal of the earlier one on the same object
        ("Pick up the red block and put it on the tray.", {"On(red block,tray)"}),
        ("Put the bottle in the cylinder box.", {"In(bottle,cylinder box)"}),
        ("Can you pick up the red block?", {"In(red block,gripper)", "At(red block,gripper)"}),
        ("Please grasp the orange block.", {"In(orange block,gripper)", "At(orange block,gripper)"}),
        (
            "Put the red block on the blue block. Then put the green block on the red block.",
            {"On(red block,blue block)", "On(green block,red block)"},
        ),
        (
            "The red block is on the blue block. The green block is on the red block.",
            {"On(red block,blue block)", "On(green block,red block)"},
        ),
    ],
)
def test_own_commands(text: str, goal: set[str]) -> None:
    assert _goal_in_words(read_command(text)) == goal


def test_a_relative_clause_is_part_of_the_reference() -> None:
    c = read_command("Take the block that is on the red block.")
    [edge] = c.graph.edges
    assert (c.graph.node(edge.source).describe(), edge.state, c.graph.node(edge.target).describe()) == (
        "block",
        "On",
        "red block",
    )
    assert _goal_in_words(c) == {"In(block,gripper)", "At(block,gripper)"}


def test_beside_a_command_a_description_says_where_things_are() -> None:
    c = read_command("There is a red block on the tray. Pick it up.")
    assert c.kind == "action"
    assert _goal_in_words(c) == {"In(red block,gripper)", "At(red block,gripper)"}
    assert [(c.graph.node(e.source).describe(), e.state, c.graph.node(e.target).describe()) for e in c.graph.edges] == [
        ("red block", "On", "tray")
    ]


def test_goal_states_are_table_2_2_facts() -> None:
    c = read_command("put the red block on the blue one")
    assert all(isinstance(f, Fact) for f in c.goal)
    assert [str(f) for f in c.goal] == ["On(workpiece_1,workpiece_2)"]


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("put the table on the block", "table is fixed"),
        ("pick up the table", "cannot pick up the table"),
        ("Put the red block on the bottle.", "nothing stays on top of a bottle"),
        ("Put the red block in the blue block.", "holds nothing inside"),
        ("put the red block left of the blue block", "does not perceive 'left of'"),
        ("The red block is on the blue block. The blue block is on the red block.", "contradictory description"),
        (
            "The red block is on the blue block. The blue block is on the green block. The green block is on the red "
            "block.",
            "contradictory description",
        ),
        (
            "The red block is in the tray. The tray is on the green block. The green block is on the red block.",
            "contradictory description",
        ),
        # a cycle eq. 2.6 does not see (it chains one relation value at a time): in, on, in, on
        (
            "The red block is in the tray. The tray is on the green block. The green block is in the box. The box is "
            "on the red block.",
            "in a circle",
        ),
        ("The red block is on the blue block. The red block is next to the blue block.", "next to"),
        ("grasp it", "names nothing"),
        ("put the red block on the red block", "itself"),
        ("Put the blocks on the table.", "which ones"),
        ("put the red block", "where should I put"),
        ("Pick up the red and the blue block.", "one object at a time"),
        ("hello there", "no object to act on"),
        ("", "empty"),
        ("Put the red block on the blue block and the green block on the red block.", "repeat the verb"),
    ],
)
def test_bad_commands_are_clear_input_errors(text: str, match: str) -> None:
    with pytest.raises(SketchbotInputError, match=match):
        read_command(text)
