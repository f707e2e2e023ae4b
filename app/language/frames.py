"""Passes 3 and 4 of the description parser: relation frames from the relation phrases and the dependency parse.

Relation phrases are matched from :mod:`app.language.relations` (longest match). The theme is the object phrase
that follows (and every phrase conjoined with it: conjunctions distribute); the agent is found by climbing the
dependency tree from the phrase: a noun it modifies, else the subject of the verb it modifies (copula, participle,
relative clause, "there is"), else the nearest object before it. "each other" relates the members of the agent
group (each to the one before it, so the dependency relation matrix stays acyclic); "between A and B" keeps two
themes; "A with B on it" makes B the agent. A relation whose theme is a context or backdrop noun gives no frame ("a
dog in a room"). A verb with a relation of its own and a direct object gives one too ("a boy riding a horse").
The theme is the thing possessed, not its owner ("on someone's bed"); a thing held against the holder's body is
placed on the holder ("a cat holding a bird under its paw"); many on, in or under many is each on one ("people
riding motorcycles"), and many held by many each in one hand ("two boys with umbrellas"); "in a hat" is wearing
it. A general word, a place or anything else not drawn is no theme.

Each agent x theme pair gives one (Agent, Agent property, Verb, Relation, Theme, Theme property) frame, Fig. 4.3.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

from app.language import lexicon as lx
from app.language.in_hand import WITH_HELD, WITH_IN_MOUTH
from app.language.mentions import NOUN_POS, Mention, joined_by_and, layer_of, lemma, mention_at, misread_verb
from app.language.mentions import lemma as word_lemma  # (where a local "lemma" names a verb's lemma)
from app.language.model import Relation, RelationFrame
from app.language.nlp import Doc, Span, Token  # spaCy's types: imported there, torch hidden
from app.language.reference import Discourse
from app.language.relations import (
    AT_AIMED_VERBS,
    AT_HAND_VERBS,
    CARRIED_PEOPLE,
    HELD_OVERHEAD,
    HOLD_VERBS,
    POSSESSIVES,
    VERB_RELATIONS,
    PhraseMatch,
    match_phrases,
)
from app.language.states import LYING_VERBS, MISTAGGED_LYING_VERBS
from app.language.worn import worn_frames

_SUBJECT_DEPS = {"nsubj", "nsubjpass", "csubj", "expl"}
#: Marks passed over between a relation phrase and its object, whatever the tagger calls them ("on a [pillow").
_STRAY_MARKS = frozenset("[]\"'`-(*{}")


#: Nouns after a relation word that name a direction, not a place: what follows is not where the agent is.
_NO_PLACE_NOUNS = frozenset({"direction", "directions", "way"})


def _themes_after(doc: Doc, pos: int, end: int, mentions: Sequence[Mention],
                  stops: frozenset[int] = frozenset()) -> list[Mention]:
    """The object phrase right after a relation phrase, and the phrases conjoined with it."""
    i = pos
    found: list[Mention] = []
    while i < end:
        m = mention_at(mentions, i)
        if m is not None:
            m = _possessed(doc, m, mentions)
            found.append(m)
            i = m.end
            nxt = mention_at(mentions, i)
            if nxt is not None and nxt.start == i and joined_by_and(doc, m, nxt):
                continue  # "full of chairs benches and a bed": a list said without its commas
            # conjoined: "A and B", "A, B and C"
            if i < end and doc[i].lower_ in ("and", "or", ",", "&"):
                k = i + 1
                if k < end and doc[k].lower_ in ("and", "or"):
                    k += 1
                nxt = mention_at(mentions, k) or mention_at(mentions, _skip_pre(doc, k, end))
                if nxt is not None and doc[nxt.head].dep_ in ("nsubj", "nsubjpass"):
                    break  # "on the street and a person is standing": a new clause, not a second theme
                if nxt is not None and nxt.start >= k and nxt.end not in stops:
                    i = nxt.start
                    continue
            break
        t = doc[i]
        if i in stops or (t.pos_ in NOUN_POS and t.lower_ in _NO_PLACE_NOUNS):
            break  # "in the direction of the toilet", "on the way to a bus": no place of the agent
        if t.pos_ in ("DET", "ADJ", "NUM", "ADV", "PART", "SPACE") or t.lower_ in ("of", "the", "-") or (
            t.pos_ in NOUN_POS and (lemma(t) in lx.NON_ENTITY_NOUNS | set(lx.GROUP_NOUNS) | lx.PART_NOUNS
                                    or layer_of(doc, i))
        ) or (t.pos_ == "PRON" and t.lower_ in POSSESSIVES) or (t.text in _STRAY_MARKS) or (
            t.dep_ == "poss" and t.head.i > i  # a possessor not drawn: "on someone's bed"
        ) or (
            # left over from a part noun ("the exhaust pipe of") or a material ("a black leather hot dog")
            t.pos_ in NOUN_POS and (t.dep_ in ("compound", "nmod") or lemma(t) in lx.MATERIAL_NOUNS)
        ):
            i += 1
            continue
        break
    return found


def _possessed(doc: Doc, m: Mention, mentions: Sequence[Mention]) -> Mention:
    """ "On someone's bed", "next to the cat's bowl": the theme is the thing possessed, not its possessor (unless
    that is no object: "on the man's shoulder" is on the man)."""
    head = doc[m.head]
    if head.dep_ != "poss" or head.head.i <= head.i:
        return m
    owned = mention_at(mentions, head.head.i)
    return owned if owned is not None and owned is not m and owned.kind == "object" else m


def _skip_pre(doc: Doc, k: int, end: int) -> int:
    while k < end and doc[k].pos_ in ("DET", "ADJ", "NUM", "ADV"):
        k += 1
    return k


def _subject_of(verb: Token, mentions: Sequence[Mention]) -> tuple[Mention | None, bool]:
    """The subject mention of a verb; (mention, found_verb_frame)."""
    subj = None
    for c in verb.children:
        if c.dep_ in _SUBJECT_DEPS:
            subj = c
            break
    if subj is not None:
        if subj.dep_ == "expl" or subj.lower_ in ("that", "which", "who", "what"):
            if subj.dep_ == "expl":
                for c in verb.children:
                    if c.dep_ in ("attr", "dobj", "nsubj") and c.i != subj.i:
                        m = mention_at(mentions, c.i)
                        if m is not None:
                            return m, True
                return None, True
            # relative pronoun: the noun the relative clause modifies, the one right before the pronoun where
            # the parse hangs the clause further back ("a man petting his dog that is sitting on a couch": the
            # dog sits there; "who" only for a person or an animal)
            if verb.dep_ == "relcl":
                near = mention_at(mentions, subj.i - 1) if subj.i > 0 else None
                if near is not None and near.kind == "object" and (
                    subj.lower_ != "who" or lx.canonical_label(near.label) in lx.ANIMATE_LABELS
                ):
                    return near, True
                return mention_at(mentions, verb.head.i), True
            return None, True
        m = mention_at(mentions, subj.i)
        return m, True
    return None, False


#: Relation phrases that relate the things of their clause to one another ("two cups side by side").
_RECIPROCAL_PHRASES = frozenset({"side by side"})


#: Verbs of seeing: their object is somewhere the seer need not be.
_SEEING_VERBS = frozenset({"watch", "see", "observe", "eye", "view", "admire", "study", "spot", "notice", "photograph",
                           "film", "paint", "draw", "sketch"})


#: Verbs of moving a thing along with oneself: the path phrase after the thing moved is the thing's.
_CONVEYING_VERBS = frozenset({"drive", "steer", "push", "pull", "tow", "wheel", "roll", "drag"})


def _rides_it(m: Mention, match: PhraseMatch, themes: Sequence[Mention]) -> bool:
    """Whether "on" a mount right after a person is that person's, though the person is another phrase's theme:
    "a dog next to a woman on a horse", "a girl on a bike next to a boy on a bike" (the boy rides the second bike)."""
    return (match.relation is Relation.ON and not match.inverse and m.kind == "object" and m.end == match.start
            and m.label in lx.PERSON_LABELS and bool(themes)
            and all(t.kind == "object" and t.label in lx.RIDDEN_CARRIERS for t in themes))


def _find_agent(doc: Doc, sent: Span, match: PhraseMatch, themes: Sequence[Mention],
                mentions: Sequence[Mention], theme_heads: set[int]) -> tuple[Mention | None, Token | None]:
    """Climb the dependency tree from the relation phrase to the agent (and the verb, if any)."""
    theme_ids = {id(t) for t in themes}
    fronted = None if match.inverse else _fronted_agent(doc, sent, match, themes, mentions, theme_ids)
    if fronted is not None:
        return fronted
    said_of = doc[match.start - 1] if match.start > sent.start else None
    if said_of is not None and said_of.pos_ == "NOUN" and mention_at(mentions, said_of.i) is None and (
        lx.not_drawn_why(word_lemma(said_of)) in (lx.NotDrawnKind.PICTURE, lx.NotDrawnKind.ABSTRACT)
        and said_of.dep_ == "pobj" and said_of.head.lower_ in ("at", "to", "toward", "towards")
        and said_of.head.head.lemma_.lower() in lx.LOOK_VERBS
    ):
        # "a man pointing to a baby's picture on a board", "looking at the price on a sign": the phrase right after
        # what is looked or pointed at, which is not drawn, says where that is, not where the one looking is
        return None, None
    rider = next((m for m in mentions if m.end == match.start and id(m) not in theme_ids), None)
    if rider is not None and _rides_it(rider, match, themes):
        return rider, None  # "a cat sits beside a boy on a bicycle", the phrase parsed as the verb's: the boy's
    tok = doc[match.start]
    verb: Token | None = None
    before = doc[match.start - 1] if match.start > sent.start else None
    held_by = mention_at(mentions, before.i) if before is not None else None
    if match.inverse and before is not None and before.pos_ == "NOUN" and (
        (held_by is None and lx.not_drawn_why(lemma(before)) is not None)
        or (held_by is not None and held_by.kind in ("context", "backdrop"))
    ):
        # "a player in a stadium full of people", "a man in a room full of boxes": they fill the place, which is
        # not drawn, not the one in it
        return None, None
    for _ in range(8):
        h = tok.head
        if h.i == tok.i:  # the root is its own head
            break
        if h.i >= match.start and h.i < match.end:
            tok = h
            continue
        m = mention_at(mentions, h.i)
        if m is not None and id(m) not in theme_ids and m.kind in ("object", "pronoun") and (
            h.i not in theme_heads or (match.inverse and m.end == match.start and verb is None)
            or _rides_it(m, match, themes)
        ):
            # (an inverse phrase right after a noun says what that noun holds, though it is another phrase's
            # theme: "a person in a bathtub full of oranges" - the bathtub is full of them; and it is that noun's,
            # not what the noun comes with: "a table with a bowl filled with apples" has the apples in the bowl)
            if match.inverse and m.end == match.start:
                return m, verb
            user = _user_on_seat(doc, h, match, themes, mentions, theme_ids)
            if user is not None:
                return user, h.head
            wearer = _wearer_instead(doc, tok, m, mentions, theme_ids)
            if wearer is not None:
                return wearer, verb or tok  # (the -ing form is the wearer's verb, though tagged a noun)
            return _with_owner_instead(doc, m, themes, mentions, theme_heads), verb
        if h.pos_ in ("VERB", "AUX"):
            verb = verb or h
            if h.lemma_.lower() in _SEEING_VERBS:
                # "a cat watches a goldfish in a bowl": a place right after what is seen says where that is (the
                # one who watches is not in the bowl)
                seen = next((c for c in h.children if c.dep_ == "dobj" and c.i < match.start), None)
                m = mention_at(mentions, seen.i) if seen is not None else None
                if m is not None and id(m) not in theme_ids and m.kind == "object" and m.end == match.start:
                    return m, verb
            if h.lemma_.lower() == "ride" and match.relation is Relation.ON and not match.inverse and (
                doc[match.start].head.i == h.i
            ):
                # "a man riding a skateboard on a ramp", "a vase riding a sandwich on a ramp": what is ridden is on
                # the surface, the rider on it (the ridden thing is right before the phrase)
                ridden = next((c for c in h.children if c.dep_ == "dobj" and c.i < match.start), None)
                m = mention_at(mentions, ridden.i) if ridden is not None else None
                if m is not None and id(m) not in theme_ids and m.kind == "object" and m.end == match.start:
                    return m, verb
            if h.lemma_.lower() in _CONVEYING_VERBS and not match.inverse:
                # "a dog drives a truck past a hydrant", "a man pushes a cart through a door": the way the
                # vehicle goes is the vehicle's (its driver goes with it, in or beside it)
                moved = next((c for c in h.children if c.dep_ == "dobj" and c.i < match.start), None)
                m = mention_at(mentions, moved.i) if moved is not None else None
                if m is not None and id(m) not in theme_ids and m.kind == "object" and (
                    doc[match.start].head.i == h.i
                ):
                    return m, verb
            if h.lemma_.lower() in lx.PLACEMENT_VERBS:
                # "someone has placed a chair next to a toilet": the thing placed is where the phrase says,
                # not the one who placed it
                placed = next((c for c in h.children if c.dep_ == "dobj" and c.i < match.start), None)
                m = mention_at(mentions, placed.i) if placed is not None else None
                if m is not None and id(m) not in theme_ids and m.kind == "object":
                    return m, verb
                if placed is not None and (m is None or m.kind != "object") and placed.pos_ == "NOUN" and (
                    doc[match.start].head.i in (h.i, placed.i) and lemma(placed) not in lx.BODY_PARTS
                ):
                    # "putting a decoration on a meter": what is put is not drawn, and the one putting it is not on
                    # the meter (a body part put somewhere is its owner's: "a cat resting its head on a book")
                    return None, verb
            if match.relation is Relation.ON and not match.inverse and themes and (
                all(t.label in _WORK_SURFACES for t in themes) or h.lemma_.lower() in _CUTTING_VERBS
            ):
                # "a man cutting a cake on a table", "a cook stirring a pot on a stove": what the hands work on
                # stands on the table or the stove, which the one working does not get on
                worked = next((c for c in h.children if c.dep_ == "dobj" and c.i < match.start), None)
                m = mention_at(mentions, worked.i) if worked is not None else None
                if m is not None and id(m) not in theme_ids and m.kind == "object" and m.end == match.start:
                    return m, verb
            subj, _ = _subject_of(h, mentions)
            if subj is not None and id(subj) not in theme_ids and subj.kind in ("object", "pronoun"):
                return subj, verb
            if h.dep_ in ("acl", "relcl"):
                m = mention_at(mentions, h.head.i)
                if m is not None and id(m) not in theme_ids and m.kind in ("object", "pronoun"):
                    return _wearer_instead(doc, h, m, mentions, theme_ids) or _actor_instead(
                        doc, h, m, mentions, theme_ids), verb
            if h.dep_ == "ROOT" and not any(c.dep_ in _SUBJECT_DEPS for c in h.children):
                for c in h.children:
                    # "put the cat on the sofa" (object before the phrase); "on the sofa sits a cat",
                    # "next to the tree is a bench" (phrase fronted, agent after the verb)
                    fronted = match.start < h.i < c.i and c.dep_ in ("dobj", "attr")
                    if (c.dep_ == "dobj" and c.i < match.start) or fronted:
                        m = mention_at(mentions, c.i)
                        if m is not None and id(m) not in theme_ids and m.kind == "object":
                            return m, verb
        tok = h
    # fallback: the nearest object before the phrase, preferring one not itself a theme
    before = [
        m for m in mentions if m.end <= match.start and m.kind in ("object", "pronoun") and id(m) not in theme_ids
    ]
    free = [m for m in before if m.head not in theme_heads]
    pick = free[0] if free else (before[-1] if before else None)
    if verb is None:
        verb = next((t for t in doc[sent.start : match.start] if t.pos_ in ("VERB", "AUX")), None)
    return pick, verb


#: Verbs that say where a thing is, after a relation phrase put first ("next to it is a clock", "on the rug
#: sleeps a cat").
_THERE_VERBS = frozenset({"be", "stand", "sit", "lie", "lay", "hang", "rest", "sleep", "wait", "perch", "grow",
                          "float", "hover", "fly", "sprawl"})


def _user_on_seat(doc: Doc, used: Token, match: PhraseMatch, themes: Sequence[Mention], mentions: Sequence[Mention],
                  theme_ids: set[int]) -> Mention | None:
    """The one who reads, eats or holds a thing, for a seat after it: "a man reads a newspaper on a park bench",
    "a girl eating an apple on the sofa" (the parse hangs the phrase on the thing in the hands, which is not on
    the bench: he is, holding it). None when the phrase is not "on" / "in" a seat (:data:`_SEATS`) right after the
    object of such a verb (:data:`~app.language.relations.AT_HAND_VERBS`, holding)."""
    verb = used.head
    if (match.relation not in (Relation.ON, Relation.IN) or match.inverse or used.dep_ != "dobj"
            or verb.pos_ not in ("VERB", "AUX") or not themes or not all(t.label in _SEATS for t in themes)):
        return None
    word = verb.lemma_.lower()
    if word not in AT_HAND_VERBS and word not in HOLD_VERBS:
        return None
    subj, _ = _subject_of(verb, mentions)
    if subj is None and verb.dep_ in ("acl", "relcl"):
        subj = mention_at(mentions, verb.head.i)
    if subj is None or id(subj) in theme_ids or subj.kind not in ("object", "pronoun"):
        return None
    return subj


def _fronted_agent(doc: Doc, sent: Span, match: PhraseMatch, themes: Sequence[Mention],
                   mentions: Sequence[Mention], theme_ids: set[int]) -> tuple[Mention, Token] | None:
    """The thing a relation phrase put first locates, read off the words: "a vase stands on a shelf and next to
    it is a clock", "... and near it are two books", "Behind the house stands a tree": the phrase begins the
    sentence or a clause ("and", a comma), its theme is followed right away by a verb of being somewhere and
    then by the thing (after its article, number or adjectives). The small model often parses the clause after
    "and" wrongly ("near" joined to the first clause's "on", "it" the subject of "are"), so the parse is not
    asked; an agent found so is the thing after the verb, not the first clause's subject."""
    prev = doc[match.start - 1] if match.start > sent.start else None
    if not themes or (prev is not None and prev.lower_ not in ("and", ",", ";")):
        return None
    end = max(t.end for t in themes)
    if end >= sent.end:
        return None
    verb = doc[end]
    if verb.pos_ not in ("VERB", "AUX") or verb.lemma_.lower() not in _THERE_VERBS:
        return None
    k = end + 1
    while k < sent.end and (doc[k].pos_ in ("DET", "ADJ", "NUM", "ADV") and mention_at(mentions, k) is None):
        k += 1
    m = mention_at(mentions, k) if k < sent.end else None
    if m is None or m.kind != "object" or id(m) in theme_ids or m.start < end + 1:
        return None
    return m, verb


def _actor_instead(doc: Doc, participle: Token, m: Mention, mentions: Sequence[Mention],
                   theme_ids: set[int], *, from_inside: bool = False) -> Mention:
    """ "a cat on a desk lying next to a keyboard", "men sitting by tables working on laptops": the tagger hangs an
    active participle on the nearest noun, but a thing (the desk, the tables) does not lie or work; when that noun
    is the object of a preposition whose own holder is a person or an animal, the participle is that one's. A
    passive participle stays ("a cat on a desk covered with papers": the desk is covered), and so does an active
    one on a thing whose holder is a thing too ("a car on a road leading to a town"). ``from_inside``: also when
    the holder is inside the thing (a car does not hold a dog: "a woman sitting in a car holding a dog")."""
    if participle.tag_ != "VBG" or _animate_word(doc, m) or doc[m.head].dep_ != "pobj":
        return m
    prep = doc[m.head].head
    if not from_inside and any(t.lower_ in _INSIDE_WORDS for t in doc[max(prep.i - 1, 0) : m.start]):
        return m  # "a cat inside a bag sitting on a bed": the bag sits there, the cat with it
    holder = prep.head
    if holder.pos_ == "ADV" and holder.dep_ in ("advmod", "prep") and holder.head.i < holder.i:
        holder = holder.head  # "a man next to a car holding an umbrella": the adverb of "next to" hangs on the man
    if prep.lower_ == "of" and holder.dep_ == "pobj" and mention_at(mentions, holder.i) is None:
        holder = holder.head.head  # "a lady in front of a store standing on a skateboard": the phrase's holder
    # (a thing that sits or stands somewhere is the one doing what is said next, in a sentence of the unexpected:
    # "hair dryers sitting at desks working on computers")
    posture = False
    for _ in range(4):  # up through the verbs the preposition hangs from ("men sitting by tables ...")
        found = mention_at(mentions, holder.i)
        if found is not None:
            ok = found.kind == "object" and id(found) not in theme_ids and (_animate_word(doc, found) or posture)
            return found if ok else m
        if holder.pos_ not in ("VERB", "AUX"):
            return m
        posture = posture or word_lemma(holder) in _POSTURE_VERBS
        subj, _ = _subject_of(holder, mentions)
        if subj is not None:
            ok = subj.kind == "object" and id(subj) not in theme_ids and (_animate_word(doc, subj) or posture)
            return subj if ok else m
        if holder.head.i == holder.i:
            return m
        holder = holder.head
    return m


_INSIDE_WORDS = frozenset({"in", "inside", "into", "within"})
#: Verbs (and their nouns) of contending: what they are "over" is what they contend for, not a thing below them.
_CONTENDING_VERBS = frozenset({"fight", "argue", "contend", "compete", "quarrel", "squabble", "bicker", "battle",
                               "struggle", "tussle", "scuffle", "feud", "clash", "haggle", "wrestle", "vie", "spar",
                               "dispute", "tug"})
#: Verbs of where one is (sitting at a desk, standing on a box): what is said after the place is the one's there.
_POSTURE_VERBS = frozenset({"sit", "stand", "lie", "lay", "rest", "perch", "kneel", "crouch", "wait", "squat"})


def _wearer_instead(doc: Doc, via: Token, m: Mention, mentions: Sequence[Mention],
                    theme_ids: set[int]) -> Mention | None:
    """ "A man wearing a tie typing on a laptop", "a dog with a hat skateboarding down a street": the parse hangs
    the -ing form on the worn thing, but a hat does not type or skate; the one wearing it (the subject of "wearing",
    or the thing "with" it) does. ``via``: the word the climb came up from to the worn thing. None when the
    thing is not worn so or the climb did not come through an -ing form."""
    worn = doc[m.head]
    return _wearer_of(doc, worn, via, mentions, theme_ids) if m.label in lx.WEARABLE_LABELS or (
        word_lemma(worn) in lx.WORN_NOUNS) else None


def _wearer_of(doc: Doc, worn: Token, via: Token, mentions: Sequence[Mention],
               theme_ids: set[int]) -> Mention | None:
    """The one wearing the worn thing at ``worn`` (drawn or not), when the climb came to it from the -ing form
    ``via`` (see :func:`_wearer_instead`); None otherwise."""
    if via.head.i != worn.i or not via.lower_.endswith("ing") or (
        via.dep_ not in ("acl", "relcl")
    ):
        return None
    by = worn.head
    if worn.dep_ == "dobj" and by.lemma_.lower() in lx.WEAR_VERBS:
        wearer = by.head if by.dep_ in ("acl", "relcl") else next(
            (c for c in by.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    elif worn.dep_ == "pobj" and (by.lower_ == "with" or (by.lower_ == "in" and word_lemma(worn) in lx.WORN_NOUNS)):
        wearer = by.head  # (one is "in" clothes, but a cat "in" a backpack is inside it)
    else:
        return None
    found = mention_at(mentions, wearer.i) if wearer is not None else None
    if found is None or found.kind not in ("object", "pronoun") or id(found) in theme_ids:
        return None
    return found


def _animate_word(doc: Doc, m: Mention) -> bool:
    """Is the mention a person or an animal, by its label (or its head word's)?"""
    label = m.label or lx.canonical_label(lemma(doc[m.head]))
    return lx.canonical_label(label) in lx.ANIMATE_LABELS


def _with_owner_instead(doc: Doc, m: Mention, themes: Sequence[Mention], mentions: Sequence[Mention],
                        theme_heads: set[int]) -> Mention:
    """ "A cake with candles on a table", "a plate with a donut next to a cup": a relation the parse hangs on what
    comes with a thing is said of the thing (the cake is on the table, its candles on it), when that thing is what
    the sentence is about (no other phrase's theme) and the relation's object is a thing of its own (not the
    owner's part: "a dog with a ball in its mouth")."""
    head = doc[m.head]
    prep = head.head
    if head.dep_ != "pobj" or prep.lower_ != "with" or not all(t.kind == "object" for t in themes):
        return m
    owner = mention_at(mentions, prep.head.i) if prep.head.i < prep.i else None
    if owner is None or owner is m or owner.kind != "object" or owner.head in theme_heads:
        return m
    return owner


def _with_clause(
    doc: Doc, sent: Span, match: PhraseMatch, mentions: Sequence[Mention], *, pronoun_theme: bool = False
) -> tuple[Mention, Mention] | None:
    """ "X with Y on it / inside": (agent Y, theme X) for a relation word with no object of its own."""
    nxt = doc[match.end] if match.end < sent.end else None
    if not pronoun_theme and nxt is not None and not (nxt.is_punct or nxt.pos_ in ("CCONJ", "SCONJ", "VERB", "AUX")):
        return None  # "with a bear on the other side": the relation has an object, just not a drawable one
    for k in range(match.start - 1, sent.start, -1):
        if doc[k].lower_ == "with":
            agent = next((m for m in mentions if m.start > k and m.end <= match.start and m.kind == "object"), None)
            # the object "with" belongs to in the parse ("a cake on a cake plate with a motorcycle on it": the
            # cake), else the last object before it
            owner = mention_at(mentions, doc[k].head.i) if doc[k].head.i < k else None
            theme = owner if owner is not None and owner.kind == "object" else next(
                (m for m in reversed(mentions) if m.end <= k and m.kind == "object"), None)
            if agent is not None and theme is not None:
                return agent, theme
            return None
    return None


def _with_setting(doc: Doc, sent: Span, match: PhraseMatch, mentions: Sequence[Mention]) -> bool:
    """Does the "X with Y <relation> it" before ``match`` hang on an outdoor setting ("a sign next to a street with
    a car driving over it": over the street)? Then "it" is the setting, and the relation gives no frame. Only for
    what a setting's ground holds (on, in, over it: "a bench in a park with a dog under it" is under the bench), and
    not a room: "a table in a kitchen with a cat on it" is on the table (nothing is on a kitchen)."""
    if match.relation not in (Relation.ON, Relation.IN, Relation.ABOVE):
        return False
    for k in range(match.start - 1, sent.start, -1):
        if doc[k].lower_ == "with":
            head = doc[k].head
            owner = mention_at(mentions, head.i) if head.i < k else None
            return owner is not None and owner.kind in ("context", "backdrop") and owner.label not in lx.SETTING_OBJECTS
    return False


def _entities_for(m: Mention) -> list[str]:
    return list(m.entity_ids)


def sentence_frames(doc: Doc, sent: Span, mentions: list[Mention], state: Discourse) -> list[RelationFrame]:
    """Passes 3-4: relation phrases of one sentence -> relation frames."""
    words = [t.lower_ for t in doc[sent.start : sent.end]]
    matches = [
        PhraseMatch(m.start + sent.start, m.end + sent.start, m.relation, m.inverse,
                    None if m.poss is None else m.poss + sent.start)
        for m in match_phrases(words)
    ]
    frames: list[RelationFrame] = []
    theme_heads: set[int] = set()
    planned: list[tuple[PhraseMatch, list[Mention]]] = []
    starts = frozenset(m.start for m in matches)
    for match in matches:
        if mention_at(mentions, match.start) is not None and match.poss is None:
            continue  # a relation word inside a noun phrase
        if match.end - match.start == 1 and doc[match.start].lower_ == "at" and _aimed_at(doc[match.start]):
            continue  # "a dog barking at a cat": where it barks, not where it is
        if match.poss is not None:
            pm = mention_at(mentions, match.poss)
            themes = [pm] if pm is not None else []
        else:
            # "between a car and a bus on the road": the second theme may be followed by another relation
            stops = frozenset() if match.relation is Relation.BETWEEN else starts
            themes = _themes_after(doc, match.end, sent.end, mentions, stops)
            if match.inverse:
                # "a shelf full of stuff": a class word after an inverse phrase that stands for things named
                # elsewhere (maybe that very shelf) says what fills or rings the thing, not a second thing to place;
                # one drawn as members of its own ("a fridge full of food") is placed as they are
                named = {e for m in mentions if m.label not in lx.GENERIC_NOUNS for e in m.entity_ids}
                themes = [t for t in themes if t.label not in lx.GENERIC_NOUNS or not set(t.entity_ids) & named]
        planned.append((match, themes))
        for t in themes:
            theme_heads.add(t.head)
    worked_on: Mention | None = None  # the thing of a "working on" phrase just read ("typing on a laptop")
    for k, (match, themes) in enumerate(planned):
        verb: Token | None = None
        if _places_the_setting(doc, match, mentions):
            continue
        holder = _holder_before(doc, match, planned[k - 1] if k else None, state)
        if holder is None and worked_on is not None and match.relation is Relation.ON and not match.inverse and (
            worked_on.end == match.start
        ):
            holder = worked_on  # "typing on a laptop on a table": the laptop is on the table, not the typist
        worked_on = None
        if holder is None:
            holder = _support_of_what_is_below(doc, match, planned[k - 1] if k else None)
        if themes and holder is not None:
            agent = holder  # "a cat in a handbag on top of a table": the handbag is on the table
        elif themes:
            agent, verb = _find_agent(doc, sent, match, themes, mentions, theme_heads - {t.head for t in themes})
            if len(themes) == 1 and themes[0].kind == "pronoun":
                if _with_setting(doc, sent, match, mentions):
                    continue  # "a boat on a lake with a duck swimming in it": in the lake, the setting
                pair = _with_clause(doc, sent, match, mentions, pronoun_theme=True)
                if pair is not None and themes[0].pronoun in ("he", "she") and pair[1].label in lx.WEARABLE_LABELS:
                    pair = None  # "a bus in a tiny hat with a kite above him": "him" is the bus, not its hat
                if pair is not None:  # "a toy horse with a teddy bear on top of it": "it" is the horse
                    agent, themes = pair[0], [pair[1]]
        else:
            # "a toilet and a shelf full of stuff": an inverse phrase with nothing drawn after it names what the
            # thing before it holds or is ringed by, which is not drawn; no relation to another thing
            # "a shelf with cups standing side by side": a phrase that relates things among themselves, said
            # with no thing after it, does not put them beside what they come with
            reciprocal = doc[match.start : match.end].text.lower() in _RECIPROCAL_PHRASES
            pair = None if match.inverse or reciprocal else _with_clause(doc, sent, match, mentions)
            if pair is None:
                continue
            agent, theme = pair
            themes = [theme]
        if agent is None:
            continue
        held = _held_object(doc, match, themes, verb, mentions)
        if held is not None:
            agent = held
        if verb is None:
            verb = _governing_verb(doc[agent.head], match)
        if verb is not None and verb.dep_ == "advmod" and verb.head.lower_ in _LYING_WORDS:
            verb = verb.head  # "a man fast asleep on a bench": "fast" tagged a verb, of "asleep"
        elif verb is None or word_lemma(verb) in _FALLING_ASLEEP or verb.lower_ in _FALLING_ASLEEP:
            verb = _lying_word(doc[agent.head], verb) or verb
        group = _conjoined(doc, agent, mentions, themes)
        relation = match.relation
        if relation is Relation.IN and match.end - match.start == 1 and verb is not None and (
            doc[match.start].head.i == verb.i and word_lemma(verb) in _PEERING_VERBS
        ):
            relation = Relation.NEXT_TO  # "a man looks in the oven", "peering into a fridge": at it, not inside
        into_head = doc[match.start].head
        if relation is Relation.IN and match.end - match.start == 1 and doc[match.start].lower_ == "into" and (
            word_lemma(into_head) in _INTO_AT_VERBS and mention_at(mentions, into_head.i) is None
        ):
            # "biting into an apple", "speaking into a microphone": at it, not inside (also where the tagger calls
            # the verb a plural noun: "a singer sings into a microphone")
            relation = Relation.NEXT_TO
        if relation is Relation.IN and match.inverse and word_lemma(doc[agent.head]) in lx.SURFACE_HOLDERS:
            relation = Relation.ON  # "a plate full of cookies", "a tray filled with cups": on it, not in it
        if relation is Relation.IN and not match.inverse and themes and all(t.label == "mirror" for t in themes):
            relation = Relation.IN_FRONT_OF  # "a man taking a selfie in a mirror": his reflection; he is before it
        if relation is Relation.IN and doc[match.start : match.end].text.lower() == "out of" and verb is not None:
            if word_lemma(verb) in lx.MAKING_VERBS:
                continue  # "a hat made out of bananas": what it is made of, no place
            if word_lemma(verb) in _OUT_OF_AT_VERBS:
                relation = Relation.NEXT_TO  # "a dog eating out of a bowl": at it, not in it
        if relation is Relation.ABOVE and doc[match.start : match.end].text.lower() == "over" and (
            word_lemma(doc[match.start].head) in _CONTENDING_VERBS
        ):
            relation = Relation.NEAR  # "two dogs fighting over a frisbee": it is what they fight for, at it, not below
        on_head = doc[match.start].head
        # (an -ing form tagged a noun has itself as its lemma: "typing" is the verb "type" all the same)
        on_verb = word_lemma(on_head) if word_lemma(on_head) in _WORKING_ON_VERBS | _CALL_ON_VERBS else next(
            (on_head.lower_[:-3] + e for e in ("", "e") if on_head.pos_ in NOUN_POS and on_head.lower_.endswith("ing")
             and on_head.lower_[:-3] + e in _WORKING_ON_VERBS | _CALL_ON_VERBS), None)
        # one talks "on" a phone or a laptop (the call), but on a bench one sits
        working = on_verb in _WORKING_ON_VERBS or (
            on_verb in _CALL_ON_VERBS and bool(themes) and all(t.label in lx.CALL_DEVICES for t in themes))
        if relation is Relation.ON and working and match.start == on_head.i + 1 and (
            (verb is not None and on_head.i == verb.i) or mention_at(mentions, on_head.i) is None
        ):
            # (also where the tagger calls the verb a plural noun: "a man chats on his cell phone")
            relation = Relation.NEXT_TO  # "a woman typing on a laptop": at it, her hands on it, not sitting on it
            # (a phone one talks on is at the ear, in the hand: a place said after it is the talker's, "talking on
            # a phone on a bench"; a laptop typed on stands where the phrase says)
            worked_on = themes[-1] if len(themes) == 1 and on_verb in _WORKING_ON_VERBS else None
            if verb is None:
                # the word is the verb all the same: its frame says what is done ("chats": a phone in the hand)
                frames.extend(_make_frames(agent, relation, match.inverse, themes, on_head, sent, state, group))
                continue
        if relation is Relation.IN and not match.inverse and _in_own_hands(doc, match):
            # "a man holding a ball in his hands", "a lamp with a cup in her hand": held, as "holding" reads (at
            # the hands, not inside the one holding it, as "in its mouth" is)
            frames.extend(replace(f, relation=Relation.NEXT_TO, verb="holding")
                          for f in _make_frames(agent, relation, False, themes, verb, sent, state, group))
            continue
        frames.extend(_make_frames(agent, relation, match.inverse, themes, verb, sent, state, group))
    frames.extend(_verb_frames(doc, sent, mentions, state))
    frames.extend(_beside_what_the_setting_holds(doc, sent, planned, mentions, state, frames, theme_heads))
    frames.extend(_had_with_frames(doc, sent, mentions, state, frames))
    frames.extend(_held_side_frames(frames, state))
    frames.extend(_companion_frames(doc, sent, mentions, state, frames))
    frames.extend(_contents_frames(doc, mentions, state, frames))
    return worn_frames(doc, sent, mentions, state, frames)


#: Verbs of looking whose "in" / "into" names where the look goes, not where the one looking is.
_PEERING_VERBS = frozenset({"look", "peer", "peek", "peep", "stare", "gaze", "glance"})

#: Things a hand works on stand on, which the one working does not get on ("a woman slicing bread on a cutting
#: board", "a man cutting a cake on a table").
_WORK_SURFACES = lx.SURFACE_HOLDERS - {"board", "stand"} | frozenset({
    "dining table", "cutting board", "stove", "oven", "grill", "pan", "countertop", "kitchen counter", "workbench",
    "microwave"})

#: Verbs of cutting a thing up: what is cut lies on the thing the phrase after it names, whatever that is ("a man
#: slicing an orange on a suitcase", in a sentence of the unexpected); the one cutting stands at it.
_CUTTING_VERBS = frozenset({"cut", "slice", "chop", "dice", "carve", "peel", "mince", "frost", "butter"})

#: Verbs whose "into" names what the mouth, the voice or a blow reaches, not a place the one doing it goes inside:
#: "a girl biting into an apple", "a man speaking into a microphone", "a car crashed into a tree" are at it.
_INTO_AT_VERBS = frozenset({"bite", "chomp", "dig", "tuck", "cut", "slice", "speak", "talk", "sing", "shout", "yell",
                            "scream", "whisper", "cough", "sneeze", "blow", "bark", "crash", "bump", "slam", "smash",
                            "collide", "plow", "plough", "back", "punch", "kick", "tap"})

#: Verbs whose "out of" names what the mouth or the hand takes from: beside it ("a dog drinking out of a cup").
_OUT_OF_AT_VERBS = frozenset({"eat", "drink", "sip", "lick", "feed", "scoop", "pour", "take", "pull", "grab", "pick",
                              "fish", "read", "cut"})

#: Verbs whose "on" names what the hands work on, not where the one working is: "typing on a laptop", "working
#: on a computer", "a dog chewing on a bone" are beside it.
_WORKING_ON_VERBS = frozenset({"type", "work", "chew", "gnaw", "nibble", "munch", "tap", "click", "knit", "sew",
                               "paint", "draw", "write", "scribble", "text"})
#: Verbs whose "on" a device is the call ("a man talking on a cell phone": the phone at his ear), and on anything
#: else the place the one talking is ("two women talking on a bench").
_CALL_ON_VERBS = frozenset({"talk", "chat", "speak", "call", "gossip"})


#: Relations that say where beside another a thing is: what is in or on a small holder is beside what the holder
#: is beside, and the other way round.
_SIDE_RELATIONS = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.LEFT_OF, Relation.RIGHT_OF})
#: Holders small enough that what is in or on them stands where they stand: containers, the dishes food is on, and
#: the small flat things a thing rests on ("a pen on a notebook next to a clock": the notebook is beside it too).
_SMALL_HOLDERS = lx.HOLDING_LABELS | frozenset({"plate", "saucer", "platter", "dish", "cutting board", "book",
                                                "pillow", "cushion", "napkin", "coaster", "pad", "placemat",
                                                "newspaper", "magazine"})


def _held_side_frames(said: Sequence[RelationFrame], state: Discourse) -> list[RelationFrame]:
    """ "A flower in a vase is next to a lamp": the vase is next to the lamp too; "a slice of cake on a plate next
    to a spoon" (the plate next to the spoon): so is the cake; "a bowl next to a plate holding a cake" is next to the
    cake. A thing in or on a small holder
    (:data:`_SMALL_HOLDERS`: a vase, a bowl, a bag, a plate...) stands where the holder
    stands, so a side relation of either is said of both, as a viewer of the drawing would say it. Not for a large
    support ("a cat on a bed next to a lamp": the bed's far end may be anywhere), nor from a holder to the several
    things it holds (they spread over it: "a bowl of bottles near a keyboard" need not put each bottle near it)."""
    held_in: dict[str, set[str]] = {}  # holder -> things in or on it
    for f in said:
        if f.relation in (Relation.IN, Relation.ON) and len(f.themes) == 1 and (
            state.by_id(f.theme).label in _SMALL_HOLDERS
        ):
            held_in.setdefault(f.theme, set()).add(f.agent)
    related = {frozenset((f.agent, t)) for f in said for t in f.themes}
    out: list[RelationFrame] = []
    for f in said:
        if f.relation not in _SIDE_RELATIONS or len(f.themes) != 1:
            continue
        partners = {h for h, things in held_in.items() if f.agent in things}  # the agent's holder
        held = held_in.get(f.agent, set())
        if len(held) == 1:  # what the agent holds, when it is one thing (several spread over the holder)
            partners |= held
        for other in sorted(partners):
            if other == f.theme or frozenset((other, f.theme)) in related:
                continue
            related.add(frozenset((other, f.theme)))
            out.append(_frame(state, other, f.relation, f.themes, None, f.sentence))
        # and the theme's side: "a bowl next to a plate holding a cake" is next to the cake too
        theme_partners = {h for h, things in held_in.items() if f.theme in things}
        theme_held = held_in.get(f.theme, set())
        if len(theme_held) == 1:
            theme_partners |= theme_held
        for other in sorted(theme_partners):
            if other == f.agent or frozenset((f.agent, other)) in related:
                continue
            related.add(frozenset((f.agent, other)))
            out.append(_frame(state, f.agent, f.relation, (other,), None, f.sentence))
    return out


def _aimed_at(at: Token) -> bool:
    """Does the "at" hang on a verb of aiming ("looking at", "barking at", "throws a ball at")?"""
    head = at.head
    if head.pos_ not in ("VERB", "AUX", "NOUN"):
        return False
    word = head.lower_  # the lemma, or the word less its ending where the tagger took it for a noun ("barking")
    stems = {head.lemma_.lower(), word, word[:-3], word[:-3] + "e", word[:-4], word[:-1], word[:-2]}
    return bool(stems & AT_AIMED_VERBS)


def _places_the_setting(doc: Doc, match: PhraseMatch, mentions: Sequence[Mention]) -> bool:
    """Whether an "in" phrase right after a place of the setting that is not drawn says where that place is, in a
    land form or another place: "a plane over a city in the mountains", "a bird flying over a town in the hills"
    (the town is in the hills, the bird above it), however the parse hangs the phrase."""
    if match.relation is not Relation.IN or match.inverse or match.end - match.start != 1 or match.start < 1:
        return False
    if doc[match.start].lower_ != "in":
        return False
    place = doc[match.start - 1]
    where = next((c for c in doc[match.start].children if c.dep_ == "pobj"), None)
    if where is None or not (word_lemma(where) in lx.LANDSCAPE_WORDS or word_lemma(where) in lx.CONTEXT_NOUNS):
        return False  # "a cat in a room in a box": in the box
    found = mention_at(mentions, place.i)
    return place.pos_ in NOUN_POS and place.dep_ == "pobj" and word_lemma(place) in lx.CONTEXT_NOUNS and (
        found is None or found.kind == "context")


def _holder_before(doc: Doc, match: PhraseMatch, before: tuple[PhraseMatch, list[Mention]] | None,
                   state: Discourse) -> Mention | None:
    """The container that an "on" phrase right after "in <container>" says where it stands: "a cat in a handbag
    on top of a table", "a kitten in a basket on a sofa" (the cat is in it, not on the table as well)."""
    if before is None or match.relation is not Relation.ON or before[0].relation is not Relation.IN:
        return None
    if before[0].inverse or match.inverse or len(before[1]) != 1:
        return None
    holder = before[1][0]
    if holder.kind != "object" or holder.end != match.start or not holder.entity_ids:
        return None
    return holder if all(state.by_id(e).label in lx.HOLDING_LABELS for e in holder.entity_ids) else None


#: Relations that say where beside another a thing is: what is beside a street is beside what is on the street.
_BESIDE = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.LEFT_OF, Relation.RIGHT_OF, Relation.IN_FRONT_OF,
                     Relation.BEHIND})


