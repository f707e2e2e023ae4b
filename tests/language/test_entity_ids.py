"""One scheme for the ids of new entities: descriptions and added objects number them the same way."""

from __future__ import annotations

from app.language import parse_description, parse_edit
from app.language.model import next_entity_id


def test_numbered_per_label_from_one():
    assert next_entity_id("dog", []) == "dog_1"
    assert next_entity_id("dog", ["dog_1", "cat_1", "cat_2"]) == "dog_2"
    assert next_entity_id("teddy bear", ["teddy_bear_1"]) == "teddy_bear_2"


def test_one_more_than_the_highest_so_a_gap_is_not_refilled():
    assert next_entity_id("dog", ["dog_3", "dog_1"]) == "dog_4"


def test_only_ids_of_that_label_count():
    taken = ["hot_dog_5", "dog_x", "dog_", "dogs_9", "dog_\u0663"]  # \u0663: an Arabic-Indic three
    assert next_entity_id("dog", taken) == "dog_1"


def test_a_description_and_an_add_continue_one_numbering():
    scene = parse_description("Two dogs sit next to a cat. A dog is on the sofa.").entities
    assert [e.id for e in scene if e.label == "dog"] == ["dog_1", "dog_2", "dog_3"]
    added = parse_edit("add two dogs", scene).new_entities
    assert [e.id for e in added] == ["dog_4", "dog_5"]
    with_gap = [e for e in scene if e.id != "dog_2"]  # dog_2 removed
    assert parse_edit("add a dog", with_gap).new_entity.id == "dog_4"
