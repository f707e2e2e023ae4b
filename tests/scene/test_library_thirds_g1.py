"""Third pictures for library labels that had two (issue 12: "a second and third picture for every label that has
one", so that "replace the X" has more than one picture to switch to): group 1 of the thirds."""

from __future__ import annotations

import pytest

from app.scene import EmbeddedLibrary
from tests.scene.picture_checks import assert_closed_line_art, pictures_after_replacing

#: label -> its third picture, drawn for sketchbot.
THIRDS = {
    "plate": "sketchbot-blue-rimmed-plate", "fence": "sketchbot-iron-railings", "pillow": "sketchbot-two-pillows",
    "basket": "sketchbot-laundry-basket", "mirror": "sketchbot-round-wall-mirror", "bush": "sketchbot-potted-topiary",
    "ice cream": "sketchbot-two-scoop-cone", "rock": "sketchbot-flat-rock", "curtain": "sketchbot-closed-curtain",
    "duck": "sketchbot-resting-duck", "church": "sketchbot-stone-church", "boot": "sketchbot-wellington-boot",
    "wagon": "sketchbot-covered-wagon",
}
#: Railings are thin bars: the 2-unit pen's lines are much of their area (see test_library_gaps.THIN), so they are
#: filled to 1.5 x their ink, not 2 x (and what stands behind them shows between the bars, as it should).
THIN = {"sketchbot-iron-railings"}


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_the_label_has_three_pictures_the_new_one_third(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 3 and len(set(keys)) == len(keys), keys
    assert keys[2] == THIRDS[label]  # after the two it had: the default and "replace"'s first stay as they were


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_a_third_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    assert_closed_line_art(library, THIRDS[label], fill_to_ink=1.5 if THIRDS[label] in THIN else 2.0)


@pytest.mark.parametrize("label", ["duck", "wagon"])
def test_a_third_profile_picture_records_its_facing(library: EmbeddedLibrary, label: str) -> None:
    # so the scene can mirror it to the layout's: the duck's head and the covered wagon's pole are on the left
    assert library.assets[THIRDS[label]].facing == "left"


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_replacing_twice_shows_three_pictures(library: EmbeddedLibrary, label: str) -> None:
    seen = pictures_after_replacing(library, label, 2)
    assert len(set(seen)) == 3 and THIRDS[label] in seen, seen
