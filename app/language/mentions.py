"""Pass 1 of the description parser: mentions, the noun phrases of a sentence that may name objects.

Noun phrases are chunked from the tags (not from spaCy's noun chunks, which split "the grey and yellow parts"): a
head noun, multiword labels kept whole ("teddy bear"), its adjectives as properties, its count ("two dogs", "a
couple of cats"; a plural without a number draws two, "many" four, at most :data:`~app.language.lexicon.MAX_COUNT`
of one mention). Coordinated colours on a plural head make one entity per colour ("the grey and yellow parts").
Context nouns (room, beach, road, field, square) set the scene context and are not entities; backdrop nouns (sky,
grass), abstract nouns (side, top, time) and body parts (eyes, tail) are not entities either; a part noun names its
whole ("a toilet seat" -> toilet, "the hood of a car" -> car). Pronouns and "each other" are mentions too; what
they refer to is :mod:`app.language.reference`'s work.

A word read but left out (a general word, an abstract noun, an act, a place, a pattern, a material, a body part,
worn clothes, quoted words, a name, the picture itself) is noted on the document with its reason
(:func:`note_not_drawn`); the parser reports them in :attr:`~app.language.model.Description.not_drawn`. The tagger's
slips are read around where the sentence shows them: a verb tagged a noun after its subject ("two giraffes stroll"),
a noun tagged an adjective or a verb ("a white urinal", "a brick oven"), a capitalised plural first ("Jockeys"),
a misspelt name one slip from a known object ("elephnat"), a real word that the sentence shows is another ("a plan
parked near a terminal").

Edits are chunked with the same :func:`find_mentions`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from app.language import lexicon as lx
from app.language.members import drawable, pictured_of
from app.language.nlp import Doc, Span, Token  # spaCy's types: imported there, torch hidden
from app.language.text import read_digits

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
NOUN_POS = {"NOUN", "PROPN"}
#: Verbs of counting the tagger may take for nouns ("Bottles outnumber cups": not one noun phrase).
_COUNT_VERBS = frozenset({"outnumber", "outnumbers", "outnumbered"})
_MULTI_KEYS = frozenset(k for k in (*lx.MULTIWORD_LABELS, *lx.SYNONYMS, *lx.CONTEXT_NOUNS, *lx.BACKDROP_NOUNS)
                        if " " in k)


@dataclass
class Mention:
    """A noun phrase of the text: tokens ``[start, end)`` of the document, head token ``head``."""

    start: int
    end: int
    head: int
    kind: str  # object | context | backdrop | pronoun | each_other | generic ("food": a kind, not one thing)
    label: str = ""
    text: str = ""
    properties: list[str] = field(default_factory=list)
    distribute: list[str] = field(default_factory=list)  # coordinated colours: one entity each
    count: int = 1
    explicit_count: bool = False
    plural: bool = False
    definite: bool = False
    anaphoric_one: bool = False
    parts_of: int = 0  # a person drawn for body parts with no owner named: how many parts were said ("two hands")
    pronoun: str = ""
    sentence: int = 0
    entity_ids: list[str] = field(default_factory=list)
    candidates: list[str] = field(default_factory=list)  # pronoun referents, preferred first
    # a "he" / "she"'s things in a person's place, when the person it fits is the one doing what is said of it
    stand_ins: list[str] = field(default_factory=list)



def mention_at(mentions: Sequence[Mention], i: int) -> Mention | None:
    """The mention that token ``i`` is part of, or None."""
    for m in mentions:
        if m.start <= i < m.end:
            return m
    return None


def joined_by_and(doc: Doc, left: Mention, right: Mention) -> bool:
    """Is nothing but "and", "&" or commas between two mentions ("a keyboard and a mouse", "A, B and C"), or
    nothing between two plurals of things ("forks spoons and knives")?"""
    between = [t.lower_ for t in doc[left.end : right.start]]
    if not between and left.end == right.start and left.head == left.end - 1:
        # "chairs tables and a lamp": two plurals of things side by side are a list said without its commas
        return _plural_of_a_thing(doc[left.head]) and _plural_of_a_thing(doc[right.start])
    return bool(between) and all(w in ("and", ",", "&") for w in between)

def lemma(tok: Token) -> str:
    low = tok.lower_
    if low in lx.PLURALS:
        return lx.PLURALS[low]
    if low in lx.ING_NOUNS:
        return low  # "bedding", "netting" as a verb's form: the thing, not "bed" (the lemmatiser's verb reading)
    lem = tok.lemma_.lower()
    if _capitalised_plural(tok):
        return low[:-1]  # "Jockeys ride horses": a plural the tagger took for a name, being first
    sibilant = low.endswith(("ches", "shes", "sses", "xes", "zzes"))
    if tok.tag_ in ("NNS", "NNPS") and lem == low and low.endswith("s") and len(low) > 3 and not low.endswith("ss"):
        lem = low[:-2] if sibilant else low[:-1]  # the small model leaves some plurals unlemmatised
    elif sibilant and lem == low[:-1]:
        lem = low[:-2]  # ... and cuts others one letter short: "bunches" -> "bunche"
    if lem == low:
        lem = _unlemmatised_plural(tok) or lem
    return lem if lem and lem.isalpha() else low


#: Tags of a plural the tagger left as it is: read as a name ("a group of tvs", "crabs cross"), a singular noun, or
#: a verb after a number ("two basketballs on a table").
_PLURAL_AS_TAGGED = frozenset({"NNP", "NNPS", "NN", "NNS", "VBZ"})


def _unlemmatised_plural(tok: Token) -> str | None:
    """The singular of an object's plural the lemmatiser kept whole: "tvs", "crabs", "teddy bears" tagged names
    ("A group of tvs cross the street"), any plural in -s, -es or -ies of a label the lexicon knows or the library
    pictures, when the word itself names none. None otherwise."""
    low = tok.lower_
    if tok.tag_ not in _PLURAL_AS_TAGGED or not low.endswith("s") or low.endswith("ss") or len(low) < 3 or (
        not low.isalpha() or _names_label(tok.doc, low)
    ):
        return None
    sibilant = low.endswith(("ches", "shes", "xes", "zes", "ses"))
    for singular in ((low[:-3] + "y") if low.endswith("ies") else "", low[:-2] if sibilant else "", low[:-1]):
        if len(singular) >= 2 and _names_label(tok.doc, singular):
            return singular
    return None


def _names_label(doc: Doc, word: str) -> bool:
    """Is ``word`` a label the lexicon knows, or one the library given to this parse pictures?"""
    return _known(word) or lx.canonical_label(word) in pictured_of(doc)


def _capitalised_plural(tok: Token) -> bool:
    """A capitalised plural that the tagger read as a proper name ("Jockeys ride horses", "Geese swim"): a word
    first in its sentence, tagged a name, whose singular is a known object."""
    low = tok.lower_
    return (tok.tag_ in ("NNP", "NNPS") and tok.is_sent_start and low.endswith("s") and not low.endswith("ss")
            and len(low) > 3 and _known(low[:-1]))


def _singular_in_compound(tok: Token) -> str | None:
    """The singular of a word read as one thing on its own that is a plural in a compound: "glasses" alone are
    spectacles, but "wine glasses" are several wine glasses (the compound names the singular). None otherwise."""
    low = tok.lower_
    if lx.PLURALS.get(low) != low or not low.endswith("es") or tok.lemma_.lower() == low:
        return None
    return tok.lemma_.lower()


def _is_plural(tok: Token) -> bool:
    low = tok.lower_
    if low in lx.PLURALS and _singular_in_compound(tok) is not None and tok.i > 0 and (
        f"{tok.nbor(-1).lower_} {tok.lemma_.lower()}" in _MULTI_KEYS
    ):
        return True  # "two wine glasses": several, though "glasses" alone name one pair
    if low in lx.PLURALS:
        # "glasses", "scissors", "sheep", "skis" name one thing (a number word still counts them: "two sheep")
        return lx.PLURALS[low] != low
    if tok.tag_ == "NNS" and not low.endswith("s") and any(
        c.dep_ == "det" and c.lower_ in ("a", "an") for c in tok.children
    ):
        return False  # "a tennis racquet" tagged a plural: "a" and no plural ending say one
    if tok.i > 0 and _counted_modifier(tok.doc[tok.i - 1], tok):
        return True  # "two race microwaves": the plural the tagger read as a verb
    return tok.tag_ in ("NNS", "NNPS") or _capitalised_plural(tok) or (
        tok.pos_ in NOUN_POS and tok.lemma_.lower() != low and low.endswith("s")) or (
        _unlemmatised_plural(tok) is not None)


def _word_ok(tok: Token) -> bool:
    return len(tok.text) <= _MAX_WORD_CHARS and any(c.isalpha() for c in tok.text)


def _is_property_word(tok: Token) -> bool:
    return tok.lower_ in lx.PROPERTY_KINDS


#: Participles that make the noun before them the colour of a thing ("orange colored", "sand-coloured").
_COLOURED_WORDS = frozenset({"colored", "coloured", "hued", "toned", "tinted"})


def _names_a_colour(tok: Token) -> bool:
    """Is ``tok`` a noun that, with "colored" after it (or "-colored"), says what colour a thing is?"""
    doc = tok.doc
    k = tok.i + 1
    if k < len(doc) and doc[k].text == "-":
        k += 1
    if not (k < len(doc) and doc[k].lower_ in _COLOURED_WORDS):
        return False
    after = doc[k + 1] if k + 1 < len(doc) else None
    # "a ball colored red", "a cake coloured with icing": the noun is the thing coloured, the colour said after it
    return after is None or not (after.pos_ == "ADJ" or after.lower_ in ("with", "in", "by")
                                 or lx.property_kind(after.lower_) == "colour")


#: Participles a thing's colour is said after ("a ball colored red", "a car painted blue").
_COLOUR_GIVING_WORDS = _COLOURED_WORDS | {"painted", "dyed"}


def _colour_after_coloured(tok: Token) -> bool:
    """Is ``tok`` a colour word right after "colored" / "painted" (the tagger may take it for a noun, the head of
    the phrase): the colour of the thing before, not a thing?"""
    return tok.i > 0 and tok.doc[tok.i - 1].lower_ in _COLOUR_GIVING_WORDS and (
        lx.property_kind(tok.lower_) == "colour"
    )


def _nounish(tok: Token) -> bool:
    """Can this token head (or be part of) an object name?"""
    if not _word_ok(tok):
        return False
    low = tok.lower_
    if low in lx.PERSON_PRONOUNS:
        return True  # spaCy tags "someone" PRON, but it names a person to draw
    if low in _PRONOUNS or low in _POSS_PRONOUNS or low in ("one", "ones") or low in _COUNT_VERBS or (
        low in lx.POSTPOSITIVE_QUANTITY
    ):
        return False  # ("gifts galore": the gifts head the phrase)
    if len(tok.text) == 1 and (tok.is_lower or (tok.i > 0 and lemma(tok.doc[tok.i - 1]) == "letter")):
        return False  # "next to the letter k": a written letter, not an object's name ("A is on B" names objects)
    if _letter_name(tok):
        return True
    if _names_a_colour(tok):
        return False  # "an orange colored sofa", "something airplane coloured": the colour of a thing, no orange
    if _colour_after_coloured(tok):
        return False  # "a ball colored red", "a cat coloured orange": the colour said after, no orange either
    if low in lx.ING_NOUNS and tok.tag_ == "VBG" and tok.dep_ == "pobj" and any(
        c.dep_ in ("compound", "det", "amod", "poss") for c in tok.children
    ):
        # "a toilet on tile flooring", "on the carpeting": a noun in -ing, said with a word of a noun phrase, that the
        # tagger took for a verb (bare, it may be the act: "good at painting")
        return True
    lem = lemma(tok)
    if lx.property_kind(low) == "look" and (tok.tag_ == "NN" or (tok.tag_ == "NNP" and tok.is_sent_start)) and (
        not _known(lem)
    ):
        # "in a grassy are(a)", "blurry photograph": an adjective the tagger took for a noun (or for a name, first
        # in the sentence: "Blurry photo of a dog")
        return False
    if tok.pos_ in NOUN_POS:
        if (
            low.endswith("ing")
            and len(low) > 4  # ("lying", "being")
            and lem not in lx.KNOWN_LABELS
            and lem not in lx.ING_NOUNS
            and tok.i > 0
            and tok.doc[tok.i - 1].pos_ != "DET"
        ):
            return False  # "a zebra standing next to": a participle the tagger took for a noun
        return tok.is_alpha or "-" in tok.text
    if lem not in lx.KNOWN_LABELS and _known(repaired_plural(lem)) and tok.i > 0 and (
        tok.doc[tok.i - 1].pos_ == "NUM" or (tok.doc[tok.i - 1].pos_ == "DET" and tok.dep_ in _NOMINAL_DEPS)
    ):
        return True  # "two buss": a misspelt plural the tagger took for an adjective
    if low in lx.PLURALS and lx.PLURALS[low] != low and _known(lem):
        return True  # "two Canadian geese swim": an irregular plural of an object, whatever its tag
    if tok.is_sent_start and tok.tag_ == "VB" and (tok.is_title or _names_object(tok.doc, tok)) and (
        tok.i + 1 < len(tok.doc)
    ) and (
        tok.doc[tok.i + 1].lower_ in ("with", "of")
        or tok.doc[tok.i + 1].pos_ == "ADP" and _known(split_compound(lem, pictured_of(tok.doc)))
    ):
        # "Sign with the number eighty", "Clockpost on the sidewalk": a caption's first noun, not a command
        return True
    if tok.is_sent_start and tok.tag_ == "VB" and tok.i + 1 < len(tok.doc) and tok.doc[tok.i + 1].tag_ in (
        "VBG", "VBN"
    ) and _names_object(tok.doc, tok) and not (
        # ("pan fried dumplings": the first word and the participle one adjective of the noun after them)
        tok.doc[tok.i + 1].tag_ == "VBN" and tok.i + 2 < len(tok.doc) and tok.doc[tok.i + 2].pos_ in NOUN_POS
    ):
        # "tie sitting down and milking a cow", "Kite tangled in a tree": a caption's first word naming a thing, then
        # a participle, is that thing doing or done to (a command is followed by what it is done to, not a participle)
        return True
    if tok.is_sent_start and tok.tag_ == "VBZ" and lem != low and _names_object(tok.doc, tok):
        return True  # "vases riding fire hydrants": no caption begins with a verb in -s; the plural of a thing does
    if tok.tag_ in ("VBD", "VBN") and tok.lemma_.lower() == low and _names_object(tok.doc, tok):
        # "a woman riding oven down a slope", "a small air oven": a past form the lemmatiser finds no verb for (the
        # "-en" of "oven" read as "woven"'s) is the thing the word names
        return True
    prev = tok.doc[tok.i - 1] if tok.i > 0 else None
    nominal = tok.dep_ in ("nsubj", "nsubjpass", "dobj", "pobj") or any(c.dep_ == "det" for c in tok.children)
    # "A puppy playing with a ball": the subject tagged an adjective of its verb's -ing form tagged a noun
    nominal = nominal or (tok.dep_ == "amod" and tok.head.i == tok.i + 1 and _participle_as_noun(tok.head)
                          and _names_object(tok.doc, tok))
    # "A urinal next to a sink": the thing tagged an adjective of "next", which the parse made the phrase's head
    # (its determiner hangs on "next")
    nominal = nominal or (tok.dep_ == "amod" and tok.head.i == tok.i + 1 and tok.head.lower_ in _RELATION_HEADS
                          and prev is not None and prev.dep_ == "det" and prev.head.i == tok.head.i
                          and _names_object(tok.doc, tok))
    if tok.pos_ == "ADJ" and nominal and tok.is_alpha and (
        low not in lx.PROPERTY_KINDS and len(low) > 2 and prev is not None and prev.pos_ in ("DET", "ADJ", "NUM")
        and not (tok.i + 1 < len(tok.doc) and ((tok.doc[tok.i + 1].pos_ in NOUN_POS
                                               and not _participle_as_noun(tok.doc[tok.i + 1]))
                                              or tok.doc[tok.i + 1].lower_ in ("to", "of")))
    ):
        # "a white urinal mounted to a wall": tagged an adjective, parsed as a noun phrase's head; but "next to",
        # "close to", "in front of" begin a relation ("an oven next to a chair" with "next" parsed as the head)
        return True
    if tok.pos_ == "ADJ" and low not in lx.PROPERTY_KINDS and _names_object(tok.doc, tok) and (
        tok.i + 1 < len(tok.doc) and misread_verb(tok.doc, tok.i + 1)
    ):
        return True  # "a painted parrot perches": the subject tagged an adjective before its verb tagged a noun
    if tok.tag_ == "VBZ" and prev is not None and _counted_modifier(prev, tok) and _names_object(tok.doc, tok):
        return True  # "Street signs on a pole", "two race microwaves": the plural the tagger read as a verb
    if _listed_plural_as_verb(tok):
        return True  # "some hot dogs laptops chairs": the next thing of a list said without commas
    if tok.tag_ == "VBZ" and prev is not None and (_number(prev) or 0) > 1 and _names_object(tok.doc, tok):
        return True  # "Two basketballs on a table": a number counts no verb, so the plural after it is the thing
    if lem not in lx.KNOWN_LABELS:
        return False
    if tok.pos_ in ("VERB", "AUX"):
        prev = tok.doc[tok.i - 1] if tok.i > 0 else None
        before = tok.doc[tok.i - 2] if tok.i > 1 else None
        if prev is not None and prev.lower_ == "to" and prev.dep_ == "aux" and tok.tag_ == "VB" and (
            before is not None and (before.pos_ in ("VERB", "AUX", "ADJ") or before.lower_ == "about")
            and before.lower_ not in _TO_RELATIONS
        ):
            # "ready to fish", "going to ski", "about to swing": an infinitive, not the object ("next to laptop" is)
            return False
        # "a brick oven": a material before a known object is its modifier, whatever the tag of the object
        return prev is not None and (prev.pos_ in ("DET", "ADJ", "NUM") or prev.lower_ in ("to", "of", "and")
                                     or lemma(prev) in lx.MATERIAL_NOUNS or _counted_modifier(prev, tok))
    return tok.pos_ not in ("ADP", "DET", "CCONJ", "PRON")



def _counted_modifier(prev: Token, tok: Token) -> bool:
    """ "Two race microwaves", "three toy trucks": a number of more than one, then a singular noun, then a known
    object's plural the tagger read as a verb ("microwaves" as "it microwaves"). English counts no singular noun
    so: the singular modifies the plural, which is the thing counted. So too a bare first word before one
    ("Street signs on a pole")."""
    if tok.tag_ != "VBZ" or not tok.lower_.endswith("s") or prev.tag_ not in ("NN", "NNP"):
        return False
    if prev.i == tok.sent.start:
        # "Street signs on a pole", "Kitchen cabinets above a sink": a bare first word, then the plural as the root
        # of a sentence with no other verb and nothing it does to an object, is a compound's head
        return tok.dep_ == "ROOT" and not any(c.dep_ in ("dobj", "nsubj") for c in tok.children if c.i != prev.i) and (
            not any(t.pos_ in ("VERB", "AUX") for t in tok.sent if t.i != tok.i))
    n = _number(tok.doc[prev.i - 1])
    return prev.tag_ == "NN" and n is not None and n > 1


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
    # digits are read whatever their length: "1000000 dogs" is too many, like "a thousand dogs"
    return read_digits(low)


def _word_table(doc: Doc) -> tuple[list[str], list[str], list[bool]]:
    """Lower-case words, lemmas and is-alpha flags of a document, computed once and kept on the doc."""
    table = doc.user_data.get("sketchbot_words")
    if table is None:
        table = ([t.lower_ for t in doc], [lemma(t) for t in doc], [t.is_alpha for t in doc])
        doc.user_data["sketchbot_words"] = table
    return table


#: How the tagger hangs the first word of a multiword name it read as a name on the plural it read as a verb.
_NAME_DEPS = frozenset({"nsubj", "compound"})


def _multiword(doc: Doc, head: int, lo: int) -> tuple[int, str] | None:
    """A multiword label ending at ``head`` (first token index, label), or None."""
    lows, lemmas, alphas = _word_table(doc)
    for length in (3, 2):
        start = head - length + 1
        if start < lo or not all(alphas[start : head + 1]):
            continue
        # the last word as a noun's lemma ("teddy bears" -> "teddy bear"), not a verb's: "a car parked" is no
        # "car park"
        # "some teddy bears", "two hot dogs" with the plural tagged a verb: a number of more than one counts no verb
        counted = doc[head].tag_ == "VBZ" and start > lo and (_number(doc[start - 1]) or 0) > 1
        # "Teddy bears on a sofa": the first word tagged a name, the subject of the plural read as its verb
        counted = counted or (doc[head].tag_ == "VBZ" and doc[start].tag_ == "NNP" and doc[start].dep_ in _NAME_DEPS
                              and doc[start].head.i == head)
        last = lows[head] if doc[head].tag_.startswith("VB") and not counted else lemmas[head]
        words = [*lows[start:head], last]
        key = " ".join(words)
        if key in _MULTI_KEYS:
            return start, key
        singular = _singular_in_compound(doc[head])
        if singular is not None and " ".join([*lows[start:head], singular]) in _MULTI_KEYS:
            return start, " ".join([*lows[start:head], singular])
        # a label of two or three words the library has a picture of ("a fire extinguisher", "a traffic cone",
        # "french fries"): that thing, not its last word
        pictured = pictured_of(doc)
        for said in (key, " ".join(lows[start : head + 1])):
            if said in pictured:
                return start, said
        # "motorbike" spelt as two words etc: the joined form
        joined = "".join(words)
        if length == 2 and (joined in lx.SYNONYMS or joined in lx.MULTIWORD_LABELS or joined in lx.CONTEXT_NOUNS
                            or joined in lx.BACKDROP_NOUNS):  # "a side walk", "the sea shore"
            return start, joined
        # "a light house", "a dog house", "a sea horse": a closed compound that is no kind of its last part, spelt
        # as two words, is that compound (a lighthouse is no house), but a colour stays one ("a green house")
        if length == 2 and joined in lx.NOT_SPLIT and words[0] not in lx.HUE_WORDS:
            return start, joined
        # "a skate board", "a tooth brush", "a little snow boarding": a one-word label spelt as two words (the
        # activity named by its thing: "snow boarding" is done on a snowboard)
        if length == 2 and len(words[0]) >= 3 and len(words[1]) >= 3:
            thing = joined[:-3] if joined.endswith("ing") and joined[:-3] in lx.KNOWN_LABELS else joined
            # (or one the library has a picture of: "a book shelf" is the bookshelf drawn with its books)
            if thing in lx.KNOWN_LABELS or thing in pictured:
                return start, thing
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
    written = _written_words(doc, sent, s_index)
    phrasal = _phrasal_modifiers(doc, sent)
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
        if i in inside or i in written or i in phrasal:
            i += 1
            continue
        is_head = i in forced or (
            _nounish(tok) and not misread_verb(doc, i) and not (i + 1 < sent.end and _continues_noun(doc, i, sent.end))
        )
        if is_head and i in forced and tok.dep_ in ("compound", "amod") and tok.head.i > i and (
            lemma(tok.head) in lx.WORN_NOUNS
        ):
            is_head = False  # "a traffic light soccer jersey", "a teddy bear costume": how the worn thing looks
        if is_head and _is_property_word(tok) and _coordinated_modifier(doc, i, sent.end):
            is_head = False  # "the grey and yellow parts": "grey" modifies "parts"
        if is_head and i + 2 < sent.end and doc[i + 1].lower_ in lx.KIND_WORDS and _nounish(doc[i + 2]) and (
            doc[i + 2].lower_ not in ("of", "and")
        ) and lx.canonical_label(lemma(tok)) not in (lx.GENERIC_NOUNS.get(lemma(doc[i + 2])) or ()):
            is_head = False  # "couch type toys", "a dog style bed": the kind of the toys, of the bed
        if is_head and low in lx.FLAVOUR_WORDS and _flavour_of_food(doc, i, sent.end):
            is_head = False  # "the chocolate and glazed donuts": donuts, some of chocolate
        if is_head and i not in forced and tok.dep_ == "npadvmod" and tok.head.i > i and tok.head.dep_ == "amod" and (
            tok.head.tag_ in ("VBN", "JJ") and all(doc[k].lower_ == "-" for k in range(i + 1, tok.head.i))
            and not _plural_of_a_thing(tok)  # ("two bottles brown and white": the bottles, a colour said after)
        ):
            is_head = False  # "stir-fried broccoli", "sun dried tomatoes": a word of the adjective, no thing
        one_head = low in ("one", "ones") and i > lo and doc[i - 1].pos_ in ("ADJ", "DET") and (
            doc[i - 1].lower_ not in ("each", "no", "every", "any")
        ) and not (i + 1 < sent.end and doc[i + 1].lower_ == "of") and not (
            # "three cups one is red one is blue": the adjective is what the last one is, and "one" the next subject
            # (a red one is said with its article: "it is a red one")
            doc[i - 1].pos_ == "ADJ" and i - 2 >= lo and doc[i - 2].lemma_ == "be"
        )
        if not (is_head or one_head):
            i += 1
            continue
        mention = _build_mention(doc, i, max(floor, lo), sent, s_index, last_label if one_head else "")
        i += 1
        if mention is None:
            continue
        prev = mentions[-1] if mentions else None
        if mention.kind == "generic" and prev is not None and prev.kind == "object" and prev.end == mention.start and (
            doc[prev.head].dep_ == "compound"
        ):
            # "a hot dog confection": the object before the general word is its kind (the multiword label was
            # read first, as its own mention)
            prev.end, prev.text = mention.end, doc[prev.start : mention.end].text
            floor = mention.end
            continue
        if mention.kind == "object" and prev is not None and prev.kind == "object" and prev.end == mention.start and (
            doc[prev.head].dep_ == "compound" and prev.label == mention.label and prev.end - prev.start > 1
            and not prev.explicit_count
        ):
            # "an ice cream sundae": a multiword name (read first, as its own mention) before a word naming the same
            # thing is one thing, counted by its head ("two ice cream sundaes")
            mentions.pop()
            whole = _build_mention(doc, mention.head, prev.start, sent, s_index, "")
            mention = whole if whole is not None and whole.label == mention.label else mention
            mention.start, mention.text = prev.start, doc[prev.start : mention.end].text
        floor = mention.end
        mentions.append(mention)
        if mention.kind == "object":
            last_label = mention.label
    return _drinking_glasses(doc, merge_containers(doc, mentions))


def _drinking_glasses(doc: Doc, mentions: list[Mention]) -> list[Mention]:
    """ "Glasses and bottles near a sink", "cups, plates and glasses": glasses named with dishes or drinks are
    drinking glasses (COCO's wine glass), not spectacles; worn glasses ("a man in glasses") stay spectacles."""
    for k, m in enumerate(mentions):
        if m.kind != "object" or m.label != "glasses" or lemma(doc[m.head]) not in ("glass", "glasses") or (
            is_worn(doc[m.head])
        ):
            continue
        pairs = [(mentions[k - 1], m)] if k else []
        pairs += [(m, mentions[k + 1])] if k + 1 < len(mentions) else []
        if any(joined_by_and(doc, a, b) and (o := b if a is m else a).kind == "object" and (
            lemma(doc[o.head]) in _DISHES or o.label in _DISHES
        ) for a, b in pairs):
            m.label = "wine glass"
            if doc[m.head].lower_ == "glasses" and not m.explicit_count:
                m.plural = True  # drinking glasses are many ("glasses" counted one pair of spectacles)
    return mentions


#: What drinking glasses are named with: containers, dishes and drinks.
_DISHES = (lx.CONTAINER_NOUNS | lx.DRINK_NOUNS | frozenset({"cup", "bottle", "plate", "bowl", "wine glass", "fork",
                                                            "knife", "spoon", "napkin"})) - {"glass", "glasses"}


_PHRASAL_KEY = "sketchbot_phrasal"


def _phrasal_modifiers(doc: Doc, sent: Span) -> frozenset[int]:
    """Tokens of two-word adjectives before a noun ("a run down bus", "a rusted out bed frame", "a walk in
    shower"): modifiers of the noun, not a noun and a particle. Kept on the doc for the walk over modifiers."""
    out: set[int] = set()
    for k in range(sent.start, sent.end - 2):
        if (doc[k].lower_, doc[k + 1].lower_) not in lx.PHRASAL_MODIFIERS:
            continue
        j = k + 2
        while j < sent.end and doc[j].pos_ in ("ADJ", "ADV") and doc[j].lower_ not in ("next", "near"):
            j += 1
        if j < sent.end and doc[j].pos_ in NOUN_POS:
            out.update((k, k + 1))
    found = frozenset(out)
    doc.user_data.setdefault(_PHRASAL_KEY, set()).update(found)
    return found


def _written_words(doc: Doc, sent: Span, s_index: int) -> set[int]:
    """Tokens that are words written or quoted, not things: a short quotation ("the book "Money and Finance"", a
    sign saying "stop"), or the names after a verb of writing ("a sign that reads Bras Basha Rd"). Each such text
    is noted as not drawn, under its first word."""
    out: set[int] = set()
    opened: int | None = None
    for k in range(sent.start, sent.end):
        tok = doc[k]
        if tok.is_quote or tok.text in ("“", "”"):
            if opened is None:
                opened = k
            else:
                # a quotation in the place of a name, not of a noun: 'a sign saying "stop"', not 'a "dog"'
                before = doc[opened - 1] if opened > sent.start else None
                named = before is not None and before.pos_ not in ("DET", "ADJ", "NUM")
                if named and 0 < k - opened - 1 <= lx.MAX_QUOTED_WORDS:
                    out.update(range(opened + 1, k))
                    note_not_drawn(doc, opened + 1, lx.NotDrawnKind.WRITTEN, s_index, doc[opened + 1 : k].text)
                opened = None
        elif tok.lemma_.lower() in lx.WRITING_VERBS and tok.pos_ == "VERB":
            j = k + 1
            while j < sent.end and doc[j].tag_ in ("NNP", "NNPS"):
                out.add(j)
                j += 1
            if j > k + 1:
                note_not_drawn(doc, k + 1, lx.NotDrawnKind.WRITTEN, s_index, doc[k + 1 : j].text)
    return out


def _multiword_spans(doc: Doc, sent: Span) -> dict[int, int]:
    """Multiword labels in a sentence, whatever their tags: last token index -> first token index."""
    out: dict[int, int] = {}
    for end in range(sent.start + 1, sent.end):
        hit = _multiword(doc, end, sent.start)
        if hit is not None and (" " in hit[1] or hit[1] in lx.KNOWN_LABELS or hit[1] in pictured_of(doc)) and (
            hit[1] not in lx.CONTEXT_NOUNS
        ):
            out[end] = hit[0]
    return out


def _flavour_of_food(doc: Doc, i: int, end: int) -> bool:
    """Is the flavour word at ``i`` followed by "and" / "or" / "&", one more modifier (no article, no plural) and
    the name of a food ("chocolate and glazed donuts", "strawberry and vanilla ice cream cones")? Not "chocolate
    and donuts", nor "chocolate and a donut": two things."""
    k = i + 2  # the modifier after the conjunction
    if k + 1 >= end or doc[i + 1].lower_ not in ("and", "or", "&"):
        return False
    mod = doc[k]
    if mod.pos_ in ("DET", "NUM", "PRON") or mod.tag_ in ("NNS", "NNPS") or not _word_ok(mod):
        return False
    one = lx.canonical_label(lemma(doc[k + 1]))
    two = lx.canonical_label(f"{doc[k + 1].lower_} {lemma(doc[k + 2])}") if k + 2 < end else ""
    return one in lx.FOOD_LABELS or two in lx.FOOD_LABELS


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
    word = lemma(nxt)
    return word in lx.NON_ENTITY_NOUNS or word in lx.BODY_PARTS or word in lx.PART_NOUNS


#: Determiners of one thing: "a horse grazes" cannot be one noun "horse grazes".
_SINGULAR_DETERMINERS = frozenset({"a", "an", "one", "this", "that", "each", "every", "another"})


def misread_verb(doc: Doc, k: int) -> bool:
    """Is the "noun" at ``k`` a verb? The small model reads "A horse grazes", "A tennis player swings at
    the ball" as one noun phrase (the subject a compound of a plural head). A singular determiner before a
    singular known object, then a plural, is not a noun phrase of English: the plural is the verb. So is a word
    after its subject that :func:`_verb_after_subject` finds."""
    tok = doc[k]
    if k >= 1 and _verb_after_subject(doc, k):
        return True
    if k == doc[k].sent.start + 1 and _bare_mass_subject(doc, k):
        return True
    if k < 2:
        return False
    prev = doc[k - 1]
    invariant = lx.PLURALS.get(prev.lower_) == prev.lower_  # "sheep", "fish": the same word for many
    if tok.tag_ != "NNS" and not (invariant and _verbless_root(tok)):
        return False
    common = prev.tag_ == "NN" or (prev.tag_ == "NNP" and prev.is_lower)  # "a red kayak glides": kayak "NNP"
    # "a brightly colored parrot perches": the object word tagged an adjective (a colour is no object here)
    common = common or (prev.tag_ == "JJ" and prev.lower_ not in lx.PROPERTY_KINDS and _known(lemma(prev)))
    # the last word of a multiword name is as much an object's ("a hair dryer sits": "dryer" alone names none),
    # tagged an adjective too ("a fire hydrant begs": "hydrant" read as one, "begs" as the noun it describes)
    ends_name = _multiword(doc, prev.i, prev.sent.start) is not None
    common = common or (prev.tag_ == "JJ" and prev.is_alpha and prev.is_lower and ends_name)
    if not common and not invariant:
        return False
    # an object word the lexicon does not know ("a fox stares", "a red scarf lifts") is as much a subject, when
    # nothing else in the sentence is a verb and the plural names no object: a measure or group word before a
    # plural is its quantity ("a dozen eggs", "a herd elephants"), so it is not read so
    unknown_subject = (
        common and prev.is_alpha and lx.canonical_label(lemma(tok)) not in lx.KNOWN_LABELS
        and lemma(prev) not in lx.GROUP_NOUNS and lemma(prev) not in lx.CONTAINER_NOUNS
        and lemma(prev) not in lx.NUMBER_WORDS and lemma(prev) not in lx.NON_ENTITY_NOUNS
        and lemma(prev) not in lx.COLLECTIVE_NOUNS
        and not any(t.pos_ in ("VERB", "AUX") for t in tok.sent if t.i != k)
    )
    if not _names_object(doc, prev) and not unknown_subject and not ends_name:
        return False
    j = k - 2
    # over "tennis", "brown", "brightly colored", "well-kept"
    while j > 0 and (doc[j].pos_ in ("ADJ", "NOUN", "ADV") or doc[j].dep_ in ("amod", "advmod") or doc[j].text == "-"):
        j -= 1
    # "Three sheep graze": a number before an invariant noun is its count, the plural after it the verb
    # and so is a group's or quantity's "of" ("a herd of sheep grazes", "a couple of fish swim")
    grouped = doc[j].lower_ == "of" and j > 0 and (
        lemma(doc[j - 1]) in lx.GROUP_NOUNS or lemma(doc[j - 1]) in lx.COLLECTIVE_NOUNS
        or lemma(doc[j - 1]) in lx.NUMBER_WORDS
    )
    counted = invariant and (doc[j].pos_ == "NUM" or doc[j].lower_ in lx.NUMBER_WORDS or grouped) and (
        lx.canonical_label(lemma(tok)) not in lx.KNOWN_LABELS  # "two sheep dogs" stay dogs
    )
    return doc[j].lower_ in _SINGULAR_DETERMINERS or counted


def _bare_mass_subject(doc: Doc, k: int) -> bool:
    """ "Food cooks in a pot on a stove", "soup simmers in a pan": a sentence that begins with a singular noun with
    no article, one that names no drawable thing (a mass or class word), then a plural parsed as the root with no
    verb in the sentence and a place after it: the plural is the verb, not a noun ("cooks" drew two people). A
    thing's name first stays a compound ("dog beds on a floor")."""
    tok, prev = doc[k], doc[k - 1]
    nxt = doc[k + 1] if k + 1 < len(doc) else None
    # (the first word, capitalised, may be tagged a name: "Soup cooks")
    singular = prev.tag_ == "NN" or (prev.tag_ == "NNP" and prev.is_sent_start and prev.is_title)
    # a setting or a game before a plural is its kind ("street signs", "soccer players"), and a plural naming a
    # thing other than a person names it ("street signs on the corner")
    word = lemma(prev)
    kind_of = _names_setting(word) or word in lx.GAME_NAMES
    thing = _names_object(doc, tok) and lx.canonical_label(lemma(tok)) not in lx.PERSON_LABELS
    return (singular and prev.is_alpha and tok.tag_ == "NNS" and tok.dep_ == "ROOT"
            and nxt is not None and nxt.pos_ == "ADP" and not _names_object(doc, prev) and not kind_of
            and not thing and not any(t.pos_ in ("VERB", "AUX") for t in tok.sent))


#: Words of a relation the parse may take for the head of the phrase before them ("a urinal next to a sink").
_RELATION_HEADS = ("next", "close", "near")


def _names_object(doc: Doc, tok: Token) -> bool:
    """Does the word name an object: one the lexicon knows, or one the library given to this parse has a picture
    of ("a turtle", "a parrot": the lexicon's fixed list does not hold every pictured label)?"""
    word = lemma(tok)
    return _known(word) or lx.canonical_label(word) in pictured_of(doc)


def _verb_after_subject(doc: Doc, k: int) -> bool:
    """ "Two giraffes stroll past each other", "geese swim in a pond", "numerous sheep graze", "the couple scoots
    around town": a word tagged a noun that names no object, heads its sentence and ends its phrase, right
    after a plural that names objects (or after the subject the parse gives it) is the clause's verb. A noun
    compound with a plural first ("sports car") has a second word that names a thing, or goes on."""
    tok, prev = doc[k], doc[k - 1]
    clause_head = tok.dep_ == "ROOT" or (tok.dep_ == "conj" and tok.head.pos_ in ("VERB", "AUX"))  # "... and X purrs"
    # "a cat and a dog sleep on the sofa" parsed with no verb: "dog sleep" a compound joined to "cat" (or to a
    # later item of the list: "a cat, a dog and a goat stare")
    clause_head = clause_head or (
        tok.dep_ == "conj" and tok.head.dep_ in ("ROOT", "appos", "conj")
        and (prev.dep_ == "compound" or (prev.dep_ == "amod" and not _is_property_word(prev)))  # ("kitten" an ADJ)
        and prev.head.i == tok.i and not any(t.pos_ in ("VERB", "AUX") for t in tok.sent)
    )
    # "a herd of cattle graze near a barn" parsed as the group "of" a compound "cattle graze": a compound's first
    # word is not a plural in English ("banana peels", not "bananas peels"), so after a group's "of" a plural that
    # names things, then a singular word that names none, is the subject and its verb
    of = tok.head
    clause_head = clause_head or (
        tok.dep_ == "pobj" and tok.tag_ == "NN" and of.lower_ == "of" and of.head.i != of.i
        and (lemma(of.head) in lx.GROUP_NOUNS or lemma(of.head) in lx.COLLECTIVE_NOUNS)
        and prev.dep_ == "compound" and prev.head.i == tok.i and prev.i == of.i + 1
        and (prev.tag_ == "NNS" or lx.PLURALS.get(prev.lower_) == prev.lower_)
    )
    if tok.dep_ == "conj" and prev.lower_ == "and" and tok.tag_ == "NNS" and not _known(lemma(tok)) and (
        tok.head.pos_ == "VERB" or (tok.head.i < k and misread_verb(doc, tok.head.i))
    ):
        return True  # "a kid swings and misses": a second verb of the same subject
    if tok.tag_ not in ("NN", "NNS") or not clause_head or _known(lemma(tok)) or lemma(tok) in lx.PEOPLE_GROUPS:
        return False
    if _plural_of_a_thing(tok) and (_plural_of_a_thing(prev) or _ends_a_plural_name(prev)):
        return False  # "hot dogs plates on a table": a verb in -s agrees with no plural, so it is the next thing
    if k + 1 < len(doc) and doc[k + 1].pos_ in NOUN_POS:
        return False
    # a plural typed with a slip ("three bananass lie", "a few horsess graze") is as much a plural subject
    mended = repaired_plural(prev.lower_) if prev.is_alpha else prev.lower_
    names_things = _names_object(doc, prev) or lemma(prev) in lx.PEOPLE_GROUPS or (
        mended != prev.lower_ and _known(mended)
    )
    plural = prev.tag_ in ("NNS", "NNPS") or prev.lower_ in lx.PLURALS or _capitalised_plural(prev) or (
        mended != prev.lower_
    )
    subject = prev.head.i == tok.i and prev.dep_ in ("nsubj", "nsubjpass")
    # "a newspaper and a paper lie on the desk": the last of two things joined by "and" is a plural subject too
    # (an "and" between two things: "a blue and white shower curtain" joins colours, and the curtain is no verb)
    joined = any(t.lower_ == "and" and t.head.pos_ in NOUN_POS for t in doc[max(prev.i - 3, 0) : prev.i])
    # "somebody waves at a bus": a pronoun modifies no noun, so the word after it is its verb
    pronoun = prev.lower_ in lx.PERSON_PRONOUNS and prev.dep_ == "compound"
    # "two pieces of luggage lie on a bed", "a herd of cattle graze": a noun counted by a quantity's "of" is a
    # plural subject, though its own word is singular
    before = lemma(doc[prev.i - 2]) if prev.i >= 2 and doc[prev.i - 1].lower_ == "of" else ""
    quantified = before in lx.GROUP_NOUNS or before in lx.COLLECTIVE_NOUNS or before in lx.NUMBER_WORDS
    # "numerous bird graze", "two dog bark": a number of more than one before a singular, then a word with no -s
    # (the plural verb, a compound's head would be a plural noun: "two dog beds")
    quantified = quantified or (prev.i >= 1 and (_number(doc[prev.i - 1]) or 0) > 1 and not tok.lower_.endswith("s"))
    # "A grasshopper waits near a bench" parsed as one phrase "a ... waits": a singular's determiner before a plural
    # head does not agree, so the -s word is the verb of the singular before it
    agreeing = tok.tag_ == "NNS" and prev.head.i == tok.i and any(
        c.dep_ == "det" and c.lower_ in ("a", "an", "this", "that", "each", "every") and c.i < prev.i
        for c in tok.children)
    return names_things and (plural or subject or joined or pronoun or quantified or agreeing)


def _participle_as_noun(tok: Token) -> bool:
    """Is the "noun" an -ing form of a verb the tagger took for a noun ("A puppy playing with a ball": "puppy" an
    adjective, "playing" a noun): no object, no noun in -ing the lexicon knows, no noun after it?"""
    low = tok.lower_
    return (
        tok.pos_ in NOUN_POS and low.endswith("ing") and len(low) > 4 and tok.is_alpha
        and lemma(tok) not in lx.KNOWN_LABELS and lemma(tok) not in lx.ING_NOUNS and low not in lx.ING_NOUNS
        and not _known(low) and not (tok.i + 1 < len(tok.doc) and tok.doc[tok.i + 1].pos_ in NOUN_POS)
    )


#: Words that make a relation with "to" ("close to laptop", tagged as an infinitive without its article).
_TO_RELATIONS = frozenset({"next", "close", "closer", "near", "nearer", "adjacent", "right", "left", "up"})
_NOMINAL_DEPS = frozenset({"nsubj", "nsubjpass", "dobj", "pobj", "attr", "conj", "appos", "ROOT"})


#: How the parse joins the things of a list to the first: "a hat and shoes", "a jacket, a scarf and boots" (the
#: second may be read as an apposition of the first).
_LISTED = frozenset({"conj", "appos"})


def _on_after_worn(first: Token) -> bool:
    """Does a bare "on" close the list of things ``first`` begins, saying they are worn: "with his shoes on", "with a
    jacket, pants and a mask on", "with a hat on in the snow"? (Not "with a book on the table": "on" a place.)"""
    doc = first.doc
    last = first
    while (nxt := next((c for c in last.children if c.dep_ in _LISTED and c.i > last.i), None)) is not None:
        last = nxt  # "a jacket, pants and a mask on": the "on" after the list's last thing
    k = last.i + 1
    if k >= len(doc) or doc[k].lower_ != "on":
        return False
    return k + 1 == len(doc) or doc[k + 1].is_punct or doc[k + 1].pos_ in ("CCONJ", "ADP")


def is_worn(tok: Token) -> bool:
    """Is the clothing noun at ``tok`` worn: the object of "wearing", or "in" / "with" a person ("a woman in a
    blue dress"), or joined by "and" to something worn ("a suit and shoes")?"""
    head = tok.head
    while tok.dep_ in _LISTED and head.i != tok.i:  # "a hat and shoes", "a hat, a scarf": as the first one
        tok, head = head, head.head
    if head.lemma_.lower() in lx.WEAR_VERBS:
        return True
    if head.lower_ == "with" and _on_after_worn(tok):
        return True  # "a man on a skateboard with his tennis shoes on": worn, whatever "with" hangs from
    if head.lower_ not in ("in", "with") or head.head.i == head.i:
        return False
    wearer = head.head
    # "a dog in a red sweater", "a bird in a white shirt", and in a sentence of the unexpected a thing dressed as
    # a person ("a sandwich in a winter suit skiing"): a thing is "in" clothes only by wearing them; "with" them
    # only a person wears them ("a cat with a shoe" has one by it, "a bed with a dress on it" one lying on it)
    return lx.canonical_label(lemma(wearer)) in lx.PERSON_LABELS or wearer.pos_ in ("VERB", "AUX") or (
        lemma(wearer) in lx.PEOPLE_GROUPS  # "a couple in wedding attire"
    ) or (head.lower_ == "in" and wearer.pos_ in NOUN_POS and _names_a_wearer(wearer))


def _wearer_named(tok: Token) -> str:
    """Who wears the worn thing at ``tok``, as its reason names them: "the boy" of "a boy in a blue jacket", "the
    dog" of "a dog wearing a sweater", "the toaster" of "a toaster in a tiny suit"; "its wearer" when a pronoun or
    nothing the parse shows is the wearer."""
    wearer = wearer_token(tok)
    if wearer is not None and wearer.lower_ in _OBJECT_PRONOUNS:
        return _OBJECT_PRONOUNS[wearer.lower_]  # "she is wearing a dress": worn by her
    if wearer is None or wearer.pos_ not in NOUN_POS:
        return "its wearer"
    counted = next((c for c in wearer.children if c.dep_ == "prep" and c.lower_ == "of"), None)
    inner = next((c for c in counted.children if c.dep_ == "pobj"), None) if counted is not None else None
    if lemma(wearer) in lx.GROUP_NOUNS and inner is not None:
        wearer = inner  # "a pair of scissors in a wetsuit", "a group of men in suits": the things counted
    if wearer.tag_ == "NNS" or _is_plural(wearer):
        return f"the {wearer.lower_}"  # "two donuts wearing snow suits": the donuts, as written
    mw = _multiword(tok.doc, wearer.i, tok.sent.start)
    return f"the {mw[1] if mw is not None else lx.canonical_label(lemma(wearer))}"


def wearer_token(tok: Token) -> Token | None:
    """The word naming who wears the worn thing at ``tok`` (a noun or a pronoun): "boy" of "a boy in a blue
    jacket", "dog" of "a dog wearing a sweater", "she" of "she is wearing a hat"; None when the parse shows none.
    The reason of a reported worn thing names them (:func:`_wearer_named`); a drawn one is drawn on them
    (:mod:`app.language.worn`)."""
    head = tok.head
    while tok.dep_ in _LISTED and head.i != tok.i:  # "a hat and shoes", "a hat, a scarf": as the first one
        tok, head = head, head.head
    wearer: Token | None = head.head if head.lower_ in ("in", "with") and head.head.i != head.i else head
    if head.lower_ == "with" and _on_after_worn(tok):
        wearer = tok.sent.root  # "a man on a skateboard with his shoes on": the one the sentence is about
    for _ in range(3):  # "a dog wearing a sweater", "a man dressed in a suit": the verb's subject or its noun
        if wearer is None or wearer.pos_ not in ("VERB", "AUX"):
            break
        subject = next((c for c in wearer.children if c.dep_ in ("nsubj", "nsubjpass")), None)
        # (a verb of its own, "a man eating while wearing a suit": the subject of the verb it hangs from)
        wearer = subject if subject is not None else (
            wearer.head if wearer.dep_ in ("acl", "relcl", "advcl") and wearer.head.i != wearer.i else None)
    if wearer is not None and wearer.lower_ in _OBJECT_PRONOUNS:
        return wearer
    if wearer is not None and (lemma(wearer) in lx.WORN_NOUNS or lemma(wearer) in lx.WEARABLE_LABELS):
        # "a person tying another person's tie wearing a suit": the parse hangs "wearing" on the tie, which wears
        # nothing; the one the sentence is about does
        root = tok.sent.root
        if root.pos_ in ("VERB", "AUX"):  # "a woman tying a tie wearing a dress": the verb's subject
            root = next((c for c in root.children if c.dep_ in ("nsubj", "nsubjpass")), root)
        wearer = root if root.pos_ in NOUN_POS and root.i != wearer.i else None
    return wearer


#: The object forms of the pronouns a wearer is named by ("worn by her").
_OBJECT_PRONOUNS = {"she": "her", "he": "him", "they": "them", "we": "us", "i": "me", "you": "you"}


def _out_of_a_state(doc: Doc, tok: Token, surface: str) -> bool:
    """Is the noun at ``tok`` a state a thing is "out of" ("out of focus", "out of order", "out of reach")? Such a
    noun is said bare, singular, with no article, owner, number or adjective, and names nothing the scene can draw
    (a thing is out of a thing said with its article: "out of a bag"; "out of water" names the water)."""
    if tok.i < 2 or doc[tok.i - 1].lower_ != "of" or doc[tok.i - 2].lower_ != "out" or tok.tag_ != "NN":
        return False
    if any(c.dep_ in ("det", "poss", "nummod", "amod", "compound") for c in tok.children):
        return False
    if _known(surface) or lx.canonical_label(surface) in pictured_of(doc):
        return False
    return not (
        surface in lx.CONTENT_NOUNS or surface in lx.BACKDROP_NOUNS or surface in lx.MATERIAL_NOUNS
        or surface in lx.PLACE_NOUNS or surface in lx.CONTEXT_NOUNS
    )


def _names_a_wearer(tok: Token) -> bool:
    """Does the noun before "in" name a thing that may wear what it is in: an object, the last word of a multiword
    name ("a baseball glove in an orange shirt"), or a quantity of things ("a pair of scissors in a wetsuit")?"""
    doc = tok.doc
    if _names_object(doc, tok) or _multiword(doc, tok.i, tok.sent.start) is not None:
        return True
    counted = next((c for c in tok.children if c.dep_ == "prep" and c.lower_ == "of"), None)
    inner = next((c for c in counted.children if c.dep_ == "pobj"), None) if counted is not None else None
    return lemma(tok) in lx.GROUP_NOUNS and inner is not None and _names_object(doc, inner)


def _whose_room(tok: Token) -> bool:
    """Is the noun at ``tok`` the possessor of a room or a place ("a children's room", "the boy's bedroom", "a
    woman's office")? It says what the room is for, not who is in the picture (who is there is said otherwise: "a
    boy in his bedroom")."""
    if tok.dep_ != "poss" or tok.head.i <= tok.i:
        return False
    owned = lemma(tok.head)
    # (not grass: "three zebra's eating grass" is the zebras' misspelt plural, grass no one's room)
    return (owned in lx.CONTEXT_NOUNS and owned not in lx.SETTING_ONLY_AS_PLACE) or owned in lx.PLACE_NOUNS


def _owner_only(tok: Token) -> bool:
    """Does the pronoun at ``tok`` ("someone", "somebody") only say whose a thing is ("someone's bed")? Not when
    what is owned is a part of the body or worn ("on someone's lap", "someone's hand"): then the person is there."""
    if tok.dep_ != "poss" or tok.head.i <= tok.i:
        return False
    owned = lemma(tok.head)
    return owned not in lx.BODY_PARTS and owned not in lx.WORN_NOUNS


def _young_of(tok: Token) -> str | None:
    """The animal whose young the word at ``tok`` names ("its baby", "her young" after "a giraffe"): the nearest
    animal named before it in its sentence, if a possessive pronoun says the young is someone's; else None."""
    if not any(c.dep_ == "poss" and c.lower_ in _POSS_PRONOUNS for c in tok.children):
        return None
    for t in reversed(tok.doc[tok.sent.start : tok.i]):
        if t.pos_ in NOUN_POS:
            label = lx.canonical_label(lemma(t))
            return lemma(t) if label in lx.ANIMATE_LABELS and label not in lx.PERSON_LABELS else None
    return None


#: Prepositions that put a thing inside a place or at it, where the place is the setting, not a building seen.
_INTO_A_PLACE = frozenset({"in", "inside", "into", "within", "at", "through", "around", "throughout", "from"})
#: Words before "of" that say a thing is outside a place: "in front of a shop", "outside of a store".
_OUTSIDE_OF = frozenset({"front", "side", "outside", "back", "rear", "left", "right", "corner", "door", "entrance"})


def _seen_from_outside(tok: Token) -> bool:
    """Is the place noun at ``tok`` a building seen from outside: a thing beside, against or in front of which
    something is ("against a shop", "in front of a store", "outside a bank"), or one of the things named ("an ox
    and a shop"), not the place a thing is in or at ("in a shop", "at the station")? A compound ("a shop
    window") or a name ("the shop's owner") is neither."""
    if tok.dep_ in ("compound", "poss", "npadvmod", "amod", "attr"):
        return False
    if lemma(tok) == "station" and any(c.dep_ == "compound" and lemma(c) not in lx.STATION_KINDS for c in tok.children):
        return False  # "a computer station" is a desk, no building
    if tok.dep_ == "pobj":
        prep = tok.head
        if prep.lower_ == "of":  # "in front of a store", "outside of a bank"; not "in the middle of a shop"
            return prep.head.lower_ in _OUTSIDE_OF
        return prep.lower_ not in _INTO_A_PLACE
    return tok.dep_ in ("conj", "nsubj", "dobj", "ROOT", "appos")


def _part_of_whole(tok: Token, surface: str) -> str | None:
    """The lemma of the whole a part noun is "of" ("the hood of a car": "car"), when the part is only a part
    (:data:`~app.language.lexicon.PART_NOUNS`, not a word of place such as "edge") and the whole is a thing, not
    the backdrop ("the surface of the water")."""
    if surface not in lx.PART_NOUNS or surface in lx.NON_ENTITY_NOUNS or surface in lx.BACKDROP_NOUNS:
        return None
    of = next((c for c in tok.children if c.dep_ == "prep" and c.lower_ == "of"), None)
    whole = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
    if whole is None or lemma(whole) in lx.BACKDROP_NOUNS or lemma(whole) in lx.CONTEXT_NOUNS:
        return None
    return lemma(whole)


def _part_kind(tok: Token, surface: str) -> str:
    """The reason a part word is not drawn on its own: a part of a body when its owner is a person or an animal
    ("the elephant's trunk", "its tail" of a part of a body), else a part of a thing ("the car's trunk")."""
    owner = next((c for c in tok.children if c.dep_ == "poss"), None)
    if owner is not None and owner.pos_ in NOUN_POS:
        animate = lx.canonical_label(lemma(owner)) in lx.ANIMATE_LABELS
    else:
        animate = surface in lx.BODY_PARTS
    return lx.NotDrawnKind.BODY_PART if animate else lx.NotDrawnKind.PART


def _owned_by_thing(tok: Token) -> bool:
    """Has the part noun at ``tok`` a possessor that is a thing, not a person ("a car's side mirror", not "the
    man's mirror")?"""
    owner = next((c for c in tok.children if c.dep_ == "poss"), None)
    if owner is None or owner.pos_ not in NOUN_POS:
        return False
    label = lx.canonical_label(lemma(owner))
    return _known(lemma(owner)) and label not in lx.PERSON_LABELS


def _part_of_owner(tok: Token) -> bool:
    """Is the part noun at ``tok`` in a "with" phrase of a thing it is part of ("a car with a dirty roof", "a bed
    with a wooden headboard and a white sheet")? The owner is an object word, not a setting ("a kitchen with a
    counter" has a counter in it)."""
    while tok.dep_ == "conj" and tok.head.i != tok.i:  # "with a dirty roof and a flat tire": as the first one
        tok = tok.head
    prep = tok.head
    if prep.lower_ != "with" or tok.dep_ != "pobj":
        return False
    owner = prep.head
    if owner.pos_ not in NOUN_POS:
        # "a cat lying on a bed with a wooden headboard": the parse hangs "with" on the verb; the part is the
        # nearest thing's before it
        owner = next((t for t in reversed(tok.doc[tok.sent.start : prep.i]) if t.pos_ in NOUN_POS), owner)
    word = lemma(owner)
    return owner.i < prep.i and owner.pos_ in NOUN_POS and not _names_setting(word) and lx.not_drawn_why(word) is None


#: "Shaped" as typed, with the slips captions make in it.
_SHAPED = frozenset({"shaped", "shapped", "shapeed"})


def _shape_before_noun(tok: Token) -> bool:
    """ "A mouse head shaped pizza", "a heart-shaped cake": the nouns right before "shaped" (and its hyphen) that
    go on to another noun name the shape of that noun, not a thing of their own."""
    doc, j = tok.doc, tok.i + 1
    while j < len(doc) and doc[j].pos_ in ("NOUN", "PROPN") and doc[j].lower_ not in _SHAPED:
        j += 1  # over the rest of the shape's name ("mouse head")
    if j < len(doc) and doc[j].text == "-":
        j += 1
    return j + 1 < len(doc) and doc[j].lower_ in _SHAPED and (
        doc[j + 1].pos_ in ("NOUN", "PROPN", "ADJ") or doc[j + 1].tag_ == "NN")


def _a_likeness(tok: Token) -> bool:
    """Is the noun at ``tok`` what another thing is said to look like: the object of "like" / "as" after a
    verb of looks ("shaped like", "looks a bit like", "dressed as"), or of "resembling"?"""
    if _shape_before_noun(tok):
        return True
    while tok.dep_ == "conj" and tok.head.i != tok.i:
        tok = tok.head
    head = tok.head
    if tok.dep_ == "dobj" and head.lemma_.lower() == "resemble":
        return True
    # "a plant similar to a banana plant", "a cake identical to a car"
    if tok.dep_ == "pobj" and head.lower_ == "to" and head.head.lower_ in lx.LIKENESS_ADJECTIVES:
        return True
    # "a cat in the shape of a vase", "a cake in the form of a bus": the shape's "of" names the likeness
    if tok.dep_ == "pobj" and head.lower_ == "of" and head.head.lemma_.lower() in lx.SHAPE_NOUNS and (
        head.head.dep_ == "pobj" and head.head.head.lower_ == "in"
    ):
        return True
    if tok.dep_ != "pobj" or head.lower_ not in ("like", "as"):
        return False
    verb = head.head
    if verb.dep_ == "pobj" and verb.head.dep_ == "prep" and verb.head.head.pos_ in ("VERB", "NOUN"):
        verb = verb.head.head  # "poses on a sidewalk as a player": the parse hangs "as" on the place
    word = verb.lower_
    # (an -ing form the tagger took for a noun: "a dog posing as a pirate")
    stems = {verb.lemma_.lower()} | ({word[:-3], word[:-3] + "e"} if word.endswith("ing") else set())
    return verb.i < head.i and bool(stems & lx.LIKENESS_VERBS)


def _the_viewer(tok: Token) -> bool:
    """Is "the camera" at ``tok`` the one taking the picture: the object of looking or posing ("looking at the
    camera", "smiles for the camera", "facing the camera")? A camera said with "a" is a thing in the scene."""
    if not any(c.dep_ == "det" and c.lower_ == "the" for c in tok.children):
        return False
    head = tok.head
    if tok.dep_ == "pobj" and head.lower_ == "of" and head.head.lower_ == "front" and head.head.dep_ == "pobj" and (
        head.head.head.lower_ == "in"
    ):
        return True  # "a bird standing in front of the camera": before the one taking the picture, facing it
    if tok.dep_ == "pobj" and head.lower_ in ("at", "into", "for", "toward", "towards", "to"):
        head = head.head
    elif tok.dep_ != "dobj":
        return False
    return head.pos_ in ("VERB", "AUX", "NOUN") and head.lemma_.lower() in lx.LOOK_VERBS


def counts_a_modifier(doc: Doc, k: int, head: int) -> bool:
    """Does the number at ``k`` count the things a noun modifier names, not the noun's: "a four engine jet", "a two
    story house", "a three tier cake" (a number before a singular modifier of a singular noun: one jet, one house)?
    "Two dog beds" and "three tennis balls" count the beds and the balls."""
    nxt = doc[k + 1] if k + 1 < head else None
    n = _number(doc[k])
    if n is not None and nxt is not None and nxt.lower_ in lx.MEASURE_UNITS:
        return True  # "a six foot tall man", "a two gallon bucket": a measure of the one thing
    low = doc[head].lower_
    # ("two ice cream sundaes": a plural the tagger took for a singular, its singular a known object)
    plural_said = low.endswith("s") and not low.endswith("ss") and not _known(low) and _known(low[:-1])
    return n is not None and n > 1 and nxt is not None and nxt.tag_ == "NN" and nxt.dep_ == "compound" and (
        not _is_plural(doc[head]) and not plural_said)


def _the_vantage(tok: Token) -> bool:
    """Is the noun at ``tok`` the place a picture is seen from: the object of "from" hung on a view ("a view of a
    harbour from the pier"), on what a view is of ("a view of a dog from the window"), or on a participle of seeing
    or taking ("a boat seen from a bridge", "a photo taken from a car")? Not "a dog looking from a window" or "a cat
    jumps from a car": the one looking or jumping is in the picture, and so is the window or the car."""
    while tok.dep_ == "conj" and tok.head.i != tok.i:
        tok = tok.head
    prep = tok.head
    if tok.dep_ != "pobj" or prep.lower_ != "from" or prep.head.i == prep.i:
        return False
    on = prep.head
    if on.tag_ == "VBN" and on.lemma_.lower() in lx.SEEN_FROM_VERBS:
        return True
    if on.pos_ not in NOUN_POS:
        return False
    if lemma(on) in lx.VIEW_NOUNS:
        return True
    of = on.head  # "a view of a dog from the window": "from" hung on what the view is of
    return on.dep_ == "pobj" and of.lower_ == "of" and of.head.i != of.i and lemma(of.head) in lx.VIEW_NOUNS


def _known(word: str) -> bool:
    return lx.canonical_label(word) in lx.KNOWN_LABELS or word in lx.SYNONYMS


def repaired_plural(word: str) -> str:
    """A misspelt plural read as the obvious word, conservatively: only when the word is unknown and taking off
    its last one or two letters ("buss", "dogz", "catss") gives a known object. The entity keeps the text as
    written, so the repair shows in the record (text "two buss", label "bus")."""
    if len(word) < 4 or _known(word) or not word.isalpha():
        return word
    for cut in (1, 2):
        stem = word[:-cut]
        if word[-1] in "sz" and len(stem) >= 3 and _known(stem):
            return stem
    return word


#: Known single words a misspelling may be repaired to (long enough that one slip does not make another word).
_SPELLING_TARGETS: frozenset[str] = frozenset(
    w for w in (*lx.KNOWN_LABELS, *lx.SYNONYMS) if " " not in w and len(w) >= 5 and w.isalpha()
)


def _one_slip_from(word: str) -> set[str]:
    """Known words one slip of the keyboard from ``word``: two neighbouring letters swapped (any word of five
    letters or more), one letter too many or too few (seven or more). A letter typed for another is not
    repaired: it too often makes another word ("coaster" is no toaster)."""
    out = set()
    for i in range(len(word) - 1):
        swapped = word[:i] + word[i + 1] + word[i] + word[i + 2 :]
        if swapped != word and swapped in _SPELLING_TARGETS:
            out.add(swapped)
    if len(word) >= 7:
        out.update(w for i in range(len(word)) if (w := word[:i] + word[i + 1 :]) in _SPELLING_TARGETS)
    if len(word) >= 6:
        out.update(t for t in _SPELLING_TARGETS if len(t) == len(word) + 1 and any(
            t[:i] + t[i + 1 :] == word for i in range(len(t))))
    return out


def repaired_spelling(word: str) -> str:
    """A misspelt object name read as the one known object one slip away ("elephnat", "umbrela", "sandwhich"),
    conservatively: only a word no table knows, of five letters or more, with exactly one such object. As with
    plurals, the entity keeps the text as written, so the repair shows in the record."""
    if len(word) < 5 or not word.isalpha() or _known(word) or lx.not_drawn_why(word) is not None or (
        word in lx.NON_ENTITY_NOUNS or word in lx.BACKDROP_NOUNS or word in lx.CONTEXT_NOUNS
        or word in lx.PROPERTY_KINDS or word in lx.ING_NOUNS or word in lx.PART_NOUNS or word in lx.BODY_PARTS
    ):
        return word
    found = _one_slip_from(word)
    return found.pop() if len(found) == 1 else word


def split_compound(word: str, pictured: frozenset[str]) -> str:
    """A closed compound no table knows read by its parts, as an English compound is read: by its last part when
    that is an object ("a teacup" is a cup, "a firetruck" a truck), by its first when the last is a support the
    library has no picture of ("a clockpost": a clock on a post). ``pictured``: the labels the library has a picture
    of. Only for a word of six letters or more, both parts three or more, the word itself without a picture, and
    not one of :data:`~app.language.lexicon.NOT_SPLIT` ("a seahorse" is no horse). The entity keeps the text as
    written, so the reading shows in the record."""
    if len(word) < 6 or not word.isalpha() or _known(word) or word in lx.NOT_SPLIT or (
        word in pictured or lx.not_drawn_why(word) is not None or _one_slip_from_a_picture(word, pictured)
    ) or word in lx.CONTEXT_NOUNS or word in lx.BACKDROP_NOUNS or word in lx.NON_ENTITY_NOUNS:
        return word  # ("pinapple" is a pineapple mistyped, not an apple; "kitchen" is a room, not a hen)
    for cut in range(3, len(word) - 2):
        first, last = word[:cut], word[cut:]
        if last in lx.ANIMAL_SEX_WORDS:
            continue  # ("a program", "a nightmare": no ram, no mare)
        if last.endswith("ing") and not _known(first):
            continue  # a verb's -ing form ("a parking spot", "a bearing"): no king, no ring; "a keyring" is a ring
        if _known(last) and lx.not_drawn_why(first) is None:
            return lx.canonical_label(last)
        if _known(first) and last in lx.SUPPORT_NOUNS and last not in pictured:
            return lx.canonical_label(first)
    return word


def _one_slip_from_a_picture(word: str, pictured: frozenset[str]) -> bool:
    """Is ``word`` one letter too few, too many or two letters swapped from a one-word label with a picture?"""
    for label in pictured:
        if " " in label or abs(len(label) - len(word)) > 1:
            continue
        if len(label) == len(word) + 1 and any(label[:i] + label[i + 1 :] == word for i in range(len(label))):
            return True
        if len(word) == len(label) + 1 and any(word[:i] + word[i + 1 :] == label for i in range(len(word))):
            return True
        swapped = sum(a != b for a, b in zip(word, label, strict=False)) == 2
        if len(word) == len(label) and sorted(word) == sorted(label) and swapped:
            return True
    return False


def _repaired_in_context(doc: Doc, head: int, sent: Span, word: str) -> str:
    """ "A plan parked near a terminal": a word that is an object only where its sentence says so (the
    :data:`~app.language.lexicon.REPAIRS_IN_CONTEXT` table), else the word as it is."""
    repair = lx.REPAIRS_IN_CONTEXT.get(word)
    if repair is None:
        return word
    read_as, cues = repair
    if word in _MEASURES and _a_measure(doc, head):
        return word  # "a snake one meter long", "two meters from a car": a length, not a parking meter
    return read_as if any(lemma(t) in cues for t in sent if t.i != head) else word


#: Words of measure that the repairs in context may read as a thing ("a meter" by a car: a parking meter).
_MEASURES = frozenset({"meter", "metre"})
_DIMENSIONS = frozenset({"long", "tall", "high", "wide", "deep", "away", "across", "thick", "square", "from", "off",
                         "apart"})


def _a_measure(doc: Doc, i: int) -> bool:
    """Is the word at ``i`` a length: after a number, or before a dimension ("one meter long", "a meter away")?"""
    prev = doc[i - 1] if i > 0 else None
    nxt = doc[i + 1] if i + 1 < len(doc) else None
    return (prev is not None and prev.pos_ == "NUM") or (nxt is not None and nxt.lower_ in _DIMENSIONS)


def _verbless_root(tok: Token) -> bool:
    """The root of a sentence with no verb, and no object word: "Three sheep graze" (graze, tagged a noun)."""
    sent = tok.sent
    return (tok.dep_ == "ROOT" and lx.canonical_label(lemma(tok)) not in lx.KNOWN_LABELS
            and not any(t.pos_ in ("VERB", "AUX") for t in sent))


#: Nouns of a region that a noun before them names by its use ("a seating area", "a boarding area"): the two words
#: name where things are, not a thing.
_REGION_NOUNS = frozenset({"area", "areas"})


def _plural_of_a_thing(tok: Token) -> bool:
    """Is ``tok`` the plural of a known object ("chairs", "knives")? Two of them side by side are two things listed
    (English compounds take the singular of the first: "a chair cushion", not "a chairs cushion")."""
    word = lemma(tok)
    return (tok.tag_ == "NNS" or _listed_plural_as_verb(tok)) and tok.lower_ != word and (
        _known(word) or lx.canonical_label(word) in pictured_of(tok.doc))


def _ends_a_plural_name(tok: Token) -> bool:
    """Is ``tok`` the last word of a multiword name said in the plural ("wine glasses", "teddy bears")?"""
    return _is_plural(tok) and _multiword(tok.doc, tok.i, tok.sent.start) is not None


def _listed_plural_as_verb(tok: Token) -> bool:
    """ "some hot dogs laptops chairs", "cups plates bowls on a table": a plural of a thing tagged a verb in -s right
    after another plural of a thing is the next thing of a list said without commas, as a verb in -s agrees with no
    plural subject (but "a flock of birds flies": the verb agrees with the group, whose "of" the plural follows)."""
    if tok.tag_ != "VBZ" or tok.i == 0 or not tok.lower_.endswith("s"):
        return False
    word = lemma(tok)
    if tok.lower_ == word or not _names_label(tok.doc, word):
        return False
    prev = tok.doc[tok.i - 1]
    if not (prev.tag_ == "NNS" or _listed_plural_as_verb(prev)) or not _plural_of_a_thing(prev):
        return False
    of = prev.i - 1
    while of > 0 and tok.doc[of].pos_ in ("ADJ", "NOUN") and tok.doc[of].dep_ in ("amod", "compound"):
        of -= 1
    return not (of > 0 and tok.doc[of].lower_ == "of" and (
        lemma(tok.doc[of - 1]) in lx.GROUP_NOUNS or lemma(tok.doc[of - 1]) in lx.COLLECTIVE_NOUNS))


def _continues_noun(doc: Doc, i: int, end: int) -> bool:
    """Does the noun at ``i`` modify a following noun (a compound: "window sill", "teddy bear")?"""
    nxt = doc[i + 1]
    phrasal = doc.user_data.get(_PHRASAL_KEY, ())
    if i + 1 in phrasal and i + 2 in phrasal and i + 3 < end and _nounish(doc[i + 3]):
        return True  # "a plum upside down cake": a two-word adjective between the noun and the one it modifies
    if misread_verb(doc, i + 1):
        return False
    if i + 2 < end and _activity(doc[i + 2]) and not _known(lemma(nxt)) and nxt.dep_ == "compound" and (
        nxt.head.i == i + 2 and lx.canonical_label(lemma(nxt)) not in pictured_of(doc)
    ):
        return False  # "a man water skiing", "a person body surfing": the noun names the activity, not the man
    if i + 2 < end and _activity(doc[i + 2]) and lx.canonical_label(lemma(doc[i])) in lx.ANIMATE_LABELS and (
        nxt.head.i == i + 2
    ):
        # "a man kite surfing", "a girl horse riding", "a woman wind surfing": the one doing it, then the thing it
        # is done with (or a word of the activity's name), not a "man kite"
        return False
    mw = _multiword(doc, i + 1, doc[i].sent.start)
    if mw is not None and mw[0] <= i:
        return True  # "a parking lot", "a living room": the first word of a multiword name
    if not _nounish(nxt) and not _multiword_at(doc, i + 1, end):
        return False
    if _plural_of_a_thing(doc[i]) and _plural_of_a_thing(nxt):
        return False  # "a room with chairs tables and a lamp": a list said without its commas, no "chairs table"
    if _plural_of_a_thing(doc[i]) and any(
        (mw := _multiword(doc, j, i + 1)) is not None and mw[0] == i + 1 and _is_plural(doc[j])
        for j in range(i + 2, min(i + 4, end))
    ):
        return False  # "books teddy bears", "cups wine glasses": a plural before a plural of a multiword name
    if _plural_of_a_thing(nxt) and _ends_a_plural_name(doc[i]):
        return False  # "wine glasses plates", "teddy bears kites": a multiword name's plural before another plural
    if nxt.lower_ in _REGION_NOUNS and not _known(lemma(doc[i])) and not _names_setting(lemma(doc[i])) and (
        lx.canonical_label(lemma(doc[i])) not in pictured_of(doc)
    ):
        return True  # "a seating area", "a boarding area", "a picnic area": a region named by its use, no seating
    # "the clock hands", "orange slices": a plural part word as its singular ("broken seat tops" stay the seat's)
    part = nxt.lower_ if nxt.lower_ in lx.NON_ENTITY_NOUNS or lemma(doc[i]) in lx.PART_NOUNS else lemma(nxt)
    if part in lx.NON_ENTITY_NOUNS and part not in ("part",) and not _names_setting(part) and (
        _repaired_in_context(doc, i + 1, doc[i].sent, nxt.lower_) == nxt.lower_  # "a coin meter": a parking meter
    ):
        # "the dog front" is not a compound, "a bed side" rarely: treat the non-entity noun as separate (but "a
        # train yard", "a school yard" name a setting, as "a train station" does)
        return False
    return not (doc[i].tag_ in ("NNS", "NNPS") and doc[i].dep_ != "compound")


#: Where a picture is a thing in the scene: a place beside or below it ("a bed under a picture"), or where it hangs
#: ("a picture on the wall", "a photo above the fireplace").
_BESIDE_A_PICTURE = frozenset({"under", "underneath", "below", "beneath", "above", "over", "beside", "by", "near",
                               "behind"})
_PICTURE_HOLDERS = frozenset({"wall", "fireplace", "mantel", "mantle", "door", "easel"})


def _a_hung_picture(tok: Token) -> bool:
    """Is a picture word a picture hanging in the scene (not the picture itself, "two buses in the photo")? Where
    another thing is beside or under it, where it hangs or is framed, or where it is on a wall."""
    prep = tok.head
    if tok.dep_ == "pobj" and (
        prep.lower_ in _BESIDE_A_PICTURE or (prep.lower_ == "to" and prep.head.lower_ == "next")
    ):
        return True
    if any(c.dep_ == "amod" and c.lower_ in ("framed", "hanging") for c in tok.children):
        return True
    if tok.dep_ in ("nsubj", "nsubjpass") and lemma(prep) == "hang":
        return True
    for c in tok.children:
        if c.dep_ == "acl" and lemma(c) == "hang":
            return True
        if c.dep_ == "prep" and c.lower_ in ("on", "above", "over") and any(
            g.dep_ == "pobj" and lemma(g) in _PICTURE_HOLDERS for g in c.children
        ):
            return True
    return False


#: Quantity words that give a plural its number, whatever colours it has ("several black and white cows").
_SOME_MANY = frozenset({"several", "many", "some", "few", "numerous", "multiple", "various", "lots", "dozens",
                        "plenty", "bunch", "group", "herd", "flock", "row", "pile"})

_EATING_VERBS = frozenset({"eat", "munch", "chew", "nibble", "graze", "devour", "lick", "sniff"})


def _an_animals_food(tok: Token) -> bool:
    """Is a food word what an animal eats ("a giraffe is eating its food", "a dog eating food from a bowl")?"""
    verb = tok.head
    if tok.dep_ != "dobj" or lemma(verb) not in _EATING_VERBS:
        return False
    eater = next((c for c in verb.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    if eater is None and verb.dep_ in ("acl", "relcl"):
        eater = verb.head
    if eater is None:
        return False
    label = lx.canonical_label(lemma(eater))
    return label in lx.ANIMATE_LABELS and label not in lx.PERSON_LABELS


def _activity(tok: Token) -> bool:
    """An -ing word that names no object (a participle the tagger may call a noun): "skiing", "surfing"."""
    low = tok.lower_
    return low.endswith("ing") and len(low) > 5 and low not in lx.ING_NOUNS and not _known(lemma(tok)) and (
        tok.pos_ in ("VERB", "NOUN")
    )


#: Pets, and the class words of what is made for them: before one of these words a pet names whom it is for ("dog
#: toys"), not the kind of toy it is, as another animal does ("a rabbit toy", "a teddy bear toy": a toy rabbit).
_PETS = frozenset({"dog", "cat", "puppy", "kitten", "pet", "doggy", "kitty"})
_PET_THINGS = frozenset({"toy", "plaything"})


def _multiword_at(doc: Doc, i: int, end: int) -> bool:
    return i < end and any(doc[i : j + 1].text.lower() in lx.MULTIWORD_LABELS for j in range(i + 1, min(end, i + 3)))


def _build_mention(doc: Doc, head: int, floor: int, sent: Span, s_index: int, one_label: str) -> Mention | None:
    tok = doc[head]
    young_of: str | None = None
    body_owner = False
    if one_label:
        label, name_start = one_label, head
        mention_kind = "object"
    else:
        mw = _multiword(doc, head, floor)
        if mw is not None:
            name_start, surface = mw
        else:
            name_start, surface = head, split_compound(repaired_spelling(repaired_plural(lemma(tok))), pictured_of(doc))
            surface = _repaired_in_context(doc, head, sent, surface)
        if (tok.lower_ in lx.PERSON_PRONOUNS and _owner_only(tok)) or _whose_room(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.OWNER, s_index)
            return None  # "on someone's bed": the bed, with nobody on it; "a children's room": a kind of room
        if (surface in lx.PART_NOUNS or surface in lx.ATTACHED_PARTS) and not _known(surface) and any(
            c.dep_ == "poss" and c.lower_ in _POSS_PRONOUNS for c in tok.children
        ):
            note_not_drawn(doc, head, _part_kind(tok, surface), s_index)
            return None  # "an elephant lifts its trunk", "a car with its hood up": drawn with its owner
        young_of = _young_of(tok) if surface in lx.YOUNG_WORDS else None
        if young_of is not None:
            surface = young_of  # "a giraffe and its baby": a second giraffe
        if surface in lx.OWNED_PARTS and _owned_by_thing(tok):
            note_not_drawn(doc, head, _part_kind(tok, surface), s_index)
            return None  # "a car's side mirror": drawn with the car
        if surface in lx.ATTACHED_PARTS and not _known(surface) and _part_of_owner(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.PART, s_index)
            return None  # "a car with a dirty roof": drawn with the car
        if _a_likeness(tok) or (name_start != head and _a_likeness(doc[name_start])):  # (or a multiword's first)
            note_not_drawn(doc, head, lx.NotDrawnKind.LIKENESS, s_index)
            return None  # "a cake shaped like a fire hydrant": the cake
        if surface in lx.VIEWER_NOUNS and _the_viewer(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.VIEWER, s_index)
            return None  # "a cat looking at the camera"
        if _manner_before_participle(tok, surface):
            note_not_drawn(doc, head, lx.NotDrawnKind.MANNER, s_index)
            return None  # "a spray painted wall", "hand made cups": how the thing was made
        if surface == "sun" and _in_the_light(tok):
            surface = "sunlight"  # "a girl reading in the sun": in the sunshine, no sun to draw (a backdrop)
        if tok.dep_ == "dobj" and tok.head.lemma_.lower() in lx.LIGHT_VERBS and any(
            c.dep_ == "prep" and c.lower_ == "at" for c in tok.head.children
        ) and not any(c.dep_ in ("nummod", "poss") for c in tok.children):
            note_not_drawn(doc, head, lx.NotDrawnKind.ACT, s_index)
            return None  # "taking a swing at a ball", "takes a shot at the goal": an act aimed at a thing
        if _made_of(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.MATERIAL, s_index)
            return None  # "a hat made out of bananas", "a crown made of flowers": what the hat is made of
        if _a_halt(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.ACT, s_index)
            return None  # "a car coming to a stop", "a train came to a halt": the act of stopping, no bus stop
        if (surface in lx.GAME_NAMES or lemma(tok) in lx.GAME_NAMES) and _names_a_game(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.GAME, s_index)
            return None  # "two women playing tennis", "a baseball game": the game, not a ball
        if _the_vantage(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.VANTAGE, s_index)
            return None  # "a view of a dog from the window": the window is where the viewer is
        if surface in lx.WORD_FRAGMENTS and head > sent.start:
            return None  # "under neath": the relation word is read from "under"
        if _out_of_a_state(doc, tok, surface):
            note_not_drawn(doc, head, lx.NotDrawnKind.ABSTRACT, s_index)
            return None  # "a photo out of focus", "a sign out of order": how a thing is, not a place it is out of
        if surface in lx.WORN_NOUNS and is_worn(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.WORN.format(wearer=_wearer_named(tok)), s_index)
            return None  # drawn with the person who wears it
        of_follows = _followed_by_of(doc, head, sent.end)
        if surface in lx.HUMAN_BODY_PARTS and not of_follows and _unowned_part(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.BODY_PART_OWNER, s_index)
            surface, body_owner = "person", True  # one person, however many hands or feet
        if surface == "paper" and not of_follows and _a_paper_read(tok):
            surface = "newspaper"  # "a man reading the paper", "the morning paper": the newspaper, not the material
        hung = surface in lx.PICTURE_NOUNS and not of_follows and _a_hung_picture(tok)
        if hung:
            surface = "picture"  # "a toilet under a picture", "photos hanging on a wall": a framed picture
        seen_outside = surface in lx.BUILDING_PLACES and not of_follows and _seen_from_outside(tok)
        if seen_outside:
            # "a bicycle leans against a shop", "a cow, a motorcycle and a shop": the shop's building, drawn (the
            # place one is in, "two people in a shop", stays the place, reported); its own picture if there is one
            pictured = pictured_of(doc)
            surface = surface if pictured and lx.canonical_label(surface) in pictured else "building"
        why = None if hung or seen_outside or _a_piece_of_material(tok, surface) else (
            lx.not_drawn_why(surface) or _act_or_name(doc, tok, surface, of_follows))
        if hung:
            mention_kind = "object"
        elif surface in lx.CONTEXT_NOUNS and not (of_follows and surface in lx.GROUP_NOUNS) and not (
            surface in lx.SETTING_ONLY_AS_PLACE and tok.dep_ != "pobj"
        ):
            mention_kind = "context"
        elif surface in lx.BACKDROP_NOUNS:
            mention_kind = "backdrop"
        elif surface in lx.NON_ENTITY_NOUNS or (
            surface in lx.GROUP_NOUNS or surface in lx.PART_NOUNS or surface in lx.BACKDROP_NOUNS
            or layer_of(doc, head)
        ) and of_follows and not _holds_contents(doc, head, sent.end, surface) and not _part_of_undrawn_place(
            doc, head, sent.end, surface
        ):
            if surface in lx.PICTURE_NOUNS:
                note_not_drawn(doc, head, lx.NotDrawnKind.PICTURE, s_index)
            elif surface in lx.BODY_PARTS and _a_body_part(tok):
                # "in his right hand", "puts her feet up": a part of its owner's body (not a measure, "six feet
                # tall", nor "on the other hand"), drawn with the owner: said so, never silently lost; after a
                # thing's name it is the thing's ("the clock hands", drawn with the clock)
                before = doc[head - 1] if head > sent.start else None
                thing = before is not None and before.pos_ in NOUN_POS and _known(lemma(before)) and (
                    lx.canonical_label(lemma(before)) not in lx.ANIMATE_LABELS
                )
                note_not_drawn(doc, head, lx.NotDrawnKind.PART if thing else lx.NotDrawnKind.BODY_PART, s_index)
            elif any(c.dep_ == "poss" and c.pos_ in NOUN_POS for c in tok.children):
                note_not_drawn(doc, head, _part_kind(tok, surface), s_index)  # "the lamp's shade", "the car's side"
            elif (whole := _part_of_whole(tok, surface)) is not None:
                # "on the hood of a car", "the tire of a parked car": drawn with the car, said so, not lost
                note_not_drawn(doc, head, lx.NotDrawnKind.BODY_PART if lx.canonical_label(whole) in
                               lx.ANIMATE_LABELS else lx.NotDrawnKind.PART, s_index)
            return None
        elif surface in lx.PEOPLE_GROUPS:
            mention_kind = "people"  # "a smiling couple": two people (with "of" it counts what follows)
        elif surface in lx.COLLECTIVE_NOUNS and not of_follows:
            note_not_drawn(doc, head, lx.NotDrawnKind.COLLECTIVE, s_index)  # "an elephant with the herd"
            return None
        elif surface in lx.NUMBER_WORDS and surface != "one":
            return None  # "high fives", "a group of five": a number, not a thing
        elif surface in lx.FOOD_CLASS_WORDS and _an_animals_food(tok):
            note_not_drawn(doc, head, lx.NotDrawnKind.GENERIC.format(word=tok.lower_), s_index)
            return None  # "a dog eating food from a bowl": not a pizza and a hot dog (no dish the library has)
        elif surface in lx.GENERIC_NOUNS:
            mention_kind = "generic"  # unless a compound or an earlier mention names the kind (below, reference)
        elif why is not None:
            if not (tok.dep_ in ("compound", "amod", "npadvmod") and tok.head.i > head):
                note_not_drawn(doc, head, why, s_index)  # (a modifier, "a plastic cup", is a property of its noun)
            return None
        else:
            mention_kind = "object"
        label = lx.canonical_label(surface)
        if surface in pictured_of(doc):
            # "a palm tree", "a tennis ball", "two parrots": a picture of its own, not the general tree, ball, bird
            label = surface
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
    # "a toilet seat": a multiword part that names its whole
    part_of_named = not one_label and " " in surface and surface.split()[-1] in lx.PART_NOUNS
    phrasal = doc.user_data.get(_PHRASAL_KEY, ())
    while j >= floor:
        t = doc[j]
        low = t.lower_
        if j in phrasal:  # "run down": the pair is one property, kept at its second word
            if j - 1 in phrasal and (doc[j - 1].lower_, low) in lx.PHRASAL_MODIFIERS:
                props.insert(0, f"{doc[j - 1].lower_} {low}")
            start = j
            j -= 1
            continue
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
            count = count if counts_a_modifier(doc, j, head) else n
            start = j
            j -= 1
            continue
        if t.pos_ == "ADJ" or _is_property_word(t) or (
            t.pos_ == "VERB" and t.tag_ in ("VBN", "VBG") and t.dep_ in ("amod", "compound")
        ):
            if low not in _NOT_PROPERTIES and _word_ok(t):
                props.insert(0, low)
            if t.pos_ == "ADJ" and not _is_property_word(t) and _known(lemma(t)):
                compounds.insert(0, t)  # "a sink faucet" with "sink" tagged an adjective: a noun modifier all the same
            start = j
            j -= 1
            continue
        modifies_adjective = t.dep_ == "advmod" and j < t.head.i < head and t.head.dep_ == "amod"
        if t.pos_ == "ADV" and (low in _DEGREE or modifies_adjective):
            # "a very old dog", "a brightly coloured bird"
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
        if t.pos_ in NOUN_POS and _word_ok(t) and t.is_alpha and (
            low not in lx.NON_ENTITY_NOUNS | _COUNT_VERBS
            or (t.dep_ == "npadvmod" and doc[j + 1].tag_ in ("VBN", "JJ"))  # "a hand held shower head"
        ) and (t.dep_ in ("compound", "npadvmod") or doc[j + 1].pos_ in NOUN_POS or j + 1 in phrasal):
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
        g_low = lemma(g)
        layer = layer_of(doc, g.i)  # "a bed of lettuce": the lettuce; "a bed of roses": several roses
        if g_low in lx.GROUP_NOUNS or _number(g) is not None or layer:
            n = (3 if tok.tag_ == "NNS" else None) if layer else (
                lx.GROUP_NOUNS.get(g_low) if g_low in lx.GROUP_NOUNS else _number(g))
            one_thing = lx.PLURALS.get(tok.lower_) == tok.lower_ or lx.PLURALS.get(label) == label
            if g_low == "pair" and one_thing and count is None:
                # "a pair of scissors", "a pair of flip flops": one thing; "three pairs of skis" three of them, and
                # "pairs of skis" with no number more than one
                before = _number(doc[g.i - 1]) if g.i - 1 >= floor else None
                count = before if before is not None and before > 1 else 2 if g.lower_ == "pairs" else 1
            elif g_low == "pair" and count is None:
                # "three pairs of shoes": every pair is two of the things, so six shoes; "pairs of socks" with no
                # number at least two pairs
                before = _number(doc[g.i - 1]) if g.i - 1 >= floor else None
                count = 2 * (before if before is not None and before > 1 else 2 if g.lower_ == "pairs" else 1)
            elif n is not None and n > 1 and count is None:
                count = n
            start = start - 2
            k = start - 1
            while k >= floor and (doc[k].pos_ in ("DET", "ADJ") or _number(doc[k]) is not None):
                if doc[k].lower_ in _DEFINITE:
                    definite = True
                determiner_seen = True
                start = k
                k -= 1
    if not one_label and compounds and lemma(compounds[-1]) in lx.CONTAINER_NOUNS and surface in lx.CONTENT_NOUNS:
        # "a cup coffee" (the "of" left out): the cup, as "a cup of coffee"
        label, mention_kind = lx.canonical_label(lemma(compounds[-1])), "object"  # ("water" alone is backdrop)
        if lemma(compounds[-1]) in ("glass", "glasses") and surface in lx.DRINK_NOUNS:
            label = "wine glass"
        props = [p for p in props if p != compounds[-1].lower_]
    if not one_label and mention_kind == "object" and tok.lower_ == "glass" and compounds and (
        lemma(compounds[-1]) not in lx.DRINK_NOUNS and lemma(compounds[-1]) not in lx.GLASS_KINDS
    ):
        # "shower glass", "window glass": the pane of a thing, drawn with it (not a drinking glass)
        whole = lx.canonical_label(lemma(compounds[-1]))
        if not _names_object(doc, compounds[-1]):
            note_not_drawn(doc, head, lx.NotDrawnKind.MATERIAL, s_index)
            return None
        label = whole
        props = [p for p in props if p != compounds[-1].lower_]
    packed = next((lx.PACKED_IN[p] for p in props if p in lx.PACKED_IN), None)
    if not one_label and packed is not None and mention_kind == "object" and (
        surface in lx.CONTENT_NOUNS or not _known(surface)
    ):
        label = packed  # "a bottled drink": a bottle, as "a bottle of soda"
        props = [p for p in props if p not in lx.PACKED_IN]
    if not one_label and mention_kind in ("object", "generic") and (
        surface in lx.PART_NOUNS or surface in lx.BODY_PARTS or surface in lx.REPRESENTATION_NOUNS
        or mention_kind == "generic" or (surface in lx.SUPPORT_NOUNS and surface not in pictured_of(doc)
                                         and not _holds_what_is_named(sent, compounds, head))
    ):
        # "a toilet seat", "a couch cushion", "a cats tail": the part names its whole; "horse figurines" are
        # drawn as horses; "a hot dog confection" is a hot dog (the compound names the general word's kind)
        whole = _compound_label(doc, compounds)
        if whole is None and compounds and mention_kind == "object" and not _known(surface) and (
            surface not in lx.REPRESENTATION_NOUNS and compounds[-1].i == name_start - 1
            and compounds[-1].pos_ == "NOUN" and lx.not_drawn_why(lemma(compounds[-1])) is None
            and not _names_setting(lemma(compounds[-1]))
            and not (surface in lx.BODY_PARTS and _had_with_by(tok, lx.ANIMATE_LABELS))
        ):
            # "a shower head": the shower, though not a known one ("an iMac keyboard" stays a keyboard); but a
            # body part an animal or a person has "with" is its ("a cow with halo hair": how the hair looks)
            whole = lx.canonical_label(lemma(compounds[-1]))
        if whole is not None and mention_kind == "generic" and surface in _PET_THINGS and (
            compounds[-1].i == name_start - 1 and lemma(compounds[-1]) in _PETS
        ):
            whole = None  # "dog toys", "a cat toy": toys for the pet, drawn as toys; "a bunny rabbit toy" is a rabbit
        if whole is not None and whole in lx.ANIMATE_LABELS and surface in lx.PART_NOUNS and (
            surface not in lx.BODY_PARTS and _known(surface)
        ):
            whole = None  # "a dog bowl", "a cat cushion": what the animal uses, not a part of it (its tail is)
        if whole is not None and surface in lx.PART_NOUNS and surface in lx.SURFACE_HOLDERS and (
            whole not in lx.HOLDER_PART_OWNERS
        ):
            whole = None  # "a book shelf", "a spice shelf": the shelf holding them, not a part of a book
        if whole is not None and surface in lx.BODY_PARTS and whole not in lx.PERSON_LABELS and (
            _had_with_by(tok, lx.PERSON_LABELS)
        ):
            whole = None  # "a woman with a pony tail", "a girl with bunny ears": her hair, no pony to draw
        held_class = lemma(compounds[-1]) if compounds else ""
        if whole is None and surface in lx.SUPPORT_NOUNS and surface not in pictured_of(doc) and (
            held_class in lx.GENERIC_NOUNS and compounds[-1].i == name_start - 1
        ):
            # "a fruit stand", "a vegetable stand": a stall heaped with its wares, of which no picture is drawn but
            # the wares: the class word, drawn as its members (one for one stand: a thing beside the stand is
            # beside its fruit, not beside each of several)
            label, mention_kind = held_class, "generic"
            props = [p for p in props if p != compounds[-1].lower_]
        if whole is not None:
            label, mention_kind = whole, "object"
            props = [p for p in props if p not in {t.lower_ for t in compounds}]
            # "a toilet with a toilet seat", "a shower with a shower head": a part of a thing said before is
            # that thing, not a second one
            part_of_named = surface in lx.PART_NOUNS or surface in lx.BODY_PARTS
        elif surface in lx.BODY_PARTS and not _a_loose_part(tok, surface, of_follows):
            note_not_drawn(doc, head, lx.NotDrawnKind.BODY_PART, s_index)
            return None  # "a bird with red eyes": parts of a body are drawn with it
    if body_owner:
        # a number counts the parts: "two hands" are one person's, "four feet" two people's; parts with no number
        # ("hands clapping", "fingers") are one person's
        parts = count if count is not None else 1
        per_body = lx.BODY_PARTS_PER_PERSON.get(lemma(tok), 1)
        owners = max(1, -(-parts // per_body))
        return Mention(start, head + 1, head, "object", label="person", text=doc[start : head + 1].text,
                       properties=props, count=min(owners, lx.MAX_COUNT), explicit_count=True, plural=owners > 1,
                       definite=False, parts_of=parts, sentence=s_index)
        # (explicit: "a pair of feet" is one person, as "a pair of scissors")
    if mention_kind == "people":
        # "a couple", "two couples", "the crowd": that many people
        count, explicit = lx.PEOPLE_GROUPS[surface] * (count or 1), True
        label, mention_kind = "person", "object"
        return Mention(start, head + 1, head, "object", label=label, text=doc[start : head + 1].text,
                       properties=props, count=min(count, lx.MAX_COUNT), explicit_count=explicit, plural=True,
                       definite=definite, sentence=s_index)
    if mention_kind not in ("object", "generic"):
        return Mention(start, head + 1, head, mention_kind, label=label, text=doc[start : head + 1].text,
                       sentence=s_index)
    colours = [p for p in props if lx.property_kind(p) == "colour"]
    plural = _is_plural(tok) or (one_label != "" and tok.lower_ == "ones")
    after = doc[head + 1] if head + 1 < len(doc) else None
    if after is not None and after.pos_ in NOUN_POS and lemma(after) in _SHOWN_WORDS and (
        mention_kind == "object" and lx.canonical_label(label) in lx.FOOD_LABELS
    ):
        plural = True  # "a banana display", "a donut display case": the bananas, several, as "a display of bananas"
    # "black and white cows" are one cow of each colour, but "three black and white cows", "several black and
    # white cows" are that many, each of both colours (their number is not the colours')
    counted = (count is not None and count != len(colours)) or any(
        doc[k].lower_ in _SOME_MANY for k in range(max(start - 3, floor), head))
    if coordinated and plural and len(colours) >= 2 and not counted:
        distribute = colours
        props = [p for p in props if p not in colours]
    explicit = count is not None
    if count is None:
        count = 2 if plural and not distribute else 1
    # a count over lx.MAX_COUNT stays as written: a description caps it (app.language.counts, which records it),
    # an edit refuses it
    if count < 1:
        return None
    if not determiner_seen and not explicit and not plural and not distribute:
        definite = True  # a bare singular ("cat is on the desk") refers back like "the cat"
    if part_of_named and not explicit and not plural:
        definite = True
    if young_of is not None or (tok.lower_ in lx.YOUNG_ANIMAL_WORDS and not one_label and (
        any(c.dep_ == "poss" and c.lower_ in _POSS_PRONOUNS for c in tok.children)
        or (head > 0 and doc[head - 1].lower_ in _POSS_PRONOUNS)  # (the parse may hang "its" elsewhere)
    )):
        definite = False  # "its baby", "a mare with her foal": a second animal, not the one "its" names
    return Mention(
        start=start,
        end=head + 1,
        head=head,
        kind=mention_kind,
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


#: Nouns after a food's name that show many of it: "a banana display", "a donut display" (the display itself is
#: no thing, :data:`~app.language.lexicon.NON_ENTITY_NOUNS`).
_SHOWN_WORDS = frozenset({"display", "exhibit"})


def _holds_what_is_named(sent: Span, compounds: Sequence[Token], head: int) -> bool:
    """Does the sentence name, besides a support's modifier, the thing the support holds ("a skateboard stand holds
    three skateboards")? Then the support is a thing of its own, not the thing it holds."""
    held = {lx.canonical_label(lemma(t)) for t in compounds}
    used = {t.i for t in compounds} | {head}
    return any(lx.canonical_label(lemma(t)) in held for t in sent if t.i not in used and t.pos_ in NOUN_POS)


def _names_setting(word: str) -> bool:
    """Does ``word`` name where things are (a room, a road, the backdrop) rather than a thing? Before a part noun
    it says where the part is, not whose it is: "a kitchen counter" is a counter, not a kitchen."""
    return word in lx.CONTEXT_NOUNS or word in lx.BACKDROP_NOUNS or word in lx.PLACE_NOUNS


def _compound_label(doc: Doc, compounds: Sequence[Token]) -> str | None:
    """The known object the compound modifiers right before a head name ("hot dog" in "a hot dog confection",
    "toilet" in "a toilet seat"), or None."""
    if not compounds:
        return None
    last = compounds[-1]
    mw = _multiword(doc, last.i, compounds[0].i)
    if mw is not None and mw[1] in lx.MULTIWORD_LABELS | set(lx.SYNONYMS):
        return lx.canonical_label(mw[1])
    word = lemma(last)
    if last.lower_ in lx.MATERIAL_MODIFIERS:
        return None  # "glass items", "a glass tank": made of glass, not wine glasses
    label = lx.canonical_label(word)
    return label if label in lx.KNOWN_LABELS or word in lx.SYNONYMS else None


#: Key of the words read but not drawn in ``doc.user_data``: token index -> (word, why, sentence).
_NOT_DRAWN_KEY = "sketchbot_not_drawn"


def note_not_drawn(doc: Doc, i: int, why: str, sentence: int, word: str | None = None) -> None:
    """Keep the word at token ``i`` (or the words ``word`` that start there) as read but not drawn, with the
    reason (the parser reports them)."""
    doc.user_data.setdefault(_NOT_DRAWN_KEY, {})[i] = (word or doc[i].lower_, why, sentence)


def not_drawn_words(doc: Doc) -> list[tuple[str, str, int]]:
    """The words :func:`note_not_drawn` kept for ``doc``, in text order: (word, why, sentence)."""
    notes: dict[int, tuple[str, str, int]] = doc.user_data.get(_NOT_DRAWN_KEY, {})
    return [notes[i] for i in sorted(notes)]


def _manner_before_participle(tok: Token, surface: str) -> bool:
    """ "A spray painted wall", "a hand carved bench", "sun dried tomatoes": a noun right after the article (or
    first), right before a past participle in -ed that goes on to a noun, is how that noun was made (an adjective
    written without its hyphen), not a thing; a person or an animal stays ("a horse drawn carriage"), and so does
    any object the lexicon knows but a body part ("a truck carried boxes": the truck did)."""
    doc, k = tok.doc, tok.i
    if k + 2 >= len(doc) or lx.canonical_label(surface) in lx.ANIMATE_LABELS or (
        _known(surface) and surface not in lx.BODY_PARTS  # ("a truck carried boxes": the truck did)
        and surface not in lx.MANNER_NOUNS  # ("a home made pizza": made at home, no house)
    ):
        return False
    before_ok = k == tok.sent.start or doc[k - 1].dep_ == "det" or doc[k - 1].pos_ == "ADJ"
    part, nxt = doc[k + 1], doc[k + 2]
    common = tok.tag_ == "NN" or (tok.tag_ == "NNP" and tok.is_lower) or (  # ("spray" tagged a name)
        tok.tag_ == "JJ" and surface in lx.MANNER_NOUNS)  # ("oven baked bread": "oven" tagged an adjective)
    made = part.lower_.endswith("ed") or part.lower_ in lx.MAKING_PARTICIPLES
    return before_ok and common and part.tag_ in ("VBN", "VBD") and made and (
        (nxt.pos_ in ("NOUN", "ADJ") or (nxt.pos_ == "PROPN" and nxt.is_lower)) and nxt.tag_ != "PRP$"
    ) and not any(c.dep_ == "dobj" for c in part.children if c.i != nxt.i and c.i > nxt.i)


def _in_the_light(tok: Token) -> bool:
    """ "In the sun", "under the sun": the light a thing is in (the sunshine), not the sun in the sky."""
    return tok.dep_ == "pobj" and tok.head.lower_ in ("in", "under") and any(
        c.dep_ == "det" and c.lower_ == "the" for c in tok.children) and not any(
        c.dep_ in ("amod", "compound") for c in tok.children)


def _names_a_game(tok: Token) -> bool:
    """Is a game's name (:data:`~app.language.lexicon.GAME_NAMES`) the game here: before an event of it ("a
    baseball game", "a tennis match"), after "a game of", or the bare object of playing or watching ("playing
    baseball", "playing indoor tennis": no article or number, so not "playing with a baseball" nor "holding a
    football")?"""
    if tok.dep_ == "compound" and lemma(tok.head) in lx.GAME_EVENT_NOUNS:
        return True
    if tok.dep_ == "pobj" and tok.head.lower_ == "of" and lemma(tok.head.head) in lx.GAME_EVENT_NOUNS:
        return True
    # (an adjective says what kind of game it is, as a compound does: "playing indoor tennis", "watching
    # professional baseball"; one plays with a ball, so an article or a number makes it the ball)
    bare = not any(c.dep_ in ("det", "nummod", "poss") for c in tok.children)
    if bare and tok.dep_ == "dobj" and tok.head.lemma_.lower() in lx.GAME_VERBS:
        return True
    # the parse may hang the verb on the game as its adjective ("a motorcycle playing outdoor volleyball"): the
    # words right before it, over adjectives only (so no article of its own), still say the game is played
    j = tok.i - 1
    while j > tok.sent.start and tok.doc[j].tag_ == "JJ":
        j -= 1
    before, low = tok.doc[j], tok.doc[j].lower_
    # (the -ing form tagged a noun keeps itself as its lemma: "playing")
    ing = low.endswith("ing") and (low[:-3] in lx.GAME_VERBS or f"{low[:-3]}e" in lx.GAME_VERBS)
    return j < tok.i and (ing or (before.tag_.startswith("VB") and before.lemma_.lower() in lx.GAME_VERBS))


#: Words for one piece of a material, before "of" it: "a sheet of paper" is a thing, not what one is made of.
_PIECE_WORDS = frozenset({"sheet", "piece", "scrap", "slip", "page"})


def _a_piece_of_material(tok: Token, surface: str) -> bool:
    """Is the material noun ``tok`` a thing of that material the library draws: counted ("papers", "a paper"),
    or "a sheet of" it ("a man signing papers", "a cup on a piece of paper")? A material as it is ("made of
    paper", "a paper plate") stays what a thing is made of."""
    if surface not in lx.MATERIAL_NOUNS or lx.canonical_label(surface) not in pictured_of(tok.doc):
        return False
    if tok.tag_ in ("NNS", "NNPS") or any(c.dep_ == "det" and c.lower_ in ("a", "an") for c in tok.children):
        return True
    j = tok.i - 1
    while j > 0 and tok.doc[j].pos_ == "ADJ":
        j -= 1
    return j > 0 and tok.doc[j].lower_ == "of" and lemma(tok.doc[j - 1]) in _PIECE_WORDS


#: Verbs of reading, and the words that name a newspaper when they come before "paper".
_READING_VERBS = frozenset({"read", "peruse", "browse", "scan", "skim"})
_NEWSPAPER_ADJECTIVES = frozenset({"morning", "evening", "daily", "sunday", "local", "weekend", "today"})
_PAPER_FETCHING_VERBS = frozenset({"carry", "fetch", "bring", "deliver", "hold"})


def _a_loose_part(tok: Token, surface: str, of_follows: bool) -> bool:
    """Is the body part at ``tok`` a thing of its own the library draws: no owner's ("its feathers", "the
    peacock's feathers"), none "of" it, not one a person or an animal has "with" ("a bird with white feathers"):
    "a feather on a table", "feathers on the grass"."""
    return (lx.canonical_label(surface) in pictured_of(tok.doc) and not of_follows
            and not any(c.dep_ == "poss" for c in tok.children) and not _had_with_by(tok, lx.ANIMATE_LABELS))


def _a_paper_read(tok: Token) -> bool:
    """Is "paper" at ``tok`` a newspaper: what one reads ("reading the paper", "reads a paper"), "the paper" one
    fetches, carries or holds, or a morning's or a day's ("the morning paper", "the local paper")?"""
    if any(c.lower_ in _NEWSPAPER_ADJECTIVES for c in tok.children if c.dep_ in ("amod", "compound", "nmod")):
        return True
    if tok.dep_ != "dobj":
        return False
    verb = tok.head.lemma_.lower()
    the = any(c.dep_ == "det" and c.lower_ == "the" for c in tok.children)
    return verb in _READING_VERBS or (the and verb in _PAPER_FETCHING_VERBS)  # ("the dog fetches the paper")


def _made_of(tok: Token) -> bool:
    """Is ``tok`` (or the first of the nouns joined to it by "and") what a thing is said to be made of: after "of",
    "out of" or "from" on a making verb's participle (:data:`~app.language.lexicon.MAKING_VERBS`: "a hat made out of
    bananas", "a dog made of balloons", "a house built of bricks and stone")? "A man making a sandwich" is not."""
    while tok.dep_ == "conj" and tok.head.i < tok.i:
        tok = tok.head
    prep = tok.head
    verb = prep.head.head if prep.head.dep_ == "prt" else prep.head  # ("out" of "made out of" may be its head)
    return (tok.dep_ == "pobj" and prep.lower_ in ("of", "from") and verb.tag_ == "VBN"
            and verb.lemma_.lower() in lx.MAKING_VERBS)


def _a_halt(tok: Token) -> bool:
    """Is ``tok`` the noun of stopping in "come to a stop" (:data:`~app.language.lexicon.HALT_NOUNS` after "to a"
    on a verb of coming to one: "a bus coming to a stop", "brought to a halt")? "The bus comes to the stop" and "a
    bus at a stop" keep the bus stop."""
    return (lemma(tok) in lx.HALT_NOUNS and tok.dep_ == "pobj" and tok.head.lower_ == "to"
            and tok.head.head.lemma_.lower() in lx.HALT_VERBS
            and any(c.dep_ == "det" and c.lower_ == "a" for c in tok.children)
            and not any(c.dep_ in ("compound", "amod", "poss") for c in tok.children))


def _act_or_name(doc: Doc, tok: Token, surface: str, of_follows: bool) -> str | None:
    """Why a noun no table knows is no thing, from its place in the sentence, or None: the object of a light
    verb ("taking a nap", "doing a trick"), a verb's noun with "of" ("the softening of the cabinetry"), or a name
    within a sentence ("a giraffe in Africa", "the Thames")."""
    if _known(surface) or surface in lx.CONTENT_NOUNS or surface in lx.CONTAINER_NOUNS:
        return None
    if tok.dep_ == "dobj" and tok.head.lemma_.lower() in lx.LIGHT_VERBS:
        return lx.NotDrawnKind.ACT
    if tok.i + 1 < len(doc) and _activity(doc[tok.i + 1]) and tok.head.i == tok.i + 1 and (
        surface not in pictured_of(doc) and tok.i > 0 and _names_object(doc, doc[tok.i - 1])
    ):
        return lx.NotDrawnKind.ACT  # "a man para sailing": part of the activity's name, after the one doing it
    if surface.endswith("ing") and of_follows and surface not in lx.ING_NOUNS and tok.i > 0 and (
        doc[tok.i - 1].lower_ == "the"
    ):
        return lx.NotDrawnKind.ACT
    sent = tok.sent
    shouting = sum(t.is_upper for t in sent if t.is_alpha) > len(sent) // 2  # "A MAN ON A WINTERY DAY"
    # "A Pole with street signs": a word the library draws after "a" is that thing capitalised (a name takes no "a")
    a_thing = tok.i > 0 and doc[tok.i - 1].lower_ in ("a", "an") and surface in pictured_of(doc)
    if tok.tag_ in ("NNP", "NNPS") and not tok.is_sent_start and tok.text[:1].isupper() and not shouting and (
        tok.dep_ != "compound" and not _letter_name(tok) and len(tok.text) > 1  # "A is on B" names objects A, B
    ) and not a_thing:
        return lx.NotDrawnKind.NAME
    return None


def _had_with_by(tok: Token, labels: frozenset[str]) -> bool:
    """Is the body part at ``tok`` had "with" by one of ``labels`` ("a woman with a pony tail", "a girl with pig
    tails", "a cow with halo hair")? Then a word before it says how it looks, not whose it is."""
    head = tok.head
    return head.lower_ == "with" and head.head.i != head.i and lx.canonical_label(lemma(head.head)) in labels


def layer_of(doc: Doc, i: int) -> bool:
    """Is the word at ``i`` a layer of what follows its "of" ("a bed of lettuce", "a bed of red roses"), not a
    thing of its own? Only before a bare noun: "the bed of a truck", "the bed of his pickup" are the truck's."""
    return (
        lemma(doc[i]) in lx.LAYER_NOUNS and doc[i].pos_ in NOUN_POS and i + 2 < len(doc)
        and doc[i + 1].lower_ == "of" and doc[i + 2].pos_ not in ("DET", "PRON")
        and doc[i + 2].lower_ not in _POSS_PRONOUNS
    )


def _followed_by_of(doc: Doc, i: int, end: int) -> bool:
    return i + 1 < end and doc[i + 1].lower_ == "of"


def _content_after_of(doc: Doc, i: int, end: int) -> Token | None:
    """The noun after "of" (over articles and adjectives): "a bowl of (fresh fruit) salad" -> salad."""
    k = i + 2
    # (and over a participle and its own modifier: "a bowl of sun dried tomatoes")
    while k < end and (doc[k].pos_ in ("DET", "ADJ", "NUM") or (
        doc[k].dep_ in ("amod", "npadvmod") and doc[k].head.i > k and doc[k].head.pos_ != "ADP"
    )):
        k += 1
    while k + 1 < end and doc[k + 1].pos_ in NOUN_POS:  # "fruit salad": the last noun of the compound
        k += 1
    return doc[k] if k < end and doc[k].pos_ in NOUN_POS else None


#: Words that name the owner of a part elsewhere in the sentence ("his hand", "she holds a cup in one hand").
_OWNER_WORDS = frozenset({"he", "she", "his", "her", "hers", "him", "they", "their", "them", "i", "my", "you", "your",
                          "we", "our"}) | lx.PERSON_PRONOUNS


def _unowned_part(tok: Token) -> bool:
    """Is the body part at ``tok`` what the sentence is about, with no owner anywhere in it: the subject or the
    caption's head ("a hand holding a cup"), or what a pair or a close-up is of ("a pair of feet poke out"), and
    no person or animal, no personal pronoun and no possessive in the description ("a man holding a phone in one
    hand" is the man's hand)? A measure ("six feet tall", "two feet under") is never one, nor a part a noun before
    it owns ("the clock hands", "table legs")."""
    if any(c.dep_ in ("poss", "compound") for c in tok.children) or tok.dep_ == "npadvmod":
        return False
    if tok.i + 1 < len(tok.doc) and tok.doc[tok.i + 1].lower_ in lx.MEASURED_DIMENSIONS:
        return False  # "a foot long hot dog", however it is parsed: a measure, no foot
    of = tok.head
    about = tok.dep_ in ("nsubj", "nsubjpass", "ROOT") or (
        tok.dep_ == "pobj" and of.lower_ == "of" and of.head.dep_ in ("nsubj", "nsubjpass", "ROOT")
        and (lemma(of.head) in lx.GROUP_NOUNS or lemma(of.head) in lx.NON_ENTITY_NOUNS)
    )
    if not about:
        return False
    for t in tok.doc:  # the whole description: "A hand reaches for a donut. The man is hungry." is his
        if t.i == tok.i or (t.dep_ in ("compound", "amod") and t.head.pos_ in NOUN_POS):
            continue  # ("a baby bird" names a bird)
        # a person's part is owned by a person: "two hands cup a bird" names no owner in the bird
        if t.lower_ in _OWNER_WORDS or lx.canonical_label(lemma(t)) in lx.PERSON_LABELS:
            return False
    return True


#: Words after a body-part word that make it a measure: "six feet tall", "a foot long", "two feet away".
_MEASURED = frozenset({"tall", "long", "high", "deep", "wide", "away", "apart", "under", "above", "below", "of",
                       "off", "from", "across", "thick", "square"})


def _a_body_part(tok: Token) -> bool:
    """Is the word at ``tok`` ("hand", "foot", which also name a measure or sit in idioms) a part of a body here:
    owned ("his hand", "the man's feet") or a noun of its own with a determiner, and neither a measure ("six feet
    tall", "a foot of snow") nor "the other hand"."""
    doc = tok.doc
    nxt = doc[tok.i + 1].lower_ if tok.i + 1 < len(doc) else ""
    if tok.dep_ == "npadvmod" or nxt in _MEASURED or any(c.pos_ == "NUM" for c in tok.children) and nxt in _MEASURED:
        return False
    if any(c.dep_ == "poss" for c in tok.children):
        return True
    det = next((c for c in tok.children if c.dep_ in ("det", "nummod")), None)
    other = tok.i > 0 and doc[tok.i - 1].lower_ == "other"
    return det is not None and not other and tok.dep_ in ("nsubj", "nsubjpass", "dobj", "pobj", "conj")


def _part_of_undrawn_place(doc: Doc, i: int, end: int, surface: str) -> bool:
    """ "The windows of the airport", "the door of a kitchen": a part of a place or a setting, which is not drawn
    (:data:`~app.language.lexicon.PLACE_NOUNS`, a context or a backdrop), is drawn itself when the library has a
    picture of it, where "the roof of a car" is drawn as the car."""
    if surface not in lx.PART_NOUNS or not drawable(pictured_of(doc), lx.canonical_label(surface)):
        return False
    whole = _content_after_of(doc, i, end)
    if whole is None:
        return False
    word = lemma(whole)
    return word in lx.PLACE_NOUNS or word in lx.CONTEXT_NOUNS or word in lx.BACKDROP_NOUNS or (
        word in lx.SETTING_OBJECTS)


def _holds_contents(doc: Doc, i: int, end: int, surface: str) -> bool:
    """ "A bowl of fruit", "a cup of coffee": a container of contents, not "the bowl of a toilet" (a part)."""
    if surface not in lx.CONTAINER_NOUNS:
        return False
    content = _content_after_of(doc, i, end)
    if content is None:
        return False
    # a part's whole is a counted thing said with its article or owner ("the bowl of a toilet", "the bowl of its
    # pipe"); contents are said bare, as a mass or a plural is: "a bowl of bread and newspaper", "a bowl of ice
    # cream sundae", "a bowl of banana's" (the plural the model misses, read as a name)
    bare = not any(c.dep_ in ("det", "poss") or c.lower_ in lx.NUMBER_WORDS for c in content.children)
    return lemma(content) in lx.CONTENT_NOUNS or _is_plural(content) or bare


def _unknown_mass(doc: Doc, m: Mention) -> bool:
    """ "A bottle of Coke", "a gallon of skim milk", "a bottle of gatorade": a singular after a container's "of"
    that names no object is what it holds (a plural of unknown things, "a bowl of plums", stays things)."""
    return not m.plural and not m.explicit_count and not _names_object(doc, doc[m.head])


def _says_filled(doc: Doc, start: int, end: int) -> bool:
    """Do the words ``[start, end)`` between a container and a noun say that it holds it ("filled with", "full
    of", "holding")?"""
    return 0 < end - start <= 3 and all(doc[k].lower_ in lx.FILLED_WORDS for k in range(start, end)) and (
        doc[start].lower_ != "with"  # "a cup with coffee beans" may be beside them; "with" alone says little
    )


def _worn_glasses(doc: Doc, m: Mention) -> bool:
    """Are the glasses of ``m`` said to be worn or counted in pairs ("wearing two glasses", "in glasses", "two
    pairs of glasses", "sun glasses")?"""
    before = doc[max(m.start - 3, 0) : m.head]
    return any(t.lemma_.lower() in lx.WEAR_VERBS or t.lower_ in ("worn", "in", "with", "pair", "pairs", "sun",
                                                                  "reading", "safety") for t in before) or (
        doc[m.head].head.lemma_.lower() in lx.WEAR_VERBS)


def merge_containers(doc: Doc, mentions: list[Mention]) -> list[Mention]:
    """ "A cup of coffee" is one cup (the coffee is drawn in it, not as a second object); "two glasses of wine"
    are wine glasses. Contents that are objects of their own stay ("a basket of apples": the apples too)."""
    out: list[Mention] = []
    for m in mentions:
        prev = out[-1] if out else None
        if m.kind == "object" and m.label == "glasses" and doc[m.head].lower_ == "glasses" and m.explicit_count and (
            m.count > 1 and not _worn_glasses(doc, m)
        ):
            # "two glasses sit on a tray", "three glasses on a table": spectacles are counted in pairs ("two pairs
            # of glasses"), so glasses counted bare are drinking glasses
            m.label = "wine glass"
        if prev is not None and prev.kind == "object" and lemma(doc[prev.head]) in ("glass", "glasses") and (
            prev.end < len(doc) and doc[prev.end].lower_ == "of" and m.start == prev.end + 1
            and lemma(doc[m.head]) in lx.DRINK_NOUNS
        ):
            # "glasses of wine", "two glasses of water" (water a backdrop, so not merged below): drinking glasses,
            # one for each counted or, said bare, several (the word alone counted one pair of spectacles)
            prev.label = "wine glass"
            if doc[prev.head].lower_ == "glasses" and not prev.explicit_count:
                prev.plural = True
        # (contents the lexicon calls a backdrop are contents here too: "a cup of water and a spoon on a bench" is
        # one cup, which shares the spoon's place as "a cup of coffee" does)
        contents = m.kind == "object" or (m.kind == "backdrop" and lemma(doc[m.head]) in lx.CONTENT_NOUNS)
        if prev is not None and contents and prev.kind == "object" and lemma(
            doc[prev.head]
        ) in lx.CONTAINER_NOUNS and (
            (  # "a cup of coffee", "a bottle of Coke"
                prev.end < len(doc) and doc[prev.end].lower_ == "of" and m.start == prev.end + 1
                and (lemma(doc[m.head]) in lx.CONTENT_NOUNS or _unknown_mass(doc, m))
            ) or (  # "a bowl filled with soup", "a mug holding hot tea"
                _says_filled(doc, prev.end, m.start) and lemma(doc[m.head]) in lx.CONTENT_NOUNS and not m.plural
            )
        ):
            if lemma(doc[prev.head]) in ("glass", "glasses") and lemma(doc[m.head]) in lx.DRINK_NOUNS:
                prev.label = "wine glass"
            prev.end = m.end
            prev.text = doc[prev.start : m.end].text
            continue
        out.append(m)
    return out

