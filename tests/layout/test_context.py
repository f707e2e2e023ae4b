"""Context inference, eq. 4.5-4.6, with priors trained from COCO captions."""

from __future__ import annotations

import math

import pytest

from app.language.model import CONTEXTS
from app.layout.context import ContextPrior, infer_context


@pytest.mark.parametrize(
    ("labels", "context"),
    [(["dog", "sofa", "chair"], "indoor"), (["car", "bus"], "road"), (["cow", "horse"], "rural field"),
     (["surfboard"], "sea shore"), (["building", "clock"], "city plaza")],
)
def test_context_from_objects(labels: list[str], context: str) -> None:
    assert infer_context(labels)[0] == context


def test_explicit_context_wins_and_scores_are_log_probabilities() -> None:
    ctx, scores = infer_context(["cow", "horse"], explicit="indoor")
    assert ctx == "indoor"
    assert set(scores) == set(CONTEXTS)
    assert math.isclose(sum(math.exp(v) for v in scores.values()), 1.0, rel_tol=1e-9)
    assert max(scores, key=scores.get) == "rural field"


def test_smoothing_and_unknown_objects() -> None:
    prior = ContextPrior.default()
    p = prior.p_context_given_object("sofa")
    assert all(v > 0 for v in p.values()) and math.isclose(sum(p.values()), 1.0)
    # an object never seen in captions contributes the context prior: the most frequent context wins
    base = prior.prior()
    assert infer_context(["zeppelin"])[0] == max(base, key=base.get)
    # eq. 4.6 from counts: a hand-made prior behaves as the formula says
    toy = ContextPrior({"indoor": 10, "road": 10, "city plaza": 0, "rural field": 0, "sea shore": 0},
                       {"car": {"road": 9, "indoor": 1}}, alpha=1.0)
    assert infer_context(["car"], prior=toy)[0] == "road"
    pc = toy.p_context_given_object("car")
    assert pc["road"] == pytest.approx((9 + toy.prior()["road"]) / 11)


def test_priors_were_trained_from_captions() -> None:
    prior = ContextPrior.default()
    assert sum(prior.context_counts.values()) > 200
    assert len(prior.object_counts) > 40


@pytest.mark.parametrize("labels", [["boat"], ["man", "boat"], ["whale", "dolphin"], ["kayak", "person"],
                                    ["duck", "canoe"], ["shark"]])
def test_what_needs_water_is_drawn_at_the_sea(labels: list[str]) -> None:
    # COCO's few captions of boats put them in cities and fields as often as at sea: a boat was drawn on a meadow
    assert infer_context(labels)[0] == "sea shore"


def test_water_does_not_overrule_a_named_setting_or_things_that_live_elsewhere() -> None:
    assert infer_context(["boat", "man"], explicit="road")[0] == "road"
    assert infer_context(["fish", "bowl", "table"])[0] == "indoor"  # a fish may be in a bowl
    assert infer_context(["surfboard", "car", "bus"])[0] == "road"  # a board carried on a car's roof


@pytest.mark.parametrize("labels", [["man", "man", "bed"], ["man", "man", "man", "bed"], ["umbrella", "bed"],
                                    ["bear", "refrigerator"], ["woman", "woman", "bathtub"]])
def test_a_rooms_furniture_keeps_the_scene_in_the_room(labels: list[str]) -> None:
    # a bed has four captions, one at a beach: two men on a bed had been drawn on the sand
    assert infer_context(labels)[0] == "indoor"


def test_a_thing_never_in_a_room_outweighs_a_rooms_furniture_and_a_named_setting_wins() -> None:
    assert infer_context(["refrigerator", "stop sign"])[0] == "road"  # a bus is never in a room; a bed may be out
    assert infer_context(["bed", "man"], explicit="rural field")[0] == "rural field"
