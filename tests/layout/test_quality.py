"""Plausibility of layouts: sizes, the ground band, objects on / riding others, repeated objects (issue 5)."""

from __future__ import annotations

import itertools
import math

import pytest

from app.language.model import Description, Entity, Relation, RelationFrame
from app.layout import plan_layout
from app.layout.context import infer_context
from app.layout.ground import ground_band, support_target
from app.layout.kinds import GROUND_BANDS, SUPPORT_DEPTH
from app.layout.priors import SpatialPriors
from app.layout.sizing import MAX_GROUND_HEIGHT, MIN_VISIBLE_SIDE

from .layout_helpers import describe

A4 = 297.0 / 210.0


def _size(box: tuple[float, ...]) -> float:
    """Geometric mean of the sides, in canvas heights."""
    return math.sqrt(box[2] * A4 * box[3])


def _foot(box: tuple[float, ...]) -> float:
    return box[1] + box[3]


@pytest.mark.parametrize(("small", "big"), [("dog", "bus"), ("cup", "table"), ("cup", "castle"), ("cat", "house")])
def test_small_objects_stay_recognisable_and_smaller(small: str, big: str) -> None:
    d = describe([("a", small), ("b", big)], [("a", Relation.LEFT_OF, ("b",), 0)])
    lay = plan_layout(d, seed=0)
    a, b = lay.object("a"), lay.object("b")
    assert _size(a.box) >= MIN_VISIBLE_SIDE - 1e-6
    assert a.box[2] * a.box[3] < b.box[2] * b.box[3]
    assert all(r.satisfied for r in lay.relations)


@pytest.mark.parametrize(("label", "smaller"), [("dog", "cup"), ("cat", "cup"), ("horse", "dog")])
def test_a_lone_ground_object_fills_the_picture_and_keeps_proportions(label: str, smaller: str) -> None:
    """The subject of a picture fills it as in a photo (COCO boxes are about 0.4 of the canvas a side), under
    the sky that a bird needs; a smaller kind drawn alone is still drawn smaller."""
    def alone(kind: str) -> tuple[float, ...]:
        d = describe([("a", kind), ("bird", "bird")], [("a", Relation.LEFT_OF, ("bird",), 0)])
        lay = plan_layout(d, seed=0)
        assert all(r.satisfied for r in lay.relations)
        return lay.object("a").box

    big, small = alone(label), alone(smaller)
    assert 0.3 <= big[3] <= MAX_GROUND_HEIGHT + 1e-6 and big[2] <= 0.95
    assert small[2] * small[3] < big[2] * big[3]


def test_every_library_label_has_a_size() -> None:
    import json
    from pathlib import Path

    from app.layout.priors import DEFAULT_SIZE_M

    index = json.loads((Path(__file__).resolve().parents[2] / "data" / "library" / "library.json").read_text())
    priors = SpatialPriors.default()
    unsized = [lab for lab in index["labels"] if not priors.is_sky(lab) and priors.size_m(lab) == DEFAULT_SIZE_M]
    assert unsized == []


def test_drawn_aspect_shapes_the_box_keeping_the_area() -> None:
    priors = SpatialPriors.default()
    a = priors.drawn_aspect("chair")
    assert a is not None
    w, h = priors.drawn_size("chair", (0.5, 0.9))
    assert w / h == pytest.approx(a) and w * h == pytest.approx(0.5 * 0.9)
    assert priors.drawn_size("no such thing", (0.5, 0.9)) == (0.5, 0.9)


@pytest.mark.parametrize("context", [None, "indoor", "rural field", "road", "sea shore", "city plaza"])
def test_ground_objects_stand_on_the_ground_band(context: str | None) -> None:
    labels = ["elephant", "cow", "sheep", "tree", "horse"]
    d = describe([(f"o{k}", lab) for k, lab in enumerate(labels)] + [("sun", "sun")],
                 [("o1", Relation.NEXT_TO, ("o2",), 0), ("o3", Relation.BEHIND, ("o4",), 1)], context=context)
    for seed in range(3):
        lay = plan_layout(d, seed=seed)
        for o in lay.objects:
            if o.label == "sun":
                assert _foot(o.box) < GROUND_BANDS[lay.context][0]
                continue
            top, _, bottom = ground_band(lay.context, o.label)  # the context the layout settled on
            assert top - 1e-6 <= _foot(o.box) <= bottom + 1e-6, (context, o.label, _foot(o.box))


def test_above_and_on_leave_the_ground() -> None:
    d = describe([("cow", "cow"), ("sheep", "sheep")], [("cow", Relation.ABOVE, ("sheep",), 0)])
    lay = plan_layout(d, seed=0)
    assert lay.relations[0].satisfied
    assert lay.object("cow").centre[1] < lay.object("sheep").centre[1]


def test_a_sky_object_beside_a_ground_object_flies_low_enough_to_be_beside_it() -> None:
    d = describe([("dog", "dog"), ("bird", "bird")], [("dog", Relation.LEFT_OF, ("bird",), 0)])
    lay = plan_layout(d, seed=0)
    assert lay.relations[0].satisfied
    top, _, bottom = ground_band(lay.context, "dog")  # the band of the context it is drawn in
    assert top <= _foot(lay.object("dog").box) <= bottom


