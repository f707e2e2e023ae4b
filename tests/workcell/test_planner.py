"""The DRM task planner (section 2.4.3) on the castle of section 2.5.2.2, stacked starts and random stacking goals.

Execution is symbolic here: each operation's postcondition applied to the fact set (the physics world executes the
same operations in the workcell's own tests).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest

from app.des.drm import initial_drm, lyapunov
from app.errors import SketchbotInputError
from app.workcell.commands import read_command
from app.workcell.grounding import Grounding, canonical, ground_command
from app.workcell.model import Fact, VisionGraph
from app.workcell.planner import (
    Operation,
    PlanningError,
    TaskMonitor,
    TaskPlan,
    apply_operation,
    drm_temp,
    plan_task,
)
from tests.workcell.plots import plot_v
from tests.workcell.symbolic_scenes import CASTLE_SENTENCE, castle_scene, scene

ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts" / "workcell"
SEED = "seed/000_84001a01128e3bd7.txt"

# Section 2.5.2.2 as printed (also read from the seed's own text below)
CASTLE_GOAL = np.array([[0, 2, 2, -2, 2], [-2, 0, 1, -2, 2], [-2, 1, 0, -2, 2], [2, 2, 2, 0, 2], [-2, -2, -2, -2, 0]])
CASTLE_ERROR = np.array([[0, 1, 1, -3, 1], [-3, 0, 0, -3, 1], [-3, 0, 0, -3, 1], [1, 1, 1, 0, 1], [-3, -3, -3, -3, 0]])
CASTLE_F = [0, -5, -5, 4, -12]
CASTLE_ORDER = ("W5", "W2", "W3", "W1", "W4")
# a stacked start: W1 on W4 on W5, W2 on W3
STACKED = ["On(W4,W5)", "On(W1,W4)", "On(W2,W3)"]


def _castle_goal() -> tuple[Fact, ...]:
    g = ground_command(read_command(CASTLE_SENTENCE), castle_scene())
    assert isinstance(g, Grounding)
    return g.goal


def _execute(plan: TaskPlan, vision: VisionGraph) -> tuple[frozenset[Fact], list[float]]:
    """Apply each operation's postcondition in turn; V(k) before the first and after each."""
    facts = frozenset(canonical(f) for f in vision.facts)
    v = [lyapunov(plan.drm_goal, drm_temp(plan.objects, facts))]
    for op in plan.operations:
        facts = apply_operation(facts, op)
        v.append(lyapunov(plan.drm_goal, drm_temp(plan.objects, facts)))
    return facts, v


def _satisfied(goal: Sequence[Fact], facts: frozenset[Fact]) -> bool:
    return all(canonical(g) in facts for g in goal)


def _seed_matrices(text: str) -> list[np.ndarray]:
    """The bmatrix blocks of section 2.5.2.2 in print order: DRM_init, DRM_goal, DRM_error, f(DRM_error)."""
    section = text[text.index("2.5.2.2 DRM Guided Assembly") :]
    blocks = re.findall(r"\\begin\{bmatrix\}(.*?)\\end\{bmatrix\}", section, flags=re.S)[:4]
    return [np.array([[int(x) for x in row.split("&")] for row in b.split("\\\\")]) for b in blocks]


def test_the_printed_matrices_are_the_seeds(shared_dir: Path) -> None:
    init, goal, error, f = _seed_matrices((shared_dir / SEED).read_text(encoding="utf-8"))
    np.testing.assert_array_equal(init, initial_drm(5))
    np.testing.assert_array_equal(goal, CASTLE_GOAL)
    np.testing.assert_array_equal(error, CASTLE_ERROR)
    np.testing.assert_array_equal(f.ravel(), CASTLE_F)


def test_castle_from_the_sentence_gives_the_seeds_drm_f_and_order() -> None:
    vision = castle_scene()
    plan = plan_task(_castle_goal(), vision)
    assert plan.objects == ("W1", "W2", "W3", "W4", "W5")
    np.testing.assert_array_equal(plan.drm_goal, CASTLE_GOAL)
    np.testing.assert_array_equal(plan.drm_temp, initial_drm(5))  # {Adjacent(Wi,Wj)}: all on the table
    np.testing.assert_array_equal(plan.drm_error, CASTLE_ERROR)
    np.testing.assert_array_equal(plan.f, CASTLE_F)
    assert plan.order == CASTLE_ORDER
    assert plan.phase_one == ()
    # W5 is the base: its subtask is already done; the others in the seed's order
    assert [str(op) for op in plan.operations] == [
        "place(W2, On(W2,W5))",
        "place(W3, On(W3,W5))",
        "place(W1, On(W1,W2) ∧ On(W1,W3))",
        "place(W4, On(W4,W1))",
    ]


