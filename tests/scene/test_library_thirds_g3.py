"""Third pictures for library labels that had two (issue 12: "a second and third picture for every label that has
one", so that "replace the X" has more than one picture to switch to): group 3 of the labels, most frequent first."""

from __future__ import annotations

import pytest

from app.scene import EmbeddedLibrary
from tests.scene.picture_checks import assert_closed_line_art, pictures_after_replacing

#: label -> its third picture (all drawn for sketchbot).
THIRDS = {
    "sign": "sketchbot-warning-sign", "pole": "sketchbot-striped-pole", "counter": "sketchbot-bar-counter",
    "bathtub": "sketchbot-foam-bathtub", "mushroom": "sketchbot-parasol-mushroom", "cage": "sketchbot-hamster-cage",
    "clock tower": "sketchbot-domed-clock-tower", "bookshelf": "sketchbot-cube-bookshelf",
    "picture": "sketchbot-framed-portrait", "pitcher": "sketchbot-clay-pitcher", "cookie": "sketchbot-sandwich-cookie",
}
#: Thin things: the 2-unit pen's lines are much of their area (see test_library_gaps.THIN), so they are filled to
#: 1.5 x their ink, not 2 x.
THIN = {"sketchbot-striped-pole"}


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_the_label_has_three_pictures_the_new_one_third(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 3 and len(set(keys)) == len(keys), keys
    assert keys[2] == THIRDS[label]  # after the two it had: the default and "replace"'s first stay as they were


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_a_third_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    assert_closed_line_art(library, THIRDS[label], fill_to_ink=1.5 if THIRDS[label] in THIN else 2.0)


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_a_third_picture_faces_no_way(library: EmbeddedLibrary, label: str) -> None:
    # seen from the front or with no front: the scene never mirrors it (none of the label's others has a facing)
    assert library.assets[THIRDS[label]].facing is None


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_replacing_twice_shows_three_pictures(library: EmbeddedLibrary, label: str) -> None:
    seen = pictures_after_replacing(library, label, 2)
    assert len(set(seen)) == 3 and THIRDS[label] in seen, seen
