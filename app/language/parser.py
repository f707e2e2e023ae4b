"""Descriptions -> entities and relation frames (dissertation section 4.4.1, Fig. 4.3).

The dissertation runs a semantic role labeller and a POS tagger; here one spaCy pipeline gives tokens, tags,
lemmas and a dependency parse, and four passes over each sentence build the :class:`Description`:

1. **Mentions** (:mod:`app.language.mentions`): the noun phrases, with their labels, properties and counts;
   then the counts of the whole description solved together (:mod:`app.language.counts`).
2. **Reference** (:mod:`app.language.reference`): each mention's entities, new or referred back to; pronouns.
3. **Relations** and 4. **Frames** (:mod:`app.language.frames`): relation phrases, their agents and themes, and
   one relation frame per agent x theme pair; beside them the way the text turns objects
   (:mod:`app.language.facing`).

This module checks the text, runs the passes sentence by sentence and puts the description together, with the
words read but not drawn and why. A description that names a room and nothing in it gets the room's usual objects;
one that names no object at all is refused with what it named instead (a setting, a general word...).
"""

from __future__ import annotations

import re
from collections.abc import Collection, Iterable, Sequence
from dataclasses import replace

from app.errors import SketchbotInputError
from app.language import lexicon as lx
from app.language.counts import solve_counts
from app.language.facing import sentence_facings
from app.language.frames import sentence_frames
from app.language.in_hand import held_in_hand, used_at_table
from app.language.instruments import activity_roles, implied_instruments
from app.language.members import drawable, pictured_of, set_pictured
from app.language.mentions import Mention, find_mentions, lemma, not_drawn_words, note_not_drawn
from app.language.model import SWIMMING, WADING, Description, Facing, NotDrawn, RelationFrame
from app.language.nlp import DEFAULT_MODEL, Doc, Token, load_nlp  # spaCy's types: imported there, torch hidden
from app.language.reference import Discourse, resolve_mentions
from app.language.relations import repair_phrase_slips
from app.language.states import sentence_states, water_setting
from app.language.text import MAX_TEXT_CHARS, TextFault, text_problem

# --------------------------------------------------------------------------------------------- checks


def check_text(text: object, *, max_chars: int = MAX_TEXT_CHARS) -> str:
    """The text to parse, or SketchbotInputError for non-text, text over ``max_chars`` characters, text with a
    control character or empty text (:func:`~app.language.text.text_problem`)."""
    if not isinstance(text, str):
        raise SketchbotInputError(f"a description must be text, not {type(text).__name__}")
    found = text_problem(text, "description", max_chars=max_chars)
    if found is None:
        return text
    fault, problem = found
    advice = {
        TextFault.TOO_LONG: ". Describe fewer objects.",
        TextFault.BLANK: ": describe a scene, e.g. 'a dog sits in front of a sofa'",
    }
    raise SketchbotInputError(problem + advice.get(fault, ""))


def _preview(text: str, n: int = 60) -> str:
    flat = " ".join(text.split())
    return flat if len(flat) <= n else flat[: n - 3] + "..."


# --------------------------------------------------------------------------------------------- public API


def parse_description(text: str, *, max_chars: int = MAX_TEXT_CHARS, model: str = DEFAULT_MODEL,
                      pictured: Collection[str] | None = None) -> Description:
    """Read one description into entities, relation frames and context (section 4.4.1), with the spaCy pipeline
    ``model`` (:func:`~app.language.nlp.load_nlp`). ``pictured``: the labels the scene stage has a picture of
    (what a class word is drawn as, which compounds and misspellings are read as a picture's label, whether a room's
    usual objects stand in for what cannot be drawn); without it every label counts as drawable and no class word is
    drawn as members.

    Raises :class:`SketchbotInputError` for empty text, text over ``max_chars`` characters (not parsed) or a
    text that names no drawable object.
    """
    check_text(text, max_chars=max_chars)
    doc = load_nlp(model)(_prepared(text))
    set_pictured(doc, pictured)
    return _with_text(description_from_doc(doc), text)