def _beside_what_the_setting_holds(doc: Doc, sent: Span, planned: Sequence[tuple[PhraseMatch, list[Mention]]],
                                   mentions: Sequence[Mention], state: Discourse, said: Sequence[RelationFrame],
                                   theme_heads: set[int]) -> list[RelationFrame]:
    """ "A stop sign next to a street with a car driving over it", "a train next to the highway with a truck":
    the setting is the backdrop, not an object, and what it holds is on it, so the thing beside the setting is
    beside what the setting holds (the nearest drawable reading of the phrase)."""
    out: list[RelationFrame] = []
    related = {frozenset((f.agent, t)) for f in said for t in f.themes}
    for match, themes in planned:
        if match.relation not in _BESIDE or match.inverse or len(themes) != 1:
            continue
        setting = themes[0]
        if setting.kind not in ("context", "backdrop") or setting.label in lx.SETTING_OBJECTS:
            continue
        # the "with" right after the setting, wherever the parse hangs it (on the setting, or on the thing
        # before: "a train next to the highway with a truck"); what it holds: the next object phrase
        if setting.end >= sent.end or doc[setting.end].lower_ != "with":
            continue
        held = next((m for m in mentions if m.start > setting.end and m.kind == "object"), None)
        if held is not None and any(doc[k].pos_ in ("VERB", "ADP") and doc[k].dep_ not in ("amod", "compound")
                                    for k in range(setting.end + 1, held.start)):
            held = None  # "next to a road with, in the distance, a tree": not what the road holds
        if held is None or held.kind != "object" or not held.entity_ids:
            continue
        agent, verb = _find_agent(doc, sent, match, themes, mentions, theme_heads - {setting.head})
        if agent is None or agent is held or agent.kind not in ("object", "pronoun"):
            continue
        frames = _make_frames(agent, match.relation, False, [held], verb, sent, state)
        out.extend(f for f in frames if not any(frozenset((f.agent, t)) in related for t in f.themes))
    return out


