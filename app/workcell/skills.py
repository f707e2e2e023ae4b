"""Skills as the change of state they cause (dissertation chapter 3): learning one from a lesson, and turning it
into a goal state set for the chapter 2 controller in a new setup.

A :class:`Skill` is ``(precondition, action, postcondition)``: conjunctions of Table 2.2 states over object
variables. A skill that works on several workpieces alike ("sort the beer bottles by colour") is one *subtask*
repeated, ``∧ᵢ (initial_statusᵢ) → ∧ᵢ (final_statusᵢ)``, with ``n`` found in the world when it runs; the variables
of a subtask carry the kind of object they stand for (its shape) and a *pairing rule* (the attributes the objects
of one subtask share, e.g. the bottle and the box have the same colour).

Learning (:func:`learn_skill`), from the configurations perceived before and after the lesson:

1. Both are put in canonical form: a state and its dual are one state (``Under(b,a)`` is ``On(a,b)``,
   ``Around(b,a)`` is ``In(a,b)``, ``Adjacent`` is unordered), and ``At(a,gripper)`` is implied by
   ``In(a,gripper)`` (a held object is at the gripper).
2. The environment's states common to both are removed (section 3.3); what remains of the initial configuration
   is the precondition, of the final one the postcondition.
3. The robot's own state at the start and at the end (``Idle``, ``At(a,gripper)``, ``In(a,gripper)``) is always
   part of them: "its own state and environmental state are recorded" — the robot must start where the lesson
   started (``At(bottle,gripper)`` before "pick up") and ends as the lesson ended (``Idle`` after "put").
   This reproduces the seed's three results: pick up ``On(bottle,table) ∧ At(bottle,gripper) →
   InAir(bottle) ∧ In(bottle,gripper)``, put ``InAir(bottle) ∧ In(bottle,gripper) → On(bottle,table) ∧ Idle``,
   sort ``∧ᵢ Adjacent(aᵢ,bᵢ) ∧ Idle → ∧ᵢ In(aᵢ,bᵢ) ∧ Idle``.
4. Environment states are grouped by the objects they share (connected components of the changed states over
   workpieces; the table and the gripper are constants, not parameters): each group is a subtask. Groups of the
   same form (equal after renaming their objects) are one subtask repeated; a lesson whose groups differ is one
   subtask over all its objects.
5. Each variable keeps its shape (the kind of object, constant over its instances); the pairing rule is every
   attribute (colour, size) equal among the objects of each group, in every group, that the lesson's objects of
   those kinds did not all share (all bottles and boxes big: size tells nothing). Colour and size are not kept
   as constraints of a single variable: a "pick up" shown on a red bottle picks up bottles, not red ones.

Instantiating (:func:`instantiate`): every way of binding a subtask's variables to distinct perceived objects of the
right shapes that obey the pairing rule, chosen so that as many subtasks as possible are made (one assignment
problem, exact): pairs already done first (a pair packed before stays in the goal: it is part of the task), then
bindings whose precondition holds now, then the nearest objects. A binding whose precondition does not hold (a
person put the bottle into another tray) is still a subtask: the chapter 2 planner reaches the postcondition from
any start; the precondition is what the lesson started from, not a fence. Objects left without a partner are
reported with the reason. The goal is the chosen subtasks' postconditions plus the skill's robot state at the
end.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from itertools import permutations
from typing import Literal

import networkx as nx
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from app.errors import SketchbotInputError
from app.workcell.model import GRIPPER, SHAPES, Attributes, Fact, VisionGraph

TABLE = "table"
#: Arguments that are constants of every skill, never parameters.
CONSTANTS = frozenset({GRIPPER, TABLE})
#: Attributes a pairing rule may compare (shape is the variable's own kind).
PAIRING_ATTRIBUTES = ("colour", "size")
#: Added to a binding's spread (metres) when its precondition does not hold now: such bindings are taken only
#: where no binding that fits the lesson's start can be.
UNPREPARED_PENALTY = 10.0
#: A subtask binds at most this many objects when the lesson's groups differ (the matching is exhaustive).
MAX_SUBTASK_OBJECTS = 6


# --- canonical form --------------------------------------------------------------------------------
def canonical(fact: Fact) -> Fact:
    """The one form of a state and its dual: ``Under(b,a)`` → ``On(a,b)``, ``Around(b,a)`` → ``In(a,b)``,
    ``Adjacent(b,a)`` → ``Adjacent`` with its arguments sorted."""
    p, args = fact.predicate, fact.args
    if p == "Under":
        return Fact("On", (args[1], args[0]))
    if p == "Around":
        return Fact("In", (args[1], args[0]))
    if p == "Adjacent":
        return Fact("Adjacent", tuple(sorted(args)))
    return fact


def canonical_set(facts: Iterable[Fact]) -> frozenset[Fact]:
    out = {canonical(f) for f in facts}
    held = {f.args[0] for f in out if f.predicate == "In" and f.args[1] == GRIPPER}
    return frozenset(f for f in out if not (f.predicate == "At" and f.args[1] == GRIPPER and f.args[0] in held))


def _robotic(fact: Fact) -> bool:
    return fact.robotic


# --- the skill ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Variable:
    """An object variable of a skill and the kind of object it stands for (None: any workpiece)."""

    name: str
    shape: str | None


@dataclass(frozen=True)
class Skill:
    """``precondition → postcondition`` over :attr:`variables` (one subtask; ``repeated``: ∧ᵢ over every binding the
    world offers), plus the robot's state at the start and the end, and the pairing rule."""

    name: str
    variables: tuple[Variable, ...]
    precondition: tuple[Fact, ...]  # the subtask's environment states at the start, over variable names
    postcondition: tuple[Fact, ...]  # ... at the end
    robot_before: tuple[Fact, ...] = ()
    robot_after: tuple[Fact, ...] = ()
    pairing: tuple[str, ...] = ()  # attributes equal among the objects of one subtask
    repeated: bool = False
    source: str = "taught"  # "primitive" | "taught"
    steps: tuple[str, ...] = ()  # the lesson's instructions, as given (what a macro would replay)
    uses: tuple[str, ...] = ()  # the skills the lesson used (the hierarchy)

    def describe(self) -> str:
        """``∧ᵢ (Adjacent(a,b)) ∧ Idle → ∧ᵢ (In(a,b)) ∧ Idle``, as the seed writes a skill."""

        def side(env: Sequence[Fact], robot: Sequence[Fact]) -> str:
            e = " ∧ ".join(map(str, env))
            if self.repeated and e:
                e = f"∧ᵢ ({e})"
            return " ∧ ".join(x for x in (e, *map(str, robot)) if x) or "true"

        return f"{side(self.precondition, self.robot_before)} → {side(self.postcondition, self.robot_after)}"


