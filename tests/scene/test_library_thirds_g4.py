"""Third pictures for labels that had two (issue 12: "a second and third picture for every label that has one", so
that "replace the X" has more than one picture to switch to): group 4 of the thirds, most frequent first."""

from __future__ import annotations

import pytest

from app.scene import EmbeddedLibrary
from tests.scene.picture_checks import assert_closed_line_art, pictures_after_replacing

#: label -> its third picture (drawn for sketchbot, but the mountain's, which is OpenMoji's Mount Fuji).
THIRDS = {
    "window": "sketchbot-shuttered-window", "box": "sketchbot-open-box", "house": "sketchbot-two-storey-house",
    "door": "sketchbot-open-door", "mountain": "openmoji-1F5FB", "lamp": "sketchbot-desk-lamp",
    "bucket": "sketchbot-wooden-bucket", "tray": "sketchbot-round-tray", "onion": "sketchbot-halved-red-onion",
    "taxi": "sketchbot-black-cab", "toothpaste": "sketchbot-standing-toothpaste-tube",
    "branch": "sketchbot-blossom-branch", "swing": "sketchbot-tyre-swing", "rabbit": "sketchbot-front-rabbit",
    "egg": "sketchbot-halved-boiled-egg", "pancake": "sketchbot-tossed-pancake", "pottery": "sketchbot-earthenware-jug",
    "palm tree": "sketchbot-leaning-palm-tree", "drink": "sketchbot-soda-can",
}
#: Thin things: the 2-unit pen's lines are much of their area (see test_library_gaps.THIN), so they are filled to
#: 1.5 x their ink, not 2 x.
THIN = {"sketchbot-blossom-branch", "sketchbot-leaning-palm-tree"}
DRAWN = sorted(label for label, key in THIRDS.items() if key.startswith("sketchbot-"))


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_the_label_has_three_pictures_the_new_one_third(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 3 and len(set(keys)) == len(keys), keys
    assert keys[2] == THIRDS[label]  # after the two it had: the default and "replace"'s first stay as they were


@pytest.mark.parametrize("label", DRAWN)
def test_a_third_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    assert_closed_line_art(library, THIRDS[label], fill_to_ink=1.5 if THIRDS[label] in THIN else 2.0)


def test_the_black_cab_faces_the_way_the_other_taxis_do_and_shows_its_passenger(library: EmbeddedLibrary) -> None:
    assert library.assets["sketchbot-black-cab"].facing == library.assets["openmoji-1F695"].facing == "left"
    assert len(library.assets["sketchbot-black-cab"].windows) == 2  # a passenger is seen through its side windows


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_replacing_twice_shows_three_pictures(library: EmbeddedLibrary, label: str) -> None:
    seen = pictures_after_replacing(library, label, 2)
    assert len(set(seen)) == 3 and THIRDS[label] in seen, seen
