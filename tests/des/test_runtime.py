from __future__ import annotations

import pytest

from app.des import Automaton, DESError, EventRefused, SupervisorRuntime, lyapunov
from app.des.models import manipulation, scene


def test_fire_refuse_and_control_pattern() -> None:
    events: list[tuple[str, dict]] = []
    rt = SupervisorRuntime(scene.retrieval_supervisor(2), on_event=lambda n, i: events.append((n, i)))
    assert rt.state == "idle" and not rt.is_marked()
    assert rt.enabled() == {"retrieve_img", "stop"}
    rt.fire("retrieve_img")
    rt.fire("detect")
    rt.fire("compare")
    assert rt.enabled_controllable() == frozenset()
    assert rt.expected_uncontrollable() == {"affirmative", "negative"}
    with pytest.raises(
        EventRefused, match=r"event 'segment' is disabled in state 'compared1' \(enabled: affirmative, negative\)"
    ):
        rt.fire("segment")
    with pytest.raises(EventRefused, match="not in its alphabet"):
        rt.fire("fly")
    rt.fire("negative")
    assert rt.enabled() == {"change_img", "stop"}
    assert events[0][0] == "retrieve_img" and events[0][1]["to"] == "image1"
    assert rt.history == ["retrieve_img", "detect", "compare", "negative"]


def test_attempts_exhausted_still_reach_a_marker_state() -> None:
    rt = SupervisorRuntime(scene.retrieval_supervisor(2))
    for e in ["retrieve_img", "detect", "compare", "negative", "change_img", "detect", "compare", "negative"]:
        rt.fire(e)
    assert rt.enabled() == {"stop"}  # no third image
    rt.fire("stop")
    assert rt.is_marked() and rt.state == scene.MISSING


def test_plan_and_replan_after_uncontrollable_event() -> None:
    rt = SupervisorRuntime(scene.object_supervisor(3))
    assert rt.plan() == ["stop"]  # giving up is the shortest way to a marker state
    success = rt.plan(to=[scene.MERGED])
    assert success == [
        "retrieve_img",
        "detect",
        "compare",
        "affirmative",
        "segment",
        "save",
        "retrieve_img",
        "resize",
        "merge",
    ]
    for e in success[:3]:
        rt.fire(e)
    rt.fire("negative")  # the detector said no: the plan starts over from the new state
    assert rt.plan(to=[scene.MERGED])[:3] == ["change_img", "detect", "compare"]
    assert rt.next_controllable(to=[scene.MERGED]) == "change_img"
    assert rt.distance() == 1


def test_manipulation_replans_after_exception() -> None:
    rt = SupervisorRuntime(manipulation.supervisor())
    goal = ["reached|grasped"]
    assert rt.plan(to=goal) == ["move", "reach", "close", "touched", "object_in"]
    for e in ["move", "reach", "close"]:
        rt.fire(e)
    assert rt.plan(to=goal) == ["touched", "object_in"]
    rt.fire(manipulation.exception_event("stationary", "open"))  # the block was moved away
    assert rt.state == "stationary|open"
    assert rt.plan(to=goal) == ["move", "reach", "close", "touched", "object_in"]


def test_lyapunov_and_unreachable_plan() -> None:
    g = Automaton.from_transitions(
        "G",
        {"a": True, "b": True},
        ["0", "1", "2", "3"],
        "0",
        ["2"],
        [("0", "a", "1"), ("1", "a", "2"), ("0", "b", "3")],
    )
    assert lyapunov(g).tolist() == [2, 1, 0, -1]
    rt = SupervisorRuntime(g)
    rt.fire("b")
    assert rt.distance() is None
    with pytest.raises(DESError, match="no target state is reachable from state '3'"):
        rt.plan()


def test_empty_supervisor_cannot_run() -> None:
    with pytest.raises(DESError, match="empty"):
        SupervisorRuntime(Automaton.empty("S"))
