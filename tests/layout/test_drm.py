"""The scene DRM: eq. 4.1-4.4 with the dissertation's worked examples (the task side is tests/des/test_drm.py)."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.language.model import Relation
from app.layout.drm import (
    CONTEXT_NODE,
    scene_drm,
)
from tests.layout.layout_helpers import describe


def test_the_matrix_code_is_app_des_drm_re_exported() -> None:
    import app.des.drm as shared
    import app.layout.drm as scene

    for name in ("close_drm", "f_drm", "drm_order", "initial_drm", "task_drm", "DRMConflict", "DRMMonitor"):
        assert getattr(scene, name) is getattr(shared, name)


def test_dog_sofa_chair_order_is_room_sofa_dog_chair(dog_sofa_chair) -> None:
    sd = scene_drm(dog_sofa_chair)
    assert sd.nodes == (CONTEXT_NODE, "dog_1", "sofa_1", "chair_1")
    assert sd.order == (CONTEXT_NODE, "sofa_1", "dog_1", "chair_1")
    np.testing.assert_array_equal(sd.f, [-6, 2, -2, 6])
    # the chair depends on the dog and, by transitivity, on the sofa
    assert sd.drm[3, 1] == 2 and sd.drm[3, 2] == 2 and sd.drm[2, 3] == -2


def test_ties_keep_the_order_of_mention() -> None:
    d = describe([("a", "cat"), ("b", "dog"), ("c", "ball")], [])
    assert scene_drm(d).order == (CONTEXT_NODE, "a", "b", "c")


def test_on_each_other_names_both_sentences() -> None:
    d = describe(
        [("cat", "cat"), ("sofa", "sofa")],
        [("cat", Relation.ON, ("sofa",), 0), ("sofa", Relation.ON, ("cat",), 1)],
        sentences=("The cat is on the sofa.", "The sofa is on the cat."),
    )
    with pytest.raises(SketchbotInputError) as err:
        scene_drm(d)
    assert "sentence 1" in err.value.detail and "sentence 2" in err.value.detail
    assert "The sofa is on the cat." in err.value.detail
    assert err.value.extra["sentences"] == [1, 2]


def test_a_cycle_through_transitivity_is_a_contradiction() -> None:
    d = describe(
        [("a", "cat"), ("b", "dog"), ("c", "ball"), ("d", "tree")],
        [
            ("a", Relation.LEFT_OF, ("b",), 0),
            ("d", Relation.NEAR, ("a",), 1),
            ("b", Relation.LEFT_OF, ("c",), 2),
            ("c", Relation.LEFT_OF, ("a",), 3),
        ],
    )
    with pytest.raises(SketchbotInputError) as err:
        scene_drm(d)
    assert err.value.extra["sentences"] == [1, 3, 4]  # not the "near" of sentence 2
    d = describe([("a", "cup"), ("b", "box")], [("a", Relation.IN, ("b",), 0), ("b", Relation.IN, ("a",), 1)])
    with pytest.raises(SketchbotInputError, match="containment"):
        scene_drm(d)
    d = describe([("a", "cup")], [("a", Relation.NEAR, ("a",), 0)])
    with pytest.raises(SketchbotInputError, match="itself"):
        scene_drm(d)


def test_restating_a_relation_from_the_other_side_is_not_a_cycle() -> None:
    d = describe(
        [("a", "cat"), ("b", "dog")], [("a", Relation.LEFT_OF, ("b",), 0), ("b", Relation.RIGHT_OF, ("a",), 1)]
    )
    sd = scene_drm(d)
    assert sd.order == (CONTEXT_NODE, "b", "a")
    assert [c.reversed for c in sd.constraints] == [False, True]
    assert sd.constraints[1].agent == "a" and sd.constraints[1].relation == Relation.LEFT_OF
    # compatible cycle of "near": resolved, not refused
    d = describe(
        [("a", "cat"), ("b", "dog"), ("c", "cow")],
        [("a", Relation.NEAR, ("b",), 0), ("b", Relation.NEAR, ("c",), 1), ("c", Relation.NEAR, ("a",), 2)],
    )
    sd = scene_drm(d)
    assert sd.order[0] == CONTEXT_NODE and set(sd.order[1:]) == {"a", "b", "c"}


def test_unknown_objects_and_bad_between_are_input_errors() -> None:
    d = describe([("a", "cat")], [("a", Relation.NEAR, ("zz",), 0)])
    with pytest.raises(SketchbotInputError, match="unknown object"):
        scene_drm(d)
    d = describe([("a", "cat"), ("b", "dog")], [("a", Relation.BETWEEN, ("b",), 0)])
    with pytest.raises(SketchbotInputError, match="two themes"):
        scene_drm(d)
