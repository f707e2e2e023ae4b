"""Spatial phrase -> :class:`~app.language.model.Relation`: the table that normalises English to the closed vocabulary.

Patterns are written over lower-case words: ``a|b`` is a choice, a trailing ``?`` makes a word optional and
``$POSS`` stands for a possessive pronoun that is itself the theme ("to its left" = left of it). The matcher
takes the longest pattern at each word, left to right, without overlaps. An ``inverse`` phrase names the
relation of the theme to the agent ("a house surrounded by trees": the trees are around the house).

The geometric meaning of each relation is documented on :class:`~app.language.model.Relation`; a phrasing is
mapped to the relation whose geometry it describes:

=================================================================  ==============
phrasing                                                           relation
=================================================================  ==============
in front of, in the front of, at the front of, ahead of            in_front_of
behind, in back of, at the back of, at the rear of, beyond         behind
(to/at/on) the left(-hand) (side) of, left of/to, to its left      left_of
(to/at/on) the right(-hand) (side) of, right of/to, to its right   right_of
on, on top of, atop, upon, onto, resting on                        on
above, over, up above                                              above
below, lower than                                                  below
under, underneath, beneath, under neath                            under
next to, beside, by, alongside, at/on/by the side of, adjacent to  next_to
on either side of, at the foot of, at (not "looking at")           next_to
near, close to, nearby, across from, opposite, among               near
in, inside, inside of, within, into, in the middle of, out of      in
filled with, full of, stuffed with (inverse)                       in
around, surrounding, round; surrounded by (inverse)                around
between, in between                                                between
hangs / hanging / dangling / suspended / swinging from, hanging off   hanging_from
=================================================================  ==============
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from itertools import product

from app.language.model import Relation

POSS_SLOT = "$POSS"
POSSESSIVES: frozenset[str] = frozenset({"its", "his", "her", "their"})

_SIDE = "(to|at|on|towards|toward|by)? the? {d} (-)? (hand)? (side)? of"  # ("left-hand": three tokens)
#: "further left than", "more to the right than": a comparison of places is the relation itself
_FURTHER = "(further|farther|more) to? the? {d} than"

#: (pattern, relation, inverse)
PHRASES: tuple[tuple[str, Relation, bool], ...] = (
    ("in front of", Relation.IN_FRONT_OF, False),
    ("in the front of", Relation.IN_FRONT_OF, False),
    ("at the front of", Relation.IN_FRONT_OF, False),
    ("infront of", Relation.IN_FRONT_OF, False),
    ("in front", Relation.IN_FRONT_OF, False),  # "of" left out: "a cat in front a chair" (not "in" the chair)
    ("ahead of", Relation.IN_FRONT_OF, False),
    ("in $POSS front", Relation.IN_FRONT_OF, False),
    ("behind", Relation.BEHIND, False),
    ("behind of", Relation.BEHIND, False),
    ("in back of", Relation.BEHIND, False),
    ("at the back of", Relation.BEHIND, False),
    ("at the rear of", Relation.BEHIND, False),
    ("to the rear of", Relation.BEHIND, False),
    ("beyond", Relation.BEHIND, False),
    (_SIDE.format(d="left"), Relation.LEFT_OF, False),
    ("(to|at|on) $POSS left (hand)? (side)?", Relation.LEFT_OF, False),
    ("leftward of", Relation.LEFT_OF, False),
    ("left to", Relation.LEFT_OF, False),  # "the cup is left to the plate"
    (_FURTHER.format(d="left"), Relation.LEFT_OF, False),
    (_SIDE.format(d="right"), Relation.RIGHT_OF, False),
    ("(to|at|on) $POSS right (hand)? (side)?", Relation.RIGHT_OF, False),
    ("rightward of", Relation.RIGHT_OF, False),
    ("right to", Relation.RIGHT_OF, False),
    (_FURTHER.format(d="right"), Relation.RIGHT_OF, False),
    ("on", Relation.ON, False),
    ("on top of", Relation.ON, False),
    ("on top", Relation.ON, False),  # "a car with luggage on top": on it (not "on" the word "top")
    ("on the top of", Relation.ON, False),
    ("at the top of", Relation.ON, False),
    ("on the surface of", Relation.ON, False),
    ("on to", Relation.ON, False),
    ("onto", Relation.ON, False),
    ("atop", Relation.ON, False),
    ("atop of", Relation.ON, False),
    ("upon", Relation.ON, False),
    ("on $POSS top", Relation.ON, False),
    ("above", Relation.ABOVE, False),
    ("over", Relation.ABOVE, False),
    ("up above", Relation.ABOVE, False),
    ("high above", Relation.ABOVE, False),
    ("higher than", Relation.ABOVE, False),
    ("below", Relation.BELOW, False),
    ("lower than", Relation.BELOW, False),
    ("at the bottom of", Relation.BELOW, False),
    ("under", Relation.UNDER, False),
    ("under neath", Relation.UNDER, False),
    ("underneath", Relation.UNDER, False),
    ("underneath of", Relation.UNDER, False),
    ("beneath", Relation.UNDER, False),
    ("beneath of", Relation.UNDER, False),
    ("next to", Relation.NEXT_TO, False),
    ("next", Relation.NEXT_TO, False),
    ("beside", Relation.NEXT_TO, False),
    ("besides", Relation.NEXT_TO, False),
    ("by", Relation.NEXT_TO, False),
    ("alongside", Relation.NEXT_TO, False),
    ("alongside of", Relation.NEXT_TO, False),
    ("along side", Relation.NEXT_TO, False),
    ("along side of", Relation.NEXT_TO, False),
    ("(at|on|by|to) the side of", Relation.NEXT_TO, False),
    ("(at|on|by|to) $POSS side", Relation.NEXT_TO, False),
    ("adjacent to", Relation.NEXT_TO, False),
    ("side by side with", Relation.NEXT_TO, False),
    ("(racing|race|races|raced|competing|compete|competes) (with|against)", Relation.NEXT_TO, False),
    ("side by side", Relation.NEXT_TO, False),
    # eating from a thing or gripping it is being at it, not on top of it: "a goat feeding on a carrot", "a boy
    # holding on to a pole" (the preposition belongs to the verb)
    ("(feed|feeds|feeding|fed|munch|munches|munching|munched|nibble|nibbles|nibbling|nibbled|chew|chews|chewing"
     "|chewed|gnaw|gnaws|gnawing|gnawed|snack|snacks|snacking|snacked) on", Relation.NEXT_TO, False),
    # ("hangs on a post" without "to" is on it: a sign mounted there); "holding onto" is the same grip, spelt as one
    ("(hold|holds|holding|held|hang|hangs|hanging|hung|cling|clings|clinging|clung) on to", Relation.NEXT_TO, False),
    ("(hold|holds|holding|held|hang|hangs|hanging|hung|cling|clings|clinging|clung) onto", Relation.NEXT_TO, False),
    # standing or bent over a thing is being at it, above only as the body leans ("a man standing over hydrants",
    # "a woman leaning over a pan"): beside it, not off the ground over it ("jumping over", "flying over" stay above)
    ("(stand|stands|standing|stood|lean|leans|leaning|leaned|leant|bend|bends|bending|bent|hunch|hunches|hunching"
     "|hunched|stoop|stoops|stooping|stooped|crouch|crouches|crouching|crouched|tower|towers|towering|towered) over",
     Relation.NEXT_TO, False),
    ("against", Relation.NEXT_TO, False),
    ("at the foot of", Relation.NEXT_TO, False),
    ("at", Relation.NEXT_TO, False),  # "a girl at a table", "a man at the sink" (not "looking at": frames.py)
    # "a dog and a cat on either side of a hydrant": beside it, one each side (not on it)
    ("(on|at) (either|each|both|opposite) (side|sides) of", Relation.NEXT_TO, False),
    ("near", Relation.NEAR, False),
    ("near to", Relation.NEAR, False),
    ("nearby", Relation.NEAR, False),
    ("close to", Relation.NEAR, False),
    ("closer to", Relation.NEAR, False),
    ("close by", Relation.NEAR, False),
    ("not far from", Relation.NEAR, False),
    ("in the vicinity of", Relation.NEAR, False),
    ("across from", Relation.NEAR, False),
    ("opposite", Relation.NEAR, False),
    ("opposite to", Relation.NEAR, False),
    ("opposite of", Relation.NEAR, False),
    ("among", Relation.NEAR, False),
    ("past", Relation.NEAR, False),  # "a boat sailing past a lighthouse": going by it
    ("amongst", Relation.NEAR, False),
    ("in the shade of", Relation.NEAR, False),  # not "in" what casts the shade
    ("in", Relation.IN, False),
    ("inside", Relation.IN, False),
    ("inside of", Relation.IN, False),
    ("within", Relation.IN, False),
    ("into", Relation.IN, False),
    # "a dog looking out of a car window", "a tree growing out of a rock", "a cat peeking out of a bag": partly in
    # it (what is eaten "out of" a bowl, or made "out of" a thing, is not: app.language.frames)
    ("out of", Relation.IN, False),
    ("in the (middle|center|centre) of", Relation.IN, False),
    ("around", Relation.AROUND, False),
    ("round", Relation.AROUND, False),
    ("surrounding", Relation.AROUND, False),
    ("encircling", Relation.AROUND, False),
    ("surrounded by", Relation.AROUND, True),
    ("encircled by", Relation.AROUND, True),
    ("topped with", Relation.ON, True),
    ("topped by", Relation.ON, True),
    ("filled with", Relation.IN, True),
    ("(full|stuffed|packed|crammed) (of|with)", Relation.IN, True),  # "a fridge full of teddy bears"
    # the verb is part of the phrase: "from" alone says no place ("a man from the city")
    ("(hang|hangs|hanging|hung|dangle|dangles|dangling|suspended|swing|swings|swinging) (down)? from",
     Relation.HANGING_FROM, False),
    ("(hang|hangs|hanging|hung|dangle|dangles|dangling|suspended) (down)? (off|under|beneath|below)",
     Relation.HANGING_FROM, False),
    ("between", Relation.BETWEEN, False),
    ("in between", Relation.BETWEEN, False),
    ("inbetween", Relation.BETWEEN, False),
)

#: Verbs whose object is the theme of a relation without a preposition ("a boy riding a horse").
#: Verbs of using a thing, which is at hand: "a bear reading a book", "a dog eating a sandwich" (one at a time).
AT_HAND_VERBS: frozenset[str] = frozenset(
    {"read", "eat", "use", "play", "brush", "wash", "push", "pull", "kick", "lick", "chew", "bite",
     "drink", "sip", "swing", "wave", "text"})  # "a woman sipping a beer", "a boy waving a flag": in the hand

VERB_RELATIONS: dict[str, Relation] = {
    "ride": Relation.ON,
    "straddle": Relation.ON,
    "mount": Relation.ON,
    "surround": Relation.AROUND,
    "encircle": Relation.AROUND,
    "overlook": Relation.ABOVE,
    "contain": Relation.AROUND,
    "drive": Relation.IN,  # "a teddy bear driving a bus": at the wheel, inside it
    # and who works a boat is in it: "a man rowing a canoe", "two men sailing a boat" (they had stood beside it)
    **dict.fromkeys(("row", "paddle", "sail", "pilot"), Relation.IN),
    # being with a thing to do it: "a woman walking her dog", "a girl petting a horse" are beside it
    **dict.fromkeys(("walk", "lead", "pet", "feed", "hug", "cuddle", "groom"), Relation.NEXT_TO),
    # ... or using it: "a bear reading a book", "a dog eating a sandwich", "a horse pulling a cart"
    **dict.fromkeys(AT_HAND_VERBS, Relation.NEXT_TO),
}

#: Verbs whose "at" names what they are aimed at, not where the agent is: "a dog barking at a cat".
AT_AIMED_VERBS: frozenset[str] = frozenset({
    "look", "stare", "gaze", "glance", "peer", "smile", "grin", "point", "aim", "throw", "toss", "bark", "wave",
    "yell", "shout", "laugh", "growl", "hiss", "swing", "shoot", "jump", "leap", "lunge", "snap", "sniff", "glare",
    "kick", "hit", "pitch", "serve", "hurl", "fire", "splash", "spray",
})

#: Verbs of holding: the held thing is drawn at the holder's hand ("a man holds an umbrella"), beside the holder
#: (next_to, in contact) or, for things held up overhead (:data:`HELD_OVERHEAD`), above it.
HOLD_VERBS: frozenset[str] = frozenset({"hold", "carry", "grip", "clutch", "grasp", "wield", "clasp", "cradle"})
HELD_OVERHEAD: frozenset[str] = frozenset({"umbrella", "parasol", "kite", "balloon", "torch", "flag", "sign"})
#: People a grown person may carry with something else ("a woman carries a bag and a baby"); any other person
#: joined to a held thing is beside the holder ("a man holding a surfboard and a woman").
CARRIED_PEOPLE: frozenset[str] = frozenset({"child", "baby", "kid", "boy", "girl", "son", "daughter"})

def is_holding(verb: str | None) -> bool:
    """Whether a frame's verb (as written: "holds", "carrying", "held") is one of :data:`HOLD_VERBS`."""
    if not verb:
        return False
    v = verb.lower()
    stems = {v, v[:-1], v[:-2], v[:-3], v[:-4], v[:-3] + "y", "hold" if v == "held" else v}
    return bool(stems & HOLD_VERBS)


