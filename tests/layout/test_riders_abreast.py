"""Riders side by side ride the same way (visual audit, round 3: "two men riding horses next to each other" turned
each man to the other, and the horses stood nose to nose, their heads overlapping); riders the text turns to each
other keep their sides."""

from __future__ import annotations

import pytest

from app.language.model import Description, Entity, Facing, Relation, RelationFrame
from app.layout.placement import plan_layout
from app.pipeline import Pipeline

ABREAST = [
    ("a man on a horse next to a woman on a horse", ["man_1", "woman_1", "horse_1", "horse_2"]),
    ("two boys riding bicycles next to each other", ["boy_1", "boy_2", "bicycle_1", "bicycle_2"]),
    ("two cowboys on horses beside each other", ["man_1", "man_2", "horse_1", "horse_2"]),
]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(("text", "ids"), ABREAST)
@pytest.mark.parametrize("seed", range(3))
def test_riders_side_by_side_face_one_way(pipeline: Pipeline, text: str, ids: list[str], seed: int) -> None:
    _, lay = pipeline.plan(text, seed)
    sides = {lay.object(i).facing for i in ids}
    assert len(sides) == 1 and None not in sides, (text, seed, [(i, lay.object(i).facing) for i in ids])


def _two_riders(facings: tuple[Facing, ...]) -> Description:
    return Description(
        text="a man on a horse next to a woman on a horse",
        entities=(Entity("man_1", "man", "man"), Entity("horse_1", "horse", "horse"),
                  Entity("woman_1", "woman", "woman"), Entity("horse_2", "horse", "horse")),
        frames=(RelationFrame("man_1", Relation.ON, ("horse_1",), "on"),
                RelationFrame("woman_1", Relation.ON, ("horse_2",), "on"),
                RelationFrame("man_1", Relation.NEXT_TO, ("woman_1",), "next to")),
        facings=facings)


@pytest.mark.parametrize("seed", range(3))
def test_riders_said_to_face_each_other_keep_their_sides(seed: int) -> None:
    said = (Facing("man_1", "woman_1"), Facing("woman_1", "man_1"))
    lay = plan_layout(_two_riders(said), seed=seed)
    man, woman = lay.object("man_1"), lay.object("woman_1")
    assert man.facing != woman.facing and man.facing is not None
    left, right = sorted((man, woman), key=lambda o: o.box[0])
    assert (left.facing, right.facing) == ("right", "left")
    assert lay.object("horse_1").facing == man.facing and lay.object("horse_2").facing == woman.facing
