"""Third pictures for labels that had two (issue 12: "a second and third picture for every label that has one", so
that "replace the X" has more than one picture to switch to): buildings, furniture, things of the house, sport and
the street. Labels of our own, checked as tests/scene/test_library_thirds.py checks the COCO ones."""

from __future__ import annotations

import pytest

from app.scene import EmbeddedLibrary
from tests.scene.picture_checks import assert_closed_line_art, pictures_after_replacing

#: label -> its third picture (drawn for sketchbot, but the building's, which is OpenMoji's classical building).
THIRDS = {
    "building": "openmoji-1F3DB", "shelf": "sketchbot-cube-shelf", "computer": "sketchbot-retro-computer",
    "glasses": "sketchbot-round-glasses", "candle": "sketchbot-pillar-candle", "shower": "sketchbot-rain-shower",
    "pan": "sketchbot-saucepan", "net": "sketchbot-fishing-net", "bridge": "sketchbot-humpback-footbridge",
    "cabinet": "sketchbot-china-cabinet", "flag": "sketchbot-striped-flag",
    "street light": "sketchbot-twin-lamp-post", "deer": "sketchbot-spotted-fawn",
    "cutting board": "sketchbot-round-cutting-board",
}
#: Thin things (drops, a mesh, railings, a post): the 2-unit pen's lines are much of their area (see
#: test_library_gaps.THIN), so they are filled to 1.5 x their ink, not 2 x.
THIN = {"sketchbot-rain-shower", "sketchbot-fishing-net", "sketchbot-humpback-footbridge", "sketchbot-twin-lamp-post"}


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_the_label_has_three_pictures_the_new_one_third(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 3 and len(set(keys)) == len(keys), keys
    assert keys[2] == THIRDS[label]  # after the two it had: the default and "replace"'s first stay as they were


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_a_third_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    assert_closed_line_art(library, THIRDS[label], fill_to_ink=1.5 if THIRDS[label] in THIN else 2.0)


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_replacing_twice_shows_three_pictures(library: EmbeddedLibrary, label: str) -> None:
    seen = pictures_after_replacing(library, label, 2)
    assert len(set(seen)) == 3 and THIRDS[label] in seen, seen


def test_the_fawn_faces_the_way_the_other_deer_do(library: EmbeddedLibrary) -> None:
    # the scene mirrors a picture whose facing is not the layout's: the fawn's head is on the left, as the others'
    assert {library.assets[c.key].facing for c in library.search("deer")} == {"left"}
