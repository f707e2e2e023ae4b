"""Riders, holders and sleepers when more relations are involved (issue 12, "interactions that need contact"):
"on" a mount right after a person is that person's, though the person is another phrase's theme; a plural of
things in the hand held by several people is one for each; a participle hung on a sofa is the sleeper's; what a
sleeper is "with" is in the hand. Sentences of our own."""

from __future__ import annotations

from collections import Counter

import pytest

from app.language import parse_description


def relations(text: str) -> set[tuple[str, str, tuple[str, ...]]]:
    return {(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames}


@pytest.mark.parametrize(
    ("text", "rider", "mount"),
    [
        ("A dog next to a woman on a horse.", "woman_1", "horse_1"),
        ("A cat sits beside a boy on a bicycle.", "boy_1", "bicycle_1"),
        ("A girl on a bike next to a boy on a bike.", "boy_1", "bicycle_2"),
        ("A man on a scooter to the left of a child on a skateboard.", "child_1", "skateboard_1"),
    ],
)
def test_on_a_mount_right_after_a_person_is_that_persons(text: str, rider: str, mount: str) -> None:
    got = relations(text)
    assert (rider, "on", (mount,)) in got, got
    assert not any(r == "on" and t == (mount,) and a != rider for a, r, t in got), got


def test_on_a_bed_after_a_theme_keeps_its_reading() -> None:
    # a bed is no mount: "a cat next to a man on a bed" stays the parse's reading it had (the cat on the bed)
    assert ("cat_1", "on", ("bed_1",)) in relations("A cat next to a man on a bed.")


@pytest.mark.parametrize(
    ("text", "holders", "thing"),
    [
        ("Two boys with umbrellas.", ["boy_1", "boy_2"], "umbrella"),
        ("Three women holding cups.", ["woman_1", "woman_2", "woman_3"], "cup"),
        ("A man and a woman holding umbrellas.", ["man_1", "woman_1"], "umbrella"),
        ("Four girls holding balloons.", ["girl_1", "girl_2", "girl_3", "girl_4"], "balloon"),
        ("Three men carrying boxes down the street.", ["man_1", "man_2", "man_3"], "box"),
        ("A woman and a girl holding flowers.", ["woman_1", "girl_1"], "flower"),
    ],
)
def test_things_in_the_hand_of_several_holders_are_one_each(text: str, holders: list[str], thing: str) -> None:
    d = parse_description(text)
    labels = {e.id: e.label for e in d.entities}
    assert Counter(labels.values())[thing] == len(holders), labels
    held = [(f.agent, f.themes[0]) for f in d.frames if labels[f.agent] == thing]
    assert sorted(h for _, h in held) == sorted(holders), held  # each holder holds one
    assert len({t for t, _ in held}) == len(held), held  # and each thing is in one hand


@pytest.mark.parametrize(
    ("text", "thing", "n"),
    [
        ("Three women holding two cups.", "cup", 2),  # a count said stays
        ("A woman holding cups.", "cup", 2),  # one holder: a plural's own count
        ("Two boys next to dogs.", "dog", 2),  # not held
    ],
)
def test_a_count_of_its_own_or_one_holder_keeps_the_plural_count(text: str, thing: str, n: int) -> None:
    assert Counter(e.label for e in parse_description(text).entities)[thing] == n


def test_fewer_things_than_holders_are_each_in_one_hand() -> None:
    d = parse_description("Three women holding two cups.")
    held = [(f.agent, f.themes[0]) for f in d.frames if f.agent.startswith("cup")]
    assert sorted(held) == [("cup_1", ("woman_1")), ("cup_2", "woman_2")], held


def test_a_thing_said_once_is_the_nearest_holders() -> None:
    got = relations("A man and a woman holding an umbrella.")
    assert ("umbrella_1", "above", ("woman_1",)) in got and ("umbrella_1", "above", ("man_1",)) not in got


@pytest.mark.parametrize(
    ("text", "thing", "person", "seat"),
    [
        ("A woman lying on a sofa reading a book.", "book_1", "woman_1", "sofa_1"),
        ("An old man on a bench eating a sandwich.", "sandwich_1", "man_1", "bench_1"),
    ],
)
def test_a_participle_hung_on_a_seat_is_the_sitters(text: str, thing: str, person: str, seat: str) -> None:
    got = relations(text)
    assert (thing, "next_to", (person,)) in got, got
    assert not any(seat in (a, *t) and thing in (a, *t) for a, _, t in got), got


@pytest.mark.parametrize(
    ("text", "thing", "person"),
    [
        ("A girl sleeping on the sofa with a teddy bear.", "teddy_bear_1", "girl_1"),
        ("A man lying on a bed with a book.", "book_1", "man_1"),
    ],
)
def test_what_a_sleeper_is_with_is_in_the_hand(text: str, thing: str, person: str) -> None:
    d = parse_description(text)
    assert [(f.themes, f.verb) for f in d.frames if f.agent == thing] == [((person,), "holding")], d.frames


def test_what_a_sleeper_lies_with_that_is_not_held_stays_on_the_bed() -> None:
    got = relations("A dog lying on a bed with cushions.")
    assert ("cushion_1", "on", ("bed_1",)) in got