def parse_descriptions(texts: Sequence[str], *, batch_size: int = 64, max_chars: int = MAX_TEXT_CHARS,
                       model: str = DEFAULT_MODEL, pictured: Collection[str] | None = None
                       ) -> list[Description | SketchbotInputError]:
    """Parse many descriptions in one ``nlp.pipe`` batch; a bad text gives its error in its place (``pictured`` as
    for :func:`parse_description`)."""
    known = frozenset(pictured) if pictured is not None else None
    out: list[Description | SketchbotInputError | None] = [None] * len(texts)
    good: list[tuple[int, str]] = []
    for i, t in enumerate(texts):
        try:
            good.append((i, check_text(t, max_chars=max_chars)))
        except SketchbotInputError as exc:
            out[i] = exc
    nlp = load_nlp(model)
    docs = nlp.pipe((_prepared(t) for _, t in good), batch_size=batch_size)
    for (i, t), doc in zip(good, docs, strict=True):
        set_pictured(doc, known)
        try:
            out[i] = _with_text(description_from_doc(doc), t)
        except SketchbotInputError as exc:
            out[i] = exc
    return [o for o in out if o is not None]


def _prepared(text: str) -> str:
    """The text as the tagger reads it: spaces normalised, apostrophe, possessive and relation-phrase slips repaired
    (the description keeps the text as written)."""
    return repair_phrase_slips(repair_possessives(repair_apostrophes(lower_shouting(normalise_space(text)))))


#: A line written in capitals: at least three words, and most of its letters upper case.
_MIN_SHOUTED_WORDS = 3
#: ... or most of its words (of two letters or more) all in capitals.
_SHOUTED_SHARE = 0.7


def lower_shouting(text: str) -> str:
    """A line written in capitals ("A WOMAN IS STANDING LOOKING AT SOMETHING") in lower case, its first letter a
    capital: the tagger reads every capitalised word as a name ("AT" a proper noun, drawn as an object), and in
    capitals no name can be told from a common word anyway. Other lines stay as written."""

    def lowered(line: str) -> str:
        letters = [c for c in line if c.isalpha()]
        shouted = len(line.split()) >= _MIN_SHOUTED_WORDS and sum(c.isupper() for c in letters) > 0.8 * len(letters)
        # a shouted caption with a word or two in lower case ("A skateboard IS STANDING LOOKING AT SOMETHING",
        # "THERE ARE DIFFERENT bottles FLYING"): most of its words in capitals, however long the others are
        words = [w for w in re.findall(r"[A-Za-z]+", line) if len(w) > 1]
        shouted = shouted or (len(words) >= _MIN_SHOUTED_WORDS and sum(w.isupper() for w in words) > _SHOUTED_SHARE
                              * len(words))
        return line.lower().capitalize() if shouted else line

    return "\n".join(lowered(line) for line in text.split("\n"))


def normalise_space(text: str) -> str:
    """Runs of spaces and tabs -> one space; line breaks kept (they end sentences)."""
    text = re.sub(r"[^\S\n]+", " ", text)
    # "on B. B is": a capital letter before a full stop is a name ending a sentence, not an initial
    text = _LETTER_STOP.sub(r"\1 .", text)
    return re.sub(r" ?\n[\s]*", "\n", text).strip()


#: "a cats tail", "an elephants trunk": a plural right after "a" / "an" and before another word is a possessive
#: typed without its apostrophe (one cat, and its tail), not two cats.
_BARE_POSSESSIVE = re.compile(r"\b(an?) ([a-z]+) (?=([a-z][a-z-]*))", re.IGNORECASE)
#: "it's" before a word that names a thing is the possessive "its" typed with an apostrophe ("a cat licking it's
#: paw"); "it's a dog", "it's sitting" stay.
_ITS_TYPO = re.compile(r"\b([Ii])t's (?=([a-z]+)\b)")
#: "the cat's are sleeping": a plural typed with an apostrophe, before a plural verb.
_APOSTROPHE_PLURAL = re.compile(r"\b([a-z]+)'s (?=(are|were|have)\b)", re.IGNORECASE)


def repair_apostrophes(text: str) -> str:
    """The two apostrophe slips a caption makes most: "it's paw" for "its paw" (only before a word that names a
    thing or a part), and "the cat's are" for "the cats are" (only before "are" / "were" / "have")."""

    def its(m: re.Match[str]) -> str:
        word = m.group(2)
        names_thing = _is_object_word(word) or word in lx.BODY_PARTS or word in lx.PART_NOUNS or (
            word in lx.WORN_NOUNS or word in lx.YOUNG_WORDS or word == "own" or (
                word in lx.GENERIC_NOUNS or word.removesuffix("s") in lx.GENERIC_NOUNS)
        )  # (a class word too: "a giraffe eating it's food" drew a pizza, a hot dog and an orange)
        return f"{m.group(1)}ts " if names_thing else m.group(0)

    def plural(m: re.Match[str]) -> str:
        return f"{m.group(1)}s " if _is_object_word(m.group(1).lower()) else m.group(0)

    return _APOSTROPHE_PLURAL.sub(plural, _ITS_TYPO.sub(its, text))


