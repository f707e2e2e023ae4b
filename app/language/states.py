"""What a verb says an object is doing in the setting: swimming in the sea, lying on the grass (issue 12).

A relation to a setting or a backdrop is dropped (the setting is no object to place against): "a man swimming in
the ocean" gave the sea shore and a man, nothing of the swimming, and was drawn standing on the sand; "a girl lying
in the grass" stood in the field. The verb's place is not a relation, but what it makes of the object is a fact
the later stages can draw: the object's ``state`` (:attr:`app.language.model.Entity.state`):

- ``"swimming"`` / ``"floating"`` / ``"wading"``: a verb of :data:`WATER_VERBS` with its place (the object of
  in, on, into, through, across) one of :data:`WATER_PLACES` ("two ducks swimming in a pond", "a swan floating on
  the water", "a boy wading in the sea"); a verb of :data:`SWIM_ANYWHERE` with no place named at all ("two ducks
  swim toward a girl": the sea shore, when the text names no setting); not a verb with an object of its own ("a
  man paddling a canoe in the water" paddles the canoe);
- ``"lying"``: a verb of :data:`LYING_VERBS` with its place one of :data:`GROUND_PLACES` ("a man laying on the
  ground", "a dog sleeping on the floor", "a woman lying in a field").

Water named as a place ("a boat on the water", "a dog jumping into the water") is the sea shore when the text
names no setting (:func:`water_setting`); water as a thing's content or a verb's object ("a glass of water",
"drinking water") is not.
"""

from __future__ import annotations

from collections.abc import Sequence

from app.language import lexicon as lx
from app.language.facing import verb_agent, with_conjuncts
from app.language.mentions import Mention, mention_at
from app.language.model import FLOATING, LYING, SWIMMING, WADING
from app.language.nlp import Doc, Span, Token

#: Verbs of being in the water, by the state each gives (lemmas).
WATER_VERBS: dict[str, str] = {
    "swim": SWIMMING, "paddle": SWIMMING, "bathe": SWIMMING, "splash": SWIMMING, "dive": SWIMMING,
    "float": FLOATING, "drift": FLOATING, "bob": FLOATING,
    "wade": WADING,
}
#: Verbs of being in the water with no place named: in the water all the same (floating, drifting and paddling
#: are also done in the air or by a boat's crew).
SWIM_ANYWHERE: frozenset[str] = frozenset({"swim", "wade", "bathe"})
#: Verbs of lying down (a prefix of the lemma or the word: "lying", "laying", "lies", "sleeping", "napping").
LYING_VERBS: tuple[str, ...] = ("lie", "lay", "lying", "sleep", "asleep", "nap", "doze", "dozing", "snooz", "sprawl",
                                "reclin", "sunbath")
#: Settings and backdrops one is in the water of (the mentions' labels).
WATER_PLACES: frozenset[str] = frozenset(
    {"water", "pond", "lake", "river", "stream", "sea", "ocean", "bay", "lagoon", "surf", "wave", "waves", "harbor",
     "harbour", "marina"})
#: Settings and backdrops one lies on at full length.
GROUND_PLACES: frozenset[str] = frozenset(
    {"ground", "grass", "sand", "beach", "floor", "field", "lawn", "dirt", "carpet", "snow", "meadow", "shore",
     "yard", "grassland", "pasture", "mud", "dune", "flooring", "carpeting"})
#: The prepositions that name the place the verb happens in.
PLACE_PREPOSITIONS: frozenset[str] = frozenset({"in", "on", "into", "through", "across", "onto", "upon", "atop"})


def _place(tok: Token, mentions: Sequence[Mention]) -> Mention | None:
    """The setting or backdrop named as the place of the verb ``tok`` (the object of one of its prepositions of
    :data:`PLACE_PREPOSITIONS`), or None."""
    for prep in tok.children:
        if prep.dep_ != "prep" or prep.lower_ not in PLACE_PREPOSITIONS:
            continue
        for pobj in prep.children:
            m = mention_at(mentions, pobj.i)
            if pobj.dep_ == "pobj" and m is not None and m.kind in ("context", "backdrop"):
                return m
    return None