def _support_of_what_is_below(doc: Doc, match: PhraseMatch, before: tuple[PhraseMatch, list[Mention]] | None,
                              ) -> Mention | None:
    """The thing an "on" phrase right after "above <thing>" stands on, when the parse hangs the phrase on that
    thing: "balloons float over a cake on a table", "a lamp hangs above a bowl on a table" (the cake and the bowl
    are on the table; what hovers above them is on nothing)."""
    if before is None or match.relation is not Relation.ON or before[0].relation is not Relation.ABOVE:
        return None
    if before[0].inverse or match.inverse or len(before[1]) != 1:
        return None
    below = before[1][0]
    if below.kind != "object" or below.end != match.start or not below.entity_ids:
        return None
    head = doc[match.start].head
    # ("a dog on a pillow on a couch" keeps the dog on both: the pillow lies flat, the dog is on the couch too)
    # (or on the verb of a thing in the air: what floats or flies over a teapot is on no table)
    return below if head.i == below.head or head.lemma_.lower() in _AIRBORNE_VERBS else None


#: Verbs of a thing held up by the air, which rests on nothing.
_AIRBORNE_VERBS = frozenset({"float", "hover", "fly", "soar", "glide", "drift", "flutter"})


def _contents_frames(doc: Doc, mentions: Sequence[Mention], state: Discourse,
                     said: Sequence[RelationFrame]) -> list[RelationFrame]:
    """ "A basket of apples", "two plates of donuts": things after a container's "of" that are drawn as things of
    their own (contents such as coffee are drawn with the container) are in it, or on it for a plate or a tray."""
    out: list[RelationFrame] = []
    related = {frozenset((f.agent, t)) for f in said for t in f.themes}
    for holder, held in zip(mentions, mentions[1:], strict=False):
        if holder.kind != "object" or held.kind != "object" or holder.end >= len(doc):
            continue
        if doc[holder.end].lower_ != "of" or held.start != holder.end + 1 and not all(
            doc[k].lower_ in lx.FLAVOUR_WORDS or doc[k].lower_ in ("and", "or", "&") or doc[k].dep_ == "amod"
            for k in range(holder.end + 1, held.start)  # "a plate of chocolate and glazed donuts"
        ):
            continue
        word = word_lemma(doc[holder.head])
        if word not in lx.CONTAINER_NOUNS:
            continue
        relation = Relation.ON if word in lx.SURFACE_HOLDERS else Relation.IN
        # and the things of its kind joined to it by "and", bare as it is: "a bowl of apples and oranges" holds
        # both ("a bowl of apples and a dog", "a plate of donuts and a cup of coffee": the dog, the cup beside it)
        contents = [held]
        food = lx.canonical_label(held.label) in lx.FOOD_LABELS
        for nxt in mentions[mentions.index(held) + 1 :]:
            if nxt.kind != "object" or not joined_by_and(doc, contents[-1], nxt) or (
                doc[nxt.start].pos_ in ("DET", "NUM", "PRON") or word_lemma(doc[nxt.head]) in lx.CONTAINER_NOUNS
                or (lx.canonical_label(nxt.label) in lx.FOOD_LABELS) != food
            ):
                break
            contents.append(nxt)
        for content in contents:
            frames = _make_frames(content, relation, False, [holder], None, doc[holder.start].sent, state)
            out.extend(f for f in frames if not any(frozenset((f.agent, t)) in related for t in f.themes))
    return out


