"""A thing above another is drawn over it, clear of it: not beside it low in the 45 degree cone (visual audit,
round 3: "a mirror hangs above a cup" reached the floor with the cup beside it, "a kite above a tree" flew beside
a tree that took the canvas's height)."""

from __future__ import annotations

import pytest

from app.pipeline import Pipeline

ABOVE = [
    ("a mirror hangs above a cup", "mirror_1", "cup_1"),
    ("a mirror above a wine glass", "mirror_1", "wine glass_1"),
    ("a kite flies above a tree", "kite_1", "tree_1"),
    ("a shelf above a chair", "shelf_1", "chair_1"),
    ("a clock is above a vase", "clock_1", "vase_1"),
    ("a bird above an elephant", "bird_1", "elephant_1"),
    ("a vase below a mirror", "mirror_1", "vase_1"),
]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(("text", "upper", "lower"), ABOVE)
@pytest.mark.parametrize("seed", range(3))
def test_the_upper_thing_is_over_the_lower_one(pipeline: Pipeline, text: str, upper: str, lower: str,
                                               seed: int) -> None:
    _, lay = pipeline.plan(text, seed)
    ids = {o.id for o in lay.objects}
    lower = lower if lower in ids else lower.replace(" ", "_")
    assert {upper, lower} <= ids, (text, ids)
    assert all(r.satisfied for r in lay.relations), (text, seed, lay.relations)
    ux, uy, uw, uh = lay.object(upper).box
    lx, ly, lw, lh = lay.object(lower).box
    # the narrower one's middle over the wider one: a viewer sees one over the other, not side by side
    narrow, wide = sorted(((ux, uw), (lx, lw)), key=lambda t: t[1])
    assert wide[0] <= narrow[0] + narrow[1] / 2 <= wide[0] + wide[1], (text, seed, lay.object(upper).box,
                                                                      lay.object(lower).box)
    # and clear of it: they overlap by at most a quarter of the smaller height
    overlap = (uy + uh) - ly
    assert overlap <= 0.25 * min(uh, lh), (text, seed, overlap)


def test_a_thing_held_up_over_its_holder_does_not_shrink_the_holder() -> None:
    # the umbrella's handle is in the hand, over the body: the two are not one clear above the other
    from app.language.model import Entity, Relation
    from app.layout.drm import Constraint
    from app.layout.sizing import stack_fitted

    ground = [Entity(id="person_1", label="person", text="woman"), Entity(id="umbrella_1", label="umbrella",
                                                                          text="umbrella")]
    sizes = {"person_1": (0.2, 0.55), "umbrella_1": (0.35, 0.3)}  # together 0.85: within CHAIN_FILL
    above = [Constraint("umbrella_1", Relation.ABOVE, ("person_1",), 0)]
    assert stack_fitted(sizes, ground, above, overhead={"umbrella_1"}) == sizes
    fitted = stack_fitted(sizes, ground, above)  # said to be above, not held: the two fit ABOVE_FILL together
    assert fitted["person_1"][1] + fitted["umbrella_1"][1] <= 0.72 + 1e-9
