"""Pass 2 of the description parser: reference, which entity each mention names.

An indefinite phrase introduces new entities; a definite or bare one refers back to the most recent entity of that
label with compatible properties ("the dog", "the green workpiece"), else introduces one. "the green one" takes the
label of the last object named (:mod:`app.language.mentions` gives it that label). A general word ("the vehicle",
"the animal") refers back to the last entity of a kind it covers; with none, and no member of its class named
anywhere in the description, it is drawn as representative members (:mod:`app.language.members`). Pronouns
resolve to a fitting entity: first the subject of their own sentence, then the subject of the sentence before,
else the most recent one; "they" names the last plural phrase or the last phrases joined by "and".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from app.language import lexicon as lx
from app.language import members
from app.language.counts import Reading, quantity_of
from app.language.mentions import (
    NOUN_POS,
    Mention,
    joined_by_and,
    lemma,
    mention_at,
    misread_verb,
    note_not_drawn,
)
from app.language.model import Entity, entity_with_id, next_entity_id
from app.language.nlp import Doc, Token  # spaCy's types: imported there, torch hidden


@dataclass
class Discourse:
    """What one description has established so far: its entities, in order of first mention (the ones mentions
    refer back to, and whose properties relation frames carry), and its scene context."""

    entities: list[Entity] = field(default_factory=list)
    context: str | None = None
    # what the whole description names, known before any mention is resolved: the labels of its object mentions
    # and the kinds of its class words (a class word with a member or a narrower class named is not drawn), and
    # its setting (the first context and room named), which chooses the members a class word is drawn as
    named_labels: frozenset[str] = frozenset()
    named_classes: tuple[frozenset[str], ...] = ()
    setting: str | None = None
    room: str | None = None
    # the person a "she" / "he" with nobody to refer to names ("She rests her feet on a chair"), by pronoun
    implied: dict[str, str] = field(default_factory=dict)

    def new_entity(self, label: str, text: str, properties: Sequence[str], sentence: int) -> Entity:
        ent = Entity(
            id=next_entity_id(label, (e.id for e in self.entities)),
            label=label,
            text=text,
            properties=tuple(properties),
            sentence=sentence,
            property_kinds=lx.properties_by_kind(properties),
        )
        self.entities.append(ent)
        return ent

    def by_id(self, entity_id: str) -> Entity:
        return entity_with_id(self.entities, entity_id)


#: Words that name a person by a role ("pitcher", "catcher", "surfer"): two different ones are two people. General
#: words for a person ("the player", "the man") may refer back to anyone.
_ROLE_WORDS = frozenset(w for w, label in lx.SYNONYMS.items() if label == "person" and " " not in w) - frozenset(
    {"person", "people", "individual", "human", "adult", "player", "someone", "somebody", "anyone", "anybody"})


def _role_word(text: str) -> str | None:
    words = text.lower().split()
    word = words[-1] if words else ""
    for w in (word, word[:-1], word[:-2]):  # "the catchers", "the coaches"
        if w in _ROLE_WORDS:
            return w
    ctx = lx.REPAIRS_IN_CONTEXT.get(word)  # "the pitcher" of a ball game
    return word if ctx is not None and ctx[0] == "person" else None


def _compatible(entity: Entity, properties: Sequence[str], text: str | None = None) -> bool:
    """Can an entity be what a definite phrase with these properties (and words, ``text``) names? Colours must
    agree, and a role must: "the catcher" is not the pitcher said before."""
    ent_colours = set(entity.property_kinds.get("colour", ()))
    want = {p for p in properties if lx.property_kind(p) == "colour"}
    if text is not None:
        mine, theirs = _role_word(text), _role_word(entity.text)
        if mine is not None and theirs is not None and mine != theirs:
            return False
    return not want or want <= ent_colours


#: Prepositions that put a place elsewhere: "boats on the water outside the city", "a farm away from the town"
#: are not drawn in the city or the town.
_ELSEWHERE = frozenset({"outside", "beyond", "away", "out"})


def _outside_of(doc: Doc, m: Mention) -> bool:
    """Whether a place is named as somewhere the scene is not ("outside (of) the city", "away from town")."""
    head = doc[m.head]
    while head.dep_ == "compound" and head.head.i != head.i:  # "outside the city area"
        head = head.head
    if head.dep_ != "pobj":
        return False
    prep = head.head
    return prep.lower_ in _ELSEWHERE or (prep.lower_ in ("of", "from") and prep.head.lower_ in _ELSEWHERE)


def resolve_mentions(doc: Doc, mentions: list[Mention], previous: Sequence[Mention], state: Discourse) -> None:
    """Pass 2: give each mention its entity ids (new or referred back to)."""
    for k, m in enumerate(mentions):
        if m.kind == "context":
            if state.context is None and not _outside_of(doc, m):
                state.context = lx.CONTEXT_NOUNS.get(m.label)
            continue
        if m.kind == "pronoun":
            m.candidates = _pronoun_candidates(m, mentions, previous, state)
            m.entity_ids = m.candidates[:1]
            if m.candidates and m.pronoun in _IMPLIED_PERSON:
                # the things before it in its sentence: when the one person it fits is the one the relation is of,
                # it is a thing ("a bag is on the sidewalk while a policeman stands behind him": the bag)
                m.stand_ins = _stand_ins(m, mentions, state)
            if not m.entity_ids and m.pronoun in _IMPLIED_PERSON:
                m.candidates = m.entity_ids = _implied_person(doc, m, mentions, state)
            if m.pronoun == "they":
                group = _last_group(doc, m, mentions, previous)
                if group:
                    m.candidates = group
                    m.entity_ids = group
            continue
        if m.kind == "generic":
            _resolve_generic(doc, m, state)
            continue
        if m.kind != "object":
            continue
        if m.distribute:
            for colour in m.distribute:
                props = [colour, *m.properties]
                found = _find_existing(state, m.label, props, exclude=m.entity_ids) if m.definite else None
                ent = found or state.new_entity(m.label, m.text, props, m.sentence)
                m.entity_ids.append(ent.id)
            continue
        if m.definite:
            # "a big dog and small dog", "an adult elephant and baby elephant", "a cow and calf": a bare noun
            # joined by "and" to a thing of its kind is another one, not that one again
            coordinated = _conjoined_before(doc, mentions, k) if not m.plural and m.count == 1 and (
                doc[m.start].pos_ not in ("DET", "PRON")
            ) else set()
            existing = [e for e in state.entities if e.label == m.label and _compatible(e, m.properties, m.text)
                        and e.id not in coordinated]
            if existing:
                if m.plural or m.count > 1:
                    chosen = existing[-m.count :] if m.explicit_count else existing
                    m.entity_ids = [e.id for e in chosen]
                else:
                    m.entity_ids = [existing[-1].id]
                continue
        for _ in range(m.count):
            m.entity_ids.append(state.new_entity(m.label, m.text, m.properties, m.sentence).id)


def _conjoined_before(doc: Doc, mentions: Sequence[Mention], k: int) -> set[str]:
    """The entities of the mentions that "and" or commas alone join to mention ``k`` before it ("A, B and C")."""
    out: set[str] = set()
    j = k
    while j > 0 and mentions[j - 1].sentence == mentions[k].sentence and (
        joined_by_and(doc, mentions[j - 1], mentions[j])
    ):
        out.update(mentions[j - 1].entity_ids)
        j -= 1
    return out


#: A "she" or "he" with no one to refer to names a person of its own: drawn as a woman or a man.
_IMPLIED_PERSON = {"she": "woman", "he": "man"}


def _implied_person(doc: Doc, m: Mention, mentions: Sequence[Mention], state: Discourse) -> list[str]:
    """The person an unresolved "she" / "he" names, made once per pronoun; none when the description has a person
    or an animal it may name ("a dog wags his tail": the dog's), nor for a possessive that has the sentence's
    subject to be the owner: in a sentence of the unexpected a thing does what a person does ("the toaster is
    brushing her teeth", "a lamp combing his hair": the toaster's teeth, no woman to draw)."""
    if m.pronoun in state.implied:
        return [state.implied[m.pronoun]]
    tok = doc[m.head]
    owner = _acting_subject(doc, tok, mentions) if tok.dep_ == "poss" else None
    if owner is not None:
        # "a lamp holds a bag over her shoulder": the lamp's shoulder, so the bag is above the lamp; and an
        # animal's ("a giraffe holds a cup over her head": above the giraffe); and the pronoun said again is the
        # same one's ("a couch with his hand on his pocket": the couch's pocket too, no man)
        state.implied[m.pronoun] = owner.entity_ids[0]
        return owner.entity_ids[:1]
    dressed = _acting_thing(doc, tok, mentions, dressed_only=True)
    if dressed is not None:
        # "a train in a tiny hat with a bird above him": the one dressed as a person, though an animal is named;
        # and its ear ("a sandwich in uniform with a phone up to his ear")
        return dressed.entity_ids[:1]
    if any(e.label in lx.ANIMATE_LABELS for e in state.entities):
        return []
    actor = None if tok.dep_ == "poss" else _acting_thing(doc, tok, mentions)
    if actor is not None:
        # "an oven smiles as he turns", "a bottle swinging a bat at a ball heading towards him": the thing that
        # does what a person does is the one "he" or "him" is, not a man of his own
        state.implied[m.pronoun] = actor.entity_ids[0]
        return actor.entity_ids[:1]
    ent = state.new_entity(_IMPLIED_PERSON[m.pronoun], m.text, (), m.sentence)
    state.implied[m.pronoun] = ent.id
    return [ent.id]


def _acting_subject(doc: Doc, tok: Token, mentions: Sequence[Mention]) -> Mention | None:
    """The drawn thing before the possessive ``tok`` that is the subject of the verb the possessive's noun
    hangs from ("the toaster is brushing her teeth": "teeth" the object of "brushing", whose subject is the
    toaster), or that the verb describes ("a lamp combing his hair"); None if there is none."""
    verb = tok.head.head
    # "a lamp holds a bag over her shoulder", "a vase walking with a cup in her hand": the phrase hangs from the
    # verb, its object or a phrase of its own
    with_on: Token | None = None  # the last "with" the climb passed ("a hot dog with a bottle up to his ear")
    for _ in range(4):
        if verb.pos_ in ("VERB", "AUX") or verb.dep_ not in ("prep", "dobj", "pobj") or verb.head.i == verb.i:
            break
        if verb.lower_ == "with":
            with_on = verb
        verb = verb.head
    phrase = tok.head.head
    if with_on is None and verb.dep_ == "ROOT" and verb.pos_ in NOUN_POS:
        # a verbless caption's thing "with" another, the phrase hung on the thing: "a lamp with a phone up to her
        # ear"
        with_on = next((c for c in verb.children if c.dep_ == "prep" and c.lower_ == "with" and c.i < tok.i), None)
    if with_on is not None and with_on.head.i == verb.i:
        phrase = with_on  # what has the thing "with" it owns what that thing is at
    if verb.pos_ not in ("VERB", "AUX") and phrase.lower_ == "with" and phrase.head.i == verb.i and verb.i < tok.i:
        # "a banana with his hand", "a toaster with his bowl on a table": what has it "with" it is its owner, a
        # thing in the place of a person in a sentence of the unexpected (no man of his own)
        found = mention_at(mentions, verb.i)
        return found if found is not None and found.kind == "object" and found.entity_ids else None
    if verb.pos_ not in ("VERB", "AUX"):
        return None
    doer = next((c for c in verb.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    if doer is None and verb.dep_ in ("acl", "relcl"):
        doer = verb.head
    clause = verb
    while doer is None and clause.dep_ in ("xcomp", "advcl", "conj") and clause.head.i != clause.i:
        # "a cell phone standing up posing with his bowl": the subject of the verb the participle says more of
        clause = clause.head
        doer = next((c for c in clause.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    if doer is None and clause.dep_ == "ROOT":
        # "a surfboard holding a ball in his hands": a caption with no finite verb, its subject parsed as a
        # modifier of the participle (an adverb, even); the thing named before the verb
        doer = next((c for c in clause.children if c.i < clause.i and c.dep_ in ("npadvmod", "dep", "advmod", "amod")
                     and (m := mention_at(mentions, c.i)) is not None and m.kind == "object"), None)
    found = mention_at(mentions, doer.i) if doer is not None and doer.i < tok.i else None
    return found if found is not None and found.kind == "object" and found.entity_ids else None


def _acting_thing(doc: Doc, tok: Token, mentions: Sequence[Mention], *, dressed_only: bool = False
                  ) -> Mention | None:
    """The drawn thing before the pronoun ``tok`` in its sentence that acts as a person does: the subject of a
    verb, or a noun an active -ing form describes ("an oven smiles", "a bottle swinging a bat"), first in the
    sentence and no other thing's part (with ``dressed_only``, only one dressed as a person is). None if there is
    none."""
    sent = tok.sent
    first = next((m for m in mentions if m.kind == "object" and sent.start <= m.head < tok.i and m.entity_ids), None)
    if first is None:
        return None
    head = doc[first.head]
    if dressed_only:
        return first if _dressed(head) else None
    # (or its verb in -s tagged a noun it modifies: "an oven smiles as he turns", "oven" an adjective of "smiles")
    verb_next = head.i + 1 < len(doc) and doc[head.i + 1].i == head.head.i and misread_verb(doc, head.i + 1)
    acts = verb_next or (head.dep_ in ("nsubj", "nsubjpass") and head.head.pos_ in ("VERB", "AUX")) or (
        head.dep_ == "ROOT" and any(c.dep_ in ("acl", "relcl") and c.tag_ == "VBG" for c in head.children)
    ) or _dressed(head)
    return first if acts else None


def _dressed(tok: Token) -> bool:
    """Is the thing at ``tok`` dressed as a person is: "in" clothes or a hat, or "with" a hat or glasses ("a
    toaster in a red hat with a clock behind her": the toaster is the one "her" is)?"""
    for prep in tok.children:
        if prep.dep_ == "prep" and prep.lower_ in ("in", "with"):
            worn = next((c for c in prep.children if c.dep_ == "pobj"), None)
            # ("with" clothes may lie beside it, "a bed with a dress"; a hat or glasses it has are worn)
            if worn is not None and (lemma(worn) in lx.WEARABLE_LABELS or (
                prep.lower_ == "in" and lemma(worn) in lx.WORN_NOUNS
            )):
                return True
    return False


def _resolve_generic(doc: Doc, m: Mention, state: Discourse) -> None:
    """ "A bus stops. The vehicle is red.": a definite general word names the last entity of a kind it covers
    (and becomes an object mention). Otherwise, when the description names no member of its class and no
    narrower class ("a bus and other vehicles", "a meal of vegetables") and no named thing owns it ("its food"),
    it is drawn as representative members (:mod:`app.language.members`); else, or when its class has no kinds
    ("items"), it is not drawn."""
    kinds = lx.GENERIC_NOUNS.get(m.label)
    word = doc[m.head].lower_
    fits = [e for e in state.entities if kinds is None or e.label in kinds]
    if m.definite and fits:
        m.kind = "object"
        m.entity_ids = [e.id for e in fits[-m.count:]] if m.plural else [fits[-1].id]
        return
    named = sorted(state.named_labels & kinds) if kinds is not None else []
    others: frozenset[str] = frozenset()
    if named and _another_thing_than(doc, m, named):
        # "a white vehicle being towed by a tow truck": the vehicle is not the truck, nor one of its kind
        others, named = frozenset(named), []
    named = named or _examples(doc, m, state)
    narrower = kinds is not None and any(c < kinds for c in state.named_classes)
    drawable = kinds is not None and m.label not in lx.VAGUE_CLASS_WORDS
    pictured = members.pictured_of(doc)
    ranked = members.ranked_members(kinds or (), state.setting, state.room, pictured,
                                    lx.CLASS_PROTOTYPES.get(m.label, ())) if drawable else []
    ranked = [r for r in ranked if r not in others] if others else ranked
    # a class word owned by a thing the description names is that thing's, not more things to draw ("a giraffe
    # eating its food", "a man with his gear")
    owned = bool(state.named_labels) and any(c.dep_ == "poss" for c in doc[m.head].children)
    if named or narrower or owned or not ranked:
        why = (lx.NotDrawnKind.MEMBER_NAMED.format(members=", ".join(named)) if named
               else lx.NotDrawnKind.NARROWER_NAMED if narrower else lx.NotDrawnKind.GENERIC.format(word=word))
        note_not_drawn(doc, m.head, why, m.sentence)
        return
    drawn = members.members_to_draw(ranked, _members_count(doc, m))
    m.kind = "object"
    m.entity_ids = [state.new_entity(label, m.text, m.properties, m.sentence).id for label in drawn]
    note_not_drawn(doc, m.head, lx.NotDrawnKind.DRAWN_AS_MEMBERS.format(members=", ".join(drawn)), m.sentence)


#: Verbs that say what a thing is, not what it does to another: "a bus is a large vehicle".
_BEING_VERBS = frozenset({"be", "become", "seem", "look", "appear", "remain"})


def _another_thing_than(doc: Doc, m: Mention, named: list[str]) -> bool:
    """Is the class word ``m`` ("a vehicle") a thing of its own, not the member of its class named with it: said
    with "a" / "an", and tied to every such member by a verb or a preposition, of which the two are different
    parts ("a vehicle being towed by a truck", "a truck pulling a vehicle", "a vehicle parked next to a bus";
    not "a bus and other vehicles", "vehicles such as a bus")."""
    head = doc[m.head]
    if not any(c.dep_ == "det" and c.lower_ in ("a", "an") for c in head.children):
        return False
    found = False
    for t in head.sent:
        if t.i == head.i or t.pos_ not in ("NOUN", "PROPN") or lx.canonical_label(lemma(t)) not in named:
            continue
        up_head = [head, *head.ancestors]
        up_t = [t, *t.ancestors]
        common = next((a for a in up_head if any(a.i == b.i for b in up_t)), None)
        if common is None:
            return False
        between = [a for a in up_head if a.i != common.i][: next(
            k for k, a in enumerate(up_head) if a.i == common.i)]
        between += up_t[: next(k for k, b in enumerate(up_t) if b.i == common.i)]
        between = [a for a in between if a.i not in (head.i, t.i)]
        if any(a.dep_ in ("conj", "appos") for a in (head, t, *between)):
            return False  # ("a bus and other vehicles")
        # tied by a verb that is no "be" ("a bus is a vehicle", "a truck, a vehicle that looks new") or a preposition
        ties = [a for a in (*between, common) if a.i not in (head.i, t.i)]
        if not any((a.pos_ in ("VERB", "AUX") and a.lemma_.lower() not in _BEING_VERBS) or a.pos_ == "ADP"
                   for a in ties):
            return False
        if common.pos_ in ("VERB", "AUX") and common.lemma_.lower() in _BEING_VERBS:
            return False
        found = True
    return found


#: Words after a class word that name its members one by one: "furnishings including a plant", "fruit such as
#: apples", "animals like cows": the things named are the class's members, whatever kinds the lexicon gives it.
_EXAMPLE_WORDS = frozenset({"including", "like", "especially", "incl"})


def _examples(doc: Doc, m: Mention, state: Discourse) -> list[str]:
    """The labels of the things named as examples right after the class word ``m`` (:data:`_EXAMPLE_WORDS`,
    "such as"), in the order written, or []."""
    k = m.end
    if k < len(doc) and doc[k].lower_ in _EXAMPLE_WORDS:
        k += 1
    elif k + 1 < len(doc) and doc[k].lower_ == "such" and doc[k + 1].lower_ == "as":
        k += 2
    else:
        return []
    out: list[str] = []
    for t in doc[k : doc[k].sent.end if k < len(doc) else k]:
        if t.pos_ in ("VERB", "AUX", "ADP") and t.lower_ not in ("of",):
            break  # the list of examples ends at the next verb or place
        label = lx.canonical_label(lemma(t))
        if t.pos_ in ("NOUN", "PROPN") and label in state.named_labels and label not in out:
            out.append(label)
    return out


def _members_count(doc: Doc, m: Mention) -> int:
    """How many members a class word stands for: its number, its quantity words' preferred count, a plural's or
    a bare mass noun's default (:data:`~app.language.members.PLURAL_MEMBERS`), else one."""
    if m.explicit_count:
        return m.count
    mass = m.label in lx.MASS_CLASS_WORDS and not any(
        t.pos_ == "DET" and t.lower_ in ("a", "an", "one") for t in doc[m.start : m.head])
    several = m.plural or mass
    said = quantity_of(doc, replace(m, plural=several), doc[m.head].sent.start)
    if isinstance(said, Reading) and said.pref is not None:
        return max(1, said.pref)
    return members.PLURAL_MEMBERS if several else 1


def _find_existing(state: Discourse, label: str, props: Sequence[str], exclude: Sequence[str]) -> Entity | None:
    for e in reversed(state.entities):
        if e.label == label and e.id not in exclude and _compatible(e, props):
            return e
    return None


def _fits(entity: Entity, pronoun: str) -> bool:
    if pronoun == "he":
        return entity.label in lx.MALE_LABELS or entity.label in lx.PERSON_LABELS - lx.FEMALE_LABELS
    if pronoun == "she":
        return entity.label in lx.FEMALE_LABELS or entity.label in lx.PERSON_LABELS - lx.MALE_LABELS
    if pronoun == "it":
        return entity.label not in lx.PERSON_LABELS
    return True


def _pronoun_candidates(m: Mention, mentions: Sequence[Mention], previous: Sequence[Mention],
                        state: Discourse) -> list[str]:
    """Referents of a pronoun, preferred first: the subject of its own sentence, then the subject of the
    sentence before (centering: "A cup is on a table. Another cup is next to it." means the first cup), then
    most recent first."""
    before = [x for x in mentions if x.kind == "object" and x.end <= m.start and x.entity_ids]
    earlier = [x for x in previous if x.kind == "object" and x.entity_ids]
    ordered: list[str] = []
    if before:
        ordered.extend(before[0].entity_ids[:1])
    if earlier:
        last_sentence = [x for x in earlier if x.sentence == earlier[-1].sentence]
        ordered.extend(last_sentence[0].entity_ids[:1])
    for x in reversed(before + earlier):
        ordered.extend(reversed(x.entity_ids))
    seen: list[str] = []
    for eid in ordered:
        if eid not in seen and _fits(state.by_id(eid), m.pronoun):
            seen.append(eid)
    return seen


def _stand_ins(m: Mention, mentions: Sequence[Mention], state: Discourse) -> list[str]:
    """The things before the pronoun ``m`` in its own sentence that "he" / "she" does not fit, the sentence's first
    one first: in a sentence of the unexpected a thing takes a person's place, and its pronoun."""
    before = [x for x in mentions if x.kind == "object" and x.end <= m.start and x.entity_ids
              and x.sentence == m.sentence]
    ordered = [*before[0].entity_ids[:1], *(e for x in reversed(before) for e in reversed(x.entity_ids))] if before \
        else []
    out: list[str] = []
    for eid in ordered:
        if eid not in out and not _fits(state.by_id(eid), m.pronoun) and state.by_id(eid).label not in (
            lx.ANIMATE_LABELS
        ):
            out.append(eid)
    return out


def _last_group(doc: Doc, m: Mention, mentions: Sequence[Mention], previous: Sequence[Mention]) -> list[str]:
    """What "they" names: the last plural phrase, or the last phrases joined by "and"."""
    objs = [x for x in list(previous) + [x for x in mentions if x.end <= m.start] if x.kind == "object"]
    for k in range(len(objs) - 1, -1, -1):
        x = objs[k]
        if len(x.entity_ids) > 1:
            return list(x.entity_ids)
        if k > 0 and objs[k - 1].sentence == x.sentence and joined_by_and(doc, objs[k - 1], x):
            return [*objs[k - 1].entity_ids, *x.entity_ids]
    return []