def repair_possessives(text: str) -> str:
    """ "a cats tail" -> "a cat's tail": a plural of a known object right after "a" / "an" and before a word that
    may be what it owns is read as a possessive (the description's text keeps what was written). Invariant
    plurals ("a scissors", "a glasses case") and words that are objects as they stand are left alone."""

    def repaired(m: re.Match[str]) -> str:
        article, word, following = m.group(1), m.group(2), m.group(3).lower()
        low = word.lower()
        invariant = lx.PLURALS.get(low) == low  # "a scissors", "a glasses case": one thing
        as_written = low in lx.KNOWN_LABELS or low in lx.SYNONYMS  # "a canvas", "a bus": no plural
        if following in lx.NOT_OWNED_WORDS or following.endswith("ing") or invariant or as_written or (
            not low.endswith("s") or low.endswith("ss")  # only a plural in -s: "a people carrier" is a carrier
        ):
            return m.group(0)
        stems = [lx.PLURALS[low]] if low in lx.PLURALS else []
        stems.append(low[:-1])
        if low.endswith("es"):
            stems.append(low[:-2])
        stem = next((st for st in stems if len(st) >= 3 and _is_object_word(st)), None)
        if stem is None:
            return m.group(0)
        written = word[: len(stem)] if word[: len(stem)].lower() == stem else stem  # "knives" -> "knife"
        return f"{article} {written}'s "

    return _BARE_POSSESSIVE.sub(repaired, text)


def _is_object_word(word: str) -> bool:
    return lx.canonical_label(word) in lx.KNOWN_LABELS or word in lx.SYNONYMS


_LETTER_STOP = re.compile(r"(?<=[a-z] )([A-Z])\.(?=\s|$)")  # after a lower-case word: not "Mr. B. Smith"
_LETTER_STOP_BACK = re.compile(r"(?<=[a-z] )([A-Z]) \.(?=\s|$)")


def _with_text(desc: Description, text: str) -> Description:
    return replace(desc, text=text)