def _companion_frames(doc: Doc, sent: Span, mentions: Sequence[Mention], state: Discourse,
                      said: Sequence[RelationFrame]) -> list[RelationFrame]:
    """ "A man with a dog", "a mare grazing with her foal": an animal or a person "with" another is beside it (no
    relation word says where). Only where nothing else relates the two ("a man with a dog on his lap" is on)."""
    out: list[RelationFrame] = []
    related = {frozenset((f.agent, t)) for f in said for t in f.themes}
    for tok in doc[sent.start : sent.end]:
        if tok.lower_ != "with":
            continue
        obj = next((c for c in tok.children if c.dep_ == "pobj"), None)
        if obj is None:
            continue
        # and the ones joined to it: "a girl with her dog and her cat"
        companions = [m for t in (obj, *obj.conjuncts) if t.i > tok.i and (m := mention_at(mentions, t.i)) is not None
                      and _animate(m, state)]
        if not companions:
            continue
        # an animal or a person is with another, not with a thing: "a zebra next to trees with a giraffe" is the
        # zebra's giraffe, though the parse hangs "with" on the trees
        owner = _with_owner(tok, mentions, lambda m: _animate(m, state))
        if owner is None or not _animate(owner, state):
            continue
        for companion in companions:
            if companion is owner:
                continue
            frames = _make_frames(companion, Relation.NEXT_TO, False, [owner], None, sent, state)
            out.extend(f for f in frames if not any(frozenset((f.agent, t)) in related for t in f.themes))
    return out


