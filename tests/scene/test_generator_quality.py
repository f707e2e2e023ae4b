"""Generator details of the quality pass: added objects placed by the layout, re-checks on the layout's aspect,
pictures chosen to fit their boxes' shape."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.language.model import EditCommand, EditKind, Relation, RelationFrame
from app.layout.ground import ground_band
from app.layout.incremental import apply_edit
from app.scene import SceneGenerator
from tests.scene.scene_inputs import make_scene_input


def test_an_added_object_without_relation_stands_on_the_ground_on_the_scene_scale(generator: SceneGenerator,
                                                                                 dog_sofa) -> None:
    layout, desc = dog_sofa
    layout = replace(layout, context="indoor")
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ADD, "add a cat", "cat"), seed=0)
    cat = new_layout.object("cat_1")
    top, _, bottom = ground_band("indoor", "cat")
    assert top <= cat.box[1] + cat.box[3] <= bottom
    assert cat.box[2] * cat.box[3] < new_layout.object("sofa_1").box[2] * new_layout.object("sofa_1").box[3]
    for o in layout.objects:  # the others keep their boxes and pictures
        assert new_layout.object(o.id).box == o.box
        assert new.instance(o.id).box_px == scene.instance(o.id).box_px
    assert int(new.masks["cat_1"].sum()) > 500


def test_edits_recheck_relations_on_the_layout_aspect() -> None:
    # centres 0.25 apart sideways (normalised): near on a narrow canvas, not on a square one
    layout, desc = make_scene_input([("a", "dog", (0.1, 0.5, 0.1, 0.1), 0), ("b", "cat", (0.35, 0.5, 0.1, 0.1), 0)],
                                    (RelationFrame("a", Relation.NEAR, ("b",)),), text="t")
    redraw = EditCommand(EditKind.CHANGE_IMG, "another dog", "a")  # an edit that leaves the boxes as they are
    square = apply_edit(replace(layout, aspect=1.0), desc, redraw, seed=0)[1]
    narrow = apply_edit(replace(layout, aspect=0.5), desc, redraw, seed=0)[1]
    assert not square.relations[0].satisfied and narrow.relations[0].satisfied


def test_the_first_picture_tried_fits_the_box_shape(generator: SceneGenerator) -> None:
    cands = generator.candidates("chair")
    aspects = [generator.library.assets[c.key].aspect for c in cands]
    fit = generator._shape_fit(cands, aspects[-1])
    assert fit is not None and int(np.argmax(fit)) == len(cands) - 1
    assert generator._shape_fit(cands, None) is None