def description_from_doc(doc: Doc) -> Description:
    """The four passes of the module docstring over one parsed document."""
    state = Discourse()
    sentences = list(doc.sents)
    frames: list[RelationFrame] = []
    all_mentions: list[Mention] = []
    by_sentence: list[list[Mention]] = []
    for s_index, sent in enumerate(sentences):
        by_sentence.append(find_mentions(doc, sent, s_index, all_mentions))
        all_mentions.extend(by_sentence[-1])
    # counts are solved over the whole description before any entity is made: "more cats than dogs; there are
    # two dogs" counts the dogs of the first sentence in the second
    counts = solve_counts(doc, sentences, by_sentence)
    _note_what_is_named(state, [m for ms in by_sentence for m in ms])
    all_mentions = []
    facings: list[Facing] = []
    states: dict[str, str] = {}
    for s_index, (sent, mentions) in enumerate(zip(sentences, by_sentence, strict=True)):
        resolve_mentions(doc, mentions, all_mentions, state)
        all_mentions.extend(mentions)
        frames.extend(sentence_frames(doc, sent, mentions, state))
        facings.extend(sentence_facings(sent, mentions, s_index))
        states = {**sentence_states(sent, mentions), **states}  # the first sentence that says one wins
    # what a verb says an object does in the setting ("a man swimming in the ocean"), and water named as a place
    # with no setting named ("a swan floating on the water"): the sea shore
    state.entities = [replace(e, state=states[e.id]) if e.id in states else e for e in state.entities]
    if state.context is None and (water_setting(doc, all_mentions)
                                  or any(e.state in (SWIMMING, WADING) for e in state.entities)):
        state.context = "sea shore"
    pictured = pictured_of(doc)
    roles = activity_roles(doc, sentences, by_sentence)  # "a man skiing down a hill" is a skier
    frames.extend(implied_instruments(state, frames, pictured or None, roles))  # "a cyclist": on a bicycle
    frames = held_in_hand(frames, {e.id: e.label for e in state.entities})  # "a boy reading a book": in his hands
    at_labels = frozenset(lemma(c) for t in doc if t.lower_ == "at" for c in t.children if c.dep_ == "pobj")
    frames = used_at_table(frames, {e.id: e.label for e in state.entities}, at_labels)  # the cake eaten at a table
    if not any(drawable(pictured, e.label) for e in state.entities):
        _draw_the_room(doc, all_mentions, state)
    weather, weather_at = _weather(doc)
    if weather in lx.UNDRAWN_WEATHERS and weather_at is not None and doc[weather_at].lower_ not in {
            w for w, _, _ in not_drawn_words(doc)}:
        # "two dogs playing in the snow": no backdrop draws snow, so the word is reported, not lost
        at_sentence = next(k for k, s in enumerate(sentences) if s.start <= weather_at < s.end)
        note_not_drawn(doc, weather_at, lx.NotDrawnKind.WEATHER.format(weather=weather), at_sentence)
    not_drawn = _not_drawn(doc)
    outdoors = any((t.lower_ in lx.OUTDOOR_WORDS or t.lemma_.lower() in lx.OUTDOOR_WORDS) and t.dep_ != "compound"
                   for t in doc)  # ("a snow globe" is a thing, not the weather)
    outdoors = outdoors or weather is not None or any(
        t.lower_ in lx.DAY_WEATHER_ADJECTIVES and t.dep_ == "amod" and lemma(t.head) in lx.DAY_WORDS for t in doc)
    outdoors = outdoors or any(t.lower_ in lx.OPEN_AIR_WORDS and t.dep_ != "compound" and t.head.lower_ != "of"
                               for t in doc)
    # "mice swinging scissors outside", "a lamp stands outside": done out of doors (not a look going out)
    outdoors = outdoors or any(
        t.lower_ in lx.OUTSIDE_ADVERBS and t.dep_ == "advmod" and not any(c.dep_ == "pobj" for c in t.children)
        and t.head.pos_ in ("VERB", "AUX") and lemma(t.head) not in lx.LOOK_VERBS | {"peek", "peer", "see", "view"}
        for t in doc)
    # "a dog sitting outside a store", "bikes outside a restaurant": in front of the building, out of doors
    outdoors = outdoors or any(
        t.lower_ == "outside" and t.dep_ == "prep" and any(
            c.dep_ == "pobj" and (lemma(c) in lx.PLACE_NOUNS or lemma(c) in lx.BUILDING_WORDS) for c in t.children)
        for t in doc)
    # a land form the things are at ("on top of a hill", "above a snow covered mountain"), not one only shown
    # (nor one that counts: "a mountain of books")
    landscape = any(lemma(t) in lx.LANDSCAPE_WORDS and t.dep_ != "compound" and not (
        t.head.lower_ == "of" and lemma(t.head.head) not in lx.LANDSCAPE_PARTS) and not (
        t.i + 1 < len(doc) and doc[t.i + 1].lower_ == "of") for t in doc)
    outdoors = outdoors or landscape
    context = state.context
    if context is None and landscape:
        context = "rural field"  # open ground under the hill or the mountain, whatever the things on it
    if context is None and not outdoors and any(t.lower_ in lx.INDOOR_WORDS for t in doc):
        context = "indoor"
    covering = next((t.lower_ for t in doc if t.lower_ in lx.SETTING_ONLY_AS_PLACE and _covers_a_place(t)), None)
    if context is None and covering is not None:
        context = lx.CONTEXT_NOUNS[covering]  # "books on a grass covered hill": the hill is in a field
    if context is None:
        context = _setting_of_a_place(doc)  # "at the beach resort", "parked in a lot", "at a baseball game"
    if context is None:
        context = _setting_of_the_ground(doc, all_mentions)  # "a crab on the sand", "a bench by the curb"
    if not any(drawable(pictured, e.label) for e in state.entities) and context is None and not outdoors:
        # nothing to draw but the setting: the one its backdrop words show ("a bare stone wall": the room)
        context, outdoors = _setting_of_the_backdrop(doc, all_mentions)
    if not state.entities and context is None and not outdoors:
        raise SketchbotInputError(_nothing_to_draw(doc, all_mentions, not_drawn))  # not even a setting to draw
    return Description(
        text=doc.text,
        entities=tuple(state.entities),
        frames=tuple(_dedupe(frames)),
        context=context,
        sentences=tuple(_LETTER_STOP_BACK.sub(r"\1.", s.text.strip()) for s in sentences),
        counts=counts.choices(),
        not_drawn=tuple(not_drawn),
        facings=tuple(f for f in facings if f.agent in {e.id for e in state.entities}),
        outdoors=outdoors,
        weather=weather,
        backdrop=tuple(dict.fromkeys(doc[m.head].lower_ for m in all_mentions if m.kind == "backdrop")),
    )


