"""Edit commands in words -> the scene tuning events of Table 4.1 (change_img, zoom_in, zoom_out, move) plus
add, remove and undo.

The edit is read with the same spaCy pipeline and noun-phrase chunker as descriptions: the command word gives
the kind, the first object phrase the target (an entity of the scene, matched by label, colour and ordinal),
a relation phrase and the object after it the theme ("put the cat on the sofa", "add a bird above the dog"),
direction words an offset in canvas fractions (x right, y down) and degree words the size of the step:

==========================  =============  ================
degree                      zoom factor    move step
==========================  =============  ================
(none)                      1.25           0.10
a bit, a little, slightly   1.10           0.05
a lot, much, way, far       1.60           0.25
twice / double / half       2.0 / 0.5      -
==========================  =============  ================

A zoom_out factor is the reciprocal (< 1). An edit that cannot be read, or that names an object the scene
lacks, raises :class:`SketchbotInputError` saying what was understood and giving example edits.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence

from app.errors import SketchbotInputError
from app.language import lexicon as lx
from app.language.members import set_pictured
from app.language.mentions import Mention, find_mentions, mention_at
from app.language.model import EditCommand, EditKind, Entity, Relation, next_entity_id
from app.language.nlp import DEFAULT_MODEL, Doc, load_nlp  # spaCy's types: imported there, torch hidden
from app.language.parser import normalise_space
from app.language.relations import PhraseMatch, match_phrases
from app.language.text import MAX_TEXT_CHARS, TextFault, read_digits, text_problem

EXAMPLES = ("'make the dog bigger'", "'move the chair to the left'", "'add a bird above the dog'")

ZOOM_STEP = 1.25
ZOOM_SMALL = 1.1
ZOOM_LARGE = 1.6
MOVE_STEP = 0.10
MOVE_SMALL = 0.05
MOVE_LARGE = 0.25

_UNDO = {"undo", "revert", "undo that", "go back", "take that back", "back"}
_ADD_VERBS = {"add", "draw", "insert", "include", "create", "sketch"}
_REMOVE_VERBS = {"remove", "delete", "erase", "drop", "hide", "eliminate", "discard"}
_CHANGE_VERBS = {"swap", "change", "replace", "switch", "exchange", "substitute", "redraw", "reroll"}
_MOVE_VERBS = {"move", "shift", "push", "slide", "drag", "put", "place", "bring", "set", "nudge", "position"}
_ZOOM_VERBS_IN = {"enlarge", "grow", "magnify", "expand", "widen", "increase", "upsize", "zoom"}
_ZOOM_VERBS_OUT = {"shrink", "reduce", "decrease", "diminish", "minimize", "minimise", "downsize"}
_BIGGER = {"bigger", "larger", "big", "large", "huge", "taller", "tall", "wider", "greater", "giant"}
_SMALLER = {"smaller", "small", "tiny", "tinier", "little", "shorter", "narrower", "less"}
_SMALL_DEGREE = {"bit", "little", "slightly", "tad", "touch", "somewhat", "fraction"}
_LARGE_DEGREE = {"lot", "much", "way", "far", "lots", "significantly", "considerably", "very", "really", "greatly"}
_DIRECTIONS: dict[str, tuple[float, float]] = {
    "left": (-1.0, 0.0),
    "leftward": (-1.0, 0.0),
    "leftwards": (-1.0, 0.0),
    "right": (1.0, 0.0),
    "rightward": (1.0, 0.0),
    "rightwards": (1.0, 0.0),
    "up": (0.0, -1.0),
    "upward": (0.0, -1.0),
    "upwards": (0.0, -1.0),
    "higher": (0.0, -1.0),
    "down": (0.0, 1.0),
    "downward": (0.0, 1.0),
    "downwards": (0.0, 1.0),
    "lower": (0.0, 1.0),
}
_ORDINALS = {"first": 0, "1st": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2, "fourth": 3, "4th": 3,
             "fifth": 4, "5th": 4, "last": -1, "other": -1}
#: Words before a noun that name no kind ("the", "two"): left out when an edit's words are matched to the text's.
_DETERMINERS = frozenset({"a", "an", "the", "this", "that", "these", "those", "some", "his", "her", "their", "its",
                          "my", "our", "your", "another", "other", "one"})
_PICTURE_WORDS = {"picture", "image", "photo", "drawing", "version", "one", "clipart", "look"}


def _fail(text: str, understood: str, reason: str) -> SketchbotInputError:
    return SketchbotInputError(
        f"could not apply the edit {text!r}: {reason}. Understood: {understood or 'nothing'}. "
        f"Try for example {', '.join(EXAMPLES)}."
    )


#: The library's name of a word or phrase (its label, through its synonyms: "bat" -> "baseball bat"), or None.
Names = Callable[[str], str | None]


def _no_names(word: str) -> str | None:
    return None


def parse_edit(text: str, entities: Sequence[Entity], previous: str | None = None, *,
               max_chars: int = MAX_TEXT_CHARS, model: str = DEFAULT_MODEL,
               pictured: Collection[str] | None = None, names: Names | None = None) -> EditCommand:
    """Read one edit against the entities of the current scene (Table 4.1 events plus add/remove/undo).

    ``target`` and ``theme`` of the result are entity ids of ``entities``; an ``add`` carries the new
    :class:`Entity` objects (ids numbered after the scene's entities of that label). ``previous`` is the id of
    the object the previous edit changed or added: "it" means that object ("make the dog bigger", "now move it
    to the left"); without it, "it" is understood only in a scene of one object. An edit over ``max_chars``
    characters is refused unread; the edit is read with the spaCy pipeline ``model`` and the scene stage's
    ``pictured`` labels, as descriptions are (:func:`~app.language.parser.parse_description`).

    An object phrase names the scene's objects of its label; failing that, those the description named with the
    same word ("the kitten" of "a kitten on a couch"); failing that, those whose label ``names`` (the scene stage's
    library: its labels and synonyms, passed in as ``pictured`` is) resolves to the same label as the word ("the
    bat" for a baseball bat); failing that, "the person" the scene's people. A phrase that fits objects of more than
    one label ("the person" of a man and a woman) is an error that names them: which one is for the user to say.
    """
    if not isinstance(text, str):
        raise _fail(str(text), "", "the edit is empty")
    found = text_problem(text, "edit", max_chars=max_chars)
    if found is not None:
        fault, problem = found
        if fault is TextFault.TOO_LONG:
            raise _fail(text[:40] + "...", "", f"an edit is at most {max_chars} characters")
        raise _fail(text, "", f"the {problem}" if fault is TextFault.BLANK else problem)
    flat = " ".join(text.lower().split()).strip(" .!?")
    for prefix in ("please ", "can you ", "could you ", "now ", "ok ", "okay ", "and "):
        if flat.startswith(prefix):
            flat = flat[len(prefix) :]
    flat = flat.removesuffix(" please")
    if flat in _UNDO or flat.split()[:1] == ["undo"]:
        return EditCommand(kind=EditKind.UNDO, text=text)
    doc = load_nlp(model)(normalise_space(text))
    set_pictured(doc, pictured)
    return _read(doc, text, entities, previous if previous in {e.id for e in entities} else None, names or _no_names)


def _read(doc: Doc, text: str, entities: Sequence[Entity], previous: str | None, names: Names) -> EditCommand:
    words = [t.lower_ for t in doc]
    lemmas = [t.lemma_.lower() for t in doc]
    lemma_set = set(lemmas) | set(words)
    # a general word ("the animal") names a scene's object of its kind, as a label does
    mentions = [m for m in find_mentions(doc, doc[:], 0, []) if m.kind in ("object", "pronoun", "generic")]
    # entity ids typed as they are ("remove box_2") are object phrases too
    by_id = {e.id: e for e in entities}
    for t in doc:
        if t.lower_ in by_id and mention_at(mentions, t.i) is None:
            e = by_id[t.lower_]
            mentions.append(Mention(t.i, t.i + 1, t.i, "object", label=e.label, text=t.text, definite=True))
    mentions.sort(key=lambda m: m.start)
    phrases = match_phrases(words)
    # a relation word inside an object phrase is not a relation
    phrases = [p for p in phrases if mention_at(mentions, p.start) is None]
    degree = _degree(words)

    kind = _kind(words, lemmas, lemma_set, mentions, {e.label for e in entities})
    if kind is None:
        understood = f"objects {', '.join(m.text for m in mentions)}" if mentions else ""
        raise _fail(text, understood, "no edit command found (make bigger/smaller, move, swap, add, remove, undo)")

    if kind is EditKind.ADD:
        return _read_add(doc, text, entities, mentions, phrases, previous, names)

    target_m = _first_target(mentions, phrases)
    if target_m is None:
        raise _fail(text, kind.value, "it names no object of the scene to change")
    target = _resolve(target_m, doc, entities, text, kind.value, previous, names)

    if kind in (EditKind.REMOVE, EditKind.CHANGE_IMG):
        return EditCommand(kind=kind, text=text, target=target)

    if kind in (EditKind.ZOOM_IN, EditKind.ZOOM_OUT):
        factor = _zoom_factor(words, degree)
        if kind is EditKind.ZOOM_OUT and factor > 1:
            factor = 1.0 / factor
        if kind is EditKind.ZOOM_IN and factor < 1:
            kind = EditKind.ZOOM_OUT
        return EditCommand(kind=kind, text=text, target=target, factor=round(factor, 4))

    # move: a relation to another object, else a direction offset
    placed = _placed_by(doc, text, entities, mentions, phrases, target_m, target, f"move {target}", previous, names)
    if placed is not None:
        return EditCommand(kind=EditKind.MOVE, text=text, target=target, relation=placed[0], theme=placed[1])
    offset = _offset(words, degree, phrases)
    if offset is None:
        raise _fail(text, f"move {target}", "it says neither where to (left, up, on the sofa...) nor how far")
    return EditCommand(kind=EditKind.MOVE, text=text, target=target, offset=offset)


def _kind(
    words: list[str], lemmas: list[str], lemma_set: set[str], mentions: Sequence[Mention], labels: set[str]
) -> EditKind | None:
    joined = " " + " ".join(words) + " "
    if " get rid of " in joined or " take away " in joined or " take out " in joined:
        return EditKind.REMOVE
    if lemma_set & _REMOVE_VERBS:
        return EditKind.REMOVE
    if lemma_set & _ADD_VERBS:
        return EditKind.ADD
    other = bool(set(words) & {"another", "different", "new", "other"})
    # "use another picture of the dog", "I want a different dog", "try another sofa"
    picture = other and (bool(set(words) & _PICTURE_WORDS) or any(m.label in labels for m in mentions))
    if (lemma_set & _CHANGE_VERBS or picture) and not (lemma_set & {"bigger", "smaller", "larger", "size"}):
        return EditKind.CHANGE_IMG
    bigger = bool(set(words) & _BIGGER) or " scale up " in joined or " zoom in " in joined
    smaller = bool(set(words) & _SMALLER - {"little"}) or " scale down " in joined or " zoom out " in joined
    if "twice" in words or "double" in lemma_set:
        bigger = True
    if "half" in words:
        smaller = True
    if lemma_set & _ZOOM_VERBS_OUT or (smaller and not bigger):
        return EditKind.ZOOM_OUT
    if lemma_set & _ZOOM_VERBS_IN or bigger:
        return EditKind.ZOOM_IN
    if lemma_set & _MOVE_VERBS or set(words) & set(_DIRECTIONS) or " closer " in joined:
        # "put a bird on the tree" with a new object is an add
        if lemma_set & {"put", "place"} and mentions and _is_new(mentions[0]):
            return EditKind.ADD
        return EditKind.MOVE
    return None


def _is_new(m: Mention) -> bool:
    return m.kind == "object" and not m.definite


def _degree(words: list[str]) -> str:
    joined = " " + " ".join(words) + " "
    if any(f" {w} " in joined for w in _SMALL_DEGREE) or " a little " in joined:
        return "small"
    if any(f" {w} " in joined for w in _LARGE_DEGREE):
        return "large"
    return "normal"


def _zoom_factor(words: list[str], degree: str) -> float:
    if "twice" in words or "double" in words or "doubled" in words:
        return 2.0
    if "half" in words:
        return 0.5
    if "triple" in words or "thrice" in words:
        return 3.0
    return {"small": ZOOM_SMALL, "large": ZOOM_LARGE}.get(degree, ZOOM_STEP)


def _offset(words: list[str], degree: str, phrases: Sequence[PhraseMatch]) -> tuple[float, float] | None:
    step = {"small": MOVE_SMALL, "large": MOVE_LARGE}.get(degree, MOVE_STEP)
    dx = dy = 0.0
    for w in words:
        if w in _DIRECTIONS:
            ux, uy = _DIRECTIONS[w]
            dx += ux
            dy += uy
    if dx == 0.0 and dy == 0.0:
        return None
    return (round(max(-1.0, min(1.0, dx)) * step, 4), round(max(-1.0, min(1.0, dy)) * step, 4))


def _first_target(mentions: Sequence[Mention], phrases: Sequence[PhraseMatch]) -> Mention | None:
    starts = [p.start for p in phrases]
    first_phrase = min(starts) if starts else 10**9
    before = [m for m in mentions if m.start < first_phrase]
    return before[0] if before else (mentions[0] if mentions else None)


def _ordinal(doc: Doc, m: Mention) -> int | None:
    for t in doc[m.start : m.end]:
        if t.lower_ in _ORDINALS:
            return _ORDINALS[t.lower_]
    return None


def _resolve(m: Mention, doc: Doc, entities: Sequence[Entity], text: str, understood: str,
             previous: str | None = None, names: Names = _no_names) -> str:
    """The entity id a phrase of an edit names, or an error that lists the scene's objects."""
    known = ", ".join(e.id for e in entities) or "none"
    if m.kind == "pronoun":
        if not entities:  # a setting alone, or every object removed: "it" is nothing yet
            raise _fail(text, understood, f"the scene has no object yet for '{m.text}' to name; add one first "
                        "('add a dog')")
        if len(entities) == 1:
            return entities[0].id
        if previous is not None and m.pronoun != "they":  # "them" after "add two birds" is not one bird
            return previous
        raise _fail(text, understood, f"'{m.text}' could be any of the objects ({known}); name the object")
    # an entity id typed as is ("dog_2")
    for t in doc[m.start : m.end + 2] if m.end + 2 <= len(doc) else doc[m.start :]:
        for e in entities:
            if t.lower_ == e.id:
                return e.id
    if m.kind == "generic":
        kinds = lx.GENERIC_NOUNS.get(m.label)
        same = [e for e in entities if kinds is None or e.label in kinds]
        if len({e.label for e in same}) > 1:
            which = ", ".join(e.id for e in same)
            raise _fail(text, understood, f"'{m.text}' could be any of {which}; name the object")
    else:
        same = _named(m, doc, entities, names)
        if len({e.label for e in same}) > 1:
            which = " or ".join(f"{e.id} (a {e.label})" for e in same)
            raise _fail(text, understood, f"'{m.text}' could be {which}; name the object")
    if not same:
        raise _fail(text, understood, f"there is no {m.label} in the scene (objects: {known})")
    colours = [p for p in m.properties if lx.property_kind(p) == "colour"]
    fitting = [e for e in same if all(c in e.properties for c in colours)] or same
    number = next((n for t in doc[m.end : m.end + 1] if (n := read_digits(t.text)) is not None), None)
    if number is not None and 1 <= number <= len(fitting):
        return fitting[number - 1].id
    k = _ordinal(doc, m)
    if k is not None and -len(fitting) <= k < len(fitting):
        return fitting[k].id
    return fitting[0].id


def _noun_of(phrase: str, properties: Collection[str]) -> str:
    """A phrase's noun: its words bar determiners, numbers and the properties read from it ("a small kitten" ->
    "kitten", "a hot dog" -> "hot dog")."""
    drop = _DETERMINERS | set(lx.NUMBER_WORDS) | {p.lower() for p in properties}
    return " ".join(w for w in phrase.lower().split() if w not in drop)


def _named(m: Mention, doc: Doc, entities: Sequence[Entity], names: Names) -> list[Entity]:
    """The scene's objects an object phrase names (the order of :func:`parse_edit`'s docstring, first that fits)."""
    same = [e for e in entities if e.label == m.label]
    if same:
        return same
    # the word the description used: "the kitten" of "a kitten" (the whole noun: "the dog" is not "a hot dog")
    head = doc[m.head]
    said = {head.lower_, head.lemma_.lower(), _noun_of(m.text, m.properties), _noun_of(m.text, ())} - {""}
    same = [e for e in entities if _noun_of(e.text, e.properties) in said]
    if same:
        return same
    # the library's labels and synonyms: "the bat" names the baseball bat, "the hydrant" the fire hydrant
    kinds = {k for w in (m.label, *said) if (k := names(w)) is not None}
    same = [e for e in entities if (names(e.label) or e.label) in kinds]
    if same:
        return same
    # "the person": whoever of the scene's people (a man, a woman, a child)
    if m.label in ("person", "people"):
        return [e for e in entities if e.label in lx.PERSON_LABELS]
    return []


def _read_add(doc: Doc, text: str, entities: Sequence[Entity], mentions: Sequence[Mention],
              phrases: Sequence[PhraseMatch], previous: str | None, names: Names) -> EditCommand:
    new_m = next((m for m in mentions if m.kind == "object"), None)
    if new_m is None:
        general = next((m for m in mentions if m.kind == "generic"), None)
        if general is not None:  # "add some food": which food?
            word = doc[general.head].lower_
            raise _fail(text, "add", f"'{word}' is {lx.NotDrawnKind.GENERIC.format(word=word)}")
        raise _fail(text, "add", "it names no object to add")
    if new_m.count > lx.MAX_COUNT:
        raise _fail(text, f"add {new_m.text}", f"at most {lx.MAX_COUNT} objects can be added at once")
    # "add two birds" / "add birds": the mention's count (a plural without a number is two, as in descriptions)
    taken = [e.id for e in entities]
    added: list[Entity] = []
    for _ in range(max(1, new_m.count)):
        added.append(Entity(
            id=next_entity_id(new_m.label, taken),
            label=new_m.label,
            text=new_m.text,
            properties=tuple(new_m.properties),
            property_kinds=lx.properties_by_kind(new_m.properties),
        ))
        taken.append(added[-1].id)
    new_entities = tuple(added)
    first = new_entities[0]
    placed = _placed_by(doc, text, entities, mentions, phrases, new_m, first.id, f"add {first.label}", previous,
                        names, after=new_m.end)
    if placed is not None:
        return EditCommand(kind=EditKind.ADD, text=text, target=first.id, relation=placed[0], theme=placed[1],
                           new_entities=new_entities)
    return EditCommand(kind=EditKind.ADD, text=text, target=first.id, new_entities=new_entities)


def _placed_by(doc: Doc, text: str, entities: Sequence[Entity], mentions: Sequence[Mention],
               phrases: Sequence[PhraseMatch], target_m: Mention, target: str, understood: str,
               previous: str | None, names: Names, *, after: int = 0) -> tuple[Relation, str] | None:
    """Where an edit puts its target relative to another object ("put the cat on the sofa": on, sofa_1): the
    first relation phrase from token ``after`` on with an object phrase of the scene after it (not the target)."""
    for p in phrases:
        if p.start < after:
            continue
        theme_m = next((m for m in mentions if m.start >= p.end and m is not target_m), None)
        if theme_m is None:
            continue
        theme = _resolve(theme_m, doc, entities, text, understood, previous, names)
        if theme != target:
            return p.relation, theme
    return None


__all__ = ["EXAMPLES", "parse_edit"]
