"""Data model of the language stage: entities and relation frames (dissertation Fig. 4.3).

A relation frame is (Agent, Agent property, Verb, Relation, Theme, Theme property). Agents and
themes are entity ids, so later stages refer to objects, not to words.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from enum import StrEnum

from app.records import record_of


class Relation(StrEnum):
    """The closed relation vocabulary shared by parsing, layout placement and the satisfaction check.

    Geometric meaning (boxes in canvas coordinates, y down; A = agent, B = theme):
    left_of / right_of: A's centre is left / right of B's, within 45 degrees of horizontal.
    above / below: A's centre is above / below B's, within 45 degrees of vertical.
    on: A rests on top of B: A's bottom edge near B's top part, horizontally overlapping B.
    under: A is beneath B: A's centre below B's centre, its top below B's top, horizontally overlapping B.
    in_front_of: A is nearer the viewer than B (drawn over B, lower on the ground line), overlapping.
    behind: A is farther than B (drawn under B, higher on the ground line), overlapping.
    next_to: A is beside B, left or right, at a gap small relative to their sizes.
    near: A's centre within a distance of B comparable to their sizes, any direction.
    in: A's centre inside B's box and A smaller than B.
    around: A's box contains B's centre and A is larger than B.
    between: A's centre lies between the centres of two themes B and C.
    hanging_from: A hangs from B: A's top touches B's underside (its lower part), A below it, horizontally inside
    B ("a swing hangs from a branch", "a lamp hanging from a beam", "a monkey hanging from a tree").
    """

    LEFT_OF = "left_of"
    RIGHT_OF = "right_of"
    ABOVE = "above"
    BELOW = "below"
    ON = "on"
    UNDER = "under"
    IN_FRONT_OF = "in_front_of"
    BEHIND = "behind"
    NEXT_TO = "next_to"
    NEAR = "near"
    IN = "in"
    AROUND = "around"
    BETWEEN = "between"
    HANGING_FROM = "hanging_from"


#: The scene contexts of eq. 4.5 (dissertation section 4.4.2).
CONTEXTS: tuple[str, ...] = ("indoor", "road", "city plaza", "rural field", "sea shore")

#: The weathers a description may name (:data:`app.language.lexicon.WEATHER_WORDS`): rain and snow keep a scene
#: off the beach as they keep it out of a room; fog says only that it is outside.
RAIN, SNOW, FOG = "rain", "snow", "fog"
WEATHERS: tuple[str, ...] = (RAIN, SNOW, FOG)

#: The states a verb gives an object in its setting (:attr:`Entity.state`, read by :mod:`app.language.states`):
#: in the water, swimming, floating or wading, or lying at full length on the ground.
SWIMMING, FLOATING, WADING, LYING = "swimming", "floating", "wading", "lying"
ENTITY_STATES: tuple[str, ...] = (SWIMMING, FLOATING, WADING, LYING)
#: The states of an object in the water: the layout stands it in the sea band of the sea shore.
IN_WATER_STATES: frozenset[str] = frozenset({SWIMMING, FLOATING, WADING})


@dataclass(frozen=True)
class Entity:
    """One object to draw, in order of first mention.

    ``label`` is the canonical object kind ("dog" for "puppies"); ``properties`` are the adjectives
    the user gave it ("lovely", "big", "blue"), grouped by kind in ``property_kinds``. ``state`` is what a verb
    says it is doing in the setting when the verb's place is the setting or the backdrop, not an object, so that no
    relation frame holds it (:mod:`app.language.states`): "swimming", "floating" or "wading" in the water ("a man
    swimming in the ocean"), "lying" on the ground ("a girl lying in the grass"); None: nothing said.
    """

    id: str
    label: str
    text: str
    properties: tuple[str, ...] = ()
    sentence: int = 0
    property_kinds: dict[str, tuple[str, ...]] = field(default_factory=dict, compare=False)
    state: str | None = None

    def to_dict(self) -> dict[str, object]:
        return record_of(self)


def entity_with_id(entities: Iterable[Entity], entity_id: str) -> Entity:
    """The entity of ``entities`` with id ``entity_id``; KeyError if there is none."""
    for e in entities:
        if e.id == entity_id:
            return e
    raise KeyError(entity_id)


def next_entity_id(label: str, taken: Iterable[str]) -> str:
    """The id of a new entity of ``label`` beside the ids ``taken``: "dog_1", "dog_2", ... ("teddy_bear_1").

    The number is one more than the highest an id of that label in ``taken`` has, so ids stay in order of
    creation and an id is not handed out again while a later one of its label stands (a scene with dog_1 and
    dog_3 gets dog_4). The one scheme for ids of new entities: descriptions, added objects, the scene stage."""
    base = "_".join(label.lower().split()) or "object"
    prefix = f"{base}_"
    numbers = [
        int(rest) for t in taken
        if t.startswith(prefix) and (rest := t[len(prefix):]).isascii() and rest.isdigit()
    ]
    return f"{prefix}{max(numbers, default=0) + 1}"


@dataclass(frozen=True)
class RelationFrame:
    """(Agent, Agent property, Verb, Relation, Theme, Theme property), Fig. 4.3.

    ``themes`` holds one entity id, or two for ``between``. The agent depends on its themes.
    """

    agent: str
    relation: Relation
    themes: tuple[str, ...]
    verb: str | None = None
    agent_properties: tuple[str, ...] = ()
    theme_properties: tuple[tuple[str, ...], ...] = ()
    sentence: int = 0

    @property
    def theme(self) -> str:
        return self.themes[0]

    def to_dict(self) -> dict[str, object]:
        return record_of(self)


@dataclass(frozen=True)
class CountChoice:
    """How many of one object a description draws and how that number was chosen (:mod:`app.language.counts`):
    as written, a plural's default, a quantity word's range, the solution of the comparisons it is in; ``capped``
    when the text asks for more than one description draws of one object."""

    label: str
    count: int
    ids: tuple[str, ...]
    how: str
    capped: bool = False

    def to_dict(self) -> dict[str, object]:
        return record_of(self)


@dataclass(frozen=True)
class NotDrawn:
    """A word of a description that names no object to draw, and why, in words for the user ("food": "too
    general to draw: name the food"). The fidelity report lists these beside the labels without a picture, so
    a word left out is never silently lost."""

    word: str
    why: str
    sentence: int = 0

    def to_dict(self) -> dict[str, object]:
        return record_of(self)


@dataclass(frozen=True)
class Facing:
    """Which way the text turns one object (:mod:`app.language.facing`): towards the entity ``toward`` ("a horse
    faces the boy"), away from it when ``away`` ("a cat turned away from the dog"), or to a ``side`` of the
    picture, "left" or "right" ("a man looking to the left"). Not a place: the layout keeps it by the side the
    object is drawn facing."""

    agent: str
    toward: str | None = None
    away: bool = False
    side: str | None = None
    verb: str | None = None
    sentence: int = 0

    def to_dict(self) -> dict[str, object]:
        return record_of(self)


@dataclass(frozen=True)
class Description:
    """What the language stage reads from one description."""

    text: str
    entities: tuple[Entity, ...]
    frames: tuple[RelationFrame, ...]
    context: str | None = None  # an explicitly named context, one of CONTEXTS
    sentences: tuple[str, ...] = ()
    counts: tuple[CountChoice, ...] = ()
    not_drawn: tuple[NotDrawn, ...] = ()  # words read but left out of the scene, each with its reason
    facings: tuple[Facing, ...] = ()  # which way the text turns objects (towards, away from, a side)
    outdoors: bool = False  # the text says the scene is outside (the weather, "outdoors"): not a room
    # the weather the text names ("in the rain", "a snowy slope"), one of WEATHERS, or None: nothing said
    weather: str | None = None
    # the backdrop nouns named, as written ("next to a green wall"): drawn by some contexts' backdrops, not others
    backdrop: tuple[str, ...] = ()

    def entity(self, entity_id: str) -> Entity:
        return entity_with_id(self.entities, entity_id)

    @property
    def names_setting(self) -> bool:
        """The text says where the scene is (a context, or out of doors): a backdrop to draw, with objects or
        alone ("an empty road at night")."""
        return self.context is not None or self.outdoors

    def to_dict(self) -> dict[str, object]:
        return {
            "text": self.text,
            "context": self.context,
            "entities": [e.to_dict() for e in self.entities],
            "frames": [f.to_dict() for f in self.frames],
            "sentences": list(self.sentences),
            "counts": [c.to_dict() for c in self.counts],
            "not_drawn": [n.to_dict() for n in self.not_drawn],
            "facings": [f.to_dict() for f in self.facings],
            "outdoors": self.outdoors,
            "weather": self.weather,
            "backdrop": list(self.backdrop),
        }


class EditKind(StrEnum):
    """Scene tuning events of Table 4.1 plus add / remove / undo."""

    CHANGE_IMG = "change_img"
    ZOOM_IN = "zoom_in"
    ZOOM_OUT = "zoom_out"
    MOVE = "move"
    ADD = "add"
    REMOVE = "remove"
    UNDO = "undo"


@dataclass(frozen=True)
class EditCommand:
    """One edit in words, read into a tuning event.

    ``target`` is the label (or entity id) the edit names; ``factor`` scales size for zoom;
    ``offset`` is a move in canvas fractions (dx, dy; y down); ``relation``/``theme`` place the target
    relative to another object ("put the cat on the sofa", "add a bird above the dog");
    ``new_entities`` carries the objects an ``add`` introduces ("add two birds": two), ``new_entity`` the first.
    """

    kind: EditKind
    text: str
    target: str | None = None
    factor: float | None = None
    offset: tuple[float, float] | None = None
    relation: Relation | None = None
    theme: str | None = None
    new_entities: tuple[Entity, ...] = ()

    @property
    def new_entity(self) -> Entity | None:
        return self.new_entities[0] if self.new_entities else None

    def to_dict(self) -> dict[str, object]:
        return {
            "kind": self.kind.value,
            "text": self.text,
            "target": self.target,
            "factor": self.factor,
            "offset": list(self.offset) if self.offset else None,
            "relation": self.relation.value if self.relation else None,
            "theme": self.theme,
            "new_entity": self.new_entity.to_dict() if self.new_entity else None,
            "new_entities": [e.to_dict() for e in self.new_entities],
        }
