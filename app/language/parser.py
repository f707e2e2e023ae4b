"""Descriptions -> entities and relation frames (dissertation section 4.4.1, Fig. 4.3).

The dissertation runs a semantic role labeller and a POS tagger; here one spaCy pipeline gives tokens, tags,
lemmas and a dependency parse, and four passes over each document build the :class:`Description`:

1. **Mentions.** Noun phrases are chunked from the tags (not from spaCy's noun chunks, which split
   "the grey and yellow parts"): a head noun, multiword labels kept whole ("teddy bear"), its adjectives as
   properties, its count ("two dogs", "a couple of cats"; a plural without a number draws two, "many" four,
   at most :data:`~app.language.lexicon.MAX_COUNT` of one mention). Coordinated colours on a plural head make
   one entity per colour ("the grey and yellow parts"). Context nouns (room, beach, road, field, square) set
   the scene context and are not entities; backdrop nouns (sky, grass), abstract nouns (side, top, time) and
   body parts (eyes, tail) are not entities either; a part noun names its whole ("a toilet seat" -> toilet,
   "the hood of a car" -> car).
2. **Reference.** An indefinite phrase introduces new entities; a definite or bare one refers back to the
   most recent entity of that label with compatible properties ("the dog", "the green workpiece"), else
   introduces one. "the green one" takes the label of the last object named. Pronouns resolve to a fitting
   entity: first the subject of their own sentence, else the most recent one.
3. **Relations.** Relation phrases are matched from :mod:`app.language.relations` (longest match). The theme
   is the object phrase that follows (and every phrase conjoined with it: conjunctions distribute); the agent
   is found by climbing the dependency tree from the phrase: a noun it modifies, else the subject of the
   verb it modifies (copula, participle, relative clause, "there is"), else the nearest object before it.
   "each other" relates the members of the agent group (each to the one before it, so the dependency
   relation matrix stays acyclic); "between A and B" keeps two themes; "A with B on it" makes B the agent.
   A relation whose theme is a context or backdrop noun gives no frame ("a dog in a room").
4. **Frames.** (Agent, Agent property, Verb, Relation, Theme, Theme property) for each agent x theme pair.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from app.errors import SketchbotInputError
from app.language import lexicon as lx
from app.language.model import Description, Entity, Relation, RelationFrame
from app.language.nlp import Doc, Span, Token, load_nlp  # spaCy's types: imported there, torch hidden
from app.language.relations import POSSESSIVES, VERB_RELATIONS, PhraseMatch, match_phrases
from app.language.text import control_character_problem, read_digits

#: The longest description parsed; longer texts are refused before any parsing.
MAX_TEXT_CHARS = 2000
#: Longest word looked at; longer "words" (random input) are not names of objects.
_MAX_WORD_CHARS = 40

_PRONOUNS = {
    "it": "it",
    "itself": "it",
    "they": "they",
    "them": "they",
    "themselves": "they",
    "he": "he",
    "him": "he",
    "himself": "he",
    "she": "she",
    "her": "she",
    "herself": "she",
}
_POSS_PRONOUNS = {"its": "it", "his": "he", "her": "she", "their": "they"}
_INDEFINITE = {"a", "an", "another", "one", "some", "any", "each", "every"}
_DEFINITE = {"the", "this", "that", "these", "those", "its", "his", "her", "their", "my", "your", "our", "both"}
_DEGREE = {"very", "really", "quite", "rather", "extremely", "so", "too", "pretty", "fairly", "super", "slightly"}
_NOT_PROPERTIES = {"other", "another", "same", "next", "such", "only", "own", "many", "few", "several", "various"}
_SUBJECT_DEPS = {"nsubj", "nsubjpass", "csubj", "expl"}
_NOUNISH = {"NOUN", "PROPN"}
_MULTI_KEYS = frozenset(k for k in (*lx.MULTIWORD_LABELS, *lx.SYNONYMS, *lx.CONTEXT_NOUNS) if " " in k)


@dataclass
class Mention:
    """A noun phrase of the text: tokens ``[start, end)`` of the document, head token ``head``."""

    start: int
    end: int
    head: int
    kind: str  # object | context | backdrop | pronoun | each_other
    label: str = ""
    text: str = ""
    properties: list[str] = field(default_factory=list)
    distribute: list[str] = field(default_factory=list)  # coordinated colours: one entity each
    count: int = 1
    explicit_count: bool = False
    plural: bool = False
    definite: bool = False
    anaphoric_one: bool = False
    pronoun: str = ""
    sentence: int = 0
    entity_ids: list[str] = field(default_factory=list)
    candidates: list[str] = field(default_factory=list)  # pronoun referents, preferred first


@dataclass
class _State:
    entities: list[Entity] = field(default_factory=list)
    counters: dict[str, int] = field(default_factory=dict)
    context: str | None = None

    def new_entity(self, label: str, text: str, properties: Sequence[str], sentence: int) -> Entity:
        n = self.counters.get(label, 0) + 1
        self.counters[label] = n
        kinds: dict[str, list[str]] = {}
        for p in properties:
            kinds.setdefault(lx.property_kind(p), []).append(p)
        ent = Entity(
            id=f"{label.replace(' ', '_')}_{n}",
            label=label,
            text=text,
            properties=tuple(properties),
            sentence=sentence,
            property_kinds={k: tuple(v) for k, v in kinds.items()},
        )
        self.entities.append(ent)
        return ent

    def by_id(self, entity_id: str) -> Entity:
        for e in self.entities:
            if e.id == entity_id:
                return e
        raise KeyError(entity_id)


# --------------------------------------------------------------------------------------------- checks


def check_text(text: object) -> str:
    """The text to parse, or SketchbotInputError for non-text, empty text, text over MAX_TEXT_CHARS or text with
    a control character."""
    if not isinstance(text, str):
        raise SketchbotInputError(f"a description must be text, not {type(text).__name__}")
    if len(text) > MAX_TEXT_CHARS:
        raise SketchbotInputError(
            f"description is {len(text)} characters long; the limit is {MAX_TEXT_CHARS}. Describe fewer objects."
        )
    problem = control_character_problem(text, "description")
    if problem is not None:
        raise SketchbotInputError(problem)
    if not text.strip():
        raise SketchbotInputError("description is empty: describe a scene, e.g. 'a dog sits in front of a sofa'")
    return text


def _preview(text: str, n: int = 60) -> str:
    flat = " ".join(text.split())
    return flat if len(flat) <= n else flat[: n - 3] + "..."


# --------------------------------------------------------------------------------------------- public API


def parse_description(text: str) -> Description:
    """Read one description into entities, relation frames and context (section 4.4.1).

    Raises :class:`SketchbotInputError` for empty text, text over :data:`MAX_TEXT_CHARS` characters (not
    parsed) or a text that names no drawable object.
    """
    check_text(text)
    doc = load_nlp()(normalise_space(text))
    return _with_text(description_from_doc(doc), text)


def parse_descriptions(texts: Sequence[str], *, batch_size: int = 64) -> list[Description | SketchbotInputError]:
    """Parse many descriptions in one ``nlp.pipe`` batch; a bad text gives its error in its place."""
    out: list[Description | SketchbotInputError | None] = [None] * len(texts)
    good: list[tuple[int, str]] = []
    for i, t in enumerate(texts):
        try:
            good.append((i, check_text(t)))
        except SketchbotInputError as exc:
            out[i] = exc
    nlp = load_nlp()
    docs = nlp.pipe((normalise_space(t) for _, t in good), batch_size=batch_size)
    for (i, t), doc in zip(good, docs, strict=True):
        try:
            out[i] = _with_text(description_from_doc(doc), t)
        except SketchbotInputError as exc:
            out[i] = exc
    return [o for o in out if o is not None]


def normalise_space(text: str) -> str:
    """Runs of spaces and tabs -> one space; line breaks kept (they end sentences)."""
    text = re.sub(r"[^\S\n]+", " ", text)
    # "on B. B is": a capital letter before a full stop is a name ending a sentence, not an initial
    text = _LETTER_STOP.sub(r"\1 .", text)
    return re.sub(r" ?\n[\s]*", "\n", text).strip()


_LETTER_STOP = re.compile(r"(?<=[a-z] )([A-Z])\.(?=\s|$)")  # after a lower-case word: not "Mr. B. Smith"
_LETTER_STOP_BACK = re.compile(r"(?<=[a-z] )([A-Z]) \.(?=\s|$)")


def _with_text(desc: Description, text: str) -> Description:
    return Description(text=text, entities=desc.entities, frames=desc.frames, context=desc.context,
                       sentences=desc.sentences)


def description_from_doc(doc: Doc) -> Description:
    """The four passes of the module docstring over one parsed document."""
    state = _State()
    sentences = list(doc.sents)
    frames: list[RelationFrame] = []
    all_mentions: list[Mention] = []
    for s_index, sent in enumerate(sentences):
        mentions = find_mentions(doc, sent, s_index, all_mentions)
        resolve_mentions(doc, mentions, all_mentions, state)
        all_mentions.extend(mentions)
        frames.extend(sentence_frames(doc, sent, mentions, state))
    if not state.entities:
        raise SketchbotInputError(
            f"no drawable object found in {_preview(doc.text)!r}: name at least one object, "
            "e.g. 'a dog sits in front of a sofa'"
        )
    return Description(
        text=doc.text,
        entities=tuple(state.entities),
        frames=tuple(_dedupe(frames)),
        context=state.context,
        sentences=tuple(_LETTER_STOP_BACK.sub(r"\1.", s.text.strip()) for s in sentences),
    )


def _dedupe(frames: Iterable[RelationFrame]) -> list[RelationFrame]:
    seen: set[tuple[str, str, tuple[str, ...]]] = set()
    out = []
    for f in frames:
        key = (f.agent, f.relation.value, f.themes)
        if key not in seen:
            seen.add(key)
            out.append(f)
    return out


# --------------------------------------------------------------------------------------------- pass 1


def _lower(tok: Token) -> str:
    return tok.lower_


def _lemma(tok: Token) -> str:
    low = tok.lower_
    if low in lx.PLURALS:
        return lx.PLURALS[low]
    lem = tok.lemma_.lower()
    if tok.tag_ in ("NNS", "NNPS") and lem == low and low.endswith("s") and len(low) > 3 and not low.endswith("ss"):
        lem = low[:-1]  # the small model leaves some plurals unlemmatised
    return lem if lem and lem.isalpha() else low


def _is_plural(tok: Token) -> bool:
    low = tok.lower_
    if low in lx.PLURALS and lx.PLURALS[low] != low:
        return True
    return tok.tag_ in ("NNS", "NNPS") or (tok.pos_ in _NOUNISH and tok.lemma_.lower() != low and low.endswith("s"))


def _word_ok(tok: Token) -> bool:
    return len(tok.text) <= _MAX_WORD_CHARS and any(c.isalpha() for c in tok.text)


def _is_property_word(tok: Token) -> bool:
    return tok.lower_ in lx.PROPERTY_KINDS


def _nounish(tok: Token) -> bool:
    """Can this token head (or be part of) an object name?"""
    if not _word_ok(tok):
        return False
    low = tok.lower_
    if low in _PRONOUNS or low in _POSS_PRONOUNS or low in ("one", "ones"):
        return False
    if _letter_name(tok):
        return True
    lem = _lemma(tok)
    if tok.pos_ in _NOUNISH:
        if (
            low.endswith("ing")
            and len(low) > 5
            and lem not in lx.KNOWN_LABELS
            and lem not in lx.ING_NOUNS
            and tok.i > 0
            and tok.doc[tok.i - 1].pos_ != "DET"
        ):
            return False  # "a zebra standing next to": a participle the tagger took for a noun
        return tok.is_alpha or "-" in tok.text
    if lem not in lx.KNOWN_LABELS:
        return False
    if tok.pos_ in ("VERB", "AUX"):
        prev = tok.doc[tok.i - 1] if tok.i > 0 else None
        return prev is not None and (prev.pos_ in ("DET", "ADJ", "NUM") or prev.lower_ in ("to", "of", "and"))
    return tok.pos_ not in ("ADP", "DET", "CCONJ", "PRON")


#: Dependencies of a single capital letter used as an object's name ("A is on B"), not as the article.
_LETTER_DEPS = frozenset({"nsubj", "nsubjpass", "dobj", "pobj", "conj", "attr", "appos"})


def _letter_name(tok: Token) -> bool:
    """A single capital letter naming an object ("A is on B. B is on A."): the tagger reads the first "A"
    as an article, but as a subject or object it is a name."""
    return len(tok.text) == 1 and "A" <= tok.text <= "Z" and tok.text != "I" and tok.dep_ in _LETTER_DEPS


def _number(tok: Token) -> int | None:
    low = tok.lower_
    if low in lx.NUMBER_WORDS and low != "one":
        return lx.NUMBER_WORDS[low]
    if low == "one":
        return 1
    # digits are read whatever their length: "1000000 dogs" is refused as too many, like "a thousand dogs"
    return read_digits(low)


def _word_table(doc: Doc) -> tuple[list[str], list[str], list[bool]]:
    """Lower-case words, lemmas and is-alpha flags of a document, computed once and kept on the doc."""
    table = doc.user_data.get("sketchbot_words")
    if table is None:
        table = ([t.lower_ for t in doc], [_lemma(t) for t in doc], [t.is_alpha for t in doc])
        doc.user_data["sketchbot_words"] = table
    return table


def _multiword(doc: Doc, head: int, lo: int) -> tuple[int, str] | None:
    """A multiword label ending at ``head`` (first token index, label), or None."""
    lows, lemmas, alphas = _word_table(doc)
    for length in (3, 2):
        start = head - length + 1
        if start < lo or not all(alphas[start : head + 1]):
            continue
        words = [*lows[start:head], lemmas[head]]
        key = " ".join(words)
        if key in _MULTI_KEYS:
            return start, key
        # "motorbike" spelt as two words etc: the joined form
        joined = "".join(words)
        if length == 2 and (joined in lx.SYNONYMS or joined in lx.MULTIWORD_LABELS):
            return start, joined
    return None


def find_mentions(doc: Doc, sent: Span, s_index: int, previous: Sequence[Mention]) -> list[Mention]:
    """Pass 1: the noun phrases of one sentence, in order."""
    mentions: list[Mention] = []
    lo = sent.start
    i = sent.start
    floor = sent.start  # first token not yet part of a mention
    last_label = next((m.label for m in reversed(previous) if m.kind == "object"), "")
    forced = _multiword_spans(doc, sent)
    inside = {k for a, b in forced.items() for k in range(b, a)}
    while i < sent.end:
        tok = doc[i]
        low = tok.lower_
        # "each other", "one another"
        if low in ("each", "one") and i + 1 < sent.end and doc[i + 1].lower_ in ("other", "another"):
            mentions.append(Mention(i, i + 2, i + 1, "each_other", text=f"{low} {doc[i + 1].lower_}",
                                    sentence=s_index))
            i += 2
            floor = i
            continue
        poss_ref = low in _POSS_PRONOUNS and _poss_of_non_entity(doc, i)
        if (low in _PRONOUNS and tok.pos_ == "PRON" and not (low == "her" and tok.dep_ == "poss")) or poss_ref:
            kind = _PRONOUNS.get(low) or _POSS_PRONOUNS[low]
            mentions.append(Mention(i, i + 1, i, "pronoun", pronoun=kind, text=tok.text, sentence=s_index))
            i += 1
            floor = i
            continue
        if i in inside:
            i += 1
            continue
        is_head = i in forced or (
            _nounish(tok) and not (i + 1 < sent.end and _continues_noun(doc, i, sent.end))
        )
        if is_head and _is_property_word(tok) and _coordinated_modifier(doc, i, sent.end):
            is_head = False  # "the grey and yellow parts": "grey" modifies "parts"
        one_head = low in ("one", "ones") and i > lo and doc[i - 1].pos_ in ("ADJ", "DET") and (
            doc[i - 1].lower_ not in ("each", "no", "every", "any")
        ) and not (i + 1 < sent.end and doc[i + 1].lower_ == "of")
        if not (is_head or one_head):
            i += 1
            continue
        mention = _build_mention(doc, i, max(floor, lo), sent, s_index, last_label if one_head else "")
        i += 1
        if mention is None:
            continue
        floor = mention.end
        mentions.append(mention)
        if mention.kind == "object":
            last_label = mention.label
    return mentions


def _multiword_spans(doc: Doc, sent: Span) -> dict[int, int]:
    """Multiword labels in a sentence, whatever their tags: last token index -> first token index."""
    out: dict[int, int] = {}
    for end in range(sent.start + 1, sent.end):
        hit = _multiword(doc, end, sent.start)
        if hit is not None and " " in hit[1] and hit[1] not in lx.CONTEXT_NOUNS:
            out[end] = hit[0]
    return out


def _coordinated_modifier(doc: Doc, i: int, end: int) -> bool:
    """Is the property word at ``i`` followed by ", / and <adjective>... <noun>"?"""
    k = i + 1
    if k >= end or not (doc[k].pos_ == "CCONJ" or doc[k].lower_ == ","):
        return False
    k += 1
    if k < end and doc[k].pos_ == "CCONJ":
        k += 1
    seen_adj = False
    while k < end and (doc[k].pos_ == "ADJ" or _is_property_word(doc[k]) or doc[k].pos_ == "CCONJ"):
        seen_adj = True
        k += 1
    return seen_adj and k < end and _nounish(doc[k])


def _poss_of_non_entity(doc: Doc, i: int) -> bool:
    """A possessive pronoun whose noun is a side or part word ("to its left", "on his head") is a reference."""
    nxt = doc[i + 1] if i + 1 < len(doc) else None
    if nxt is None:
        return False
    word = _lemma(nxt)
    return word in lx.NON_ENTITY_NOUNS or word in lx.BODY_PARTS or word in lx.PART_NOUNS


def _continues_noun(doc: Doc, i: int, end: int) -> bool:
    """Does the noun at ``i`` modify a following noun (a compound: "window sill", "teddy bear")?"""
    nxt = doc[i + 1]
    if not _nounish(nxt) and not _multiword_at(doc, i + 1, end):
        return False
    if nxt.lower_ in lx.NON_ENTITY_NOUNS and nxt.lower_ not in ("part",):
        # "the dog front" is not a compound, "a bed side" rarely: treat the non-entity noun as separate
        return False
    return not (doc[i].tag_ in ("NNS", "NNPS") and doc[i].dep_ != "compound")


def _multiword_at(doc: Doc, i: int, end: int) -> bool:
    return i < end and any(doc[i : j + 1].text.lower() in lx.MULTIWORD_LABELS for j in range(i + 1, min(end, i + 3)))


def _build_mention(doc: Doc, head: int, floor: int, sent: Span, s_index: int, one_label: str) -> Mention | None:
    tok = doc[head]
    if one_label:
        label, name_start = one_label, head
        mention_kind = "object"
    else:
        mw = _multiword(doc, head, floor)
        if mw is not None:
            name_start, surface = mw
        else:
            name_start, surface = head, _lemma(tok)
        if surface in lx.CONTEXT_NOUNS:
            mention_kind = "context"
        elif surface in lx.BACKDROP_NOUNS:
            mention_kind = "backdrop"
        elif surface in lx.NON_ENTITY_NOUNS or (
            surface in lx.GROUP_NOUNS or surface in lx.PART_NOUNS or surface in lx.BACKDROP_NOUNS
        ) and _followed_by_of(doc, head, sent.end):
            return None
        else:
            mention_kind = "object"
        label = lx.canonical_label(surface)
    # walk left over modifiers
    start = name_start
    j = name_start - 1
    props: list[str] = []
    distribute: list[str] = []
    count: int | None = None
    definite = False
    determiner_seen = False
    coordinated = False
    compounds: list[Token] = []
    while j >= floor:
        t = doc[j]
        low = t.lower_
        if t.pos_ == "DET" or low in _INDEFINITE | _DEFINITE and t.pos_ in ("DET", "PRON", "NUM"):
            if low in _DEFINITE:
                definite = True
            if low == "both":
                count = 2
            determiner_seen = True
            start = j
            j -= 1
            break
        if low in _POSS_PRONOUNS and t.dep_ == "poss":
            definite = True
            start = j
            j -= 1
            break
        n = _number(t)
        # a word of digits counts whatever the tagger made of it, as number words do
        if n is not None and (t.pos_ == "NUM" or low in lx.NUMBER_WORDS or read_digits(low) is not None):
            count = n
            start = j
            j -= 1
            continue
        if t.pos_ == "ADJ" or _is_property_word(t) or (
            t.pos_ == "VERB" and t.tag_ in ("VBN", "VBG") and t.dep_ in ("amod", "compound")
        ):
            if low not in _NOT_PROPERTIES and _word_ok(t):
                props.insert(0, low)
            start = j
            j -= 1
            continue
        if low in _DEGREE and t.pos_ == "ADV":
            start = j
            j -= 1
            continue
        if t.pos_ == "CCONJ" or low == ",":
            # coordinated adjectives: "large and long", "grey and yellow"
            if j - 1 >= floor and (doc[j - 1].pos_ == "ADJ" or _is_property_word(doc[j - 1])):
                coordinated = True
                start = j
                j -= 1
                continue
            break
        if t.pos_ in _NOUNISH and _word_ok(t) and t.is_alpha and low not in lx.NON_ENTITY_NOUNS and (
            t.dep_ == "compound" or doc[j + 1].pos_ in _NOUNISH
        ):
            # an unknown compound modifier ("window sill", "cake plate"): keep it as a property
            props.insert(0, low)
            compounds.insert(0, t)
            start = j
            j -= 1
            continue
        if t.pos_ == "PUNCT" and low == "-":
            start = j
            j -= 1
            continue
        break
    # group nouns before "of": "a couple of dogs", "two of the cats"
    if start - 1 >= floor and doc[start - 1].lower_ == "of" and start - 2 >= floor:
        g = doc[start - 2]
        g_low = _lemma(g)
        if g_low in lx.GROUP_NOUNS or _number(g) is not None:
            n = lx.GROUP_NOUNS.get(g_low) if g_low in lx.GROUP_NOUNS else _number(g)
            if n is not None and n > 1 and count is None:
                count = n
            start = start - 2
            k = start - 1
            while k >= floor and (doc[k].pos_ in ("DET", "ADJ") or _number(doc[k]) is not None):
                if doc[k].lower_ in _DEFINITE:
                    definite = True
                determiner_seen = True
                start = k
                k -= 1
    if mention_kind == "object" and not one_label and (surface in lx.PART_NOUNS or surface in lx.BODY_PARTS):
        # "a toilet seat", "a couch cushion", "a cats tail": the part names its whole
        whole = lx.canonical_label(_lemma(compounds[-1])) if compounds else ""
        if whole in lx.KNOWN_LABELS or (compounds and _lemma(compounds[-1]) in lx.SYNONYMS):
            label = whole
            props = [p for p in props if p != compounds[-1].lower_]
        elif surface in lx.BODY_PARTS:
            return None  # "a bird with red eyes": parts of a body are drawn with it
    if mention_kind != "object":
        return Mention(start, head + 1, head, mention_kind, label=label, text=doc[start : head + 1].text,
                       sentence=s_index)
    colours = [p for p in props if lx.property_kind(p) == "colour"]
    plural = _is_plural(tok) or (one_label != "" and tok.lower_ == "ones")
    if coordinated and plural and len(colours) >= 2:
        distribute = colours
        props = [p for p in props if p not in colours]
    explicit = count is not None
    if count is None:
        count = 2 if plural and not distribute else 1
    if count > lx.MAX_COUNT:
        written = str(count) if count < 10**15 else "that many"  # a 1500-digit count is not repeated back
        raise SketchbotInputError(
            f"{written} {label}s is too many to draw: at most {lx.MAX_COUNT} of one object in a description"
        )
    if count < 1:
        return None
    if not determiner_seen and not explicit and not plural and not distribute:
        definite = True  # a bare singular ("cat is on the desk") refers back like "the cat"
    return Mention(
        start=start,
        end=head + 1,
        head=head,
        kind="object",
        label=label,
        text=doc[start : head + 1].text,
        properties=props,
        distribute=distribute,
        count=count,
        explicit_count=explicit,
        plural=plural,
        definite=definite,
        anaphoric_one=one_label != "",
        sentence=s_index,
    )


def _followed_by_of(doc: Doc, i: int, end: int) -> bool:
    return i + 1 < end and doc[i + 1].lower_ == "of"


# --------------------------------------------------------------------------------------------- pass 2


def _compatible(entity: Entity, properties: Sequence[str]) -> bool:
    """Can an entity be what a definite phrase with these properties names? Colours must agree."""
    ent_colours = set(entity.property_kinds.get("colour", ()))
    want = {p for p in properties if lx.property_kind(p) == "colour"}
    return not want or want <= ent_colours


def resolve_mentions(doc: Doc, mentions: list[Mention], previous: Sequence[Mention], state: _State) -> None:
    """Pass 2: give each mention its entity ids (new or referred back to)."""
    for m in mentions:
        if m.kind == "context":
            if state.context is None:
                state.context = lx.CONTEXT_NOUNS.get(m.label)
            continue
        if m.kind == "pronoun":
            m.candidates = _pronoun_candidates(m, mentions, previous, state)
            m.entity_ids = m.candidates[:1]
            if m.pronoun == "they":
                group = _last_group(doc, m, mentions, previous)
                if group:
                    m.candidates = group
                    m.entity_ids = group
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
            existing = [e for e in state.entities if e.label == m.label and _compatible(e, m.properties)]
            if existing:
                if m.plural or m.count > 1:
                    chosen = existing[-m.count :] if m.explicit_count else existing
                    m.entity_ids = [e.id for e in chosen]
                else:
                    m.entity_ids = [existing[-1].id]
                continue
        for _ in range(m.count):
            m.entity_ids.append(state.new_entity(m.label, m.text, m.properties, m.sentence).id)


def _find_existing(state: _State, label: str, props: Sequence[str], exclude: Sequence[str]) -> Entity | None:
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
                        state: _State) -> list[str]:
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


def _last_group(doc: Doc, m: Mention, mentions: Sequence[Mention], previous: Sequence[Mention]) -> list[str]:
    """What "they" names: the last plural phrase, or the last phrases joined by "and"."""
    objs = [x for x in list(previous) + [x for x in mentions if x.end <= m.start] if x.kind == "object"]
    for k in range(len(objs) - 1, -1, -1):
        x = objs[k]
        if len(x.entity_ids) > 1:
            return list(x.entity_ids)
        if k > 0 and objs[k - 1].sentence == x.sentence:
            between = [t.lower_ for t in doc[objs[k - 1].end : x.start]]
            if between and all(w in ("and", ",", "&") for w in between):
                return [*objs[k - 1].entity_ids, *x.entity_ids]
    return []


# --------------------------------------------------------------------------------------------- pass 3-4


def _mention_at(mentions: Sequence[Mention], i: int) -> Mention | None:
    for m in mentions:
        if m.start <= i < m.end:
            return m
    return None


def _themes_after(doc: Doc, pos: int, end: int, mentions: Sequence[Mention],
                  stops: frozenset[int] = frozenset()) -> list[Mention]:
    """The object phrase right after a relation phrase, and the phrases conjoined with it."""
    i = pos
    found: list[Mention] = []
    while i < end:
        m = _mention_at(mentions, i)
        if m is not None:
            found.append(m)
            i = m.end
            # conjoined: "A and B", "A, B and C"
            if i < end and doc[i].lower_ in ("and", "or", ",", "&"):
                k = i + 1
                if k < end and doc[k].lower_ in ("and", "or"):
                    k += 1
                nxt = _mention_at(mentions, k) or _mention_at(mentions, _skip_pre(doc, k, end))
                if nxt is not None and doc[nxt.head].dep_ in ("nsubj", "nsubjpass"):
                    break  # "on the street and a person is standing": a new clause, not a second theme
                if nxt is not None and nxt.start >= k and nxt.end not in stops:
                    i = nxt.start
                    continue
            break
        t = doc[i]
        if i in stops:
            break
        if t.pos_ in ("DET", "ADJ", "NUM", "ADV", "PART", "SPACE") or t.lower_ in ("of", "the", "-") or (
            t.pos_ in _NOUNISH and _lemma(t) in lx.NON_ENTITY_NOUNS | set(lx.GROUP_NOUNS) | lx.PART_NOUNS
        ) or (t.pos_ == "PRON" and t.lower_ in POSSESSIVES) or (t.pos_ == "PUNCT" and t.lower_ in "[]\"'`-(*") or (
            t.pos_ in _NOUNISH and t.dep_ == "compound"  # left over from a part noun: "the exhaust pipe of"
        ):
            i += 1
            continue
        break
    return found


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
                    if c.dep_ in ("attr", "dobj", "nsubj") and c is not subj:
                        m = _mention_at(mentions, c.i)
                        if m is not None:
                            return m, True
                return None, True
            # relative pronoun: the noun the relative clause modifies
            if verb.dep_ == "relcl":
                return _mention_at(mentions, verb.head.i), True
            return None, True
        m = _mention_at(mentions, subj.i)
        return m, True
    return None, False


def _find_agent(doc: Doc, sent: Span, match: PhraseMatch, themes: Sequence[Mention],
                mentions: Sequence[Mention], theme_heads: set[int]) -> tuple[Mention | None, Token | None]:
    """Climb the dependency tree from the relation phrase to the agent (and the verb, if any)."""
    theme_ids = {id(t) for t in themes}
    tok = doc[match.start]
    verb: Token | None = None
    for _ in range(8):
        h = tok.head
        if h is tok:
            break
        if h.i >= match.start and h.i < match.end:
            tok = h
            continue
        m = _mention_at(mentions, h.i)
        if m is not None and id(m) not in theme_ids and m.kind in ("object", "pronoun") and h.i not in theme_heads:
            return m, verb
        if h.pos_ in ("VERB", "AUX"):
            verb = verb or h
            subj, _ = _subject_of(h, mentions)
            if subj is not None and id(subj) not in theme_ids and subj.kind in ("object", "pronoun"):
                return subj, verb
            if h.dep_ in ("acl", "relcl"):
                m = _mention_at(mentions, h.head.i)
                if m is not None and id(m) not in theme_ids and m.kind in ("object", "pronoun"):
                    return m, verb
            if h.dep_ == "ROOT" and not any(c.dep_ in _SUBJECT_DEPS for c in h.children):
                for c in h.children:
                    # "put the cat on the sofa" (object before the phrase); "on the sofa sits a cat",
                    # "next to the tree is a bench" (phrase fronted, agent after the verb)
                    fronted = match.start < h.i < c.i and c.dep_ in ("dobj", "attr")
                    if (c.dep_ == "dobj" and c.i < match.start) or fronted:
                        m = _mention_at(mentions, c.i)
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
            theme = next((m for m in reversed(mentions) if m.end <= k and m.kind == "object"), None)
            if agent is not None and theme is not None:
                return agent, theme
            return None
    return None


def _entities_for(m: Mention) -> list[str]:
    return list(m.entity_ids)


def sentence_frames(doc: Doc, sent: Span, mentions: list[Mention], state: _State) -> list[RelationFrame]:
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
        if _mention_at(mentions, match.start) is not None and match.poss is None:
            continue  # a relation word inside a noun phrase
        if match.poss is not None:
            pm = _mention_at(mentions, match.poss)
            themes = [pm] if pm is not None else []
        else:
            # "between a car and a bus on the road": the second theme may be followed by another relation
            stops = frozenset() if match.relation is Relation.BETWEEN else starts
            themes = _themes_after(doc, match.end, sent.end, mentions, stops)
        planned.append((match, themes))
        for t in themes:
            theme_heads.add(t.head)
    for match, themes in planned:
        verb: Token | None = None
        if themes:
            agent, verb = _find_agent(doc, sent, match, themes, mentions, theme_heads - {t.head for t in themes})
            if len(themes) == 1 and themes[0].kind == "pronoun":
                pair = _with_clause(doc, sent, match, mentions, pronoun_theme=True)
                if pair is not None:  # "a toy horse with a teddy bear on top of it"
                    agent = pair[0]
        else:
            pair = _with_clause(doc, sent, match, mentions)
            if pair is None:
                continue
            agent, theme = pair
            themes = [theme]
        if agent is None:
            continue
        if verb is None:
            verb = _governing_verb(doc[agent.head], match)
        group = _conjoined(doc, agent, mentions, themes)
        frames.extend(_make_frames(agent, match.relation, match.inverse, themes, verb, sent, state, group))
    frames.extend(_verb_frames(doc, sent, mentions, state))
    return frames


def _governing_verb(tok: Token, match: PhraseMatch) -> Token | None:
    """The verb the agent is the subject or attribute of ("There is a cat on the bed" -> "is")."""
    h = tok.head
    if h is not tok and h.pos_ in ("VERB", "AUX") and tok.dep_ in _SUBJECT_DEPS | {"attr", "dobj"}:
        return h
    return None


def _role(tok: Token) -> str | None:
    """"subj" or "obj" for a noun's syntactic role (through ``conj`` chains), None when unclear."""
    for _ in range(6):
        if tok.dep_ in ("nsubj", "nsubjpass", "expl"):
            return "subj"
        if tok.dep_ in ("pobj", "dobj", "attr", "oprd"):
            return "obj"
        if tok.dep_ != "conj" or tok.head is tok:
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
        between = [t.lower_ for t in doc[prev.end : mentions[k].start]]
        if prev.kind == "object" and id(prev) not in theme_ids and between and all(
            w in ("and", ",", "&") for w in between
        ) and _same_role(doc, prev, mentions[k]):
            group.insert(0, prev)
            k -= 1
        else:
            break
    k = idx
    while k + 1 < len(mentions):
        nxt = mentions[k + 1]
        between = [t.lower_ for t in doc[mentions[k].end : nxt.start]]
        if nxt.kind == "object" and id(nxt) not in theme_ids and between and all(
            w in ("and", ",", "&") for w in between
        ) and _same_role(doc, mentions[k], nxt):
            group.append(nxt)
            k += 1
        else:
            break
    return group


