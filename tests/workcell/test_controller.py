"""The supervised controller on the physical Panda: section 2.5.2.1's two scenarios, placing, drops, replays.

Every test checks the executed DES trace against the synthesised supervisor: each event was enabled in the
state it was fired from (replayed on the automaton itself), so nothing ran that S did not allow. Key moments
are written as pictures to tests/artifacts/workcell/ (git-ignored) for looking at.
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.workcell.camera import write_png
from app.workcell.controller import Controller, Outcome, TraceEvent, robot_supervisor
from app.workcell.model import GRIPPER, Fact
from app.workcell.perception import perceive
from app.workcell.world import Disturbance, Scenario, ScenarioBuilder, World

ARTIFACTS = Path(__file__).resolve().parent.parent / "artifacts" / "workcell"


def seed_tabletop() -> Scenario:
    """Fig. 2.8's table: the big brown block, the orange one it gets swapped with, a small brown and a blue."""
    return (
        ScenarioBuilder("pick_big_brown")
        .block("brown_big", "brown", "big", at=(0.50, 0.15))
        .block("orange", "orange", "big", at=(0.55, -0.15))
        .block("brown_small", "brown", "small", at=(0.62, 0.02))
        .block("blue", "blue", "small", at=(0.40, -0.02))
        .build("pick up the big brown block on the table")
    )


def assert_supervised(trace: list[TraceEvent]) -> None:
    """Replay the trace on S: starts at x0, each event is defined (enabled) where it was fired, states chain."""
    s = robot_supervisor()
    q = s.initial
    assert q is not None
    for ev in trace:
        assert s.state_name(q) == ev.source, ev
        nxt = s.delta(q, ev.event)
        assert nxt is not None, f"{ev.event} was not enabled in {ev.source}"
        assert s.state_name(nxt) == ev.target, ev
        q = nxt


def holds_and_at(facts: frozenset[Fact], oid: str) -> bool:
    return Fact("In", (oid, GRIPPER)) in facts and Fact("At", (oid, GRIPPER)) in facts


def snap(world: World, name: str) -> None:
    write_png(world, ARTIFACTS / f"{name}.png")


def test_pick_big_brown_block_and_lift_it() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    t0 = time.perf_counter()
    out = c.pick("brown_big")
    wall = time.perf_counter() - t0
    assert out.success, out.reason
    assert holds_and_at(out.facts, "brown_big") and Fact("InAir", ("brown_big",)) in out.facts
    assert out.event_names == [
        "move", "reach", "move", "reach", "close", "touched", "object_in", "move", "reach",
    ]  # fmt: skip
    assert_supervised(c.trace)
    assert c.runtime.state == "reached|grasped"
    # lifted to transit height, the others untouched on the table
    assert w.bottom_z("brown_big") > 0.1
    for other in ("orange", "brown_small", "blue"):
        assert Fact("On", (other, "table")) in out.facts
    assert out.sim_seconds < 4.0
    print(f"pick: {out.sim_seconds:.2f} s simulated, {wall:.2f} s wall")  # noqa: T201 - the measured figure
    snap(w, "pick_lifted")


def test_swap_during_the_approach_raises_an_exception_and_the_replan_picks_the_target() -> None:
    """Scenario 1 of 2.5.2.1: while the arm approaches, the big brown and the orange block change places."""
    w = World(seed_tabletop())
    shots: list[str] = []

    def on_event(ev: TraceEvent) -> None:
        if ev.event.startswith("exception") and not shots:
            shots.append(ev.event)
            snap(w, "swap_2_exception")

    c = Controller(w, on_event=on_event)
    snap(w, "swap_1_start")
    w.schedule(0.6, Disturbance("swap", ("brown_big", "orange")))  # the first move runs 0.3 s – 0.96 s
    new_place = w.position("orange")
    out = c.pick("brown_big")
    snap(w, "swap_3_lifted")
    assert out.success, out.reason
    assert holds_and_at(out.facts, "brown_big")
    assert_supervised(c.trace)
    names = out.event_names
    exc = [i for i, n in enumerate(names) if n.startswith("exception")]
    assert len(exc) == 1 and names[exc[0]] == "exception:stationary/open", names
    assert "moved" in out.exceptions[0]
    # before the exception: a move that never reached; after it: the full pick at the new place
    assert names[: exc[0]] == ["move"]
    assert names[exc[0] + 1 :] == ["move", "reach", "move", "reach", "close", "touched", "object_in", "move", "reach"]
    assert out.events[exc[0]].time == pytest.approx(0.6, abs=0.05)
    # it was picked where the orange block stood (the block it is, not the place it was)
    assert np.allclose(w.position("brown_big")[:2], new_place[:2], atol=0.02)
    assert Fact("On", ("orange", "table")) in out.facts