#: The reading of one relation word heard alone in an edit ("move it left").
DIRECTION_WORDS: dict[str, Relation] = {
    "left": Relation.LEFT_OF,
    "right": Relation.RIGHT_OF,
    "up": Relation.ABOVE,
    "down": Relation.BELOW,
}


@dataclass(frozen=True)
class PhraseMatch:
    """A relation phrase found in a token sequence: tokens ``[start, end)``."""

    start: int
    end: int
    relation: Relation
    inverse: bool
    poss: int | None = None  # token index of the possessive pronoun that is the theme


def _expand(pattern: str) -> list[tuple[str, ...]]:
    slots: list[list[str | None]] = []
    for word in pattern.split():
        optional = word.endswith("?")
        word = word.rstrip("?").strip("()")
        choices: list[str | None] = list(word.split("|"))
        if optional:
            choices.append(None)
        slots.append(choices)
    out = []
    for combo in product(*slots):
        words = tuple(w for w in combo if w is not None)
        if words:
            out.append(words)
    return out


def _build_table() -> dict[tuple[str, ...], tuple[Relation, bool]]:
    table: dict[tuple[str, ...], tuple[Relation, bool]] = {}
    for pattern, relation, inverse in PHRASES:
        for words in _expand(pattern):
            table.setdefault(words, (relation, inverse))
    return table


