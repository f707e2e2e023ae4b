"""Plain-English commands and goal descriptions -> action frames, a dialogue graph and goal states (section 2.4.1).

The dissertation parses commands with a CCG parser into actions with their roles (*Theme*, *Destination*), builds a
dialogue graph (nodes: the objects the words refer to; edges: the spatial relations between them) and turns the
action into the goal state the robot must reach. Here the language stage (:mod:`app.language`, one spaCy pipeline
loaded by :func:`~app.language.nlp.load_nlp`) reads the noun phrases, what they refer to and the relation frames;
this module adds what a command needs on top of a description:

- **Imperative sentences** ("pick up the big brown block on the table", "put the red block on the blue one"):
  the command verb (:data:`PICK_VERBS`, :data:`PLACE_VERBS`), its direct object (the theme) and, for a place verb,
  the destination. A relation belongs to the verb when the dependency parse attaches its phrase to the verb
  ("put X [on the blue one]": a destination) and to a noun when attached to that noun ("the block [on the table]":
  part of the referring expression, an edge of the dialogue graph).
- **Descriptions** (sentences without a command verb, like the castle of section 2.5.2.2: "A blue workpiece is on
  top of the green one. ..."): every relation frame is a goal relation. Beside a command, such a sentence says
  where things are now ("There is a red block on the tray. Pick it up."): its relations pick objects out.

Relations map to Table 2.2 states: on / on top of / above -> ``On`` (in a stacking task "above" means resting on:
the seed's castle reads "the green workpiece is above the grey and yellow parts" as ``On(W1,W3) ∧ On(W1,W2)``),
under / below -> ``Under``, in -> ``In``, around -> ``Around``, next to / near -> ``Adjacent``. The goal of a pick
is ``In(x,gripper) ∧ At(x,gripper)``; of a place, the destination state.

Goal states are :class:`~app.workcell.model.Fact` s over *reference* ids (the dialogue graph's node ids, the
language stage's entity ids such as ``workpiece_1``); :mod:`app.workcell.grounding` maps them to the world's objects.
A command that cannot be a goal is refused here with :class:`~app.errors.SketchbotInputError`: moving the table,
stacking on a bottle, an object related to itself, a relation the workcell does not perceive ("left of"), and
contradictory descriptions (a cycle or a clash in the goal's DRM, eq. 2.5-2.6).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from graphlib import CycleError, TopologicalSorter

from app.des.drm import DRMConflict, task_drm
from app.errors import SketchbotInputError
from app.language import lexicon as lx
from app.language.counts import solve_counts
from app.language.frames import sentence_frames
from app.language.mentions import Mention, find_mentions
from app.language.model import Relation, RelationFrame
from app.language.nlp import DEFAULT_MODEL, Doc, Span, Token, load_nlp
from app.language.parser import check_text, normalise_space
from app.language.reference import Discourse, resolve_mentions
from app.workcell.model import GRIPPER, Fact

#: Verbs whose goal is the theme held in the gripper (Table 2.1 / 2.2: In(x,gripper) ∧ At(x,gripper)).
PICK_VERBS: frozenset[str] = frozenset({"pick", "grasp", "grab", "take", "lift", "hold", "get", "fetch", "seize"})
#: Verbs that move the theme to a destination (the controller's pick + place_on).
PLACE_VERBS: frozenset[str] = frozenset(
    {"put", "place", "set", "stack", "move", "lay", "drop", "position", "bring", "transfer", "rest", "insert"}
)

#: Language-stage labels -> the workcell's shapes (model.SHAPES). "block", "part", "work piece" are already
#: "workpiece" there (app.language.lexicon); "box" is the workcell's only box, the cylinder box.
LABEL_SHAPES: dict[str, str] = {
    "workpiece": "block",
    "cube": "block",
    "brick": "block",
    "piece": "block",
    "bottle": "bottle",
    "box": "cylinder_box",
    "cylinder": "cylinder_box",
    "can": "cylinder_box",
    "tray": "tray",
    "table": "table",
    "desk": "table",
}
#: Words of a label that the shape already says ("the cylinder box": "cylinder" is not an unchecked property).
_SHAPE_WORDS = frozenset({"cylinder", "cylindrical", "round"})
SIZE_WORDS: dict[str, str] = {
    "big": "big",
    "large": "big",
    "huge": "big",
    "bigger": "big",
    "larger": "big",
    "small": "small",
    "little": "small",
    "tiny": "small",
    "smaller": "small",
}
COLOUR_WORDS: dict[str, str] = {"gray": "grey"}

#: Shapes the robot cannot move (they hold the others).
FIXED_SHAPES: frozenset[str] = frozenset({"table"})
#: Shapes with a top that takes another object (On(x, y) needs y's shape here).
CARRIER_SHAPES: frozenset[str] = frozenset({"block", "cylinder_box", "tray", "table"})
#: Shapes that take an object inside (In(x, y) needs y's shape here).
CONTAINER_SHAPES: frozenset[str] = frozenset({"tray", "cylinder_box"})

#: Language-stage relations -> Table 2.2 predicates (see the module docstring for "above").
RELATION_STATES: dict[Relation, str] = {
    Relation.ON: "On",
    Relation.ABOVE: "On",
    Relation.UNDER: "Under",
    Relation.BELOW: "Under",
    Relation.IN: "In",
    Relation.AROUND: "Around",
    Relation.NEXT_TO: "Adjacent",
    Relation.NEAR: "Adjacent",
}
#: How a question back to the user says each state.
STATE_WORDS: dict[str, str] = {"On": "on", "Under": "under", "In": "in", "Around": "around", "Adjacent": "next to"}


@dataclass(frozen=True)
class Reference:
    """A node of the dialogue graph: what the words say about one object ("the big brown block").

    ``shape`` is None for a noun the workcell has no shape for ("the dog": grounding then finds nothing and says
    so); ``colour`` / ``size`` are None when not said; ``other`` are adjectives the camera cannot check ("wooden").
    """

    id: str
    text: str
    label: str
    shape: str | None
    colour: str | None = None
    size: str | None = None
    other: tuple[str, ...] = ()

    def describe(self) -> str:
        """``"big brown block"``: the words a question uses for this reference."""
        noun = self.shape.replace("_", " ") if self.shape else self.label
        return " ".join(w for w in (self.size, self.colour, noun) if w)


@dataclass(frozen=True)
class DialogueEdge:
    """An edge of the dialogue graph: ``source`` is ``state`` of ``target`` ("the block on the table")."""

    source: str
    state: str  # a Table 2.2 predicate of two arguments
    target: str

    def fact(self) -> Fact:
        return Fact(self.state, (self.source, self.target))


@dataclass(frozen=True)
class DialogueGraph:
    """The references a command makes (nodes, in order of mention) and the relations that pick them out (edges)."""

    nodes: tuple[Reference, ...]
    edges: tuple[DialogueEdge, ...] = ()

    def node(self, reference_id: str) -> Reference:
        for n in self.nodes:
            if n.id == reference_id:
                return n
        raise KeyError(reference_id)

    def edges_from(self, reference_id: str) -> list[DialogueEdge]:
        return [e for e in self.edges if e.source == reference_id]

    def phrase(self, reference_id: str) -> str:
        """The referring expression with its relations: ``"big brown block on the table"``."""
        words = [self.node(reference_id).describe()]
        for e in self.edges_from(reference_id):
            words.append(f"{STATE_WORDS[e.state]} the {self.node(e.target).describe()}")
        return " ".join(words)


@dataclass(frozen=True)
class ActionFrame:
    """One action of a command: (verb, theme, destination), section 2.4.1.

    ``verb`` is ``"pick"`` or ``"place"`` (the class of the word said, kept in ``word``); ``destination`` is the
    target state of a place, e.g. ``Fact("On", ("workpiece_1", "workpiece_2"))``, None for a pick.
    """

    verb: str
    word: str
    theme: str
    destination: Fact | None = None
    sentence: int = 0

    def goal(self) -> tuple[Fact, ...]:
        if self.verb == "pick":
            return (Fact("In", (self.theme, GRIPPER)), Fact("At", (self.theme, GRIPPER)))
        assert self.destination is not None
        return (self.destination,)


@dataclass(frozen=True)
class Command:
    """A command or a goal description read into action frames, a dialogue graph and its goal states.

    ``goal`` is over reference ids (the dialogue graph's nodes); ``described`` are the goal states the
    description sentences state (the castle), ``frames`` the actions of the imperative ones.
    """

    text: str
    frames: tuple[ActionFrame, ...]
    described: tuple[Fact, ...]
    graph: DialogueGraph
    goal: tuple[Fact, ...]
    sentences: tuple[str, ...] = ()

    @property
    def kind(self) -> str:
        """``"action"`` (a command verb: "grasp the orange block") or ``"description"`` (a goal configuration)."""
        return "action" if self.frames else "description"


# --------------------------------------------------------------------------------------------------- reading


def read_command(text: str, *, model: str = DEFAULT_MODEL) -> Command:
    """Read a command ("grasp the orange block") or a goal description (the castle) into a :class:`Command`.

    Raises :class:`SketchbotInputError` for text that is no command, names no object, asks for something the
    workcell cannot do (module docstring) or describes a contradictory goal.
    """
    check_text(text)
    doc = load_nlp(model)(normalise_space(text))
    sentences = list(doc.sents)
    state = Discourse()
    by_sentence: list[list[Mention]] = []
    previous: list[Mention] = []
    for k, sent in enumerate(sentences):  # the passes of app.language.parser.description_from_doc, mentions kept
        by_sentence.append(find_mentions(doc, sent, k, previous))
        previous.extend(by_sentence[-1])
    solve_counts(doc, sentences, by_sentence)
    previous = []
    frames: list[ActionFrame] = []
    described: list[Fact] = []
    edges: list[DialogueEdge] = []
    for k, (sent, mentions) in enumerate(zip(sentences, by_sentence, strict=True)):
        resolve_mentions(doc, mentions, previous, state)
        previous.extend(mentions)
        relation_frames = sentence_frames(doc, sent, mentions, state)
        verbs = _command_verbs(doc, sent)
        if verbs:
            f, e = _read_imperative(doc, sent, k, verbs, mentions, relation_frames)
            frames.extend(f)
            edges.extend(e)
        else:
            described.extend(_fact(fr, doc, sent) for fr in relation_frames)
    if frames and described:
        # beside a command, a sentence without one says where things are ("There is a red block on the table. Pick
        # it up."): what picks the objects out, not more of the goal
        edges.extend(DialogueEdge(f.args[0], f.predicate, f.args[1]) for f in described)
        described = []
    used = _used_references(frames, described, edges)
    if not used:
        raise SketchbotInputError(
            f"no object to act on in {text!r}: say what to do with which object, e.g. 'pick up the red block' "
            "or 'put the red block on the blue one'"
        )
    nodes = tuple(_reference(e.id, e.text, e.label, e.properties) for e in state.entities if e.id in used)
    graph = DialogueGraph(nodes, tuple(dict.fromkeys(edges)))
    goal = _goal(frames, described)
    sentence_texts = tuple(s.text.strip() for s in sentences)
    _check_goal(goal, graph, sentence_texts)
    return Command(text, tuple(frames), tuple(dict.fromkeys(described)), graph, goal, sentence_texts)


def _command_verbs(doc: Doc, sent: Span) -> list[Token]:
    """The imperative command verbs of a sentence: a pick / place verb with no subject but "you", the root or conjoined
    with a command verb ("pick up the block and put it on the tray"). Its first word too, whatever the tagger
    calls it ("Place the block..." tagged a noun)."""
    out: list[Token] = []
    for tok in sent:
        subjects = [c for c in tok.children if c.dep_ in ("nsubj", "nsubjpass", "expl")]
        if _verb_class(tok) is None or any(c.lower_ != "you" for c in subjects):
            continue  # "you" asks the robot: "can you pick up the red block?"
        first = tok.i == sent.start
        if (tok.pos_ == "VERB" and (tok.dep_ == "ROOT" or (tok.dep_ == "conj" and tok.head in out))) or first:
            out.append(tok)
    return out


def _verb_class(tok: Token) -> str | None:
    word = tok.lemma_.lower() if tok.pos_ == "VERB" else tok.lower_
    if word in PICK_VERBS:
        return "pick"
    if word in PLACE_VERBS:
        return "place"
    return None


def _mention_of(mentions: Sequence[Mention], entity_id: str, after: int = -1) -> Mention | None:
    """The mention of this sentence naming ``entity_id`` (the first after token ``after`` if there is one)."""
    found = [m for m in mentions if entity_id in m.entity_ids]
    later = [m for m in found if m.start > after]
    return (later or found or [None])[0]


def _attached_to(doc: Doc, mention: Mention, verbs: Sequence[Token], mentions: Sequence[Mention]) -> Token | None:
    """Where the relation phrase governing ``mention`` attaches: a command verb, the head of another noun phrase,
    or None. Climbs the dependency tree from the mention's head through prepositions, "top of", relative clauses."""
    tok = doc[mention.head]
    heads = {m.head for m in mentions if m is not mention}
    verb_ids = {v.i for v in verbs}
    for _ in range(12):
        if tok.head is tok:
            return None
        tok = tok.head
        if tok.i in verb_ids or tok.i in heads:
            return tok
    return None


def _read_imperative(
    doc: Doc,
    sent: Span,
    s_index: int,
    verbs: Sequence[Token],
    mentions: Sequence[Mention],
    relation_frames: Sequence[RelationFrame],
) -> tuple[list[ActionFrame], list[DialogueEdge]]:
    """Action frames and dialogue edges of one imperative sentence."""
    edges: list[DialogueEdge] = []
    destinations: dict[int, list[Fact]] = {v.i: [] for v in verbs}
    by_head = {m.head: m for m in mentions}
    for fr in relation_frames:
        agent = _mention_of(mentions, fr.agent)
        theme = _mention_of(mentions, fr.theme, after=agent.start if agent else -1)
        fact = _fact(fr, doc, sent)
        at = _attached_to(doc, theme, verbs, mentions) if theme is not None else None
        if at is not None and at.i in destinations:
            destinations[at.i].append(fact)
        elif at is not None and agent is not None and by_head.get(at.i) is agent:
            edges.append(DialogueEdge(fact.args[0], fact.predicate, fact.args[1]))
        else:
            phrase = doc[theme.start : theme.end].text if theme is not None else fr.theme
            raise SketchbotInputError(
                f"I could not tell which object {phrase!r} is related to in {sent.text.strip()!r}: give one "
                "action per sentence or repeat the verb, e.g. 'put the red block on the blue block and put the "
                "green block on the red block'"
            )
    frames: list[ActionFrame] = []
    theme_of_last: str | None = None
    for verb in verbs:
        verb_class = _verb_class(verb)
        assert verb_class is not None
        themes = _themes_of(doc, verb, mentions, sent)
        if not themes and theme_of_last is not None and verb_class == "place":
            themes = [theme_of_last]  # "pick up the block and put on the tray": the object picked
        if not themes:
            raise SketchbotInputError(
                f"what should I {verb.lower_}? Name the object in {sent.text.strip()!r}, e.g. '{verb.lower_} the "
                "red block'"
            )
        facts = destinations[verb.i]
        if verb_class == "pick":
            if len(themes) > 1:
                raise SketchbotInputError(
                    f"I can hold one object at a time: {sent.text.strip()!r} asks me to {verb.lower_} "
                    f"{len(themes)}; ask for one, then the next"
                )
            # a relation on a pick verb says where the object is, not where it goes ("take the block from the tray")
            edges.extend(DialogueEdge(f.args[0], f.predicate, f.args[1]) for f in facts)
            frames.append(ActionFrame("pick", verb.lower_, themes[0], None, s_index))
        else:
            if not facts:
                # the parser may hang the destination on the noun ("put the block on the tray"): a place verb
                # needs one, so the theme's last relation is it
                own = [e for e in edges if e.source in themes]
                if own:
                    edges.remove(own[-1])
                    facts = [own[-1].fact()]
            if not facts and _onto_itself(doc, verb, themes, mentions):
                what = doc[verb.i + 1 : sent.end].text.strip(" .!?")
                raise SketchbotInputError(f"an object cannot be put on, in or next to itself ({what!r})")
            if not facts:
                raise SketchbotInputError(
                    f"where should I {verb.lower_} it? Say where in {sent.text.strip()!r}, e.g. "
                    f"'{verb.lower_} the red block on the blue block'"
                )
            for theme in themes:
                for f in facts:
                    if f.args[0] in themes:
                        frames.append(
                            ActionFrame("place", verb.lower_, theme, Fact(f.predicate, (theme, f.args[1])), s_index)
                        )
            if not any(fr.theme in themes for fr in frames):
                raise SketchbotInputError(
                    f"I could not tell where to {verb.lower_} the object in {sent.text.strip()!r}: say it as "
                    f"'{verb.lower_} the red block on the blue block'"
                )
        theme_of_last = themes[-1]
    return list(dict.fromkeys(frames)), edges


def _onto_itself(doc: Doc, verb: Token, themes: Sequence[str], mentions: Sequence[Mention]) -> bool:
    """ "Put the red block on the red block": the language stage drops a relation of an object to itself, so a
    place verb is left with an object phrase after a preposition that names its own theme."""
    for prep in (c for c in verb.subtree if c.dep_ == "prep" and c.i > verb.i):
        for obj in (c for c in prep.children if c.dep_ == "pobj"):
            m = next((m for m in mentions if m.start <= obj.i < m.end), None)
            if m is not None and set(m.entity_ids) & set(themes):
                return True
    return False


def _themes_of(doc: Doc, verb: Token, mentions: Sequence[Mention], sent: Span) -> list[str]:
    """Entity ids of the verb's direct object and the phrases conjoined with it; the first noun phrase after the
    verb when the parse gives no object (the tagger reads some commands as noun phrases)."""
    obj = next((c for c in verb.children if c.dep_ in ("dobj", "obj")), None)
    if obj is None and verb.i == sent.start:
        after = [m for m in mentions if m.start > verb.i]
        obj = doc[after[0].head] if after else None
    if obj is None:
        return []
    tokens = [obj, *(c for c in obj.conjuncts if c.i > obj.i)]
    ids: list[str] = []
    for t in tokens:
        m = next((m for m in mentions if m.start <= t.i < m.end), None)
        if m is None:
            continue
        if m.kind == "pronoun" and not m.entity_ids:
            raise SketchbotInputError(
                f"{m.text!r} in {sent.text.strip()!r} names nothing said before: name the object, e.g. 'the red block'"
            )
        if m.plural and not m.distribute and not any(doc[i].like_num for i in range(m.start, m.end)):
            raise SketchbotInputError(
                f"which ones? {doc[m.start : m.end].text!r} in {sent.text.strip()!r} names "
                "no particular objects: name each, e.g. 'the red and the blue block'"
            )
        ids.extend(i for i in m.entity_ids if i not in ids)
    return ids


def _fact(frame: RelationFrame, doc: Doc, sent: Span) -> Fact:
    state = RELATION_STATES.get(frame.relation)
    if state is None:
        known = "on / on top of / above, under / below, in, around, next to / near"
        raise SketchbotInputError(
            f"the workcell does not perceive '{frame.relation.value.replace('_', ' ')}' (in "
            f"{sent.text.strip()!r}); it knows the relations of Table 2.2: {known}"
        )
    return Fact(state, (frame.agent, frame.theme))


def _reference(entity_id: str, text: str, label: str, properties: Iterable[str]) -> Reference:
    colour = size = None
    other: list[str] = []
    for p in properties:
        kind = lx.property_kind(p)
        if kind == "colour":
            colour = COLOUR_WORDS.get(p, p)
        elif p in SIZE_WORDS:
            size = SIZE_WORDS[p]
        elif p not in _SHAPE_WORDS:
            other.append(p)
    return Reference(entity_id, text, label, LABEL_SHAPES.get(label), colour, size, tuple(other))


def _used_references(
    frames: Sequence[ActionFrame], described: Sequence[Fact], edges: Sequence[DialogueEdge]
) -> set[str]:
    used: set[str] = set()
    for fr in frames:
        used.add(fr.theme)
        if fr.destination is not None:
            used.update(fr.destination.args)
    for f in described:
        used.update(f.args)
    for e in edges:
        used.update((e.source, e.target))
    used.discard(GRIPPER)
    return used


def _goal(frames: Sequence[ActionFrame], described: Sequence[Fact]) -> tuple[Fact, ...]:
    """The goal states: the described ones, then each action's, a later action on an object replacing an earlier
    one's goal for it ("pick up the block and put it on the tray" ends with the block on the tray)."""
    by_theme: dict[str, list[Fact]] = {}
    for fr in frames:
        if fr.verb == "place" and by_theme.get(fr.theme) and by_theme[fr.theme][0].predicate != "In":
            by_theme[fr.theme].extend(fr.goal())  # "put it on A and on B": both
        else:
            by_theme[fr.theme] = list(fr.goal())
    picks = [t for t, facts in by_theme.items() if any(f.args[1] == GRIPPER for f in facts)]
    if len(picks) > 1:
        raise SketchbotInputError(f"I can hold one object at a time: the command asks me to hold {len(picks)}")
    out = list(dict.fromkeys(described))
    for facts in by_theme.values():
        out.extend(f for f in facts if f not in out)
    return tuple(out)


# --------------------------------------------------------------------------------------------- goal checks


def _check_goal(goal: Sequence[Fact], graph: DialogueGraph, sentences: Sequence[str]) -> None:
    """Refuse goals the workcell cannot reach (module docstring); contradictions by the goal's DRM."""
    for f in goal:
        if f.args[1] == GRIPPER:
            ref = graph.node(f.args[0])
            if ref.shape in FIXED_SHAPES:
                raise SketchbotInputError(f"I cannot pick up the {ref.describe()}: it is fixed in the workcell")
            continue
        a, b = graph.node(f.args[0]), graph.node(f.args[1])
        if a.id == b.id:
            raise SketchbotInputError(f"the {a.describe()} cannot be {STATE_WORDS[f.predicate]} itself")
        mover, holder, state = (
            (b, a, {"Under": "On", "Around": "In"}[f.predicate])
            if f.predicate in ("Under", "Around")
            else (a, b, f.predicate)
        )
        said = f"{a.describe()} {STATE_WORDS[f.predicate]} the {b.describe()}"
        if mover.shape in FIXED_SHAPES:
            raise SketchbotInputError(
                f"I cannot put the {said}: the {mover.describe()} is fixed in the workcell and cannot be moved"
            )
        if state == "On" and holder.shape is not None and holder.shape not in CARRIER_SHAPES:
            raise SketchbotInputError(f"I cannot put the {said}: nothing stays on top of a {holder.describe()}")
        if state == "In" and holder.shape is not None and holder.shape not in CONTAINER_SHAPES:
            raise SketchbotInputError(f"I cannot put the {said}: a {holder.describe()} holds nothing inside")
    check_consistent(goal, graph, sentences)


def check_consistent(goal: Sequence[Fact], graph: DialogueGraph, sentences: Sequence[str] = ()) -> None:
    """Contradictory goal states are an input error: the goal's DRM (eq. 2.3, closed by eq. 2.5-2.6) must close
    without a conflict, the objects resting on others must form no cycle whatever the relation ("A in B, B on C,
    C on A"), and ``Adjacent`` (Table 2.2: "not at the above states") must not pair objects also stacked."""
    ids = [n.id for n in graph.nodes]
    index = {r: k for k, r in enumerate(ids)}
    values = {"On": ("on", False), "Under": ("on", True), "In": ("in", False), "Around": ("in", True)}
    states: list[tuple[str, int, int]] = []
    rests_on: TopologicalSorter[str] = TopologicalSorter()
    stacked: set[frozenset[str]] = set()
    for f in goal:
        if f.predicate not in values or f.args[1] == GRIPPER:
            continue
        rel, swap = values[f.predicate]
        a, b = (f.args[1], f.args[0]) if swap else f.args
        states.append((rel, index[a], index[b]))
        rests_on.add(a, b)
        stacked.add(frozenset((a, b)))
    where = f" ({' '.join(sentences)})" if sentences else ""
    try:
        task_drm(len(ids), states)
        rests_on.prepare()
    except DRMConflict as err:
        a, b = graph.node(ids[err.i]), graph.node(ids[err.j])
        what = (
            f"the {a.describe()} would rest on itself"
            if err.cycle
            else f"the {a.describe()} and the {b.describe()} are both on / in each other"
        )
        raise SketchbotInputError(f"contradictory description{where}: {what}. Change one of the relations.") from None
    except CycleError as err:
        cycle = " -> ".join(graph.node(r).describe() for r in err.args[1])
        raise SketchbotInputError(
            f"contradictory description{where}: the objects rest on each other in a circle "
            f"({cycle}). Change one of the relations."
        ) from None
    for f in goal:
        if f.predicate == "Adjacent" and frozenset(f.args) in stacked:
            a, b = (graph.node(r).describe() for r in f.args)
            raise SketchbotInputError(
                f"contradictory description{where}: the {a} cannot be next to the {b} and "
                "stacked with it. Change one of the relations."
            )


__all__ = [
    "CARRIER_SHAPES",
    "CONTAINER_SHAPES",
    "FIXED_SHAPES",
    "LABEL_SHAPES",
    "PICK_VERBS",
    "PLACE_VERBS",
    "RELATION_STATES",
    "ActionFrame",
    "Command",
    "DialogueEdge",
    "DialogueGraph",
    "Reference",
    "check_consistent",
    "read_command",
]
