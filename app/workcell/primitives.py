"""The knowledge base's pre-programmed primitive skills (dissertation chapter 3, Fig. 3.3 left): what the robot
can do before anyone teaches it, one motion or one gripper stroke each.

Section 3.4.2 assumes "an industrial robot that is capable of executing open-move-close manipulations" and
teaches *pick up* and *put* from them: with the gripper at a bottle, "close the gripper until the bottle is
firmly grasped", then "lift". The primitives and their cause and effect (over object variables; ``a`` the
workpiece, ``b`` what it stands on):

=====================  ======================================  ==========================================
command                precondition                            postcondition
=====================  ======================================  ==========================================
move to <object>       Idle                                    At(a,gripper)
move to (x, y)         (any)                                   the gripper above that point
close the gripper      At(a,gripper)                           In(a,gripper)
lift                   In(a,gripper) ∧ On(a,b)                 In(a,gripper) ∧ InAir(a)
lower                  In(a,gripper) ∧ InAir(a)                In(a,gripper) ∧ On(a,b)
open the gripper       In(a,gripper)                           At(a,gripper)
retract / go home      At(a,gripper)                           Idle
=====================  ======================================  ==========================================

Holding something, "move to <object>" goes above that object (where "lower" then puts the held one down on or
into it). The words are a small closed grammar (:func:`read_primitive`): the gripper's own commands have no
object to ground ("close the gripper", "lift it"), and "move to" takes the referring expression the chapter 2
commands take ("move to the bottle next to the green tray"). Anything else is not a primitive: a chapter 2
command or a taught skill.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

from app.workcell.model import GRIPPER, Fact
from app.workcell.skills import Skill, Variable

PrimitiveKind = Literal["move_to", "move_to_point", "retract", "open", "close", "lift", "lower"]


@dataclass(frozen=True)
class PrimitiveCommand:
    kind: PrimitiveKind
    target: str | None = None  # "move to": the phrase naming the object ("the red bottle")
    point: tuple[float, float] | None = None  # "move to (x, y)": metres on the table

    def describe(self) -> str:
        if self.kind == "move_to":
            return f"move to {self.target}"
        if self.kind == "move_to_point" and self.point is not None:
            return f"move to ({self.point[0]:.3f}, {self.point[1]:.3f})"
        return {"retract": "retract", "open": "open the gripper", "close": "close the gripper"}.get(
            self.kind, self.kind
        )


_HAND = r"(?:(?:the|your|its) )?(?:gripper|hand|fingers|claw|jaws)"
_ARM = r"(?:(?:the|your|its) )?(?:gripper|hand|arm|robot|end effector)"
_NUMBER = r"(-?\d*\.?\d+)"
_TAIL = r"(?: (?:now|please|again|slowly|gently))*"
_PATTERNS: tuple[tuple[PrimitiveKind, re.Pattern[str]], ...] = tuple(
    (kind, re.compile(rf"^{body}{_TAIL}$"))
    for kind, body in (
        ("close", rf"(?:close|shut)(?: {_HAND})?(?: (?:until|till|so that|on|around|to grasp|to grip) .+)?"),
        ("close", r"(?:grip|grasp|squeeze)(?: (?:it|tight|tightly|firmly|harder))*"),
        ("open", rf"(?:open(?: up)?(?: {_HAND})?(?: (?:to|and) (?:release|let go).*)?)"),
        ("open", r"(?:release(?: it)?|let (?:it )?go(?: of it)?|drop it)"),
        ("lift", rf"(?:lift|raise)(?: (?:it|{_ARM}|up))*"),
        ("lift", rf"(?:move|go)(?: {_ARM})? up"),
        ("lower", rf"(?:lower)(?: (?:it|{_ARM}|down))*"),
        ("lower", rf"(?:move|go|bring(?: it)?|put it)(?: {_ARM})? down"),
        ("retract", rf"(?:retract|withdraw)(?: {_ARM})?"),
        ("retract", rf"(?:go|move|come|return)(?: {_ARM})?(?: back)?(?: home| to (?:the )?(?:home|start)"
                    r"(?: (?:position|pose))?| back)"),
        ("retract", r"back (?:off|away)"),
    )
)  # fmt: skip
_MOVE_TO_POINT = re.compile(
    rf"^(?:move|go)(?: {_ARM})? (?:to|over|above) \(?\s*{_NUMBER}\s*(?:m\s*)?,\s*{_NUMBER}\s*(?:m\s*)?\)?{_TAIL}$"
)
_MOVE_TO_OBJECT = re.compile(
    rf"^(?:move|go|reach)(?: {_ARM})? (?:(?:over |up )?to|towards?|over|above) (?P<np>.+?){_TAIL}$"
)
_PRONOUNS = frozenset({"it", "that", "this", "there", "them", "that one", "this one"})


def _normalised(text: str) -> str:
    s = " ".join(text.lower().replace("’", "'").split()).strip(" .!")
    s = re.sub(r"^(?:please|now|then|and|ok|okay|next)[, ]+", "", s)
    return re.sub(r"[, ]+please$", "", s)


def read_primitive(text: str) -> PrimitiveCommand | None:
    """The primitive skill ``text`` asks for, or None when it is no primitive (module docstring)."""
    s = _normalised(text)
    for kind, pattern in _PATTERNS:
        if pattern.match(s):
            return PrimitiveCommand(kind)
    m = _MOVE_TO_POINT.match(s)
    if m:
        return PrimitiveCommand("move_to_point", point=(float(m[1]), float(m[2])))
    m = _MOVE_TO_OBJECT.match(s)
    if m and m["np"] not in _PRONOUNS:
        return PrimitiveCommand("move_to", target=m["np"])
    return None


def _facts(*texts: str) -> tuple[Fact, ...]:
    return tuple(Fact.parse(t) for t in texts)


_A, _B = Variable("a", None), Variable("b", None)


def _primitive(name: str, pre: tuple[str, ...], post: tuple[str, ...], robot_pre: tuple[str, ...],
               robot_post: tuple[str, ...]) -> Skill:  # fmt: skip
    used = {a for f in _facts(*pre, *post, *robot_pre, *robot_post) for a in f.args} - {GRIPPER, "table"}
    return Skill(
        name, tuple(v for v in (_A, _B) if v.name in used), _facts(*pre), _facts(*post), _facts(*robot_pre),
        _facts(*robot_post), source="primitive",
    )  # fmt: skip


#: The knowledge base's pre-programmed skills, as the table in the module docstring (what the page and the REST
#: API list beside the taught ones; the controller's primitive operations carry them out).
PRIMITIVE_SKILLS: tuple[Skill, ...] = (
    _primitive("move to <object>", (), (), ("Idle",), ("At(a,gripper)",)),
    _primitive("close the gripper", (), (), ("At(a,gripper)",), ("In(a,gripper)",)),
    _primitive("lift", ("On(a,b)",), ("InAir(a)",), ("In(a,gripper)",), ("In(a,gripper)",)),
    _primitive("lower", ("InAir(a)",), ("On(a,b)",), ("In(a,gripper)",), ("In(a,gripper)",)),
    _primitive("open the gripper", (), (), ("In(a,gripper)",), ("At(a,gripper)",)),
    _primitive("retract", (), (), ("At(a,gripper)",), ("Idle",)),
)

__all__ = ["PRIMITIVE_SKILLS", "PrimitiveCommand", "read_primitive"]
