"""Skills learned from a lesson's configurations (app/workcell/skills.py): the seed's three results (section 3.4.2),
and the sorting skill in a new setup that grows while it runs (section 3.4.3). The configurations are written as
perception states them (Table 2.2 with its duals: Under with On, Around with In, Adjacent both ways)."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.workcell.model import Attributes, Fact, ObjectNode, VisionGraph
from app.workcell.skills import canonical, instantiate, learn_skill

F = Fact.parse


def world(objects: dict[str, tuple[str, str | None, float]], *relations: str, robot: tuple[str, ...] = ("Idle",)):
    """A vision graph as perception reports it: ``objects`` id -> (shape, colour, x); ``relations`` the states
    between objects (On(a,b) also gives Under(b,a), In(a,b) Around(b,a)); every other pair of workpieces Adjacent;
    a workpiece with no support but the table On(x,table) unless InAir."""
    nodes = {
        oid: ObjectNode(oid, Attributes(shape, colour, "big"), (x, 0.0, 0.05), (0.03, 0.03, 0.05))
        for oid, (shape, colour, x) in objects.items()
    }
    facts = {F(r) for r in relations} | {F(r) for r in robot}
    for f in list(facts):
        if f.predicate == "On" and f.args[1] != "table":
            facts.add(Fact("Under", (f.args[1], f.args[0])))
        if f.predicate == "In" and f.args[1] != "gripper":
            facts.add(Fact("Around", (f.args[1], f.args[0])))
    related = {frozenset(f.args) for f in facts if len(f.args) == 2}
    for a in nodes:
        if not any(f.args[:1] == (a,) and f.predicate in ("On", "InAir") for f in facts):
            facts.add(Fact("On", (a, "table")))
        for b in nodes:
            if a != b and frozenset((a, b)) not in related:
                facts.add(Fact("Adjacent", (a, b)))
    return VisionGraph(nodes, frozenset(facts))


def test_duals_are_one_state():
    assert canonical(F("Under(b,a)")) == F("On(a,b)")
    assert canonical(F("Around(box,bottle)")) == F("In(bottle,box)")
    assert canonical(F("Adjacent(z,a)")) == canonical(F("Adjacent(a,z)"))


def test_pick_up_and_put_are_learned_as_the_seed_prints_them():
    bottle = {"bottle": ("bottle", "red", 0.4)}
    at_bottle = world(bottle, robot=("At(bottle,gripper)",))
    lifted = world(bottle, "InAir(bottle)", robot=("In(bottle,gripper)", "At(bottle,gripper)"))
    pick = learn_skill("pick up", at_bottle, lifted, steps=("close the gripper", "lift"))
    assert pick.describe() == "On(a,table) ∧ At(a,gripper) → InAir(a) ∧ In(a,gripper)"
    assert [v.shape for v in pick.variables] == ["bottle"] and not pick.repeated and pick.pairing == ()

    put_down = world(bottle)
    put = learn_skill("put", lifted, put_down)
    assert put.describe() == "InAir(a) ∧ In(a,gripper) → On(a,table) ∧ Idle"

    # applied to another bottle, of another colour: bottles, not red ones
    other = world({"b7": ("bottle", "green", 0.5), "c1": ("cylinder_box", "green", 0.3)})
    goal = instantiate(pick, other, {"a": "b7"}).goal
    assert goal == (F("In(b7,gripper)"), F("InAir(b7)"))
    with pytest.raises(SketchbotInputError, match="taught it with a bottle"):
        instantiate(pick, other, {"a": "c1"})  # a box is not a bottle: no binding


def lesson_before_after():
    objects = {
        "bottle_red": ("bottle", "red", 0.35),
        "bottle_green": ("bottle", "green", 0.45),
        "box_red": ("cylinder_box", "red", 0.6),
        "box_green": ("cylinder_box", "green", 0.3),
    }
    before = world(objects)
    after = world(objects, "In(bottle_red,box_red)", "In(bottle_green,box_green)")
    return before, after


def test_sort_by_colour_is_one_subtask_repeated_with_a_colour_pairing():
    before, after = lesson_before_after()
    sort = learn_skill("sort by colour", before, after, steps=("pick up the red bottle", "put it in the red box"))
    assert sort.repeated
    assert sort.describe() == "∧ᵢ (Adjacent(a,b)) ∧ Idle → ∧ᵢ (In(a,b)) ∧ Idle"
    assert [v.shape for v in sort.variables] == ["bottle", "cylinder_box"]
    assert sort.pairing == ("colour",)  # all objects were big: the lesson does not show size pairing


def test_sort_in_a_new_setup_then_the_goal_grows_when_bottles_arrive():
    before, after = lesson_before_after()
    sort = learn_skill("sort by colour", before, after)
    setup = {
        "b1": ("bottle", "red", 0.30),
        "b2": ("bottle", "green", 0.40),
        "x_red": ("cylinder_box", "red", 0.50),
        "x_green": ("cylinder_box", "green", 0.60),
        "x_yellow": ("cylinder_box", "yellow", 0.70),
    }
    first = instantiate(sort, world(setup))
    assert set(first.goal) == {F("In(b1,x_red)"), F("In(b2,x_green)"), F("Idle")}
    assert "x_yellow" in first.left_alone and "colour" in first.left_alone["x_yellow"]
    # the red bottle is packed; a yellow and a second red bottle arrive
    grown = {**setup, "b3": ("bottle", "yellow", 0.35), "b4": ("bottle", "red", 0.45)}
    later = instantiate(sort, world(grown, "In(b1,x_red)"))
    assert set(later.goal) == {F("In(b1,x_red)"), F("In(b2,x_green)"), F("In(b3,x_yellow)"), F("Idle")}
    assert sum(later.done) == 1 and set(later.left_alone) == {"b4"}


def test_pairs_are_as_many_as_possible_then_the_nearest():
    before, after = lesson_before_after()
    sort = learn_skill("sort by colour", before, after)
    setup = {
        "b1": ("bottle", "red", 0.30),
        "b2": ("bottle", "red", 0.62),
        "far": ("cylinder_box", "red", 0.10),
        "near": ("cylinder_box", "red", 0.60),
    }
    goal = set(instantiate(sort, world(setup)).goal)
    assert goal == {F("In(b2,near)"), F("In(b1,far)"), F("Idle")}  # both packed; total distance least


def test_a_lesson_that_changes_nothing_is_refused():
    before, _ = lesson_before_after()
    with pytest.raises(SketchbotInputError, match="changed nothing"):
        learn_skill("wave", before, before)


def test_a_lesson_whose_changes_differ_is_one_subtask_over_all_its_objects():
    objects = {"a1": ("block", "red", 0.3), "a2": ("block", "blue", 0.4), "t": ("tray", "grey", 0.6)}
    before = world(objects)
    after = world(objects, "On(a2,a1)", "In(a1,t)")
    skill = learn_skill("stack in the tray", before, after)
    assert not skill.repeated and len(skill.variables) == 3
    pre, post = skill.describe().split(" → ")
    assert post.count("In(") == 1 and post.count("On(") == 1 and post.endswith("Idle")


def test_the_record_round_trips_and_bad_records_are_refused():
    from app.workcell.skills import SkillRecord

    before, after = lesson_before_after()
    sort = learn_skill("sort by colour", before, after, steps=("pick up the red bottle",), uses=("pick up", "put"))
    record = SkillRecord.of(sort)
    assert record.precondition == ["Adjacent(a,b)", "Idle"] and record.postcondition == ["In(a,b)", "Idle"]
    assert record.pairing.model_dump() == {
        "variables": {"a": "bottle", "b": "cylinder_box"},
        "attributes": ["colour"],
        "repeated": True,
    }
    again = SkillRecord.model_validate_json(record.model_dump_json()).skill()
    assert again == sort
    bad = record.model_dump()
    for change, message in (
        ({"precondition": ["Near(a,b)"]}, "unknown state"),
        ({"postcondition": ["In(a,z)"]}, "names z, not a variable"),
        ({"postcondition": []}, "no postcondition"),
        ({"pairing": {**bad["pairing"], "variables": {"a": "unicorn", "b": None}}}, "unknown shape"),
    ):
        with pytest.raises(SketchbotInputError, match=message):
            SkillRecord.model_validate({**bad, **change}).skill()


def test_a_one_pair_lesson_learns_a_pairing_only_where_the_table_showed_a_choice():
    one_colour = {"bottle": ("bottle", "red", 0.3), "box": ("cylinder_box", "red", 0.5)}
    skill = learn_skill("pack", world(one_colour), world(one_colour, "In(bottle,box)"))
    assert skill.pairing == () and not skill.repeated
    with_choice = {**one_colour, "other": ("cylinder_box", "green", 0.7)}
    skill = learn_skill("pack", world(with_choice), world(with_choice, "In(bottle,box)"))
    assert skill.pairing == ("colour",)