def test_obstacle_forces_the_arm_back_to_stationary_and_it_resumes_when_it_leaves() -> None:
    """Scenario 2 of 2.5.2.1: 'grasp the orange block' while a co-worker's arm blocks the way."""
    w = World(seed_tabletop())
    blocked_at: list[float] = []

    def watch(ev: TraceEvent) -> None:
        if ev.event.startswith("exception"):
            blocked_at.append(ev.time)
            snap(w, "obstacle_1_blocked")
        if ev.event == "reach" and blocked_at and len(blocked_at) == 1:
            blocked_at.append(ev.time)
            snap(w, "obstacle_2_backed_off")

    c = Controller(w, on_event=watch)
    # across the straight line from the start pose to above the orange block, at the height it passes there
    w.schedule(0.4, Disturbance("push_obstacle", (0.52, -0.11, 0.24, 0.55, -0.15)))
    w.schedule(3.0, Disturbance("remove_obstacle"))
    out = c.pick("orange")
    snap(w, "obstacle_3_lifted")
    assert out.success, out.reason
    assert holds_and_at(out.facts, "orange")
    assert_supervised(c.trace)
    names = out.event_names
    assert names[:2] == ["move", "exception:stationary/open"], names
    assert "[blocked]" in out.exceptions[0] and "obstacle_1" in out.exceptions[0]
    # forced back: the back-off move to where the motion started, reached before the obstacle leaves
    back = out.events[2]
    assert back.event == "move" and "back off" in back.detail and names[3] == "reach"
    assert out.events[3].time < 3.0
    # resumed only once the way was clear
    resumed = out.events[4]
    assert resumed.event == "move" and "above orange" in resumed.detail
    assert resumed.time >= 3.0
    assert names[4:] == ["move", "reach", "move", "reach", "close", "touched", "object_in", "move", "reach"]
    assert blocked_at and 0.4 <= blocked_at[0] < 1.0


def test_obstacle_that_never_leaves_ends_the_pick_with_a_reason() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    w.schedule(0.4, Disturbance("push_obstacle", (0.52, -0.11, 0.24, 0.55, -0.15)))
    out = c.pick("orange")
    assert not out.success and "blocked by obstacle_1" in out.reason
    assert c.arm_state in ("stationary", "reached") and c.gripper_state == "open"
    assert_supervised(c.trace)


def test_place_one_block_on_another_is_perceived_on() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    assert c.pick("brown_small").success
    out = c.place_on("orange")
    assert out.success, out.reason
    assert Fact("On", ("brown_small", "orange")) in out.facts and Fact("Under", ("orange", "brown_small")) in out.facts
    assert Fact("Idle") in out.facts
    assert out.event_names == ["move", "reach", "move", "reach", "open", "fully_open", "move", "reach"]
    assert_supervised(c.trace)
    snap(w, "place_on")
    # and onto the table at a position
    assert c.pick("brown_small").success
    out = c.place_on((0.45, 0.25))
    assert out.success, out.reason
    assert np.allclose(w.position("brown_small")[:2], (0.45, 0.25), atol=0.01)
    assert Fact("On", ("brown_small", "table")) in out.facts


