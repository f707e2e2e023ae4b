"""Acceptance on the physics world (issue 13): section 2.5.2's experiments run end to end through a session.

Command text in, run record out: perception -> language -> grounding -> DRM planner -> supervised controller on the
simulated Panda -> perception again. Every trace is replayed on the synthesised supervisor (each event enabled in
the state it was fired from). Pictures of the key moments go to tests/artifacts/workcell/ (git-ignored).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest

from app.workcell.controller import robot_supervisor
from app.workcell.model import Fact
from app.workcell.record import RunRecord
from app.workcell.scenarios import castle, castle_stacked, grasp_orange, pick_big_brown
from app.workcell.session import Session
from tests.workcell.plots import plot_v

ARTIFACTS = Path(__file__).resolve().parent.parent / "artifacts" / "workcell"

# Section 2.5.2.2 as printed
CASTLE_GOAL = [[0, 2, 2, -2, 2], [-2, 0, 1, -2, 2], [-2, 1, 0, -2, 2], [2, 2, 2, 0, 2], [-2, -2, -2, -2, 0]]
CASTLE_F = [0, -5, -5, 4, -12]
CASTLE_ORDER = ["W5", "W2", "W3", "W1", "W4"]
CASTLE_STATES = ["On(W4,W1)", "On(W3,W5)", "On(W2,W5)", "On(W1,W3)", "On(W1,W2)"]
PICK = ["move", "reach", "move", "reach", "close", "touched", "object_in", "move", "reach"]


def assert_trace_on_supervisor(rec: RunRecord) -> None:
    """Replay the recorded events on S from its initial state: each defined where fired, the states chain."""
    s = robot_supervisor()
    q = s.initial
    assert q is not None
    for ev in rec.events:
        assert s.state_name(q) == ev.source, ev
        nxt = s.delta(q, ev.event)
        assert nxt is not None, f"{ev.event} not enabled in {ev.source}"
        assert s.state_name(nxt) == ev.target, ev
        assert ev.enabled, ev
        q = nxt
    assert rec.supervised_ok


def names(rec: RunRecord) -> list[str]:
    return [e.event for e in rec.events]


def plot_record_v(rec: RunRecord, path: Path, title: str) -> None:
    phase_one = sum(o.operation.phase == 1 for o in rec.operations)
    plot_v([m.v for m in rec.monitor], path, title, phase_one=phase_one,
           xlabel="subtask k (perceived on the physics world)")


def moments(rec: RunRecord) -> Sequence[str]:
    return [s.moment for s in rec.snapshots]


def test_pick_up_the_big_brown_block_while_it_swaps_with_the_orange_one() -> None:
    """Scenario 1 of 2.5.2.1: the swap during the approach is an exception; the replan picks the big brown block
    at its new place, and it ends In(gripper) ∧ At(gripper)."""
    s = Session(pick_big_brown(), snapshot_dir=ARTIFACTS / "session_pick_big_brown")
    orange_start = s.world.position("orange")
    rec = s.run()
    assert rec.status == "succeeded", rec.message
    assert rec.goal == ["In(brown_big,gripper)", "At(brown_big,gripper)"]
    assert rec.goal_holds == {"In(brown_big,gripper)": True, "At(brown_big,gripper)": True}
    assert_trace_on_supervisor(rec)
    ev = names(rec)
    exc = [i for i, n in enumerate(ev) if n.startswith("exception")]
    assert len(exc) == 1 and ev[exc[0]] == "exception:stationary/open"
    assert ev[: exc[0]] == ["move"] and ev[exc[0] + 1 :] == PICK
    assert "[moved] brown_big" in rec.events[exc[0]].detail
    # the swap happened during the approach, and the task level replanned after the exception
    assert [d.kind for d in rec.disturbances] == ["swap"] and rec.disturbances[0].trigger == "time +0.3"
    assert rec.events[exc[0]].time == pytest.approx(rec.disturbances[0].time, abs=0.05)
    assert len(rec.plans) == 2 and rec.plans[1].reason.startswith("exception during pick(brown_big")
    assert set(rec.plans[1].binding.values()) >= {"brown_big"}
    # picked where the orange block stood: the block it is, not the place it was
    assert np.allclose(s.world.position("brown_big")[:2], orange_start[:2], atol=0.02)
    assert "On(orange,table)" in rec.final_facts
    assert moments(rec)[0] == "start" and any(m.startswith("exception") for m in moments(rec))
    assert moments(rec)[-1] == "end"


def test_grasp_the_orange_block_while_a_co_worker_blocks_the_arm() -> None:
    """Scenario 2 of 2.5.2.1: blocked -> forced back to the stationary state, waits, resumes when the obstacle
    leaves, succeeds."""
    s = Session(grasp_orange(), snapshot_dir=ARTIFACTS / "session_grasp_orange")
    rec = s.run()
    assert rec.status == "succeeded", rec.message
    assert rec.goal_holds == {"In(orange,gripper)": True, "At(orange,gripper)": True}
    assert_trace_on_supervisor(rec)
    ev = names(rec)
    assert ev[:2] == ["move", "exception:stationary/open"], ev
    assert "[blocked]" in rec.events[1].detail and "obstacle_1" in rec.events[1].detail
    assert rec.events[1].target == "stationary|open"  # forced back to the stationary state
    back, removed = rec.events[2], next(d for d in rec.disturbances if d.kind == "remove_obstacle")
    assert back.event == "move" and "back off" in back.detail and ev[3] == "reach"
    assert rec.events[3].time < removed.time  # backed off before the co-worker left
    resumed = rec.events[4]
    assert resumed.event == "move" and "above orange" in resumed.detail and resumed.time >= removed.time
    assert ev[4:] == PICK


def test_the_castle_from_the_seeds_sentence() -> None:
    """Section 2.5.2.2 exactly: DRM_goal as printed, f = [0, -5, -5, 4, -12], order W5 W2 W3 W1 W4, the physical
    stack satisfies every goal predicate, V(k) falls to 0 after every subtask."""
    s = Session(castle(), snapshot_dir=ARTIFACTS / "session_castle")
    rec = s.run()
    assert rec.status == "succeeded", rec.message
    plan = rec.plans[0]
    assert plan.objects == ["W1", "W2", "W3", "W4", "W5"]
    assert plan.drm_goal == CASTLE_GOAL
    assert plan.f == CASTLE_F and plan.order == CASTLE_ORDER
    assert [o.text for o in plan.operations] == [
        "place(W2, On(W2,W5))", "place(W3, On(W3,W5))", "place(W1, On(W1,W2) ∧ On(W1,W3))", "place(W4, On(W4,W1))",
    ]  # fmt: skip
    assert sorted(rec.goal) == sorted(CASTLE_STATES)
    assert all(rec.goal_holds.values()) and len(rec.goal_holds) == 5
    for st in CASTLE_STATES:  # perceived on the physics world at the end
        assert st in rec.final_facts
    v = [m.v for m in rec.monitor]
    assert v == [90.0, 80.0, 70.0, 40.0, 0.0]
    assert all(b < a for a, b in zip(v, v[1:], strict=False))
    assert len(rec.plans) == 1 and rec.exceptions == 0
    assert_trace_on_supervisor(rec)
    # the red block never moved: the castle stands where W5 stood
    assert Fact.parse("On(W5,table)") in {Fact.parse(f) for f in rec.final_facts}
    plot_record_v(rec, ARTIFACTS / "castle_v_physical.png", "castle on the physics world, flat start")
    assert len(rec.snapshots) == 6  # start, after each of the 4 operations, end


def test_the_castle_from_a_stacked_start_takes_two_phases() -> None:
    s = Session(castle_stacked(), snapshot_dir=ARTIFACTS / "session_castle_stacked")
    rec = s.run()
    assert rec.status == "succeeded", rec.message
    plan = rec.plans[0]
    phases = [o.phase for o in plan.operations]
    assert phases[:3] == [1, 1, 1] and set(phases[3:]) == {2}
    assert [o.text for o in plan.operations[:3]] == [
        "place(W1, On(W1,table))", "place(W2, On(W2,table))", "place(W4, On(W4,table))",
    ]  # fmt: skip
    assert plan.order == CASTLE_ORDER and plan.drm_goal == CASTLE_GOAL
    assert all(rec.goal_holds.values()) and len(rec.goal_holds) == 5
    v = [m.v for m in rec.monitor]
    assert v == plan.expected_v  # phase I as predicted (it raises V once on purpose), phase II down to 0
    assert v[-1] == 0.0 and all(b < a for a, b in zip(v[3:], v[4:], strict=False))
    assert_trace_on_supervisor(rec)
    plot_record_v(rec, ARTIFACTS / "castle_v_physical_stacked.png", "castle on the physics world, stacked start")