def _components(facts: Iterable[Fact]) -> list[tuple[frozenset[str], list[Fact]]]:
    """Groups of environment states connected through the workpieces they name (constants do not connect)."""
    graph: nx.Graph = nx.Graph()
    facts = list(facts)
    for i, f in enumerate(facts):
        graph.add_node(("f", i))
        for a in f.args:
            if a not in CONSTANTS:
                graph.add_edge(("f", i), ("o", a))
    groups = []
    for comp in nx.connected_components(graph):
        objs = frozenset(n[1] for n in comp if n[0] == "o")
        states = [facts[n[1]] for n in sorted(c for c in comp if c[0] == "f")]
        groups.append((objs, states))
    return sorted(groups, key=lambda g: sorted(g[0]))


def _renamed(facts: Iterable[Fact], names: Mapping[str, str]) -> frozenset[Fact]:
    return frozenset(canonical(Fact(f.predicate, tuple(names.get(a, a) for a in f.args))) for f in facts)


def _variable_names(n: int) -> list[str]:
    return [chr(ord("a") + i) if n <= 26 else f"x{i}" for i in range(n)]


def learn_skill(
    name: str,
    before: VisionGraph,
    after: VisionGraph,
    *,
    steps: Sequence[str] = (),
    uses: Sequence[str] = (),
) -> Skill:
    """The skill a lesson taught: the change from ``before`` to ``after`` (module docstring). Raises
    :class:`SketchbotInputError` when the lesson changed nothing a skill could be made of."""
    b, a = canonical_set(before.facts), canonical_set(after.facts)
    env_b = {f for f in b if not _robotic(f)}
    env_a = {f for f in a if not _robotic(f)}
    pre_env, post_env = env_b - env_a, env_a - env_b
    robot_b = sorted((f for f in b if _robotic(f)), key=str)
    robot_a = sorted((f for f in a if _robotic(f)), key=str)
    if not pre_env and not post_env and robot_b == robot_a:
        raise SketchbotInputError(
            f"the lesson for {name!r} changed nothing on the table or in the gripper: there is no skill to learn "
            "(show the steps that make the change, then say 'done')"
        )
    # the robot's states name objects too: a lesson that only grasps ("close the gripper") is about that object
    changed = list(pre_env | post_env) + [f for f in (*robot_b, *robot_a) if any(x not in CONSTANTS for x in f.args)]
    groups = _components(changed)
    objects_of = [g[0] for g in groups]
    if not objects_of or not all(objects_of):
        raise SketchbotInputError(f"the lesson for {name!r} changed no workpiece: nothing to generalise from")

    def form(objs: frozenset[str]) -> tuple[list[str], frozenset[Fact], frozenset[Fact]]:
        """The group's objects in a canonical order and its pre/post states renamed to variables (the order with
        the smallest renamed form, so two groups of one form give equal results)."""
        best: tuple[str, list[str], frozenset[Fact], frozenset[Fact]] | None = None
        ordered = sorted(objs)
        if len(ordered) > MAX_SUBTASK_OBJECTS:
            raise SketchbotInputError(
                f"the lesson for {name!r} changed {len(ordered)} objects together; at most "
                f"{MAX_SUBTASK_OBJECTS} can form one subtask"
            )
        for perm in permutations(ordered):
            names = dict(zip(perm, _variable_names(len(perm)), strict=True))
            pre = _renamed((f for f in pre_env if set(f.args) & objs), names)
            post = _renamed((f for f in post_env if set(f.args) & objs), names)
            rb = _renamed((f for f in robot_b if set(f.args) & objs), names)
            ra = _renamed((f for f in robot_a if set(f.args) & objs), names)
            key = repr((sorted(map(str, pre)), sorted(map(str, post)), sorted(map(str, rb)), sorted(map(str, ra))))
            key += repr(_shapes(before, perm))
            if best is None or key < best[0]:
                best = (key, list(perm), pre, post)
        assert best is not None
        return best[1], best[2], best[3]

    forms = [form(objs) for objs in objects_of]
    same_form = len(forms) > 1 and all(
        (f[1], f[2], _shapes(before, f[0])) == (forms[0][1], forms[0][2], _shapes(before, forms[0][0]))
        for f in forms
    )
    if same_form:
        instances = [f[0] for f in forms]
        pre, post = forms[0][1], forms[0][2]
        repeated = True
    else:  # one subtask over every object the lesson changed
        everything = frozenset().union(*objects_of)
        order, pre, post = form(everything)
        instances, repeated = [order], False
    names = _variable_names(len(instances[0]))
    variables = tuple(
        Variable(names[k], _common({_attributes(before, after, inst[k]).shape for inst in instances}))
        for k in range(len(names))
    )
    # an attribute shared within every subtask is the pairing rule only where the lesson could have shown
    # otherwise: the objects of the variables' kinds on the table had more than one value of it
    kinds = {v.shape for v in variables}
    shown = [n.attributes for n in before.objects.values() if n.attributes.shape in kinds or None in kinds]
    pairing = tuple(
        attr
        for attr in PAIRING_ATTRIBUTES
        if len(names) > 1
        and len({getattr(x, attr) for x in shown}) > 1
        and all(
            len({getattr(_attributes(before, after, o), attr) for o in inst}) == 1
            and getattr(_attributes(before, after, inst[0]), attr) is not None
            for inst in instances
        )
    )
    # the robot's states over the subtask's objects are per subtask (they name a variable) only when the
    # subtask is not repeated; a repeated skill's robot states are global (Idle), the others are dropped
    rename = dict(zip(instances[0], names, strict=True))
    def robot(states: Sequence[Fact]) -> tuple[Fact, ...]:
        own = (f for f in states if all(x in CONSTANTS or x in rename for x in f.args))
        return tuple(sorted(_renamed(own, rename), key=str))

    rb, ra = robot(robot_b), robot(robot_a)
    if repeated:
        rb = tuple(f for f in rb if not f.args or all(x in CONSTANTS for x in f.args))
        ra = tuple(f for f in ra if not f.args or all(x in CONSTANTS for x in f.args))
    return Skill(
        name=name,
        variables=variables,
        precondition=tuple(sorted(pre, key=str)),
        postcondition=tuple(sorted(post, key=str)),
        robot_before=rb,
        robot_after=ra,
        pairing=pairing,
        repeated=repeated,
        steps=tuple(steps),
        uses=tuple(dict.fromkeys(uses)),  # each skill the lesson used, once
    )


