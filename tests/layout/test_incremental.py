"""Edits of a laid-out scene (app.layout.incremental): what each edit does to the description, the DRM and the
layout, and the Layout's own check that its DRM is its objects'."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.language.model import Description, EditCommand, EditKind, Entity, Relation, RelationFrame, next_entity_id
from app.layout import apply_edit, edited_description, plan_layout
from app.layout.drm import DEPENDENT, scene_drm
from app.layout.ground import ground_band
from app.layout.model import Layout, LayoutObject


def _drm_is_the_descriptions(lay: Layout, desc: Description) -> None:
    sd = scene_drm(desc)
    assert lay.drm_nodes == [o.id for o in lay.objects] == [e.id for e in desc.entities]
    np.testing.assert_array_equal(lay.context_drm, sd.drm)
    np.testing.assert_array_equal(lay.drm, sd.drm[1:, 1:])
    assert lay.order == [n for n in sd.order if n != "@context"]


def _dependent(lay: Layout, agent: str, theme: str) -> bool:
    return lay.drm[lay.drm_nodes.index(agent), lay.drm_nodes.index(theme)] == DEPENDENT


def test_add_relative_adds_the_object_its_frame_and_its_drm_row(dog_sofa_chair) -> None:
    lay = plan_layout(dog_sofa_chair, seed=0)
    bird = Entity("bird_1", "bird", "bird")
    add = EditCommand(EditKind.ADD, "add a bird above the dog", "bird_1", relation=Relation.ABOVE, theme="dog_1",
                      new_entities=(bird,))
    desc, new = apply_edit(lay, dog_sofa_chair, add, seed=1)
    assert [o.id for o in new.objects] == ["dog_1", "sofa_1", "chair_1", "bird_1"]
    assert all(new.object(o.id).box == o.box for o in lay.objects)
    assert desc.entities[-1] == bird and desc.frames[-1] == RelationFrame("bird_1", Relation.ABOVE, ("dog_1",))
    assert desc == edited_description(dog_sofa_chair, add)  # the pipeline's description is the layout's
    _drm_is_the_descriptions(new, desc)
    assert _dependent(new, "bird_1", "dog_1") and new.order.index("bird_1") > new.order.index("dog_1")
    check = [r for r in new.relations if r.agent == "bird_1"]
    assert check and check[0].satisfied
    assert new.object("bird_1").centre[1] < new.object("dog_1").centre[1]
    with pytest.raises(SketchbotInputError, match="no object 'unicorn_1'"):
        apply_edit(lay, dog_sofa_chair, replace(add, theme="unicorn_1"), seed=0)


def test_add_two_places_each_beside_the_ones_before(dog_sofa_chair) -> None:
    lay = plan_layout(dog_sofa_chair, seed=0)
    birds = (Entity("bird_1", "bird", "bird"), Entity("bird_2", "bird", "bird"))
    add = EditCommand(EditKind.ADD, "add two birds above the sofa", "bird_1", relation=Relation.ABOVE,
                      theme="sofa_1", new_entities=birds)
    desc, new = apply_edit(lay, dog_sofa_chair, add, seed=0)
    assert [e.id for e in desc.entities[-2:]] == ["bird_1", "bird_2"]
    assert new.object("bird_1").box != new.object("bird_2").box
    assert sorted(o.z for o in new.objects) == [1, 2, 3, 4, 5]
    _drm_is_the_descriptions(new, desc)


def test_add_free_gives_a_drm_of_every_object(dog_sofa_chair) -> None:
    """place_free used to return three objects with the 2 x 2 DRM of two."""
    desc0 = replace(dog_sofa_chair, entities=dog_sofa_chair.entities[:2], frames=dog_sofa_chair.frames[:1])
    lay = plan_layout(desc0, seed=0)
    desc, new = apply_edit(lay, desc0, EditCommand(EditKind.ADD, "add a cat", "cat"), seed=0)
    assert [o.id for o in new.objects] == ["dog_1", "sofa_1", "cat_1"]
    _drm_is_the_descriptions(new, desc)
    assert new.drm.shape == (3, 3) and not _dependent(new, "cat_1", "dog_1")
    assert [o.box for o in new.objects[:2]] == [o.box for o in lay.objects]
    cat = new.object("cat_1")
    top, _, bottom = ground_band("indoor", "cat")
    assert top <= cat.box[1] + cat.box[3] <= bottom
    assert cat.box[2] * cat.box[3] < lay.object("sofa_1").box[2] * lay.object("sofa_1").box[3]
    assert sorted(o.z for o in new.objects) == [1, 2, 3]
    # an id the description has already is not reused
    desc2, again = apply_edit(new, desc, EditCommand(EditKind.ADD, "add a cat", "cat_1",
                                                     new_entities=(Entity("cat_1", "cat", "cat"),)), seed=0)
    assert [e.id for e in desc2.entities] == ["dog_1", "sofa_1", "cat_1", "cat_2"]
    assert again.object("cat_1").box == cat.box


def test_remove_drops_the_object_its_frames_and_its_drm_row(dog_sofa_chair) -> None:
    lay = plan_layout(dog_sofa_chair, seed=0)
    desc, new = apply_edit(lay, dog_sofa_chair, EditCommand(EditKind.REMOVE, "remove the dog", "dog_1"), seed=0)
    assert [e.id for e in desc.entities] == ["sofa_1", "chair_1"] and desc.frames == ()
    assert [o.id for o in new.objects] == ["sofa_1", "chair_1"] and new.relations == []
    _drm_is_the_descriptions(new, desc)
    assert all(new.object(o.id).box == o.box for o in new.objects)


def test_tuning_edits_keep_the_description_and_the_drm(dog_sofa_chair) -> None:
    lay = plan_layout(dog_sofa_chair, seed=0)
    chair = lay.object("chair_1")
    zoom = EditCommand(EditKind.ZOOM_IN, "bigger", "chair_1", factor=1.5)
    move = EditCommand(EditKind.MOVE, "put the chair on the sofa", "chair_1", relation=Relation.ON, theme="sofa_1")
    shift = EditCommand(EditKind.MOVE, "move the chair left", "chair_1", offset=(-0.05, 0.0))
    redraw = EditCommand(EditKind.CHANGE_IMG, "another chair", "chair_1")
    for command in (zoom, move, shift, redraw):
        desc, new = apply_edit(lay, dog_sofa_chair, command, seed=2)
        assert desc is dog_sofa_chair
        np.testing.assert_array_equal(new.context_drm, lay.context_drm)
        assert new.order == lay.order
        assert all(new.object(o.id).box == o.box for o in lay.objects if o.id != "chair_1")
        assert [(r.agent, r.relation) for r in new.relations] == [(r.agent, r.relation) for r in lay.relations]
    x, y, w, h = apply_edit(lay, dog_sofa_chair, zoom, seed=0)[1].object("chair_1").box
    assert (w, h) == pytest.approx((1.5 * chair.box[2], 1.5 * chair.box[3]))
    assert (x + w / 2, y + h) == pytest.approx((chair.centre[0], chair.box[1] + chair.box[3]))  # bottom centre
    moved = apply_edit(lay, dog_sofa_chair, move, seed=2)[1]
    assert moved.object("chair_1").box[2:] == pytest.approx(chair.box[2:])  # a moved object keeps its size
    assert moved.object("chair_1").z > moved.object("sofa_1").z
    shifted = apply_edit(lay, dog_sofa_chair, shift, seed=0)[1].object("chair_1").box
    assert shifted == pytest.approx((chair.box[0] - 0.05, *chair.box[1:]))
    assert apply_edit(lay, dog_sofa_chair, redraw, seed=0)[1].objects == lay.objects


def test_edits_the_layout_cannot_take_are_input_errors(dog_sofa_chair) -> None:
    lay = plan_layout(dog_sofa_chair, seed=0)
    with pytest.raises(SketchbotInputError, match="no object 'unicorn_1'"):
        apply_edit(lay, dog_sofa_chair, EditCommand(EditKind.ZOOM_IN, "bigger", "unicorn_1", factor=2.0), seed=0)
    with pytest.raises(SketchbotInputError, match="positive"):
        apply_edit(lay, dog_sofa_chair, EditCommand(EditKind.ZOOM_OUT, "smaller", "dog_1", factor=-1.0), seed=0)
    with pytest.raises(SketchbotInputError, match="say where to"):
        apply_edit(lay, dog_sofa_chair, EditCommand(EditKind.MOVE, "move the dog", "dog_1"), seed=0)
    with pytest.raises(SketchbotInputError, match="relative to itself"):
        apply_edit(lay, dog_sofa_chair, EditCommand(EditKind.MOVE, "put the dog on the dog", "dog_1",
                                                    relation=Relation.ON, theme="dog_1"), seed=0)
    with pytest.raises(SketchbotInputError, match="add what"):
        apply_edit(lay, dog_sofa_chair, EditCommand(EditKind.ADD, "add"), seed=0)
    with pytest.raises(SketchbotInputError, match="previous revision"):
        apply_edit(lay, dog_sofa_chair, EditCommand(EditKind.UNDO, "undo"), seed=0)


def test_an_added_object_gets_an_id_of_the_one_scheme(dog_sofa_chair) -> None:
    """Objects an edit adds are numbered by the language stage's next_entity_id, as the parser numbers them."""
    lay = plan_layout(dog_sofa_chair, seed=0)
    command = EditCommand(EditKind.ADD, "add a dog", target="dog")
    description, _ = apply_edit(lay, dog_sofa_chair, command, seed=0)
    added = [e.id for e in description.entities if e.id not in {d.id for d in dog_sofa_chair.entities}]
    assert added == [next_entity_id("dog", [e.id for e in dog_sofa_chair.entities])] == ["dog_2"]