def test_castle_from_a_flat_start_converges_to_v_zero() -> None:
    vision = castle_scene()
    goal = _castle_goal()
    plan = plan_task(goal, vision)
    facts, v = _execute(plan, vision)
    assert _satisfied(goal, facts)
    assert v == [90.0, 80.0, 70.0, 40.0, 0.0] == list(plan.expected_v)
    assert all(b < a for a, b in zip(v, v[1:], strict=False))
    plot_v(v, ARTIFACTS / "castle_v_flat.png", "castle, flat start")
    # monitoring the execution with perception's facts: never a replan, done at the end
    monitor = TaskMonitor(plan)
    steps = [monitor.observe(s) for s in plan.expected_facts]
    assert not any(s.replan for s in steps) and monitor.done


def test_castle_from_a_stacked_start_takes_two_phases() -> None:
    vision = castle_scene(STACKED)
    goal = _castle_goal()
    plan = plan_task(goal, vision)
    # phase I: the overlaps go to the table, top first (W1 rests on W4 on W5); W2 is not meant to be on W3
    assert [str(op) for op in plan.phase_one] == [
        "place(W1, On(W1,table))",
        "place(W2, On(W2,table))",
        "place(W4, On(W4,table))",
    ]
    # phase II from DRM_init: the seed's plan
    np.testing.assert_array_equal(plan.drm_temp, initial_drm(5))
    assert plan.order == CASTLE_ORDER and len(plan.phase_two) == 4
    facts, v = _execute(plan, vision)
    assert _satisfied(goal, facts) and v[-1] == 0.0 and v == list(plan.expected_v)
    k = len(plan.phase_one)
    assert all(b < a for a, b in zip(v[k:], v[k + 1 :], strict=False))  # phase II: V falls at every subtask
    plot_v(v, ARTIFACTS / "castle_v_stacked.png", "castle, stacked start (two phases)", phase_one=k)
    monitor = TaskMonitor(plan)
    assert not any(monitor.observe(s).replan for s in plan.expected_facts) and monitor.done


def test_stacks_that_agree_with_the_goal_stay() -> None:
    vision = castle_scene(["On(W2,W5)", "On(W3,W5)"])
    plan = plan_task(_castle_goal(), vision)
    assert plan.phase_one == ()
    assert [op.object for op in plan.operations] == ["W1", "W4"]
    facts, v = _execute(plan, vision)
    assert v[-1] == 0.0


def test_a_disturbance_raises_v_and_the_replan_finishes_the_castle() -> None:
    vision = castle_scene()
    goal = _castle_goal()
    plan = plan_task(goal, vision)
    monitor = TaskMonitor(plan)
    facts = frozenset(canonical(f) for f in vision.facts)
    monitor.observe(facts)
    for op in plan.operations[:3]:
        facts = apply_operation(facts, op)
        assert not monitor.observe(facts).replan
    # a co-worker knocks the grey block (W2) out from under the green one: W1 falls to the table too
    knocked = {f for f in facts if f.args[:1] not in (("W2",), ("W1",))}
    facts = frozenset(knocked | {Fact("On", ("W2", "table")), Fact("On", ("W1", "table"))})
    step = monitor.observe(facts)
    assert step.delta_v > 0 and step.replan
    replan = plan_task(goal, VisionGraph(vision.objects, facts))
    assert [op.object for op in replan.operations] == ["W2", "W1", "W4"]
    final, v = _execute(replan, VisionGraph(vision.objects, facts))
    assert _satisfied(goal, final) and v[-1] == 0.0


def test_phase_one_is_checked_against_the_prediction() -> None:
    vision = castle_scene(STACKED)
    plan = plan_task(_castle_goal(), vision)
    monitor = TaskMonitor(plan)
    monitor.observe(plan.expected_facts[0])
    monitor.observe(plan.expected_facts[1])
    monitor.observe(plan.expected_facts[2])
    step = monitor.observe(plan.expected_facts[3])  # W4 off W5 raises V, as planned
    assert step.delta_v > 0 and not step.replan
    # the same V rise when the plan did not predict it is a replan
    wrong = monitor.observe(plan.expected_facts[0])
    assert wrong.replan


