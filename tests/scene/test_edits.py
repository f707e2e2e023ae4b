"""Edits through the tuning supervisor: only the target changes; same inputs give byte-equal scenes."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.language.model import EditCommand, EditKind, Entity, Relation
from app.scene import SceneGenerator
from app.scene.boxes import layout_box
from app.scene.editing import ZOOM_IN_FACTOR


def _same_except(a, b, target: str) -> None:
    for inst in a.instances:
        if inst.id != target:
            assert b.instance(inst.id) == inst  # same picture, same placement, same everything


def test_zoom_in_grows_only_the_target(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    raster_before = scene.raster.copy()
    edit = EditCommand(EditKind.ZOOM_IN, "make the dog bigger", target="dog")
    new, new_layout = generator.apply_edit(scene, layout, desc, edit, seed=0)
    _same_except(scene, new, "dog_1")
    (x, y, w, h), (nx, ny, nw, nh) = scene.instance("dog_1").box_px, new.instance("dog_1").box_px
    assert nw > w and nh > h
    assert abs((x + w / 2) - (nx + nw / 2)) <= 1 and abs((y + h) - (ny + nh)) <= 1  # about the bottom centre
    assert nw == pytest.approx(ZOOM_IN_FACTOR * w, abs=1) and nh == pytest.approx(ZOOM_IN_FACTOR * h, abs=1)
    assert new.instance("dog_1").asset == scene.instance("dog_1").asset
    assert new_layout.object("dog_1").box[2] == pytest.approx(layout.object("dog_1").box[2] * nw / w)  # as drawn
    assert new_layout.object("sofa_1") == layout.object("sofa_1")
    assert new.trace == ["zoom_in(dog_1)", "merge(dog_1)"]
    assert np.array_equal(scene.raster, raster_before)  # the input revision is untouched
    assert not np.array_equal(new.raster, scene.raster)
    assert {r.agent for r in new_layout.relations} == {"dog_1", "chair_1"}


def test_zoom_is_clamped_to_the_canvas(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, _ = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_IN, "much bigger", "dog", 10.0),
                                  seed=0)
    x, y, w, h = new.instance("dog_1").box_px
    assert x >= 0 and y >= 0 and x + w <= generator.width and y + h <= generator.height


def test_zoom_out_shrinks(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, _ = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_OUT, "smaller", "chair"), seed=0)
    assert new.instance("chair_1").box_px[2] < scene.instance("chair_1").box_px[2]
    _same_except(scene, new, "chair_1")


def test_replace_changes_only_that_picture(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.CHANGE_IMG, "replace the sofa",
                                                                            "sofa"), seed=0)
    assert new.instance("sofa_1").asset.asset_id != scene.instance("sofa_1").asset.asset_id
    assert new.instance("sofa_1").label == "sofa"
    _same_except(scene, new, "sofa_1")
    # the layout's box is the new picture's, as drawn (its shape, not the old picture's); nothing rests on the sofa
    assert new_layout.object("sofa_1").box == pytest.approx(
        layout_box(new.instance("sofa_1").box_px, generator.width, generator.height), abs=2 / generator.height)
    assert [o for o in new_layout.objects if o.id != "sofa_1"] == [o for o in layout.objects if o.id != "sofa_1"]
    assert new.trace[-3:] == ["change_img(sofa_1)", "resize(sofa_1)", "merge(sofa_1)"]
    # replacing again walks on through the candidates (and wraps)
    again, _ = generator.apply_edit(new, new_layout, desc, EditCommand(EditKind.CHANGE_IMG, "another", "couch"),
                                    seed=0)
    assert again.instance("sofa_1").asset.asset_id != new.instance("sofa_1").asset.asset_id


def test_change_img_without_alternative_is_a_clear_error(generator: SceneGenerator) -> None:
    from tests.scene.scene_inputs import make_scene_input

    assert len(generator.library.search("rainbow")) == 1  # the library has one rainbow
    layout, desc = make_scene_input([("rainbow_1", "rainbow", (0.3, 0.3, 0.3, 0.3), 0)])
    scene = generator.generate(layout, desc, seed=0)
    with pytest.raises(SketchbotInputError, match="no other picture"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.CHANGE_IMG, "replace the rainbow", "rainbow"),
                             seed=0)


@pytest.mark.parametrize(("label", "word", "second"), [
    ("bicycle", "bike", "sketchbot-bicycle"),  # one picture each until the second round of drawings
    ("toothbrush", "toothbrush", "sketchbot-toothbrush"),
    ("giraffe", "giraffe", "sketchbot-giraffe"),
    ("teddy bear", "teddy", "sketchbot-sitting-teddy-bear"),
    ("lion", "lion", "openmoji-1F981"),  # the whole lion first, then OpenMoji's face
])
def test_replace_switches_to_the_second_picture(generator: SceneGenerator, label: str, word: str,
                                                second: str) -> None:
    from tests.scene.scene_inputs import make_scene_input

    layout, desc = make_scene_input([(f"{label.replace(' ', '_')}_1", label, (0.3, 0.3, 0.3, 0.3), 0)])
    oid = layout.objects[0].id
    scene = generator.generate(layout, desc, seed=0)
    first = scene.instance(oid).asset.asset_id
    new, new_layout = generator.apply_edit(scene, layout, desc,
                                           EditCommand(EditKind.CHANGE_IMG, f"replace the {word}", word), seed=0)
    assert first != second and new.instance(oid).asset.asset_id == second
    assert new.instance(oid).label == label
    seen = [first, second]
    for _ in range(len(generator.library.search(label)) - 1):  # replacing on walks every picture, then wraps
        new, new_layout = generator.apply_edit(new, new_layout, desc,
                                               EditCommand(EditKind.CHANGE_IMG, "another", word), seed=0)
        seen.append(new.instance(oid).asset.asset_id)
    assert seen[-1] == first and set(seen) == {c.key for c in generator.library.search(label)}


def test_undo_friendly_same_inputs_give_byte_equal_scenes(library, dog_sofa) -> None:
    layout, desc = dog_sofa
    g = SceneGenerator([library], library=library)
    before = g.generate(layout, desc, seed=7)
    edited, edited_layout = g.apply_edit(before, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=7)
    # "undo" = the stored previous revision; regenerating it from the same inputs is byte-equal
    again = SceneGenerator([library], library=library).generate(layout, desc, seed=7)
    assert again.raster.tobytes() == before.raster.tobytes()
    # and an edit applied twice to the same revision gives the same bytes
    edited2, _ = g.apply_edit(before, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=7)
    assert edited2.raster.tobytes() == edited.raster.tobytes()
    # zooming back out restores the placement of the other objects exactly
    zoom_back = EditCommand(EditKind.ZOOM_OUT, "smaller", "dog", 1 / ZOOM_IN_FACTOR)
    back, _ = g.apply_edit(edited, edited_layout, desc, zoom_back, seed=7)
    _same_except(before, back, "dog_1")


def test_move_by_offset(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(
        scene, layout, desc, EditCommand(EditKind.MOVE, "move the chair right", "chair", offset=(0.1, 0.0)), seed=0)
    (x, y, w, h), (nx, ny, nw, nh) = scene.instance("chair_1").box_px, new.instance("chair_1").box_px
    assert abs(nx - (x + 0.1 * generator.width)) <= 1 and (ny, nw, nh) == (y, w, h)
    assert new_layout.object("chair_1").box[0] == pytest.approx(layout.object("chair_1").box[0] + 0.1, abs=1e-3)
    _same_except(scene, new, "chair_1")
    with pytest.raises(SketchbotInputError, match="where to"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.MOVE, "move the chair", "chair"), seed=0)


def test_move_relative_to_another_object(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    edit = EditCommand(EditKind.MOVE, "put the chair right of the sofa", "chair", relation=Relation.RIGHT_OF,
                       theme="sofa")
    new, new_layout = generator.apply_edit(scene, layout, desc, edit, seed=0)
    assert new.instance("chair_1").box_px[0] > scene.instance("chair_1").box_px[0]
    assert new.instance("chair_1").asset == scene.instance("chair_1").asset
    _same_except(scene, new, "chair_1")


def test_remove(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.REMOVE, "remove the chair",
                                                                            "chair"), seed=0)
    assert [i.id for i in new.instances] == ["sofa_1", "dog_1"] and "chair_1" not in new.masks
    assert "chair_1" not in {o.id for o in new_layout.objects}
    assert all(r.agent != "chair_1" for r in new_layout.relations)
    assert new.trace == ["remove(chair_1)", "merge(chair_1)"]
    _same_except(scene, new, "chair_1")


def test_add_relative_to_theme(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    bird = Entity("bird_1", "bird", "bird")
    edit = EditCommand(EditKind.ADD, "add a bird above the dog", "bird", relation=Relation.ABOVE, theme="dog",
                       new_entities=(bird,))
    new, new_layout = generator.apply_edit(scene, layout, desc, edit, seed=0)
    _same_except(scene, new, "bird_1")
    b, d = new.instance("bird_1").box_px, new.instance("dog_1").box_px
    assert b[1] + b[3] <= d[1] + d[3] // 2  # above the dog
    assert new.trace[-4:] == ["add(bird_1)", "retrieve_img(bird_1)", "resize(bird_1)", "merge(bird_1)"]
    rel = [r for r in new_layout.relations if r.agent == "bird_1"]
    assert rel and rel[0].relation == "above"


def test_add_without_relation_and_bad_edits(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ADD, "add a cat", "cat"), seed=0)
    assert new.instance("cat_1").label == "cat" and len(new.instances) == 4
    with pytest.raises(SketchbotInputError, match="no unicorn"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger unicorn", "unicorn"), seed=0)
    with pytest.raises(SketchbotInputError, match="no picture of a unicorn"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ADD, "add a unicorn", "unicorn"), seed=0)
    with pytest.raises(SketchbotInputError, match="undo"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.UNDO, "undo"), seed=0)
    with pytest.raises(SketchbotInputError, match="positive"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_IN, "x", "dog", factor=-2.0), seed=0)


def test_edit_on_a_scene_from_another_process(library, dog_sofa) -> None:
    """A scene record without the generator's pictures (e.g. loaded from the store) is edited from its assets."""
    from app.scene.model import Scene

    layout, desc = dog_sofa
    scene = SceneGenerator([library], library=library).generate(layout, desc, seed=2)
    bare = Scene(scene.width, scene.height, scene.context, scene.seed, list(scene.instances), scene.raster,
                 scene.preview, dict(scene.masks), list(scene.trace), list(scene.missing), scene.background)
    g = SceneGenerator([library], library=library)
    a, _ = g.apply_edit(bare, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=2)
    b, _ = SceneGenerator([library], library=library).apply_edit(scene, layout, desc,
                                                                 EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=2)
    assert a.raster.tobytes() == b.raster.tobytes()
