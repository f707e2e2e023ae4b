"""A load on an odd support rests on the support's top: the support grown to carry it (a horse on a laptop) makes
a stack that must still fit the canvas, or the load's foot sinks down the support and the drawing shows it
standing in front of the support, not on it."""

from __future__ import annotations

import pytest

from app.language.model import Entity, Relation
from app.layout import plan_layout
from app.layout.drm import Constraint
from app.layout.kinds import SUPPORT_DEPTH
from app.layout.sizing import CHAIN_FILL, MIN_VISIBLE_SIDE, stack_fitted
from tests.layout.layout_helpers import describe

#: (load, support): large things on small ones with no seat or back to sink into (not in SUPPORT_DEPTH), each
#: support grown 2 - 5 times to carry its load
ODD_STACKS = [("horse", "laptop"), ("elephant", "book"), ("giraffe", "suitcase"), ("bear", "bottle")]


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize(("load", "support"), ODD_STACKS)
def test_a_load_on_an_odd_support_rests_on_its_top(load: str, support: str, seed: int) -> None:
    assert support not in SUPPORT_DEPTH
    lay = plan_layout(describe([("a", load), ("b", support)], [("a", Relation.ON, ("b",), 0)]), seed=seed)
    assert all(r.satisfied for r in lay.relations), lay.relations
    a, b = lay.object("a").box, lay.object("b").box
    assert all(v >= -1e-9 for v in (*a, *b)) and a[1] + a[3] <= 1 + 1e-9 and b[1] + b[3] <= 1 + 1e-9
    # the foot near the support's top edge, not down its front (unfitted, these sank 0.7 - 0.95 of the
    # support's height; the room a load leaves above its support lets it sink a little)
    assert abs(a[1] + a[3] - b[1]) <= 0.4 * b[3], (a, b)


def test_a_stack_taller_than_the_canvas_allows_shrinks_as_a_whole() -> None:
    ents = [Entity(i, lab, lab, ()) for i, lab in (("a", "dog"), ("b", "banana"), ("c", "cat"))]
    on = [Constraint("a", Relation.ON, ("b",), 0)]
    sizes = {"a": (0.6, 0.7), "b": (0.4, 0.6), "c": (0.3, 0.3)}
    out = stack_fitted(sizes, ents, on)
    assert out["a"][1] + out["b"][1] == pytest.approx(CHAIN_FILL)
    for k in sizes:  # proportions kept, the cat beside them too
        assert out[k][0] / sizes[k][0] == pytest.approx(out["a"][1] / sizes["a"][1])
    assert stack_fitted(sizes, ents, []) == sizes  # no stack: nothing to fit
    # never below recognisable: a tiny third object stops the shrinking there
    tiny = {**sizes, "c": (MIN_VISIBLE_SIDE, MIN_VISIBLE_SIDE)}
    assert stack_fitted(tiny, ents, on) == tiny
