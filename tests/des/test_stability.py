from __future__ import annotations

from app.des import Automaton, check_stability, parallel
from app.des.models import manipulation, scene


def test_partial_plant_livelock_is_detected() -> None:
    r = check_stability(scene.partial_plant())
    assert not r.converges
    assert r.cycle == ["q3", "q4"]  # the (θκ)* loop whose only exit, affirmative, is uncontrollable
    assert r.infinite_v == []


def test_retrieval_supervisor_converges() -> None:
    for n in (1, 3, 5):
        r = check_stability(parallel([scene.scene_plant(), scene.retrieval_supervisor(n)]))
        assert r.converges and not r.infinite_v and bool(r)


def test_manipulation_supervisor_converges_once_exceptions_stop() -> None:
    s = manipulation.supervisor()
    assert check_stability(s)
    # if exceptions may go on occurring for ever, they can keep the robot away from Qm
    r = check_stability(s, disturbances=[])
    assert not r.converges and len(r.cycle) >= 2
    assert all(not s.marked[s.state_id(q)] for q in r.cycle)


def test_stuck_state_and_infinite_v() -> None:
    g = Automaton.from_transitions(
        "G",
        {"go": True, "fail": False, "exception": False},
        ["0", "1", "2", "3"],
        "0",
        ["1"],
        [("0", "go", "1"), ("0", "fail", "2"), ("1", "exception", "3"), ("3", "go", "3")],
    )
    r = check_stability(g)
    assert not r.converges
    assert set(r.infinite_v) == {"2", "3"}
    assert set(r.stuck) == {"2", "3"}  # 2 has no move; 3's self-loop does not decrease V
