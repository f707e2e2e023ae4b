"""Counts: how many of each object a description draws, solved over the whole description.

A description says counts in many ways: numbers in words and digits ("4 dogs", "twelve", "two hundred"),
quantity words ("a few", "several", "a dozen", "a pair of", "both"), bounds ("at least three", "no more than
two", "fewer than four", "two or three"), zero ("no cats", "without chairs"), distribution ("three bowls, each
with an orange", "apples and pears, four of each") and comparisons ("twice / half / three times as many", "as
many X as Y", "more / fewer X than Y", "two more X than Y", "the number of X is less than that of Y", "X
outnumber Y", "the same number of X and Y"), also across sentences ("... than that of dogs; there are two dogs").

The model runs after the mentions of every sentence are found and before they become entities:

1. **Groups.** Each counted object mention opens a group (one count variable) or joins an earlier group of its
   label: a definite mention ("the dogs"), a comparison's mention of an object already counted ("two dogs and
   more cats than dogs"), and a later count of an object whose count so far only a comparison gave ("more cats
   than dogs; there are two dogs") name the same things.
2. **Readings.** A mention's quantity words give its group a hard range ("three" [3, 3], "at least three"
   [3, cap], "no" [0, 0]), a preferred count ("a few" 3, a plural without a number 2) and a soft range ("a few"
   2-4; a plural is at least 2).
3. **Constraints.** A comparison is ``sum(left) op factor * sum(right) + diff`` over groups, ``op`` one of
   = > < >= <=: "twice as many" is = with factor 2, "two more" = with diff 2, "more" is >.
4. **Solve.** Per connected set of groups a small branch-and-bound search over the counts 0..cap picks the
   counts that satisfy every constraint and stray least from the preferred counts (ties: the smaller total,
   then the smaller counts in order of mention), so the result is deterministic. The object a comparison is
   about ("more cats" in "more cats than dogs") has no preferred count of its own: the comparison sets it, as
   small as it allows (dogs 2, cats 3). A comparison that cannot hold with the rest (a stated count contradicts
   it, or the cap cuts it) is weakened, the last said first: "twice as many" to "more", "more" to "at least as
   many", then dropped; the record says so.

The cap is :data:`~app.language.lexicon.MAX_COUNT` (12) per group: "1000 birds" draws 12 birds, and the
group's :class:`~app.language.model.CountChoice` is marked capped (the pipeline warns of it). Every group's
choice is recorded: its count, its entities and how the count was chosen.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

from app.language import lexicon as lx
from app.language.in_hand import WITH_HELD
from app.language.mentions import Mention, counts_a_modifier, lemma
from app.language.model import CountChoice
from app.language.nlp import Doc, Span, Token
from app.language.relations import HELD_OVERHEAD, HOLD_VERBS
from app.language.text import read_digits

#: The most of one object (one group) a description draws; larger counts are capped and the record says so.
CAP = lx.MAX_COUNT
#: A plural with no count draws this many.
PLURAL_DEFAULT = 2
#: Search nodes per connected set of groups before the best counts found so far are taken (a description with
#: dozens of chained comparisons; ordinary ones need a few hundred).
_NODE_BUDGET = 200_000

# ------------------------------------------------------------------------------------------- number words

_VAGUE_NUMBER_WORDS = frozenset({"both", "several", "some", "many", "multiple", "various"})
_NUMBER_WORDS = {w: n for w, n in lx.NUMBER_WORDS.items() if w not in _VAGUE_NUMBER_WORDS} | {"zero": 0}
_SCALES = {"hundred": 100, "thousand": 1000, "million": 10**6, "billion": 10**9}
_FACTOR_WORDS = {"twice": Fraction(2), "double": Fraction(2), "thrice": Fraction(3), "triple": Fraction(3),
                 "quadruple": Fraction(4), "half": Fraction(1, 2)}


def _number_word(w: str) -> int | None:
    if w in _NUMBER_WORDS:
        return _NUMBER_WORDS[w]
    return read_digits(w)


def normalise_numbers(words: Sequence[str]) -> list[str]:
    """Words with each number expression as one ``#<n>`` token: "two hundred" -> #200, "twenty - one" -> #21,
    "a dozen" -> #12, "half a dozen" -> #6, "three dozen" -> #36, "1,000" -> #1000."""
    out: list[str] = []
    i = 0
    while i < len(words):
        w = words[i]
        if w == "half" and words[i + 1 : i + 3] == ["a", "dozen"]:
            out.append("#6")
            i += 3
            continue
        if w in ("a", "an") and i + 1 < len(words) and (words[i + 1] in _SCALES or words[i + 1] == "dozen"):
            w, words = "one", [*words[:i], "one", *words[i + 1 :]]
        value, j = _read_number(words, i)
        if value is None:
            out.append(w)
            i += 1
            continue
        if j < len(words) and words[j] == "dozen":
            value, j = value * 12, j + 1
        out.append(f"#{value}")
        i = j
    return out


def _read_number(words: Sequence[str], i: int) -> tuple[int | None, int]:
    """The number written from ``words[i]`` on and the index after it (None when none starts there)."""
    total, current, j, seen = 0, 0, i, False
    while j < len(words):
        w = words[j]
        n = _number_word(w)
        if n is not None and (
            not seen
            or (current and current % 100 == 0 and n < 100)  # "two hundred (and) five"
            or (current % 100 >= 20 and current % 10 == 0 and 0 < n < 10)  # "twenty one"
            or (total and not current)  # "a thousand two"
        ):
            current += n
            seen, j = True, j + 1
            continue
        if seen and w in _SCALES:
            current = max(current, 1) * _SCALES[w]
            if _SCALES[w] >= 1000:
                total, current = total + current, 0
            j += 1
            continue
        if seen and w == "-" and j + 1 < len(words) and _number_word(words[j + 1]) is not None:
            j += 1  # "twenty - one"
            continue
        if seen and w == "and" and current >= 100 and j + 1 < len(words) and words[j + 1] in _NUMBER_WORDS:
            j += 1  # "a hundred and twenty"
            continue
        if w == "dozen" and not seen:
            return 12, j + 1
        break
    return (total + current, j) if seen else (None, i)


# ---------------------------------------------------------------------------------------- the count model


@dataclass
class Reading:
    """What a mention's words say of its count: a hard range, a preferred count (None: the comparisons decide),
    a soft range, the number stated as written (before the cap), and how it was read."""

    lo: int = 1
    hi: int = CAP
    pref: int | None = 1
    soft_lo: int = 1
    soft_hi: int = CAP
    stated: int | None = None
    how: str = "one"
    capped: bool = False

    @classmethod
    def exact(cls, n: int, how: str) -> Reading:
        c = min(n, CAP)
        return cls(c, c, c, c, c, stated=n, how=how, capped=n > CAP)

    @classmethod
    def written(cls, n: int) -> Reading:
        """A number the text states ("three", "12", "1000000")."""
        return cls.exact(n, f"{n if n < 10**15 else 'a huge number'} as written")

    @classmethod
    def span(cls, lo: int, hi: int, pref: int, how: str, *, soft: bool = False) -> Reading:
        """``lo``-``hi``, hard or (``soft``) only preferred; counts past the cap are capped."""
        capped = lo > CAP
        lo, hi = min(lo, CAP), min(hi, CAP)
        pref = max(lo, min(pref, hi))
        if soft:  # any count from one up may be drawn, if a comparison wants it
            return cls(min(1, lo), CAP, pref, lo, hi, how=how, capped=capped)
        return cls(lo, hi, pref, lo, hi, how=how, capped=capped)


