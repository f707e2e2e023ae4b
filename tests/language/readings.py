"""What the language stage reads from a sentence, in the shapes the audit tests compare: labels with their
counts, relations as (agent label, relation, theme label), the words not drawn with their reasons, and what is held
by whom. ``pictured``: the labels the library draws, as the pipeline passes them (None: the parser's own lexicon);
the audits of the unexpected bind it with :func:`functools.partial`."""

from __future__ import annotations

from collections import Counter
from collections.abc import Collection

from app.language import parse_description


def counts(text: str, pictured: Collection[str] | None = None) -> Counter[str]:
    return Counter(e.label for e in parse_description(text, pictured=pictured).entities)


def relations(text: str, pictured: Collection[str] | None = None) -> set[tuple[str, str, str]]:
    d = parse_description(text, pictured=pictured)
    label = {e.id: e.label for e in d.entities}
    return {(label[f.agent], f.relation.value, label[f.theme]) for f in d.frames}


def not_drawn(text: str, pictured: Collection[str] | None = None) -> dict[str, str]:
    return {n.word: n.why for n in parse_description(text, pictured=pictured).not_drawn}


def held(text: str, pictured: Collection[str] | None = None) -> set[tuple[str, str]]:
    """(held thing's label, holder's label) of each frame of verb "holding"."""
    d = parse_description(text, pictured=pictured)
    label = {e.id: e.label for e in d.entities}
    return {(label[f.agent], label[f.theme]) for f in d.frames if f.verb == "holding"}