#: Supports a thing "with" another has it on: "a table with a laptop", "a bed with a pillow", "a plate with a donut".
_WITH_SUPPORTS = frozenset({"table", "dining table", "desk", "coffee table", "night stand", "plate", "tray", "dish",
                            "platter", "cutting board", "shelf", "counter", "bed", "sofa", "bench", "chair",
                            "cake"}  # ("a cake with candles": on it)
                           ) | lx.SUPPORT_NOUNS
#: Supports an animal or a person "with" them is on: "a sofa with a sleeping cat", "a bench with an old man".
_SEATS = frozenset({"bed", "sofa", "bench", "chair"})
#: Relations that already say where a thing is: a "with" adds nothing to them ("a table with a cup on it").
_PLACED = frozenset({Relation.ON, Relation.IN, Relation.UNDER, Relation.ABOVE, Relation.BELOW, Relation.AROUND,
                     Relation.BETWEEN})


def _had_with_frames(doc: Doc, sent: Span, mentions: Sequence[Mention], state: Discourse,
                     said: Sequence[RelationFrame]) -> list[RelationFrame]:
    """ "A table with a laptop", "a vase with tulips", "a boy with a kite": a thing "with" another, where no
    relation word says where, is where the owner keeps it: on a support (:data:`_WITH_SUPPORTS`), in a container
    (:data:`~app.language.lexicon.HOLDING_LABELS`), held by an animal or a person (beside it, or above it for what
    is held up: an umbrella, a kite), in the hand or the mouth as "holding" reads for what is used there
    (:data:`~app.language.in_hand.WITH_HELD`, :data:`~app.language.in_hand.WITH_IN_MOUTH`). The owner is the
    noun "with" hangs on when that can keep a thing, else the one the sentence is about ("a dog lying next to a
    window with a bone": the dog's bone). Animals and people with one another are companions
    (:func:`_companion_frames`); what is worn, a part, or a thing already placed ("a table with a cup on it") gets
    nothing here; nor a thing with an owner that keeps nothing ("a truck with oil")."""
    out: list[RelationFrame] = []
    related = {frozenset((f.agent, t)) for f in said for t in f.themes}
    placed = {f.agent for f in said if f.relation in _PLACED}

    def labels(m: Mention) -> list[str]:
        return [state.by_id(e).label for e in m.entity_ids]

    def keeps(m: Mention) -> bool:
        got = labels(m)
        return bool(got) and (all(x in _WITH_SUPPORTS for x in got) or all(x in lx.HOLDING_LABELS for x in got)
                              or all(x in lx.ANIMATE_LABELS for x in got))

    for tok in doc[sent.start : sent.end]:
        if tok.lower_ != "with":
            continue
        obj = next((c for c in tok.children if c.dep_ == "pobj"), None)
        if obj is None:
            continue
        had = [m for t in (obj, *obj.conjuncts) if t.i > tok.i and (m := _mention_of(t, mentions)) is not None
               and m.kind == "object" and m.entity_ids and not _placed_by_itself(doc, m, sent)]
        hung_on = tok.head
        if hung_on.i < tok.i and hung_on.pos_ in NOUN_POS and (
            (m := mention_at(mentions, hung_on.i)) is None or m.kind != "object"
        ):
            continue  # a setting's "with": "a room with curtains", "a wooded area with trees" are in it, no one's
        before = next((m for m in mentions if m.end == tok.i and m.kind == "object"), None)
        # (a thing in the hand of one lying on a bed or a sofa is the sleeper's: "a girl sleeping on the sofa with a
        # teddy bear" hugs it)
        lying = hung_on if hung_on.pos_ == "VERB" else hung_on.head.head if hung_on.dep_ == "pobj" else None
        sleeper = _lying_one(lying, mentions) if bool(had) and all(
            x in WITH_HELD for m in had for x in labels(m)) else None
        near_keeper = before is not None and keeps(before) and not _animate(before, state) and (
            doc[before.head].dep_ == "pobj" and not any(_animate(m, state) for m in had))
        hung_on_thing = mention_at(mentions, hung_on.i) if hung_on.pos_ in NOUN_POS and hung_on.i < tok.i else None
        if sleeper is not None and _animate(sleeper, state):
            owner: Mention | None = sleeper
        elif near_keeper and before is not None and (hung_on.pos_ in ("VERB", "AUX") or (
            hung_on_thing is not None and hung_on_thing is not before and not keeps(hung_on_thing)
        )):
            # "a woman sitting at a table with a laptop", "a dog lying on a bed with cushions": the support or
            # container right before "with" has it, though the parse hangs "with" on the verb
            owner = before
        else:
            owner = _with_owner(tok, mentions, keeps)
        # "two cups playing with a cat", "a puppy on a couch playing with a ball": "with" hangs on what a thing does,
        # so what comes with it is the doer's (its playmate, or what it does it with), not what is near "with"
        # (right after the verb or its object: after another noun, "with" is that noun's, however the parse hangs
        # it: "an airplane flies over a street with many cars")
        right_after = tok.i > 0 and (doc[tok.i - 1].i == hung_on.i or (
            doc[tok.i - 1].head.i == hung_on.i and doc[tok.i - 1].dep_ in ("dobj", "prt", "advmod")))
        doer = _doer_of(doc, hung_on, mentions, had) if hung_on.pos_ == "VERB" and owner is not before and (
            hung_on.lemma_.lower() not in _WITH_KEEPING_VERBS and had and right_after) else None
        if doer is not None and not _animate(doer, state):
            for m in had:  # a thing at play: beside it, not inside it or on it
                if not any(frozenset((e, o)) in related for e in m.entity_ids for o in doer.entity_ids):
                    out.extend(_make_frames(m, Relation.NEXT_TO, False, [doer], None, sent, state))
            continue
        owner = doer or owner
        if owner is None or not keeps(owner):
            continue
        kind = labels(owner)
        covered = hung_on.pos_ == "VERB" and hung_on.lemma_.lower() in _COVERING_VERBS
        for m in had:
            if m is owner or any(e in placed for e in m.entity_ids) or any(
                frozenset((e, o)) in related for e in m.entity_ids for o in owner.entity_ids
            ):
                continue
            things = labels(m)
            if set(things) & set(kind):
                continue  # a misread word for the owner itself, not a second one on it
            if any(x in lx.WEARABLE_LABELS or x in lx.WORN_NOUNS for x in things):
                continue  # "a man with a hat" wears it
            if all(x in lx.ANIMATE_LABELS for x in kind):
                if any(x in lx.ANIMATE_LABELS for x in things):
                    continue  # companions
                rel = Relation.ABOVE if all(x in HELD_OVERHEAD for x in things) else Relation.NEXT_TO
                made = _make_frames(owner, rel, True, [m], None, sent, state, _holders(doc, owner, m, mentions, state),
                                    held=True)
                held = WITH_HELD if all(x in lx.PERSON_LABELS for x in kind) else WITH_IN_MOUTH
                if all(x in held for x in things):
                    # in the hand (or the mouth), as "holding" reads: "a lady with a racket", "a dog with a frisbee";
                    # not what the text says is in the air ("people on a beach with a flying frisbee")
                    made = [f if _AIRBORNE.intersection(f.agent_properties) else replace(f, verb="holding")
                            for f in made]
                out.extend(made)
                continue
            if any(x in lx.ANIMATE_LABELS for x in things) and not all(x in _SEATS or x in lx.HOLDING_LABELS
                                                                       for x in kind):
                continue  # "a counter with two women": they stand at it, not on it ("a sofa with a cat" is on)
            if _airborne(m, state):
                continue  # "chairs on a beach with a flying frisbee": in the air, on nothing
            rel = Relation.ON if covered or all(x in _WITH_SUPPORTS for x in kind) else Relation.IN
            out.extend(_make_frames(m, rel, False, [owner], None, sent, state))
    return out


