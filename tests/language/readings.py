"""What the language stage reads from a sentence, in the shapes the audit tests compare: labels with their
counts, relations as (agent label, relation, theme label), and the words not drawn with their reasons."""

from __future__ import annotations

from collections import Counter

from app.language import parse_description


def counts(text: str) -> Counter[str]:
    return Counter(e.label for e in parse_description(text).entities)


def relations(text: str) -> set[tuple[str, str, str]]:
    d = parse_description(text)
    label = {e.id: e.label for e in d.entities}
    return {(label[f.agent], f.relation.value, label[f.theme]) for f in d.frames}


def not_drawn(text: str) -> dict[str, str]:
    return {n.word: n.why for n in parse_description(text).not_drawn}