def _shapes(graph: VisionGraph, objs: Sequence[str]) -> tuple[str, ...]:
    return tuple(graph.objects[o].attributes.shape if o in graph.objects else "" for o in objs)


def _attributes(before: VisionGraph, after: VisionGraph, obj: str) -> Attributes:
    node = before.objects.get(obj) or after.objects.get(obj)
    if node is None:
        raise SketchbotInputError(f"the lesson names {obj!r}, which perception did not see")
    return node.attributes


def _common(values: set[str]) -> str | None:
    return next(iter(values)) if len(values) == 1 else None


# --- instantiating -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Instantiation:
    """A skill bound to the world: the goal state set for the task planner and how it was chosen."""

    goal: tuple[Fact, ...]
    bindings: tuple[dict[str, str], ...]  # one per subtask: variable -> object id
    done: tuple[bool, ...]  # per binding: its postcondition holds already
    left_alone: dict[str, str] = field(default_factory=dict)  # object id -> why no subtask has it


def _holds(facts: frozenset[Fact], states: Iterable[Fact], binding: Mapping[str, str]) -> bool:
    return _renamed(states, binding) <= facts


def instantiate(skill: Skill, seen: VisionGraph, bound: Mapping[str, str] | None = None) -> Instantiation:
    """The goal of ``skill`` in the world ``seen`` (module docstring). ``bound`` fixes variables to objects (the
    command named them: "pick up the red bottle"); a repeated skill with nothing bound takes every subtask the
    world offers. Raises :class:`SketchbotInputError` when not one subtask can be made."""
    facts = canonical_set(seen.facts)
    bound = dict(bound or {})
    workpieces = [o for o in sorted(seen.objects) if o not in CONSTANTS]
    candidates: list[tuple[dict[str, str], bool, float]] = []
    var_names = [v.name for v in skill.variables]
    pools = []
    for v in skill.variables:
        if v.name in bound:
            oid = bound[v.name]
            if oid not in seen.objects:
                raise SketchbotInputError(f"I cannot {skill.name} {oid!r}: I do not see it")
            kind = seen.objects[oid].attributes
            if v.shape is not None and kind.shape != v.shape:
                raise SketchbotInputError(
                    f"I cannot {skill.name} the {kind.describe()}: I was taught it with a {v.shape.replace('_', ' ')}"
                )
            pools.append([oid])
        else:
            pools.append([o for o in workpieces if v.shape is None or seen.objects[o].attributes.shape == v.shape])
    for combo in _product_distinct(pools):
        binding = dict(zip(var_names, combo, strict=True))
        attrs = [seen.objects[o].attributes for o in combo]
        if any(len({getattr(a, attr) for a in attrs}) != 1 for attr in skill.pairing):
            continue
        done = _holds(facts, skill.postcondition, binding) and bool(skill.postcondition)
        positions = np.array([seen.objects[o].position for o in combo], dtype=float)
        spread = float(np.linalg.norm(np.diff(positions, axis=0), axis=1).sum())
        if not done and not _holds(facts, (*skill.precondition, *skill.robot_before), binding):
            # not where the lesson started (a disturbance put the bottle in another tray): still a subtask, the
            # planner gets there from any start (chapter 2), but the last choice after those that fit
            spread += UNPREPARED_PENALTY
        candidates.append((binding, done, spread))
    chosen = _choose(candidates, repeated=skill.repeated and not bound)
    if not chosen:
        kinds = " and ".join(f"a {v.shape or 'workpiece'}" for v in skill.variables)
        rule = f" of the same {' and '.join(skill.pairing)}" if skill.pairing else ""
        raise SketchbotInputError(
            f"I cannot {skill.name} here: I see no {kinds}{rule} for which {skill.describe().split(' → ')[0]} holds"
        )
    used = {o for binding, _, _ in chosen for o in binding.values()}
    left: dict[str, str] = {}
    if skill.repeated:
        for v in skill.variables:
            for o in workpieces:
                if o in used or (v.shape is not None and seen.objects[o].attributes.shape != v.shape):
                    continue
                rule = f" with the same {' and '.join(skill.pairing)}" if skill.pairing else ""
                left[o] = f"no free partner{rule} for the {seen.objects[o].attributes.describe()}"
    goal = {*(f for binding, _, _ in chosen for f in _renamed(skill.postcondition, binding))}
    goal |= set(_renamed(skill.robot_after, chosen[0][0]))
    return Instantiation(
        goal=tuple(sorted(goal, key=str)),
        bindings=tuple(b for b, _, _ in chosen),
        done=tuple(d for _, d, _ in chosen),
        left_alone=left,
    )


