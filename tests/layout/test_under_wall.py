"""Under a thing hung on a wall: the lower thing stands on the floor, the wall thing hangs clear above it (visual
audit, round 3: "a toaster under a mirror", "a dog under a clock" drew the lower thing over the upper one's lower
part, and the check said satisfied). The check says so by the same predicate the placement aims at."""

from __future__ import annotations

import numpy as np
import pytest

from app.language.model import Relation
from app.layout.ground import ground_band
from app.layout.kinds import hangs_on_wall
from app.layout.predicates import holds
from app.pipeline import Pipeline

UNDER_WALL = [
    ("a boy stands under a clock", "boy_1", "clock_1"),
    ("a suitcase under a mirror", "suitcase_1", "mirror_1"),
    ("a sofa under a window", "sofa_1", "window_1"),
    ("a bicycle under a painting", "bicycle_1", "painting_1"),
    ("a dog lies under a picture", "dog_1", "picture_1"),
    ("a chair is under a window", "chair_1", "window_1"),
    ("a backpack under a shelf", "backpack_1", "shelf_1"),
    ("a cat sleeping under a clock", "cat_1", "clock_1"),
]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(("text", "lower", "upper"), UNDER_WALL)
@pytest.mark.parametrize("seed", range(3))
def test_the_wall_thing_hangs_clear_above_what_stands_under_it(pipeline: Pipeline, text: str, lower: str,
                                                               upper: str, seed: int) -> None:
    _, lay = pipeline.plan(text, seed)
    lx, ly, lw, lh = lay.object(lower).box
    ux, uy, uw, uh = lay.object(upper).box
    # the lower one stands on the floor
    top, _, bottom = ground_band(lay.context, lay.object(lower).label)
    assert top - 0.005 <= ly + lh <= bottom + 0.005, (text, seed, lay.context, ly + lh)
    # under the wall thing: its middle under the wall thing's span, its top at most a quarter of the smaller height
    # above the wall thing's bottom
    assert ux <= lx + lw / 2 <= ux + uw, (text, seed, lay.object(lower).box, lay.object(upper).box)
    assert (uy + uh) - ly <= 0.25 * min(lh, uh), (text, seed, (uy + uh) - ly)
    check = next(r for r in lay.relations if r.agent == lower and r.relation == "under")
    assert check.satisfied


def test_under_a_wall_thing_is_judged_clear_below_it() -> None:
    # one definition: a thing reaching up over the mirror's lower half is under a table's top, not under a mirror
    mirror = np.array([0.4, 0.1, 0.3, 0.5])
    toaster_over_its_foot = np.array([[0.5, 0.4, 0.12, 0.2]])
    toaster_below = np.array([[0.5, 0.62, 0.12, 0.2]])
    assert hangs_on_wall("mirror") and not hangs_on_wall("table")
    assert holds(Relation.UNDER, toaster_over_its_foot, [mirror])[0]  # (a table's top: under it)
    assert not holds(Relation.UNDER, toaster_over_its_foot, [mirror], wall=True)[0]
    assert holds(Relation.UNDER, toaster_below, [mirror], wall=True)[0]