def _agent(tok: Token, mentions: Sequence[Mention]) -> Mention | None:
    """The one the verb ``tok`` is said of: its subject, or for a participle tagged a noun the subject misread as
    its modifier (:func:`_tagged_noun`)."""
    if not _tagged_noun(tok):
        return verb_agent(tok, mentions)
    return next((m for c in tok.children if c.dep_ in SUBJECT_MODIFIERS and (m := mention_at(mentions, c.i))
                 is not None), None)


def _animate_agent(tok: Token, mentions: Sequence[Mention]) -> bool:
    """Whether the one the verb ``tok`` is said of is a person or an animal."""
    agent = _agent(tok, mentions)
    return agent is not None and agent.kind == "object" and agent.label in lx.ANIMATE_LABELS


def _on_a_thing(tok: Token, mentions: Sequence[Mention]) -> bool:
    """Whether the verb ``tok`` (or its particle: "laying down on a bed") names a thing it happens on or in (a
    preposition of :data:`PLACE_PREPOSITIONS` with a named object: "on a bed", "in a basket", "on top of a car",
    "inside of a bag"; not "in front of the fire")."""
    def named(pobj: Token, depth: int = 0) -> bool:
        if mention_at(mentions, pobj.i) is not None:
            return True
        # "on top of a car", "on top of the hood of a car": the car (a part or a surface word, then "of")
        # ("in front of the fire" is beside it)
        return depth < 3 and (pobj.lower_ in _SURFACE_WORDS or pobj.lemma_.lower() in lx.PART_NOUNS) and any(
            of.lower_ == "of" and any(c.dep_ == "pobj" and named(c, depth + 1) for c in of.children)
            for of in pobj.children)

    heads = [tok, *(c for c in tok.children if c.dep_ in ("prt", "advmod"))]
    return any(prep.dep_ == "prep" and (prep.lower_ in PLACE_PREPOSITIONS or (
        prep.lower_ == "of" and head.lower_ in _SURFACE_WORDS)) and any(  # ("inside of a bag": an adverb's "of")
        c.dep_ == "pobj" and named(c) for c in prep.children) for head in heads for prep in head.children)


#: Nouns of a compound preposition that put the thing on or in what follows "of" ("on top of", "inside of").
_SURFACE_WORDS = frozenset({"top", "inside"})


def _names_a_place(tok: Token) -> bool:
    """Whether the verb ``tok`` has a place of any kind: a preposition of :data:`PLACE_PREPOSITIONS` with its
    object."""
    return any(prep.dep_ == "prep" and prep.lower_ in PLACE_PREPOSITIONS
               and any(c.dep_ == "pobj" for c in prep.children) for prep in tok.children)


#: The dependencies a subject misread as a modifier of its participle has ("dog swimming": compound; "puppy
#: napping": amod), or as the subject of a verb the tagger took for a plural noun ("a tabby cat naps").
SUBJECT_MODIFIERS = ("compound", "amod", "nsubj")
#: Verbs of lying the tagger may take for plural nouns after their subject ("a kitten sleeps under a table").
MISTAGGED_LYING_VERBS = frozenset({"naps", "sleeps", "dozes", "snoozes", "nap", "sleep"})  # ("a cat and a dog sleep")


def _tagged_noun(tok: Token) -> bool:
    """Whether ``tok`` is a participle the tagger read as a noun after its subject, the subject made its compound
    ("A dog swimming in a river": "dog" a compound of the noun "swimming") or its adjective ("a puppy napping on the
    grass": "puppy" an amod of the noun "napping")."""
    return tok.pos_ == "NOUN" and (tok.lower_.endswith("ing") or tok.lower_ in MISTAGGED_LYING_VERBS) and any(
        c.dep_ in SUBJECT_MODIFIERS for c in tok.children)


def _lemma(tok: Token) -> str:
    """The verb's lemma; for a participle tagged a noun, the word less its ending ("swimming" -> "swim")."""
    if not _tagged_noun(tok):
        return tok.lemma_.lower()
    low = tok.lower_
    stems = (low[:-3], low[:-4], low[:-3] + "e")  # "floating", "swimming", "wading"
    return next((st for st in stems if st in WATER_VERBS), low)