@pytest.mark.parametrize("theme", ["bicycle", "horse"])
def test_a_rider_sits_astride_overlapping_above_the_centre(theme: str) -> None:
    d = describe([("man", "man"), ("t", theme)], [("man", Relation.ON, ("t",), 0)])
    lay = plan_layout(d, seed=0)
    man, t = lay.object("man"), lay.object("t")
    assert lay.relations[0].satisfied
    assert man.centre[1] < t.centre[1]  # above its centre
    assert abs(man.centre[0] - t.centre[0]) < 0.2 * t.box[2]  # over its middle
    assert _foot(man.box) > t.box[1] + 0.5 * t.box[3]  # legs down over it, overlapping
    assert man.z > t.z


def test_on_rests_on_the_support_line() -> None:
    d = describe([("cup", "cup"), ("table", "table"), ("cat", "cat"), ("bed", "bed")],
                 [("cup", Relation.ON, ("table",), 0), ("cat", Relation.ON, ("bed",), 1)])
    lay = plan_layout(d, seed=0)
    assert all(r.satisfied for r in lay.relations)
    table, bed = lay.object("table"), lay.object("bed")
    assert abs(_foot(lay.object("cup").box) - (table.box[1] + SUPPORT_DEPTH["table"] * table.box[3])) < 0.03
    # the cat sits on the mattress: its foot within a fifth of the bed's height of the support line
    assert abs(_foot(lay.object("cat").box) - (bed.box[1] + SUPPORT_DEPTH["bed"] * bed.box[3])) < 0.2 * bed.box[3]


def test_standing_on_a_horse_puts_the_feet_on_its_back() -> None:
    box = (0.2, 0.4, 0.4, 0.5)
    stand = support_target("boy", "horse", 0.4, box, standing=True)
    ride = support_target("boy", "horse", 0.4, box, standing=False)
    assert stand == pytest.approx(box[1] + SUPPORT_DEPTH["horse"] * box[3]) and ride > stand


def test_several_objects_of_one_kind_are_each_visible() -> None:
    d = describe([("s1", "sheep"), ("s2", "sheep"), ("s3", "sheep"), ("c", "cow")], [])
    for seed in range(4):
        lay = plan_layout(d, seed=seed)
        sheep = [o for o in lay.objects if o.label == "sheep"]
        for a, b in itertools.combinations(sheep, 2):
            ax, ay, aw, ah = a.box
            bx, by, bw, bh = b.box
            inter = max(0, min(ax + aw, bx + bw) - max(ax, bx)) * max(0, min(ay + ah, by + bh) - max(ay, by))
            assert inter < 0.25 * aw * ah, (seed, a.id, b.id)


def test_between_leaves_room_for_the_agent() -> None:
    d = describe([("cat", "cat"), ("car", "car"), ("bus", "bus")], [("cat", Relation.BETWEEN, ("car", "bus"), 0)])
    for seed in range(3):
        lay = plan_layout(d, seed=seed)
        assert lay.relations[0].satisfied
        top, _, bottom = ground_band(None, "cat")
        assert top <= _foot(lay.object("cat").box) <= bottom  # on the ground between them, not floating


def test_vehicles_and_farm_animals_are_not_indoors() -> None:
    assert infer_context(["dog", "bus"])[0] != "indoor"
    assert infer_context(["cat", "cow"])[0] != "indoor"
    assert infer_context(["cat", "sofa"])[0] == "indoor"


def test_frames_unchanged_types() -> None:
    # check_relations keeps RelationFrame semantics for hand-made frames with verbs
    fr = RelationFrame("a", Relation.ON, ("b",), "standing")
    d = describe([("a", "boy"), ("b", "horse")], [])
    d = type(d)(text=d.text, entities=d.entities, frames=(fr,), context=None, sentences=())
    lay = plan_layout(d, seed=0)
    boy, horse = lay.object("a"), lay.object("b")
    assert _foot(boy.box) < horse.centre[1]  # standing on its back, not astride


def _on_a_tray(octopus_text: str):
    ents = (Entity("tray", "tray", "a tray"), Entity("fish", "fish", "seafood"),
            Entity("octopus", "octopus", octopus_text))
    frames = (RelationFrame("fish", Relation.ON, ("tray",)), RelationFrame("octopus", Relation.ON, ("tray",)))
    return plan_layout(Description(text="t", entities=ents, frames=frames, context=None, sentences=()), seed=0)


def test_a_member_drawn_for_a_food_word_is_a_portion_not_the_animal() -> None:
    # "a tray of seafood": the octopus is food on the tray, at most a portion across (not the 0.6 m animal, which
    # scaled the tray up to carry it); "an octopus on a tray" is the animal
    food, animal = _on_a_tray("seafood"), _on_a_tray("an octopus")
    assert all(r.satisfied for r in food.relations)
    octo, fish, tray = (food.object(k).box for k in ("octopus", "fish", "tray"))
    assert octo[2] * octo[3] < 2.0 * fish[2] * fish[3]  # a portion, about the fish's size
    assert octo[2] < 0.5 * tray[2]
    a_octo, a_tray = animal.object("octopus").box, animal.object("tray").box
    assert octo[2] / tray[2] < a_octo[2] / a_tray[2]


def test_a_portion_rests_on_the_trays_floor() -> None:
    lay = _on_a_tray("seafood")
    tray = lay.object("tray").box
    assert abs(_foot(lay.object("fish").box) - (tray[1] + SUPPORT_DEPTH["tray"] * tray[3])) < 0.03
