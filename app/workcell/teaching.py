"""The interaction manager of chapter 3 (Table 3.2): action execution, teaching and learning, query.

A person talks to the workcell one utterance at a time (:meth:`InteractionManager.say`):

- **Action execution.** A command the knowledge base maps to a taught skill (looked up by its action frame without
  the phrases that name objects, :func:`command_key`; the objects it names bind the skill's variables) is
  instantiated in the world as it is perceived now (:func:`app.workcell.skills.instantiate`) and handed to the
  controller as a goal state set; any other command goes to the session: a primitive skill
  (:mod:`app.workcell.primitives`: move to, close, open, lift, lower, retract) or the chapter 2 pipeline (read,
  ground, plan, supervise). A command neither can map to a
  goal gets "I don't know how to <command>. Show me step by step?" and the manager waits for the answer (query).
- **Query.** "yes" starts a lesson for that command; "no" drops it; anything else is a new command. A lesson can
  also be asked for directly ("let me show you how to sort the bottles"), to teach a command anew.
- **Teaching and learning.** The configuration is perceived at the start; each instruction runs as a command
  would (it may use taught skills: the hierarchy); "done" perceives the final configuration and learns the skill
  (:func:`app.workcell.skills.learn_skill`). A name that exists is replaced only after a "yes"; "cancel" abandons
  the lesson. A lesson that fails, changes nothing or is abandoned leaves the knowledge base as it was.

The workcell is behind :class:`Workcell` (the session in the server and the CLI), the taught skills behind
:class:`SkillRepository` (the SQLite store), so this module is pure logic.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Literal, Protocol

from app.errors import ConflictError, NotFoundError, SketchbotInputError
from app.language.nlp import load_nlp
from app.workcell.commands import LABEL_SHAPES, read_command
from app.workcell.grounding import Question, ground_command
from app.workcell.model import COLOURS, SIZES, Fact, VisionGraph
from app.workcell.session import Session, vision
from app.workcell.skills import TABLE, Skill, SkillRecord, instantiate, learn_skill

Mode = Literal["action execution", "teaching and learning", "query"]
Status = Literal["done", "failed", "question", "learned", "refused", "cancelled"]

YES = frozenset({"yes", "y", "yeah", "yep", "sure", "ok", "okay", "please", "yes please", "go ahead", "replace it"})
NO = frozenset({"no", "n", "nope", "no thanks", "never mind", "nevermind", "keep it", "keep the old one"})
DONE = frozenset({"done", "that's it", "thats it", "finished", "i'm done", "im done", "end of lesson", "that is all"})
CANCEL = frozenset({"cancel", "stop", "abort", "abandon", "forget it", "stop teaching", "cancel the lesson"})
#: A lesson asked for directly, also for a command the robot knows ("let me show you how to sort the bottles").
TEACH = re.compile(r"^(?:let me |i will |i'll )?(?:teach|show) (?:you )?(?:how )?to (?P<what>.+)$", re.IGNORECASE)


class Outcome(Protocol):
    """What the workcell says of a command or a goal it ran (the run record's status and message)."""

    status: str
    message: str


@dataclass(frozen=True)
class Named:
    """What a command's phrases name, grounded: the objects it acts on, and the one it puts them on or in."""

    themes: tuple[str, ...] = ()
    destination: str | None = None


class Workcell(Protocol):
    def perceive(self) -> VisionGraph: ...

    def command(self, text: str) -> Outcome:
        """Run a command of the chapter 2 pipeline; status "refused" when it cannot be read as a goal."""
        ...

    def achieve(self, skill: Skill, bound: dict[str, str]) -> Outcome:
        """Run a taught skill: its goal state set on the controller, instantiated anew as the table changes;
        ``bound``: variables the command fixed to objects."""
        ...

    def named(self, text: str) -> Named:
        """The objects a command names, grounded in the world now: its themes ("pick up the green bottle") and
        where it puts them ("put it in the red tray"). Empty when it names none, or not each one unambiguously
        (then the skill's own preferences choose)."""
        ...


class SkillRepository(Protocol):
    """The knowledge base's taught skills by name (:class:`app.store.skills.SkillStore`)."""

    def put(self, name: str, record: dict[str, Any], *, replace: bool = False) -> Any: ...

    def get(self, name: str) -> Any: ...  # has .record; NotFoundError when absent


#: Head nouns of the phrases that name workcell objects: such a phrase is an argument of a command, not part of
#: its name ("pick up the red bottle" is "pick up" done to a bottle; "the beer bottles" of a sort name its objects).
OBJECT_NOUNS = frozenset(
    {*LABEL_SHAPES, "block", "part", "object", "thing", "item", "one", "workpiece", "container", "cylinder_box"}
)


def command_key(text: str) -> str:
    """How a command names a skill in the knowledge base: its action frame without its arguments (section 3.2:
    "the knowledge base uses action frames as query items"). The phrases that name objects ("it", "the red
    bottle", "the beer bottles") are dropped, so "pick it up" and "pick up the green bottle" ask for the skill
    taught as "pick up", and "sort the bottles by colour" for "sort the beer bottles by color"; what is left is
    lower case, without punctuation or articles, with one spelling of colour."""
    said = re.sub(r"^(?:please|now|then|and|ok|okay|next)[, ]+", "", " ".join(text.split()), flags=re.IGNORECASE)
    # an imperative as a sentence begins: the tagger reads a lower-case "sort the bottles" as a noun phrase
    doc = load_nlp()(said[:1].upper() + said[1:])
    drop: set[int] = set()
    for chunk in doc.noun_chunks:
        if chunk.root.pos_ == "PRON" or chunk.root.lemma_.lower() in OBJECT_NOUNS or chunk.root.lower_ in OBJECT_NOUNS:
            drop.update(range(max(chunk.start, 1), chunk.end))  # the first word is the command's verb
    drop.update(t.i for t in doc if t.lower_ in _PRONOUN_ARGUMENTS)
    words = [t.lower_ for t in doc if t.i not in drop and not t.is_punct]
    spelling = {"colour": "color", "colours": "colors", "grey": "gray"}
    key = " ".join(spelling.get(w, w) for w in words if w not in {"the", "a", "an", "please"})
    return key or " ".join(spelling.get(w, w) for w in re.findall(r"[a-z0-9']+", text.lower()))


#: The prepositions of a destination ("put it in the red tray"): without them a command asks for a taught skill
#: that puts down ("put"), with the destination in the place of the lesson's table.
PLACE_PREPOSITIONS = frozenset({"in", "into", "inside", "on", "onto", "upon", "to", "at"})
#: Words that are an object's argument wherever the parse puts them ("the blue one" is not always a noun chunk).
_PRONOUN_ARGUMENTS = frozenset({"it", "them", "this", "that", "these", "those", "one", "ones", *COLOURS, *SIZES})


@dataclass
class Reply:
    mode: Mode
    status: Status
    text: str
    skill: Skill | None = None
    outcome: Outcome | None = None


@dataclass
class _Lesson:
    name: str
    before: VisionGraph
    steps: list[str] = field(default_factory=list)
    uses: list[str] = field(default_factory=list)
    learned: Skill | None = None  # waiting for "replace?" to be answered


class InteractionManager:
    def __init__(self, workcell: Workcell, skills: SkillRepository) -> None:
        self.workcell = workcell
        self.skills = skills
        self.mode: Mode = "action execution"
        self._asked: str | None = None  # the command "show me step by step?" was asked about
        self._lesson: _Lesson | None = None

    # --- the conversation -------------------------------------------------------------------
    def say(self, text: str) -> Reply:
        utterance = " ".join(text.split())
        if not utterance:
            raise SketchbotInputError("say something: a command, or an answer to my question")
        said = utterance.lower().rstrip(".!")
        if self.mode == "teaching and learning":
            return self._teaching(utterance, said)
        if self.mode == "query" and self._asked is not None:
            asked, self._asked = self._asked, None
            self.mode = "action execution"
            if said in YES:
                return self._start(asked)
            if said in NO:
                return Reply(self.mode, "cancelled", f"All right, I will not learn to {asked}.")
        if said in YES | NO | DONE | CANCEL:
            return Reply(self.mode, "refused", f"There is nothing to answer {utterance!r} to: give me a command.")
        asked_for = TEACH.match(utterance.rstrip(".!"))
        if asked_for:
            return self._start(asked_for["what"])
        return self._execute(utterance)

    def _start(self, what: str) -> Reply:
        what = what[0].lower() + what[1:]
        self._asked = None
        self._lesson = _Lesson(what, self.workcell.perceive())
        self.mode = "teaching and learning"
        return Reply(
            self.mode, "question",
            f"Show me how to {what}: tell me the steps one at a time, and say 'done' when it is done "
            "('cancel' to stop).",
        )  # fmt: skip

    def _execute(self, utterance: str, *, lesson: _Lesson | None = None) -> Reply:
        key = command_key(utterance)
        skill, named, seen = self._taught(key), None, None
        if skill is None:
            skill, named, seen = self._taught_with_destination(key, utterance)
        if skill is not None:
            seen = seen or self.workcell.perceive()
            if skill.repeated:
                bound: dict[str, str] = {}
            else:
                bound = _bind_named(skill, (named or self.workcell.named(utterance)).themes, seen)
            try:
                goal = instantiate(skill, seen, bound)
            except SketchbotInputError as err:
                return Reply(self.mode, "failed", err.detail, skill=skill)
            outcome = self.workcell.achieve(skill, bound)
            if lesson is not None:
                lesson.uses.append(skill.name)
            status: Status = "done" if outcome.status == "succeeded" else "failed"
            left = "".join(f" I left the {o} alone: {why}." for o, why in goal.left_alone.items())
            return Reply(self.mode, status, (outcome.message or f"{skill.name}: {status}") + left, skill, outcome)
        outcome = self.workcell.command(utterance)
        if outcome.status == "succeeded":
            return Reply(self.mode, "done", outcome.message or "Done.", outcome=outcome)
        if outcome.status == "refused" and lesson is None:
            self._asked = utterance.rstrip(".!?")
            self.mode = "query"
            return Reply(
                self.mode, "question",
                f"I don't know how to {self._asked[0].lower() + self._asked[1:]} ({outcome.message}). "
                "Show me step by step?",
                outcome=outcome,
            )  # fmt: skip
        status = "question" if outcome.status == "question" else "failed"
        return Reply(self.mode, status, outcome.message, outcome=outcome)

    def _teaching(self, utterance: str, said: str) -> Reply:
        lesson = self._lesson
        assert lesson is not None
        if lesson.learned is not None:  # "a skill with this name exists: replace it?"
            skill, lesson.learned = lesson.learned, None
            if said in YES:
                return self._keep(skill, replace=True)
            self._end()
            return Reply(self.mode, "cancelled", f"I kept the skill {skill.name!r} I knew; the lesson is dropped.")
        if said in CANCEL:
            self._end()
            return Reply(self.mode, "cancelled", f"Lesson for {lesson.name!r} abandoned; I learned nothing.")
        if said in DONE:
            if not lesson.steps:
                self._end()
                return Reply(self.mode, "refused", "The lesson had no steps; I learned nothing.")
            try:
                skill = learn_skill(
                    lesson.name, lesson.before, self.workcell.perceive(), steps=lesson.steps, uses=lesson.uses
                )
            except SketchbotInputError as err:
                self._end()
                return Reply(self.mode, "refused", f"{err.detail}. I learned nothing.")
            return self._keep(skill, replace=False)
        reply = self._execute(utterance, lesson=lesson)
        if reply.status == "done":
            lesson.steps.append(utterance)
        else:  # the step did not happen: it is not part of the lesson; the person may try again or cancel
            reply.text += " That step is not part of the lesson; try it another way, or say 'cancel'."
        reply.mode = self.mode
        return reply

    def _keep(self, skill: Skill, *, replace: bool) -> Reply:
        lesson = self._lesson
        assert lesson is not None
        try:
            self.skills.put(command_key(skill.name), SkillRecord.of(skill).model_dump(), replace=replace)
        except ConflictError:
            lesson.learned = skill
            return Reply(
                self.mode, "question", f"I already know how to {skill.name}. Replace it with this lesson?", skill
            )
        self._end()
        return Reply(self.mode, "learned", f"I learned to {skill.name}: {skill.describe()}", skill)

    def _end(self) -> None:
        self._lesson = None
        self.mode = "action execution"

    def _taught_with_destination(
        self, key: str, utterance: str
    ) -> tuple[Skill | None, Named | None, VisionGraph | None]:
        """A taught skill that puts something down on the table, asked for with a destination ("put it in the red
        tray" after "put" was taught): the table of its postcondition is where the lesson happened to put the
        object, the destination the command names replaces it (``In`` for a tray, as perception states it).
        (None, None, None) when the command has no destination, no such skill is known, or it puts nothing down;
        else the skill, what the command names and the world it was grounded in."""
        words = key.split()
        bare = " ".join(w for w in words if w not in PLACE_PREPOSITIONS)
        if bare == key or not bare:
            return None, None, None
        skill = self._taught(bare)
        if skill is None or skill.repeated or not any(f.args[1:] == (TABLE,) for f in skill.postcondition):
            return None, None, None
        named = self.workcell.named(utterance)
        seen = self.workcell.perceive()
        if named.destination is None or named.destination not in seen.objects:
            return None, None, None
        destination = named.destination
        into = "In" if seen.objects[destination].attributes.shape == "tray" else "On"
        post = tuple(
            Fact(into, (f.args[0], destination)) if f.args[1:] == (TABLE,) and f.predicate == "On" else f
            for f in skill.postcondition
        )
        return replace(skill, postcondition=post), named, seen

    def _taught(self, key: str) -> Skill | None:
        """The taught skill stored under ``key`` (a :func:`command_key`), or None."""
        try:
            row = self.skills.get(key)
        except (NotFoundError, SketchbotInputError):
            return None
        return SkillRecord.model_validate(row.record).skill()


def _bind_named(skill: Skill, named: Sequence[str], seen: VisionGraph) -> dict[str, str]:
    """Each object the command named to the first free variable of its kind ("pick up the green bottle": the
    bottle variable); one of no kind the skill has to a free variable all the same, so that instantiating says
    why it cannot be done with it."""
    bound: dict[str, str] = {}
    for oid in named:
        free = [v for v in skill.variables if v.name not in bound]
        shape = seen.objects[oid].attributes.shape if oid in seen.objects else None
        fits = [v for v in free if v.shape in (None, shape)] or free
        if fits:
            bound[fits[0].name] = oid
    return bound


class SessionWorkcell:
    """:class:`Workcell` on a physics :class:`~app.workcell.session.Session` (the server's and the CLI's)."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self.records: list[Any] = []  # the run record of every command and skill, in order
        self.disturbances: tuple[Any, ...] | None = ()  # a command's: None, the task's own (the experiment's)

    def perceive(self) -> VisionGraph:
        return vision(self.session.world)

    def command(self, text: str) -> Outcome:
        rec = self.session.run(text, self.disturbances)
        self.records.append(rec)
        return rec

    def achieve(self, skill: Skill, bound: dict[str, str]) -> Outcome:
        rec = self.session.achieve(skill, bound)
        self.records.append(rec)
        return rec

    def named(self, text: str) -> Named:
        try:
            cmd = read_command(self.session.resolve_it(text))
        except SketchbotInputError:
            return Named()
        grounded = ground_command(cmd, self.perceive())
        if isinstance(grounded, Question):
            return Named()
        places = [f.destination for f in cmd.frames if f.destination is not None]
        return Named(
            themes=tuple(dict.fromkeys(grounded.binding[f.theme] for f in cmd.frames)),
            destination=grounded.binding.get(places[0].args[1]) if len(places) == 1 else None,
        )