@dataclass
class Comparative:
    """A comparison word on a mention ("twice as many", "two more", "fewer"): this mention's count ``op``
    ``factor`` x the other's + ``diff``."""

    op: str
    factor: Fraction = Fraction(1)
    diff: int = 0
    words: str = ""


@dataclass
class Group:
    """One count variable: the mentions that name the same things, the first of which makes the entities."""

    index: int
    label: str
    mentions: list[Mention]
    reading: Reading
    constrained: bool = False
    fixed: bool = False  # coordinated colours ("the grey and yellow parts"): one entity per colour, as written
    value: int = 0
    notes: list[str] = field(default_factory=list)
    pinned: set[int] = field(default_factory=set)  # id() of the later mentions that state the count
    said_by: Mention | None = None  # the mention whose words gave the reading, when not the first


@dataclass
class Constraint:
    """``sum(left) op factor * sum(right) + diff`` over group indices; ``said`` is the words that say it."""

    left: tuple[int, ...]
    op: str
    right: tuple[int, ...]
    factor: Fraction = Fraction(1)
    diff: int = 0
    said: str = ""
    order: int = 0

    def holds(self, values: dict[int, int]) -> bool:
        a = sum(values[g] for g in self.left)
        b = self.factor * sum(values[g] for g in self.right) + self.diff
        return {"=": a == b, ">": a > b, "<": a < b, ">=": a >= b, "<=": a <= b}[self.op]

    def weakened(self) -> Constraint | None:
        """The next weaker form ("twice as many" -> "more" -> "at least as many" -> nothing)."""
        if self.op == "=" and (self.factor != 1 or self.diff != 0):
            grows = self.factor > 1 or (self.factor == 1 and self.diff > 0)
            return Constraint(self.left, ">" if grows else "<", self.right, said=self.said, order=self.order)
        if self.op in (">", "<") and (self.factor != 1 or self.diff != 0):
            return Constraint(self.left, self.op, self.right, said=self.said, order=self.order)
        if self.op in (">", "<"):
            return Constraint(self.left, self.op + "=", self.right, said=self.said, order=self.order)
        return None

    def describe(self) -> str:
        words = {"=": "as many as", ">": "more than", "<": "fewer than", ">=": "at least as many as",
                 "<=": "at most as many as"}
        if self.op == "=" and self.factor != 1:
            return "half as many as" if self.factor == Fraction(1, 2) else f"{self.factor} times as many as"
        if self.op == "=" and self.diff:
            return f"{abs(self.diff)} {'more' if self.diff > 0 else 'fewer'} than"
        return words[self.op]


# ----------------------------------------------------------------------------------------- reading words

def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


#: Words that may stand between a count and its noun, or before a count ("at least", "twice as many").
_QUANT_WORDS = _words(
    "a an the no not any some several many few fewer less more most least as so twice thrice times half double "
    "triple quadruple at exactly only just about approximately roughly nearly almost up to than same equal similar "
    "number numbers amount of each every both all couple pair dozen dozens handful lot lots plenty loads tons "
    "numerous multiple various countless innumerable hundreds thousands millions scores or and between single "
    "lone another other extra additional maximum minimum max min precisely zero none without these those "
    "per"
) | frozenset(_SCALES) | frozenset(lx.GROUP_NOUNS)

_PATTERNS: list[tuple[re.Pattern[str], Callable[[re.Match[str], Mention], Reading | Comparative | None]]] = []


def _pattern(regex: str) -> Callable[[Callable[[re.Match[str], Mention], Reading | Comparative | None]],
                                      Callable[[re.Match[str], Mention], Reading | Comparative | None]]:
    """Register a reading of the words before a noun (``regex`` matches their end; first match wins)."""
    def register(fn: Callable[[re.Match[str], Mention], Reading | Comparative | None]
                 ) -> Callable[[re.Match[str], Mention], Reading | Comparative | None]:
        _PATTERNS.append((re.compile(r"(?:^| )" + regex + "$"), fn))
        return fn
    return register


_N = r"#(\d+)"


@_pattern(r"(?:at least|no fewer than|no less than|not fewer than|not less than|a minimum of|minimum of|"
          rf"minimum|min) {_N}")
def _at_least(m: re.Match[str], _: Mention) -> Reading:
    n = int(m[1])
    return Reading.span(max(n, 0), CAP, n, f"at least {n}")


@_pattern(rf"{_N} or (?:more|over)")
def _or_more(m: re.Match[str], _: Mention) -> Reading:
    return _at_least(m, _)


@_pattern(rf"(?:at most|no more than|not more than|up to|a maximum of|maximum of|maximum|max|as many as) {_N}")
def _at_most(m: re.Match[str], _: Mention) -> Reading:
    n = int(m[1])
    return Reading.span(min(1, n), n, n, f"at most {n}")


@_pattern(rf"{_N} or (?:fewer|less)")
def _or_fewer(m: re.Match[str], _: Mention) -> Reading:
    return _at_most(m, _)


@_pattern(rf"more than {_N}")
def _more_than(m: re.Match[str], _: Mention) -> Reading:
    n = int(m[1])
    return Reading.span(n + 1, CAP, n + 1, f"more than {n}")


@_pattern(rf"(?:fewer|less) than {_N}")
def _fewer_than(m: re.Match[str], _: Mention) -> Reading:
    n = int(m[1])
    return Reading.span(min(1, n - 1), max(n - 1, 0), n - 1, f"fewer than {n}")


@_pattern(rf"(?:between )?{_N} (?:and|to|or) {_N}")
def _between(m: re.Match[str], _: Mention) -> Reading:
    lo, hi = sorted((int(m[1]), int(m[2])))
    return Reading.span(lo, hi, lo, f"{lo} to {hi}")


@_pattern(rf"(?:about|approximately|roughly|nearly|almost|some) {_N}")
def _about(m: re.Match[str], _: Mention) -> Reading:
    n = int(m[1])
    return Reading.span(max(1, n - 1), n + 1, n, f"about {n}", soft=True)


@_pattern(rf"(?:(?:exactly|only|just|precisely) )?{_N} (?:times )?(?:more|fewer|less)")
def _n_more(m: re.Match[str], _: Mention) -> Comparative | None:
    words = m[0].split()
    n = int(m[1])
    if "times" in words:  # "three times more cats than dogs": three times as many
        return Comparative("=", Fraction(n), words=m[0].strip())
    return Comparative("=", diff=n if words[-1] == "more" else -n, words=m[0].strip())


@_pattern(rf"(?:(?:exactly|only|just|precisely|all|the|these|those|each of the|all of the|of the) )?{_N}"
          r"(?: of(?: the| these| those)?)?")
def _stated(m: re.Match[str], mention: Mention) -> Reading:
    n = int(m[1])
    if n == 0:
        return Reading.exact(0, "none")
    return Reading.written(n)


@_pattern(r"(?:no|not any|not a single|not one|none of the|zero|without|without any|without a|without an)")
def _none(m: re.Match[str], _: Mention) -> Reading:
    return Reading.exact(0, "none")


@_pattern(rf"(?:(?:exactly|just|only) )?(?:{_N} times|twice|thrice|double|triple|quadruple|half) "
          r"(?:as many|the number of|the amount of)")
def _times_as_many(m: re.Match[str], _: Mention) -> Comparative:
    word = next((w for w in m[0].split() if w in _FACTOR_WORDS), "")
    factor = Fraction(int(m[1])) if m[1] is not None else _FACTOR_WORDS[word]
    return Comparative("=", factor, words=m[0].strip())