def test_gripper_opened_during_the_lift_drops_the_block_and_the_pick_replans() -> None:
    w = World(seed_tabletop())
    dropped: list[float] = []

    def on_event(ev: TraceEvent) -> None:
        if ev.event == "object_in" and not dropped:
            dropped.append(ev.time + 0.25)
            w.schedule(ev.time + 0.25, Disturbance("open_gripper"))  # someone presses the hand's release

    c = Controller(w, on_event=on_event)
    out = c.pick("blue")
    assert out.success, out.reason
    assert holds_and_at(out.facts, "blue")
    assert_supervised(c.trace)
    names = out.event_names
    lost = [i for i, n in enumerate(names) if n.startswith("exception")]
    assert len(lost) == 1 and "[lost]" in out.exceptions[0]
    assert names[lost[0]] in ("exception:stationary/opening", "exception:stationary/open")
    assert out.events[lost[0]].time >= dropped[0]
    # after the drop: the gripper finishes opening (uncontrollable), then a complete new pick
    assert names[-9:] == ["move", "reach", "move", "reach", "close", "touched", "object_in", "move", "reach"]


def test_placing_target_moved_during_the_approach_is_replanned() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    assert c.pick("blue").success
    w.schedule(w.time + 0.3, Disturbance("move", ("orange", 0.62, -0.22)))
    out = c.place_on("orange")
    assert out.success, out.reason
    assert Fact("On", ("blue", "orange")) in out.facts
    assert any("orange moved" in e for e in out.exceptions)
    assert_supervised(c.trace)


def test_controllable_events_run_only_when_the_supervisor_enables_them() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    c.runtime.fire("move")  # the supervisor now believes the arm is moving: a new move is not enabled (only reach)
    joints = w.arm.joints().copy()
    with pytest.raises(SketchbotInputError, match=re.escape("does not enable 'move' in state 'moving|open'")):
        c.pick("orange")
    assert c.trace == [] and np.allclose(w.arm.joints(), joints)  # nothing fired, nothing actuated


def test_a_gripper_the_supervisor_believes_in_transit_is_reconciled_by_an_exception() -> None:
    """The supervisor says 'closing' but the fingers stay open: no gripper event comes, the jam is an exception
    into the perceived state (open), and the pick goes on from there."""
    w = World(seed_tabletop())
    c = Controller(w)
    c.runtime.fire("close")
    out = c.pick("orange")
    assert out.success, out.reason
    assert out.event_names[0] == "exception:stationary/open" and "[jammed]" in out.events[0].detail


def test_bad_operations_get_clear_errors() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    with pytest.raises(SketchbotInputError, match="no object 'purple'"):
        c.pick("purple")
    with pytest.raises(SketchbotInputError, match="cannot pick up table"):
        c.pick("table")
    with pytest.raises(SketchbotInputError, match="holds nothing"):
        c.place_on("orange")
    assert c.pick("blue").success
    with pytest.raises(SketchbotInputError, match="holds blue"):
        c.pick("orange")
    with pytest.raises(SketchbotInputError, match="on itself"):
        c.place_on("blue")


def run_swap_episode(seed: int) -> tuple[list[TraceEvent], np.ndarray]:
    w = World(seed_tabletop(), seed=seed)
    c = Controller(w)
    w.schedule(0.6, Disturbance("swap", ("brown_big", "orange")))
    w.schedule(1.0, Disturbance("knock_off", ("blue",)))
    a: Outcome = c.pick("brown_big")
    b = c.place_on("brown_small")
    assert a.success and b.success, (a.reason, b.reason)
    poses = np.concatenate([np.concatenate(w.pose(o)) for o in w.objects] + [w.arm.joints()])
    w.close()
    return c.trace, poses


def test_same_seed_same_commands_same_trace_and_poses() -> None:
    trace_a, poses_a = run_swap_episode(11)
    trace_b, poses_b = run_swap_episode(11)
    assert trace_a == trace_b
    assert np.array_equal(poses_a, poses_b)


