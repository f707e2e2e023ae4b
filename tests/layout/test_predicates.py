"""One predicate per relation (app.layout.predicates), shared by placement and the satisfaction check."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.language.model import Relation, RelationFrame
from app.layout.model import LayoutObject
from app.layout.predicates import check_relations, holds, violation

A = 297.0 / 210.0


def box(x: float, y: float, w: float, h: float) -> np.ndarray:
    return np.array([[x, y, w, h]], dtype=float)


B = np.array([0.6, 0.4, 0.3, 0.3])  # theme: centre (0.75, 0.55)

CASES = [
    (Relation.LEFT_OF, box(0.1, 0.45, 0.2, 0.2), box(1.0, 0.45, 0.2, 0.2)),
    (Relation.RIGHT_OF, box(1.0, 0.45, 0.2, 0.2), box(0.1, 0.45, 0.2, 0.2)),
    (Relation.ABOVE, box(0.65, 0.05, 0.2, 0.2), box(0.65, 0.75, 0.2, 0.2)),
    (Relation.BELOW, box(0.65, 0.75, 0.2, 0.2), box(0.65, 0.05, 0.2, 0.2)),
    (Relation.ON, box(0.7, 0.3, 0.1, 0.12), box(0.7, 0.75, 0.1, 0.12)),
    (Relation.UNDER, box(0.7, 0.6, 0.1, 0.1), box(0.7, 0.1, 0.1, 0.1)),
    (Relation.NEXT_TO, box(0.92, 0.45, 0.2, 0.25), box(1.3, 0.45, 0.2, 0.25)),
    (Relation.NEAR, box(0.95, 0.3, 0.1, 0.1), box(0.0, 0.0, 0.1, 0.1)),
    (Relation.IN, box(0.7, 0.5, 0.1, 0.1), box(0.1, 0.1, 0.1, 0.1)),
    (Relation.AROUND, box(0.55, 0.35, 0.4, 0.4), box(0.0, 0.0, 0.2, 0.2)),
]


@pytest.mark.parametrize(("rel", "yes", "no"), CASES, ids=[c[0].value for c in CASES])
def test_each_relation_has_a_positive_and_a_negative_case(rel: Relation, yes: np.ndarray, no: np.ndarray) -> None:
    assert holds(rel, yes, [B])[0]
    assert not holds(rel, no, [B])[0]
    assert violation(rel, no, [B])[0] > 0


def test_in_front_of_and_behind_use_the_ground_line_and_z() -> None:
    sofa = np.array([0.3, 0.3, 0.6, 0.35])  # bottom 0.65
    dog = box(0.45, 0.45, 0.25, 0.25)  # bottom 0.70, overlapping
    assert holds(Relation.IN_FRONT_OF, dog, [sofa])[0]
    assert not holds(Relation.BEHIND, dog, [sofa])[0]
    assert holds(Relation.IN_FRONT_OF, dog, [sofa], z=(2.0, [1.0]))[0]
    assert not holds(Relation.IN_FRONT_OF, dog, [sofa], z=(1.0, [2.0]))[0]
    far = box(1.2, 0.45, 0.2, 0.25)  # no overlap
    assert not holds(Relation.IN_FRONT_OF, far, [sofa])[0]


def test_between_needs_two_themes() -> None:
    b, c = np.array([0.0, 0.4, 0.2, 0.2]), np.array([1.0, 0.4, 0.2, 0.2])
    assert holds(Relation.BETWEEN, box(0.5, 0.4, 0.2, 0.2), [b, c])[0]
    assert not holds(Relation.BETWEEN, box(1.2, 0.4, 0.2, 0.2), [b, c])[0]
    with pytest.raises(ValueError):
        violation(Relation.BETWEEN, box(0.5, 0.4, 0.2, 0.2), [b])


def test_direction_angles_are_measured_in_normalised_coordinates() -> None:
    # 40 degrees in canvas units is 50 degrees once x is divided by the aspect: not "left of"
    d = 0.3
    a = box(0.6 - d, 0.4 - d * np.tan(np.radians(40)), 0.1, 0.1)
    assert not holds(Relation.LEFT_OF, a, [np.array([0.6, 0.4, 0.1, 0.1])], aspect=A)[0]
    assert holds(Relation.LEFT_OF, a, [np.array([0.6, 0.4, 0.1, 0.1])], aspect=1.0)[0]


boxes = st.tuples(st.floats(0, 1.2), st.floats(0, 0.8), st.floats(0.02, 0.4), st.floats(0.02, 0.4))


@settings(max_examples=300, deadline=None)
@given(a=boxes, b=boxes, rel=st.sampled_from([r for r in Relation if r != Relation.BETWEEN]))
def test_the_placement_target_implies_the_check(a, b, rel) -> None:
    """Whatever placement accepts at margin 1 the satisfaction check accepts at margin 0."""
    av, bv = np.array([a]), np.array(b)
    if violation(rel, av, [bv], margin=1.0)[0] <= 1e-9:
        assert violation(rel, av, [bv], margin=0.0)[0] <= 1e-9
    assert violation(rel, av, [bv])[0] >= 0


def test_check_relations_reports_every_frame() -> None:
    objs = [LayoutObject("a", "cat", (0.1, 0.5, 0.1, 0.1), 1), LayoutObject("b", "dog", (0.6, 0.5, 0.1, 0.1), 2)]
    frames = [RelationFrame("a", Relation.LEFT_OF, ("b",)), RelationFrame("a", Relation.RIGHT_OF, ("b",)),
              RelationFrame("a", Relation.NEAR, ("gone",))]
    checks = check_relations(objs, frames)
    assert [c.satisfied for c in checks] == [True, False, False]
    assert checks[0].to_dict() == {"agent": "a", "relation": "left_of", "theme": "b", "satisfied": True}


def test_an_object_hidden_behind_another_is_not_behind_it() -> None:
    """A viewer sees a tree behind a house only if the tree peeks out: at most half of its box under the house's."""
    house = np.array([0.5, 0.4, 0.4, 0.4])  # bottom at 0.8
    inside = np.array([0.6, 0.45, 0.15, 0.3])  # foot higher (0.75), box wholly inside the house's
    peeking = np.array([0.8, 0.2, 0.2, 0.5])  # foot 0.7, less than half of its box under the house
    assert not holds(Relation.BEHIND, inside, [house])
    assert holds(Relation.BEHIND, peeking, [house])
    # in front of: the theme is the farther one, and must stay recognisable in turn
    small_theme = np.array([0.62, 0.55, 0.1, 0.2])
    big_front = np.array([0.5, 0.45, 0.4, 0.4])
    assert not holds(Relation.IN_FRONT_OF, big_front, [small_theme])