def _product_distinct(pools: Sequence[Sequence[str]]) -> Iterable[tuple[str, ...]]:
    def rec(i: int, taken: tuple[str, ...]) -> Iterable[tuple[str, ...]]:
        if i == len(pools):
            yield taken
            return
        for o in pools[i]:
            if o not in taken:
                yield from rec(i + 1, (*taken, o))

    return rec(0, ())


def _choose(
    candidates: list[tuple[dict[str, str], bool, float]], *, repeated: bool
) -> list[tuple[dict[str, str], bool, float]]:
    """As many subtasks as possible over distinct objects; among those, pairs already done first, then the least
    spread. Not repeated: the single best one. Exact for subtasks of two objects (a maximum-weight matching);
    larger subtasks are taken greedily in that order."""
    if not candidates:
        return []
    order = sorted(candidates, key=lambda c: (not c[1], c[2], sorted(c[0].items())))
    if not repeated:
        # one subtask: the binding the skill can start from now ("pick up": the bottle the gripper is at), else
        # one already done (nothing to do), else one to reach from elsewhere; a binding that does not fit the
        # lesson's start carries UNPREPARED_PENALTY, more than any spread on the table
        def rank(c: tuple[dict[str, str], bool, float]) -> tuple[int, float, list[tuple[str, str]]]:
            return (1 if c[1] else 2 if c[2] >= UNPREPARED_PENALTY else 0), c[2], sorted(c[0].items())

        return sorted(candidates, key=rank)[:1]
    if all(len(c[0]) == 2 for c in candidates):
        graph: nx.Graph = nx.Graph()
        scale = max(c[2] for c in candidates) + 1.0
        for binding, done, spread in candidates:
            # the count comes first (maxcardinality), then pairs done, then the least spread
            weight = (scale if done else 0.0) + scale - spread
            first, second = binding.values()
            x, y = ("v0", first), ("v1", second)
            if not graph.has_edge(x, y) or graph[x][y]["weight"] < weight:
                graph.add_edge(x, y, weight=weight, candidate=(binding, done, spread))
        matching = nx.max_weight_matching(graph, maxcardinality=True)
        picked = [graph[x][y]["candidate"] for x, y in matching]
        # one object can stand for only one variable across subtasks
        seen_objs: set[str] = set()
        out = []
        for c in sorted(picked, key=lambda c: (not c[1], c[2], sorted(c[0].items()))):
            if seen_objs.isdisjoint(c[0].values()):
                out.append(c)
                seen_objs |= set(c[0].values())
        return out
    out, taken = [], set()
    for c in order:
        if taken.isdisjoint(c[0].values()):
            out.append(c)
            taken |= set(c[0].values())
    return out