def test_the_castle_stands_physically_in_the_seed_order() -> None:
    """The physical half of 2.5.2.2: the order W5, W2, W3, W1, W4 (the planner's) builds the castle.

    W1 green, W2 grey, W3 yellow, W4 blue, W5 red; the grey and yellow stand side by side on the red, the
    green bridges them, the blue is on top. Every goal predicate is perceived at the end.
    """
    w = World(
        ScenarioBuilder("castle")
        .block("W1", "green", at=(0.45, 0.20))
        .block("W2", "grey", "small", at=(0.60, 0.22))
        .block("W3", "yellow", "small", at=(0.62, -0.20))
        .block("W4", "blue", at=(0.42, -0.20))
        .block("W5", "red", at=(0.35, 0.0))
        .build()
    )
    c = Controller(w)
    snap(w, "castle_1_start")
    t0 = time.perf_counter()
    steps: list[tuple[str, str | tuple[float, float], tuple[float, float]]] = [
        ("W5", (0.52, 0.0), (0.0, 0.0)),
        ("W2", "W5", (0.0, -0.02)),
        ("W3", "W5", (0.0, 0.02)),
        ("W1", "W2", (0.0, 0.02)),  # centred over the red block: on the grey and the yellow
        ("W4", "W1", (0.0, 0.0)),
    ]
    for obj, target, offset in steps:
        picked = c.pick(obj)
        assert picked.success, picked.reason
        placed = c.place_on(target, offset)
        assert placed.success, placed.reason
    wall = time.perf_counter() - t0
    got = perceive(w)
    for goal in ("On(W4,W1)", "On(W3,W5)", "On(W2,W5)", "On(W1,W3)", "On(W1,W2)"):
        assert Fact.parse(goal) in got, goal
    assert_supervised(c.trace)
    snap(w, "castle_2_built")
    print(f"castle: {w.time:.1f} s simulated, {wall:.2f} s wall")  # noqa: T201 - the measured figure


def test_placing_where_something_already_stands_is_refused_with_the_occupant() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    assert c.pick("blue").success and c.place_on("orange").success
    assert c.pick("brown_small").success
    out = c.place_on("orange")
    assert not out.success and "occupied by blue" in out.reason
    assert c.holding == "brown_small" and c.runtime.state == "reached|grasped"  # still holding, nothing broken
    # beside it, on the same block, there is no room either (a 3.5 cm block beside another on a 5 cm top)
    out = c.place_on("orange", (0.0, 0.02))
    assert not out.success and "occupied by blue" in out.reason
    assert_supervised(c.trace)


def test_an_object_out_of_reach_is_reported_after_two_stuck_motions_not_five() -> None:
    w = World(seed_tabletop())
    c = Controller(w)
    # slid off the workspace's far corner (as a dropped block can): the wrist cannot point down there
    w.engine.set_pose(w.body_of("orange"), (0.80, -0.25, 0.025), (0.0, 0.0, 0.0, 1.0))
    w.settle()
    out = c.pick("orange")
    assert not out.success and out.reason.startswith("out of reach")
    assert [e for e in out.exceptions if "[stuck]" in e] == out.exceptions and len(out.exceptions) == 2
    assert_supervised(c.trace)
    # the supervisor is at rest and the next operation works
    assert c.pick("blue").success


def test_a_tumbled_block_is_gripped_by_its_faces() -> None:
    """A cube that fell on a side face, turned 30° on the table: the wrist turns to its edges, not to the yaw
    of its (now horizontal) body z axis."""
    w = World(seed_tabletop())
    c = Controller(w)
    half = np.radians(90.0) / 2
    tilt = (float(np.sin(half)), 0.0, 0.0, float(np.cos(half)))  # 90° about x
    turn = np.radians(30.0) / 2
    yaw = (0.0, 0.0, float(np.sin(turn)), float(np.cos(turn)))
    x1, y1, z1, w1 = yaw
    x2, y2, z2, w2 = tilt
    q = (  # yaw ⊗ tilt
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
    )
    w.engine.set_pose(w.body_of("orange"), (0.55, -0.15, 0.026), q)
    w.settle()
    out = c.pick("orange")
    assert out.success, out.reason
    move = next(e for e in out.events if e.event == "move")
    assert "yaw 30°" in move.detail or "yaw -60°" in move.detail, move.detail
