"""Class words drawn as members ("animals in a meadow"), and compounds read by the part that has a picture
("a teacup", "a lamp stand", "a skate board"), never by an unrelated object."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.language import lexicon as lx
from app.language import parse_description
from app.language.members import MAX_MEMBERS, PLURAL_MEMBERS, ranked_members
from app.language.mentions import split_compound
from tests.language.library_labels import PICTURED

_CONTEXT_PRIORS = Path(__file__).resolve().parents[2] / "data" / "priors" / "context.json"


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text, pictured=PICTURED).entities]


def not_drawn(text: str) -> dict[str, str]:
    return {n.word: n.why for n in parse_description(text, pictured=PICTURED).not_drawn}


# ------------------------------------------------------------------------------------------- class words


@pytest.mark.parametrize(
    ("text", "word", "kinds", "others", "n"),
    [
        ("Many animals graze on a farm.", "animals", "animal", [], 4),  # many's preferred count
        ("Two pets sleep on a rug.", "pets", "pet", ["rug"], 2),
        ("An animal rests in the meadow.", "animal", "animal", [], 1),
        ("Animals on a hill.", "animals", "animal", ["hill"], PLURAL_MEMBERS),
        ("A bedroom full of furniture.", "furniture", "furniture", [], PLURAL_MEMBERS),  # a bare mass noun: several
        ("A tray of seafood.", "seafood", "seafood", ["tray"], PLURAL_MEMBERS),
        ("Twenty animals in a pen.", "animals", "animal", ["pen"], MAX_MEMBERS),
    ],
)
def test_a_class_word_with_no_member_named_is_drawn_as_members(text, word, kinds, others, n):
    d = parse_description(text, pictured=PICTURED)
    members = [e for e in d.entities if e.label not in others]
    assert len(members) == n
    assert all(e.label in lx.GENERIC_NOUNS[kinds] and e.label in PICTURED for e in members)
    # different kinds first
    assert len({e.label for e in members}) == min(n, len(ranked_members(lx.GENERIC_NOUNS[kinds], None, None, PICTURED)))
    drawn = ", ".join(e.label for e in members)
    assert not_drawn(text)[word] == f"a class of things, none named: drawn as {drawn}"
    assert sorted(e.label for e in d.entities if e.label in others) == sorted(others)


@pytest.mark.parametrize(
    ("text", "owner", "word"),
    [("A horse nibbles at its food.", "horse", "food"), ("A diver checks her gear.", "person", "gear"),
     ("The boy tidies his toys.", "boy", "toys")],
)
def test_a_class_word_a_named_thing_owns_is_not_drawn(text, owner, word):
    # "its food" is the horse's: the scene is the horse, not a horse with a pizza and a hot dog (a diver is a person)
    assert labels(text) == [owner]
    assert word in not_drawn(text)


def test_members_are_the_ones_the_setting_sees_most():
    # from the context priors: the animal seen most often in a field's captions, and in a room's
    seen = json.loads(_CONTEXT_PRIORS.read_text())["object_counts"]

    def most_seen(context: str) -> str:
        animals = [a for a in lx.GENERIC_NOUNS["animal"] if a in PICTURED]
        return min(animals, key=lambda a: (-seen.get(a, {}).get(context, 0), -sum(seen.get(a, {}).values()), a))

    assert labels("An animal in the pasture.") == [most_seen("rural field")]
    assert labels("An animal in the hallway.") == [most_seen("indoor")]
    assert most_seen("rural field") != most_seen("indoor")


def test_a_named_room_puts_its_usual_objects_first():
    assert labels("Furniture in a bedroom.")[:2] == list(lx.SETTING_OBJECTS["bedroom"])


@pytest.mark.parametrize(("text", "first"), [
    ("A puppy chasing a toy in the yard.", "ball"),
    ("Two toys on a bed.", "ball"),
    ("A baby surrounded by toys.", "ball"),
])
def test_a_class_word_with_prototypes_starts_with_them(text, first):
    """'a toy' is a ball or a teddy bear, not the kite the captions see most (of kite flying, not of toys)."""
    got = labels(text)
    assert first in got and "kite" not in got[:2], got


def test_members_are_the_same_every_time():
    text = "Various animals in a field near a fence."
    assert labels(text) == labels(text)


@pytest.mark.parametrize(
    ("text", "want", "word", "why"),
    [
        (
            "A tractor and some other vehicles.",
            ["tractor"],
            "vehicles",
            "a class of things, drawn as the tractor named",
        ),
        (
            "Animals everywhere. One of them is a goat.",
            ["goat"],
            "animals",
            "a class of things, drawn as the goat named",
        ),
        ("A lunch of fruit.", None, "lunch", "a class of things, drawn as the kinds named with it"),
        ("A shelf holds some items.", ["shelf"], "items", "too general to draw: name the items"),
    ],
)
def test_a_class_word_whose_member_or_narrower_class_is_named_is_not_drawn(text, want, word, why):
    if want is not None:
        assert labels(text) == want
    else:
        assert all(label in lx.GENERIC_NOUNS["fruit"] for label in labels(text))
    assert not_drawn(text)[word] == why


def test_a_class_word_drawn_as_members_takes_part_in_relations():
    d = parse_description("A boy feeds two pets.", pictured=PICTURED)
    pets = [e.id for e in d.entities if e.label != "boy"]
    assert len(pets) == 2
    assert {t for f in d.frames for t in f.themes} >= set(pets[:1])


# ----------------------------------------------------------------------------------------------- compounds


@pytest.mark.parametrize(
    ("word", "want"),
    [
        ("teacup", "cup"),  # read by its last part, as English compounds are
        ("firetruck", "truck"),
        ("bluebird", "bird"),
        ("catfish", "fish"),
        ("clockpost", "clock"),  # a support with no picture: the thing it holds
        ("seahorse", "seahorse"),  # a seahorse is no horse
        ("eggplant", "eggplant"),
        ("pancake", "pancake"),  # a picture of its own: as it is
        ("carpet", "carpet"),
    ],
)
def test_a_closed_compound_is_read_by_the_part_that_names_its_kind(word, want):
    assert split_compound(word, PICTURED) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A teacup on a saucer.", ["cup", "saucer"]),
        ("A boy with a skate board.", ["boy", "skateboard"]),  # one word spelt as two
        ("A kid goes skate boarding.", ["child", "skateboard"]),  # the activity's thing
        ("A tooth brush in a cup.", ["toothbrush", "cup"]),
        ("A clock post on a corner.", ["clock"]),
        ("Lamp stand beside a bed.", ["lamp", "bed"]),
        ("An old railcar on the tracks.", ["train"]),  # a railway car is the train, not a motor car
        ("A streetcar passes a bakery.", ["tram", "bakery"]),
    ],
)
def test_compounds_with_no_picture_are_drawn_as_the_thing_they_name(text, want):
    assert labels(text) == want


def test_a_thing_on_another_is_not_that_other_thing():
    # a bed sheet has no picture: reported missing by the scene, never drawn as a bed
    assert labels("A cat naps on a bed sheet.") == ["cat", "sheet"]


@pytest.mark.parametrize(
    ("text", "word"),
    [
        ("A hiker with camping gear by a tent.", "gear"),
        ("A truck full of heavy equipment.", "equipment"),
        ("Plastic containers on a shelf.", "containers"),
    ],
)
def test_a_class_too_vague_for_a_member_to_stand_for_is_not_drawn(text, word):
    assert not_drawn(text)[word] == f"too general to draw: name the {word}"


@pytest.mark.parametrize("word", ["aircraft", "pinaple", "snowball"])
def test_a_compound_is_not_split_into_an_unrelated_thing(word):
    # an aircraft is no boat, a mistyped pineapple no apple, a snowball no sports ball
    assert split_compound(word, PICTURED) == word


def test_members_are_drawn_from_the_pictures_the_scene_stage_passes_in():
    # the language stage reads no library: what a class word is drawn as comes from the labels it is given
    few = frozenset({"horse", "cow", "hill"})
    # three members for a plural, the two kinds with a picture first, then again from the top
    assert [e.label for e in parse_description("Animals on a hill.", pictured=few).entities] == [
        "horse", "cow", "horse", "hill"]
    # given no pictures at all, a class word has no member to stand for it and is reported, not drawn
    bare = parse_description("Animals near a bench.")
    assert [e.label for e in bare.entities] == ["bench"]
    assert "animals" in {n.word for n in bare.not_drawn}