PHRASE_TABLE: dict[tuple[str, ...], tuple[Relation, bool]] = _build_table()
_MAX_LEN = max(len(k) for k in PHRASE_TABLE)
_FIRST_WORDS = frozenset(k[0] for k in PHRASE_TABLE) | {POSS_SLOT}


def match_phrases(words: list[str]) -> list[PhraseMatch]:
    """All relation phrases in a list of lower-case words, longest match first, left to right.

    >>> [(m.start, m.end, m.relation.value) for m in match_phrases("a cat to the left of a dog".split())]
    [(2, 6, 'left_of')]
    """
    out: list[PhraseMatch] = []
    i = 0
    n = len(words)
    while i < n:
        if words[i] not in _FIRST_WORDS:
            i += 1
            continue
        best: PhraseMatch | None = None
        for length in range(min(_MAX_LEN, n - i), 0, -1):
            window = words[i : i + length]
            poss = None
            key = list(window)
            for j, w in enumerate(window):
                if w in POSSESSIVES and j > 0:
                    key[j] = POSS_SLOT
                    poss = i + j
            hit = PHRASE_TABLE.get(tuple(key))
            if hit is None and poss is not None:
                hit = PHRASE_TABLE.get(tuple(window))
                poss = None
            if hit is not None:
                best = PhraseMatch(i, i + length, hit[0], hit[1], poss)
                break
        if best is None:
            i += 1
        else:
            out.append(best)
            i = best.end
    return out