@pytest.mark.parametrize("seed", range(40))
def test_random_stacking_goals_from_random_stacks(seed: int) -> None:
    """4-6 blocks, a random goal of towers and bridges, a random stacked start: the plan reaches the goal, V ends
    at 0 and falls at every phase-II subtask, every operation's precondition (the object clear) holds."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(4, 7))
    ids = [f"B{k}" for k in range(n)]
    colours = ["red", "green", "blue", "yellow", "grey", "orange"]

    def random_stacks() -> list[str]:
        order = list(rng.permutation(ids))
        out: list[str] = []
        placed: list[list[str]] = []  # levels
        for b in order:
            if placed and rng.random() < 0.6:
                level = placed[-1] if rng.random() < 0.7 or len(placed) == 1 else placed[-2]
                supports = list(rng.choice(level, size=min(len(level), int(rng.integers(1, 3))), replace=False))
                out.extend(f"On({b},{s})" for s in supports)
                nxt = placed.index(level) + 1
                if nxt == len(placed):
                    placed.append([])
                placed[nxt].append(b)
            else:
                if not placed:
                    placed.append([])
                placed[0].append(b)
        return out

    goal = tuple(Fact.parse(s) for s in random_stacks())
    start = random_stacks()
    vision = scene([(b, "block", colours[k], None) for k, b in enumerate(ids)], start)
    plan = plan_task(goal, vision)
    facts, v = _execute(plan, vision)
    assert _satisfied(goal, facts), (goal, start, [str(o) for o in plan.operations])
    assert v[-1] == 0.0
    k = len(plan.phase_one)
    assert all(b < a for a, b in zip(v[k:], v[k + 1 :], strict=False))
    assert all(op.phase == 1 for op in plan.phase_one) and all(op.phase == 2 for op in plan.phase_two)


def test_a_pick_unstacks_what_rests_on_the_target_first() -> None:
    vision = scene([("B1", "block", "brown", "big"), ("B2", "block", "orange", "big")], ["On(B2,B1)"])
    g = ground_command(read_command("pick up the big brown block"), vision)
    assert isinstance(g, Grounding)
    plan = plan_task(g.goal, vision)
    assert [str(op) for op in plan.operations] == [
        "place(B2, On(B2,table))",
        "pick(B1, In(B1,gripper) ∧ At(B1,gripper))",
    ]
    facts, _ = _execute(plan, vision)
    assert {Fact("In", ("B1", "gripper")), Fact("At", ("B1", "gripper"))} <= facts and Fact("Idle") not in facts


def test_an_object_held_is_put_down_before_another_is_picked() -> None:
    vision = scene(
        [("B1", "block", "brown", None), ("B2", "block", "orange", None)], ["In(B2,gripper)", "At(B2,gripper)"]
    )
    plan = plan_task([Fact("In", ("B1", "gripper")), Fact("At", ("B1", "gripper"))], vision)
    assert [str(op) for op in plan.operations] == [
        "place(B2, On(B2,table))",
        "pick(B1, In(B1,gripper) ∧ At(B1,gripper))",
    ]
    facts, _ = _execute(plan, vision)
    assert Fact("In", ("B1", "gripper")) in facts and Fact("In", ("B2", "gripper")) not in facts
    with pytest.raises(ValueError, match="gripper empty"):
        apply_operation(vision.facts, plan.operations[1])


def test_place_next_to_and_under() -> None:
    vision = scene([("B1", "block", "green", "small"), ("BT", "bottle", "blue", None), ("B2", "block", "red", None)])
    g = ground_command(read_command("place the small green block next to the bottle"), vision)
    assert isinstance(g, Grounding)
    plan = plan_task(g.goal, vision)
    assert [str(op) for op in plan.operations] == ["place(B1, Adjacent(B1,BT))"]
    # "put the green block under the red one": the goal is On(red, green), whichever block moves
    g = ground_command(read_command("put the green block under the red one"), vision)
    assert isinstance(g, Grounding)
    plan = plan_task(g.goal, vision)
    assert [str(op) for op in plan.operations] == ["place(B2, On(B2,B1))"]
    assert Operation("place", "B2", (Fact("On", ("B2", "B1")),)) == plan.operations[0]


def test_a_goal_that_holds_needs_no_operation() -> None:
    vision = castle_scene(["On(W2,W5)", "On(W3,W5)", "On(W1,W2)", "On(W1,W3)", "On(W4,W1)"])
    plan = plan_task(_castle_goal(), vision)
    assert plan.operations == () and plan.expected_v == (0.0,)
    held = scene([("B1", "block", "red", None)], ["In(B1,gripper)", "At(B1,gripper)"])
    assert plan_task([Fact("In", ("B1", "gripper")), Fact("At", ("B1", "gripper"))], held).operations == ()


def test_planner_errors() -> None:
    vision = castle_scene()
    with pytest.raises(SketchbotInputError, match="contradictory goal"):
        plan_task([Fact("On", ("W1", "W2")), Fact("On", ("W2", "W1"))], vision)
    with pytest.raises(SketchbotInputError, match="does not see"):
        plan_task([Fact("On", ("W1", "W9"))], vision)
    with pytest.raises(PlanningError, match="contradict"):
        plan_task([Fact("On", ("W1", "W2"))], castle_scene(["On(W1,W2)", "On(W2,W1)"]))
