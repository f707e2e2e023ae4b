"""Issue 6 acceptance on the real language and layout stages, offline from the embedded library.

Set ``SKETCHBOT_TEST_ARTIFACTS=1`` to also write the scene raster and colour preview of ten varied
descriptions to ``tests/artifacts/scene/`` (git-ignored) for looking at.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from app.language import parse_description, parse_edit
from app.layout import plan_layout
from app.scene import EmbeddedLibrary, SceneGenerator

ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts" / "scene"

TEN = [
    "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog.",
    "A man rides a bicycle on the road. A car is behind the man.",
    "A boy is flying a kite in the park. The sun is above a tree.",
    "Two sheep and a cow are standing in a field next to a tree.",
    "A sailboat is on the sea. A bird flies above the boat. A girl stands on the beach.",
    "A cat sleeps on the bed next to a lamp.",
    "A red bus is behind a taxi in the city street. A woman stands next to a traffic light.",
    "A horse stands near a tree in a field. A small dog is in front of the horse.",
    "A laptop and a cup are on the table. A potted plant is next to the table.",
    "An airplane flies above a castle. A big elephant walks next to a giraffe.",
]


def _centre_x(box: tuple[int, int, int, int]) -> float:
    return box[0] + box[2] / 2


def test_dog_sofa_chair_and_its_edits() -> None:
    lib = EmbeddedLibrary.default()
    text = TEN[0]
    desc = parse_description(text)
    layout = plan_layout(desc, seed=0, has_asset=lib.has_label)
    g = SceneGenerator([lib], library=lib)
    scene = g.generate(layout, desc, seed=0)
    assert scene.missing == [] and scene.context == "indoor"
    ids = {i.label: i.id for i in scene.instances}
    assert set(ids) == {"dog", "sofa", "chair"}
    dog, sofa, chair = (scene.instance(ids[k]) for k in ("dog", "sofa", "chair"))
    # the dog overlaps and hides part of the sofa
    assert dog.z > sofa.z
    sx, sy, sw, sh = sofa.box_px
    in_sofa_box = np.zeros_like(scene.masks[dog.id])
    in_sofa_box[sy: sy + sh, sx: sx + sw] = True
    assert (scene.masks[dog.id] & in_sofa_box).sum() > 1000
    # the chair stands left of the dog
    assert _centre_x(chair.box_px) < _centre_x(dog.box_px)
    revisions = [(scene, layout)]

    # "make the dog bigger" grows only the dog
    edit = parse_edit("make the dog bigger", desc.entities)
    bigger, layout2 = g.apply_edit(scene, layout, desc, edit, seed=0)
    assert bigger.instance(dog.id).box_px[2] > dog.box_px[2]
    assert bigger.instance(sofa.id) == sofa and bigger.instance(chair.id) == chair
    revisions.append((bigger, layout2))

    # "replace the sofa" changes only the sofa's picture
    edit = parse_edit("replace the sofa", desc.entities)
    replaced, layout3 = g.apply_edit(bigger, layout2, desc, edit, seed=0)
    assert replaced.instance(sofa.id).asset.asset_id != sofa.asset.asset_id
    # the new picture (maybe of another aspect) takes a box of its shape, which the layout records as drawn
    x, y, w, h = replaced.instance(sofa.id).box_px
    assert layout3.object(sofa.id).box == pytest.approx((x / g.width, y / g.height, w / g.width, h / g.height),
                                                        abs=3 / g.height)
    assert [o for o in layout3.objects if o.id != sofa.id] == [o for o in layout2.objects if o.id != sofa.id]
    assert replaced.instance(dog.id) == bigger.instance(dog.id) and replaced.instance(chair.id) == chair
    revisions.append((replaced, layout3))

    # "undo" restores the previous revision exactly: the caller keeps revisions; the stored one is intact
    assert parse_edit("undo", desc.entities).kind == "undo"
    revisions.pop()
    restored, restored_layout = revisions[-1]
    assert restored.raster.tobytes() == bigger.raster.tobytes()
    # and re-applying the same edit to the restored revision reproduces the same bytes
    again, _ = g.apply_edit(restored, restored_layout, desc, edit, seed=0)
    assert again.raster.tobytes() == replaced.raster.tobytes()


def test_ten_descriptions_compose() -> None:
    lib = EmbeddedLibrary.default()
    g = SceneGenerator([lib], library=lib)
    save = os.environ.get("SKETCHBOT_TEST_ARTIFACTS") == "1"
    if save:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
    for k, text in enumerate(TEN):
        desc = parse_description(text)
        layout = plan_layout(desc, seed=k, has_asset=lib.has_label)
        scene = g.generate(layout, desc, seed=k)
        assert scene.missing == [], (text, scene.missing)
        assert len(scene.instances) == len(layout.objects)
        for inst in scene.instances:
            assert scene.masks[inst.id].sum() > 50, (text, inst.id)  # every object is visible
        ink = (scene.raster < 128).mean()
        assert 0.005 < ink < 0.25, (text, ink)
        if save:
            from PIL import Image

            Image.fromarray(scene.raster).save(ARTIFACTS / f"{k:02d}_raster.png")
            Image.fromarray(scene.preview).save(ARTIFACTS / f"{k:02d}_preview.png")
            (ARTIFACTS / f"{k:02d}.txt").write_text(text + "\n", encoding="utf-8")
