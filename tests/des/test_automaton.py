from __future__ import annotations

import json

import numpy as np
import pytest

from app.des import Automaton, DESError
from app.errors import SketchbotInputError


def small() -> Automaton:
    return Automaton.from_transitions(
        "G",
        {"a": True, "u": False},
        ["x", "y", "z"],
        "x",
        ["z"],
        [("x", "a", "y"), ("y", "u", "z"), ("z", "a", "x")],
    )


def test_arrays_and_lookups() -> None:
    g = small()
    assert (g.n_states, g.n_events, g.n_transitions) == (3, 2, 3)
    assert g.controllable.tolist() == [True, False]
    assert g.delta(0, "a") == 1 and g.delta(0, "u") is None
    assert g.out_ptr.tolist() == [0, 1, 2, 3]
    ptr, order = g.in_csr()
    assert ptr.tolist() == [0, 1, 2, 3]
    assert g.delta_many(np.array([0, 1, 2]), 0).tolist() == [1, -1, 0]
    assert g.controllable_events == {"a"} and g.uncontrollable_events == {"u"}


def test_json_round_trip() -> None:
    g = small()
    data = g.to_json()
    assert data["initial"] == "x" and data["marked"] == ["z"]
    assert data["events"] == [{"name": "a", "controllable": True}, {"name": "u", "controllable": False}]
    h = Automaton.from_json(json.dumps(data))
    assert h.to_json() == data


def test_empty_supervisor_json() -> None:
    e = Automaton.empty("S", ["a"], [True])
    assert e.to_json() == {
        "name": "S",
        "events": [{"name": "a", "controllable": True}],
        "states": [],
        "initial": None,
        "marked": [],
        "transitions": [],
    }
    back = Automaton.from_json(e.to_json())
    assert back.n_states == 0 and back.initial is None


def test_nondeterminism_names_state_and_event() -> None:
    with pytest.raises(DESError, match=r"nondeterministic: state 'x' has two transitions on event 'a'"):
        Automaton.from_transitions("G", {"a": True}, ["x", "y"], "x", [], [("x", "a", "x"), ("x", "a", "y")])


def test_duplicate_identical_transition_is_merged() -> None:
    g = Automaton.from_transitions("G", {"a": True}, ["x"], "x", [], [("x", "a", "x"), ("x", "a", "x")])
    assert g.n_transitions == 1


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (
            {"name": "G", "events": [], "states": ["x"], "initial": "q", "marked": [], "transitions": []},
            "unknown state 'q'",
        ),
        (
            {
                "name": "G",
                "events": [],
                "states": ["x"],
                "initial": "x",
                "marked": [],
                "transitions": [["x", "e", "x"]],
            },
            "unknown event 'e'",
        ),
        (
            {
                "name": "G",
                "events": [{"name": "e", "controllable": True}, {"name": "e", "controllable": False}],
                "states": ["x"],
                "initial": "x",
                "marked": [],
                "transitions": [],
            },
            "event 'e' is declared both controllable and uncontrollable",
        ),
        ({"name": "G", "events": [], "states": ["x", "x"], "initial": "x", "marked": [], "transitions": []}, "twice"),
        ({"name": "G", "events": [], "states": ["x"], "initial": None, "marked": [], "transitions": []}, "initial"),
        ({"name": "G", "events": [], "states": ["x"], "initial": "x", "marked": ["y"], "transitions": []}, "'y'"),
    ],
)
def test_invalid_json_models(data: dict, message: str) -> None:
    with pytest.raises(DESError, match=message) as info:
        Automaton.from_json(data)
    assert isinstance(info.value, SketchbotInputError)
    assert "\n" not in info.value.detail


def test_malformed_json_text() -> None:
    with pytest.raises(DESError, match="malformed DES JSON"):
        Automaton.from_json("{not json")


def test_subautomaton_keeps_names() -> None:
    g = small()
    h = g.subautomaton(np.array([True, True, False]))
    assert list(h.states) == ["x", "y"] and h.n_transitions == 1


def test_writers_disambiguate_colliding_composed_names() -> None:
    from app.des import parallel

    a = Automaton.from_transitions("A", {"x": True, "y": True}, ["p|q", "p"], "p|q", [], [("p|q", "x", "p")])
    b = Automaton.from_transitions("B", {"y": True, "z": True}, ["r", "q|r"], "r", [], [("r", "z", "q|r")])
    g = parallel([a, b])  # "p|q"+"r" and "p"+"q|r" both read "p|q|r"
    assert len(set(g.states)) < g.n_states
    data = g.to_json()
    assert len(set(data["states"])) == g.n_states
    assert Automaton.from_json(data).n_states == g.n_states
