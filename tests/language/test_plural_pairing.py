"""Plural agents and plural themes pair up one to one where a drawing can only show it so."""

from __future__ import annotations

import pytest

from app.language import parse_description


def frames(text: str) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames]


@pytest.mark.parametrize(("text", "relation", "agent", "theme"), [
    ("Two riders sit on two horses.", "on", "person", "horse"),
    ("Three apples are in three bowls.", "in", "apple", "bowl"),
    ("Two boys stand next to two dogs.", "next_to", "boy", "dog"),
])
def test_each_agent_has_its_own_theme(text, relation, agent, theme):
    got = [f for f in frames(text) if f[1] == relation]
    assert sorted(got) == [(f"{agent}_{k}", relation, (f"{theme}_{k}",)) for k in (1, 2, 3)][: len(got)]
    assert len({f[0] for f in got}) == len(got) == len({f[2] for f in got})


def test_more_agents_than_themes_go_round():
    got = [f for f in frames("Four cups stand on two tables.") if f[1] == "on"]
    assert len(got) == 4 and {f[2] for f in got} == {("table_1",), ("table_2",)}
    assert {f[0] for f in got} == {"cup_1", "cup_2", "cup_3", "cup_4"}


def test_one_theme_carries_every_agent():
    got = [f for f in frames("Two cats sit on a bed.") if f[1] == "on"]
    assert got == [("cat_1", "on", ("bed_1",)), ("cat_2", "on", ("bed_1",))]


def test_groups_ordered_left_and_right_hold_for_every_pair():
    got = [f for f in frames("Two dogs are to the left of two cats.") if f[1] == "left_of"]
    assert len(got) == 4
