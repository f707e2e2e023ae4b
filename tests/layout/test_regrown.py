"""A placement a smaller attempt found (the retries shrink every object when one relation fails at full size) is
grown back towards the prior's sizes as far as its relations, the ground band and the canvas allow: the scene is
not drawn small in a corner because one relation needed room once."""

from __future__ import annotations

import pytest

from app.language.model import Description, Relation
from app.layout import placement
from app.layout.model import Layout
from app.layout.placement import ground_band, plan_layout
from app.layout.relation_groups import VERTICAL
from app.layout.sizing import SIZE_GAMMA
from tests.layout.layout_helpers import describe

#: Own scenes whose every relation holds at full size and at 0.55 of it.
SCENES = {
    "two cakes in a kitchen": describe([("a", "cake"), ("b", "cake")], [], context="indoor"),
    "an elephant next to a bowl": describe([("e", "elephant"), ("b", "bowl")], [("e", Relation.NEXT_TO, ("b",), 0)],
                                           context="indoor"),
    "a dog in front of a sofa": describe([("d", "dog"), ("s", "sofa")], [("d", Relation.IN_FRONT_OF, ("s",), 0)],
                                         context="indoor"),
    "a giraffe on a suitcase": describe([("g", "giraffe"), ("s", "suitcase")], [("g", Relation.ON, ("s",), 0)],
                                        context="rural field"),
}
#: A truck beside a carriage beside a crowd: their feet spread down the road's band, which stops the growth.
ROAD = describe([("t", "truck"), ("c", "carriage"), ("p1", "person"), ("p2", "person"), ("p3", "person")],
                [("t", Relation.NEXT_TO, ("c",), 0), ("c", Relation.NEXT_TO, ("p1",), 0)], context="road")


def _plan_with(monkeypatch: pytest.MonkeyPatch, attempts: tuple[tuple[float, float], ...], d: Description,
               seed: int) -> Layout:
    monkeypatch.setattr(placement, "ATTEMPTS", attempts)
    return plan_layout(d, seed=seed)


def _assert_drawable(lay: Layout, d: Description) -> None:
    """Every relation held, every box on the canvas, every ground object's foot in its ground band."""
    assert all(r.satisfied for r in lay.relations), lay.relations
    lifted = {fr.agent for fr in d.frames if fr.relation in VERTICAL}
    for o in lay.objects:
        x, y, w, h = o.box
        assert min(x, y) >= -1e-9 and max(x + w, y + h) <= 1 + 1e-9, o
        if o.id not in lifted:
            top, _, bottom = ground_band(lay.context, o.label)
            assert top - 1e-6 <= y + h <= bottom + 1e-6, o


@pytest.mark.parametrize("seed", range(2))
@pytest.mark.parametrize("name", list(SCENES))
def test_a_placement_found_at_a_smaller_scale_is_grown_back(monkeypatch: pytest.MonkeyPatch, name: str,
                                                            seed: int) -> None:
    d = SCENES[name]
    full = _plan_with(monkeypatch, ((1.0, SIZE_GAMMA),), d, seed)
    small = _plan_with(monkeypatch, ((0.55, SIZE_GAMMA),), d, seed)
    _assert_drawable(small, d)
    for o in small.objects:  # not left at 0.55 of the prior's size
        assert o.box[2] >= 0.9 * full.object(o.id).box[2], (o, full.object(o.id))


def test_the_growth_stops_where_the_ground_band_ends(monkeypatch: pytest.MonkeyPatch) -> None:
    full = _plan_with(monkeypatch, ((1.0, SIZE_GAMMA),), ROAD, 1)
    small = _plan_with(monkeypatch, ((0.55, SIZE_GAMMA),), ROAD, 1)
    _assert_drawable(small, ROAD)
    ratios = [o.box[2] / full.object(o.id).box[2] for o in small.objects]
    assert max(ratios) - min(ratios) < 1e-6  # grown as a whole
    assert 0.6 < ratios[0] < 0.95  # grown, but not to full size: the crowd's feet would leave the road


def test_the_retries_draw_a_scene_that_needed_one_at_a_size_a_viewer_sees() -> None:
    """"A potted plant next to a laptop on a table": at seed 0 only the last attempt (0.55 of the sizes,
    compressed) met both relations; the scene was drawn in the middle third of the canvas."""
    d = describe([("p", "potted plant"), ("l", "laptop"), ("t", "table")],
                 [("p", Relation.NEXT_TO, ("l",), 0), ("l", Relation.ON, ("t",), 0)], context="indoor")
    lay = plan_layout(d, seed=0)
    _assert_drawable(lay, d)
    left = min(o.box[0] for o in lay.objects)
    right = max(o.box[0] + o.box[2] for o in lay.objects)
    assert right - left >= 0.6, lay.objects