def verb_state(tok: Token, mentions: Sequence[Mention]) -> str | None:
    """The state the verb ``tok`` gives its agent by the place it names (see the module docstring), or None."""
    if tok.pos_ not in ("VERB", "AUX") and not _tagged_noun(tok):
        return None
    if any(c.dep_ == "dobj" for c in tok.children):
        return None
    place = _place(tok, mentions)
    lemma, low = _lemma(tok), tok.lower_
    if place is None:
        # swimming needs water: with no place named at all it is in the water all the same ("two ducks swim
        # toward a girl"); a place that is a thing keeps it there ("a fish swimming in a bowl")
        if lemma in SWIM_ANYWHERE and not _names_a_place(tok):
            return WATER_VERBS[lemma]
        # lying with nothing named to lie on or in is lying on the ground: "a dog lying next to a tree", "a man
        # sleeping under a tree" (one on a bed, in a basket or on a towel is the seating's, or laid where the towel
        # would be: app.scene); said of a person or an animal only ("a phone lying on its side" is a phone)
        if (lemma.startswith(LYING_VERBS) or low.startswith(LYING_VERBS)) and not _on_a_thing(tok, mentions) and (
                _animate_agent(tok, mentions)):
            return LYING
        return None
    if lemma in WATER_VERBS and place.label in WATER_PLACES:
        return WATER_VERBS[lemma]
    if (lemma.startswith(LYING_VERBS) or low.startswith(LYING_VERBS)) and place.label in GROUND_PLACES:
        return LYING
    return None


def sentence_states(sent: Span, mentions: Sequence[Mention]) -> dict[str, str]:
    """The state of each entity a verb of the sentence puts in the water or lays on the ground (by entity id; the
    first verb that says one wins): its subject, the noun a participle hangs on, and the subjects joined to it."""
    out: dict[str, str] = {}
    for tok in sent:
        state = verb_state(tok, mentions)
        if state is None:
            continue
        agent = _agent(tok, mentions)
        if agent is None or agent.kind not in ("object", "pronoun"):
            continue
        for eid in _joined_agents(tok, agent, mentions):
            out.setdefault(eid, state)
    return out


def _joined_agents(verb: Token, agent: Mention, mentions: Sequence[Mention]) -> list[str]:
    """The entities a verb of lying (or swimming) is said of: its agent and the subjects joined to it; for a
    participle after the last of nouns joined by "and" (or a verb the tagger took for a noun there), all of them:
    "a dog and a cat laying next to each other" (the parse hangs "laying" on the cat alone, and the dog stood), "a
    boy, a girl and a puppy sleeping by the fire", "a kitten and a puppy sleep" ("sleep" a noun joined to the
    kitten, "puppy" its compound)."""
    doc = verb.doc
    out = with_conjuncts(doc, agent, mentions)
    if verb.dep_ == "acl":
        tok = doc[agent.head]
    elif _tagged_noun(verb):
        tok = verb
    else:
        return out
    while tok.dep_ in ("conj", "appos") and tok.head.i < tok.i:
        tok = tok.head
        m = mention_at(mentions, tok.i)
        if m is not None and m.kind in ("object", "pronoun"):
            out.extend(e for e in with_conjuncts(doc, m, mentions) if e not in out)
    return out


def water_setting(doc: Doc, mentions: Sequence[Mention]) -> bool:
    """Whether the text names water as a place ("on the water", "into the water": the object of a preposition of
    :data:`PLACE_PREPOSITIONS`): the sea shore, when no setting is named. "A glass of water", "drinking water",
    "a water bottle" name water as no place."""
    for m in mentions:
        if m.kind != "backdrop" or m.label != "water":
            continue
        head = doc[m.head]
        if head.dep_ == "pobj" and head.head.lower_ in PLACE_PREPOSITIONS:
            return True
    return False


__all__ = ["sentence_states", "verb_state", "water_setting"]
