"""Section 3.4.2 on the physics world, from the primitive skills up: "pick up" taught with the gripper at a
bottle (close, lift), "put" taught with a bottle in the air (lower, open, retract), then "sort the beer bottles
by colour" taught with the taught "pick up" and "put" (the hierarchy). Each step runs on the supervised
controller."""

from __future__ import annotations

import pytest

from app.store import SkillStore
from app.workcell.model import Fact
from app.workcell.primitives import PRIMITIVE_SKILLS, read_primitive
from app.workcell.scenarios import task
from app.workcell.session import Session, vision
from app.workcell.teaching import InteractionManager, SessionWorkcell, command_key
from tests.workcell.test_scenarios import assert_trace_on_supervisor


@pytest.fixture(scope="module")
def lessons(tmp_path_factory):
    store = SkillStore(tmp_path_factory.mktemp("kb"))
    session = Session(task("sort_lesson"), seed=0)
    cell = SessionWorkcell(session)
    manager = InteractionManager(cell, store)
    said: dict[str, object] = {}

    def say(text):
        reply = manager.say(text)
        said.setdefault(text, reply)
        return reply

    assert say("move to the red bottle").status == "done"
    pick_up = [
        say(u) for u in ("pick up", "yes", "close the gripper until the bottle is firmly grasped", "lift", "done")
    ]
    put = [say(u) for u in ("put", "yes", "lower it", "open the gripper", "retract", "done")]
    facts_after_put = vision(session.world).facts
    sort = [
        say(u)
        for u in (
            "Sort the beer bottles by colour", "yes",
            "move to the red bottle", "pick it up", "put it in the red tray",
            "move to the green bottle", "pick it up", "put it in the green tray",
            "done",
        )
    ]  # fmt: skip
    yield store, cell, pick_up, put, sort, facts_after_put
    session.close()


def test_pick_up_is_taught_from_close_and_lift(lessons):
    store, cell, pick_up, _, _, _ = lessons
    assert [r.status for r in pick_up] == ["question", "question", "done", "done", "learned"]
    assert pick_up[0].text.startswith("I don't know how to pick up") and pick_up[0].mode == "query"
    skill = pick_up[-1].skill
    assert skill.describe() == "On(a,table) ∧ At(a,gripper) → InAir(a) ∧ In(a,gripper)"
    assert [v.shape for v in skill.variables] == ["bottle"] and not skill.repeated
    assert store.get(command_key("pick up")).record["steps"] == [
        "close the gripper until the bottle is firmly grasped", "lift",
    ]  # fmt: skip
    close, lift = [r for r in cell.records if r.command_kind == "primitive"][1:3]
    assert close.supervised_ok and lift.supervised_ok
    assert [e.event for e in close.events][:2] == ["close", "touched"] and "object_in" in [
        e.event for e in close.events
    ]


def test_put_is_taught_from_lower_open_and_retract(lessons):
    _, _, _, put, _, facts = lessons
    assert [r.status for r in put] == ["question", "question", "done", "done", "done", "learned"]
    assert put[-1].skill.describe() == "InAir(a) ∧ In(a,gripper) → On(a,table) ∧ Idle"
    assert Fact.parse("On(bottle_red,table)") in facts and Fact.parse("Idle") in facts


def test_sort_is_taught_with_the_taught_pick_up_and_put(lessons):
    store, cell, _, _, sort, _ = lessons
    assert [r.status for r in sort] == ["question", "question", *["done"] * 6, "learned"]
    skill = sort[-1].skill
    assert skill.describe() == "∧ᵢ (Adjacent(a,b) ∧ On(a,table)) ∧ Idle → ∧ᵢ (In(a,b)) ∧ Idle"
    # "put it in the red tray": the taught "put", the tray in the place of the table the lesson put the bottle on
    assert skill.pairing == ("colour",) and skill.uses == ("pick up", "put")
    kinds = [r.command_kind for r in cell.records[-6:]]
    assert kinds == ["primitive", "skill", "skill", "primitive", "skill", "skill"]
    assert cell.records[-4].goal == ["In(bottle_red,tray_red)"]
    for rec in cell.records:
        assert rec.supervised_ok, rec.command
    assert_trace_on_supervisor(cell.records[0])


def test_a_taught_skill_takes_the_object_the_command_names(lessons):
    store = lessons[0]
    session = Session(task("sort_lesson"), seed=1)
    try:
        manager = InteractionManager(SessionWorkcell(session), store)
        reply = manager.say("pick up the green bottle")
        assert reply.status == "done", reply.text
        seen = vision(session.world)
        assert seen.holds(Fact.parse("In(bottle_green,gripper)")) and seen.holds(Fact.parse("InAir(bottle_green)"))
        assert manager.say("put it").status == "done"
        assert vision(session.world).holds(Fact.parse("On(bottle_green,table)"))
    finally:
        session.close()


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("close the gripper", "close"), ("Close your hand until the bottle is grasped.", "close"),
        ("open the gripper", "open"), ("let go", "open"), ("lift it", "lift"), ("raise the arm", "lift"),
        ("lower it", "lower"), ("move down", "lower"), ("retract", "retract"), ("go home", "retract"),
        ("move to the start position", "retract"), ("move to (0.45, -0.1)", "move_to_point"),
        ("move to the red bottle", "move_to"), ("go to the bottle next to the green tray", "move_to"),
        ("move the gripper over the big tray", "move_to"),
    ],
)  # fmt: skip
def test_primitive_words(text, kind):
    assert read_primitive(text).kind == kind


@pytest.mark.parametrize(
    "text", ["pick up the red bottle", "move the red block to the tray", "put it in the tray", "move to it", "sort"]
)
def test_commands_that_are_no_primitive(text):
    assert read_primitive(text) is None


def test_primitive_refusals_are_clear(lessons):
    session = Session(task("sort_lesson"), seed=2)
    try:
        off = session.run("move to (2.0, 0.0)", ())
        assert off.status == "refused" and "off the workspace" in off.message
        table = session.run("move to the table", ())
        assert table.status == "refused" and "where on the table" in table.message
        which = session.run("move to the bottle", ())
        assert which.status == "question" and "which bottle" in which.message
    finally:
        session.close()


def test_the_knowledge_base_lists_the_primitives_with_their_cause_and_effect():
    by_name = {s.name: s for s in PRIMITIVE_SKILLS}
    assert by_name["close the gripper"].describe() == "At(a,gripper) → In(a,gripper)"
    assert by_name["retract"].describe() == "At(a,gripper) → Idle"
    assert all(s.source == "primitive" for s in PRIMITIVE_SKILLS)
