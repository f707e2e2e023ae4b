"""hanging_from: the hanging thing's top touches the lower part of what it hangs from, below it, by one predicate
(placement and the satisfaction check alike); a tree is hung from under its crown, a branch from its underside."""

from __future__ import annotations

import numpy as np
import pytest

from app.language.model import Relation
from app.layout import plan_layout
from app.layout.kinds import hang_line
from app.layout.predicates import HANG_GAP, holds
from tests.layout.layout_helpers import describe

BEAM = np.array([0.4, 0.2, 0.6, 0.1])  # x y w h, canvas units: bottom at 0.3


def _box(x: float, y: float, w: float, h: float) -> np.ndarray:
    return np.array([[x, y, w, h]])


def test_the_top_touches_the_underside() -> None:
    assert holds(Relation.HANGING_FROM, _box(0.6, 0.3, 0.1, 0.3), [BEAM])[0]  # top at the beam's bottom
    assert holds(Relation.HANGING_FROM, _box(0.6, 0.3 + 0.5 * HANG_GAP, 0.1, 0.3), [BEAM])[0]


@pytest.mark.parametrize(("box", "why"), [
    (_box(0.6, 0.35, 0.1, 0.3), "a gap between it and the beam: it floats"),
    (_box(0.6, 0.05, 0.1, 0.3), "its top above the beam: it stands behind it"),
    (_box(0.6, 0.2, 0.1, 0.3), "its top at the beam's top: not hanging from its underside"),
    (_box(1.05, 0.3, 0.1, 0.3), "beside the beam, not under it"),
])
def test_what_does_not_touch_the_lower_part_from_below_does_not_hang(box: np.ndarray, why: str) -> None:
    assert not holds(Relation.HANGING_FROM, box, [BEAM])[0], why


def test_the_hang_line_of_a_tree_is_under_its_crown() -> None:
    assert hang_line("branch") == 1.0  # the underside of a thing without room beneath is its bottom edge
    assert 0.3 <= hang_line("tree") < 0.6  # from a branch in the lower crown, well above the trunk's foot
    assert hang_line("table") < 0.5  # under the table top
    assert hang_line("woman") < 0.5  # a bag hanging from her shoulder is at her side, not under her feet


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize(("agent", "theme"), [("swing", "branch"), ("monkey", "tree"), ("bat", "bridge"),
                                              ("lamp", "shelf")])
def test_placement_hangs_it_from_the_hang_line(agent: str, theme: str, seed: int) -> None:
    d = describe([("a", agent), ("b", theme)], [("a", Relation.HANGING_FROM, ("b",), 0)])
    lay = plan_layout(d, seed=seed)
    a, b = lay.object("a"), lay.object("b")
    assert lay.relations[0].satisfied
    line = b.box[1] + hang_line(theme) * b.box[3]
    assert abs(a.box[1] - line) <= 0.03, (a.box, b.box, line)  # its top where the support's underside is
    assert a.z > b.z  # drawn over what it hangs from
    assert a.box[1] + a.box[3] <= 1.0 + 1e-6


@pytest.mark.parametrize("agent", ["monkey", "sloth", "lantern"])
def test_what_hangs_from_a_tree_is_off_the_ground(agent: str) -> None:
    """A viewer reads a thing as hanging only if it is clear of the ground it would stand on: its bottom well
    above the field's lowest foot line (at the crown's rim a monkey's feet reached the field)."""
    from app.layout.kinds import GROUND_BANDS

    d = describe([("a", agent), ("b", "tree")], [("a", Relation.HANGING_FROM, ("b",), 0)], context="rural field")
    for seed in range(4):
        lay = plan_layout(d, seed=seed)
        a = lay.object("a")
        assert lay.relations[0].satisfied
        assert a.box[1] + a.box[3] < GROUND_BANDS["rural field"][0] - 0.1, (seed, a.box, lay.object("b").box)


def test_what_hangs_from_a_tree_next_to_a_thing_on_the_ground_stays_in_the_crown() -> None:
    """"Next to" (within 45 degrees of horizontal) pulls the hanging thing towards its neighbour's height; the
    predicate keeps its top inside the crown, so the neighbour's side moves instead (a monkey next to a lion had
    slid down to the crown's rim, its feet on the field's horizon)."""
    from app.layout.kinds import GROUND_BANDS, hang_lowest

    d = describe([("a", "monkey"), ("b", "tree"), ("c", "lion")],
                 [("a", Relation.HANGING_FROM, ("b",), 0), ("a", Relation.NEXT_TO, ("c",), 0)], context="rural field")
    for seed in range(4):
        lay = plan_layout(d, seed=seed)
        a, b = lay.object("a"), lay.object("b")
        assert all(r.satisfied for r in lay.relations), (seed, [r.to_dict() for r in lay.relations])
        assert a.box[1] <= b.box[1] + hang_lowest("tree") * b.box[3] + HANG_GAP, (seed, a.box, b.box)
        assert a.box[1] + a.box[3] < GROUND_BANDS["rural field"][0] - 0.1, (seed, a.box, b.box)


def test_a_top_below_the_crown_does_not_hang_from_the_tree() -> None:
    tree = np.array([0.3, 0.0, 0.6, 0.9])
    assert holds(Relation.HANGING_FROM, _box(0.5, 0.40, 0.1, 0.15), [tree], hang_lowest=0.5)[0]
    assert not holds(Relation.HANGING_FROM, _box(0.5, 0.52, 0.1, 0.15), [tree], hang_lowest=0.5)[0]  # at the rim
    assert holds(Relation.HANGING_FROM, _box(0.5, 0.52, 0.1, 0.15), [tree])[0]  # a branch's whole lower part


def test_what_a_swing_hangs_from_rises_to_leave_it_room() -> None:
    d = describe([("a", "swing"), ("b", "branch"), ("c", "dog")],
                 [("a", Relation.HANGING_FROM, ("b",), 0), ("c", Relation.NEXT_TO, ("a",), 1)])
    for seed in range(3):
        lay = plan_layout(d, seed=seed)
        assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]
        swing, branch = lay.object("a"), lay.object("b")
        assert branch.box[1] + branch.box[3] < swing.box[1] + swing.box[3]  # the branch above, the swing below


@pytest.mark.parametrize(("text", "agent", "theme"), [
    ("An old lantern is hanging from a thick branch.", "lantern", "branch"),
    ("Two bats hang under a stone bridge.", "bat", "bridge"),
    ("A sloth hanging from a tree next to a river.", "sloth", "tree"),
    ("A kite dangles from the tree in the park.", "kite", "tree"),
    ("A man with a bag hanging from his shoulder.", "bag", "man"),
])
def test_sentences_of_hanging_are_drawn_hanging(text: str, agent: str, theme: str) -> None:
    from app.language import parse_description

    d = parse_description(text)
    ids = {e.id: e.label for e in d.entities}
    hanging = [f for f in d.frames if f.relation == Relation.HANGING_FROM]
    assert hanging and all(ids[f.agent] == agent and ids[f.themes[0]] == theme for f in hanging), d.frames
    lay = plan_layout(d, seed=0)
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]