#: Comparison words before a noun that compare its count with another's and carry no number of their own, as
#: (words, operator): "as many", "more", "no fewer" ... (in order: the first that matches wins).
_COMPARATIVES: tuple[tuple[str, str], ...] = (
    (r"(?:at least|no fewer than|no less than) as many", ">="),
    (r"(?:at most|no more than) as many", "<="),
    (r"not (?:as|so|quite as) many", "<"),
    (r"(?:(?:exactly|just) )?(?:as many|(?:(?:the|an|a) )?(?:same|equal|similar) (?:number|numbers|amount) of)", "="),
    (r"no (?:more)", "<="),
    (r"no (?:fewer|less)", ">="),
    (r"(?:many|far|much|a lot|a few|several|some|even|slightly|a bit|a little)? ?more", ">"),
    (r"(?:many|far|much|a lot|a few|several|even|slightly|a bit|a little)? ?(?:fewer|less)", "<"),
)


def _comparative(op: str) -> Callable[[re.Match[str], Mention], Comparative]:
    def read(m: re.Match[str], _: Mention) -> Comparative:
        return Comparative(op, words=m[0].strip())
    return read


for _words, _op in _COMPARATIVES:
    _pattern(_words)(_comparative(_op))


@_pattern(r"(?:a )?few")
def _few(m: re.Match[str], _: Mention) -> Reading:
    return Reading.span(2, 4, 3, "a few (2-4)", soft=True)


@_pattern(r"(?:a )?couple(?: of)?")
def _couple(m: re.Match[str], _: Mention) -> Reading:
    return Reading.exact(2, "a couple")


@_pattern(r"(?:a )?pair of")
def _pair(m: re.Match[str], mention: Mention) -> Reading:
    if mention.explicit_count and mention.count == 1:
        return Reading.exact(1, "a pair of a thing that is one ('a pair of scissors')")
    if mention.explicit_count and mention.count is not None and mention.count > 2:
        if mention.count % 2 == 0 and lx.PLURALS.get(mention.label) != mention.label:
            # (the mention counts the things of every pair: "three pairs of shoes" are six shoes)
            return Reading.exact(mention.count, f"{mention.count // 2} pairs, two in each")
        # (the mention counts the pairs of a thing that is one: "three pairs of skis" are three)
        return Reading.exact(mention.count, "pairs of a thing that is one ('three pairs of skis')")
    return Reading.exact(2, "a pair")


@_pattern(r"(?:both|both of the|both the|both of these|both these)")
def _both(m: re.Match[str], mention: Mention) -> Reading | None:
    return Reading.exact(2, "both") if mention.plural else None


@_pattern(r"several")
def _several(m: re.Match[str], _: Mention) -> Reading:
    return Reading.span(3, 6, 3, "several (3-6)", soft=True)


@_pattern(r"(?:some|any)")
def _some(m: re.Match[str], mention: Mention) -> Reading | None:
    return Reading.span(2, 5, 2, "some (2-5)", soft=True) if mention.plural else None


@_pattern(r"(?:many|so many|too many|a great many|loads of|tons of|numerous|"
          r"a (?:large|great|big|huge) number of|(?:large|great|big|huge) numbers of)")
def _many(m: re.Match[str], _: Mention) -> Reading:
    return Reading.span(4, CAP, 4, "many (at least 4)", soft=True)


@_pattern(r"(?:countless|innumerable|dozens of|hundreds of|thousands of|millions of|scores of)")
def _very_many(m: re.Match[str], _: Mention) -> Reading:
    at_least = {"dozens": 24, "scores": 40, "hundreds": 200, "thousands": 2000, "millions": 2 * 10**6}
    n = next((v for k, v in at_least.items() if k in m[0]), 100)
    return Reading.span(n, n, n, f"{m[0].strip()} (at least {n})")


@_pattern(r"(?:a (?:small )?(?:number|handful|variety) of|multiple|various|assorted)")
def _a_number(m: re.Match[str], mention: Mention) -> Reading | None:
    return Reading.span(2, 6, 3, f"{m[0].strip()} (2-6)", soft=True) if mention.plural else None


#: Group nouns said as a likeness (a setting word, a cloud): many of a plural, one mass of a singular.
_FIGURATIVE_GROUPS = frozenset({"sea", "ocean", "mountain", "forest", "cloud"})


@_pattern(r"(?:(?:a|an|the|these|those) )?(\w+) of")
def _group_noun(m: re.Match[str], mention: Mention) -> Reading | None:
    n = lx.GROUP_NOUNS.get(m[1])
    if n is None or n < 2 or m[1] in _NUMBER_NOUNS:  # "the number of cats is ...": the sentence says (below)
        return None  # also "a picture of dogs", "a slice of cake": the plural or singular as it stands
    if m[1] in _FIGURATIVE_GROUPS and not mention.plural:
        return None  # "a cloud of smoke", "a mountain of rice": one mass of it; "a sea of people" are many
    return Reading.span(2, 6, n, f"a {m[1]} of (2-6)", soft=True)


@_pattern(r"(?:a|an|a single|single|a lone|lone|another)")
def _one(m: re.Match[str], mention: Mention) -> Reading | None:
    return None if mention.plural else Reading.exact(1, "one")


def _plural_default() -> Reading:
    return Reading(1, CAP, PLURAL_DEFAULT, PLURAL_DEFAULT, CAP, how=f"a plural without a number: {PLURAL_DEFAULT}")


#: Group nouns of a part of one thing ("two slices of pizza" is one pizza): their count is not the noun's.
_PART_GROUPS = frozenset({"piece", "slice", "portion", "mixture", "amount", "picture", "photo", "photograph",
                          "image", "view", "close-up", "closeup"})
#: Group nouns of a kind ("four kinds of donuts" are four donuts): passed over.
_KIND_GROUPS = frozenset({"kind", "type", "sort"})


def read_quantity(zone: Sequence[str], mention: Mention) -> Reading | Comparative | None:
    """The count the words ``zone`` (lower case lemmas, before the mention's noun) say, or the comparison they
    make, or None when they say nothing of it."""
    words = list(zone)
    while words[-2:-1] and words[-1] == "of" and words[-2] in _KIND_GROUPS:
        words = words[:-2]
        if words[-2:-1] == ["of"] and words[-1] in ("various", "assorted", "different"):
            words.pop()  # "a pile of various types of scissors": the pile's count, not that of "various"
    if words[-2:-1] and words[-1] == "of" and words[-2] == "piece" and mention.label not in lx.FOOD_LABELS and (
        lx.canonical_label(mention.label) in lx.KNOWN_LABELS
    ):
        words = words[:-2]  # "a few pieces of luggage": a piece of luggage is a whole suitcase (of cake, a part)
    elif words[-2:-1] and words[-1] == "of" and words[-2] in _PART_GROUPS:
        return None  # "two slices of pizza", "a couple of pieces of cake": counts of parts, the thing is one
    while words and words[-1] in ("other", "additional", "extra", "different"):
        words.pop()  # "many other technologies", "several other elephants"
    text = " ".join(normalise_numbers(words))
    for regex, fn in _PATTERNS:
        hit = regex.search(text)
        if hit is not None:
            got = fn(hit, mention)
            if got is not None:
                return got
    return None


def quantity_of(doc: Doc, m: Mention, floor: int) -> Reading | Comparative | None:
    """What the quantity words of ``m`` (from ``floor`` on) say of its count, as for an object mention: for a class
    word drawn as members (:mod:`app.language.members`), which the count model does not count."""
    zone, _ = _zone(doc, m, floor)
    return read_quantity([_zone_word(doc, k) for k in zone], m) if zone else None


# ----------------------------------------------------------------------------------------- one sentence


@dataclass
class _Read:
    """One object mention with its quantity words (token indices) and their reading."""

    mention: Mention
    zone: list[int]
    q_end: int
    said: Reading | Comparative | None
    each: bool = False  # "each dog", "every plate", "per plate": what others are counted by


