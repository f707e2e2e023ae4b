"""Second pictures for food, plants and things outside COCO that had one (issue 12: "a second and third picture for
every label that has one", so that "replace the X" has a picture to switch to). Sentences of our own."""

from __future__ import annotations

import pytest

from app.pipeline import Pipeline
from app.scene import EmbeddedLibrary
from tests.scene.drawn_checks import surface_under
from tests.scene.picture_checks import assert_closed_line_art, picture_keys, pictures_after_replacing

#: label -> its second picture (drawn for sketchbot, but the money's, which is OpenMoji's money bag).
SECONDS = {
    "apple tree": "sketchbot-apple-tree", "bouquet": "sketchbot-wrapped-bouquet", "celery": "sketchbot-celery-stalk",
    "cheese": "sketchbot-cheese-wheel", "cutting board": "sketchbot-flat-cutting-board", "doll": "sketchbot-rag-doll",
    "hay bale": "sketchbot-square-hay-bale", "hedge": "sketchbot-box-hedge", "hurdle": "sketchbot-show-jumping-fence",
    "license plate": "sketchbot-yellow-license-plate", "mango": "sketchbot-cubed-mango", "money": "openmoji-1F4B0",
    "olive": "sketchbot-olive-sprig", "pottery": "sketchbot-jar-and-bowl", "rainbow": "sketchbot-rainbow-arch",
    "ramp": "sketchbot-kicker-ramp", "rope": "sketchbot-coil-of-rope", "salad": "sketchbot-salad-on-a-plate",
    "sandbox": "sketchbot-wooden-sandbox", "spaghetti": "sketchbot-plate-of-spaghetti",
    "traffic cone": "sketchbot-fallen-traffic-cone",
}
#: label -> its third picture, for the few that have one (drawn for sketchbot).
THIRDS = {"money": "sketchbot-bundle-of-banknotes", "hay bale": "sketchbot-stack-of-hay-bales"}
#: Thin things and pictures of many small parts (a stalk, a twig, poles, a rope's twists, a rainbow's bands, roses,
#: slices): the 2-unit pen's lines are much of their area (see test_library_gaps.THIN), so they are filled to
#: 1.5 x their ink, not 2 x.
THIN = {"sketchbot-celery-stalk", "sketchbot-olive-sprig", "sketchbot-show-jumping-fence", "sketchbot-coil-of-rope",
        "sketchbot-rainbow-arch", "sketchbot-wrapped-bouquet", "sketchbot-rag-doll", "sketchbot-kicker-ramp",
        "sketchbot-salad-on-a-plate", "sketchbot-wooden-sandbox"}


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_the_label_has_a_second_picture_after_its_first(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 2 and len(set(keys)) == len(keys), keys
    assert keys[1] == SECONDS[label]  # after the one it had: the default stays as it was
    assert all(library.assets[k].labels == (label,) for k in keys)  # not shared with another label


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_a_third_picture_comes_after_the_second(library: EmbeddedLibrary, label: str) -> None:
    assert [c.key for c in library.search(label, limit=50)][1:3] == [SECONDS[label], THIRDS[label]]


@pytest.mark.parametrize("aid", sorted([*SECONDS.values(), *THIRDS.values()]))
def test_a_new_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, aid: str) -> None:
    # OpenMoji's money bag strokes its fills as wide as its black line, so the fills' anti-aliased rim (3 % of the bag
    # at 160 px) lies just outside the line's closed outline
    assert_closed_line_art(library, aid, fill_to_ink=1.5 if aid in THIN else 2.0,
                           outlined=0.95 if aid.startswith("openmoji-") else 0.97)


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_a_second_picture_faces_as_the_first_does(library: EmbeddedLibrary, label: str) -> None:
    # none of these is an animal or a vehicle in profile: like their first pictures they record no facing, so the
    # scene never mirrors them to face a way (a fallen traffic cone's tip is not a front)
    first, second = (library.assets[c.key] for c in library.search(label, limit=2))
    assert second.facing == first.facing is None


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_replace_walks_through_every_picture(library: EmbeddedLibrary, label: str) -> None:
    keys = picture_keys(library, label)
    seen = pictures_after_replacing(library, label, len(keys) - 1)
    assert sorted(seen) == sorted(keys), seen  # the new picture among them, each once


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(
    ("text", "thing", "support"),
    [
        ("A mug stands on a cutting board.", "cup_1", "cutting_board_1"),
        ("A kitten naps on a hay bale.", "cat_1", "hay_bale_1"),
        ("A teddy bear sits on a ramp.", "teddy_bear_1", "ramp_1"),
        ("A puppy stands on a sandbox.", "dog_1", "sandbox_1"),
    ],
)
def test_a_thing_on_a_new_support_rests_on_its_picture(pipeline: Pipeline, text: str, thing: str,
                                                       support: str) -> None:
    # whichever picture the seed drew first, "replace" walks on through the others: the thing on it rests on each
    # drawn surface, not floating over the new picture's box
    label = support.rsplit("_", 1)[0].replace("_", " ")
    keys = [c.key for c in pipeline.generator.library.search(label, limit=50)]
    state, seen = pipeline.create(text, 0), []
    for k in range(len(keys)):
        if k:
            state = pipeline.edit(state, f"replace the {label}")
        seen.append(state.scene.instance(support).asset.asset_id)
        x, y, w, h = state.scene.instance(thing).box_px
        gap = surface_under(pipeline, state.scene, thing, support) - (y + h)
        assert gap <= max(2, int(0.02 * h)), (seen[-1], gap)  # not floating (sunk into a sandbox's sand: in it)
    assert sorted(seen) == sorted(keys)
