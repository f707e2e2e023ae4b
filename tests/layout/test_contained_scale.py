"""What is in a container is drawn inside it, so the scene scale is set by its contained size: the scale had been
fitted to the content standing on its own (a bus, an elephant), the container the content was then shrunk into
was drawn at that scale, and the whole scene was a speck (a suitcase 0.1 of the canvas high with a bus in it)."""

from __future__ import annotations

import pytest

from app.language.model import Relation
from app.layout import plan_layout
from app.layout.sizing import CONTAINED_SHARE, packed_width
from app.pipeline import Pipeline
from tests.layout.layout_helpers import describe

#: (content, container): contents much larger than their container
ODD_CONTAINERS = [("bus", "suitcase"), ("horse", "bucket"), ("elephant", "box"), ("person", "bowl")]


@pytest.mark.parametrize("seed", range(2))
@pytest.mark.parametrize(("content", "container"), ODD_CONTAINERS)
def test_a_container_is_drawn_as_large_as_it_is_alone(content: str, container: str, seed: int) -> None:
    alone = plan_layout(describe([("b", container)], []), seed=seed).object("b").box
    lay = plan_layout(describe([("a", content), ("b", container)], [("a", Relation.IN, ("b",), 0)]), seed=seed)
    assert all(r.satisfied for r in lay.relations), lay.relations
    a, b = lay.object("a").box, lay.object("b").box
    # (the old scale made these 0.1 - 0.2 of the container's height alone)
    assert b[3] >= 0.8 * alone[3], (b, alone)
    assert a[2] <= CONTAINED_SHARE * b[2] + 1e-9 and a[3] <= CONTAINED_SHARE * b[3] + 1e-9



@pytest.mark.parametrize("seed", range(2))
@pytest.mark.parametrize(("text", "n", "container"), [
    ("Three pears lie in a basket.", 3, "basket_1"),
    ("Two kittens in a cardboard box.", 2, "box_1"),
    ("Four eggs in a bowl.", 4, "bowl_1"),
    ("Some tennis balls in a bucket.", 2, "bucket_1"),
])
def test_several_things_in_one_container_fit_it_side_by_side(text: str, n: int, container: str, seed: int) -> None:
    # each had been fitted to the container alone, so the three lay across and beyond it
    _, lay = Pipeline().plan(text, seed)
    assert all(r.satisfied for r in lay.relations), lay.relations
    loads = [r.agent for r in lay.relations if r.relation == Relation.IN and r.themes == (container,)]
    assert len(loads) >= n, lay.relations
    b = lay.object(container).box
    row = packed_width([lay.object(k).box[2] for k in loads])
    assert row <= CONTAINED_SHARE * b[2] + 1e-9, (row, b)
