"""The workcell's data model (dissertation chapter 2): objects with attributes, Table 2.2 states, the vision graph.

Shared by every part of ``app/workcell``: the world (physics engine behind a protocol) reports poses and
contacts, perception turns them into :class:`Fact` s (Table 2.2) and a :class:`VisionGraph`; grounding matches a
command's dialogue graph against the vision graph; the task planner reads facts into DRM_temp / DRM_goal.

Table 2.2 names, written as the dissertation writes them:

- environmental states ``In(a,b) On(a,b) Around(a,b) Under(a,b) InAir(a) Adjacent(a,b)``;
- robotic states ``In(a,gripper) At(a,gripper) Idle``.

``gripper`` is a reserved object id (:data:`GRIPPER`); ``Idle`` has no arguments. Ids of the world's objects are
short stable names (``"W1"``, ``"block_3"``, ``"table"``), never indices into an engine.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Literal

#: The end effector as an argument of ``In(a,gripper)`` / ``At(a,gripper)``.
GRIPPER = "gripper"

Predicate = Literal["In", "On", "Around", "Under", "InAir", "Adjacent", "At", "Idle"]
#: Table 2.2, in its order. ``In`` and ``At`` with ``gripper`` as second argument are the robotic states.
PREDICATES: tuple[str, ...] = ("In", "On", "Around", "Under", "InAir", "Adjacent", "At", "Idle")
#: How many arguments each predicate takes.
ARITY: dict[str, int] = {"In": 2, "On": 2, "Around": 2, "Under": 2, "InAir": 1, "Adjacent": 2, "At": 2, "Idle": 0}

Shape = Literal["block", "bottle", "cylinder_box", "tray", "table"]
SHAPES: tuple[str, ...] = ("block", "bottle", "cylinder_box", "tray", "table")
Size = Literal["big", "small"]
SIZES: tuple[str, ...] = ("big", "small")
#: The seed's workpiece colours (section 2.5), plus white for the table.
COLOURS: tuple[str, ...] = ("brown", "orange", "blue", "green", "grey", "yellow", "red", "white")


@dataclass(frozen=True)
class Attributes:
    """What a person can say about an object: its shape, colour and size ("the big brown block")."""

    shape: str
    colour: str | None = None
    size: str | None = None

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ValueError(f"unknown shape {self.shape!r}; known: {', '.join(SHAPES)}")
        if self.colour is not None and self.colour not in COLOURS:
            raise ValueError(f"unknown colour {self.colour!r}; known: {', '.join(COLOURS)}")
        if self.size is not None and self.size not in SIZES:
            raise ValueError(f"unknown size {self.size!r}; known: {', '.join(SIZES)}")

    def describe(self) -> str:
        """``"big brown block"``: how a question back to the user names the object."""
        return " ".join(w for w in (self.size, self.colour, self.shape.replace("_", " ")) if w)


@dataclass(frozen=True)
class Fact:
    """One Table 2.2 state, e.g. ``Fact("On", ("W4", "W1"))`` or ``Fact("In", ("W2", GRIPPER))``."""

    predicate: str
    args: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.predicate not in ARITY:
            raise ValueError(f"unknown state {self.predicate!r}; Table 2.2 has {', '.join(PREDICATES)}")
        if len(self.args) != ARITY[self.predicate]:
            raise ValueError(f"{self.predicate} takes {ARITY[self.predicate]} argument(s), got {len(self.args)}")

    @property
    def robotic(self) -> bool:
        """In(a,gripper), At(a,gripper) and Idle describe the robot, the rest the environment."""
        return self.predicate == "Idle" or (len(self.args) == 2 and self.args[1] == GRIPPER)

    def __str__(self) -> str:
        return f"{self.predicate}({','.join(self.args)})" if self.args or self.predicate != "Idle" else "Idle"

    @classmethod
    def parse(cls, text: str) -> Fact:
        """``"On(W4,W1)"`` / ``"Idle"`` -> Fact; raises ValueError on anything else."""
        text = text.strip()
        if "(" not in text:
            return cls(text)
        if not text.endswith(")"):
            raise ValueError(f"not a Table 2.2 state: {text!r}")
        name, _, rest = text.partition("(")
        args = tuple(a.strip() for a in rest[:-1].split(",") if a.strip())
        return cls(name.strip(), args)


@dataclass(frozen=True)
class ObjectNode:
    """A node of the vision graph: an object the camera/world sees, with its attributes and pose."""

    id: str
    attributes: Attributes
    position: tuple[float, float, float]  # centre, metres, world frame (z up)
    half_extents: tuple[float, float, float]  # axis-aligned, metres


@dataclass
class VisionGraph:
    """Objects plus the Table 2.2 states that hold among them (the edges), as perception reports them."""

    objects: dict[str, ObjectNode] = field(default_factory=dict)
    facts: frozenset[Fact] = frozenset()

    def holds(self, fact: Fact | str) -> bool:
        return (Fact.parse(fact) if isinstance(fact, str) else fact) in self.facts

    def edges(self, predicate: str | None = None) -> Iterator[Fact]:
        return (f for f in self.facts if predicate is None or f.predicate == predicate)

    def with_facts(self, facts: Iterable[Fact]) -> VisionGraph:
        return VisionGraph(dict(self.objects), frozenset(facts))