#: Degree words inside a count ("very many"): passed over, they change no count.
_DEGREE = frozenset({"very", "so", "too", "really", "quite", "rather", "pretty"})


def _quantity_word(doc: Doc, k: int) -> bool:
    low = doc[k].lower_
    return low in _QUANT_WORDS or _number_word(low) is not None or low == "-" or _zone_word(doc, k) in lx.GROUP_NOUNS


def _zone_word(doc: Doc, k: int) -> str:
    """A quantity word as the patterns read it: a group noun as its lemma ("rows of" -> "row of")."""
    tok = doc[k]
    return lemma(tok) if tok.pos_ in ("NOUN", "PROPN") and lemma(tok) in lx.GROUP_NOUNS else tok.lower_


def _zone(doc: Doc, m: Mention, floor: int) -> tuple[list[int], int]:
    """The quantity words of ``m`` and where they end: the run of them from the mention's start (and before it,
    down to ``floor``: "at least", "twice as"), degree words passed over, and a group noun's "X of" after
    adjectives ("a small herd of giraffes")."""
    q_end = m.start
    while q_end < m.head and (_quantity_word(doc, q_end) or doc[q_end].lower_ in _DEGREE) and (
        not counts_a_modifier(doc, q_end, m.head)  # "a four engine jet": one jet
    ):
        q_end += 1
    inside = [k for k in range(m.start, q_end) if doc[k].lower_ not in _DEGREE]
    if inside and doc[inside[0]].lower_ == "no" and m.start > 0 and doc[m.start - 1].lower_ in ("a", "an", "the"):
        inside.pop(0)  # "a no parking sign", "the no smoking sign": a sign that says so, one sign
    group_of = next((j for j in range(m.head - 1, q_end, -1) if doc[j].lower_ == "of"
                     and lemma(doc[j - 1]) in lx.GROUP_NOUNS), None)
    if group_of is not None:
        inside += [group_of - 1, group_of]
        q_end = group_of + 1
    k = m.start
    while k > floor and (_quantity_word(doc, k - 1) or doc[k - 1].lower_ in (",", *_DEGREE)):
        k -= 1
    before = [j for j in range(k, m.start) if doc[j].lower_ not in _DEGREE]
    while before and doc[before[0]].lower_ in (",", "and", "or", "-"):
        before.pop(0)  # a leading "and" joins two phrases ("two dogs and three cats"), it counts nothing
    return before + inside, q_end


