"""Perception: poses and contacts of the physical world -> Table 2.2 states, with the stated tolerances."""

from __future__ import annotations

import numpy as np

from app.workcell.model import GRIPPER, Fact
from app.workcell.perception import (
    AIR_CLEARANCE,
    SUPPORT_GAP,
    facts,
    observe,
    perceive,
    vision_graph,
)
from app.workcell.world import ScenarioBuilder, World


def F(text: str) -> Fact:
    return Fact.parse(text)


def castle_start_stacked() -> World:
    return World(
        ScenarioBuilder("stacked")
        .block("W5", "red", at=(0.50, 0.0))
        .block("W2", "grey", "small", on="W5")
        .block("W1", "green", at=(0.40, 0.20))
        .add("T", "tray", "grey", at=(0.60, -0.18))
        .block("W3", "yellow", "small", at=(0.62, 0.18))
        .build()
    )


def test_stack_tray_and_table_states() -> None:
    w = castle_start_stacked()
    w.move("W3", 0.60, -0.18)  # into the tray
    w.settle()
    got = perceive(w)
    for f in ("On(W2,W5)", "Under(W5,W2)", "On(W5,table)", "On(W1,table)", "In(W3,T)", "Around(T,W3)", "Idle"):
        assert F(f) in got, f
    assert F("On(W2,table)") not in got and F("On(W3,table)") not in got
    # Adjacent: every ordered pair of workpieces with no other relation, both ways round
    assert F("Adjacent(W1,W5)") in got and F("Adjacent(W5,W1)") in got
    assert F("Adjacent(W2,W5)") not in got and F("Adjacent(W3,T)") not in got
    assert not any(f.predicate == "InAir" for f in got)
    assert not any(f.robotic and f.predicate != "Idle" for f in got)


def test_support_gap_is_the_boundary_of_on() -> None:
    w = castle_start_stacked()
    top = w.top_z("W5")
    half = w.objects["W2"].geometry.half_extents[2]
    xy = w.position("W2")[:2]
    body = w.body_of("W2")
    # teleported (not stepped): the gap is exactly what we set
    for gap, on in ((0.5 * SUPPORT_GAP, True), (2.0 * SUPPORT_GAP, False)):
        w.engine.set_pose(body, (xy[0], xy[1], top + gap + half), (0.0, 0.0, 0.0, 1.0))
        got = facts(observe(w))
        assert (F("On(W2,W5)") in got) is on, gap
        assert (F("Adjacent(W2,W5)") in got) is not on, gap
    # lifted clear of everything and touching nothing: in the air
    w.engine.set_pose(body, (xy[0], xy[1], top + half + 5 * AIR_CLEARANCE), (0.0, 0.0, 0.0, 1.0))
    assert F("InAir(W2)") in facts(observe(w))


def test_a_block_bridging_two_is_on_both_and_beside_is_on_neither() -> None:
    w = World(
        ScenarioBuilder("bridge")
        .block("W5", "red", at=(0.50, 0.0))
        .block("W2", "grey", "small", at=(0.60, 0.20))
        .block("W3", "yellow", "small", at=(0.60, -0.20))
        .block("W1", "green", at=(0.40, 0.20))
        .build()
    )
    for oid, dy in (("W2", -0.02), ("W3", 0.02)):
        w.engine.set_pose(w.body_of(oid), (0.50, dy, 0.05 + 0.0175 + 0.001), (0.0, 0.0, 0.0, 1.0))
    w.settle()
    w.engine.set_pose(w.body_of("W1"), (0.50, 0.0, 0.085 + 0.025 + 0.001), (0.0, 0.0, 0.0, 1.0))
    w.settle()
    got = perceive(w)
    for f in ("On(W1,W2)", "On(W1,W3)", "On(W2,W5)", "On(W3,W5)"):
        assert F(f) in got, f
    # side by side on the red block, the grey and yellow are not on each other
    assert F("Adjacent(W2,W3)") in got and F("On(W2,W3)") not in got


def test_gripper_states_from_fingers_and_tcp() -> None:
    w = castle_start_stacked()
    obs = observe(w)
    assert F("Idle") in facts(obs)
    # TCP brought to the green block's centre with the fingers open: At, not In
    p = w.position("W1")
    for _ in range(360):  # IK re-solved every step from where the arm is, as the controller does
        w.arm.command_tcp(tuple(p), 0.0)
        w.step()
    assert np.linalg.norm(np.asarray(w.arm.tcp()[0]) - p) < 0.005
    got = perceive(w)
    assert F(f"At(W1,{GRIPPER})") in got and F(f"In(W1,{GRIPPER})") not in got and F("Idle") not in got
    # fingers closed on it: In and At
    w.arm.command_fingers(0.0)
    w.settle(0.5)
    got = perceive(w)
    assert F(f"In(W1,{GRIPPER})") in got and F(f"At(W1,{GRIPPER})") in got


def test_vision_graph_nodes_carry_attributes_and_extents() -> None:
    w = castle_start_stacked()
    g = vision_graph(w)
    assert set(g.objects) == {"W5", "W2", "W1", "T", "W3"}
    red = g.objects["W5"]
    assert red.attributes.describe() == "big red block"
    assert np.allclose(red.half_extents, (0.025, 0.025, 0.025), atol=0.002)
    assert g.holds("On(W2,W5)") and list(g.edges("Under")) == [F("Under(W5,W2)")]
