"""Ten varied descriptions, end to end: the composed scene must show what the sentence says.

For each description: every relation is satisfied by the layout, every object is visible in the scene's
masks (after occlusion) with a minimum area, ground objects stand on the context's ground band (only sky
objects and objects on / above / under something leave it), and sizes are ordered where the sentence leaves
no doubt (a bus is larger than a person, a cup smaller than a table).

With ``SKETCHBOT_TEST_ARTIFACTS=1`` the scene.png and preview.png of each are written under
``tests/artifacts/gallery/`` for a look.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from app.layout.kinds import GROUND_BANDS
from app.layout.placement import VERTICAL, ground_band
from app.layout.priors import SpatialPriors
from app.pipeline import Pipeline

ARTIFACTS = Path(__file__).resolve().parent / "artifacts" / "gallery"

#: (description, expected context or None, pairs (larger label, smaller label) by box area)
GALLERY: list[tuple[str, str | None, list[tuple[str, str]]]] = [
    ("The dog is in front of the sofa. The chair is to the left of the dog.", "indoor", [("sofa", "dog")]),
    ("A bus is driving on the street and a person is standing next to the bus.", "road", [("bus", "person")]),
    ("A girl is playing with a ball on the beach. A boat is on the sea.", "sea shore", []),
    ("Two sheep and a cow are standing in a field next to a tree.", "rural field", [("cow", "sheep")]),
    ("Two cups are on the table. A chair is next to the table.", "indoor",
     [("table", "cup"), ("chair", "cup")]),
    ("Two birds are flying in the sky above an airplane.", None, []),
    ("two dogs and three birds", None, []),
    ("A cat is between a car and a bus.", None, [("bus", "cat"), ("car", "cat")]),
    ("A man riding a horse next to a tree.", None, [("horse", "man")]),
    ("A car is racing with a boat. The boat is on the road.", "road", []),
]

MIN_VISIBLE_PX = 1500  # of the 1188 x 840 canvas: about 39 x 39 px


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")[:48]


@pytest.mark.parametrize(("text", "context", "larger"), GALLERY, ids=[_slug(g[0]) for g in GALLERY])
def test_gallery_scene_shows_the_sentence(pipeline: Pipeline, text: str, context: str | None,
                                          larger: list[tuple[str, str]]) -> None:
    state = pipeline.create(text, seed=0)
    lay, scene = state.layout, state.scene
    priors = SpatialPriors.default()
    assert not scene.missing, scene.missing
    if context is not None:
        assert lay.context == context
    # every relation of the sentence holds
    assert lay.relations or not state.description.frames
    assert all(r.satisfied for r in lay.relations), [r.to_dict() for r in lay.relations]
    # every object is visible after occlusion
    for o in lay.objects:
        assert int(scene.masks[o.id].sum()) >= MIN_VISIBLE_PX, (o.id, int(scene.masks[o.id].sum()))
    # ground objects stand on the ground band; objects of one kind are side by side, not hidden
    lifted = {r.agent for r in lay.relations if r.relation in {v.value for v in VERTICAL}}
    for o in lay.objects:
        if priors.is_sky(o.label) or o.id in lifted:
            continue
        top, _, bottom = ground_band(lay.context, o.label)
        foot = o.box[1] + o.box[3]
        assert top - 0.01 <= foot <= bottom + 0.01, (o.id, foot, (top, bottom))
    for a in lay.objects:
        for b in lay.objects:
            if a.id < b.id and a.label == b.label:
                ax, ay, aw, ah = a.box
                bx, by, bw, bh = b.box
                inter = max(0, min(ax + aw, bx + bw) - max(ax, bx)) * max(0, min(ay + ah, by + bh) - max(ay, by))
                assert inter < 0.25 * min(aw * ah, bw * bh), (a.id, b.id)
    # plausible sizes: the larger kind has the larger box
    area = {}
    for o in lay.objects:
        area.setdefault(o.label, []).append(o.box[2] * o.box[3])
    for big, small in larger:
        assert min(area[big]) > max(area[small]), (big, small, area)
    if os.environ.get("SKETCHBOT_TEST_ARTIFACTS") == "1":
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        files = pipeline.artefacts(state)
        k = [g[0] for g in GALLERY].index(text)
        for name in ("scene.png", "preview.png"):
            (ARTIFACTS / f"{k:02d}_{_slug(text)}_{name}").write_bytes(files[name])


def test_ground_bands_cover_every_context() -> None:
    from app.language.model import CONTEXTS

    for c in CONTEXTS:
        top, line, bottom = GROUND_BANDS[c]
        assert 0.5 < top < line < bottom <= 1.0