def phrase_for(relation: Relation) -> str:
    """The plain English phrase for a relation, for messages ("left_of" -> "to the left of")."""
    return {
        Relation.LEFT_OF: "to the left of",
        Relation.RIGHT_OF: "to the right of",
        Relation.IN_FRONT_OF: "in front of",
        Relation.NEXT_TO: "next to",
    }.get(relation, relation.value.replace("_", " "))


#: The words of the relation phrases of two words or more, of four letters or more: the ones a slip of the keyboard
#: is repaired to inside such a phrase ("net to" -> "next to", "in font of" -> "in front of"). Short words ("in",
#: "of", "to") are never repaired: one slip makes another of them.
_PHRASE_WORDS: frozenset[str] = frozenset(
    w for k in PHRASE_TABLE if len(k) >= 2 for w in k if len(w) >= 4 and w.isalpha())
_ALL_PHRASE_WORDS: frozenset[str] = frozenset(w for k in PHRASE_TABLE for w in k)
_MULTI_WORD_PHRASES: frozenset[tuple[str, ...]] = frozenset(
    k for k in PHRASE_TABLE if len(k) >= 2 and POSS_SLOT not in k)


#: Each phrase word with one letter left out -> the phrase words it comes from (a word typed a letter short).
_SHORT_BY_ONE: dict[str, frozenset[str]] = {}
for _w in _PHRASE_WORDS:
    for _i in range(len(_w)):
        _SHORT_BY_ONE[_w[:_i] + _w[_i + 1 :]] = _SHORT_BY_ONE.get(_w[:_i] + _w[_i + 1 :], frozenset()) | {_w}


