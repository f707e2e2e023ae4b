"""Thirty-nine varied descriptions (ordinary, odd, crowded, with counts), end to end: the composed scene must
show what the sentence says.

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

from app.language.relations import is_holding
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
    # odd: the sentence wins over the prior
    ("A cat is sitting on top of a hot dog.", None, []),
    ("A refrigerator stands under a cat.", None, [("refrigerator", "cat")]),
    ("An elephant is sitting on a chair in the kitchen.", "indoor", []),
    # occlusion and support
    ("A tree is behind the house.", None, []),
    ("Two cats sit on a bed.", "indoor", [("bed", "cat")]),
    ("A laptop is on a desk next to a lamp.", "indoor", [("desk", "laptop")]),
    ("A dog sleeps under the table.", "indoor", [("table", "dog")]),
    ("A clock hangs above the bed.", "indoor", [("bed", "clock")]),
    ("A cat on a sofa next to a lamp.", "indoor", [("sofa", "cat")]),
    # holding and riding
    ("A man holds an umbrella next to a car.", None, [("car", "umbrella")]),
    ("A girl is holding a teddy bear in the park.", None, [("girl", "teddy bear")]),
    ("A boy rides a bicycle next to a fire hydrant.", None, []),
    # proportions
    ("A giraffe stands next to a man.", None, [("giraffe", "man")]),
    ("A cup to the left of a remote.", None, []),
    ("A remote is on top of a book.", None, []),
    ("A horse is grazing in a field next to a dog.", "rural field", [("horse", "dog")]),
    # counts and crowds
    ("There are three dogs and two cats in the park.", None, [("dog", "cat")]),
    ("A few birds fly over a boat on the sea.", "sea shore", [("boat", "bird")]),
    ("Two cars, a bus, a taxi and three people are on the street.", "road", [("bus", "person")]),
    ("A traffic light stands next to a bus on the street.", "road", [("bus", "traffic light")]),
    ("Four apples and a banana are on the table.", "indoor", [("table", "apple")]),
    ("A kite flies above a girl on the beach.", "sea shore", []),
    # a hand with no owner named is a person; what is in a vase is beside what the vase is beside
    ("A hand holds a cup next to a laptop.", None, []),
    ("A flower in a vase stands to the left of a clock.", None, [("vase", "flower")]),
    # facing: what the text turns towards something is drawn turned to it (mirrored where its picture faces away)
    ("A horse faces a boy who stands to its left.", None, [("horse", "boy")]),
    ("A dog sits to the right of a cat and looks at it.", None, []),
    ("Two ducks swim toward a girl on the beach.", "sea shore", []),
    # hanging from the underside of a support; a role that implies what the person rides
    ("A monkey hangs from a tree next to a lion.", None, [("tree", "monkey")]),
    ("A cyclist waits at a traffic light.", "road", []),
]

#: Descriptions whose every stated facing must be seen (their pictures are drawn in profile).
FACING_SHOWN = frozenset({
    "A horse faces a boy who stands to its left.",
    "A dog sits to the right of a cat and looks at it.",
    "Two ducks swim toward a girl on the beach.",
})

#: Counts the sentence states: (description, {label: count}).
COUNTS: dict[str, dict[str, int]] = {
    "Two cats sit on a bed.": {"cat": 2, "bed": 1},
    "There are three dogs and two cats in the park.": {"dog": 3, "cat": 2},
    "Two cars, a bus, a taxi and three people are on the street.": {"car": 2, "bus": 1, "taxi": 1, "person": 3},
    "Four apples and a banana are on the table.": {"apple": 4, "banana": 1, "table": 1},
    "two dogs and three birds": {"dog": 2, "bird": 3},
}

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
    # every object is there as often as the sentence says, and visible after occlusion: at least half of it,
    # unless it is inside something
    counts: dict[str, int] = {}
    for o in lay.objects:
        counts[o.label] = counts.get(o.label, 0) + 1
    for label, n in COUNTS.get(text, {}).items():
        assert counts.get(label, 0) == n, (label, counts)
    inside = {r.agent for r in lay.relations if r.relation == "in"}
    for o in lay.objects:
        assert int(scene.masks[o.id].sum()) >= MIN_VISIBLE_PX, (o.id, int(scene.masks[o.id].sum()))
        if o.id not in inside:
            assert scene.visible_share(o.id) >= 0.5, (o.id, scene.visible_share(o.id))
    # ground objects stand on the ground band; objects of one kind are side by side, not hidden
    lifted = {r.agent for r in lay.relations if r.relation in {v.value for v in VERTICAL}}
    # what goes under or below something lifts it ("a refrigerator under a cat"); a held thing is in the hand
    lifted |= {t for r in lay.relations if r.relation in ("under", "below") for t in r.themes}
    lifted |= {f.agent for f in state.description.frames if is_holding(f.verb)}
    states = {e.id: e.state for e in state.description.entities}  # a swimmer's band is the water's
    for o in lay.objects:
        if priors.is_sky(o.label) or o.id in lifted:
            continue
        top, _, bottom = ground_band(lay.context, o.label, states.get(o.id))
        foot = o.box[1] + o.box[3]
        assert top - 0.01 <= foot <= bottom + 0.01, (o.id, foot, (top, bottom))
    for a in lay.objects:
        for b in lay.objects:
            if a.id < b.id and a.label == b.label:
                ax, ay, aw, ah = a.box
                bx, by, bw, bh = b.box
                inter = max(0, min(ax + aw, bx + bw) - max(ax, bx)) * max(0, min(ay + ah, by + bh) - max(ay, by))
                assert inter < 0.25 * min(aw * ah, bw * bh), (a.id, b.id)
    # a stated facing is drawn wherever the picture has a side to turn; these sentences' pictures all have one
    report = pipeline.record(state)["fidelity"]
    for f in report["facings"]:
        assert f["shown"] or f["drawn"] is None, f
    if text in FACING_SHOWN:
        assert report["facings"] and all(f["shown"] for f in report["facings"]), report["facings"]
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