def _make_frames(agent: Mention, relation: Relation, inverse: bool, themes: Sequence[Mention],
                 verb: Token | None, sent: Span, state: _State,
                 group: Sequence[Mention] | None = None) -> list[RelationFrame]:
    s_index = agent.sentence
    themes = [t for t in themes if t.kind not in ("context", "backdrop")]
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
            ids = t.entity_ids if t.pronoun == "they" and len(t.entity_ids) > 1 else cands[:1]
            ids = [c for c in ids if c not in agents]
            if ids:
                theme_groups.append(ids)
        elif t.kind == "object":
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
        for th in g:
            for a in agents:
                if a == th:
                    continue
                if inverse:
                    out.append(_frame(state, th, relation, (a,), verb_text, s_index))
                else:
                    out.append(_frame(state, a, relation, (th,), verb_text, s_index))
    return out


def _frame(state: _State, agent: str, relation: Relation, themes: tuple[str, ...], verb: str | None,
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


def _verb_frames(doc: Doc, sent: Span, mentions: list[Mention], state: _State) -> list[RelationFrame]:
    """Relations carried by a verb and its direct object ("a boy riding a horse" -> boy on horse)."""
    out: list[RelationFrame] = []
    for tok in doc[sent.start : sent.end]:
        if tok.pos_ != "VERB" or tok.lemma_.lower() not in VERB_RELATIONS:
            continue
        obj = next((c for c in tok.children if c.dep_ == "dobj"), None)
        if obj is None:
            continue
        theme = _mention_at(mentions, obj.i)
        subj, _ = _subject_of(tok, mentions)
        if subj is None and tok.dep_ in ("acl", "relcl"):
            subj = _mention_at(mentions, tok.head.i)
        if theme is None or subj is None or theme.kind != "object":
            continue
        out.extend(_make_frames(subj, VERB_RELATIONS[tok.lemma_.lower()], False, [theme], tok, sent, state))
    return out