def _slips_of(word: str) -> set[str]:
    """Phrase words one slip from ``word``: a letter too few or too many, or two neighbours swapped."""
    out = set(_SHORT_BY_ONE.get(word, ()))
    out.update(w for i in range(len(word)) if (w := word[:i] + word[i + 1 :]) in _PHRASE_WORDS)
    out.update(w for i in range(len(word) - 1)
               if (w := word[:i] + word[i + 1] + word[i] + word[i + 2 :]) != word and w in _PHRASE_WORDS)
    return out


_WORD = re.compile(r"[A-Za-z]+")
_DETERMINERS = frozenset({"a", "an", "the", "this", "that", "these", "those", "my", "his", "her", "its", "our",
                          "their", "your", "some", "one", "two", "three"})


def repair_phrase_slips(text: str) -> str:
    """ "a cup net to a laptop", "a dog in font of a sofa": one word of a relation phrase of two words or more
    mistyped by one letter (too few, too many, two swapped) is read as the phrase, conservatively: only when the
    other words of the phrase stand as written around it, the mistyped word (three letters or more) is no word of
    any relation phrase itself, and exactly one phrase fits. The description keeps the text as written."""
    spans = [(m.start(), m.end(), m.group(0).lower()) for m in _WORD.finditer(text)]
    words = [w for _, _, w in spans]
    fixes: dict[int, str] = {}
    exact = match_phrases(words)  # ("a net to the left of a man": a net, and "to the left of" as written)
    for i, w in enumerate(words):
        if len(w) < 3 or w in _ALL_PHRASE_WORDS or (i > 0 and words[i - 1] in _DETERMINERS):
            continue  # (a word after "a" / "the" / "his" is a noun: "a dog at the net to his left")
        slips = _slips_of(w)
        if not slips:
            continue
        fits: set[str] = set()
        for phrase in _MULTI_WORD_PHRASES:
            for j, pw in enumerate(phrase):
                if pw not in slips:
                    continue
                start = i - j
                if start < 0 or start + len(phrase) >= len(words):  # (a phrase ends before its theme)
                    continue
                window = words[start : start + len(phrase)]
                end = start + len(phrase)
                # (a phrase as written that runs out of the window is what was meant, not the repair)
                overlaps = any(m.start < end and start < m.end and not start <= m.start < m.end <= end
                               for m in exact)
                if not overlaps and all(window[k] == phrase[k] for k in range(len(phrase)) if k != j):
                    fits.add(pw)
        if len(fits) == 1:
            fixes[i] = fits.pop()
    if not fixes:
        return text
    out, last = [], 0
    for i, fixed in sorted(fixes.items()):
        a, b, _ = spans[i]
        out.append(text[last:a])
        out.append(fixed.capitalize() if text[a].isupper() else fixed)
        last = b
    out.append(text[last:])
    return "".join(out)