class CountModel:
    """The groups, readings and constraints of one description (module docstring), then their solution."""

    def __init__(self) -> None:
        self.groups: list[Group] = []
        self.constraints: list[Constraint] = []
        self.group_of: dict[int, int] = {}  # id(mention) -> group index
        self.refs: dict[int, tuple[Mention, tuple[int, ...]]] = {}  # id(mention) -> (it, groups it names at once)
        self.previous: list[Mention] = []  # object mentions of earlier sentences
        self.last_sentence: list[Mention] = []

    # -------------------------------------------------------------------- reading a sentence
    def read_sentence(self, doc: Doc, sent: Span, mentions: Sequence[Mention]) -> None:
        objects = [m for m in mentions if m.kind == "object"]
        reads: list[_Read] = []
        floor = sent.start
        for m in mentions:
            if m.kind != "object":
                floor = max(floor, m.end)
                continue
            zone, q_end = _zone(doc, m, floor)
            words = [_zone_word(doc, k) for k in zone]
            said = None if m.distribute else read_quantity(words, m)
            if m.parts_of:
                # a person drawn for parts with no owner: the number counted the parts ("two hands": one person)
                said = Reading.exact(m.count, f"{m.parts_of} {doc[m.head].lower_}: the parts of {m.count} "
                                     f"{'person' if m.count == 1 else 'people'}")
            if isinstance(said, Comparative) and zone and _after_copula(doc, zone[0], sent.start):
                said = None  # "the number of cups is twice the number of chairs": the sentence's (below)
            each = bool(words) and (words[-1] in ("each", "every", "per") or words[:2] == ["each", "of"])
            reads.append(_Read(m, zone, q_end, said, each))
            floor = m.end
        skeleton, where = _skeleton(doc, sent, reads)
        comparisons: list[tuple[list[Mention], Comparative, list[Mention] | None]] = []
        for r in reads:
            if isinstance(r.said, Comparative):
                left = [r.mention, *_conjuncts_after(doc, sent, r, reads)]
                right = _complement(doc, sent, left[-1], objects)
                if right is None and r.said.op == "=" and r.said.factor == 1 and not r.said.diff:
                    joined = _joined_next(doc, r, reads)
                    earlier = any(o.mention.end <= r.mention.start for o in reads)
                    if joined is not None and earlier:
                        left.append(joined)  # "four bananas and an equal number of apples and oranges"
                    elif joined is not None:
                        right = [joined]  # "the same number of chairs and couches"
                if right is None and _more_of_the_same(r, [*self.previous, *objects]):
                    r.said = _besides(r.said)  # "two cows ... and many more cows": more cows besides
                    continue
                comparisons.append((left, r.said, right))
        comparisons.extend(_sentence_comparisons(skeleton, where))
        counts, each_n = _sentence_counts(skeleton, where, reads)
        overrides = {id(r.mention): reading for r, reading in counts}
        operands = {id(x) for left, _, right in comparisons for x in [*left, *(right or [])]}
        lefts = {id(x) for left, _, _ in comparisons for x in left}
        for r in reads:  # groups, in order of mention
            m = r.mention
            reading = overrides.get(id(m))
            if reading is None:
                reading = r.said if isinstance(r.said, Reading) else _base_reading(r)
                reading = _people_in_groups(doc[m.head], m, reading)
            if id(m) in lefts and reading.stated is None:
                # the object a comparison is about: the comparison sets its count, as small as it allows
                reading = Reading(1, CAP, None, 2 if m.plural else 1, CAP, how="set by a comparison")
            self._place(m, reading, operand=id(m) in operands, each=r.each)
        starts = {id(r.mention): min([r.mention.start, *r.zone]) for r in reads}
        for left, comp, right in comparisons:
            self._compare(doc, starts[id(left[0])], left, comp, right, objects)
        if each_n is not None and not reads:  # "Cups and plates. Three of each."
            for m in self.last_sentence:
                g = self.group_of.get(id(m))
                if g is not None and self.groups[g].reading.stated is None:
                    self.groups[g].reading = Reading.exact(each_n, f"{each_n} of each")
        self._distribute(doc, sent, reads)
        self._held_each(doc, reads, objects)
        self.previous.extend(objects)
        self.last_sentence = objects

    def _place(self, m: Mention, reading: Reading, *, operand: bool, each: bool) -> None:
        """Open a group for ``m`` or join it to an earlier one of its label (module docstring, 1)."""
        earlier = [g for g in self.groups if g.label == m.label and g.reading.hi > 0
                   and _colours(m) <= _colours(g.mentions[0])]  # "red apples ... green apples": two groups
        latest = earlier[-1] if earlier else None
        stated = reading.stated is not None
        join: Group | None = None
        if latest is not None and not m.distribute:
            open_group = latest.reading.stated is None
            if m.definite or each:
                join = latest  # "the dogs", "each dog": the dogs named before
            elif open_group and (latest.constrained or operand):
                join = latest  # "more cats than dogs; there are two dogs": the same dogs, now counted
            elif operand and not stated:
                join = latest  # "two dogs and more cats than dogs"
            if join is not None and operand and not stated and len(earlier) > 1:
                self.refs[id(m)] = (m, tuple(g.index for g in earlier))  # all the dogs of several phrases
                for g in earlier:
                    g.constrained = True
                return
        if join is not None:
            if stated and join.reading.stated is None and not join.fixed:
                first = join.mentions[0]
                join.notes.append(f"{_short(m.text)!r} counts the {m.label} named before ({_short(first.text)!r})")
                join.reading = reading
                join.pinned.add(id(m))
                join.said_by = m
            join.constrained = join.constrained or operand
            self.group_of[id(m)] = join.index
            join.mentions.append(m)
            return
        # "each plate": counted by the things had per plate (_distribute), so a later count names these plates
        g = Group(len(self.groups), m.label, [m], reading, constrained=operand or each, fixed=bool(m.distribute))
        if m.distribute:
            g.reading = Reading.exact(len(m.distribute), "one of each colour named")
        self.groups.append(g)
        self.group_of[id(m)] = g.index

    def _term(self, m: Mention) -> tuple[int, ...]:
        if id(m) in self.refs:
            return self.refs[id(m)][1]
        return (self.group_of[id(m)],) if id(m) in self.group_of else ()

    def _compare(self, doc: Doc, start: int, left: list[Mention], comp: Comparative, right: list[Mention] | None,
                 objects: Sequence[Mention]) -> None:
        """Constraints for "<left> <comp> <right>"; ``start`` is where its words begin (for the record)."""
        if right is None:
            before = [o for o in [*self.previous, *objects] if o.end <= left[0].start
                      and o.label != left[0].label and self._term(o)]
            counted = [o for o in before if o.plural or (self._reading(o).stated or 1) > 1]
            if not before:
                return
            right = [(counted or before)[-1]]  # "four dogs on a couch and twice as many cats": the dogs
        rterm = tuple(g for o in right for g in self._term(o))
        for x in left:
            lterm = self._term(x)
            if not lterm or not rterm or set(lterm) & set(rterm):
                continue
            end = max(o.end for o in (*left, *right))
            said = doc[start:end].text if all(o.start >= start for o in right) else (
                f"{doc[start:max(o.end for o in left)].text} (than {' and '.join(o.text for o in right)})")
            self.constraints.append(Constraint(lterm, comp.op, rterm, comp.factor, comp.diff, said,
                                               len(self.constraints)))
            for g in (*lterm, *rterm):
                self.groups[g].constrained = True

    def _distribute(self, doc: Doc, sent: Span, reads: Sequence[_Read]) -> None:
        """ "Each of the three boys holds a kite", "three bowls, each with an orange", "two tables with a vase on
        each", "two apples per plate": what each item has is counted by the items."""
        objects = [r.mention for r in reads]
        pairs: list[tuple[Mention, Mention]] = []  # (counted by, counted)
        for r in reads:
            if not r.each:
                continue
            others = [o for o in objects if o.label != r.mention.label and not o.definite]
            after = [o for o in others if o.start > r.mention.start]
            before = [o for o in others if o.end <= r.mention.start]
            per = bool(r.zone) and doc[r.zone[-1]].lower_ == "per"
            target = before[-1] if per and before else (after[0] if after else before[-1] if before else None)
            if target is not None:
                pairs.append((r.mention, target))
        inside = {k for r in reads for k in (*r.zone, *range(r.mention.start, r.mention.end))}
        for k in range(sent.start, sent.end):
            if doc[k].lower_ != "each" or k in inside:
                continue
            if k + 1 < sent.end and doc[k + 1].lower_ in ("other", "another"):
                continue
            if k > sent.start and doc[k - 1].lower_ == "of":
                continue  # "three of each" (_sentence_counts)
            if k + 1 < sent.end and doc[k + 1].pos_ in ("NOUN", "PROPN", "ADJ", "NUM"):
                continue  # "on each side of a doorway": "each" of a noun that is no object
            before = [o for o in objects if o.end <= k]
            after = [o for o in objects if o.start > k]
            if before and before[-1].end == k and (self._reading(before[-1]).stated or 1) > 1:
                counted: Mention | None = before[-1]  # "two plates with three apples each": apples per plate
                by = next((o for o in reversed(before[:-1]) if o.plural), None)
            else:
                by = next((o for o in reversed(before) if o.plural), None)
                later = [o for o in after if not o.definite]
                between = [o for o in before if by is not None and o.start > by.start and not o.definite]
                counted = later[0] if later else between[-1] if between else None
            if by is not None and counted is not None and by.label != counted.label:
                pairs.append((by, counted))
        for by, counted in pairs:
            g = self.group_of.get(id(counted))
            if g is None or not self._term(by) or g in self._term(by):
                continue
            group = self.groups[g]
            per_item = group.reading.stated or 1
            group.reading = Reading(1, CAP, None, 1, CAP, how=f"{per_item} for each {by.label}")
            self.constraints.append(Constraint((g,), "=", self._term(by), Fraction(per_item), 0,
                                               f"{counted.text} for each of {by.text}", len(self.constraints)))
            group.constrained = True
            for x in self._term(by):
                self.groups[x].constrained = True

    def _held_each(self, doc: Doc, reads: Sequence[_Read], objects: Sequence[Mention]) -> None:
        """ "Three women holding cups", "two boys with umbrellas", "a man and a woman holding umbrellas": a plural
        of things in the hand with no count of its own is one for each holder (the frames give each holder one),
        when the holders are several people or animals (:func:`held_by`)."""
        for r in reads:
            m = r.mention
            g = self.group_of.get(id(m))
            if not m.plural or r.said is not None or r.each or m.definite or g is None:
                continue
            holders = held_by(doc, m, objects)
            term = tuple(dict.fromkeys(x for h in holders for x in self._term(h)))
            if not term or g in term or not (len(holders) > 1 or any(h.plural for h in holders)):
                continue
            group = self.groups[g]
            if group.reading.stated is not None or group.constrained:
                continue
            names = " and ".join(h.text for h in holders)
            group.reading = Reading(1, CAP, None, 1, CAP, how=f"one for each of {names}")
            self.constraints.append(Constraint((g,), "=", term, Fraction(1), 0, f"{m.text}: one for each of {names}",
                                               len(self.constraints)))
            group.constrained = True
            for x in term:
                self.groups[x].constrained = True

    def _reading(self, m: Mention) -> Reading:
        g = self.group_of.get(id(m))
        return self.groups[g].reading if g is not None else Reading()

    # ------------------------------------------------------------------------------ solving
    def solve(self) -> None:
        """Pick every group's count (module docstring, 4)."""
        parent = list(range(len(self.groups)))

        def root(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for c in self.constraints:
            members = [*c.left, *c.right]
            for g in members[1:]:
                parent[root(g)] = root(members[0])
        components: dict[int, list[int]] = {}
        for g in range(len(self.groups)):
            components.setdefault(root(g), []).append(g)
        kept: list[Constraint] = []
        for members in components.values():
            inside = set(members)
            cons = [c for c in self.constraints if set(c.left) <= inside]
            found = _search([self.groups[g] for g in members], cons)
            while found is None:
                cons = self._weaken([self.groups[g] for g in members], cons)
                found = _search([self.groups[g] for g in members], cons)
            for g, v in found.items():
                self.groups[g].value = v
            kept.extend(cons)
        self.constraints = sorted(kept, key=lambda c: c.order)

    def _weaken(self, groups: Sequence[Group], cons: list[Constraint]) -> list[Constraint]:
        """``cons`` with one weakened a step: the last said whose weakening lets the counts be found, else the
        last said."""
        def with_weaker(i: int) -> list[Constraint]:
            weaker = cons[i].weakened()
            return [*cons[:i], *([weaker] if weaker else []), *cons[i + 1 :]]

        pick = next((i for i in range(len(cons) - 1, -1, -1) if _search(groups, with_weaker(i)) is not None),
                    len(cons) - 1)
        if pick < 0:
            raise AssertionError("no counts and no constraint to weaken")  # a group's range is never empty
        c, weaker = cons[pick], cons[pick].weakened()
        for g in dict.fromkeys((*c.left, *c.right)):
            self.groups[g].notes.append(
                f"{c.said!r} ({c.describe()}) could not hold with the other counts (those stated, at most {CAP} "
                "of one object): " + (f"kept as {weaker.describe()!r}" if weaker else "left out")
            )
        return with_weaker(pick)

    def write_back(self) -> None:
        """Set every mention's count from its group's (the entities of reference.py follow from them)."""
        for g in self.groups:
            first, *later = g.mentions
            if not g.fixed:  # coordinated colours make their entities as written
                first.count, first.explicit_count, first.plural = g.value, True, g.value > 1
            for m in later:  # they name the entities the first mention makes
                if id(m) in g.pinned:  # "... there are two dogs": the last two dogs
                    m.count, m.explicit_count, m.plural = g.value, True, g.value > 1
                elif not m.definite:  # "more cats than dogs" after "two dogs": all the dogs
                    m.explicit_count, m.plural = False, True
                m.definite = True
        for m, term in self.refs.values():
            m.definite, m.explicit_count, m.plural = True, False, True
            m.count = sum(self.groups[g].value for g in term)

    def choices(self) -> tuple[CountChoice, ...]:
        """How many of each object and why, once the mentions have their entities."""
        out = []
        for g in self.groups:
            first = g.mentions[0]
            how = [f"{_short((g.said_by or first).text)!r}: {g.reading.how}"]
            if g.reading.capped:
                how.append(f"capped: at most {CAP} of one object are drawn")
            how.extend(f"{c.said!r} ({c.describe()})" for c in self.constraints
                       if g.index in c.left or g.index in c.right)
            how.extend(g.notes)
            out.append(CountChoice(label=g.label, count=g.value, ids=tuple(first.entity_ids), how="; ".join(how),
                                   capped=g.reading.capped))
        return tuple(out)


def _more_of_the_same(r: _Read, objects: Sequence[Mention]) -> bool:
    """Is ``r`` "more X" / "two more X" with no "than", after X were named: more of them, not a comparison?"""
    comp = r.said
    grows = isinstance(comp, Comparative) and (comp.op == ">" or (comp.op == "=" and comp.factor == 1
                                                                    and comp.diff > 0))
    return grows and any(o.label == r.mention.label and o.end <= r.mention.start for o in objects)


def _besides(comp: Comparative) -> Reading:
    if comp.diff > 0:
        return Reading.exact(comp.diff, f"{comp.diff} more besides those named")
    if "many" in comp.words.split():
        return Reading.span(4, CAP, 4, "many more besides those named", soft=True)
    return Reading(1, CAP, PLURAL_DEFAULT, PLURAL_DEFAULT, CAP, how="more besides those named")


_BE = frozenset({"is", "are", "was", "were", "be", "equals", "equal", "'s", "'re"})


def _after_copula(doc: Doc, k: int, start: int) -> bool:
    """Does a copula stand right before token ``k`` ("is twice the number of"), not an existential one ("there
    are twice as many")?"""
    return k > start and doc[k - 1].lower_ in _BE and not (k - 1 > start and doc[k - 2].lower_ in ("there", "here"))


def _colours(m: Mention) -> set[str]:
    return {p for p in m.properties if lx.property_kind(p) == "colour"}


def _short(text: str, n: int = 60) -> str:
    return text if len(text) <= n else text[: n - 3] + "..."


def _people_in_groups(noun: Token, m: Mention, reading: Reading) -> Reading:
    """ "A couple", "two couples", "the crowd" are that many people (:data:`lexicon.PEOPLE_GROUPS`): the
    number read counts the groups."""
    word = noun.lemma_.lower()
    per_group = lx.PEOPLE_GROUPS.get(word)
    if per_group is None or m.label != "person":
        return reading
    plural = noun.tag_ in ("NNS", "NNPS")
    groups = reading.stated if reading.stated is not None else (PLURAL_DEFAULT if plural else 1)
    return Reading.exact(groups * per_group, f"{groups} x {word} of {per_group}")


#: What a person holds in the hand when "with" it ("two boys with umbrellas"): one each.
_IN_HAND_WITH = WITH_HELD | HELD_OVERHEAD


def held_by(doc: Doc, m: Mention, objects: Sequence[Mention]) -> list[Mention]:
    """The people or animals holding the things of ``m``: the subject of the holding verb whose object it is
    ("three women holding cups"), with the phrases joined to it by "and" ("a man and a woman holding umbrellas"),
    or the owner "with" hangs on, when ``m`` is a thing in the hand ("two boys with umbrellas"); so for a worn
    thing drawn on its wearer, worn, "with" or "in" ("four boys wearing helmets", "three men in hats"), and for a
    thing one rides (:data:`~app.language.lexicon.RIDDEN_CARRIERS`), ridden or "on" it ("three men on horses", "four
    girls riding bikes", "two boys sitting on skateboards"); [] otherwise."""
    head = doc[m.head]
    worn = m.label in lx.WEARABLE_LABELS
    ridden = m.label in lx.RIDDEN_CARRIERS
    if ridden and head.dep_ == "pobj" and head.head.lower_ == "on" and head.head.head.pos_ == "NOUN":
        holder = head.head.head  # "three men on horses": one each (the frames seat each rider on one)
    elif head.dep_ == "dobj" and (head.head.lemma_.lower() in HOLD_VERBS or (
        worn and head.head.lemma_.lower() in lx.WEAR_VERBS
    ) or (ridden and head.head.lemma_.lower() == "ride")) or (
        ridden and head.dep_ == "pobj" and head.head.lower_ == "on" and head.head.head.pos_ in ("VERB", "AUX")
    ):
        verb = head.head if head.dep_ == "dobj" else head.head.head
        # (a caption with no finite verb: its noun parsed as a modifier of the participle, "four girls holding ...")
        subj = next((c for c in verb.children if c.dep_ in ("nsubj", "nsubjpass")
                     or (verb.dep_ == "ROOT" and c.i < verb.i and c.dep_ in ("npadvmod", "dep"))), None)
        holder = subj if subj is not None else verb.head if verb.dep_ in ("acl", "relcl") else None
    elif head.dep_ == "pobj" and head.head.lower_ == "with" and (m.label in _IN_HAND_WITH or worn):
        holder = head.head.head
    elif head.dep_ == "pobj" and head.head.lower_ == "in" and worn and lx.WORN_PLACES[m.label] != "back":
        holder = head.head.head  # "three men in hats": one each ("in" a backpack is inside it)
    else:
        return []
    if holder is None or holder.i >= m.start:
        return []
    out = [o for t in (holder, *holder.conjuncts) if (o := _object_at(objects, t.i)) is not None]
    return out if out and all(o.label in lx.ANIMATE_LABELS for o in out) else []


def _object_at(objects: Sequence[Mention], i: int) -> Mention | None:
    return next((o for o in objects if o.start <= i < o.end), None)


def _base_reading(r: _Read) -> Reading:
    """A mention's count when no quantity words were read: its number as the mention read it, a plural's
    default, one."""
    m = r.mention
    if r.each and not m.plural:
        return Reading(1, CAP, PLURAL_DEFAULT, PLURAL_DEFAULT, CAP, how=f"each: several, {PLURAL_DEFAULT}")
    if m.explicit_count and m.count == 1 and not m.plural:
        return Reading.exact(1, "one")
    if m.plural:
        return _plural_default()
    return Reading(1, CAP, 1, 1, CAP, how="one")


def _skeleton(doc: Doc, sent: Span, reads: Sequence[_Read]) -> tuple[list[str], dict[int, _Read]]:
    """The sentence as words with each object mention's noun phrase (after its quantity words) as ``@k``, k its
    place in ``reads``, and numbers as ``#n``: what the sentence-level patterns read."""
    raw: list[str] = []
    where: dict[int, _Read] = {}
    starts = {r.q_end: (i, r) for i, r in enumerate(reads)}
    k = sent.start
    while k < sent.end:
        if k in starts:
            i, r = starts[k]
            raw.append(f"@{i}")
            where[i] = r
            k = max(r.mention.end, k + 1)
            continue
        raw.append(doc[k].lower_)
        k += 1
    return normalise_numbers(raw), where


_REL_MORE = frozenset({"more", "greater", "larger", "higher", "bigger", "exceeds", "exceed", "outnumbers",
                       "outnumber"})
_REL_LESS = frozenset({"less", "fewer", "smaller", "lower"})
_REL_SAME = frozenset({"equal", "equals", "same", "identical", "matches", "match"})


def _relation_words(mid: Sequence[str]) -> Comparative | None:
    """What the words between "the number of X" and Y say: "is more than that of" >, "is twice that of" = x2,
    "is two less than" = -2, "is equal to" =."""
    words = list(mid)
    text = " ".join(words)
    neg = "not" in words
    factor = next((_FACTOR_WORDS[w] for w in words if w in _FACTOR_WORDS), None)
    times = re.search(r"#(\d+) times", text)
    if times:
        factor = Fraction(int(times[1]))
    diff = re.search(r"#(\d+) (more|greater|larger|higher|bigger|less|fewer|smaller|lower)\b", text)
    if factor is not None and not neg:
        return Comparative("=", factor, words=text)
    if diff and not neg:
        n = int(diff[1])
        return Comparative("=", diff=n if diff[2] in _REL_MORE else -n, words=text)
    if re.search(r"\b(?:at least|no less|no fewer|not less|not fewer|not smaller)\b", text):
        return Comparative(">=", words=text)
    if re.search(r"\b(?:at most|no more|not more|not greater|not larger|not bigger|not higher)\b", text):
        return Comparative("<=", words=text)
    if set(words) & _REL_MORE and not neg:
        return Comparative(">", words=text)
    if set(words) & _REL_LESS and not neg:
        return Comparative("<", words=text)
    if not neg and (set(words) & _REL_SAME or re.search(r"\bas many as\b", text)):
        return Comparative("=", words=text)
    return None


#: Nouns that name how many there are: "the number / quantity / count of cats".
_NUMBER_NOUNS = frozenset({"number", "numbers", "quantity", "count", "amount"})
_MENTION = re.compile(r"@(\d+)")
_STOPS = frozenset({";", ".", "!", "?", ":"})
_DETERMINERS = frozenset({"the", "a", "an", "these", "those", "all"})


def _sentence_comparisons(sk: Sequence[str], where: dict[int, _Read]
                          ) -> list[tuple[list[Mention], Comparative, list[Mention] | None]]:
    """Comparisons said by the sentence rather than by words on a noun: "the number of X is more than that of
    Y", "X outnumber Y", "Y are outnumbered by X", "X are more numerous than Y", "the horses are twice as many as
    the cows", "the numbers of X and Y are equal", "X and Y are equal in number"."""
    out: list[tuple[list[Mention], Comparative, list[Mention] | None]] = []
    marks = [(i, int(t[1:])) for i, t in enumerate(sk) if _MENTION.fullmatch(t)]
    for n, (i, a) in enumerate(marks):
        ma = where[a].mention
        end = next((k for k in range(i + 1, len(sk)) if sk[k] in _STOPS), len(sk))
        later = [(j, b) for j, b in marks[n + 1 :] if j < end]
        nxt = later[0] if later else None
        mid = list(sk[i + 1 : nxt[0]]) if nxt else list(sk[i + 1 : end])
        before = list(sk[max(0, i - 3) : i])
        if before[-1:] == ["of"] and before[-2:-1] and before[-2] in _NUMBER_NOUNS and before[-3:-2] != ["a"]:
            if nxt is not None and mid in (["and"], [","]):
                # "the number(s) of X and Y is / are equal"
                tail = [w for w in sk[nxt[0] + 1 : end] if not _MENTION.fullmatch(w)]
                if set(tail) & _REL_SAME:
                    out.append(([ma], Comparative("=", words="the same number of"), [where[nxt[1]].mention]))
                continue
            # the object compared with: the first one after the comparison word ("the number of cats on the sofa
            # is more than that of dogs": the dogs, not the sofa)
            for j, b in later:
                words = [w for w in sk[i + 1 : j] if not _MENTION.fullmatch(w)]
                tail = " ".join(sk[j + 1 : end])
                plus = re.match(r"(plus|minus|\+|-) #(\d+)", tail)  # "that of vases plus one"
                if plus is not None:
                    n_ = int(plus[2]) if plus[1] in ("plus", "+") else -int(plus[2])
                    comp = Comparative("=", diff=n_, words=" ".join(words))
                else:
                    comp = _relation_words(words)
                by = re.match(r"by #(\d+)", tail)  # "less than that of cups by two"
                if comp is not None and by is not None and comp.op in (">", "<") and comp.factor == 1:
                    comp = Comparative("=", diff=int(by[1]) if comp.op == ">" else -int(by[1]), words=comp.words)
                if comp is not None:
                    out.append(([ma], comp, [where[b].mention]))
                    break
            else:
                comp = _relation_words(mid) if re.match(r"(?:is|are|was|were) (?:also )?(?:the same|equal)\b",
                                                        " ".join(mid)) else None
                if comp is not None:  # "... and the number of cakes is the same": as the ones before
                    out.append(([ma], comp, None))
            continue
        words = [w for w in mid if w not in _DETERMINERS] if nxt else mid
        text = " ".join(words)
        if nxt is None:
            comp = _copula_comparison(words, complement=False)
            if comp is not None:
                out.append(([ma], comp, None))  # "... and the cats are twice as many": than the ones before
            continue
        mb = where[nxt[1]].mention
        if re.fullmatch(r"(?:greatly |far |heavily |easily )?(?:outnumber|outnumbers|outnumbered|exceed|exceeds|"
                        r"exceeded)(?: in number| in count)?", text):
            tail = " ".join(sk[nxt[0] + 1 : end])
            ratio = re.match(r"(?:by )?(?:a ratio of )?#(\d+) to #(\d+)", tail)  # "three to one"
            if ratio and int(ratio[2]) and int(ratio[1]) > int(ratio[2]):
                out.append(([ma], Comparative("=", Fraction(int(ratio[1]), int(ratio[2])), words=text), [mb]))
            else:
                out.append(([ma], Comparative(">", words=text), [mb]))
        elif re.fullmatch(r"(?:is|are|were|was) (?:greatly |far |heavily |easily )?outnumbered by", text):
            out.append(([ma], Comparative("<", words=text), [mb]))
        elif text in ("and", ","):
            tail = " ".join(w for w in sk[nxt[0] + 1 : end] if w not in _DETERMINERS)
            if re.match(r"(?:are|is|were|come|exist) (?:(?:equal|the same|identical|equally many|even)(?: in)? "
                        r"(?:number|numbers|count|quantity)|in equal (?:number|numbers))", tail):
                out.append(([ma], Comparative("=", words="equal in number"), [mb]))
        else:
            comp = _copula_comparison(words, complement=True)
            if comp is not None:
                out.append(([ma], comp, [mb]))
    return out


def _copula_comparison(mid: Sequence[str], *, complement: bool) -> Comparative | None:
    """ "are more numerous than", "are fewer than", "are twice as many as", "are greater in number than":
    words between two mentions (or after one) that compare their counts, not their sizes."""
    text = " ".join(mid)
    if not complement:
        if not re.fullmatch(r"(?:is|are|were|was) (?:also )?(?:(?:#\d+ times|twice|thrice|half|double) as many|"
                            r"as many|more numerous|less numerous|fewer in number|more in number)", text):
            return None
        return _relation_words(mid)
    if not re.match(r"(?:is|are|were|was) ", text) or not re.search(r"\b(?:than|as)(?: (?:that|those) of)?$", text):
        return None
    counting = re.search(r"\b(?:many|numerous|number|numbers|fewer|more|count)\b", text)
    if not counting or re.search(r"\bmore (?!numerous|in number|than)\w+", text):
        return None  # "the dog is bigger than the cat", "more playful than": a size or a quality, not a count
    return _relation_words(mid)


def _sentence_counts(sk: Sequence[str], where: dict[int, _Read], reads: Sequence[_Read]
                     ) -> tuple[list[tuple[_Read, Reading]], int | None]:
    """Counts said by the sentence: "three of each" / "two each" for the objects listed (and the number, for a
    sentence that lists none: the previous sentence's), "the number of cats is three"."""
    out: list[tuple[_Read, Reading]] = []
    text = " ".join(sk)
    each = re.search(r"#(\d+) (?:of each|each)(?! of| @)", text)
    n = int(each[1]) if each is not None else None
    if n is not None:
        for r in reads:
            if isinstance(r.said, Reading) and r.said.stated is not None:
                continue  # "a bowl", "two cups": counted already
            if r.mention.plural or isinstance(r.said, Comparative):
                out.append((r, Reading.exact(n, f"{n} of each")))
    for got in re.finditer(r"(?:numbers?|quantity|count) of @(\d+) (?:is|are|was|were|equals) (?:exactly |only |just )?"
                           r"#(\d+)(?! (?:times|more|less|fewer|greater|larger|smaller|higher|lower|bigger)\b)", text):
        out.append((where[int(got[1])], Reading.exact(int(got[2]), f"the number is {got[2]}")))
    # "half the number of apples, which is six"
    for got in re.finditer(r"@(\d+) ,? (?:which|that) (?:is|are|was|were) (?:exactly |only |just )?#(\d+)(?! \w)",
                           text):
        out.append((where[int(got[1])], Reading.exact(int(got[2]), f"which is {got[2]}")))
    return out, n


def _joined_next(doc: Doc, r: _Read, reads: Sequence[_Read]) -> Mention | None:
    """The mention right after ``r``'s, joined to it by "and" or a comma, if any."""
    after = [o for o in reads if o.mention.start >= r.mention.end]
    if not after:
        return None
    nxt = after[0].mention
    between = [doc[k].lower_ for k in range(r.mention.end, nxt.start)]
    return nxt if between and all(w in ("and", ",", "&") for w in between) else None


def _conjuncts_after(doc: Doc, sent: Span, r: _Read, reads: Sequence[_Read]) -> list[Mention]:
    """ "more cats and dogs than birds": the mentions joined to ``r`` that share its comparison (none unless
    "than" / "as" follows the last of them)."""
    out: list[Mention] = []
    last = r
    while True:
        nxt = _joined_next(doc, last, reads)
        if nxt is None:
            break
        nr = next(o for o in reads if o.mention is nxt)
        if nr.said is not None:
            break
        out.append(nxt)
        last = nr
    end = last.mention.end
    return out if out and end < sent.end and doc[end].lower_ in ("than", "as") else []


#: Words between "than" / "as" and the object compared with: "than there are dogs", "as that of the dogs".
_COMPLEMENT_FILLER = frozenset({"there", "are", "is", "were", "was", "the", "a", "an", "of", "that", "those",
                                "number", "numbers", "amount", "many", "do", "does", "we", "you", "all"})


def _complement(doc: Doc, sent: Span, m: Mention, objects: Sequence[Mention]) -> list[Mention] | None:
    """The object after "than" / "as" following ``m`` ("more cats than dogs", "as many cups as there are
    plates"), or None when the comparison names none."""
    k = m.end
    if k >= sent.end or doc[k].lower_ not in ("than", "as"):
        return None
    k += 1
    while k < sent.end and k < m.end + 7:
        found = next((o for o in objects if o.start <= k < o.end), None)
        if found is not None:
            return [found]
        if doc[k].lower_ not in _COMPLEMENT_FILLER:
            return None
        k += 1
    return None


# ------------------------------------------------------------------------------------------ the search


def _search(groups: Sequence[Group], cons: Sequence[Constraint]) -> dict[int, int] | None:
    """Branch and bound over the groups' counts: every constraint holds, least cost, then smallest total, then
    smallest counts in order; None when no counts satisfy the constraints."""
    order = [g.index for g in groups]
    domains = []
    for g in groups:
        r = g.reading
        lo, hi = max(0, min(r.lo, CAP)), max(0, min(r.hi, CAP))
        values = list(range(lo, max(lo, hi) + 1))
        domains.append(sorted(values, key=lambda x, r=r: (_cost(r, x), x)))
    rest = [0] * (len(order) + 1)
    for i in range(len(order) - 1, -1, -1):
        rest[i] = rest[i + 1] + _cost(groups[i].reading, domains[i][0])
    depth_of = {g: i for i, g in enumerate(order)}
    due: list[list[Constraint]] = [[] for _ in order]
    for c in cons:
        due[max(depth_of[g] for g in (*c.left, *c.right))].append(c)
    best: list[tuple[int, int, tuple[int, ...]] | None] = [None]
    values: dict[int, int] = {}
    nodes = [0]

    def visit(i: int, cost: int, total: int) -> None:
        if nodes[0] > _NODE_BUDGET and (best[0] is not None or nodes[0] > 5 * _NODE_BUDGET):
            return
        if i == len(order):
            key = (cost, total, tuple(values[g] for g in order))
            if best[0] is None or key < best[0]:
                best[0] = key
            return
        for x in domains[i]:
            nodes[0] += 1
            c = cost + _cost(groups[i].reading, x)
            if best[0] is not None and c + rest[i + 1] > best[0][0]:
                continue  # values are tried cheapest first, but a later one may be cheaper with the rest
            values[order[i]] = x
            if all(k.holds(values) for k in due[i]):
                visit(i + 1, c, total + x)
            del values[order[i]]

    visit(0, 0, 0)
    if best[0] is None:
        return None
    return dict(zip(order, best[0][2], strict=True))


def _cost(r: Reading, x: int) -> int:
    """How far ``x`` strays from what the words prefer: 2 a unit from the preferred count, 3 a unit outside the
    soft range (a plural drawn as one, "a few" drawn as six)."""
    c = 0 if r.pref is None else 2 * abs(x - r.pref)
    if x < r.soft_lo:
        c += 3 * (r.soft_lo - x)
    elif x > r.soft_hi:
        c += 3 * (x - r.soft_hi)
    return c


# ------------------------------------------------------------------------------------------ entry point


def solve_counts(doc: Doc, sentences: Sequence[Span], mentions: Sequence[Sequence[Mention]]) -> CountModel:
    """Read, solve and write back the counts of a whole description's object mentions (in place); the returned
    model gives the record (:meth:`CountModel.choices`) once the mentions have their entities."""
    model = CountModel()
    for sent, ms in zip(sentences, mentions, strict=True):
        model.read_sentence(doc, sent, ms)
    model.solve()
    model.write_back()
    return model
