"""Readings of the eighth round of the issue-12 language audit, on descriptions of the unexpected (ordinary caption
syntax with an object word swapped for another COCO category): a multiword object name that says how a worn thing
looks ("a traffic light soccer jersey"), the setting said by the open sky, by a room's floor covering or by the
word "indoor", and by the grass a place is covered with. Own sentences, each read wrongly before; parsed with the
library's labels, as the pipeline parses them."""

from __future__ import annotations

from collections import Counter

import pytest

from app.language import parse_description
from tests.language.library_labels import PICTURED


def counts(text: str) -> Counter[str]:
    return Counter(e.label for e in parse_description(text, pictured=PICTURED).entities)


def relations(text: str) -> set[tuple[str, str, str]]:
    d = parse_description(text, pictured=PICTURED)
    label = {e.id: e.label for e in d.entities}
    return {(label[f.agent], f.relation.value, label[f.theme]) for f in d.frames}


@pytest.mark.parametrize(("text", "want"), [
    # a multiword object name before a worn thing is how the worn thing looks: no traffic light, no teddy bear
    ("A man in a traffic light soccer jersey kicking a ball.", {"man": 1, "ball": 1}),
    ("A girl in a teddy bear costume.", {"girl": 1}),
    ("A dog wearing a hot dog costume on a bench.", {"dog": 1, "bench": 1}),
    ("A cow in a fire hydrant sweater.", {"cow": 1}),
])
def test_a_multiword_name_before_a_worn_thing_is_its_pattern(text, want):
    assert counts(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # the same names before a thing that is not worn stay things, or the things held
    ("A boy holding a teddy bear.", {"boy": 1, "teddy bear": 1}),
    ("A hot dog on a plate next to a fire hydrant.", {"hot dog": 1, "plate": 1, "fire hydrant": 1}),
])
def test_a_multiword_name_before_no_worn_thing_stays_a_thing(text, want):
    assert counts(text) == want