def _setting_of_a_place(doc: Doc) -> str | None:
    """The setting of a place named with no setting of its own: a place noun (a resort, a village: not drawn)
    whose compound is a setting's noun (:data:`~app.language.lexicon.CONTEXT_NOUNS`: "a beach resort" is at the
    sea shore, not in a room), a word that is a setting only as the place a thing is in ("parked
    in a lot", not "a lot of cars": :data:`~app.language.lexicon.SETTING_AS_PLACE_IN`), the inside of a building that
    is a room ("in a shop": :data:`~app.language.lexicon.INDOOR_PLACES`), or a game one is at ("at a baseball
    game": its ground, :data:`~app.language.lexicon.GAME_SETTINGS`)."""
    for t in doc:
        word = lemma(t)
        if t.dep_ == "compound" and word in lx.CONTEXT_NOUNS and lemma(t.head) in lx.PLACE_NOUNS:
            return lx.CONTEXT_NOUNS[word]
        if word in lx.INDOOR_PLACES and t.dep_ == "pobj" and t.head.lower_ in ("in", "inside", "into", "within"):
            return "indoor"
        if word in lx.SETTING_AS_PLACE_IN and t.dep_ == "pobj" and t.head.lower_ in ("in", "into", "at", "across") \
                and not any(c.lower_ == "of" for c in t.children):
            return lx.SETTING_AS_PLACE_IN[word]
        if word in lx.GAME_EVENT_NOUNS and t.dep_ == "pobj" and t.head.lower_ in ("at", "during"):
            game = next((lemma(c) for c in t.children if c.dep_ in ("compound", "amod") and lemma(c) in
                         lx.GAME_SETTINGS), None)
            if game is not None:
                return lx.GAME_SETTINGS[game]
    return None


def _setting_of_the_ground(doc: Doc, mentions: Sequence[Mention]) -> str | None:
    """The one outdoor setting whose backdrop draws the ground a thing is at (:data:`~app.language.lexicon.
    BACKDROP_DRAWN_IN`: "on the sand", "in the surf" are the shore, "by the curb" the road); not where it is only
    what a thing holds ("a bucket of sand"), and not a wall or a floor, which an outdoor scene may have too."""
    for m in mentions:
        tok = doc[m.head]
        where = lx.BACKDROP_DRAWN_IN.get(tok.lower_)
        if m.kind == "backdrop" and where is not None and len(where) == 1 and "indoor" not in where and (
                tok.dep_ == "pobj" and tok.head.lower_ != "of"):
            return next(iter(where))
    return None


def _setting_of_the_backdrop(doc: Doc, mentions: Sequence[Mention]) -> tuple[str | None, bool]:
    """The setting (context, outdoors) the backdrop nouns named show, for a description with no object that can be
    drawn (:data:`~app.language.lexicon.SETTING_OF_BACKDROP`): the first that names a context ("nothing but sand":
    the sea shore), else out of doors when one is outside ("the sky"), else none ("the background")."""
    words = [w for m in mentions if m.kind == "backdrop"
             for w in dict.fromkeys((doc[m.head].lower_, lemma(doc[m.head]))) if w in lx.SETTING_OF_BACKDROP]
    context = next((c for w in words if (c := lx.SETTING_OF_BACKDROP[w]) is not None), None)
    return context, context is None and bool(words)


def _weather(doc: Doc) -> tuple[str | None, int | None]:
    """The weather the text names (:data:`~app.language.lexicon.WEATHER_WORDS`) and the token that names it: a word
    of the weather where it is the weather, not a word of a thing's name ("a snow globe", "snow suits")."""
    for t in doc:
        weather = lx.WEATHER_WORDS.get(t.lower_) or lx.WEATHER_WORDS.get(t.lemma_.lower())
        if weather is not None and t.dep_ != "compound":
            return weather, t.i
    return None, None


def _covers_a_place(tok: Token) -> bool:
    """Is the setting word at ``tok`` what a place is covered with ("a grass covered hill", "a grass-covered
    field"), written as a word of the adjective: the ground things stand on, as "on the grass" is (not "zebras
    eating grass")?"""
    return tok.dep_ in ("npadvmod", "compound", "amod") and tok.head.i > tok.i and tok.head.lower_ == "covered"