def test_next_to_a_group_standing_together_is_judged_by_the_group() -> None:
    # "a goat next to three ducks": the goat beside the first of three ducks standing side by side is next to the
    # ducks (a viewer sees it beside the flock); the same ducks scattered over the canvas are judged one by one
    def lay(duck_xs: list[float]) -> list[LayoutObject]:
        goat = LayoutObject("goat", "goat", (0.05, 0.6, 0.15, 0.2), 1)
        return [goat, *(LayoutObject(f"duck{k}", "duck", (x, 0.68, 0.08, 0.12), 2 + k) for k, x in enumerate(duck_xs))]

    frames = [RelationFrame("goat", Relation.NEXT_TO, (f"duck{k}",)) for k in range(3)]
    assert all(c.satisfied for c in check_relations(lay([0.21, 0.29, 0.37]), frames))
    scattered = check_relations(lay([0.21, 0.55, 0.85]), frames)
    assert [c.satisfied for c in scattered] == [True, False, False]
    # a theme of another kind is no member: the goat beside a duck is not beside a cow far away
    frames2 = [*frames, RelationFrame("goat", Relation.NEXT_TO, ("cow",))]
    objs = [*lay([0.21, 0.29, 0.37]), LayoutObject("cow", "cow", (0.8, 0.55, 0.18, 0.25), 9)]
    assert [c.satisfied for c in check_relations(objs, frames2)] == [True, True, True, False]


def test_on_holds_through_what_the_agent_rests_on() -> None:
    # "a dog on a suitcase on a bed": the dog on top of a tall suitcase standing on the bed is on the bed too; on
    # the suitcase alone (no dog on suitcase frame), or with the suitcase beside the bed, it is not
    bed = LayoutObject("bed", "bed", (0.2, 0.55, 0.6, 0.3), 1)
    suitcase = LayoutObject("case", "suitcase", (0.4, 0.25, 0.15, 0.32), 2)
    dog = LayoutObject("dog", "dog", (0.41, 0.1, 0.12, 0.15), 3)
    on_both = [RelationFrame("dog", Relation.ON, ("case",)), RelationFrame("dog", Relation.ON, ("bed",))]
    assert [c.satisfied for c in check_relations([bed, suitcase, dog], on_both)] == [True, True]
    assert not check_relations([bed, suitcase, dog], on_both[1:])[0].satisfied
    apart = LayoutObject("case", "suitcase", (0.9, 0.53, 0.15, 0.32), 2)
    dog_apart = LayoutObject("dog", "dog", (0.91, 0.38, 0.12, 0.15), 3)
    assert [c.satisfied for c in check_relations([bed, apart, dog_apart], on_both)] == [True, False]


def test_an_unmet_relation_says_why() -> None:
    # the check names what stands in the way: another relation of the same pair, several carriers apart, or the
    # agent's other relations; a satisfied relation carries no reason
    cup = LayoutObject("cup", "cup", (0.1, 0.5, 0.1, 0.1), 2)
    box_a = LayoutObject("box", "box", (0.5, 0.5, 0.3, 0.3), 1)
    box_b = LayoutObject("crate", "crate", (0.05, 0.55, 0.2, 0.3), 1)
    checks = check_relations([cup, box_a], [RelationFrame("cup", Relation.IN, ("box",)),
                                            RelationFrame("cup", Relation.NEXT_TO, ("box",))])
    assert not checks[0].satisfied and checks[0].why == "cannot hold together with 'cup next to box'"
    checks = check_relations([cup, box_a, box_b], [RelationFrame("cup", Relation.ON, ("box",)),
                                                   RelationFrame("cup", Relation.ON, ("crate",))])
    assert checks[0].why == "one cup cannot be on 2 things that are not on each other"
    assert checks[1].satisfied and checks[1].why is None
    alone = check_relations([cup, box_a], [RelationFrame("cup", Relation.ABOVE, ("box",))])
    assert alone[0].why == "no place found for it on the canvas at these sizes"
    assert "why" not in alone[0].to_dict() or alone[0].to_dict()["why"] == alone[0].why
