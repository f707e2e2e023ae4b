"""The DRM task planner (section 2.4.3): goal states -> an ordered sequence of ``operation(object, state)`` events.

Each object named in the goal is a subtask. The planner

1. builds ``DRM_goal`` from the goal states (eq. 2.3: on / under = +-2, in / around = +-3, closed by the symmetry
   and transitivity rules of eq. 2.5-2.6, :func:`app.des.drm.task_drm`) and ``DRM_temp`` from the perceived
   states the same way;
2. orders the subtasks by ``f(DRM_error)``, ``DRM_error = DRM_goal - DRM_temp`` (eq. 2.7-2.8), ascending, ties by
   the object index the vision system assigned (the order of :attr:`VisionGraph.objects`), as the castle of
   section 2.5.2.2 numbers W1..W5;
3. emits for each subtask whose goal states do not hold yet ``place(x, state)`` (the controller's pick + place_on)
   or ``pick(x, In(x,gripper) ∧ At(x,gripper))``.

When objects start stacked the plan has two phases (section 2.5.2.2: "phase I is to remove the overlaps and phase II
is to generate task plan and implement the job"). Phase I puts on free table places, top first, every object that
rests on something while its goal does not hold (and all above it), everything above an object that must move, and
everything on a goal support that the goal does not put there. After phase I each object still to move stands clear
on the table; stacks that already agree with the goal stay. Phase II is the ordered plan above. For objects that
stand clear on the table, f orders supports before what they carry: if B goes directly on A, every element of B's
DRM_goal row is at least A's (B inherits A's supports by transitivity, and whatever is above B is above A) and
``[DRM_goal]_BA = 2 > [DRM_goal]_AB = -2``, so ``f_B > f_A``; :func:`plan_task` checks it all the same.

The monitor (eq. 2.9): ``V(k) = ||DRM_goal - DRM_temp||^2`` after every subtask, from perception. In phase II each
operation only moves DRM_temp elements to their goal values, so V falls at every step and ``Delta V > 0`` means an
abrupt event: stop and replan (:class:`TaskMonitor`). Phase I may raise V on purpose (taking a correctly stacked
block off an object that must move), so there the monitor compares V with the value the plan predicts. V sees only
what the DRM holds (on / in between the goal's objects): a pick or a "next to" goal has V = 0 throughout, and its
completion is the controller's target state. Replanning is calling :func:`plan_task` again with the perceived state:
the plan is a function of goal and state only.

What the planner expects from perception and gives the controller: an object resting on the table is reported as
``On(x, table)`` (``table`` being the id of the vision graph's object of shape ``table``), on another object as
``On(x, y)`` (``Under(y, x)`` is read the same); a ``place`` whose state has several ``On`` facts
(``place(W1, On(W1,W2) ∧ On(W1,W3))``, the castle's bridge) rests the object on all those supports at once; a
phase-I ``place(x, On(x,table))`` puts it on any free table place.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from app.des.drm import DRMConflict, DRMMonitor, MonitorStep, drm_error, f_drm, initial_drm, lyapunov, task_drm
from app.errors import SketchbotError, SketchbotInputError
from app.workcell.commands import FIXED_SHAPES
from app.workcell.grounding import canonical
from app.workcell.model import GRIPPER, Fact, VisionGraph

#: Canonical stacking predicates (grounding.canonical turns Under / Around into these) and their eq. 2.3 names.
_DRM_RELATIONS = {"On": "on", "In": "in"}
TABLE = "table"


@dataclass(frozen=True)
class Operation:
    """An output event of the task planner, ``operation(object, state)``: move ``object`` until ``state`` (one or
    more Table 2.2 states with ``object`` first) holds. ``phase`` is 1 for unstacking, 2 for building."""

    name: str  # "place" | "pick"
    object: str
    state: tuple[Fact, ...]
    phase: int = 2

    def __str__(self) -> str:
        return f"{self.name}({self.object}, {' ∧ '.join(str(f) for f in self.state)})"


@dataclass(frozen=True)
class TaskPlan:
    """A plan from one perceived state. ``objects`` are the DRM's rows (the goal's movable objects, in vision
    order); ``order`` the subtasks by f(DRM_error) ascending (at the start of phase II); ``expected_v`` is V(k)
    before the first operation and after each one, as the symbolic execution predicts."""

    objects: tuple[str, ...]
    goal: tuple[Fact, ...]
    drm_goal: np.ndarray
    drm_temp: np.ndarray
    drm_error: np.ndarray
    f: np.ndarray
    order: tuple[str, ...]
    phase_one: tuple[Operation, ...]
    phase_two: tuple[Operation, ...]
    expected_v: tuple[float, ...]
    expected_facts: tuple[frozenset[Fact], ...] = field(repr=False, default=())

    @property
    def operations(self) -> tuple[Operation, ...]:
        return self.phase_one + self.phase_two


class PlanningError(SketchbotError):
    """A perceived state the planner cannot read (a stack in a circle): perception's fault, not the user's."""

    title = "Planning error"


# ------------------------------------------------------------------------------------------------ the DRMs


def task_objects(goal: Iterable[Fact], order: Sequence[str], fixed: Collection[str]) -> tuple[str, ...]:
    """The DRM's rows: movable objects the goal names, in ``order`` (the vision system's object index)."""
    named = {a for f in goal for a in f.args} - set(fixed) - {GRIPPER}
    missing = named - set(order)
    if missing:
        raise SketchbotInputError(f"the goal names objects the camera does not see: {', '.join(sorted(missing))}")
    return tuple(o for o in order if o in named)


def drm_of(objects: Sequence[str], facts: Iterable[Fact]) -> np.ndarray:
    """The DRM of ``facts`` over ``objects`` (eq. 2.3 values, closed by eq. 2.5-2.6); ``DRMConflict`` when the
    facts contradict each other. Relations with anything else (the table, the gripper) are not elements."""
    index = {o: k for k, o in enumerate(objects)}
    states = []
    for f in {canonical(f) for f in facts}:
        if f.predicate in _DRM_RELATIONS and f.args[0] in index and f.args[1] in index:
            states.append((_DRM_RELATIONS[f.predicate], index[f.args[0]], index[f.args[1]]))
    return task_drm(len(objects), sorted(states)) if objects else initial_drm(0)


def drm_goal(objects: Sequence[str], goal: Iterable[Fact]) -> np.ndarray:
    """DRM_goal (section 2.4.3); a contradictory goal is an input error."""
    try:
        return drm_of(objects, goal)
    except DRMConflict as err:
        raise SketchbotInputError(
            f"contradictory goal: {objects[err.i]} and {objects[err.j]} cannot be both ways round"
        ) from None


def drm_temp(objects: Sequence[str], facts: Iterable[Fact]) -> np.ndarray:
    """DRM_temp from the perceived states; a contradictory perception is a :class:`PlanningError`."""
    try:
        return drm_of(objects, facts)
    except DRMConflict as err:
        raise PlanningError(
            f"perceived states contradict each other about {objects[err.i]} and {objects[err.j]}"
        ) from None


# ------------------------------------------------------------------------------- symbolic execution


def _support_facts(facts: Iterable[Fact], obj: str) -> list[Fact]:
    """What ``obj`` stands on or in (the gripper holding it is no support to unstack it from)."""
    return [f for f in facts if f.predicate in ("On", "In") and f.args[0] == obj and f.args[1] != GRIPPER]


def _on_top(facts: Iterable[Fact], obj: str) -> list[str]:
    return [f.args[0] for f in facts if f.predicate in ("On", "In") and f.args[1] == obj]


def apply_operation(facts: Iterable[Fact], op: Operation) -> frozenset[Fact]:
    """The operation's postcondition applied to the (canonical) facts: the object leaves where it was (its
    supports, neighbours and the gripper) and ``op.state`` holds; after a place the gripper is empty (Idle).
    Raises ValueError when the precondition fails: something rests on the object, or a pick finds the gripper
    holding another one."""
    now = {canonical(f) for f in facts}
    above = _on_top(now, op.object)
    if above:
        raise ValueError(f"{op} needs {op.object} clear, but {', '.join(sorted(above))} rests on it")
    x = op.object
    now = {f for f in now if not (x in f.args and f.predicate in ("On", "In", "Adjacent", "At", "InAir"))}
    now.discard(Fact("Idle"))
    if op.name == "pick":
        held = [f.args[0] for f in now if f.predicate == "In" and f.args[1] == GRIPPER]
        if held:
            raise ValueError(f"{op} needs the gripper empty, but it holds {', '.join(sorted(held))}")
        now = {f for f in now if not (f.args[1:] == (GRIPPER,) and f.predicate == "At")}
        now.update(canonical(f) for f in op.state)
    else:
        now.update(canonical(f) for f in op.state)
        if not any(f.args[1:] == (GRIPPER,) for f in now if f.predicate == "In"):
            now.add(Fact("Idle"))
    return frozenset(now)


def _height(facts: Collection[Fact], obj: str, seen: frozenset[str] = frozenset()) -> int:
    """How many objects an object rests on, down to the table (for taking stacks apart top first)."""
    below = [f.args[1] for f in _support_facts(facts, obj)]
    if obj in seen:
        raise PlanningError(f"perceived stack runs in a circle through {obj}")
    return 1 + max((_height(facts, b, seen | {obj}) for b in below), default=-1)


def _above(facts: Collection[Fact], obj: str) -> set[str]:
    """Everything resting, directly or not, on ``obj``."""
    out: set[str] = set()
    todo = [obj]
    while todo:
        for z in _on_top(facts, todo.pop()):
            if z not in out:
                out.add(z)
                todo.append(z)
    return out


def goal_form(fact: Fact) -> Fact:
    """A goal state with the object that moves first: ``Under(a,b)`` -> ``On(b,a)``, ``Around(a,b)`` ->
    ``In(b,a)``; ``Adjacent(x,y)`` keeps its order (the command moves ``x`` next to ``y``)."""
    return fact if fact.predicate == "Adjacent" else canonical(fact)


def _targets(goal: Sequence[Fact], obj: str) -> tuple[Fact, ...]:
    """The goal states that move ``obj`` (it is their first argument)."""
    return tuple(f for f in goal if f.args and f.args[0] == obj)


def _held_up(fact: Fact) -> bool:
    """A goal state only a pick makes: ``In(x,gripper)``, ``At(x,gripper)``, or ``InAir(x)`` (nothing but the
    gripper holds a workpiece up; a taught "pick up" ends in it)."""
    return fact.args[1:] == (GRIPPER,) or fact.predicate == "InAir"


def _operation(goal: Sequence[Fact], obj: str, phase: int = 2) -> Operation:
    state = _targets(goal, obj)
    name = "pick" if any(_held_up(f) for f in state) else "place"
    return Operation(name, obj, state, phase)


def _holds(facts: Collection[Fact], states: Iterable[Fact]) -> bool:
    return all(canonical(s) in facts for s in states)


# ------------------------------------------------------------------------------------------------ planning


def plan_task(goal: Sequence[Fact], vision: VisionGraph) -> TaskPlan:
    """Plan ``goal`` (grounded Table 2.2 states) from the perceived ``vision`` (module docstring)."""
    tables = [o.id for o in vision.objects.values() if o.attributes.shape == "table"]
    table = tables[0] if tables else TABLE
    fixed = {o.id for o in vision.objects.values() if o.attributes.shape in FIXED_SHAPES} | {table}
    goal = tuple(dict.fromkeys(goal_form(g) for g in goal))
    objects = task_objects(goal, list(vision.objects), fixed)
    facts = frozenset(canonical(f) for f in vision.facts)
    g = drm_goal(objects, goal)
    movers = [o for o in objects if _targets(goal, o) and not _holds(facts, _targets(goal, o))]

    # phase I: clear what must move and the supports the goal builds on; top first
    unstack: set[str] = set()
    for m in movers:
        unstack |= _above(facts, m)
        picked = any(_held_up(f) for f in _targets(goal, m))  # a pick takes it from where it is
        if not picked and any(f.args[1] not in fixed for f in _support_facts(facts, m)):
            unstack.add(m)
    supports = {f.args[1] for f in goal if f.predicate in ("On", "In") and f.args[1] not in fixed}
    for s in supports:
        for z in _on_top(facts, s):
            if Fact("On", (z, s)) not in goal and Fact("In", (z, s)) not in goal:
                unstack |= {z} | _above(facts, z)
    for u in list(unstack):
        unstack |= _above(facts, u)
    # an object in the gripper that the goal does not want held is put down first, unless the goal moves it
    # anyway (it goes straight to its place: "pick it up", then "put it in the red tray")
    wanted = {f.args[0] for f in goal if f.predicate == "In" and f.args[1] == GRIPPER}
    held = {f.args[0] for f in facts if f.predicate == "In" and f.args[1] == GRIPPER} - wanted - set(movers)
    if movers or unstack:
        unstack |= held
    heights = {u: _height(facts, u) for u in unstack}
    phase_one = tuple(
        Operation("place", u, (Fact("On", (u, table)),), 1)
        for u in sorted(unstack, key=lambda u: (-heights[u], list(vision.objects).index(u)))
    )
    states = [facts]
    for op in phase_one:
        states.append(apply_operation(states[-1], op))

    # phase II: the seed's plan, from the state phase I leaves
    t = drm_temp(objects, states[-1])
    error = drm_error(g, t)
    f = f_drm(error)
    order = tuple(objects[i] for i in np.argsort(f, kind="stable"))
    phase_two: list[Operation] = []
    for obj in order:
        targets = _targets(goal, obj)
        if not targets or _holds(states[-1], targets):
            continue
        for s in targets:
            if len(s.args) < 2:
                continue
            carrier = s.args[1]
            if carrier in objects and _targets(goal, carrier) and not _holds(states[-1], _targets(goal, carrier)):
                raise AssertionError(f"f(DRM_error) ordered {obj} before its support {carrier}")  # see docstring
        op = _operation(goal, obj)
        phase_two.append(op)
        states.append(apply_operation(states[-1], op))
    v = tuple(lyapunov(g, drm_temp(objects, s)) for s in states)
    return TaskPlan(objects, goal, g, t, error, f, order, phase_one, tuple(phase_two), v, tuple(states))


@dataclass
class TaskMonitor:
    """V(k) after every subtask (eq. 2.9), from perception, with the seed's replanning rule.

    ``observe(facts)`` after operation k (k = 0: before the first) returns the :class:`MonitorStep` of the
    underlying :class:`~app.des.drm.DRMMonitor`; its ``replan`` is ``Delta V > 0`` during phase II, and during phase I
    "V differs from the plan's prediction" (phase I may raise V on purpose).
    """

    plan: TaskPlan
    drm: DRMMonitor = field(init=False)

    def __post_init__(self) -> None:
        self.drm = DRMMonitor(self.plan.drm_goal)

    def observe(self, facts: Iterable[Fact]) -> MonitorStep:
        step = self.drm.observe(drm_temp(self.plan.objects, facts))
        k = step.k
        if 0 < k <= len(self.plan.phase_one):
            expected = self.plan.expected_v[k]
            return MonitorStep(step.k, step.v, step.delta_v, replan=abs(step.v - expected) > 1e-9)
        return step

    @property
    def done(self) -> bool:
        return self.drm.done


__all__ = [
    "Operation",
    "PlanningError",
    "TaskMonitor",
    "TaskPlan",
    "apply_operation",
    "drm_goal",
    "drm_of",
    "drm_temp",
    "plan_task",
    "task_objects",
]
