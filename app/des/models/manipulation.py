"""Chapter 2's manipulation models (section 2.4.2, Fig. 2.3, Table 2.1): arm, gripper, exceptions, specs 1-2.

The dissertation's figures are not available to us, so the components are our reading of the text:

- G_arm (Fig. 2.3a): ``stationary -move-> moving -reach-> reached``, ``reached -move-> moving``.
  3 states, 3 transitions.
- G_gripper (Fig. 2.3b): ``open -close-> closing``, ``closing -touched-> touched -object_in-> grasped``,
  ``closing/touched -fully_closed-> closed``, ``grasped/closed -open-> opening -fully_open-> open``; the
  physical gripper also accepts a reversing command while in transit (``closing/touched -open->
  opening``, ``opening -close-> closing``). 6 states, 11 transitions.
- G_robot = G_arm ∥ G_gripper: 18 states, 51 transitions (the dissertation's 18 states match).
- G'_robot: the uncontrollable ``exception`` attached to every ordered pair of distinct states (the
  environment can throw the task into any configuration). A deterministic automaton needs one label
  per target, so the exception is parameterised by the state it leads to: ``exception:<arm>/<gripper>``
  (18 events). 18 states, 51 + 18·17 = 357 transitions (the dissertation reports 561; its exact
  attachment rule is not given).

Specifications (as automata over G'_robot's state space: the plant with the forbidden controllable
transitions removed):

1. The gripper's open/close status changes only by completion or environment events: no gripper
   command while the gripper is in transit (``closing``, ``touched``, ``opening``).
2. Arm and gripper move asynchronously: no gripper command while the arm is ``moving`` and no
   ``move`` while the gripper is in transit.

Marker states: the rest configurations (arm ``stationary`` or ``reached``; gripper ``open``,
``grasped`` or ``closed``), 6 states. The synthesised supervisor SupCon(G'_robot, spec1 ∥ spec2) has
18 states and 339 transitions (the 306 exceptions must all stay enabled, so every state remains
reachable; the dissertation's 15 states / 27 transitions come from a sparser exception model). It is
controllable, nonblocking and, with the exceptions as disturbances, converges (check_stability).

Slip (chapter 5, issue 15): :func:`slip_supervisor` extends the gripper with the tactile pads' verdict. A slip is
uncontrollable (``grasped -slip-> slipping``); the controller's answer is a controllable ``regrasp`` (a higher grip
force: ``slipping -regrasp-> grasped``), or letting go (``slipping -open-> opening``). Specification 3: a slip is
answered first: in ``slipping`` no ``move`` (an arm already moving goes on; the slip does not stop it). ``regrasp``
changes the grip force, not the gripper's open/close status, so specifications 1 and 2 do not restrict it (it may
come while the arm moves). G'_robot with slip: 21 states; the supervisor stays controllable and nonblocking
(tests/des/test_models.py), and :func:`supervisor` is unchanged.
"""

from __future__ import annotations

from app.des.automaton import Automaton
from app.des.ops import parallel, supcon

__all__ = [
    "ARM_STATES",
    "EVENTS",
    "GRIPPER_STATES",
    "arm",
    "exception_event",
    "gripper",
    "robot",
    "robot_with_exceptions",
    "slip_supervisor",
    "spec_asynchronous",
    "spec_gripper_status",
    "spec_slip_first",
    "supervisor",
]

#: Table 2.1: event -> controllable.
EVENTS: dict[str, bool] = {
    "move": True,
    "reach": False,
    "open": True,
    "close": True,
    "touched": False,
    "object_in": False,
    "fully_closed": False,
    "fully_open": False,
}
#: Chapter 5's addition: the pads' slip verdict and the controller's answer to it.
SLIP_EVENTS: dict[str, bool] = {"slip": False, "regrasp": True}
ARM_STATES = ("stationary", "moving", "reached")
GRIPPER_STATES = ("open", "closing", "touched", "grasped", "closed", "opening")
_GRIPPER_TRANSIT = {"closing", "touched", "opening"}
_GRIPPER_COMMANDS = {"open", "close"}


def _ev(names: list[str]) -> dict[str, bool]:
    return {n: {**EVENTS, **SLIP_EVENTS}[n] for n in names}


def arm() -> Automaton:
    """G_arm: 3 states, 3 transitions, marked {stationary, reached}."""
    return Automaton.from_transitions(
        "G_arm",
        _ev(["move", "reach"]),
        list(ARM_STATES),
        "stationary",
        ["stationary", "reached"],
        [("stationary", "move", "moving"), ("moving", "reach", "reached"), ("reached", "move", "moving")],
    )


def gripper() -> Automaton:
    """G_gripper: 6 states, 11 transitions, marked {open, grasped, closed}."""
    tr = [
        ("open", "close", "closing"),
        ("closing", "touched", "touched"),
        ("touched", "object_in", "grasped"),
        ("closing", "fully_closed", "closed"),
        ("touched", "fully_closed", "closed"),
        ("grasped", "open", "opening"),
        ("closed", "open", "opening"),
        ("opening", "fully_open", "open"),
        ("closing", "open", "opening"),
        ("touched", "open", "opening"),
        ("opening", "close", "closing"),
    ]
    return Automaton.from_transitions(
        "G_gripper",
        _ev(["open", "close", "touched", "object_in", "fully_closed", "fully_open"]),
        list(GRIPPER_STATES),
        "open",
        ["open", "grasped", "closed"],
        tr,
    )


