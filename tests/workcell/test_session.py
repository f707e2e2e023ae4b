"""The workcell session: bad commands get clear answers, busy sessions refuse, disturbances by event and at random
replay exactly, slots on a shared support, the run record round-trips as JSON, the open-loop baseline."""

from __future__ import annotations

import threading
import time

import pytest

from app.errors import SketchbotInputError
from app.workcell.model import Fact
from app.workcell.record import RunRecord
from app.workcell.scenarios import Task, castle_scenario, pick_big_brown, random_pick, seed_tabletop
from app.workcell.session import Session, parse_disturbance, slot_offsets
from app.workcell.world import Disturbance, ScenarioBuilder, World

PICK = ["move", "reach", "move", "reach", "close", "touched", "object_in", "move", "reach"]


@pytest.fixture(scope="module")
def tabletop() -> Session:
    s = Session(Task("tabletop", seed_tabletop(), ""))
    yield s
    s.close()


@pytest.mark.parametrize(
    ("text", "status", "fragment"),
    [
        ("pick up the brown block", "question", "which block: the big brown block or the small brown block?"),
        ("pick up the purple block", "question", "I see no purple block; I see: "),
        ("pick up the dog", "question", "I see no dog"),
        ("put the table on the block", "refused", "the table is fixed"),
        (
            "The orange block is on the blue block. The blue block is on the orange block.",
            "refused",
            "contradictory description",
        ),
        ("hello there", "refused", "no object to act on"),
        ("   ", "refused", "the command is empty"),
    ],
)
def test_bad_commands_get_clear_answers_and_move_nothing(
    tabletop: Session, text: str, status: str, fragment: str
) -> None:
    before = tabletop.world.time
    rec = tabletop.run(text, disturbances=())
    assert rec.status == status and fragment in rec.message, rec.message
    assert rec.events == [] and rec.operations == []
    assert tabletop.world.time == before  # the robot did nothing
    if status == "question":
        assert rec.question is not None and rec.question.text == rec.message
        assert rec.question.candidates  # what it could mean, or what the camera sees instead


def test_a_question_names_the_candidates(tabletop: Session) -> None:
    rec = tabletop.run("pick up the brown block", disturbances=())
    assert rec.question is not None and rec.question.kind == "ambiguous"
    assert sorted(rec.question.candidates) == ["brown_big", "brown_small"]


def test_a_command_while_another_runs_is_refused_with_the_reason() -> None:
    s = Session(pick_big_brown())
    records: list[RunRecord] = []
    worker = threading.Thread(target=lambda: records.append(s.run()))
    worker.start()
    t0 = time.perf_counter()
    while s._run is None and time.perf_counter() - t0 < 60:  # noqa: SLF001 - wait until the first command runs
        time.sleep(0.01)
    busy = s.run("grasp the orange block")
    worker.join()
    assert busy.status == "busy" and "still running 'pick up the big brown block on the table'" in busy.message
    assert busy.events == []
    assert records[0].status == "succeeded", records[0].message
    # once it is done, the next command runs
    assert s.run("put the big brown block on the orange block", disturbances=()).status == "succeeded"


def test_a_disturbance_after_the_kth_event() -> None:
    """The swap of scenario 1 triggered by the first DES event (the move toward the block) instead of a time."""
    s = Session(pick_big_brown())
    rec = s.run(disturbances=["swap(brown_big,orange)@e1"])
    assert rec.status == "succeeded", rec.message
    names = [e.event for e in rec.events]
    assert names[:2] == ["move", "exception:stationary/open"] and names[2:] == PICK
    assert rec.disturbances[0].trigger == "event 1" and rec.disturbances[0].kind == "swap"
    assert rec.disturbances[0].time >= rec.events[0].time
    assert rec.supervised_ok and all(e.enabled for e in rec.events)


def test_seeded_random_disturbances_replay_exactly_and_the_record_round_trips() -> None:
    def once() -> RunRecord:
        s = Session(random_pick(5), seed=5)
        rec = s.run(random_count=2)
        s.close()
        return rec

    a, b = once(), once()
    assert a.status == "succeeded", a.message
    assert [d.model_dump() for d in a.disturbances] == [d.model_dump() for d in b.disturbances]
    assert len(a.disturbances) >= 2 and {d.trigger for d in a.disturbances} == {"random"}
    assert [e.model_dump() for e in a.events] == [e.model_dump() for e in b.events]
    assert RunRecord.model_validate_json(a.model_dump_json()) == a
    assert a.sim_seconds > 0 and a.wall_seconds > 0


@pytest.mark.parametrize(
    ("spec", "kind", "args", "after", "event"),
    [
        ("swap(brown_big,orange)@0.3", "swap", ("brown_big", "orange"), 0.3, None),
        ("push_obstacle(0.52, -0.11, 0.24)@1", "push_obstacle", (0.52, -0.11, 0.24), 1.0, None),
        ("remove_obstacle@e12", "remove_obstacle", (), None, 12),
        ("open_gripper", "open_gripper", (), None, None),
    ],
)
def test_disturbance_specs(spec: str, kind: str, args: tuple, after: float | None, event: int | None) -> None:
    sd = parse_disturbance(spec)
    assert sd.disturbance == Disturbance(kind, args) and sd.after == after and sd.at_event == event


@pytest.mark.parametrize(
    ("spec", "fragment"),
    [("explode(W1)", "bad disturbance"), ("swap(a,b)@soon", "bad disturbance time"), ("move(a)@e0", "K >= 1"),
     ("move(a)@9999", "outside")],
)  # fmt: skip
def test_bad_disturbance_specs_are_input_errors(spec: str, fragment: str) -> None:
    with pytest.raises(SketchbotInputError, match=fragment):
        parse_disturbance(spec)


def test_objects_sharing_a_support_get_side_by_side_slots() -> None:
    w = World(castle_scenario())
    goal = [Fact.parse(f) for f in ("On(W4,W1)", "On(W3,W5)", "On(W2,W5)", "On(W1,W3)", "On(W1,W2)")]
    slots = slot_offsets(goal, w)
    assert slots["W2"] == pytest.approx((0.0, -0.02)) and slots["W3"] == pytest.approx((0.0, 0.02))
    assert slots["W4"] == (0.0, 0.0) and "W1" not in slots  # alone on W1; W1 bridges two supports
    w.close()
    three = World(
        ScenarioBuilder("three").block("a", "red", at=(0.4, 0.0)).block("b", "blue", at=(0.5, 0.0))
        .block("c", "green", at=(0.6, 0.0)).build()
    )  # fmt: skip
    with pytest.raises(SketchbotInputError, match="do not fit side by side on a"):
        slot_offsets([Fact.parse("On(b,a)"), Fact.parse("On(c,a)")], three)
    three.close()


def test_the_open_loop_baseline_picks_a_still_block_but_not_a_swapped_one() -> None:
    calm = Session(random_pick(1), seed=1, mode="open_loop")
    rec = calm.run()
    assert rec.status == "succeeded", rec.message
    assert rec.mode == "open_loop" and not rec.supervised_ok and len(rec.plans) == 1
    assert [e.event for e in rec.events] == ["move", "move", "close", "move"]
    swapped = Session(pick_big_brown(), mode="open_loop")
    rec = swapped.run()
    assert rec.status == "failed" and "In(brown_big,gripper)" in rec.message
