"""Entities, labels, reference, relations and contexts of the description parser."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language import MAX_TEXT_CHARS, Relation, parse_description, parse_descriptions
from app.language.lexicon import MAX_COUNT


def triples(text: str) -> set[tuple[str, str, str]]:
    d = parse_description(text)
    return {(f.agent, f.relation.value, "+".join(f.themes)) for f in d.frames}


def labels(text: str) -> list[str]:
    return [e.label for e in parse_description(text).entities]


@pytest.mark.parametrize(
    ("phrase", "relation"),
    [
        ("in front of", Relation.IN_FRONT_OF),
        ("in back of", Relation.BEHIND),
        ("behind", Relation.BEHIND),
        ("to the left of", Relation.LEFT_OF),
        ("at the left of", Relation.LEFT_OF),
        ("on the left side of", Relation.LEFT_OF),
        ("at the left side of", Relation.LEFT_OF),
        ("to the right of", Relation.RIGHT_OF),
        ("on the right of", Relation.RIGHT_OF),
        ("at the right side of", Relation.RIGHT_OF),
        ("on top of", Relation.ON),
        ("on", Relation.ON),
        ("on the side of", Relation.NEXT_TO),
        ("next to", Relation.NEXT_TO),
        ("beside", Relation.NEXT_TO),
        ("by", Relation.NEXT_TO),
        ("near", Relation.NEAR),
        ("close to", Relation.NEAR),
        ("beneath", Relation.UNDER),
        ("underneath", Relation.UNDER),
        ("below", Relation.BELOW),
        ("under", Relation.UNDER),
        ("over", Relation.ABOVE),
        ("above", Relation.ABOVE),
        ("across from", Relation.NEAR),
        ("inside", Relation.IN),
        ("within", Relation.IN),
        ("in", Relation.IN),
        ("around", Relation.AROUND),
    ],
)
def test_relation_phrasings(phrase: str, relation: Relation):
    assert triples(f"The cat is {phrase} the box.") == {("cat_1", relation.value, "box_1")}


@pytest.mark.parametrize(
    "text",
    [
        "A cat sits in front of a box.",
        "A cat sitting in front of a box.",
        "A cat that is in front of a box.",
        "There is a cat in front of a box.",
        "A cat in front of a box.",
        "The cat was placed in front of the box.",
    ],
)
def test_copulas_participles_verbs_attach(text: str):
    assert triples(text) == {("cat_1", "in_front_of", "box_1")}


def test_there_is_keeps_the_verb():
    (f,) = parse_description("There is a cat on the bed").frames
    assert (f.agent, f.verb, f.relation, f.theme) == ("cat_1", "is", Relation.ON, "bed_1")


def test_surrounding_and_surrounded_by():
    # several things round one are each near it: one box can enclose it, two cannot without hiding it
    assert triples("Trees surrounding a house.") == {("tree_1", "near", "house_1"), ("tree_2", "near", "house_1")}
    assert triples("A house surrounded by a fence.") == {("fence_1", "around", "house_1")}


def test_between_two_themes():
    d = parse_description("The cat is between the dog and the tree.")
    (f,) = d.frames
    assert f.relation is Relation.BETWEEN and f.themes == ("dog_1", "tree_1")
    assert len(f.theme_properties) == 2


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("a couch", "sofa"),
        ("a settee", "sofa"),
        ("a sofa", "sofa"),
        ("a puppy", "dog"),
        ("a doggy", "dog"),
        ("a kitten", "cat"),
        ("a kitty", "cat"),
        ("an aeroplane", "airplane"),
        ("a plane", "airplane"),
        ("a jet", "airplane"),
        ("a motor bike", "motorcycle"),
        ("a motorbike", "motorcycle"),
        ("a bike", "bicycle"),
        ("a television", "tv"),
        ("a tv", "tv"),
        ("an automobile", "car"),
        ("a lady", "woman"),
        ("a woman", "woman"),
        ("a guy", "man"),
        ("a kid", "child"),
        ("a child", "child"),
        ("a teddy bear", "teddy bear"),
        ("a potted plant", "potted plant"),
        ("a dining table", "dining table"),
        ("a fire hydrant", "fire hydrant"),
        ("a traffic light", "traffic light"),
        ("a stop sign", "stop sign"),
        ("a cell phone", "cell phone"),
        ("a hot dog", "hot dog"),
        ("a tennis racket", "tennis racket"),
    ],
)
def test_labels_and_synonyms(text: str, label: str):
    assert labels(text + " is next to a box") == [label, "box"]


def test_multiword_ids_and_lemmas():
    d = parse_description("Two teddy bears sit by the fire hydrants.")
    assert [e.id for e in d.entities] == ["teddy_bear_1", "teddy_bear_2", "fire_hydrant_1", "fire_hydrant_2"]


def test_counts_make_entities():
    d = parse_description("Two dogs and three birds are on a couch.")
    assert [e.id for e in d.entities] == ["dog_1", "dog_2", "bird_1", "bird_2", "bird_3", "sofa_1"]
    assert len(d.frames) == 5 and {f.theme for f in d.frames} == {"sofa_1"}
    assert len(parse_description("A couple of cats.").entities) == 2


def test_too_many_of_one_object_is_capped():
    d = parse_description("1000 dogs on a sofa")
    assert [e.label for e in d.entities].count("dog") == MAX_COUNT and d.counts[0].capped


def test_definite_reference_and_new_entities():
    d = parse_description("A dog is on a sofa. The dog is lovely. A dog is under the sofa.")
    assert [e.id for e in d.entities] == ["dog_1", "sofa_1", "dog_2"]
    assert triples("A dog is on a sofa. The dog is next to a chair.") == {
        ("dog_1", "on", "sofa_1"),
        ("dog_1", "next_to", "chair_1"),
    }


def test_pronouns_resolve():
    assert triples("There is a sofa. A dog is on it.") == {("dog_1", "on", "sofa_1")}
    assert triples("There is a dog. It is on a sofa.") == {("dog_1", "on", "sofa_1")}
    got = triples("A man stands next to a woman. She is behind a car. He is near a tree.")
    assert got == {("man_1", "next_to", "woman_1"), ("woman_1", "behind", "car_1"), ("man_1", "near", "tree_1")}
    assert triples("A cat and a dog sit on a bed. They are next to a lamp.") >= {
        ("cat_1", "next_to", "lamp_1"),
        ("dog_1", "next_to", "lamp_1"),
    }
    assert triples("A toy horse with a teddy bear on top of it.") == {("teddy_bear_1", "on", "horse_1")}


def test_it_prefers_the_subject_of_the_sentence_before():
    assert triples("A cup is on a table. Another cup is next to it.") == {
        ("cup_1", "on", "table_1"), ("cup_2", "next_to", "cup_1")}
    assert triples("A cat is on the sofa. It is next to a dog.") == {
        ("cat_1", "on", "sofa_1"), ("cat_1", "next_to", "dog_1")}


def test_each_other():
    assert triples("a keyboard and a mouse sitting next to each other") == {("mouse_1", "next_to", "keyboard_1")}


def test_conjunctions_distribute():
    assert triples("A dog and a cat are under a table and a chair.") == {
        ("dog_1", "under", "table_1"),
        ("cat_1", "under", "table_1"),
        ("dog_1", "under", "chair_1"),
        ("cat_1", "under", "chair_1"),
    }


@pytest.mark.parametrize(
    ("text", "context"),
    [
        ("A dog in a room.", "indoor"),
        ("A dog on the beach.", "sea shore"),
        ("A car on a road.", "road"),
        ("A car on the street.", "road"),
        ("A horse in a field.", "rural field"),
        ("A cow on a farm.", "rural field"),
        ("A man in a city square.", "city plaza"),
        ("A man on a plaza.", "city plaza"),
        ("A woman shopping in town.", "city plaza"),
        ("A policeman in the city.", "city plaza"),
        # open ground and water with no backdrop of their own: the field's grass, the shore's water
        ("A fox in the woods.", "rural field"),
        ("A monkey in the jungle.", "rural field"),
        ("An elephant at the zoo.", "rural field"),
        ("A girl on a tennis court.", "rural field"),
        ("A swan on a pond.", "sea shore"),
        ("A ferry in the harbour.", "sea shore"),
        ("A boy in a skate park.", "city plaza"),
        ("A puppy rolling in the grass.", "rural field"),
        ("A man next to a dog.", None),
    ],
)
def test_contexts_are_not_entities(text: str, context: str | None):
    d = parse_description(text)
    assert d.context == context
    assert len(d.entities) == (1 if context else 2)
    assert d.frames == () or context is None


@pytest.mark.parametrize(
    ("text", "context"),
    [
        # a place named as elsewhere is not the setting: the next one named is, or none
        ("A sheep grazing on a hill outside the town.", "rural field"),  # (the hill's open ground)
        ("A horse on a meadow far outside of the city.", "rural field"),
        ("A canoe on a lake away from the city.", "sea shore"),
        ("A tractor driving out of town.", None),
        ("A tram in the city outside a museum.", "city plaza"),
    ],
)
def test_a_place_named_as_elsewhere_is_not_the_setting(text: str, context: str | None):
    assert parse_description(text).context == context


@pytest.mark.parametrize(
    ("text", "label", "count"),
    [
        # a setting word as a great many is no setting: "a sea of", "a mountain of"
        ("A sea of umbrellas.", "umbrella", 4),
        ("A mountain of books on a desk.", "book", 4),
        ("A forest of flags.", "flag", 4),
    ],
)
def test_a_setting_word_as_a_great_many_is_a_count(text: str, label: str, count: int):
    d = parse_description(text)
    assert d.context is None
    assert sum(e.label == label for e in d.entities) == count


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A fisherman rowing a small boat.", ("man_1", "in", "boat_1")),
        ("A girl paddles her kayak.", ("girl_1", "in", "boat_1")),
        ("Three sailors sail a ship.", ("person_3", "in", "ship_1")),
    ],
)
def test_who_works_a_boat_is_in_it(text: str, want: tuple[str, str, str]):
    assert want in triples(text)


def test_grass_eaten_is_no_setting():
    # grass is the field's where a thing is in it or on it, not where it is what is eaten
    assert parse_description("Two goats eating grass.").context is None
    assert [e.label for e in parse_description("Three zebra's eating grass.").entities] == ["zebra"] * 3


def test_drawn_hills_and_mountains_stay_objects():
    # the library draws them: "birds above a mountain" shows the mountain, not only a backdrop
    d = parse_description("A flock of birds above a mountain.")
    assert "mountain" in [e.label for e in d.entities]
    assert "hill" in [e.label for e in parse_description("Two cows on a hill.").entities]


def test_object_container_is_a_relation_not_a_context():
    d = parse_description("The chair is in the box.")
    assert [e.label for e in d.entities] == ["chair", "box"]
    assert triples("The chair is in the box.") == {("chair_1", "in", "box_1")}


def test_abstract_nouns_are_not_entities():
    d = parse_description("At the left side of the top of the car, on a sunny day, a dog sits in front of the car.")
    assert [e.label for e in d.entities] == ["car", "dog"]
    assert ("dog_2", "in_front_of", "car_1") not in triples("A dog at the front of a car.")
    assert triples("A dog at the front of a car.") == {("dog_1", "in_front_of", "car_1")}


def test_part_nouns_name_their_whole():
    assert triples("A cat laying on top of the hood of a car.") == {("cat_1", "on", "car_1")}
    assert triples("A cat sitting on a toilet seat.") == {("cat_1", "on", "toilet_1")}
    # the mattress of a bed is the bed (the library has no mattress: the laptops were laid out on an undrawn box)
    assert triples("Three laptops lie on the mattress of a bunk bed.") == {
        ("laptop_1", "on", "bed_1"), ("laptop_2", "on", "bed_1"), ("laptop_3", "on", "bed_1")}


def test_relation_to_backdrop_is_dropped():
    d = parse_description("A bird in the sky above a tree.")
    assert [e.label for e in d.entities] == ["bird", "tree"]
    assert triples("A bird in the sky above a tree.") == {("bird_1", "above", "tree_1")}


@pytest.mark.parametrize("text", ["", "   ", "\n\t"])
def test_empty_is_input_error(text: str):
    with pytest.raises(SketchbotInputError, match="empty"):
        parse_description(text)


def test_too_long_is_refused_unparsed(monkeypatch):
    import app.language.parser as parser

    def boom(*_: object) -> None:
        raise AssertionError("the model must not be called for an over-long text")

    monkeypatch.setattr(parser, "load_nlp", boom)
    with pytest.raises(SketchbotInputError, match=str(MAX_TEXT_CHARS)):
        parse_description("a dog " * (MAX_TEXT_CHARS // 5))


@pytest.mark.parametrize("text", ["the weather is mild", "it is a beautiful day", "left, right, top!", "42"])
def test_no_drawable_object(text: str):
    with pytest.raises(SketchbotInputError, match="no drawable object"):
        parse_description(text)


def test_batch_keeps_order_and_errors_in_place():
    out = parse_descriptions(["a dog next to a cat", "", "the foreground", "a cup on a table",
                              "x" * (MAX_TEXT_CHARS + 1)])
    assert len(out) == 5
    assert [type(o).__name__ for o in out] == [
        "Description", "SketchbotInputError", "SketchbotInputError", "Description", "SketchbotInputError"
    ]
    assert out[3].entities[0].label == "cup"  # type: ignore[union-attr]
    single = parse_description("a dog next to a cat")
    assert out[0] == single


def test_original_text_kept_and_to_dict():
    text = "A  dog   on a sofa."
    d = parse_description(text)
    assert d.text == text
    data = d.to_dict()
    assert data["frames"][0]["relation"] == "on"
    assert data["entities"][0]["id"] == "dog_1"


def test_fronted_relations():
    assert triples("On the sofa sits a cat.") == {("cat_1", "on", "sofa_1")}
    assert triples("Next to the tree is a bench.") == {("bench_1", "next_to", "tree_1")}


def test_a_new_clause_after_and_is_not_a_theme():
    assert triples("A cat to the left of a dog and a bird on top of the dog.") == {
        ("cat_1", "left_of", "dog_1"),
        ("bird_1", "on", "dog_1"),
    }


def test_anaphoric_one_and_relative_clause():
    d = parse_description("a red ball and a blue one on a table")
    assert [(e.id, e.properties) for e in d.entities] == [("ball_1", ("red",)), ("ball_2", ("blue",)), ("table_1", ())]
    assert triples("The dog is to the right of the cat, which is under the table.") == {
        ("dog_1", "right_of", "cat_1"),
        ("cat_1", "under", "table_1"),
    }


def test_verb_relation_and_possessive_side():
    assert triples("A man riding a horse.") == {("man_1", "on", "horse_1")}
    assert triples("A dog with a cat to its left.") == {("cat_1", "left_of", "dog_1")}


def test_possessives():
    assert triples("A cat with a hat on its head.") == {("hat_1", "on", "cat_1")}
    assert triples("A woman sits next to her dog.") == {("woman_1", "next_to", "dog_1")}
    assert labels("A bird with red eyes on a branch of a tree.") == ["bird", "tree"]