def _doer_of(doc: Doc, verb: Token, mentions: Sequence[Mention], themes: Sequence[Mention]) -> Mention | None:
    """Who does what ``verb`` says: its subject, the subject of the verb it says more of, or the noun a participle
    hangs on (the one on it, where that is a thing that does nothing: :func:`_actor_instead`); None when unclear or
    one of ``themes``."""
    doer, _ = _subject_of(verb, mentions)
    if doer is None and verb.dep_ in ("conj", "advcl", "xcomp") and verb.head.pos_ in ("VERB", "AUX"):
        doer = _subject_up(doc, verb.head, mentions)
    if doer is None and verb.dep_ in ("acl", "relcl"):
        noun = mention_at(mentions, verb.head.i)
        if noun is not None and noun.kind == "object":
            doer = _actor_instead(doc, verb, noun, mentions, {id(t) for t in themes})
    return doer if doer is not None and doer.kind == "object" and all(doer is not t for t in themes) else None


def _lying_one(verb: Token | None, mentions: Sequence[Mention]) -> Mention | None:
    """The one lying down, when ``verb`` is a verb of lying ("sleeping", "lying"): its subject, or the noun it
    describes; None otherwise."""
    if verb is None or verb.pos_ != "VERB" or not verb.lemma_.lower().startswith(LYING_VERBS):
        return None
    subj, _ = _subject_of(verb, mentions)
    if subj is None and verb.dep_ in ("acl", "relcl"):
        subj = mention_at(mentions, verb.head.i)
    return subj if subj is not None and subj.kind == "object" else None


#: Properties of a thing in the air, out of anyone's hand: "with a flying frisbee".
_AIRBORNE = frozenset({"flying", "airborne", "thrown", "tossed", "midair", "mid-air"})


def _airborne(m: Mention, state: Discourse) -> bool:
    """Does the text say the thing of ``m`` is in the air ("a flying microwave")?"""
    return bool(m.entity_ids) and all(_AIRBORNE.intersection(state.by_id(e).properties) for e in m.entity_ids)


#: Verbs of a thing's surface being covered: "cages covered with tarps", "a table piled with books" (on it).
_COVERING_VERBS = frozenset({"cover", "top", "decorate", "coat", "drape", "pile", "stack", "load", "heap"})
#: Verbs with which a "with" still says what a container or a surface keeps: covering and filling it, standing or
#: lying somewhere with it ("a bowl sitting on a table with fruit", "a basket filled with apples", "a plate served
#: with a fork").
_WITH_KEEPING_VERBS = _COVERING_VERBS | frozenset({
    "fill", "stuff", "pack", "line", "brim", "overflow", "serve", "sit", "stand", "lie", "lay", "rest", "be",
    "come", "set", "place", "put", "leave", "show", "display", "hold", "carry", "contain", "have", "keep", "equip"})


def _placed_by_itself(doc: Doc, m: Mention, sent: Span) -> bool:
    """Does the thing after "with" have a place phrase of its own ("with a boat in the background", "with a
    snowman to the left", "with fries on the side")? Then it is not where the owner keeps it."""
    head = doc[m.head]
    preps = [c for c in head.children if c.dep_ == "prep" and c.i > head.i]
    if m.end < sent.end and (doc[m.end].pos_ == "ADP" or doc[m.end].lower_ == "to"):
        preps.append(doc[m.end])
    for prep in preps:
        if prep.lower_ in _ASIDE_WORDS:
            return True
        obj = next((c for c in prep.children if c.dep_ == "pobj"), None)
        if obj is None and prep.i + 2 < sent.end and doc[prep.i + 1].lower_ == "the":
            obj = doc[prep.i + 2]  # "to the left", however it is parsed
        if obj is not None and lemma(obj) in _ASIDE_PLACES:
            return True
    return False


#: What a phrase after a thing says when the thing is somewhere of its own, not with its owner.
_ASIDE_WORDS = frozenset({"behind", "beyond", "beside", "near", "nearby"})
_ASIDE_PLACES = frozenset({"background", "foreground", "distance", "side", "left", "right", "back", "front"})


def _mention_of(tok: Token, mentions: Sequence[Mention]) -> Mention | None:
    """The mention at ``tok``, or at a compound before it where the tagger took a verb for the noun it ends ("a boy
    with a suitcase waits": "suitcase waits" parsed as one noun)."""
    m = mention_at(mentions, tok.i)
    if m is None and tok.pos_ in NOUN_POS:
        m = next((found for c in tok.children if c.dep_ == "compound" and (found := mention_at(mentions, c.i))), None)
    return m


def _with_owner(with_tok: Token, mentions: Sequence[Mention], can_own: Callable[[Mention], bool]) -> Mention | None:
    """Whose "with" it is: the noun it hangs on, or the subject of the verb it hangs on ("a horse grazing ...
    with a foal"); a noun whose mention ``can_own`` refuses is passed over as a setting is ("a zebra next to
    trees with a giraffe": the zebra)."""
    head = with_tok.head
    for _ in range(3):
        if not (head.i < with_tok.i and head.pos_ in NOUN_POS):
            break
        m = mention_at(mentions, head.i)
        if m is None and head.lower_.endswith("ing"):
            # "a zebra grazing ... with a giraffe" parsed as one noun "zebra grazing": the verb's subject is the
            # compound before it
            m = next((found for c in head.children if c.dep_ == "compound"
                      and (found := mention_at(mentions, c.i)) is not None), None)
        if m is not None and m.kind == "object" and can_own(m):
            return m
        if head.dep_ != "pobj":
            return None
        head = head.head.head  # "resting in a meadow with a calf": a setting's "with" is the one resting there
        while head.pos_ in ("ADV", "ADP") and head.dep_ in ("advmod", "prep") and head.head.i != head.i:
            head = head.head  # "next to trees": up from "next" to the verb it says where
    if head.pos_ not in ("VERB", "AUX"):
        return None
    subj, _ = _subject_of(head, mentions)
    if subj is None and head.dep_ in ("acl", "relcl"):
        subj = mention_at(mentions, head.head.i)
    return subj


def _animate(m: Mention, state: Discourse) -> bool:
    return m.kind == "object" and bool(m.entity_ids) and all(
        state.by_id(e).label in lx.ANIMATE_LABELS for e in m.entity_ids)


def _held_object(doc: Doc, match: PhraseMatch, themes: Sequence[Mention], verb: Token | None,
                 mentions: Sequence[Mention]) -> Mention | None:
    """ "A cat holding a bird under its paw", "a woman carrying a bag on her shoulder": a relation to the
    subject's own body (a possessive pronoun standing for its part) places the verb's object, not the subject;
    the pronoun then names the subject. None where that is not the case."""
    if verb is None or len(themes) != 1 or themes[0].kind != "pronoun" or doc[themes[0].head].dep_ != "poss":
        return None
    obj = next((c for c in verb.children if c.dep_ == "dobj" and c.i < match.start), None)
    m = mention_at(mentions, obj.i) if obj is not None else None
    return m if m is not None and m.kind == "object" else None


#: Words that say a thing lies on what it is on, said as an adjective or a participle before or after it, with no
#: verb of its own ("a girl asleep in her bed", "the dog is asleep on the sofa", "a sleeping cat on a chair").
_LYING_WORDS = ("asleep", "sleeping", "lying", "laying", "napping", "dozing", "snoozing", "sprawled", "reclining")
#: Verbs that say no more than that a thing is, or has become, asleep ("is asleep", "fell asleep"), and the words
#: before "asleep" the tagger may take for its verb ("fast asleep", "sound asleep"): "sitting asleep" still sits.
_FALLING_ASLEEP = ("be", "fall", "seem", "look", "fast", "sound")
#: ... and the lying words the tagger may take for a noun after the sleeper's name ("a cat naps on the sofa").
_MISTAGGED_LYING_WORDS = frozenset(_LYING_WORDS) | MISTAGGED_LYING_VERBS


def _lying_word(tok: Token, verb: Token | None) -> Token | None:
    """The word that lays ``tok`` (a phrase's head) on what it is on, when no verb but "be" relates them: its own
    adjective or participle, or the adjective "be" takes ("is asleep"); None when there is none. The frame takes it
    as its verb, which lays a person on a bed or a sofa down in the scene."""
    if (tok.dep_ in ("amod", "compound", "nsubj") and tok.head.tag_ in ("NN", "NNS")
            and tok.head.lower_ in _MISTAGGED_LYING_WORDS):
        # "a kitten napping on a bench", "a puppy dozing on a bed", "a tabby cat naps on the sofa": the tagger takes
        # the participle or the verb for a noun the animal's name modifies or is the subject of, and the "on" hangs
        # on it
        return tok.head
    words = [c for c in tok.children if c.dep_ in ("amod", "acomp")]
    if verb is not None:
        words += [c for c in verb.children if c.dep_ in ("acomp", "oprd")]
    return next((w for w in words if w.lower_ in _LYING_WORDS), None)


def _governing_verb(tok: Token, match: PhraseMatch) -> Token | None:
    """The verb the agent is the subject or attribute of ("There is a cat on the bed" -> "is")."""
    h = tok.head
    if h.i != tok.i and h.pos_ in ("VERB", "AUX") and tok.dep_ in _SUBJECT_DEPS | {"attr", "dobj"}:
        return h
    return None


def _role(tok: Token) -> str | None:
    """"subj" or "obj" for a noun's syntactic role (through ``conj`` chains), None when unclear."""
    for _ in range(6):
        if tok.dep_ in ("nsubj", "nsubjpass", "expl"):
            return "subj"
        if tok.dep_ in ("pobj", "dobj", "attr", "oprd"):
            return "obj"
        if tok.dep_ != "conj" or tok.head.i == tok.i:
            return None
        tok = tok.head
    return None


def _same_role(doc: Doc, a: Mention, b: Mention) -> bool:
    """Two phrases joined by "and" form one group unless one is a subject and the other an object: "over a
    cliff, and a boy is standing on the horse" joins two clauses, not the cliff and the boy."""
    ra, rb = _role(doc[a.head]), _role(doc[b.head])
    return ra is None or rb is None or ra == rb


def _conjoined(doc: Doc, agent: Mention, mentions: Sequence[Mention], themes: Sequence[Mention]) -> list[Mention]:
    """The agent and the phrases conjoined with it ("a keyboard and a mouse", "the grey and yellow parts")."""
    group = [agent]
    if agent.kind != "object":
        return group
    theme_ids = {id(t) for t in themes}
    idx = next((k for k, m in enumerate(mentions) if m is agent), None)
    if idx is None:
        return group
    # to the left: "<m> and <agent>"
    k = idx
    while k > 0:
        prev = mentions[k - 1]
        if prev.kind == "object" and id(prev) not in theme_ids and joined_by_and(doc, prev, mentions[k]) and (
            _same_role(doc, prev, mentions[k])
        ):
            holder = mentions[k - 2] if k >= 2 else None
            if holder is not None and holder.kind == "object" and holder.end + 1 == prev.start and (
                doc[holder.end].lower_ == "of" and word_lemma(doc[holder.head]) in lx.CONTAINER_NOUNS
            ):
                # "two plates of food and a glass of wine on a table": the plates are on it (the food on them)
                group.insert(0, holder)
                k -= 2
                continue
            group.insert(0, prev)
            k -= 1
        else:
            break
    k = idx
    while k + 1 < len(mentions):
        nxt = mentions[k + 1]
        if nxt.kind == "object" and id(nxt) not in theme_ids and joined_by_and(doc, mentions[k], nxt) and (
            _same_role(doc, mentions[k], nxt)
        ):
            group.append(nxt)
            k += 1
        else:
            break
    return group


#: Relations that hold a thing in one place: a thing is on, in or under one thing of a plural theme at a time.
_ONE_PLACE = frozenset({Relation.ON, Relation.IN, Relation.UNDER})


