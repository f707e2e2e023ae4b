"""Counts said by comparison: "twice as many cats", "more cats than dogs", "as many cups as plates",
"the number of cats is less than that of dogs", "the same number of cups and bottles: three of each".

Runs on one sentence's mentions after they are found and before they become entities, and sets the counts the
comparison implies (a count the text states itself is kept; a comparison adjusts the other object). "More" is
one more than the other object's count, "fewer" one less (at least one; when neither count is stated, three
against two, so both read as plural).
"""

from __future__ import annotations

from collections.abc import Sequence

from app.language import lexicon as lx
from app.language.mentions import Mention, mention_at
from app.language.nlp import Doc, Span

_MORE = frozenset({"more", "greater", "larger", "bigger", "higher"})
_FEWER = frozenset({"fewer", "less", "smaller", "lower"})
_FACTORS = {"twice": 2, "double": 2, "thrice": 3, "triple": 3}
#: A plural with no stated count stands for this many; comparisons start from it.
_PLURAL_DEFAULT = 2


def apply_comparisons(doc: Doc, sent: Span, mentions: Sequence[Mention], previous: Sequence[Mention]) -> None:
    """Set the counts of the sentence's object mentions that a comparison names (in place)."""
    objects = [m for m in mentions if m.kind == "object"]
    for i, m in enumerate(objects):
        # the words that modify m itself: back to the previous mention at most ("more cats than dogs": "more"
        # is the cats', not the dogs')
        lo = max(sent.start, m.start - 4, objects[i - 1].end if i else sent.start)
        before = [doc[k].lower_ for k in range(lo, m.head)]
        other = _compared_with(doc, sent, m, mentions)
        earlier = [] if other is None else [
            o for o in [*previous, *objects[:i]] if o.kind == "object" and o.label == other.label
        ]
        if other is not None and earlier:
            other.definite = True  # "three dogs and more cats than dogs": the same dogs, not two more
        reference = earlier[-1] if earlier else other or _last_counted(m, objects, previous)
        if before[-1:] == ["many"] and "as" in before:  # "twice as many", "as many ... as": the text says so
            if reference is not None:
                _set(m, _factor(doc, sent, m, lo) * _count_of(reference))
            continue
        # "more" / "fewer" modify m when they stand right before it or inside it ("more cats"), not when they
        # are the verb's ("the number of cats is more than that of dogs", below)
        tight = [doc[k].lower_ for k in range(max(lo, m.start - 2), m.head)]
        word = next((w for w in tight if w in _MORE or w in _FEWER), None)
        if word is None:
            continue
        if m.explicit_count and "than" in tight[tight.index(word):]:  # "more than two dogs"
            _set(m, m.count + 1 if word in _MORE else m.count - 1)
        elif reference is not None and not m.explicit_count:
            _compare(m, reference, more=word in _MORE)
    _number_of_comparisons(doc, sent, objects)
    _of_each(doc, sent, objects)


def _count_of(m: Mention) -> int:
    return m.count if m.explicit_count or not m.plural else max(m.count, _PLURAL_DEFAULT)


def _set(m: Mention, n: int) -> None:
    m.count = max(1, min(n, lx.MAX_COUNT))
    m.explicit_count = True
    m.plural = m.count > 1


def _compare(m: Mention, reference: Mention, *, more: bool) -> None:
    if more:
        _set(m, _count_of(reference) + 1)
        return
    if not reference.explicit_count:
        _set(reference, max(_count_of(reference), 3))  # "fewer apples than oranges": two against three
    _set(m, max(1, _count_of(reference) - 1))


def _compared_with(doc: Doc, sent: Span, m: Mention, mentions: Sequence[Mention]) -> Mention | None:
    """The object after "than" / "as" that follows ``m`` ("more cats than dogs", "as many cups as plates")."""
    k = m.end
    if k < sent.end and doc[k].lower_ in ("than", "as"):
        for j in range(k + 1, min(sent.end, k + 5)):
            found = mention_at(mentions, j)
            if found is not None and found.kind == "object":
                return found
    return None


def _last_counted(m: Mention, objects: Sequence[Mention], previous: Sequence[Mention]) -> Mention | None:
    """The object mentioned last before ``m``: what "twice as many" or "more" without "than" compares with."""
    earlier = [o for o in objects if o.end <= m.start] or [o for o in previous if o.kind == "object"]
    return earlier[-1] if earlier else None


def _factor(doc: Doc, sent: Span, m: Mention, lo: int) -> int:
    """2 for "twice as many", 3 for "three times as many", 1 for "as many" (looking from ``lo`` to m's head)."""
    for k in range(lo, m.head):
        low = doc[k].lower_
        if low in _FACTORS:
            return _FACTORS[low]
        if low == "times" and k > sent.start:
            n = lx.NUMBER_WORDS.get(doc[k - 1].lower_)
            if n is None and doc[k - 1].text.isdigit():
                n = int(doc[k - 1].text)
            if n is not None:
                return n
    return 1


def _number_of_comparisons(doc: Doc, sent: Span, objects: Sequence[Mention]) -> None:
    """ "The number of cats is more than that of dogs": the first object named after "number of" against the
    next one after "than"."""
    words = [t.lower_ for t in doc[sent.start:sent.end]]
    if "number" not in words or "than" not in words and "as" not in words and "to" not in words:
        return
    k = sent.start + words.index("number")
    if k + 1 >= sent.end or doc[k + 1].lower_ != "of" or k == sent.start or doc[k - 1].lower_ != "the":
        return  # "a number of dogs" is several dogs (a group noun), not a comparison
    first = next((o for o in objects if o.end > k + 2), None)  # its mention may start at "the number of"
    if first is None:
        return
    rest = [t.lower_ for t in doc[first.end:sent.end]]
    second = next((o for o in objects if o.start > first.end), None)
    if second is None:
        return
    between = rest[: second.start - first.end]
    # "the number of cats" gave the cats the group noun's count: the comparison says what it is
    if any(w in _MORE for w in between) and "than" in between:
        _set(first, _count_of(second) + 1)
    elif any(w in _FEWER for w in between) and "than" in between:
        _compare(first, second, more=False)
    elif "equal" in between or "same" in between:
        _set(first, _count_of(second))


def _of_each(doc: Doc, sent: Span, objects: Sequence[Mention]) -> None:
    """ "Three of each" (or "the same number of cups and bottles") gives every listed object that count."""
    words = [t.lower_ for t in doc[sent.start:sent.end]]
    n: int | None = None
    for i in range(len(words) - 2):
        if words[i + 1] == "of" and words[i + 2] == "each":
            n = lx.NUMBER_WORDS.get(words[i]) or (int(words[i]) if words[i].isdigit() else None)
    same = any(w in ("equal", "same") for w in words) and "number" in words
    if n is None and same:
        n = max((_count_of(o) for o in objects if o.explicit_count), default=None)
    if n is None:
        return
    for o in objects:
        if o.plural or same:
            _set(o, n)
