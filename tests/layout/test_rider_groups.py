"""A rider and its mount are judged as one group (app.layout.predicates.check_relations): the rider's beside, near,
left / right of, in front of / behind another thing hold when they hold for the rider, the mount or the two
together; nothing else is judged so. And an umbrella held up does not hide its holder (a rider seated under it).
Boxes of our own."""

from __future__ import annotations

import pytest

from app.language.model import Description, Entity, Relation, RelationFrame
from app.layout.model import LayoutObject
from app.layout.placement import hidden_objects
from app.layout.predicates import check_relations, rider_mounts

#: A boy seated on a wide bicycle's middle; a hydrant beside the bicycle's left end, far from the boy's own box.
BOY = LayoutObject("boy_1", "boy", (0.52, 0.3, 0.08, 0.3), 2)
BICYCLE = LayoutObject("bicycle_1", "bicycle", (0.4, 0.45, 0.32, 0.25), 1)
HYDRANT = LayoutObject("fire_hydrant_1", "fire hydrant", (0.3, 0.55, 0.08, 0.15), 1)


def _satisfied(objects, frames) -> list[bool]:
    return [c.satisfied for c in check_relations(objects, frames)]


@pytest.mark.parametrize("relation", [Relation.NEXT_TO, Relation.RIGHT_OF])
def test_a_riders_relation_holds_for_the_rider_on_its_mount(relation: Relation) -> None:
    on = RelationFrame("boy_1", Relation.ON, ("bicycle_1",))
    beside = RelationFrame("boy_1", relation, ("fire_hydrant_1",))
    assert _satisfied([BOY, BICYCLE, HYDRANT], [on, beside]) == [True, True]
    # the rider alone is not beside it: without the mount the check says so
    assert _satisfied([BOY, BICYCLE, HYDRANT], [beside]) == [relation == Relation.RIGHT_OF]


def test_another_things_relation_to_a_rider_is_judged_by_the_group() -> None:
    frames = [RelationFrame("boy_1", Relation.ON, ("bicycle_1",)),
              RelationFrame("fire_hydrant_1", Relation.NEXT_TO, ("boy_1",))]
    assert _satisfied([BOY, BICYCLE, HYDRANT], frames) == [True, True]


def test_only_riders_on_mounts_are_grouped() -> None:
    # a cup on a table is no rider: beside the table is not beside the cup
    cup = LayoutObject("cup_1", "cup", (0.52, 0.4, 0.05, 0.05), 2)
    table = LayoutObject("table_1", "table", (0.4, 0.45, 0.32, 0.25), 1)
    frames = [RelationFrame("cup_1", Relation.ON, ("table_1",)),
              RelationFrame("cup_1", Relation.NEXT_TO, ("fire_hydrant_1",))]
    assert _satisfied([cup, table, HYDRANT], frames) == [True, False]
    assert rider_mounts(frames, {"cup_1": "cup", "table_1": "table"}) == {}


def test_above_a_rider_is_not_judged_by_the_mount() -> None:
    # above the bicycle (within 45 degrees of its centre), but not above the boy, beside his chest
    kite = LayoutObject("kite_1", "kite", (0.38, 0.36, 0.08, 0.08), 3)
    frames = [RelationFrame("boy_1", Relation.ON, ("bicycle_1",)),
              RelationFrame("kite_1", Relation.ABOVE, ("boy_1",))]
    assert _satisfied([BOY, BICYCLE, kite], frames) == [True, False]


def test_an_umbrella_held_up_does_not_hide_its_holder() -> None:
    # a seated woman under her umbrella: the umbrella's box covers most of hers, its canopy over her head
    woman = LayoutObject("woman_1", "woman", (0.45, 0.3, 0.125, 0.31), 2)
    umbrella = LayoutObject("umbrella_1", "umbrella", (0.39, 0.2, 0.19, 0.27), 3)
    frames = (RelationFrame("umbrella_1", Relation.ABOVE, ("woman_1",), verb="holding"),)
    entities = (Entity("woman_1", "woman", "a woman"), Entity("umbrella_1", "umbrella", "an umbrella"))
    held = Description("a woman holding an umbrella", entities, frames)
    assert hidden_objects([woman, umbrella], held, frozenset()) == []
    # an umbrella that only hangs over her (no one holds it) hides her as much as any box would
    hanging = Description("an umbrella above a woman", entities, (RelationFrame("umbrella_1", Relation.ABOVE,
                                                                                  ("woman_1",)),))
    assert hidden_objects([woman, umbrella], hanging, frozenset()) == ["woman_1"]