def _make_frames(agent: Mention, relation: Relation, inverse: bool, themes: Sequence[Mention],
                 verb: Token | None, sent: Span, state: Discourse,
                 group: Sequence[Mention] | None = None, held: bool = False) -> list[RelationFrame]:
    """The frames of ``agent`` (and its ``group``) ``relation`` each theme (inverse: each theme ``relation`` the
    agent). ``held``: the themes are held by the agents (inverse, beside or over the holder): each thing in one
    holder's hand (:func:`_pairs`)."""
    s_index = agent.sentence
    # "an elephant in some grass and some trees", "motorcycles on the grass and trees": in or on the ground
    # named first, and among the things joined to it (not inside a tree, not on top of one)
    among = relation in (Relation.IN, Relation.ON) and not inverse and bool(themes) and (
        themes[0].kind in ("backdrop", "context")
    )
    themes = [t for t in themes if t.kind in ("object", "pronoun", "each_other")]  # not a setting or a kind
    if among:
        relation = Relation.NEAR
    if not themes or agent.kind not in ("object", "pronoun"):
        return []
    verb_text = verb.text if verb is not None else None
    agents = [e for m in (group or [agent]) for e in _entities_for(m)]
    if not agents:
        return []
    out: list[RelationFrame] = []
    if any(t.kind == "each_other" for t in themes):
        for a, b in zip(agents[1:], agents[:-1], strict=True):
            out.append(_frame(state, a, relation, (b,), verb_text, s_index))
        return out
    theme_groups: list[list[str]] = []
    for t in themes:
        if t.kind == "pronoun":
            cands = [c for c in t.candidates if c not in agents]
            if not cands and (verb is None or not any(c.dep_ == "dobj" and c.pos_ in ("NOUN", "PROPN")
                                                      for c in verb.children)):
                # "a bag on the sidewalk while a policeman stands behind him": not the policeman himself, so the
                # thing in a person's place; but "a man holding a cup in front of him" is his own front
                cands = [c for c in t.stand_ins if c not in agents]
            if relation in _INSIDE_OR_UNDER and not inverse and cands and _animate_id(state, cands[0]):
                # "the cat is on the sofa; a dog is under it": what a thing is under or in is a thing, not an
                # animal or a person, when the text offers one
                cands = sorted(cands, key=lambda c: _animate_id(state, c))
            ids = t.entity_ids if t.pronoun == "they" and len(t.entity_ids) > 1 else cands[:1]
            ids = [c for c in ids if c not in agents]
            if ids:
                theme_groups.append(ids)
        elif t.kind == "object":
            if relation is Relation.IN and not inverse and t.label in lx.WEARABLE_LABELS:
                continue  # "a man in a bowler hat" wears it
            if relation is Relation.IN and not inverse and t.entity_ids and all(
                state.by_id(e).label in _SAT_IN for e in t.entity_ids
            ):
                # "an elephant sitting in a chair", "a girl in bed": on the seat (drawn on it, not inside its box)
                out.extend(f for g in [_entities_for(t)] for a, th in _pairs(agents, g, Relation.ON) if a != th
                           for f in [_frame(state, a, Relation.ON, (th,), verb_text, s_index)])
                continue
            theme_groups.append(_entities_for(t))
    if relation is Relation.BETWEEN:
        flat = [e for g in theme_groups for e in g]
        if len(flat) >= 2:
            for a in agents:
                if a not in flat[:2]:
                    out.append(_frame(state, a, relation, (flat[0], flat[1]), verb_text, s_index))
            return out
        relation = Relation.NEAR
    for g in theme_groups:
        rel = relation
        if relation is Relation.AROUND and len(g if inverse else agents) > 1:
            # "people sitting around a table", "a tower surrounded by trees": many things round one are each
            # near it (one box cannot enclose it for each of them)
            rel = Relation.NEAR
        for a, th in _pairs(agents, g, rel, held):
            if a == th:
                continue
            if inverse:
                out.append(_frame(state, th, rel, (a,), verb_text, s_index))
            elif rel is Relation.ON and state.by_id(th).label in _ABOARD and state.by_id(a).label in lx.PERSON_LABELS:
                # "a man on a boat", "people on a bus": aboard it, drawn as "in a boat" is (on its deck, in its
                # cabin), not standing on its mast or its roof
                out.append(_frame(state, a, Relation.IN, (th,), verb_text, s_index))
            else:
                out.append(_frame(state, a, rel, (th,), verb_text, s_index))
    return out


#: Seats one is "in" by sitting or lying on them: "in a chair", "in an armchair", "in bed".
_SAT_IN = frozenset({"chair", "sofa", "bench", "bed", "toilet"})
#: Vehicles a person "on" them is aboard: a deck or a cabin (a person "on" a car, a truck, a horse is on top).
_ABOARD = frozenset({"boat", "ship", "sailboat", "ferry", "yacht", "bus", "train", "tram", "airplane"})
#: Relations whose theme is rarely an animal or a person (a pronoun theme prefers a thing).
_INSIDE_OR_UNDER = frozenset({Relation.IN, Relation.UNDER})


def _animate_id(state: Discourse, entity: str) -> bool:
    return state.by_id(entity).label in lx.ANIMATE_LABELS


#: Relations that order two groups as wholes: "two dogs left of three cats" puts every dog left of every cat.
_GROUP_ORDER = frozenset({Relation.LEFT_OF, Relation.RIGHT_OF, Relation.ABOVE, Relation.BELOW})


def _pairs(agents: Sequence[str], themes: Sequence[str], relation: Relation, held: bool = False
           ) -> list[tuple[str, str]]:
    """Which agent relates to which theme when both are plural.

    "Bikers on bikes", "bananas in buckets", "children next to dogs": each one with its own (round robin over
    the larger group; for on / in / under over the agents, each in one place), not every agent on every bike,
    which no drawing can show. Ordering relations between
    groups hold for every pair. One theme ("two cats on a bed") or one agent relates to all. ``held``: the agents
    hold the themes ("two boys with umbrellas", "three women holding two cups"): each thing is in one holder's
    hand, round robin over the things (held up over the holder is no ordering of groups)."""
    if held and len(agents) >= 2 and len(themes) >= 2:
        return [(agents[k % len(agents)], th) for k, th in enumerate(themes)]
    if len(agents) < 2 or len(themes) < 2 or relation in _GROUP_ORDER:
        return [(a, th) for th in themes for a in agents]
    # a thing is on, in or under one place at a time: themes left over stay free ("two cats on three chairs")
    n = len(agents) if relation in _ONE_PLACE else max(len(agents), len(themes))
    return [(agents[k % len(agents)], themes[k % len(themes)]) for k in range(n)]


def _frame(state: Discourse, agent: str, relation: Relation, themes: tuple[str, ...], verb: str | None,
           sentence: int) -> RelationFrame:
    return RelationFrame(
        agent=agent,
        relation=relation,
        themes=themes,
        verb=verb,
        agent_properties=state.by_id(agent).properties,
        theme_properties=tuple(state.by_id(t).properties for t in themes),
        sentence=sentence,
    )


def _in_own_hands(doc: Doc, match: PhraseMatch) -> bool:
    """Is the phrase "in" + a possessive + a hand word ("in his hands", "in her arms", "in its paws")?"""
    if match.end - match.start != 1 or doc[match.start].lower_ != "in":
        return False
    obj = next((c for c in doc[match.start].children if c.dep_ == "pobj"), None)
    return obj is not None and lemma(obj) in lx.HAND_WORDS and any(c.dep_ == "poss" for c in obj.children)


def _held_at_own_part(verb: Token, obj: Token) -> bool:
    """Whether a holding verb says where on the holder the thing is held: a preposition on the verb or its
    object whose noun is the holder's own ("in its mouth", "on his back", "under her arm")."""
    for head in (verb, obj):
        # held up "to" a part of one's own is still in the hand ("holding a phone to her ear")
        for prep in (c for c in head.children if c.dep_ == "prep" and c.lower_ not in _TOWARD_PREPS):
            if any(p.dep_ == "poss" for pobj in prep.children if pobj.dep_ == "pobj" for p in pobj.children):
                return True
    return False


_TOWARD_PREPS = frozenset({"to", "toward", "towards", "against"})


def _can_hold(doc: Doc, m: Mention) -> bool:
    """Can the thing hold another, as a person, an animal, a surface, a support or a container does?"""
    word = word_lemma(doc[m.head])
    return _animate_word(doc, m) or word in lx.SURFACE_HOLDERS or word in lx.SUPPORT_NOUNS or (
        word in lx.CONTAINER_NOUNS or m.label in lx.HOLDING_LABELS)


def _verb_frames(doc: Doc, sent: Span, mentions: list[Mention], state: Discourse) -> list[RelationFrame]:
    """Relations carried by a verb and its direct object ("a boy riding a horse" -> boy on horse)."""
    out: list[RelationFrame] = []
    for tok in doc[sent.start : sent.end]:
        lemma = tok.lemma_.lower()
        # "a remote riding a refrigerator": the subject tagged an adjective, its verb in -ing a noun with an object
        misread = tok.pos_ == "NOUN" and tok.dep_ == "ROOT" and any(c.dep_ == "dobj" for c in tok.children)
        # "a man wearing a helmet riding a motorcycle": the -ing form after a worn thing tagged a second object of
        # "wearing", with an object of its own; it is a verb of the wearer's
        misread_after = tok.pos_ == "NOUN" and tok.dep_ == "dobj" and tok.lower_.endswith("ing") and (
            tok.head.pos_ == "VERB" and tok.head.i < tok.i and any(c.dep_ == "dobj" for c in tok.children)
            and _verb_of_ing(tok.lower_) != tok.lower_)
        misread = misread or misread_after
        if misread:
            lemma = _verb_of_ing(tok.lower_)
        if (tok.pos_ != "VERB" and not misread) or (lemma not in VERB_RELATIONS and lemma not in HOLD_VERBS):
            continue
        obj = next((c for c in tok.children if c.dep_ == "dobj"), None)
        if obj is None:
            continue
        theme = mention_at(mentions, obj.i)
        if theme is None or theme.kind != "object":
            # "a truck carries a large amount of items and a few people": the first object drawn is the one joined
            # to an object that is not ("amount"), which the verb governs as much
            joined = next((c for c in obj.children if c.dep_ == "conj"), None)
            theme = mention_at(mentions, joined.i) if joined is not None else theme
        if theme is None and obj.i > sent.start and misread_verb(doc, obj.i):
            # "a man riding a donkey travels between two mountains": the object parsed as a compound of the next
            # clause's verb ("donkey travels"), which is no noun; the thing right before it is what is ridden
            theme = mention_at(mentions, obj.i - 1)
        subj, _ = _subject_of(tok, mentions)
        if subj is None and tok.dep_ in ("acl", "relcl"):
            subj = mention_at(mentions, tok.head.i)
            if subj is None and word_lemma(tok.head) in lx.WORN_NOUNS:
                # "a boy with a warm jacket pulling a sled": hung on a worn thing that is not drawn, the wearer's
                subj = _wearer_of(doc, tok.head, tok, mentions, {id(theme)} if theme is not None else set())
            if subj is not None and lemma not in HOLD_VERBS:
                # "people sitting at tables eating pizza": the ones sitting eat, not the tables (holding has its
                # own climb, below)
                subj = _actor_instead(doc, tok, subj, mentions, {id(theme)} if theme is not None else set())
        if subj is None and tok.dep_ == "conj":
            # "a girl holds a kite and a boy holds a ball": the tagger may take the second clause's subject for a
            # conjunct of the first clause's object; it is this verb's own subject, right before it
            subj = _clause_subject_before(doc, tok, mentions)
        if subj is None and tok.dep_ == "conj" and tok.tag_ == "VBG" and tok.head.pos_ in NOUN_POS and (
            tok.head.i < tok.i
        ):
            # "a goalie by the net and holding the ball": the -ing form joined to the noun it says more of
            found = mention_at(mentions, tok.head.i)
            subj = found if found is not None and found.kind == "object" else None
        if subj is None and tok.dep_ in ("conj", "advcl", "xcomp") and tok.head.pos_ in ("VERB", "AUX"):
            # "a giraffe wearing a tie and holding a remote", "a bear sitting on a toilet reading a book": the
            # subject of the verb it is joined to or says more of
            subj = _subject_up(doc, tok.head, mentions)
        if subj is None and tok.dep_ == "dobj" and tok.lower_.endswith("ing") and tok.head.pos_ == "VERB" and (
            tok.head.i < tok.i and (misread_after or tok.pos_ == "VERB")
        ):
            # "a boy wearing a helmet holding a skateboard": the -ing form parsed as a second object of "wearing"
            subj = _subject_up(doc, tok.head, mentions)
        if subj is None and tok.dep_ == "ROOT":
            # "a crate holding two melons": a caption with no finite verb, its noun parsed as a modifier of it
            before = next((c for c in tok.children if c.i < tok.i and (
                c.dep_ in ("npadvmod", "dep") or (misread and c.dep_ in ("amod", "compound")))), None)
            subj = mention_at(mentions, before.i) if before is not None else None
        if theme is None or subj is None or theme.kind != "object":
            continue
        if lemma in HOLD_VERBS and _held_at_own_part(tok, obj):
            continue  # "a dog holding a ball in its mouth": the phrase says where (the ball in the dog)
        if tok.dep_ == "acl" and subj is mention_at(mentions, tok.head.i):
            # "a man wearing a cap carrying a bag": the participle hung on the worn thing is the wearer's
            subj = _wearer_instead(doc, tok, subj, mentions, {id(theme)}) or subj
        if lemma in HOLD_VERBS:
            if tok.dep_ == "acl" and subj is mention_at(mentions, tok.head.i):
                subj = _holder_with_hands(doc, tok, subj, mentions)
            out.extend(_holding_frames(doc, tok, subj, theme, mentions, sent, state))
            continue
        if tok.dep_ == "acl" and subj is mention_at(mentions, tok.head.i):
            # "a woman lying on a sofa reading a book", "a man on a bench eating a sandwich": the participle hung on
            # the nearest noun is the one's on it (a sofa does not read)
            subj = _actor_instead(doc, tok, subj, mentions, {id(theme)})
        made = _make_frames(subj, VERB_RELATIONS[lemma], False, [theme], tok, sent, state)
        if lemma in AT_HAND_VERBS and len(theme.entity_ids) > 1:
            # "a woman eating vegetables", "a boy pulling two sleds": one thing at hand at a time (the rest are
            # where the text puts them, not all crowded beside the one using them)
            made = [f for f in made if f.themes[0] == theme.entity_ids[0]]
        out.extend(made)
    return out


