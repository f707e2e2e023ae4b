"""Chapter 3 on the physics world: "sort the beer bottles by colour" is unknown, taught step by step with two
bottles and two trays (section 3.4.2, Fig. 3.5), stored, and run by the supervised controller in a new setup where
two more bottles arrive while it sorts (section 3.4.3, Fig. 3.6). Pictures of the key moments go to
tests/artifacts/workcell/teaching/ (git-ignored)."""

from __future__ import annotations

from pathlib import Path

import pytest

from app.store import SkillStore
from app.workcell.model import Fact
from app.workcell.scenarios import SORT_COMMAND, SORT_LESSON, task
from app.workcell.session import Session, vision
from app.workcell.skills import SkillRecord
from app.workcell.teaching import InteractionManager, SessionWorkcell, command_key
from tests.workcell.test_scenarios import assert_trace_on_supervisor

ARTIFACTS = Path(__file__).resolve().parent.parent / "artifacts" / "workcell" / "teaching"


@pytest.fixture(scope="module")
def taught(tmp_path_factory):
    store = SkillStore(tmp_path_factory.mktemp("kb"))
    session = Session(task("sort_lesson"), seed=0, snapshot_dir=ARTIFACTS / "lesson")
    cell = SessionWorkcell(session)
    manager = InteractionManager(cell, store)
    replies = [manager.say(u) for u in (SORT_COMMAND, "yes", *SORT_LESSON, "done")]
    yield store, replies, cell
    session.close()


def test_the_lesson_teaches_sort_by_colour(taught):
    store, replies, cell = taught
    assert [r.mode for r in replies] == [
        "query", "teaching and learning", "teaching and learning", "teaching and learning", "action execution",
    ]  # fmt: skip
    assert replies[0].text.endswith("Show me step by step?")
    assert [r.status for r in replies[2:]] == ["done", "done", "learned"]
    first, second = cell.records[1:]  # each step on the robot, under the supervisor
    assert first.status == second.status == "succeeded", (first.message, second.message)
    assert_trace_on_supervisor(first)  # from the supervisor's initial state
    assert first.events[-1].target == second.events[0].source  # the second goes on from where the first ended
    assert all(e.enabled for e in second.events) and second.supervised_ok
    skill = replies[-1].skill
    # the seed's form; On(a,table) stays in the precondition because perception states it (a bottle in a tray is
    # not on the table), where the seed's printed result leaves it out
    assert skill.describe() == "∧ᵢ (Adjacent(a,b) ∧ On(a,table)) ∧ Idle → ∧ᵢ (In(a,b)) ∧ Idle"
    assert skill.pairing == ("colour",) and [v.shape for v in skill.variables] == ["bottle", "tray"]
    assert store.get(command_key(SORT_COMMAND)).record["steps"] == list(SORT_LESSON)


def test_the_taught_skill_sorts_a_new_setup_and_its_goal_grows_as_bottles_arrive(taught):
    store = taught[0]
    skill = SkillRecord.model_validate(store.get(command_key(SORT_COMMAND)).record).skill()
    t = task("sort_new_setup")
    session = Session(t, seed=0, snapshot_dir=ARTIFACTS / "new_setup")
    try:
        rec = session.achieve(skill, disturbances=t.disturbances)
        assert rec.status == "succeeded", rec.message
        assert_trace_on_supervisor(rec)
        assert rec.command_kind == "skill"
        # first two pairs (the yellow tray has no bottle); the yellow bottle's arrival grows the goal to three;
        # the second red bottle has no free red tray and is left alone
        assert rec.plans[0].goal == ["In(b1,t_red)", "In(b2,t_green)"]
        assert rec.plans[-1].goal == ["In(b1,t_red)", "In(b2,t_green)", "In(b3,t_yellow)"]
        assert "goal changed with the table" in rec.plans[-1].reason
        seen = vision(session.world)
        for f in ("In(b1,t_red)", "In(b2,t_green)", "In(b3,t_yellow)", "On(b4,table)", "Idle"):
            assert seen.holds(Fact.parse(f)), f
    finally:
        session.close()
