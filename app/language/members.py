"""Class words drawn as members: "many different animals in a field" is drawn as a few farm animals.

A class word (:data:`~app.language.lexicon.GENERIC_NOUNS`: "animals", "furniture", "seafood") stands for things
the description does not name one by one. When the description names a member of the class ("a bus and other
vehicles": the bus) or a narrower class ("a meal of vegetables": the vegetables) the class word adds nothing and
is not drawn. Otherwise it is drawn as representative members, as an illustrator would draw it:

- **Which members.** The kinds the class covers that the library has pictures of (the *pictured labels*, which
  the scene stage passes in to the language stage's entry points as it passes ``has_asset`` to the layout stage:
  the language stage reads no library), ranked by a small preference read from data the repository ships: first
  the usual objects of the room the description names (:data:`~app.language.lexicon.SETTING_OBJECTS`: a living room's
  furniture starts with the sofa), then how often each kind was seen in the description's context in the COCO captions
  the context priors were trained on (``data/priors/context.json``, ``object_counts``: in a field, zebras, cows and
  elephants), then how often it was seen in any context, then by name. The ranking has no randomness: the same text
  always draws the same members, whatever the layout seed.
- **How many.** As the words say: a number ("two pets": 2), a quantity word read as the counts module reads it
  ("many animals": many's preferred count, "a variety of wildlife": 3), a plural or a bare mass noun without one
  ("animals", "furniture": :data:`~app.language.lexicon.MASS_CLASS_WORDS`): :data:`PLURAL_MEMBERS`; a
  singular ("an animal"): one. At most :data:`MAX_MEMBERS`, since
  they stand for the class, not for a count the text gives; different kinds first, repeated only when more are
  asked for than the class has kinds.
- **Record.** The class word is reported in ``not_drawn`` with what it was drawn as ("'animals': a class of
  things: drawn as zebra, cow, elephant"), as a room drawn as its usual objects is; each entity keeps the class
  word's text.

Class words with no kinds (``None``: "items", "stuff", "decorations") stay not drawn.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Collection, Iterable
from pathlib import Path

from app.language import lexicon as lx
from app.language.nlp import Doc  # spaCy's types: imported there, torch hidden

_DATA = Path(__file__).resolve().parents[2] / "data"

#: Members drawn for a plural class word, or a bare mass noun, with no number: "animals" -> three kinds.
PLURAL_MEMBERS = 3
#: Most members drawn for one class word (a number above it is capped: "twenty animals" draws this many).
MAX_MEMBERS = 6


#: Key of the pictured labels in ``doc.user_data``: they travel with the document being read, as the words read
#: but not drawn do, so every pass of one parse sees the same library and no pass reads one.
_PICTURED_KEY = "sketchbot_pictured"


def set_pictured(doc: Doc, pictured: Collection[str] | None) -> None:
    """Give the parse of ``doc`` the labels the library has a picture of (``None``: no library known)."""
    doc.user_data[_PICTURED_KEY] = frozenset(pictured) if pictured is not None else frozenset()


def pictured_of(doc: Doc) -> frozenset[str]:
    """The labels the library has at least one picture of, as given to this parse; empty when none were given,
    so nothing is drawn for a class word and every label counts as drawable (:func:`drawable`)."""
    found: frozenset[str] = doc.user_data.get(_PICTURED_KEY, frozenset())
    return found


def drawable(pictured: frozenset[str], label: str) -> bool:
    """Has the library a picture of ``label``? (Every label, when no library was given.)"""
    return not pictured or label in pictured


@functools.cache
def _seen_in_context() -> dict[str, dict[str, int]]:
    """How often each label was seen in each context in the context priors' COCO captions."""
    path = _DATA / "priors" / "context.json"
    if not path.exists():
        return {}
    counts: dict[str, dict[str, int]] = json.loads(path.read_text())["object_counts"]
    return counts


def ranked_members(kinds: Iterable[str], context: str | None, room: str | None, pictured: frozenset[str],
                   prototypes: tuple[str, ...] = ()) -> list[str]:
    """The kinds a class covers that the library draws (``pictured``), most fitting first for the setting (module
    docstring): the class word's ``prototypes`` (:data:`~app.language.lexicon.CLASS_PROTOTYPES`) in their order,
    the named room's usual objects in their order, then seen in ``context``, then seen at all, then by name."""
    usual = lx.SETTING_OBJECTS.get(room or "", ())
    seen = _seen_in_context()

    def preference(label: str) -> tuple[int, int, int, int, str]:
        first = prototypes.index(label) if label in prototypes else len(prototypes)
        in_room = usual.index(label) if label in usual else len(usual)
        counts = seen.get(label, {})
        return first, in_room, -(counts.get(context, 0) if context else 0), -sum(counts.values()), label

    return sorted((k for k in set(kinds) if k in pictured), key=preference)


def members_to_draw(ranked: list[str], count: int) -> list[str]:
    """``count`` members (at most :data:`MAX_MEMBERS`): each kind once in rank order, then again from the top."""
    n = min(count, MAX_MEMBERS)
    return [ranked[i % len(ranked)] for i in range(n)] if ranked else []