def gripper_with_slip() -> Automaton:
    """G_gripper plus ``grasped -slip-> slipping``, ``slipping -regrasp-> grasped``, ``slipping -open-> opening``
    (and the object may still drop from ``slipping``: an exception). 7 states, 14 transitions."""
    g = gripper()
    names = list(g.states)
    arcs = zip(g.src.tolist(), g.ev.tolist(), g.dst.tolist(), strict=True)
    tr = [(names[a], g.events[e], names[b]) for a, e, b in arcs]
    tr += [("grasped", "slip", "slipping"), ("slipping", "regrasp", "grasped"), ("slipping", "open", "opening")]
    events = _ev(["open", "close", "touched", "object_in", "fully_closed", "fully_open", "slip", "regrasp"])
    return Automaton.from_transitions("G_gripper_slip", events, [*names, "slipping"], "open", g.marked_states, tr)


def robot(*, slip: bool = False) -> Automaton:
    """G_robot = G_arm ∥ G_gripper (shuffle: no shared events): 18 states, 51 transitions; with ``slip`` the
    gripper of :func:`gripper_with_slip`: 21 states."""
    if slip:
        return parallel([arm(), gripper_with_slip()], name="G_robot_slip")
    return parallel([arm(), gripper()], name="G_robot")


def exception_event(arm_state: str, gripper_state: str) -> str:
    """The uncontrollable exception that throws the robot into ``arm_state|gripper_state``."""
    return f"exception:{arm_state}/{gripper_state}"


def robot_with_exceptions(*, slip: bool = False) -> Automaton:
    """G'_robot: G_robot plus ``exception:<a>/<g>`` from every other state. 18 states, 357 transitions (with
    ``slip``: 21 states)."""
    g = robot(slip=slip)
    names = list(g.states)
    events = {e: bool(c) for e, c in zip(g.events, g.controllable, strict=True)}
    tr = [
        (names[a], g.events[e], names[b]) for a, e, b in zip(g.src.tolist(), g.ev.tolist(), g.dst.tolist(), strict=True)
    ]
    for target in names:
        a, gr = target.split("|")
        ex = exception_event(a, gr)
        events[ex] = False
        tr += [(q, ex, target) for q in names if q != target]
    return Automaton.from_transitions("G'_robot", events, names, names[g.initial or 0], g.marked_states, tr)


def _restrict(plant: Automaton, name: str, forbidden) -> Automaton:  # noqa: ANN001 - predicate
    names = list(plant.states)
    events = {e: bool(c) for e, c in zip(plant.events, plant.controllable, strict=True)}
    tr = []
    for a, e, b in zip(plant.src.tolist(), plant.ev.tolist(), plant.dst.tolist(), strict=True):
        arm_s, grip_s = names[a].split("|")
        if not forbidden(arm_s, grip_s, plant.events[e]):
            tr.append((names[a], plant.events[e], names[b]))
    return Automaton.from_transitions(name, events, names, names[plant.initial or 0], plant.marked_states, tr)


def spec_gripper_status(plant: Automaton | None = None) -> Automaton:
    """Specification 1: no gripper command (open/close) while the gripper is in transit."""
    plant = plant or robot_with_exceptions()
    return _restrict(plant, "spec1_gripper_status", lambda a, g, e: e in _GRIPPER_COMMANDS and g in _GRIPPER_TRANSIT)


def spec_asynchronous(plant: Automaton | None = None) -> Automaton:
    """Specification 2: no gripper command while the arm moves, no move while the gripper is in transit."""
    plant = plant or robot_with_exceptions()
    return _restrict(
        plant,
        "spec2_asynchronous",
        lambda a, g, e: (e in _GRIPPER_COMMANDS and a == "moving") or (e == "move" and g in _GRIPPER_TRANSIT),
    )


def spec_slip_first(plant: Automaton) -> Automaton:
    """Specification 3: no ``move`` while the gripper is slipping (the slip is answered first)."""
    return _restrict(plant, "spec3_slip_first", lambda a, g, e: e == "move" and g == "slipping")


def slip_supervisor() -> Automaton:
    """SupCon(G'_robot with slip, spec1 ∥ spec2 ∥ spec3): the supervisor of the tactile workcell (21 states)."""
    plant = robot_with_exceptions(slip=True)
    spec = parallel(
        [spec_gripper_status(plant), spec_asynchronous(plant), spec_slip_first(plant)], name="spec1||spec2||spec3"
    )
    sup = supcon(plant, spec, name="S_robot_slip")
    return sup.with_state_names(["|".join(n.split("|")[:2]) for n in sup.states])


def supervisor() -> Automaton:
    """SupCon(G'_robot, spec1 ∥ spec2): the discrete controller of Fig. 2.5 (our model: 18 states, 339 transitions)."""
    plant = robot_with_exceptions()
    spec = parallel([spec_gripper_status(plant), spec_asynchronous(plant)], name="spec1||spec2")
    sup = supcon(plant, spec, name="S_robot")
    # states are plant|spec1|spec2 triples over the same configuration: keep the plant's "arm|gripper" name
    return sup.with_state_names(["|".join(n.split("|")[:2]) for n in sup.states])
