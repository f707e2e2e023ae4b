"""Third pictures for COCO categories of furniture, electronics, kitchen things and food (issue 12: "a second and
third picture for every label that has one", so that "replace the X" has more than one picture to switch to)."""

from __future__ import annotations

import pytest

from app.scene import EmbeddedLibrary
from tests.scene.picture_checks import assert_closed_line_art, pictures_after_replacing

#: label -> its third picture (drawn for sketchbot, but the bowl's, which is OpenMoji's steaming bowl).
THIRDS = {
    "sofa": "sketchbot-chesterfield-sofa", "bed": "sketchbot-bunk-bed", "toilet": "sketchbot-front-toilet",
    "laptop": "sketchbot-angled-laptop", "cell phone": "sketchbot-smartphone-with-apps",
    "keyboard": "sketchbot-black-keyboard", "mouse": "sketchbot-sitting-mouse", "remote": "sketchbot-flat-remote",
    "microwave": "sketchbot-open-microwave", "oven": "sketchbot-open-oven", "toaster": "sketchbot-red-toaster",
    "sink": "sketchbot-vanity-sink", "vase": "sketchbot-porcelain-vase", "scissors": "sketchbot-closed-scissors",
    "hair drier": "sketchbot-pink-hair-drier", "wine glass": "sketchbot-glass-of-white-wine",
    "fork": "sketchbot-wooden-fork", "bowl": "openmoji-1F35C", "banana": "sketchbot-half-peeled-banana",
    "apple": "sketchbot-halved-apple", "sandwich": "sketchbot-sub-sandwich", "orange": "sketchbot-orange-wedge",
    "broccoli": "sketchbot-broccoli-spear", "carrot": "sketchbot-bunch-of-carrots",
    "hot dog": "sketchbot-mustard-hot-dog", "donut": "sketchbot-chocolate-donut",
}
#: Thin things and pictures of many small keys: the 2-unit pen's lines are much of their area (see
#: test_library_gaps.THIN), so they are filled to 1.5 x their ink, not 2 x.
THIN = {"sketchbot-closed-scissors", "sketchbot-black-keyboard"}


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_the_label_has_three_pictures_the_new_one_last(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 3 and len(set(keys)) == len(keys), keys
    assert keys[2] == THIRDS[label]  # after the two it had: the default and "replace"'s first stay as they were


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_a_third_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    assert_closed_line_art(library, THIRDS[label], fill_to_ink=1.5 if THIRDS[label] in THIN else 2.0)


@pytest.mark.parametrize("label", ["sofa", "bed", "toilet"])
def test_a_third_seat_has_its_seat_line(library: EmbeddedLibrary, label: str) -> None:
    seat = library.assets[THIRDS[label]].seat
    assert seat is not None
    x0, x1, _y = seat
    assert x1 - x0 > 30  # wide enough to sit or lie on (test_library_poses checks it lies on the drawn surface)


def test_the_sitting_mouse_faces_the_way_the_other_mice_do(library: EmbeddedLibrary) -> None:
    # the scene mirrors a picture whose facing is not the layout's: the mouse's nose is on the left, as the others'
    assert {library.assets[c.key].facing for c in library.search("mouse")} == {"left"}


@pytest.mark.parametrize("label", ["keyboard", "bed", "hot dog", "bowl"])
def test_replacing_twice_shows_three_pictures(library: EmbeddedLibrary, label: str) -> None:
    seen = pictures_after_replacing(library, label, 2)
    assert len(set(seen)) == 3 and THIRDS[label] in seen, seen
