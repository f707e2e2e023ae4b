"""The interaction manager's conversation (app/workcell/teaching.py), on a workcell that changes its states as the
commands say (the physics runs of the lessons are tests/workcell's scenario tests' business): unknown command →
"show me?" → lesson → skill stored; the skill in a new setup; replace, cancel, failed and empty lessons leave the
knowledge base as it was."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from app.errors import SketchbotInputError
from app.store import SkillStore
from app.workcell.model import Fact
from app.workcell.skills import instantiate
from app.workcell.teaching import InteractionManager, Named, command_key
from tests.workcell.test_skills import world

SORT = "Sort the beer bottles by colour"
LESSON_OBJECTS = {
    "bottle_red": ("bottle", "red", 0.35),
    "bottle_green": ("bottle", "green", 0.45),
    "box_red": ("cylinder_box", "red", 0.6),
    "box_green": ("cylinder_box", "green", 0.3),
}


@dataclass
class Said:
    status: str
    message: str = ""


class TableOfStates:
    """A workcell whose commands are "put the X in the Y" (In(X,Y) from then on) over named objects."""

    def __init__(self, objects, *relations):
        self.objects, self.relations = dict(objects), list(relations)
        self.goals: list[tuple[str, tuple[Fact, ...]]] = []

    def perceive(self):
        return world(self.objects, *self.relations)

    def command(self, text):
        words = text.lower().split()
        if words[:1] == ["put"] and "in" in words:
            i = words.index("in")
            what, where = _id(words[2:i]), _id(words[i + 2 :])
            if what not in self.objects or where not in self.objects:
                return Said("question", f"I see no {' '.join(words[2:i])}")
            self.relations.append(f"In({what},{where})")
            return Said("succeeded", f"put {what} in {where}")
        return Said("refused", f"no object to act on in {text!r}")

    def achieve(self, skill, bound):
        goal = instantiate(skill, self.perceive(), bound).goal
        self.goals.append((skill.name, goal))
        self.relations += [str(f) for f in goal if f.predicate == "In"]
        return Said("succeeded", f"{skill.name}: every goal state holds")

    def named(self, text):
        return Named()


def _id(words):  # "red bottle" -> bottle_red
    return f"{words[-1]}_{words[0]}" if len(words) == 2 else words[-1]


def teach_sort(manager):
    first = manager.say(SORT)
    assert first.status == "question" and first.mode == "query"
    assert first.text.startswith("I don't know how to sort the beer bottles by colour")
    assert first.text.endswith("Show me step by step?")
    assert manager.say("yes").mode == "teaching and learning"
    assert manager.say("put the red bottle in the red box").status == "done"
    assert manager.say("put the green bottle in the green box").status == "done"
    return manager.say("done")


def test_an_unknown_command_is_taught_step_by_step_and_used_in_a_new_setup(tmp_path):
    store = SkillStore(tmp_path)
    cell = TableOfStates(LESSON_OBJECTS)
    manager = InteractionManager(cell, store)
    learned = teach_sort(manager)
    assert learned.status == "learned" and learned.mode == "action execution"
    assert learned.skill.describe() == "∧ᵢ (Adjacent(a,b)) ∧ Idle → ∧ᵢ (In(a,b)) ∧ Idle"
    record = store.get(command_key(SORT)).record
    assert record["steps"] == ["put the red bottle in the red box", "put the green bottle in the green box"]

    # after a restart, in a new setup: two bottles, three boxes
    new = TableOfStates(
        {
            "b1": ("bottle", "red", 0.3),
            "b2": ("bottle", "green", 0.4),
            "x_red": ("cylinder_box", "red", 0.5),
            "x_green": ("cylinder_box", "green", 0.6),
            "x_yellow": ("cylinder_box", "yellow", 0.7),
        }
    )
    store.close()
    again = InteractionManager(new, SkillStore(tmp_path))
    reply = again.say("sort the beer bottles by color.")
    assert reply.status == "done" and "x_yellow" in reply.text
    [(label, goal)] = new.goals
    assert set(goal) == {Fact.parse("In(b1,x_red)"), Fact.parse("In(b2,x_green)"), Fact.parse("Idle")}


def test_teaching_a_known_name_asks_before_replacing(tmp_path):
    store = SkillStore(tmp_path)
    manager = InteractionManager(TableOfStates(LESSON_OBJECTS), store)
    teach_sort(manager)
    before = store.get(command_key(SORT))
    manager = InteractionManager(TableOfStates(LESSON_OBJECTS), store)  # a table set up anew
    start = manager.say("Let me show you how to sort the beer bottles by colour")
    assert start.mode == "teaching and learning"
    manager.say("put the red bottle in the red box")
    ask = manager.say("done")
    assert ask.status == "question" and "Replace it" in ask.text
    kept = manager.say("no")
    assert kept.status == "cancelled" and store.get(command_key(SORT)) == before


def test_cancelled_failed_and_empty_lessons_leave_the_knowledge_base_unchanged(tmp_path):
    store = SkillStore(tmp_path)
    cell = TableOfStates(LESSON_OBJECTS)
    manager = InteractionManager(cell, store)
    manager.say(SORT)
    manager.say("yes")
    manager.say("put the red bottle in the red box")
    assert manager.say("cancel").status == "cancelled"
    assert store.all() == [] and manager.mode == "action execution"

    manager.say(SORT)
    manager.say("yes")
    failed = manager.say("put the purple bottle in the red box")
    assert failed.status == "question" and "not part of the lesson" in failed.text
    assert manager.say("done").status == "refused"  # no step happened
    assert store.all() == []

    manager.say("wave at the bottles")
    manager.say("sure")
    assert manager.say("done").status == "refused"
    assert manager.say("no").status == "refused"  # no question was asked
    assert store.all() == []


def test_answers_other_than_yes_are_commands_and_empty_input_is_refused(tmp_path):
    manager = InteractionManager(TableOfStates(LESSON_OBJECTS), SkillStore(tmp_path))
    manager.say(SORT)
    reply = manager.say("put the red bottle in the red box")
    assert reply.status == "done" and reply.mode == "action execution"
    with pytest.raises(SketchbotInputError):
        manager.say("   ")
