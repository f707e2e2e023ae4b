"""What is in a container is drawn inside it, so the scene scale is set by its contained size: the scale had been
fitted to the content standing on its own (a bus, an elephant), the container the content was then shrunk into
was drawn at that scale, and the whole scene was a speck (a suitcase 0.1 of the canvas high with a bus in it)."""

from __future__ import annotations

import pytest

from app.language.model import Relation
from app.layout import plan_layout
from app.layout.sizing import CONTAINED_SHARE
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