def _note_what_is_named(state: Discourse, mentions: Sequence[Mention]) -> None:
    """What the whole description names, before its mentions are resolved: a class word is drawn as members only
    when no member or narrower class is named anywhere in it, and its members fit the setting, which may be named
    after it ("animals in a field")."""
    state.named_labels = frozenset(m.label for m in mentions if m.kind == "object")
    state.named_classes = tuple(
        kinds for m in mentions if m.kind == "generic" and (kinds := lx.GENERIC_NOUNS.get(m.label)) is not None
    )
    places = [m.label for m in mentions if m.kind == "context"]
    state.setting = next((lx.CONTEXT_NOUNS[p] for p in places if p in lx.CONTEXT_NOUNS), None)
    state.room = next((p for p in places if p in lx.SETTING_OBJECTS), None)


def _draw_the_room(doc: Doc, mentions: Sequence[Mention], state: Discourse) -> None:
    """A description that names a room and no object in it that can be drawn ("The bathroom has been cleaned", "a
    kitchen with cords hanging", the library having no cord) gets the room's usual objects
    (:data:`~app.language.lexicon.SETTING_OBJECTS`), each with the room's word as its text, and the room word is
    reported with what it was drawn as; the objects without a picture stay, reported missing. A description with
    an object that can be drawn never gets any."""
    room = next((m for m in mentions if m.kind == "context" and m.label in lx.SETTING_OBJECTS), None)
    if room is None or _said_empty(doc[room.head]):
        return  # ("an empty kitchen", "the bedroom is bare": the room alone, its backdrop)
    objects = lx.SETTING_OBJECTS[room.label]
    for label in objects:
        state.new_entity(label, room.text, (), room.sentence)
    note_not_drawn(doc, room.head, lx.NotDrawnKind.SETTING_ONLY.format(objects=", ".join(objects)), room.sentence,
                   room.label)


#: Adjectives that say a room has nothing in it: drawn as the room's backdrop alone, not with its usual objects.
_EMPTY_WORDS = frozenset({"empty", "bare", "vacant", "unfurnished", "deserted"})


def _said_empty(head: Token) -> bool:
    """Whether the text says the room ``head`` names is empty: an adjective of it ("an empty kitchen") or what
    "be" says of it ("the bedroom is bare")."""
    if any(c.dep_ in ("amod", "conj") and c.lower_ in _EMPTY_WORDS for c in head.children):
        return True
    return head.dep_ == "nsubj" and any(c.dep_ == "acomp" and c.lower_ in _EMPTY_WORDS for c in head.head.children)


def _not_drawn(doc: Doc) -> list[NotDrawn]:
    """The words read but left out, each once (the first time it is left out, with that reason)."""
    seen: set[str] = set()
    out = []
    for word, why, sentence in not_drawn_words(doc):
        if word not in seen:
            seen.add(word)
            out.append(NotDrawn(word, why, sentence))
    return out


def _nothing_to_draw(doc: Doc, mentions: Sequence[Mention], not_drawn: Sequence[NotDrawn]) -> str:
    """Why a description gives no object, in its own words: the setting it names, the words left out and why."""
    found = []
    settings = list(dict.fromkeys(doc[m.head].lower_ for m in mentions if m.kind in ("context", "backdrop")))
    if settings:  # (a setting a backdrop draws is drawn alone: these name none, "the background", "darkness")
        found.append(f"{_quoted(settings)} {'names' if len(settings) == 1 else 'name'} no object and no setting "
                     "a backdrop draws")
    found.extend(f"{n.word!r} {n.why}" if n.why.startswith("names") else f"{n.word!r}: {n.why}" for n in not_drawn)
    why = f" ({'; '.join(found)})" if found else ""
    return (f"no drawable object found in {_preview(doc.text)!r}{why}: name at least one object, "
            "e.g. 'a dog sits in front of a sofa'")


def _quoted(words: Sequence[str]) -> str:
    return ", ".join(repr(w) for w in words)


def _dedupe(frames: Iterable[RelationFrame]) -> list[RelationFrame]:
    seen: set[tuple[str, str, tuple[str, ...]]] = set()
    out = []
    for f in frames:
        key = (f.agent, f.relation.value, f.themes)
        if key not in seen:
            seen.add(key)
            out.append(f)
    return out
