"""The box prior's calibrated fill (scenes drawn larger than the typical boxes, for IoU under an uncertain
centre) and the shift of a laid-out scene towards the heights the box prior gives its objects."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app.errors import SketchbotError
from app.language.model import Relation
from app.layout.drm import Constraint
from app.layout.ground import ground_band
from app.layout.placement import plan_layout, toward_learned_height
from app.layout.priors import FILL_GRID, BoxPrior, BoxTarget, SpatialPriors
from app.layout.sampler import PlacedObject
from app.layout.sizing import ROW_FILL, WIDEST_FILL, scene_scale
from scripts.train_priors import calibrate_fill, choose_fill, train_boxes
from tests.layout.layout_helpers import describe


def _item(relation: str, a: tuple[str, list[float]], b: tuple[str, list[float]], prompt: str = "") -> dict:
    return {"obj1": [a[0], a[1]], "obj2": [b[0], b[1]], "relation": relation, "prompt": prompt}


#: A kettle above a toaster, a mug beside a plate: boxes (x, y, w, h) of pictures nobody laid out for us.
FIXTURE = [
    _item("top", ("kettle", [0.3, 0.1, 0.3, 0.3]), ("toaster", [0.2, 0.45, 0.5, 0.4])),
    _item("next to", ("cup", [0.1, 0.5, 0.2, 0.2]), ("plate", [0.35, 0.45, 0.4, 0.3])),
]


def _priors(fill: float | None = None, boxes: dict | None = None) -> SpatialPriors:
    shipped = SpatialPriors.default()
    data = dict(boxes if boxes is not None else shipped.boxes.data)
    if fill is not None:
        data["fill"] = fill
    return SpatialPriors(shipped.data, {"aspects": shipped.drawn_aspects}, data)


def test_fill_defaults_to_one_and_is_checked() -> None:
    data = train_boxes(FIXTURE)
    assert BoxPrior(data).fill == 1.0  # data without a calibrated fill: the typical boxes as they are
    assert BoxPrior({**data, "fill": 1.2}).fill == 1.2
    with pytest.raises(SketchbotError, match="fill"):
        BoxPrior({**data, "fill": 3.0})
    assert FILL_GRID[0] == 1.0 and list(FILL_GRID) == sorted(FILL_GRID)
    # the shipped prior is calibrated (scripts/train_priors.py::calibrate_fill)
    assert SpatialPriors.default().boxes.fill in FILL_GRID


def test_a_larger_fill_draws_the_scene_larger_and_keeps_the_relation() -> None:
    d = describe([("mug", "cup"), ("t", "table")], [("mug", Relation.ON, ("t",), 0)])
    areas = {}
    for fill in (1.0, 1.3):
        lay = plan_layout(d, seed=0, priors=_priors(fill))
        assert all(r.satisfied for r in lay.relations)
        areas[fill] = sum(o.box[2] * o.box[3] for o in lay.objects)
    assert areas[1.3] > 1.2 * areas[1.0]


def test_fill_lets_out_the_widest_but_not_the_row_or_the_stack() -> None:
    # a small cat on a wide sofa: the widest cap (WIDEST_FILL of the width) is the one that binds
    wide = {"s": (2.0, 0.85), "c": (0.45, 0.3)}
    on_sofa = [Constraint("c", Relation.ON, ("s",), 0)]
    base = scene_scale(wide, on_sofa, 1.414)
    assert base == pytest.approx(WIDEST_FILL * 1.414 / 2.0)
    assert scene_scale(wide, on_sofa, 1.414, fill=1.2) == pytest.approx(1.2 * base, rel=1e-6)
    # as far as the other caps allow (here the row cap binds next)
    assert scene_scale(wide, on_sofa, 1.414, fill=1.4) == pytest.approx(ROW_FILL * 1.414 / 2.0, rel=1e-6)
    # two wide things side by side: the row cap binds and stays (they must keep room to stand apart)
    row = {"a": (3.0, 0.5), "b": (3.0, 0.5)}
    left = [Constraint("a", Relation.LEFT_OF, ("b",), 0)]
    assert scene_scale(row, left, 1.414, fill=1.3) == pytest.approx(scene_scale(row, left, 1.414), rel=1e-9)
    # a tall stack: the vertical chain binds and stays (the stack must fit above its foot)
    stack = {"c": (0.45, 0.6), "ch": (0.5, 0.9)}
    on = [Constraint("c", Relation.ON, ("ch",), 0)]
    tall = scene_scale(stack, on, 1.414, support_depth={"ch": 0.45})
    assert scene_scale(stack, on, 1.414, support_depth={"ch": 0.45}, fill=1.3) == pytest.approx(tall, rel=1e-9)


def _target(cy: float, n: int = 100) -> BoxTarget:
    return BoxTarget(0.5, cy, 0.3, 0.3, 0.1, 0.1, n, "role")


def test_the_scene_moves_towards_the_learned_heights_within_the_band() -> None:
    top, line, bottom = ground_band(None, "chair")
    chair = PlacedObject("ch", "chair", np.array([0.5, line - 0.4, 0.3, 0.4]), False)
    cat = PlacedObject("c", "cat", np.array([0.55, line - 0.4 - 0.2, 0.2, 0.2]), False)
    placed = {"ch": chair, "c": cat}
    # the pictures have both 0.05 lower than here: the whole scene moves 0.05 down, the cat stays on the chair
    want = {"ch": _target(line - 0.2 + 0.05), "c": _target(line - 0.5 + 0.05)}
    dy = toward_learned_height(placed, want, {"ch"}, None)
    assert dy == pytest.approx(0.05)
    assert chair.box[1] + chair.box[3] == pytest.approx(line + 0.05)
    assert cat.box[1] + cat.box[3] == pytest.approx(chair.box[1])
    # far lower in the pictures: only as far as the chair's foot stays in the ground band
    dy = toward_learned_height(placed, {"ch": _target(0.99), "c": _target(0.99)}, {"ch"}, None)
    assert chair.box[1] + chair.box[3] == pytest.approx(bottom)
    # far higher: up to the band's top
    toward_learned_height(placed, {"ch": _target(0.0), "c": _target(0.0)}, {"ch"}, None)
    assert chair.box[1] + chair.box[3] == pytest.approx(top)
    # a lifted object (not bound to the band) may go higher, as far as the canvas top
    toward_learned_height(placed, {"ch": _target(0.0), "c": _target(0.0)}, set(), None)
    assert min(cat.box[1], chair.box[1]) == pytest.approx(0.0)
    # no evidence (a category never seen): nothing moves
    before = chair.box.copy()
    assert toward_learned_height(placed, {"ch": _target(0.0, n=0)}, set(), None) == 0.0
    assert np.array_equal(chair.box, before)


def test_a_sky_object_stays_above_the_ground() -> None:
    top, line, _ = ground_band(None, "dog")
    sun = PlacedObject("s", "sun", np.array([0.1, top - 0.2, 0.1, 0.1]), True)  # 0.1 above the band
    dog = PlacedObject("d", "dog", np.array([0.6, line - 0.3, 0.3, 0.3]), False)
    placed = {"s": sun, "d": dog}
    toward_learned_height(placed, {"d": _target(0.99)}, {"d"}, None)
    assert sun.box[1] + sun.box[3] == pytest.approx(top)  # the sun's bottom reached the band, no further


def test_a_stack_in_a_plan_moves_to_the_pictures_heights() -> None:
    """A kettle on a toaster in pictures where the kettle's box sits deep in the toaster's (both centred 0.65
    down, the toaster's foot at 0.85): the layout stands the toaster on the ground and the kettle on its top,
    far above the pictures' kettle, so the pair moves down, as far as the toaster's foot stays in the band; the
    relation holds."""
    deep = [_item("top", ("kettle", [0.35, 0.5, 0.3, 0.3]), ("toaster", [0.25, 0.45, 0.5, 0.4]))] * 6
    d = describe([("k", "kettle"), ("t", "toaster")], [("k", Relation.ON, ("t",), 0)])
    for seed in range(3):
        lay = plan_layout(d, seed=seed, priors=_priors(1.0, train_boxes(deep)))
        assert all(r.satisfied for r in lay.relations)
        t = lay.object("t")
        top, _, bottom = ground_band(lay.context, "toaster")
        assert top - 1e-6 <= t.box[1] + t.box[3] <= bottom + 1e-6
        # below the learned foot (0.85), where the foot line alone would stand it
        assert t.box[1] + t.box[3] > 0.9


def test_calibration_ties_go_to_the_smallest_fill() -> None:
    # gold boxes no layout can hit (specks in a corner): every fill hits none, and the fill stays 1
    items = [_item("left", ("cat", [0.0, 0.0, 0.01, 0.01]), ("dog", [0.99, 0.99, 0.01, 0.01]),
                   "a cat to the left of a dog")]
    assert calibrate_fill(items, seeds=(0,)) == 1.0
    assert not math.isnan(SpatialPriors.default().boxes.fill)  # the shipped instance is restored


def test_the_fill_chosen_does_not_cost_vertical_order() -> None:
    hits = {1.0: 100, 1.1: 110, 1.2: 130, 1.3: 130}
    # the most hits, ties to the smaller fill
    assert choose_fill(hits, dict.fromkeys(hits, 50)) == 1.2
    # 1.2 and 1.3 get the vertical order of fewer pairs right than 1.0: not taken
    assert choose_fill(hits, {1.0: 50, 1.1: 50, 1.2: 49, 1.3: 40}) == 1.1
    assert choose_fill(hits, {1.0: 50, 1.1: 49, 1.2: 49, 1.3: 49}) == 1.0