def test_a_layout_refuses_a_drm_that_is_not_its_objects(dog_sofa_chair) -> None:
    lay = plan_layout(dog_sofa_chair, seed=0)
    extra = [*lay.objects, LayoutObject("cat_1", "cat", (0.1, 0.1, 0.1, 0.1), 4)]
    with pytest.raises(ValueError, match=r"DRM is of \['dog_1', 'sofa_1', 'chair_1'\], its objects are"):
        replace(lay, objects=extra)
    with pytest.raises(ValueError, match=r"shape \(2, 2\), not \(3, 3\) for 3 objects"):
        replace(lay, drm=lay.drm[:2, :2])
    with pytest.raises(ValueError, match="context DRM"):
        replace(lay, context_drm=lay.drm)
    with pytest.raises(ValueError, match="placement order"):
        replace(lay, order=[*lay.order, "cat_1"])


def test_a_layout_made_by_hand_without_a_drm_has_independent_objects() -> None:
    lay = Layout("t", "indoor", [LayoutObject("a", "dog", (0, 0, 0.1, 0.1), 1),
                                 LayoutObject("b", "cat", (0.5, 0, 0.1, 0.1), 2)], [])
    assert lay.drm_nodes == ["a", "b"]
    np.testing.assert_array_equal(lay.drm, [[0, 1], [1, 0]])
    np.testing.assert_array_equal(lay.context_drm, scene_drm(Description("t", (Entity("a", "dog", "dog"),
                                                                                 Entity("b", "cat", "cat")), ())).drm)