# --- the record (JSON export / import, the store) ------------------------------------------------------
SKILL_RECORD_VERSION = 1


class SkillPairing(BaseModel):
    """How a skill binds to the world: its variables' kinds, the attributes one subtask's objects share, and
    whether the subtask repeats over every binding (∧ᵢ)."""

    model_config = ConfigDict(extra="forbid")

    variables: dict[str, str | None] = Field(description="variable -> shape of the object it stands for (None: any)")
    attributes: list[Literal["colour", "size"]] = Field(default_factory=list)
    repeated: bool = False


class SkillRecord(BaseModel):
    """A skill as DESIGN.md writes it: ``{"name", "precondition": [...], "postcondition": [...], "pairing": {...}}``
    (states as the dissertation writes them, over the variables; the robot's states among them)."""

    model_config = ConfigDict(extra="forbid")

    version: int = SKILL_RECORD_VERSION
    name: str = Field(min_length=1, max_length=200)
    precondition: list[str]
    postcondition: list[str]
    pairing: SkillPairing
    source: Literal["primitive", "taught", "imported"] = "taught"
    steps: list[str] = Field(default_factory=list)
    uses: list[str] = Field(default_factory=list)

    @classmethod
    def of(cls, skill: Skill) -> SkillRecord:
        return cls(
            name=skill.name,
            precondition=[str(f) for f in (*skill.precondition, *skill.robot_before)],
            postcondition=[str(f) for f in (*skill.postcondition, *skill.robot_after)],
            pairing=SkillPairing(
                variables={v.name: v.shape for v in skill.variables},
                attributes=list(skill.pairing),  # type: ignore[arg-type]
                repeated=skill.repeated,
            ),
            source=skill.source,  # type: ignore[arg-type]
            steps=list(skill.steps),
            uses=list(skill.uses),
        )

    def skill(self) -> Skill:
        """The skill; :class:`SketchbotInputError` for a state that is not Table 2.2, or names no variable of it."""
        variables = tuple(Variable(n, s) for n, s in self.pairing.variables.items())
        known = {v.name for v in variables} | CONSTANTS
        for shape in self.pairing.variables.values():
            if shape is not None and shape not in SHAPES:
                raise SketchbotInputError(f"skill {self.name!r}: unknown shape {shape!r}; known: {', '.join(SHAPES)}")

        def states(texts: list[str], side: str) -> tuple[list[Fact], list[Fact]]:
            env, robot = [], []
            for text in texts:
                try:
                    f = Fact.parse(text)
                except ValueError as err:
                    raise SketchbotInputError(f"skill {self.name!r}, {side}: {err}") from None
                unknown = [a for a in f.args if a not in known]
                if unknown:
                    raise SketchbotInputError(
                        f"skill {self.name!r}, {side}: {text} names {', '.join(unknown)}, not a variable of the skill"
                        f" ({', '.join(v.name for v in variables) or 'none'}) nor table/gripper"
                    )
                (robot if f.robotic else env).append(f)
            return env, robot

        pre, rb = states(self.precondition, "precondition")
        post, ra = states(self.postcondition, "postcondition")
        if not post and not ra:
            raise SketchbotInputError(f"skill {self.name!r} has no postcondition: it would change nothing")
        return Skill(
            name=self.name,
            variables=variables,
            precondition=tuple(pre),
            postcondition=tuple(post),
            robot_before=tuple(rb),
            robot_after=tuple(ra),
            pairing=tuple(self.pairing.attributes),
            repeated=self.pairing.repeated,
            source=self.source,
            steps=tuple(self.steps),
            uses=tuple(self.uses),
        )