def _subject_up(doc: Doc, first: Token, mentions: Sequence[Mention]) -> Mention | None:
    """The subject of the verb another verb is joined to or says more of (``first``), or the noun that verb
    describes. A worn thing after "and" tagged a verb is climbed over to its wearer: "a man wearing a jacket and
    tie riding a bicycle" ("tie" joined to "wearing"), "a man in a suit and tie riding a horse" ("tie" joined to
    the man): the wearer rides."""
    subj, _ = _subject_of(first, mentions)
    while subj is None and first.dep_ == "conj" and first.head.i < first.i and (
        word_lemma(first) in lx.WORN_NOUNS | lx.WEARABLE_LABELS
    ):
        first = first.head
        found = mention_at(mentions, first.i)
        if found is not None and found.kind == "object" and first.pos_ in NOUN_POS:
            return found
        subj, _ = _subject_of(first, mentions)
    if subj is None and first.dep_ in ("acl", "relcl"):
        subj = mention_at(mentions, first.head.i)
    return subj


def _verb_of_ing(word: str) -> str:
    """The verb a word in -ing is the form of, among the verbs that carry a relation ("riding" -> "ride", "holding"
    -> "hold", "petting" -> "pet"); the word itself when it is none of theirs."""
    if not word.endswith("ing"):
        return word
    stem = word[:-3]
    for verb in (stem, stem + "e", stem[:-1]):
        if verb in VERB_RELATIONS or verb in HOLD_VERBS:
            return verb
    return word


def _clause_subject_before(doc: Doc, verb: Token, mentions: Sequence[Mention]) -> Mention | None:
    """The subject of a verb joined to an earlier one that the tagger gave none: the object phrase right before it
    (its auxiliaries and adverbs aside), itself after a conjunction or a comma that follows the earlier verb ("a
    girl holds a kite and a boy holds a ball", "... and a boy is also holding a ball"). None when there is none."""
    k = verb.i
    while k > 0 and doc[k - 1].head.i == verb.i and doc[k - 1].dep_ in ("aux", "auxpass", "advmod", "neg"):
        k -= 1
    m = mention_at(mentions, k - 1) if k > 0 else None
    if m is None or m.kind != "object" or m.end != k or m.start < 1 or m.start <= verb.head.i:
        return None
    joined = doc[m.start - 1].dep_ == "cc" or doc[m.start - 1].lower_ in (",", ";", "while", "whereas")
    return m if joined else None


def _holder_with_hands(doc: Doc, participle: Token, m: Mention, mentions: Sequence[Mention]) -> Mention:
    """ "A woman sitting in a car holding a dog", "a man on a bench holding a cup": the tagger hangs a holding
    participle on the nearest noun, but a thing with no hands does not hold what a person or an animal beside it
    does: when that noun is the object of a preposition of a person's or an animal's (the noun it modifies, or the
    subject of the verb it hangs from), the participle is that one's. A container, a surface or a rack holds what
    is in or on it ("a man next to a basket holding apples"), and so does a thing beside a thing. The climb to the
    one with hands is :func:`_actor_instead`'s, the one inside the thing included."""
    if word_lemma(doc[m.head]) in lx.CONTAINER_NOUNS | lx.SURFACE_HOLDERS | lx.SUPPORT_NOUNS | lx.HOLDING_LABELS:
        return m
    return _actor_instead(doc, participle, m, mentions, {id(m)}, from_inside=True)


def _starts_clause(doc: Doc, m: Mention) -> bool:
    """Whether a phrase is followed by a verb of its own ("and a boy holds a ball", "and a woman sitting on a
    bench"): the subject of what comes next, not one more thing of the verb before. A passive participle describes
    it ("and a bag filled with apples"); a verb with a subject elsewhere is another's ("a girl holding an apple and
    a banana smiles")."""
    k = m.end
    while k < len(doc) and doc[k].pos_ in ("AUX", "ADV", "PART"):
        k += 1
    if k >= len(doc) or doc[k].pos_ != "VERB" or (doc[k].tag_ == "VBN" and doc[k].dep_ != "conj"):
        return False
    return not any(c.dep_ in _SUBJECT_DEPS and not m.start <= c.i < m.end for c in doc[k].children)


def _held_things(doc: Doc, theme: Mention, mentions: Sequence[Mention], hands: bool, verb: int = -1
                 ) -> list[Mention]:
    """The object of a holding verb and every phrase conjoined with it: "a child holds a bottle and a banana" holds
    both. A phrase that begins a clause of its own is not held, nor, by a holder with hands (not a horse or a
    bus), a grown person: "a woman holding a cup and a man" has the man beside her, a child may be carried.
    Phrases joined to the object by "and" between the verb (token ``verb``) and it are held too: before a counted
    plural the parse may hang the first of them on the number's determiner ("a table carries a vase and two cups":
    the vase a "preconj", the cups the object)."""
    out = [theme]
    k = next((i for i, m in enumerate(mentions) if m is theme), len(mentions))
    j = k
    while 0 < j < len(mentions) and verb >= 0:
        prev = mentions[j - 1]
        if (prev.kind != "object" or prev.start <= verb or not joined_by_and(doc, prev, mentions[j])
                or (hands and prev.label in lx.PERSON_LABELS and prev.label not in CARRIED_PEOPLE)):
            break
        out.insert(0, prev)
        j -= 1
    while k + 1 < len(mentions):
        prev, nxt = mentions[k], mentions[k + 1]
        if nxt.kind != "object" or not joined_by_and(doc, prev, nxt) or not _same_role(doc, prev, nxt) or (
            _starts_clause(doc, nxt)
        ):
            break
        if hands and nxt.label in lx.PERSON_LABELS and nxt.label not in CARRIED_PEOPLE:
            break
        out.append(nxt)
        k += 1
    return out


def _holding_frames(doc: Doc, verb: Token, subj: Mention, theme: Mention, mentions: Sequence[Mention], sent: Span,
                    state: Discourse) -> list[RelationFrame]:
    """A holding verb's frames: each thing held (the object and the phrases conjoined with it) is placed at its
    holder: "umbrella above man", "cup next to man"; on a surface or a rack, in a container. What a ridden animal
    carries, or a vehicle holds or carries (:data:`~app.language.instruments.RIDDEN`), is on it: a person or an
    animal rides it, as "a man rides a horse" reads ("a horse carries a man"; "a camel carrying bags": on its
    back)."""
    # instruments reads frames (an instrument's user is a verb's subject): its data is imported here, not above
    from app.language.instruments import RIDDEN

    holder_labels = [state.by_id(e).label for e in subj.entity_ids]
    # a vehicle has no hands; an animal that holds a thing holds it as a person would ("a zebra holding a spoon"),
    # what it carries is on its back
    ridden = bool(holder_labels) and all(lab in RIDDEN for lab in holder_labels) and (
        word_lemma(verb) == "carry" or not any(lab in lx.ANIMATE_LABELS for lab in holder_labels))
    holder = word_lemma(doc[subj.head])
    out: list[RelationFrame] = []
    for held in _held_things(doc, theme, mentions, hands=not ridden, verb=verb.i):
        labels = [state.by_id(e).label for e in held.entity_ids]
        animate = bool(labels) and all(lab in lx.ANIMATE_LABELS for lab in labels)
        if holder_labels and all(lab in lx.CARRYING_VEHICLES for lab in holder_labels):
            # "a truck carrying cows", "a boat carrying people across a lake": in it; its cargo on it ("a car
            # carrying surfboards", "a truck carrying logs")
            out.extend(_make_frames(subj, Relation.IN if animate else Relation.ON, True, [held], verb, sent, state))
            continue
        if ridden and animate:
            out.extend(replace(f, verb="riding")
                       for f in _make_frames(held, VERB_RELATIONS["ride"], False, [subj], verb, sent, state))
            continue
        if ridden or holder in lx.SURFACE_HOLDERS or holder in lx.SUPPORT_NOUNS:
            rel = Relation.ON  # "a plate holding a donut", "a rack holding two surfboards": on it
        elif holder in lx.CONTAINER_NOUNS:
            rel = Relation.IN  # "a basket holding three apples": in it
        else:
            rel = Relation.ABOVE if labels and labels[0] in HELD_OVERHEAD else Relation.NEXT_TO
            out.extend(_make_frames(subj, rel, True, [held], verb, sent, state, _holders(doc, subj, held, mentions,
                                                                                          state), held=True))
            continue
        out.extend(_make_frames(subj, rel, True, [held], verb, sent, state))
    return out


def _holders(doc: Doc, holder: Mention, held: Mention, mentions: Sequence[Mention], state: Discourse
             ) -> list[Mention]:
    """Who holds a plural thing: the holder and the people or animals joined to it by "and" ("a man and a woman
    holding umbrellas": one each; the participle hangs on the woman), or the holder alone (a thing said once, "a
    man and a woman holding an umbrella", is the nearest one's)."""
    if len(held.entity_ids) < 2:
        return [holder]
    group = _conjoined(doc, holder, mentions, [held])
    return group if all(_animate(m, state) for m in group) else [holder]
