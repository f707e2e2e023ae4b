from __future__ import annotations

import pytest

from app.des import (
    DESError,
    check_nonblocking,
    is_controllable,
    is_nonblocking,
    language_equal,
    parallel,
    supcon,
    trim,
)
from app.des.models import manipulation, scene


def test_scene_event_set_is_table_4_1() -> None:
    assert len(scene.GREEK) == 14
    uncontrollable = {e for e, c in scene.EVENTS.items() if not c}
    assert uncontrollable == {scene.AFFIRMATIVE, scene.NEGATIVE}


def test_scene_plant_counts() -> None:
    comps = scene.scene_plant_components()
    assert [(g.n_states, g.n_transitions) for g in comps] == [
        (2, 8),
        (3, 4),
        (2, 2),
        (1, 1),
        (1, 1),
        (1, 2),
        (1, 1),
        (1, 2),
    ]
    g = scene.scene_plant()
    assert (g.n_states, g.n_transitions, g.n_events) == (12, 139, 16)


@pytest.mark.parametrize(
    ("build", "counts"),
    [
        (lambda: scene.retrieval_supervisor(3), (17, 21)),
        (lambda: scene.retrieval_supervisor(1), (9, 9)),
        (scene.synthesis_supervisor, (4, 3)),
        (lambda: scene.object_supervisor(3), (20, 24)),
        (scene.tuning_supervisor, (7, 18)),
    ],
)
def test_scene_supervisors_are_controllable_nonblocking_and_supremal(build, counts) -> None:  # noqa: ANN001
    s = build()
    assert (s.n_states, s.n_transitions) == counts
    g = scene.scene_plant()
    assert is_controllable(g, s).controllable
    loop = parallel([g, s])
    assert is_nonblocking(loop)
    # nothing to remove: SupCon(G, S) is the closed loop itself
    assert language_equal(supcon(g, s), trim(loop))


def test_retrieval_supervisor_formula() -> None:
    s = scene.retrieval_supervisor(2)
    n = 4 * 2 + 5
    assert s.n_states == n and s.n_transitions == 6 * 2 + 3
    with pytest.raises(DESError, match="max_attempts"):
        scene.retrieval_supervisor(0)


def test_partial_plant_language() -> None:
    gp = scene.partial_plant()
    assert (gp.n_states, gp.n_transitions) == (8, 10)
    # coaccessible in the textbook sense, yet its livelock is caught by the stability check (test_stability)
    assert check_nonblocking(gp).nonblocking
    # a negative verdict cannot be prevented: a spec that forbids it is not controllable in G_p
    from app.des import Automaton

    no_neg = Automaton.from_transitions(
        "K",
        {e: scene.EVENTS[e] for e in gp.events},
        list(gp.states),
        "q0",
        ["q7"],
        [
            (gp.state_name(a), gp.events[e], gp.state_name(b))
            for a, e, b in zip(gp.src, gp.ev, gp.dst, strict=True)
            if gp.events[e] != scene.NEGATIVE
        ],
    )
    r = is_controllable(gp, no_neg)
    assert not r.controllable and r.event == scene.NEGATIVE and r.plant_state == "q3"


def test_manipulation_counts_and_properties() -> None:
    assert (manipulation.arm().n_states, manipulation.arm().n_transitions) == (3, 3)
    assert (manipulation.gripper().n_states, manipulation.gripper().n_transitions) == (6, 11)
    r = manipulation.robot()
    assert (r.n_states, r.n_transitions) == (18, 51)
    p = manipulation.robot_with_exceptions()
    assert (p.n_states, p.n_transitions) == (18, 357)
    s = manipulation.supervisor()
    assert (s.n_states, s.n_transitions) == (18, 339)
    assert is_controllable(p, s).controllable and is_nonblocking(s)
    # the supervisor forbids what the specs say
    q = s.state_id("moving|open")
    assert s.delta(q, "close") is None and p.delta(p.state_id("moving|open"), "close") is not None
    q = s.state_id("reached|closing")
    assert s.delta(q, "move") is None and s.delta(q, "open") is None


def test_slip_supervisor_answers_a_slip_with_a_regrasp_and_stays_controllable_and_nonblocking() -> None:
    g = manipulation.gripper_with_slip()
    assert (g.n_states, g.n_transitions) == (7, 14)
    assert not g.controllable[g.event_id("slip")] and g.controllable[g.event_id("regrasp")]
    p = manipulation.robot_with_exceptions(slip=True)
    assert p.n_states == 21
    s = manipulation.slip_supervisor()
    assert s.n_states == 21
    assert is_controllable(p, s).controllable and is_nonblocking(s)
    for arm_state in manipulation.ARM_STATES:
        # a slip can come whenever the gripper holds something, moving or not: it stays enabled
        assert s.delta(s.state_id(f"{arm_state}|grasped"), "slip") == s.state_id(f"{arm_state}|slipping")
        q = s.state_id(f"{arm_state}|slipping")
        assert s.delta(q, "regrasp") == s.state_id(f"{arm_state}|grasped")
        assert s.delta(q, "move") is None  # specification 3: the slip is answered first
        if arm_state != "moving":  # (the plant could)
            assert p.delta(p.state_id(f"{arm_state}|slipping"), "move") is not None
    # regrasp is no open/close command: it may come while the arm moves, opening may not
    assert s.delta(s.state_id("moving|slipping"), "open") is None
    # the original supervisor is untouched
    assert manipulation.supervisor().n_states == 18 and "slip" not in manipulation.supervisor().events
